//! HS11-HS20 (two variables).

use super::{INF, base, rosenbrock, rosenbrock_gradient};
use crate::{HsProblem, ProblemKind};

pub(super) fn all() -> Vec<HsProblem> {
    vec![hs11(), hs12(), hs13(), hs14(), hs15(), hs16(), hs17(), hs18(), hs19(), hs20()]
}

/// `x1*` of HS11: the real root of `2 t^3 + t - 5 = 0` (stationarity of `(t - 5)^2 + t^4`, the
/// objective on the active constraint `x2 = t^2`), by Newton's method from `t = 1.2`.
fn hs11_x1() -> f64 {
    let mut t = 1.2f64;
    for _ in 0..60 {
        t -= (2.0 * t * t * t + t - 5.0) / (6.0 * t * t + 1.0);
    }
    t
}

/// HS11: min `(x1 - 5)^2 + x2^2 - 25` s.t. `-x1^2 + x2 >= 0`; `x0 = (4.9, 0.1)`,
/// `f* = -8.498464223`.
fn hs11() -> HsProblem {
    fn f(x: &[f64]) -> f64 {
        (x[0] - 5.0).powi(2) + x[1] * x[1] - 25.0
    }
    fn g(x: &[f64], g: &mut [f64]) {
        g[0] = 2.0 * (x[0] - 5.0);
        g[1] = 2.0 * x[1];
    }
    fn c(x: &[f64], c: &mut [f64]) {
        c[0] = -x[0] * x[0] + x[1];
    }
    fn j(x: &[f64], j: &mut [f64]) {
        j.copy_from_slice(&[-2.0 * x[0], 1.0]);
    }
    let t = hs11_x1();
    HsProblem {
        kind: ProblemKind::Inequality,
        num_ineq: 1,
        x0: vec![4.9, 0.1],
        x0_feasible: false,
        f_star: -8.498464223,
        x_star: Some(vec![t, t * t]),
        objective: f,
        gradient: g,
        constraints: c,
        constraint_jacobian: j,
        notes: "x0 infeasible. x* = (t, t^2) with t the real root of 2t^3 + t - 5 = 0 \
                (t = 1.2347728...). The closed form x1* = (a - 1/a)/sqrt 6 holds with \
                a = (7.5 sqrt 6 + sqrt 338.5)^(1/3); the copy in TOMLAB's transcription, without \
                the cube root, gives x1 = 15 and is wrong. f(x*) = -8.49846422315 agrees \
                with the published f*.",
        ..base(11, "HS11", 2)
    }
}

/// HS12: min `0.5 x1^2 + x2^2 - x1 x2 - 7 x1 - 7 x2` s.t. `25 - 4 x1^2 - x2^2 >= 0`;
/// `x0 = (0, 0)`, `x* = (2, 3)`, `f* = -30`.
fn hs12() -> HsProblem {
    fn f(x: &[f64]) -> f64 {
        0.5 * x[0] * x[0] + x[1] * x[1] - x[0] * x[1] - 7.0 * x[0] - 7.0 * x[1]
    }
    fn g(x: &[f64], g: &mut [f64]) {
        g[0] = x[0] - x[1] - 7.0;
        g[1] = 2.0 * x[1] - x[0] - 7.0;
    }
    fn c(x: &[f64], c: &mut [f64]) {
        c[0] = 25.0 - 4.0 * x[0] * x[0] - x[1] * x[1];
    }
    fn j(x: &[f64], j: &mut [f64]) {
        j.copy_from_slice(&[-8.0 * x[0], -2.0 * x[1]]);
    }
    HsProblem {
        kind: ProblemKind::Inequality,
        num_ineq: 1,
        x0: vec![0.0, 0.0],
        f_star: -30.0,
        x_star: Some(vec![2.0, 3.0]),
        objective: f,
        gradient: g,
        constraints: c,
        constraint_jacobian: j,
        notes: "x0 feasible. f*, x* exact as published.",
        ..base(12, "HS12", 2)
    }
}

/// HS13: min `(x1 - 2)^2 + x2^2` s.t. `(1 - x1)^3 - x2 >= 0`, `x1, x2 >= 0`; `x0 = (-2, -2)`,
/// `x* = (1, 0)`, `f* = 1`.
fn hs13() -> HsProblem {
    fn f(x: &[f64]) -> f64 {
        (x[0] - 2.0).powi(2) + x[1] * x[1]
    }
    fn g(x: &[f64], g: &mut [f64]) {
        g[0] = 2.0 * (x[0] - 2.0);
        g[1] = 2.0 * x[1];
    }
    fn c(x: &[f64], c: &mut [f64]) {
        c[0] = (1.0 - x[0]).powi(3) - x[1];
    }
    fn j(x: &[f64], j: &mut [f64]) {
        j.copy_from_slice(&[-3.0 * (1.0 - x[0]).powi(2), -1.0]);
    }
    HsProblem {
        kind: ProblemKind::Inequality,
        num_ineq: 1,
        lower: vec![0.0, 0.0],
        x0: vec![-2.0, -2.0],
        x0_feasible: false,
        f_star: 1.0,
        x_star: Some(vec![1.0, 0.0]),
        objective: f,
        gradient: g,
        constraints: c,
        constraint_jacobian: j,
        notes: "x0 violates the bounds. f* = 1 and x* = (1, 0) are exact, but x* is a cusp where \
                no constraint qualification holds (no KKT multipliers exist). Because the \
                constraint is cubic, a violation tolerance d admits x1 = 1 + d^(1/3), x2 = 0 with \
                f = (1 - d^(1/3))^2: for d = 1e-6 that is f = 0.9801, 2% below f*. A solver that \
                meets 'violation <= 1e-6' may therefore legitimately report f < f* here.",
        ..base(13, "HS13", 2)
    }
}

/// HS14: min `(x1 - 2)^2 + (x2 - 1)^2` s.t. `x1 - 2 x2 + 1 = 0`, `-x1^2/4 - x2^2 + 1 >= 0`;
/// `x0 = (2, 2)`, `x* = ((sqrt 7 - 1)/2, (sqrt 7 + 1)/4)`, `f* = 9 - 23 sqrt(7)/8`.
fn hs14() -> HsProblem {
    fn f(x: &[f64]) -> f64 {
        (x[0] - 2.0).powi(2) + (x[1] - 1.0).powi(2)
    }
    fn g(x: &[f64], g: &mut [f64]) {
        g[0] = 2.0 * (x[0] - 2.0);
        g[1] = 2.0 * (x[1] - 1.0);
    }
    fn c(x: &[f64], c: &mut [f64]) {
        c[0] = x[0] - 2.0 * x[1] + 1.0;
        c[1] = -0.25 * x[0] * x[0] - x[1] * x[1] + 1.0;
    }
    fn j(x: &[f64], j: &mut [f64]) {
        j.copy_from_slice(&[1.0, -2.0, -0.5 * x[0], -2.0 * x[1]]);
    }
    let r7 = 7.0f64.sqrt();
    HsProblem {
        kind: ProblemKind::Mixed,
        num_eq: 1,
        num_ineq: 1,
        x0: vec![2.0, 2.0],
        x0_feasible: false,
        f_star: 9.0 - 23.0 * r7 / 8.0,
        x_star: Some(vec![0.5 * (r7 - 1.0), 0.25 * (r7 + 1.0)]),
        objective: f,
        gradient: g,
        constraints: c,
        constraint_jacobian: j,
        notes: "x0 infeasible. f*, x* exact (closed forms) as published. The book lists the \
                inequality first; here the equality comes first.",
        ..base(14, "HS14", 2)
    }
}

/// HS15: min Rosenbrock s.t. `x1 x2 - 1 >= 0`, `x1 + x2^2 >= 0`, `x1 <= 0.5`; `x0 = (-2, 1)`,
/// `x* = (0.5, 2)`, `f* = 306.5`.
fn hs15() -> HsProblem {
    fn c(x: &[f64], c: &mut [f64]) {
        c[0] = x[0] * x[1] - 1.0;
        c[1] = x[0] + x[1] * x[1];
    }
    fn j(x: &[f64], j: &mut [f64]) {
        j.copy_from_slice(&[x[1], x[0], 1.0, 2.0 * x[1]]);
    }
    HsProblem {
        kind: ProblemKind::Inequality,
        num_ineq: 2,
        upper: vec![0.5, INF],
        x0: vec![-2.0, 1.0],
        x0_feasible: false,
        f_star: 306.5,
        x_star: Some(vec![0.5, 2.0]),
        objective: rosenbrock,
        gradient: rosenbrock_gradient,
        constraints: c,
        constraint_jacobian: j,
        notes: "x0 infeasible. f*, x* exact as published.",
        ..base(15, "HS15", 2)
    }
}

/// HS16: min Rosenbrock s.t. `x1 + x2^2 >= 0`, `x1^2 + x2 >= 0`, `-0.5 <= x1 <= 0.5`,
/// `x2 <= 1`; `x0 = (-2, 1)`, `x* = (0.5, 0.25)`, `f* = 0.25`.
fn hs16() -> HsProblem {
    fn c(x: &[f64], c: &mut [f64]) {
        c[0] = x[0] + x[1] * x[1];
        c[1] = x[0] * x[0] + x[1];
    }
    fn j(x: &[f64], j: &mut [f64]) {
        j.copy_from_slice(&[1.0, 2.0 * x[1], 2.0 * x[0], 1.0]);
    }
    HsProblem {
        kind: ProblemKind::Inequality,
        num_ineq: 2,
        lower: vec![-0.5, -INF],
        upper: vec![0.5, 1.0],
        x0: vec![-2.0, 1.0],
        x0_feasible: false,
        f_star: 0.25,
        x_star: Some(vec![0.5, 0.25]),
        objective: rosenbrock,
        gradient: rosenbrock_gradient,
        constraints: c,
        constraint_jacobian: j,
        notes: "x0 violates the bound x1 >= -0.5. f*, x* exact as published. Another local \
                minimum is x = (-0.5, sqrt(1/2)), f = 23.1447 (where scipy's SLSQP stops from \
                x0).",
        ..base(16, "HS16", 2)
    }
}

/// HS17: min Rosenbrock s.t. `x2^2 - x1 >= 0`, `x1^2 - x2 >= 0`, `-0.5 <= x1 <= 0.5`,
/// `x2 <= 1`; `x0 = (-2, 1)`, `x* = (0, 0)`, `f* = 1`.
fn hs17() -> HsProblem {
    fn c(x: &[f64], c: &mut [f64]) {
        c[0] = x[1] * x[1] - x[0];
        c[1] = x[0] * x[0] - x[1];
    }
    fn j(x: &[f64], j: &mut [f64]) {
        j.copy_from_slice(&[-1.0, 2.0 * x[1], 2.0 * x[0], -1.0]);
    }
    HsProblem {
        kind: ProblemKind::Inequality,
        num_ineq: 2,
        lower: vec![-0.5, -INF],
        upper: vec![0.5, 1.0],
        x0: vec![-2.0, 1.0],
        x0_feasible: false,
        f_star: 1.0,
        x_star: Some(vec![0.0, 0.0]),
        objective: rosenbrock,
        gradient: rosenbrock_gradient,
        constraints: c,
        constraint_jacobian: j,
        notes: "x0 violates the bound x1 >= -0.5. f*, x* exact as published.",
        ..base(17, "HS17", 2)
    }
}

/// HS18: min `0.01 x1^2 + x2^2` s.t. `x1 x2 - 25 >= 0`, `x1^2 + x2^2 - 25 >= 0`,
/// `2 <= x1 <= 50`, `0 <= x2 <= 50`; `x0 = (2, 2)`, `x* = (sqrt 250, sqrt 2.5)`, `f* = 5`.
fn hs18() -> HsProblem {
    fn f(x: &[f64]) -> f64 {
        0.01 * x[0] * x[0] + x[1] * x[1]
    }
    fn g(x: &[f64], g: &mut [f64]) {
        g[0] = 0.02 * x[0];
        g[1] = 2.0 * x[1];
    }
    fn c(x: &[f64], c: &mut [f64]) {
        c[0] = x[0] * x[1] - 25.0;
        c[1] = x[0] * x[0] + x[1] * x[1] - 25.0;
    }
    fn j(x: &[f64], j: &mut [f64]) {
        j.copy_from_slice(&[x[1], x[0], 2.0 * x[0], 2.0 * x[1]]);
    }
    HsProblem {
        kind: ProblemKind::Inequality,
        num_ineq: 2,
        lower: vec![2.0, 0.0],
        upper: vec![50.0, 50.0],
        x0: vec![2.0, 2.0],
        x0_feasible: false,
        f_star: 5.0,
        x_star: Some(vec![250.0f64.sqrt(), 2.5f64.sqrt()]),
        objective: f,
        gradient: g,
        constraints: c,
        constraint_jacobian: j,
        notes: "x0 infeasible. f*, x* exact as published.",
        ..base(18, "HS18", 2)
    }
}

/// HS19: min `(x1 - 10)^3 + (x2 - 20)^3` s.t. `(x1 - 5)^2 + (x2 - 5)^2 - 100 >= 0`,
/// `-(x2 - 5)^2 - (x1 - 6)^2 + 82.81 >= 0`, `13 <= x1 <= 100`, `0 <= x2 <= 100`;
/// `x0 = (20.1, 5.84)`, `x* = (14.095, 0.84296079)`, `f* = -6961.81381`.
fn hs19() -> HsProblem {
    fn f(x: &[f64]) -> f64 {
        (x[0] - 10.0).powi(3) + (x[1] - 20.0).powi(3)
    }
    fn g(x: &[f64], g: &mut [f64]) {
        g[0] = 3.0 * (x[0] - 10.0).powi(2);
        g[1] = 3.0 * (x[1] - 20.0).powi(2);
    }
    fn c(x: &[f64], c: &mut [f64]) {
        c[0] = (x[0] - 5.0).powi(2) + (x[1] - 5.0).powi(2) - 100.0;
        c[1] = -(x[1] - 5.0).powi(2) - (x[0] - 6.0).powi(2) + 82.81;
    }
    fn j(x: &[f64], j: &mut [f64]) {
        j.copy_from_slice(&[
            2.0 * (x[0] - 5.0),
            2.0 * (x[1] - 5.0),
            -2.0 * (x[0] - 6.0),
            -2.0 * (x[1] - 5.0),
        ]);
    }
    HsProblem {
        kind: ProblemKind::Inequality,
        num_ineq: 2,
        lower: vec![13.0, 0.0],
        upper: vec![100.0, 100.0],
        x0: vec![20.1, 5.84],
        x0_feasible: false,
        f_star: -6961.81381,
        x_star: Some(vec![14.095, 5.0 - (100.0f64 - 9.095 * 9.095).sqrt()]),
        objective: f,
        gradient: g,
        constraints: c,
        constraint_jacobian: j,
        notes: "x0 violates the second constraint (-115.7). Both constraints are active at x*: \
                x1* = 14.095 exactly, x2* = 5 - sqrt(100 - 9.095^2) = 0.842960789 (published \
                0.84296079). f(x*) = -6961.8138755 (recomputed), published -6961.81381 agrees to \
                the 9 digits given.",
        ..base(19, "HS19", 2)
    }
}

/// HS20: min Rosenbrock s.t. `x1 + x2^2 >= 0`, `x1^2 + x2 >= 0`, `x1^2 + x2^2 - 1 >= 0`,
/// `-0.5 <= x1 <= 0.5`; `x0 = (-2, 1)`, `x* = (0.5, sqrt(3)/2)`, `f* = 81.5 - 25 sqrt 3`.
fn hs20() -> HsProblem {
    fn c(x: &[f64], c: &mut [f64]) {
        c[0] = x[0] + x[1] * x[1];
        c[1] = x[0] * x[0] + x[1];
        c[2] = x[0] * x[0] + x[1] * x[1] - 1.0;
    }
    fn j(x: &[f64], j: &mut [f64]) {
        j.copy_from_slice(&[1.0, 2.0 * x[1], 2.0 * x[0], 1.0, 2.0 * x[0], 2.0 * x[1]]);
    }
    let r3 = 3.0f64.sqrt();
    HsProblem {
        kind: ProblemKind::Inequality,
        num_ineq: 3,
        lower: vec![-0.5, -INF],
        upper: vec![0.5, INF],
        x0: vec![-2.0, 1.0],
        x0_feasible: false,
        f_star: 81.5 - 25.0 * r3,
        x_star: Some(vec![0.5, 0.5 * r3]),
        objective: rosenbrock,
        gradient: rosenbrock_gradient,
        constraints: c,
        constraint_jacobian: j,
        notes: "x0 violates the bound x1 >= -0.5. f*, x* exact as published. Another local \
                minimum is x = (-0.5, sqrt(3)/2), f = 40.1987 (where scipy's SLSQP stops from \
                x0).",
        ..base(20, "HS20", 2)
    }
}
