//! HS1-HS7 and HS10 (two variables).

use super::{INF, base, no_constraints, rosenbrock, rosenbrock_gradient};
use crate::{HsProblem, ProblemKind};

pub(super) fn all() -> Vec<HsProblem> {
    vec![hs1(), hs2(), hs3(), hs4(), hs5(), hs6(), hs7(), hs10()]
}

/// HS1: min `100 (x2 - x1^2)^2 + (1 - x1)^2` s.t. `x2 >= -1.5`; `x0 = (-2, 1)`,
/// `x* = (1, 1)`, `f* = 0`.
fn hs1() -> HsProblem {
    HsProblem {
        kind: ProblemKind::BoundOnly,
        lower: vec![-INF, -1.5],
        x0: vec![-2.0, 1.0],
        f_star: 0.0,
        x_star: Some(vec![1.0, 1.0]),
        objective: rosenbrock,
        gradient: rosenbrock_gradient,
        constraints: no_constraints,
        constraint_jacobian: no_constraints,
        notes: "x0 feasible. f*, x* exact as published.",
        ..base(1, "HS1", 2)
    }
}

/// The root `x1*` of HS2: the real root of `400 t^3 - 598 t - 2 = 0` (stationarity of the
/// objective on `x2 = 1.5`), by the trigonometric formula for a cubic:
/// `2 a cos(arccos(1 / (400 a^3)) / 3)` with `a = sqrt(598 / 1200)`.
fn hs2_x1() -> f64 {
    let a = (598.0f64 / 1200.0).sqrt();
    2.0 * a * ((1.0 / (400.0 * a * a * a)).acos() / 3.0).cos()
}

/// HS2: min `100 (x2 - x1^2)^2 + (1 - x1)^2` s.t. `x2 >= 1.5`; `x0 = (-2, 1)`,
/// `x* = (1.2243707..., 1.5)`, `f* = 0.0504261879`.
fn hs2() -> HsProblem {
    HsProblem {
        kind: ProblemKind::BoundOnly,
        lower: vec![-INF, 1.5],
        x0: vec![-2.0, 1.0],
        x0_feasible: false,
        f_star: 0.0504261879,
        x_star: Some(vec![hs2_x1(), 1.5]),
        objective: rosenbrock,
        gradient: rosenbrock_gradient,
        constraints: no_constraints,
        constraint_jacobian: no_constraints,
        notes: "x0 violates the bound x2 >= 1.5. x1* = 1.2243707487 is the real root of \
                400 t^3 - 598 t - 2 = 0 (computed in closed form); f(x*) = 0.05042618789 agrees \
                with the published f*. \
                From x0 a solver may stop at the other local minimum x = (-1.2210, 1.5), \
                f = 4.9412.",
        ..base(2, "HS2", 2)
    }
}

/// HS3: min `x2 + 1e-5 (x2 - x1)^2` s.t. `x2 >= 0`; `x0 = (10, 1)`, `x* = (0, 0)`, `f* = 0`.
fn hs3() -> HsProblem {
    fn f(x: &[f64]) -> f64 {
        x[1] + 1e-5 * (x[1] - x[0]).powi(2)
    }
    fn g(x: &[f64], g: &mut [f64]) {
        g[0] = -2e-5 * (x[1] - x[0]);
        g[1] = 1.0 + 2e-5 * (x[1] - x[0]);
    }
    HsProblem {
        kind: ProblemKind::BoundOnly,
        lower: vec![-INF, 0.0],
        x0: vec![10.0, 1.0],
        f_star: 0.0,
        x_star: Some(vec![0.0, 0.0]),
        objective: f,
        gradient: g,
        constraints: no_constraints,
        constraint_jacobian: no_constraints,
        notes: "x0 feasible. f*, x* exact as published.",
        ..base(3, "HS3", 2)
    }
}

/// HS4: min `(x1 + 1)^3 / 3 + x2` s.t. `x1 >= 1`, `x2 >= 0`; `x0 = (1.125, 0.125)`,
/// `x* = (1, 0)`, `f* = 8/3`.
fn hs4() -> HsProblem {
    fn f(x: &[f64]) -> f64 {
        (x[0] + 1.0).powi(3) / 3.0 + x[1]
    }
    fn g(x: &[f64], g: &mut [f64]) {
        g[0] = (x[0] + 1.0).powi(2);
        g[1] = 1.0;
    }
    HsProblem {
        kind: ProblemKind::BoundOnly,
        lower: vec![1.0, 0.0],
        x0: vec![1.125, 0.125],
        f_star: 8.0 / 3.0,
        x_star: Some(vec![1.0, 0.0]),
        objective: f,
        gradient: g,
        constraints: no_constraints,
        constraint_jacobian: no_constraints,
        notes: "x0 feasible. f* = 8/3, x* exact as published.",
        ..base(4, "HS4", 2)
    }
}

/// HS5: min `sin(x1 + x2) + (x1 - x2)^2 - 1.5 x1 + 2.5 x2 + 1` s.t. `-1.5 <= x1 <= 4`,
/// `-3 <= x2 <= 3`; `x0 = (0, 0)`, `x* = (1/2 - pi/3, -1/2 - pi/3)`, `f* = -sqrt(3)/2 - pi/3`.
fn hs5() -> HsProblem {
    fn f(x: &[f64]) -> f64 {
        (x[0] + x[1]).sin() + (x[0] - x[1]).powi(2) - 1.5 * x[0] + 2.5 * x[1] + 1.0
    }
    fn g(x: &[f64], g: &mut [f64]) {
        let c = (x[0] + x[1]).cos();
        g[0] = c + 2.0 * (x[0] - x[1]) - 1.5;
        g[1] = c - 2.0 * (x[0] - x[1]) + 2.5;
    }
    let third_pi = std::f64::consts::FRAC_PI_3;
    HsProblem {
        kind: ProblemKind::BoundOnly,
        lower: vec![-1.5, -3.0],
        upper: vec![4.0, 3.0],
        x0: vec![0.0, 0.0],
        f_star: -(3.0f64.sqrt()) / 2.0 - third_pi,
        x_star: Some(vec![0.5 - third_pi, -0.5 - third_pi]),
        objective: f,
        gradient: g,
        constraints: no_constraints,
        constraint_jacobian: no_constraints,
        notes: "x0 feasible. f*, x* exact (closed forms) as published.",
        ..base(5, "HS5", 2)
    }
}

/// HS6: min `(1 - x1)^2` s.t. `10 (x2 - x1^2) = 0`; `x0 = (-1.2, 1)`, `x* = (1, 1)`, `f* = 0`.
fn hs6() -> HsProblem {
    fn f(x: &[f64]) -> f64 {
        (1.0 - x[0]).powi(2)
    }
    fn g(x: &[f64], g: &mut [f64]) {
        g[0] = -2.0 * (1.0 - x[0]);
        g[1] = 0.0;
    }
    fn c(x: &[f64], c: &mut [f64]) {
        c[0] = 10.0 * (x[1] - x[0] * x[0]);
    }
    fn j(x: &[f64], j: &mut [f64]) {
        j.copy_from_slice(&[-20.0 * x[0], 10.0]);
    }
    HsProblem {
        kind: ProblemKind::Equality,
        num_eq: 1,
        x0: vec![-1.2, 1.0],
        x0_feasible: false,
        f_star: 0.0,
        x_star: Some(vec![1.0, 1.0]),
        objective: f,
        gradient: g,
        constraints: c,
        constraint_jacobian: j,
        notes: "x0 infeasible (c = -4.4). f*, x* exact as published.",
        ..base(6, "HS6", 2)
    }
}

/// HS7: min `ln(1 + x1^2) - x2` s.t. `(1 + x1^2)^2 + x2^2 - 4 = 0`; `x0 = (2, 2)`,
/// `x* = (0, sqrt 3)`, `f* = -sqrt 3`.
fn hs7() -> HsProblem {
    fn f(x: &[f64]) -> f64 {
        (1.0 + x[0] * x[0]).ln() - x[1]
    }
    fn g(x: &[f64], g: &mut [f64]) {
        g[0] = 2.0 * x[0] / (1.0 + x[0] * x[0]);
        g[1] = -1.0;
    }
    fn c(x: &[f64], c: &mut [f64]) {
        c[0] = (1.0 + x[0] * x[0]).powi(2) + x[1] * x[1] - 4.0;
    }
    fn j(x: &[f64], j: &mut [f64]) {
        j.copy_from_slice(&[4.0 * x[0] * (1.0 + x[0] * x[0]), 2.0 * x[1]]);
    }
    let r3 = 3.0f64.sqrt();
    HsProblem {
        kind: ProblemKind::Equality,
        num_eq: 1,
        x0: vec![2.0, 2.0],
        x0_feasible: false,
        f_star: -r3,
        x_star: Some(vec![0.0, r3]),
        objective: f,
        gradient: g,
        constraints: c,
        constraint_jacobian: j,
        notes: "x0 infeasible. f* = -sqrt(3), x* exact as published.",
        ..base(7, "HS7", 2)
    }
}

/// HS10: min `x1 - x2` s.t. `-3 x1^2 + 2 x1 x2 - x2^2 + 1 >= 0`; `x0 = (-10, 10)`,
/// `x* = (0, 1)`, `f* = -1`.
fn hs10() -> HsProblem {
    fn f(x: &[f64]) -> f64 {
        x[0] - x[1]
    }
    fn g(_: &[f64], g: &mut [f64]) {
        g.copy_from_slice(&[1.0, -1.0]);
    }
    fn c(x: &[f64], c: &mut [f64]) {
        c[0] = -3.0 * x[0] * x[0] + 2.0 * x[0] * x[1] - x[1] * x[1] + 1.0;
    }
    fn j(x: &[f64], j: &mut [f64]) {
        j.copy_from_slice(&[-6.0 * x[0] + 2.0 * x[1], 2.0 * x[0] - 2.0 * x[1]]);
    }
    HsProblem {
        kind: ProblemKind::Inequality,
        num_ineq: 1,
        x0: vec![-10.0, 10.0],
        x0_feasible: false,
        f_star: -1.0,
        x_star: Some(vec![0.0, 1.0]),
        objective: f,
        gradient: g,
        constraints: c,
        constraint_jacobian: j,
        notes: "x0 infeasible. f*, x* exact as published.",
        ..base(10, "HS10", 2)
    }
}
