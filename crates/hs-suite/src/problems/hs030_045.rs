//! HS30-HS35, HS38-HS40, HS42, HS43 and HS45 (three to five variables).

use super::{INF, base, no_constraints, product_except};
use crate::{HsProblem, ProblemKind};

pub(super) fn all() -> Vec<HsProblem> {
    vec![
        hs30(),
        hs31(),
        hs32(),
        hs33(),
        hs34(),
        hs35(),
        hs38(),
        hs39(),
        hs40(),
        hs42(),
        hs43(),
        hs45(),
    ]
}

/// HS30: min `x1^2 + x2^2 + x3^2` s.t. `x1^2 + x2^2 - 1 >= 0`, `1 <= x1 <= 10`,
/// `-10 <= x2, x3 <= 10`; `x0 = (1, 1, 1)`, `x* = (1, 0, 0)`, `f* = 1`.
fn hs30() -> HsProblem {
    fn f(x: &[f64]) -> f64 {
        x[0] * x[0] + x[1] * x[1] + x[2] * x[2]
    }
    fn g(x: &[f64], g: &mut [f64]) {
        g.copy_from_slice(&[2.0 * x[0], 2.0 * x[1], 2.0 * x[2]]);
    }
    fn c(x: &[f64], c: &mut [f64]) {
        c[0] = x[0] * x[0] + x[1] * x[1] - 1.0;
    }
    fn j(x: &[f64], j: &mut [f64]) {
        j.copy_from_slice(&[2.0 * x[0], 2.0 * x[1], 0.0]);
    }
    HsProblem {
        kind: ProblemKind::Inequality,
        num_ineq: 1,
        lower: vec![1.0, -10.0, -10.0],
        upper: vec![10.0, 10.0, 10.0],
        x0: vec![1.0, 1.0, 1.0],
        f_star: 1.0,
        x_star: Some(vec![1.0, 0.0, 0.0]),
        objective: f,
        gradient: g,
        constraints: c,
        constraint_jacobian: j,
        notes: "x0 feasible. f*, x* exact as published.",
        ..base(30, "HS30", 3)
    }
}

/// HS31: min `9 x1^2 + x2^2 + 9 x3^2` s.t. `x1 x2 - 1 >= 0`, `-10 <= x1 <= 10`,
/// `1 <= x2 <= 10`, `-10 <= x3 <= 1`; `x0 = (1, 1, 1)`, `x* = (1/sqrt 3, sqrt 3, 0)`, `f* = 6`.
fn hs31() -> HsProblem {
    fn f(x: &[f64]) -> f64 {
        9.0 * x[0] * x[0] + x[1] * x[1] + 9.0 * x[2] * x[2]
    }
    fn g(x: &[f64], g: &mut [f64]) {
        g.copy_from_slice(&[18.0 * x[0], 2.0 * x[1], 18.0 * x[2]]);
    }
    fn c(x: &[f64], c: &mut [f64]) {
        c[0] = x[0] * x[1] - 1.0;
    }
    fn j(x: &[f64], j: &mut [f64]) {
        j.copy_from_slice(&[x[1], x[0], 0.0]);
    }
    let r3 = 3.0f64.sqrt();
    HsProblem {
        kind: ProblemKind::Inequality,
        num_ineq: 1,
        lower: vec![-10.0, 1.0, -10.0],
        upper: vec![10.0, 10.0, 1.0],
        x0: vec![1.0, 1.0, 1.0],
        f_star: 6.0,
        x_star: Some(vec![1.0 / r3, r3, 0.0]),
        objective: f,
        gradient: g,
        constraints: c,
        constraint_jacobian: j,
        notes: "x0 feasible (x1 x2 - 1 = 0). f*, x* exact as published.",
        ..base(31, "HS31", 3)
    }
}

/// HS32: min `(x1 + 3 x2 + x3)^2 + 4 (x1 - x2)^2` s.t. `1 - x1 - x2 - x3 = 0`,
/// `6 x2 + 4 x3 - x1^3 - 3 >= 0`, `xi >= 0`; `x0 = (0.1, 0.7, 0.2)`, `x* = (0, 0, 1)`, `f* = 1`.
fn hs32() -> HsProblem {
    fn f(x: &[f64]) -> f64 {
        (x[0] + 3.0 * x[1] + x[2]).powi(2) + 4.0 * (x[0] - x[1]).powi(2)
    }
    fn g(x: &[f64], g: &mut [f64]) {
        let s = 2.0 * (x[0] + 3.0 * x[1] + x[2]);
        let d = 8.0 * (x[0] - x[1]);
        g.copy_from_slice(&[s + d, 3.0 * s - d, s]);
    }
    fn c(x: &[f64], c: &mut [f64]) {
        c[0] = 1.0 - x[0] - x[1] - x[2];
        c[1] = 6.0 * x[1] + 4.0 * x[2] - x[0].powi(3) - 3.0;
    }
    fn j(x: &[f64], j: &mut [f64]) {
        j.copy_from_slice(&[-1.0, -1.0, -1.0, -3.0 * x[0] * x[0], 6.0, 4.0]);
    }
    HsProblem {
        kind: ProblemKind::Mixed,
        num_eq: 1,
        num_ineq: 1,
        lower: vec![0.0; 3],
        x0: vec![0.1, 0.7, 0.2],
        f_star: 1.0,
        x_star: Some(vec![0.0, 0.0, 1.0]),
        objective: f,
        gradient: g,
        constraints: c,
        constraint_jacobian: j,
        notes: "x0 feasible. f*, x* exact as published.",
        ..base(32, "HS32", 3)
    }
}

/// HS33: min `(x1 - 1)(x1 - 2)(x1 - 3) + x3` s.t. `x3^2 - x1^2 - x2^2 >= 0`,
/// `x1^2 + x2^2 + x3^2 - 4 >= 0`, `xi >= 0`, `x3 <= 5`; `x0 = (0, 0, 3)`,
/// `x* = (0, sqrt 2, sqrt 2)`, `f* = sqrt 2 - 6`.
fn hs33() -> HsProblem {
    fn f(x: &[f64]) -> f64 {
        (x[0] - 1.0) * (x[0] - 2.0) * (x[0] - 3.0) + x[2]
    }
    fn g(x: &[f64], g: &mut [f64]) {
        g.copy_from_slice(&[3.0 * x[0] * x[0] - 12.0 * x[0] + 11.0, 0.0, 1.0]);
    }
    fn c(x: &[f64], c: &mut [f64]) {
        c[0] = x[2] * x[2] - x[0] * x[0] - x[1] * x[1];
        c[1] = x[0] * x[0] + x[1] * x[1] + x[2] * x[2] - 4.0;
    }
    fn j(x: &[f64], j: &mut [f64]) {
        j.copy_from_slice(&[
            -2.0 * x[0],
            -2.0 * x[1],
            2.0 * x[2],
            2.0 * x[0],
            2.0 * x[1],
            2.0 * x[2],
        ]);
    }
    let r2 = std::f64::consts::SQRT_2;
    HsProblem {
        kind: ProblemKind::Inequality,
        num_ineq: 2,
        lower: vec![0.0; 3],
        upper: vec![INF, INF, 5.0],
        x0: vec![0.0, 0.0, 3.0],
        f_star: r2 - 6.0,
        x_star: Some(vec![0.0, r2, r2]),
        objective: f,
        gradient: g,
        constraints: c,
        constraint_jacobian: j,
        notes: "x0 feasible. f*, x* exact as published. x = (0, 0, 2), f = -4, is another local \
                minimum (where scipy's SLSQP stops from x0).",
        ..base(33, "HS33", 3)
    }
}

/// HS34: min `-x1` s.t. `x2 - exp(x1) >= 0`, `x3 - exp(x2) >= 0`, `0 <= x1, x2 <= 100`,
/// `0 <= x3 <= 10`; `x0 = (0, 1.05, 2.9)`, `x* = (ln ln 10, ln 10, 10)`, `f* = -ln ln 10`.
fn hs34() -> HsProblem {
    fn f(x: &[f64]) -> f64 {
        -x[0]
    }
    fn g(_: &[f64], g: &mut [f64]) {
        g.copy_from_slice(&[-1.0, 0.0, 0.0]);
    }
    fn c(x: &[f64], c: &mut [f64]) {
        c[0] = x[1] - x[0].exp();
        c[1] = x[2] - x[1].exp();
    }
    fn j(x: &[f64], j: &mut [f64]) {
        j.copy_from_slice(&[-x[0].exp(), 1.0, 0.0, 0.0, -x[1].exp(), 1.0]);
    }
    let ln10 = std::f64::consts::LN_10;
    HsProblem {
        kind: ProblemKind::Inequality,
        num_ineq: 2,
        lower: vec![0.0; 3],
        upper: vec![100.0, 100.0, 10.0],
        x0: vec![0.0, 1.05, 2.9],
        f_star: -ln10.ln(),
        x_star: Some(vec![ln10.ln(), ln10, 10.0]),
        objective: f,
        gradient: g,
        constraints: c,
        constraint_jacobian: j,
        notes: "x0 feasible. f*, x* exact (closed forms) as published.",
        ..base(34, "HS34", 3)
    }
}

/// HS35: min `9 - 8 x1 - 6 x2 - 4 x3 + 2 x1^2 + 2 x2^2 + x3^2 + 2 x1 x2 + 2 x1 x3` s.t.
/// `3 - x1 - x2 - 2 x3 >= 0`, `xi >= 0`; `x0 = (0.5, 0.5, 0.5)`, `x* = (4/3, 7/9, 4/9)`,
/// `f* = 1/9`.
fn hs35() -> HsProblem {
    fn f(x: &[f64]) -> f64 {
        9.0 - 8.0 * x[0] - 6.0 * x[1] - 4.0 * x[2]
            + 2.0 * x[0] * x[0]
            + 2.0 * x[1] * x[1]
            + x[2] * x[2]
            + 2.0 * x[0] * x[1]
            + 2.0 * x[0] * x[2]
    }
    fn g(x: &[f64], g: &mut [f64]) {
        g.copy_from_slice(&[
            -8.0 + 4.0 * x[0] + 2.0 * x[1] + 2.0 * x[2],
            -6.0 + 4.0 * x[1] + 2.0 * x[0],
            -4.0 + 2.0 * x[2] + 2.0 * x[0],
        ]);
    }
    fn c(x: &[f64], c: &mut [f64]) {
        c[0] = 3.0 - x[0] - x[1] - 2.0 * x[2];
    }
    fn j(_: &[f64], j: &mut [f64]) {
        j.copy_from_slice(&[-1.0, -1.0, -2.0]);
    }
    HsProblem {
        kind: ProblemKind::Inequality,
        num_ineq: 1,
        lower: vec![0.0; 3],
        x0: vec![0.5; 3],
        f_star: 1.0 / 9.0,
        x_star: Some(vec![4.0 / 3.0, 7.0 / 9.0, 4.0 / 9.0]),
        objective: f,
        gradient: g,
        constraints: c,
        constraint_jacobian: j,
        notes: "x0 feasible. f*, x* exact as published.",
        ..base(35, "HS35", 3)
    }
}

/// HS38 (Colville 4): min `100 (x2 - x1^2)^2 + (1 - x1)^2 + 90 (x4 - x3^2)^2 + (1 - x3)^2
/// + 10.1 ((x2 - 1)^2 + (x4 - 1)^2) + 19.8 (x2 - 1)(x4 - 1)` s.t. `-10 <= xi <= 10`;
/// `x0 = (-3, -1, -3, -1)`, `x* = (1, 1, 1, 1)`, `f* = 0`.
fn hs38() -> HsProblem {
    fn f(x: &[f64]) -> f64 {
        100.0 * (x[1] - x[0] * x[0]).powi(2)
            + (1.0 - x[0]).powi(2)
            + 90.0 * (x[3] - x[2] * x[2]).powi(2)
            + (1.0 - x[2]).powi(2)
            + 10.1 * ((x[1] - 1.0).powi(2) + (x[3] - 1.0).powi(2))
            + 19.8 * (x[1] - 1.0) * (x[3] - 1.0)
    }
    fn g(x: &[f64], g: &mut [f64]) {
        g[0] = -400.0 * x[0] * (x[1] - x[0] * x[0]) - 2.0 * (1.0 - x[0]);
        g[1] = 200.0 * (x[1] - x[0] * x[0]) + 20.2 * (x[1] - 1.0) + 19.8 * (x[3] - 1.0);
        g[2] = -360.0 * x[2] * (x[3] - x[2] * x[2]) - 2.0 * (1.0 - x[2]);
        g[3] = 180.0 * (x[3] - x[2] * x[2]) + 20.2 * (x[3] - 1.0) + 19.8 * (x[1] - 1.0);
    }
    HsProblem {
        kind: ProblemKind::BoundOnly,
        lower: vec![-10.0; 4],
        upper: vec![10.0; 4],
        x0: vec![-3.0, -1.0, -3.0, -1.0],
        f_star: 0.0,
        x_star: Some(vec![1.0; 4]),
        objective: f,
        gradient: g,
        constraints: no_constraints,
        constraint_jacobian: no_constraints,
        notes: "x0 feasible. f*, x* exact as published.",
        ..base(38, "HS38", 4)
    }
}

/// HS39: min `-x1` s.t. `x2 - x1^3 - x3^2 = 0`, `x1^2 - x2 - x4^2 = 0`; `x0 = (2, 2, 2, 2)`,
/// `x* = (1, 1, 0, 0)`, `f* = -1`.
fn hs39() -> HsProblem {
    fn f(x: &[f64]) -> f64 {
        -x[0]
    }
    fn g(_: &[f64], g: &mut [f64]) {
        g.copy_from_slice(&[-1.0, 0.0, 0.0, 0.0]);
    }
    fn c(x: &[f64], c: &mut [f64]) {
        c[0] = x[1] - x[0].powi(3) - x[2] * x[2];
        c[1] = x[0] * x[0] - x[1] - x[3] * x[3];
    }
    fn j(x: &[f64], j: &mut [f64]) {
        j.copy_from_slice(&[
            -3.0 * x[0] * x[0],
            1.0,
            -2.0 * x[2],
            0.0,
            2.0 * x[0],
            -1.0,
            0.0,
            -2.0 * x[3],
        ]);
    }
    HsProblem {
        kind: ProblemKind::Equality,
        num_eq: 2,
        x0: vec![2.0; 4],
        x0_feasible: false,
        f_star: -1.0,
        x_star: Some(vec![1.0, 1.0, 0.0, 0.0]),
        objective: f,
        gradient: g,
        constraints: c,
        constraint_jacobian: j,
        notes: "x0 infeasible. f*, x* exact as published.",
        ..base(39, "HS39", 4)
    }
}

/// HS40: min `-x1 x2 x3 x4` s.t. `x1^3 + x2^2 - 1 = 0`, `x1^2 x4 - x3 = 0`, `x4^2 - x2 = 0`;
/// `x0 = (0.8, 0.8, 0.8, 0.8)`, `x* = (2^(-1/3), 2^(-1/2), 2^(-11/12), 2^(-1/4))`, `f* = -0.25`.
fn hs40() -> HsProblem {
    fn f(x: &[f64]) -> f64 {
        -x[0] * x[1] * x[2] * x[3]
    }
    fn g(x: &[f64], g: &mut [f64]) {
        for (i, gi) in g.iter_mut().enumerate() {
            *gi = -product_except(x, i);
        }
    }
    fn c(x: &[f64], c: &mut [f64]) {
        c[0] = x[0].powi(3) + x[1] * x[1] - 1.0;
        c[1] = x[0] * x[0] * x[3] - x[2];
        c[2] = x[3] * x[3] - x[1];
    }
    fn j(x: &[f64], j: &mut [f64]) {
        j.copy_from_slice(&[
            3.0 * x[0] * x[0],
            2.0 * x[1],
            0.0,
            0.0,
            2.0 * x[0] * x[3],
            0.0,
            -1.0,
            x[0] * x[0],
            0.0,
            -1.0,
            0.0,
            2.0 * x[3],
        ]);
    }
    HsProblem {
        kind: ProblemKind::Equality,
        num_eq: 3,
        x0: vec![0.8; 4],
        x0_feasible: false,
        f_star: -0.25,
        x_star: Some(vec![
            2.0f64.powf(-1.0 / 3.0),
            2.0f64.powf(-0.5),
            2.0f64.powf(-11.0 / 12.0),
            2.0f64.powf(-0.25),
        ]),
        objective: f,
        gradient: g,
        constraints: c,
        constraint_jacobian: j,
        notes: "x0 infeasible. f*, x* exact (powers of 2) as published; a second minimum has \
                x3 and x4 negated.",
        ..base(40, "HS40", 4)
    }
}

/// HS42: min `(x1 - 1)^2 + (x2 - 2)^2 + (x3 - 3)^2 + (x4 - 4)^2` s.t. `x1 - 2 = 0`,
/// `x3^2 + x4^2 - 2 = 0`; `x0 = (1, 1, 1, 1)`, `x* = (2, 2, 0.6 sqrt 2, 0.8 sqrt 2)`,
/// `f* = 28 - 10 sqrt 2`.
fn hs42() -> HsProblem {
    fn f(x: &[f64]) -> f64 {
        (x[0] - 1.0).powi(2) + (x[1] - 2.0).powi(2) + (x[2] - 3.0).powi(2) + (x[3] - 4.0).powi(2)
    }
    fn g(x: &[f64], g: &mut [f64]) {
        g.copy_from_slice(&[
            2.0 * (x[0] - 1.0),
            2.0 * (x[1] - 2.0),
            2.0 * (x[2] - 3.0),
            2.0 * (x[3] - 4.0),
        ]);
    }
    fn c(x: &[f64], c: &mut [f64]) {
        c[0] = x[0] - 2.0;
        c[1] = x[2] * x[2] + x[3] * x[3] - 2.0;
    }
    fn j(x: &[f64], j: &mut [f64]) {
        j.copy_from_slice(&[1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 2.0 * x[2], 2.0 * x[3]]);
    }
    let r2 = std::f64::consts::SQRT_2;
    HsProblem {
        kind: ProblemKind::Equality,
        num_eq: 2,
        x0: vec![1.0; 4],
        x0_feasible: false,
        f_star: 28.0 - 10.0 * r2,
        x_star: Some(vec![2.0, 2.0, 0.6 * r2, 0.8 * r2]),
        objective: f,
        gradient: g,
        constraints: c,
        constraint_jacobian: j,
        notes: "x0 infeasible. f*, x* exact as published (x3* = 0.6 sqrt 2; a copy with \
                6 sqrt 2 is a known typo elsewhere).",
        ..base(42, "HS42", 4)
    }
}

/// HS43 (Rosen-Suzuki): min `x1^2 + x2^2 + 2 x3^2 + x4^2 - 5 x1 - 5 x2 - 21 x3 + 7 x4` s.t.
/// `8 - x1^2 - x2^2 - x3^2 - x4^2 - x1 + x2 - x3 + x4 >= 0`,
/// `10 - x1^2 - 2 x2^2 - x3^2 - 2 x4^2 + x1 + x4 >= 0`,
/// `5 - 2 x1^2 - x2^2 - x3^2 - 2 x1 + x2 + x4 >= 0`; `x0 = 0`, `x* = (0, 1, 2, -1)`, `f* = -44`.
fn hs43() -> HsProblem {
    fn f(x: &[f64]) -> f64 {
        x[0] * x[0] + x[1] * x[1] + 2.0 * x[2] * x[2] + x[3] * x[3]
            - 5.0 * x[0]
            - 5.0 * x[1]
            - 21.0 * x[2]
            + 7.0 * x[3]
    }
    fn g(x: &[f64], g: &mut [f64]) {
        g.copy_from_slice(&[
            2.0 * x[0] - 5.0,
            2.0 * x[1] - 5.0,
            4.0 * x[2] - 21.0,
            2.0 * x[3] + 7.0,
        ]);
    }
    fn c(x: &[f64], c: &mut [f64]) {
        let (a, b, p, q) = (x[0], x[1], x[2], x[3]);
        c[0] = 8.0 - a * a - b * b - p * p - q * q - a + b - p + q;
        c[1] = 10.0 - a * a - 2.0 * b * b - p * p - 2.0 * q * q + a + q;
        c[2] = 5.0 - 2.0 * a * a - b * b - p * p - 2.0 * a + b + q;
    }
    fn j(x: &[f64], j: &mut [f64]) {
        let (a, b, p, q) = (x[0], x[1], x[2], x[3]);
        j.copy_from_slice(&[
            -2.0 * a - 1.0,
            -2.0 * b + 1.0,
            -2.0 * p - 1.0,
            -2.0 * q + 1.0,
            -2.0 * a + 1.0,
            -4.0 * b,
            -2.0 * p,
            -4.0 * q + 1.0,
            -4.0 * a - 2.0,
            -2.0 * b + 1.0,
            -2.0 * p,
            1.0,
        ]);
    }
    HsProblem {
        kind: ProblemKind::Inequality,
        num_ineq: 3,
        x0: vec![0.0; 4],
        f_star: -44.0,
        x_star: Some(vec![0.0, 1.0, 2.0, -1.0]),
        objective: f,
        gradient: g,
        constraints: c,
        constraint_jacobian: j,
        notes: "x0 feasible. f*, x* exact as published.",
        ..base(43, "HS43", 4)
    }
}

/// HS45: min `2 - x1 x2 x3 x4 x5 / 120` s.t. `0 <= xi <= i`; `x0 = (2, 2, 2, 2, 2)`,
/// `x* = (1, 2, 3, 4, 5)`, `f* = 1`.
fn hs45() -> HsProblem {
    fn f(x: &[f64]) -> f64 {
        2.0 - x.iter().product::<f64>() / 120.0
    }
    fn g(x: &[f64], g: &mut [f64]) {
        for (i, gi) in g.iter_mut().enumerate() {
            *gi = -product_except(x, i) / 120.0;
        }
    }
    HsProblem {
        kind: ProblemKind::BoundOnly,
        lower: vec![0.0; 5],
        upper: vec![1.0, 2.0, 3.0, 4.0, 5.0],
        x0: vec![2.0; 5],
        x0_feasible: false,
        f_star: 1.0,
        x_star: Some(vec![1.0, 2.0, 3.0, 4.0, 5.0]),
        objective: f,
        gradient: g,
        constraints: no_constraints,
        constraint_jacobian: no_constraints,
        notes: "x0 violates the bound x1 <= 1 (as published). f*, x* exact as published.",
        ..base(45, "HS45", 5)
    }
}
