//! Feasible problems whose linearised constraints are inconsistent at `x0` (numbers 2001, 2002).

use crate::problems::base;
use crate::{HsProblem, ProblemKind};

/// The hard-linearisation problems.
pub(crate) fn all() -> Vec<HsProblem> {
    vec![stationary_equality_at_start(), parabola_band()]
}

/// 2001: min `(x1 - 2)^2 + (x2 - 1)^2` s.t. `x1^2 - 1 = 0`; `x0 = (0, 0)`.
///
/// At `x0` the constraint is -1 and its gradient is 0, so the linearisation `-1 + 0 d = 0` has
/// no solution. The feasible set is `x1 = +-1`; the solution is `x* = (1, 1)`, `f* = 1` (the
/// other branch gives 9).
fn stationary_equality_at_start() -> HsProblem {
    fn f(x: &[f64]) -> f64 {
        (x[0] - 2.0).powi(2) + (x[1] - 1.0).powi(2)
    }
    fn g(x: &[f64], g: &mut [f64]) {
        g.copy_from_slice(&[2.0 * (x[0] - 2.0), 2.0 * (x[1] - 1.0)]);
    }
    fn c(x: &[f64], c: &mut [f64]) {
        c[0] = x[0] * x[0] - 1.0;
    }
    fn j(x: &[f64], j: &mut [f64]) {
        j.copy_from_slice(&[2.0 * x[0], 0.0]);
    }
    HsProblem {
        kind: ProblemKind::Equality,
        num_eq: 1,
        x0: vec![0.0, 0.0],
        x0_feasible: false,
        f_star: 1.0,
        x_star: Some(vec![1.0, 1.0]),
        objective: f,
        gradient: g,
        constraints: c,
        constraint_jacobian: j,
        notes: "Linearisation at x0 inconsistent (zero constraint gradient). Solution (1, 1), \
                f* = 1, exact; the local minimum (-1, 1) has f = 9.",
        ..base(2001, "stationary_equality_at_start", 2)
    }
}

/// 2002: min `x1^2 + x2^2` s.t. `x2 - x1^2 >= 0`, `2 x1^2 - x2 - 0.5 >= 0`; `x0 = (0, -1)`.
///
/// At `x0` the linearisations read `-1 + d2 >= 0` and `0.5 - d2 >= 0` (both gradients have a
/// zero first component), which contradict. The feasible set is
/// `x1^2 <= x2 <= 2 x1^2 - 0.5`, non-empty for `x1^2 >= 1/2`; with `u = x1^2` the least `f` is
/// `u + u^2` at `u = 1/2`, `x2 = 1/2`: `x* = (sqrt(1/2), 1/2)` (or its mirror), `f* = 3/4`,
/// both constraints active.
fn parabola_band() -> HsProblem {
    fn f(x: &[f64]) -> f64 {
        x[0] * x[0] + x[1] * x[1]
    }
    fn g(x: &[f64], g: &mut [f64]) {
        g.copy_from_slice(&[2.0 * x[0], 2.0 * x[1]]);
    }
    fn c(x: &[f64], c: &mut [f64]) {
        c[0] = x[1] - x[0] * x[0];
        c[1] = 2.0 * x[0] * x[0] - x[1] - 0.5;
    }
    fn j(x: &[f64], j: &mut [f64]) {
        j.copy_from_slice(&[-2.0 * x[0], 1.0, 4.0 * x[0], -1.0]);
    }
    HsProblem {
        kind: ProblemKind::Inequality,
        num_ineq: 2,
        x0: vec![0.0, -1.0],
        x0_feasible: false,
        f_star: 0.75,
        x_star: Some(vec![0.5f64.sqrt(), 0.5]),
        objective: f,
        gradient: g,
        constraints: c,
        constraint_jacobian: j,
        notes: "Linearisation at x0 inconsistent (d2 >= 1 and d2 <= 0.5). Solution \
                (+-sqrt(1/2), 1/2), f* = 3/4, exact, both constraints active.",
        ..base(2002, "parabola_band", 2)
    }
}
