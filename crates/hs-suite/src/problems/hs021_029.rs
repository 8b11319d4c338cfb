//! HS21-HS29 (two and three variables).

use super::{base, no_constraints};
use crate::{HsProblem, ProblemKind};

pub(super) fn all() -> Vec<HsProblem> {
    vec![hs21(), hs22(), hs23(), hs24(), hs25(), hs26(), hs27(), hs28(), hs29()]
}

/// HS21: min `0.01 x1^2 + x2^2 - 100` s.t. `10 x1 - x2 - 10 >= 0`, `2 <= x1 <= 50`,
/// `-50 <= x2 <= 50`; `x0 = (-1, -1)`, `x* = (2, 0)`, `f* = -99.96`.
fn hs21() -> HsProblem {
    fn f(x: &[f64]) -> f64 {
        0.01 * x[0] * x[0] + x[1] * x[1] - 100.0
    }
    fn g(x: &[f64], g: &mut [f64]) {
        g[0] = 0.02 * x[0];
        g[1] = 2.0 * x[1];
    }
    fn c(x: &[f64], c: &mut [f64]) {
        c[0] = 10.0 * x[0] - x[1] - 10.0;
    }
    fn j(_: &[f64], j: &mut [f64]) {
        j.copy_from_slice(&[10.0, -1.0]);
    }
    HsProblem {
        kind: ProblemKind::Inequality,
        num_ineq: 1,
        lower: vec![2.0, -50.0],
        upper: vec![50.0, 50.0],
        x0: vec![-1.0, -1.0],
        x0_feasible: false,
        f_star: -99.96,
        x_star: Some(vec![2.0, 0.0]),
        objective: f,
        gradient: g,
        constraints: c,
        constraint_jacobian: j,
        notes: "x0 violates the bound x1 >= 2. f*, x* exact as published.",
        ..base(21, "HS21", 2)
    }
}

/// HS22: min `(x1 - 2)^2 + (x2 - 1)^2` s.t. `-x1 - x2 + 2 >= 0`, `-x1^2 + x2 >= 0`;
/// `x0 = (2, 2)`, `x* = (1, 1)`, `f* = 1`.
fn hs22() -> HsProblem {
    fn f(x: &[f64]) -> f64 {
        (x[0] - 2.0).powi(2) + (x[1] - 1.0).powi(2)
    }
    fn g(x: &[f64], g: &mut [f64]) {
        g[0] = 2.0 * (x[0] - 2.0);
        g[1] = 2.0 * (x[1] - 1.0);
    }
    fn c(x: &[f64], c: &mut [f64]) {
        c[0] = -x[0] - x[1] + 2.0;
        c[1] = -x[0] * x[0] + x[1];
    }
    fn j(x: &[f64], j: &mut [f64]) {
        j.copy_from_slice(&[-1.0, -1.0, -2.0 * x[0], 1.0]);
    }
    HsProblem {
        kind: ProblemKind::Inequality,
        num_ineq: 2,
        x0: vec![2.0, 2.0],
        x0_feasible: false,
        f_star: 1.0,
        x_star: Some(vec![1.0, 1.0]),
        objective: f,
        gradient: g,
        constraints: c,
        constraint_jacobian: j,
        notes: "x0 infeasible. f*, x* exact as published.",
        ..base(22, "HS22", 2)
    }
}

/// HS23: min `x1^2 + x2^2` s.t. `x1 + x2 - 1 >= 0`, `x1^2 + x2^2 - 1 >= 0`,
/// `9 x1^2 + x2^2 - 9 >= 0`, `x1^2 - x2 >= 0`, `x2^2 - x1 >= 0`, `-50 <= xi <= 50`;
/// `x0 = (3, 1)`, `x* = (1, 1)`, `f* = 2`.
fn hs23() -> HsProblem {
    fn f(x: &[f64]) -> f64 {
        x[0] * x[0] + x[1] * x[1]
    }
    fn g(x: &[f64], g: &mut [f64]) {
        g[0] = 2.0 * x[0];
        g[1] = 2.0 * x[1];
    }
    fn c(x: &[f64], c: &mut [f64]) {
        c[0] = x[0] + x[1] - 1.0;
        c[1] = x[0] * x[0] + x[1] * x[1] - 1.0;
        c[2] = 9.0 * x[0] * x[0] + x[1] * x[1] - 9.0;
        c[3] = x[0] * x[0] - x[1];
        c[4] = x[1] * x[1] - x[0];
    }
    fn j(x: &[f64], j: &mut [f64]) {
        j.copy_from_slice(&[
            1.0,
            1.0,
            2.0 * x[0],
            2.0 * x[1],
            18.0 * x[0],
            2.0 * x[1],
            2.0 * x[0],
            -1.0,
            -1.0,
            2.0 * x[1],
        ]);
    }
    HsProblem {
        kind: ProblemKind::Inequality,
        num_ineq: 5,
        lower: vec![-50.0, -50.0],
        upper: vec![50.0, 50.0],
        x0: vec![3.0, 1.0],
        x0_feasible: false,
        f_star: 2.0,
        x_star: Some(vec![1.0, 1.0]),
        objective: f,
        gradient: g,
        constraints: c,
        constraint_jacobian: j,
        notes: "x0 violates x2^2 - x1 >= 0. f*, x* exact as published.",
        ..base(23, "HS23", 2)
    }
}

/// HS24: min `((x1 - 3)^2 - 9) x2^3 / (27 sqrt 3)` s.t. `x1/sqrt 3 - x2 >= 0`,
/// `x1 + sqrt(3) x2 >= 0`, `-x1 - sqrt(3) x2 + 6 >= 0`, `x1, x2 >= 0`; `x0 = (1, 0.5)`,
/// `x* = (3, sqrt 3)`, `f* = -1`.
fn hs24() -> HsProblem {
    const R3: f64 = 1.732_050_807_568_877_2;
    fn f(x: &[f64]) -> f64 {
        ((x[0] - 3.0).powi(2) - 9.0) * x[1].powi(3) / (27.0 * R3)
    }
    fn g(x: &[f64], g: &mut [f64]) {
        g[0] = 2.0 * (x[0] - 3.0) * x[1].powi(3) / (27.0 * R3);
        g[1] = 3.0 * ((x[0] - 3.0).powi(2) - 9.0) * x[1] * x[1] / (27.0 * R3);
    }
    fn c(x: &[f64], c: &mut [f64]) {
        c[0] = x[0] / R3 - x[1];
        c[1] = x[0] + R3 * x[1];
        c[2] = -x[0] - R3 * x[1] + 6.0;
    }
    fn j(_: &[f64], j: &mut [f64]) {
        j.copy_from_slice(&[1.0 / R3, -1.0, 1.0, R3, -1.0, -R3]);
    }
    HsProblem {
        kind: ProblemKind::Inequality,
        num_ineq: 3,
        lower: vec![0.0, 0.0],
        x0: vec![1.0, 0.5],
        f_star: -1.0,
        x_star: Some(vec![3.0, R3]),
        objective: f,
        gradient: g,
        constraints: c,
        constraint_jacobian: j,
        notes: "x0 feasible. f*, x* exact as published.",
        ..base(24, "HS24", 2)
    }
}

/// HS25: min `sum_{i=1}^{99} f_i(x)^2` with `f_i = -0.01 i + exp(-(u_i - x2)^x3 / x1)`,
/// `u_i = 25 + (-50 ln(0.01 i))^(2/3)`, s.t. `0.1 <= x1 <= 100`, `0 <= x2 <= 25.6`,
/// `0 <= x3 <= 5`; `x0 = (100, 12.5, 3)`, `x* = (50, 25, 1.5)`, `f* = 0`.
fn hs25() -> HsProblem {
    /// Calls `term(i, u_i - x2, (u_i - x2)^x3, exp(-(u_i - x2)^x3 / x1))` for i = 1..=99.
    fn for_each_term(x: &[f64], mut term: impl FnMut(f64, f64, f64, f64)) {
        for i in 1..=99 {
            let i = f64::from(i);
            let u = 25.0 + (-50.0 * (0.01 * i).ln()).powf(2.0 / 3.0);
            let d = u - x[1];
            let t = d.powf(x[2]);
            term(i, d, t, (-t / x[0]).exp());
        }
    }
    fn f(x: &[f64]) -> f64 {
        let mut s = 0.0;
        for_each_term(x, |i, _, _, e| s += (-0.01 * i + e).powi(2));
        s
    }
    fn g(x: &[f64], g: &mut [f64]) {
        g.fill(0.0);
        for_each_term(x, |i, d, t, e| {
            let r2 = 2.0 * (-0.01 * i + e);
            g[0] += r2 * e * t / (x[0] * x[0]);
            g[1] += r2 * e * x[2] * d.powf(x[2] - 1.0) / x[0];
            g[2] -= r2 * e * t * d.ln() / x[0];
        });
    }
    HsProblem {
        kind: ProblemKind::BoundOnly,
        lower: vec![0.1, 0.0, 0.0],
        upper: vec![100.0, 25.6, 5.0],
        x0: vec![100.0, 12.5, 3.0],
        f_star: 0.0,
        x_star: Some(vec![50.0, 25.0, 1.5]),
        objective: f,
        gradient: g,
        constraints: no_constraints,
        constraint_jacobian: no_constraints,
        notes: "x0 feasible. f* = 0, x* exact as published (f(x*) = 8.5e-31 in floating point). \
                u_i - x2 >= u_99 - 25.6 = 0.03 > 0 inside the bounds, so every power is real.",
        ..base(25, "HS25", 3)
    }
}

/// HS26: min `(x1 - x2)^2 + (x2 - x3)^4` s.t. `(1 + x2^2) x1 + x3^4 - 3 = 0`;
/// `x0 = (-2.6, 2, 2)`, `x* = (1, 1, 1)`, `f* = 0`.
fn hs26() -> HsProblem {
    fn f(x: &[f64]) -> f64 {
        (x[0] - x[1]).powi(2) + (x[1] - x[2]).powi(4)
    }
    fn g(x: &[f64], g: &mut [f64]) {
        let a = 2.0 * (x[0] - x[1]);
        let b = 4.0 * (x[1] - x[2]).powi(3);
        g.copy_from_slice(&[a, -a + b, -b]);
    }
    fn c(x: &[f64], c: &mut [f64]) {
        c[0] = (1.0 + x[1] * x[1]) * x[0] + x[2].powi(4) - 3.0;
    }
    fn j(x: &[f64], j: &mut [f64]) {
        j.copy_from_slice(&[1.0 + x[1] * x[1], 2.0 * x[0] * x[1], 4.0 * x[2].powi(3)]);
    }
    HsProblem {
        kind: ProblemKind::Equality,
        num_eq: 1,
        x0: vec![-2.6, 2.0, 2.0],
        f_star: 0.0,
        x_star: Some(vec![1.0, 1.0, 1.0]),
        objective: f,
        gradient: g,
        constraints: c,
        constraint_jacobian: j,
        notes: "x0 is feasible (5 * (-2.6) + 16 - 3 = 0). f*, x* exact as published; the minimum \
                is degenerate (quartic), so convergence is slow for every method.",
        ..base(26, "HS26", 3)
    }
}

/// HS27: min `0.01 (x1 - 1)^2 + (x2 - x1^2)^2` s.t. `x1 + x3^2 + 1 = 0`; `x0 = (2, 2, 2)`,
/// `x* = (-1, 1, 0)`, `f* = 0.04`.
fn hs27() -> HsProblem {
    fn f(x: &[f64]) -> f64 {
        0.01 * (x[0] - 1.0).powi(2) + (x[1] - x[0] * x[0]).powi(2)
    }
    fn g(x: &[f64], g: &mut [f64]) {
        g[0] = 0.02 * (x[0] - 1.0) - 4.0 * x[0] * (x[1] - x[0] * x[0]);
        g[1] = 2.0 * (x[1] - x[0] * x[0]);
        g[2] = 0.0;
    }
    fn c(x: &[f64], c: &mut [f64]) {
        c[0] = x[0] + x[2] * x[2] + 1.0;
    }
    fn j(x: &[f64], j: &mut [f64]) {
        j.copy_from_slice(&[1.0, 0.0, 2.0 * x[2]]);
    }
    HsProblem {
        kind: ProblemKind::Equality,
        num_eq: 1,
        x0: vec![2.0, 2.0, 2.0],
        x0_feasible: false,
        f_star: 0.04,
        x_star: Some(vec![-1.0, 1.0, 0.0]),
        objective: f,
        gradient: g,
        constraints: c,
        constraint_jacobian: j,
        notes: "x0 infeasible. f*, x* exact as published.",
        ..base(27, "HS27", 3)
    }
}

/// HS28: min `(x1 + x2)^2 + (x2 + x3)^2` s.t. `x1 + 2 x2 + 3 x3 - 1 = 0`; `x0 = (-4, 1, 1)`,
/// `x* = (0.5, -0.5, 0.5)`, `f* = 0`.
fn hs28() -> HsProblem {
    fn f(x: &[f64]) -> f64 {
        (x[0] + x[1]).powi(2) + (x[1] + x[2]).powi(2)
    }
    fn g(x: &[f64], g: &mut [f64]) {
        let a = 2.0 * (x[0] + x[1]);
        let b = 2.0 * (x[1] + x[2]);
        g.copy_from_slice(&[a, a + b, b]);
    }
    fn c(x: &[f64], c: &mut [f64]) {
        c[0] = x[0] + 2.0 * x[1] + 3.0 * x[2] - 1.0;
    }
    fn j(_: &[f64], j: &mut [f64]) {
        j.copy_from_slice(&[1.0, 2.0, 3.0]);
    }
    HsProblem {
        kind: ProblemKind::Equality,
        num_eq: 1,
        x0: vec![-4.0, 1.0, 1.0],
        f_star: 0.0,
        x_star: Some(vec![0.5, -0.5, 0.5]),
        objective: f,
        gradient: g,
        constraints: c,
        constraint_jacobian: j,
        notes: "x0 feasible. f*, x* exact as published.",
        ..base(28, "HS28", 3)
    }
}

/// HS29: min `-x1 x2 x3` s.t. `-x1^2 - 2 x2^2 - 4 x3^2 + 48 >= 0`; `x0 = (1, 1, 1)`,
/// `x* = (4, 2 sqrt 2, 2)`, `f* = -16 sqrt 2`.
fn hs29() -> HsProblem {
    fn f(x: &[f64]) -> f64 {
        -x[0] * x[1] * x[2]
    }
    fn g(x: &[f64], g: &mut [f64]) {
        g.copy_from_slice(&[-x[1] * x[2], -x[0] * x[2], -x[0] * x[1]]);
    }
    fn c(x: &[f64], c: &mut [f64]) {
        c[0] = -x[0] * x[0] - 2.0 * x[1] * x[1] - 4.0 * x[2] * x[2] + 48.0;
    }
    fn j(x: &[f64], j: &mut [f64]) {
        j.copy_from_slice(&[-2.0 * x[0], -4.0 * x[1], -8.0 * x[2]]);
    }
    let r2 = std::f64::consts::SQRT_2;
    HsProblem {
        kind: ProblemKind::Inequality,
        num_ineq: 1,
        x0: vec![1.0, 1.0, 1.0],
        f_star: -16.0 * r2,
        x_star: Some(vec![4.0, 2.0 * r2, 2.0]),
        objective: f,
        gradient: g,
        constraints: c,
        constraint_jacobian: j,
        notes: "x0 feasible. f*, x* exact as published; the sign changes of two coordinates of x* \
                give three more global minima.",
        ..base(29, "HS29", 3)
    }
}
