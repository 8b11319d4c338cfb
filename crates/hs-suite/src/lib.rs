//! Hock-Schittkowski test problems (Hock & Schittkowski 1981; Schittkowski 1987), transcribed from
//! the published problem definitions for the tests and benchmarks of the semiactive SQP solver.
//!
//! Every problem is plain data plus function pointers over slices, so that this crate depends on
//! nothing and any solver (ours, or a peer in a benchmark) can be adapted to it.
//!
//! Conventions:
//! - minimise `f(x)` subject to `c_i(x) = 0` for `i < num_eq` and `c_i(x) >= 0` for
//!   `num_eq <= i < num_eq + num_ineq`, and `lower <= x <= upper` (infinite entries mean no bound);
//! - `constraint_jacobian` writes the dense Jacobian of all constraints, row-major:
//!   `jac[i * n + j] = d c_i / d x_j`.

/// One test problem.
#[derive(Clone, Debug)]
pub struct HsProblem {
    /// The problem's number in the Hock-Schittkowski collection (e.g. 71 for HS71).
    pub number: u32,
    /// Number of variables `n`.
    pub n: usize,
    /// Number of equality constraints (they come first in the constraint vector).
    pub num_eq: usize,
    /// Number of inequality constraints `c_i(x) >= 0` (after the equalities).
    pub num_ineq: usize,
    /// Lower bounds (`f64::NEG_INFINITY` where there is none), length `n`.
    pub lower: Vec<f64>,
    /// Upper bounds (`f64::INFINITY` where there is none), length `n`.
    pub upper: Vec<f64>,
    /// The standard starting point, length `n`.
    pub x0: Vec<f64>,
    /// The published optimal objective value.
    pub f_star: f64,
    /// The published optimal point, where one is given.
    pub x_star: Option<Vec<f64>>,
    /// Objective `f(x)`.
    pub objective: fn(&[f64]) -> f64,
    /// Gradient of the objective, written into a slice of length `n`.
    pub gradient: fn(&[f64], &mut [f64]),
    /// All constraints (equalities, then inequalities), written into a slice of length
    /// `num_eq + num_ineq`.
    pub constraints: fn(&[f64], &mut [f64]),
    /// Dense row-major Jacobian of all constraints, written into a slice of length
    /// `(num_eq + num_ineq) * n`.
    pub constraint_jacobian: fn(&[f64], &mut [f64]),
}
