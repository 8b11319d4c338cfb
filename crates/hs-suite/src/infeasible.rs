//! Known-infeasible problems (numbers 1001-1006).
//!
//! Each has a proof of infeasibility in its doc comment. `x_star` is the least-violation point:
//! the minimiser of the sum of squared constraint violations
//! `sum_eq c_i^2 + sum_ineq min(0, c_i)^2` over the bounds (where the minimiser is not unique, the
//! one of least objective, as stated).

use crate::problems::base;
use crate::{HsProblem, ProblemKind};

/// The infeasible problems.
pub(crate) fn all() -> Vec<HsProblem> {
    vec![
        parallel_halfplanes(),
        inconsistent_linear_equalities(),
        disc_and_far_halfplane(),
        negative_sum_of_squares(),
        bounds_exclude_halfplane(),
        parabola_below_axis(),
    ]
}

/// `x1^2 + x2^2` and its gradient, the objective of several of these problems.
fn sum_of_squares(x: &[f64]) -> f64 {
    x[0] * x[0] + x[1] * x[1]
}

/// Gradient of [`sum_of_squares`].
fn sum_of_squares_gradient(x: &[f64], g: &mut [f64]) {
    g[0] = 2.0 * x[0];
    g[1] = 2.0 * x[1];
}

/// 1001: min `x1^2 + x2^2` s.t. `x1 + x2 - 2 >= 0`, `1 - x1 - x2 >= 0`.
///
/// Infeasible: the two rows need `2 <= x1 + x2 <= 1`. With `s = x1 + x2` the squared violation
/// `(2 - s)^2 + (s - 1)^2` is least at `s = 1.5`; of those points `(0.75, 0.75)` has least `f`.
fn parallel_halfplanes() -> HsProblem {
    fn c(x: &[f64], c: &mut [f64]) {
        c[0] = x[0] + x[1] - 2.0;
        c[1] = 1.0 - x[0] - x[1];
    }
    fn j(_: &[f64], j: &mut [f64]) {
        j.copy_from_slice(&[1.0, 1.0, -1.0, -1.0]);
    }
    HsProblem {
        kind: ProblemKind::Inequality,
        num_ineq: 2,
        x0_feasible: false,
        x_star: Some(vec![0.75, 0.75]),
        objective: sum_of_squares,
        gradient: sum_of_squares_gradient,
        constraints: c,
        constraint_jacobian: j,
        notes: "Linear, inconsistent: x1 + x2 >= 2 and x1 + x2 <= 1. Least violation 0.5 per row \
                at x1 + x2 = 1.5; x_star = (0.75, 0.75) is the one of least f.",
        ..base(1001, "parallel_halfplanes", 2)
    }
}

/// 1002: min `(x1 - x2)^2 + x3^2` s.t. `x1 + x2 - 1 = 0`, `x1 + x2 - 3 = 0`.
///
/// Infeasible: `x1 + x2` cannot be both 1 and 3. The squared violation
/// `(s - 1)^2 + (s - 3)^2` is least at `s = 2`; of those points `(1, 1, 0)` has least `f` (0).
fn inconsistent_linear_equalities() -> HsProblem {
    fn f(x: &[f64]) -> f64 {
        (x[0] - x[1]).powi(2) + x[2] * x[2]
    }
    fn g(x: &[f64], g: &mut [f64]) {
        let d = 2.0 * (x[0] - x[1]);
        g.copy_from_slice(&[d, -d, 2.0 * x[2]]);
    }
    fn c(x: &[f64], c: &mut [f64]) {
        c[0] = x[0] + x[1] - 1.0;
        c[1] = x[0] + x[1] - 3.0;
    }
    fn j(_: &[f64], j: &mut [f64]) {
        j.copy_from_slice(&[1.0, 1.0, 0.0, 1.0, 1.0, 0.0]);
    }
    HsProblem {
        kind: ProblemKind::Equality,
        num_eq: 2,
        x0_feasible: false,
        x_star: Some(vec![1.0, 1.0, 0.0]),
        objective: f,
        gradient: g,
        constraints: c,
        constraint_jacobian: j,
        notes: "Linear equalities with the same left-hand side and different right-hand sides \
                (rank-deficient Jacobian). Least violation (1 per row) at x1 + x2 = 2; \
                x_star = (1, 1, 0) is the one of least f.",
        ..base(1002, "inconsistent_linear_equalities", 3)
    }
}

/// 1003: min `x1 + x2` s.t. `1 - x1^2 - x2^2 >= 0` (unit disc), `x1 + x2 - 3 >= 0`.
///
/// Infeasible: on the disc `x1 + x2 <= sqrt(2) < 3`. By symmetry the least-violation point is
/// `x1 = x2 = t` minimising `(2 t^2 - 1)^2 + (3 - 2 t)^2`, whose stationarity condition
/// `16 t^3 = 12` gives `t = (3/4)^(1/3) = 0.9086`.
fn disc_and_far_halfplane() -> HsProblem {
    fn f(x: &[f64]) -> f64 {
        x[0] + x[1]
    }
    fn g(_: &[f64], g: &mut [f64]) {
        g.copy_from_slice(&[1.0, 1.0]);
    }
    fn c(x: &[f64], c: &mut [f64]) {
        c[0] = 1.0 - x[0] * x[0] - x[1] * x[1];
        c[1] = x[0] + x[1] - 3.0;
    }
    fn j(x: &[f64], j: &mut [f64]) {
        j.copy_from_slice(&[-2.0 * x[0], -2.0 * x[1], 1.0, 1.0]);
    }
    let t = 0.75f64.cbrt();
    HsProblem {
        kind: ProblemKind::Inequality,
        num_ineq: 2,
        x0_feasible: false,
        x_star: Some(vec![t, t]),
        objective: f,
        gradient: g,
        constraints: c,
        constraint_jacobian: j,
        notes: "Nonlinear: x1^2 + x2^2 <= 1 and x1 + x2 >= 3 (max of x1 + x2 on the disc is \
                sqrt 2). Least squared violation at x1 = x2 = (3/4)^(1/3) = 0.908560.",
        ..base(1003, "disc_and_far_halfplane", 2)
    }
}

/// 1004: min `(x1 - 1)^2 + (x2 - 2)^2` s.t. `x1^2 + x2^2 + 1 = 0`.
///
/// Infeasible: the left-hand side is at least 1. The violation `x1^2 + x2^2 + 1` is least (1)
/// at the origin, where the constraint gradient vanishes.
fn negative_sum_of_squares() -> HsProblem {
    fn f(x: &[f64]) -> f64 {
        (x[0] - 1.0).powi(2) + (x[1] - 2.0).powi(2)
    }
    fn g(x: &[f64], g: &mut [f64]) {
        g.copy_from_slice(&[2.0 * (x[0] - 1.0), 2.0 * (x[1] - 2.0)]);
    }
    fn c(x: &[f64], c: &mut [f64]) {
        c[0] = x[0] * x[0] + x[1] * x[1] + 1.0;
    }
    fn j(x: &[f64], j: &mut [f64]) {
        j.copy_from_slice(&[2.0 * x[0], 2.0 * x[1]]);
    }
    HsProblem {
        kind: ProblemKind::Equality,
        num_eq: 1,
        x0: vec![1.0, 1.0],
        x0_feasible: false,
        x_star: Some(vec![0.0, 0.0]),
        objective: f,
        gradient: g,
        constraints: c,
        constraint_jacobian: j,
        notes: "The equality x1^2 + x2^2 = -1 has no real solution. Least violation 1 at the \
                origin (a stationary point of the violation with zero constraint gradient).",
        ..base(1004, "negative_sum_of_squares", 2)
    }
}

/// 1005: min `x1^2 + x2^2` s.t. `x1 + x2 - 3 >= 0`, `0 <= x1, x2 <= 1`.
///
/// Infeasible only through the bounds: on the box `x1 + x2 <= 2`. The least violation (1) is at
/// the corner `(1, 1)`.
fn bounds_exclude_halfplane() -> HsProblem {
    fn c(x: &[f64], c: &mut [f64]) {
        c[0] = x[0] + x[1] - 3.0;
    }
    fn j(_: &[f64], j: &mut [f64]) {
        j.copy_from_slice(&[1.0, 1.0]);
    }
    HsProblem {
        kind: ProblemKind::Inequality,
        num_ineq: 1,
        lower: vec![0.0, 0.0],
        upper: vec![1.0, 1.0],
        x0: vec![0.5, 0.5],
        x0_feasible: false,
        x_star: Some(vec![1.0, 1.0]),
        objective: sum_of_squares,
        gradient: sum_of_squares_gradient,
        constraints: c,
        constraint_jacobian: j,
        notes: "Feasible without bounds, infeasible with them: x1 + x2 >= 3 on [0, 1]^2. Least \
                violation 1 at the corner (1, 1); x0 is inside the box.",
        ..base(1005, "bounds_exclude_halfplane", 2)
    }
}

/// 1006: min `x1^2 + x2^2` s.t. `x1^2 - x2 = 0`, `-x2 - 1 >= 0`.
///
/// Infeasible: the equality forces `x2 = x1^2 >= 0`, the inequality `x2 <= -1`. The squared
/// violation `(x1^2 - x2)^2 + (x2 + 1)^2` is least at `x1 = 0`, `x2 = -1/2`.
fn parabola_below_axis() -> HsProblem {
    fn c(x: &[f64], c: &mut [f64]) {
        c[0] = x[0] * x[0] - x[1];
        c[1] = -x[1] - 1.0;
    }
    fn j(x: &[f64], j: &mut [f64]) {
        j.copy_from_slice(&[2.0 * x[0], -1.0, 0.0, -1.0]);
    }
    HsProblem {
        kind: ProblemKind::Mixed,
        num_eq: 1,
        num_ineq: 1,
        x0: vec![1.0, 1.0],
        x0_feasible: false,
        x_star: Some(vec![0.0, -0.5]),
        objective: sum_of_squares,
        gradient: sum_of_squares_gradient,
        constraints: c,
        constraint_jacobian: j,
        notes: "Mixed: x2 = x1^2 (so x2 >= 0) and x2 <= -1. Least squared violation at \
                (0, -0.5), 0.5 on each row.",
        ..base(1006, "parabola_below_axis", 2)
    }
}
