//! HS60, HS61, HS63-HS66 and HS71-HS73 (three and four variables).

use super::{INF, base};
use crate::{HsProblem, ProblemKind};

pub(super) fn all() -> Vec<HsProblem> {
    vec![hs60(), hs61(), hs63(), hs64(), hs65(), hs66(), hs71(), hs72(), hs73()]
}

/// HS60: min `(x1 - 1)^2 + (x1 - x2)^2 + (x2 - x3)^4` s.t.
/// `x1 (1 + x2^2) + x3^4 - 4 - 3 sqrt 2 = 0`, `-10 <= xi <= 10`; `x0 = (2, 2, 2)`,
/// `f* = 0.0325682003`.
fn hs60() -> HsProblem {
    fn f(x: &[f64]) -> f64 {
        (x[0] - 1.0).powi(2) + (x[0] - x[1]).powi(2) + (x[1] - x[2]).powi(4)
    }
    fn g(x: &[f64], g: &mut [f64]) {
        let a = 2.0 * (x[0] - x[1]);
        let b = 4.0 * (x[1] - x[2]).powi(3);
        g.copy_from_slice(&[2.0 * (x[0] - 1.0) + a, -a + b, -b]);
    }
    fn c(x: &[f64], c: &mut [f64]) {
        c[0] = x[0] * (1.0 + x[1] * x[1]) + x[2].powi(4) - 4.0 - 3.0 * std::f64::consts::SQRT_2;
    }
    fn j(x: &[f64], j: &mut [f64]) {
        j.copy_from_slice(&[1.0 + x[1] * x[1], 2.0 * x[0] * x[1], 4.0 * x[2].powi(3)]);
    }
    HsProblem {
        kind: ProblemKind::Equality,
        num_eq: 1,
        lower: vec![-10.0; 3],
        upper: vec![10.0; 3],
        x0: vec![2.0; 3],
        x0_feasible: false,
        f_star: 0.0325682003,
        x_star: Some(vec![1.104859024, 1.196674194, 1.535262257]),
        objective: f,
        gradient: g,
        constraints: c,
        constraint_jacobian: j,
        notes: "x0 infeasible. Published f* = 0.0325682003 and x* (10 digits); recomputed \
                optimum 0.03256820025.",
        ..base(60, "HS60", 3)
    }
}

/// HS61: min `4 x1^2 + 2 x2^2 + 2 x3^2 - 33 x1 + 16 x2 - 24 x3` s.t. `3 x1 - 2 x2^2 - 7 = 0`,
/// `4 x1 - x3^2 - 11 = 0`; `x0 = (0, 0, 0)`, `f* = -143.6461422`.
fn hs61() -> HsProblem {
    fn f(x: &[f64]) -> f64 {
        4.0 * x[0] * x[0] + 2.0 * x[1] * x[1] + 2.0 * x[2] * x[2] - 33.0 * x[0] + 16.0 * x[1]
            - 24.0 * x[2]
    }
    fn g(x: &[f64], g: &mut [f64]) {
        g.copy_from_slice(&[8.0 * x[0] - 33.0, 4.0 * x[1] + 16.0, 4.0 * x[2] - 24.0]);
    }
    fn c(x: &[f64], c: &mut [f64]) {
        c[0] = 3.0 * x[0] - 2.0 * x[1] * x[1] - 7.0;
        c[1] = 4.0 * x[0] - x[2] * x[2] - 11.0;
    }
    fn j(x: &[f64], j: &mut [f64]) {
        j.copy_from_slice(&[3.0, -4.0 * x[1], 0.0, 4.0, 0.0, -2.0 * x[2]]);
    }
    HsProblem {
        kind: ProblemKind::Equality,
        num_eq: 2,
        x0: vec![0.0; 3],
        x0_feasible: false,
        f_star: -143.6461422,
        x_star: Some(vec![5.326770157, -2.118998639, 3.210464239]),
        objective: f,
        gradient: g,
        constraints: c,
        constraint_jacobian: j,
        notes: "x0 infeasible. Published f*, x* (10 digits); recomputed optimum -143.646142198.",
        ..base(61, "HS61", 3)
    }
}

/// HS63: min `1000 - x1^2 - 2 x2^2 - x3^2 - x1 x2 - x1 x3` s.t.
/// `8 x1 + 14 x2 + 7 x3 - 56 = 0`, `x1^2 + x2^2 + x3^2 - 25 = 0`, `xi >= 0`; `x0 = (2, 2, 2)`,
/// `f* = 961.7151721`.
fn hs63() -> HsProblem {
    fn f(x: &[f64]) -> f64 {
        1000.0 - x[0] * x[0] - 2.0 * x[1] * x[1] - x[2] * x[2] - x[0] * x[1] - x[0] * x[2]
    }
    fn g(x: &[f64], g: &mut [f64]) {
        g.copy_from_slice(&[-2.0 * x[0] - x[1] - x[2], -4.0 * x[1] - x[0], -2.0 * x[2] - x[0]]);
    }
    fn c(x: &[f64], c: &mut [f64]) {
        c[0] = 8.0 * x[0] + 14.0 * x[1] + 7.0 * x[2] - 56.0;
        c[1] = x[0] * x[0] + x[1] * x[1] + x[2] * x[2] - 25.0;
    }
    fn j(x: &[f64], j: &mut [f64]) {
        j.copy_from_slice(&[8.0, 14.0, 7.0, 2.0 * x[0], 2.0 * x[1], 2.0 * x[2]]);
    }
    HsProblem {
        kind: ProblemKind::Equality,
        num_eq: 2,
        lower: vec![0.0; 3],
        x0: vec![2.0; 3],
        x0_feasible: false,
        f_star: 961.7151721,
        x_star: Some(vec![3.512118414, 0.2169881741, 3.552174034]),
        objective: f,
        gradient: g,
        constraints: c,
        constraint_jacobian: j,
        notes: "x0 infeasible. Published f*, x* (10 digits); recomputed optimum 961.71517213.",
        ..base(63, "HS63", 3)
    }
}

/// HS64: min `5 x1 + 50000/x1 + 20 x2 + 72000/x2 + 10 x3 + 144000/x3` s.t.
/// `1 - 4/x1 - 32/x2 - 120/x3 >= 0`, `xi >= 1e-5`; `x0 = (1, 1, 1)`, `f* = 6299.842428`.
fn hs64() -> HsProblem {
    fn f(x: &[f64]) -> f64 {
        5.0 * x[0] + 50000.0 / x[0] + 20.0 * x[1] + 72000.0 / x[1] + 10.0 * x[2] + 144000.0 / x[2]
    }
    fn g(x: &[f64], g: &mut [f64]) {
        g.copy_from_slice(&[
            5.0 - 50000.0 / (x[0] * x[0]),
            20.0 - 72000.0 / (x[1] * x[1]),
            10.0 - 144000.0 / (x[2] * x[2]),
        ]);
    }
    fn c(x: &[f64], c: &mut [f64]) {
        c[0] = 1.0 - 4.0 / x[0] - 32.0 / x[1] - 120.0 / x[2];
    }
    fn j(x: &[f64], j: &mut [f64]) {
        j.copy_from_slice(&[4.0 / (x[0] * x[0]), 32.0 / (x[1] * x[1]), 120.0 / (x[2] * x[2])]);
    }
    HsProblem {
        kind: ProblemKind::Inequality,
        num_ineq: 1,
        lower: vec![1e-5; 3],
        x0: vec![1.0; 3],
        x0_feasible: false,
        f_star: 6299.842428,
        x_star: Some(vec![108.7347175, 85.12613942, 204.3247078]),
        objective: f,
        gradient: g,
        constraints: c,
        constraint_jacobian: j,
        notes: "x0 infeasible. Published f*, x* (10 digits); recomputed optimum 6299.84242792.",
        ..base(64, "HS64", 3)
    }
}

/// HS65: min `(x1 - x2)^2 + (x1 + x2 - 10)^2 / 9 + (x3 - 5)^2` s.t.
/// `48 - x1^2 - x2^2 - x3^2 >= 0`, `-4.5 <= x1, x2 <= 4.5`, `-5 <= x3 <= 5`;
/// `x0 = (-5, 5, 0)`, `f* = 0.9535288567`.
fn hs65() -> HsProblem {
    fn f(x: &[f64]) -> f64 {
        (x[0] - x[1]).powi(2) + (x[0] + x[1] - 10.0).powi(2) / 9.0 + (x[2] - 5.0).powi(2)
    }
    fn g(x: &[f64], g: &mut [f64]) {
        let a = 2.0 * (x[0] - x[1]);
        let b = 2.0 * (x[0] + x[1] - 10.0) / 9.0;
        g.copy_from_slice(&[a + b, -a + b, 2.0 * (x[2] - 5.0)]);
    }
    fn c(x: &[f64], c: &mut [f64]) {
        c[0] = 48.0 - x[0] * x[0] - x[1] * x[1] - x[2] * x[2];
    }
    fn j(x: &[f64], j: &mut [f64]) {
        j.copy_from_slice(&[-2.0 * x[0], -2.0 * x[1], -2.0 * x[2]]);
    }
    HsProblem {
        kind: ProblemKind::Inequality,
        num_ineq: 1,
        lower: vec![-4.5, -4.5, -5.0],
        upper: vec![4.5, 4.5, 5.0],
        x0: vec![-5.0, 5.0, 0.0],
        x0_feasible: false,
        f_star: 0.9535288567,
        x_star: Some(vec![3.650461821, 3.65046168, 4.6204170507]),
        objective: f,
        gradient: g,
        constraints: c,
        constraint_jacobian: j,
        notes: "x0 violates the bounds (x1 = -5 < -4.5) and the constraint, as published. \
                Published f*, x*; the published x2* has only 9 digits, f(x*) = 0.95352921, \
                recomputed optimum 0.953528856805.",
        ..base(65, "HS65", 3)
    }
}

/// HS66: min `0.2 x3 - 0.8 x1` s.t. `x2 - exp(x1) >= 0`, `x3 - exp(x2) >= 0`,
/// `0 <= x1, x2 <= 100`, `0 <= x3 <= 10`; `x0 = (0, 1.05, 2.9)`, `f* = 0.5181632741`.
fn hs66() -> HsProblem {
    fn f(x: &[f64]) -> f64 {
        0.2 * x[2] - 0.8 * x[0]
    }
    fn g(_: &[f64], g: &mut [f64]) {
        g.copy_from_slice(&[-0.8, 0.0, 0.2]);
    }
    fn c(x: &[f64], c: &mut [f64]) {
        c[0] = x[1] - x[0].exp();
        c[1] = x[2] - x[1].exp();
    }
    fn j(x: &[f64], j: &mut [f64]) {
        j.copy_from_slice(&[-x[0].exp(), 1.0, 0.0, 0.0, -x[1].exp(), 1.0]);
    }
    HsProblem {
        kind: ProblemKind::Inequality,
        num_ineq: 2,
        lower: vec![0.0; 3],
        upper: vec![100.0, 100.0, 10.0],
        x0: vec![0.0, 1.05, 2.9],
        f_star: 0.5181632741,
        x_star: Some(vec![0.1841264879, 1.202167873, 3.327322322]),
        objective: f,
        gradient: g,
        constraints: c,
        constraint_jacobian: j,
        notes: "x0 feasible. Published f*, x* (10 digits); recomputed optimum 0.518163274182.",
        ..base(66, "HS66", 3)
    }
}

/// HS71: min `x1 x4 (x1 + x2 + x3) + x3` s.t. `x1^2 + x2^2 + x3^2 + x4^2 - 40 = 0`,
/// `x1 x2 x3 x4 - 25 >= 0`, `1 <= xi <= 5`; `x0 = (1, 5, 5, 1)`, `f* = 17.0140173`.
fn hs71() -> HsProblem {
    fn f(x: &[f64]) -> f64 {
        x[0] * x[3] * (x[0] + x[1] + x[2]) + x[2]
    }
    fn g(x: &[f64], g: &mut [f64]) {
        g.copy_from_slice(&[
            x[3] * (2.0 * x[0] + x[1] + x[2]),
            x[0] * x[3],
            x[0] * x[3] + 1.0,
            x[0] * (x[0] + x[1] + x[2]),
        ]);
    }
    fn c(x: &[f64], c: &mut [f64]) {
        c[0] = x.iter().map(|v| v * v).sum::<f64>() - 40.0;
        c[1] = x[0] * x[1] * x[2] * x[3] - 25.0;
    }
    fn j(x: &[f64], j: &mut [f64]) {
        j.copy_from_slice(&[
            2.0 * x[0],
            2.0 * x[1],
            2.0 * x[2],
            2.0 * x[3],
            x[1] * x[2] * x[3],
            x[0] * x[2] * x[3],
            x[0] * x[1] * x[3],
            x[0] * x[1] * x[2],
        ]);
    }
    HsProblem {
        kind: ProblemKind::Mixed,
        num_eq: 1,
        num_ineq: 1,
        lower: vec![1.0; 4],
        upper: vec![5.0; 4],
        x0: vec![1.0, 5.0, 5.0, 1.0],
        x0_feasible: false,
        f_star: 17.0140173,
        x_star: Some(vec![1.0, 4.7429994, 3.8211503, 1.3794082]),
        objective: f,
        gradient: g,
        constraints: c,
        constraint_jacobian: j,
        notes: "x0 violates the equality (52 - 40 = 12), as published. Published f*, x* (8 \
                digits); recomputed optimum 17.0140172892. The book lists the inequality first; \
                here the equality comes first.",
        ..base(71, "HS71", 4)
    }
}

/// HS72: min `1 + x1 + x2 + x3 + x4` s.t. `0.0401 - 4/x1 - 2.25/x2 - 1/x3 - 0.25/x4 >= 0`,
/// `0.010085 - 0.16/x1 - 0.36/x2 - 0.64/x3 - 0.64/x4 >= 0`, `0.001 <= xi <= (5 - i) 1e5`;
/// `x0 = (1, 1, 1, 1)`, `f* = 727.67937`.
fn hs72() -> HsProblem {
    fn f(x: &[f64]) -> f64 {
        1.0 + x.iter().sum::<f64>()
    }
    fn g(_: &[f64], g: &mut [f64]) {
        g.fill(1.0);
    }
    fn c(x: &[f64], c: &mut [f64]) {
        c[0] = 0.0401 - 4.0 / x[0] - 2.25 / x[1] - 1.0 / x[2] - 0.25 / x[3];
        c[1] = 0.010085 - 0.16 / x[0] - 0.36 / x[1] - 0.64 / x[2] - 0.64 / x[3];
    }
    fn j(x: &[f64], j: &mut [f64]) {
        let s = [x[0] * x[0], x[1] * x[1], x[2] * x[2], x[3] * x[3]];
        j.copy_from_slice(&[
            4.0 / s[0],
            2.25 / s[1],
            1.0 / s[2],
            0.25 / s[3],
            0.16 / s[0],
            0.36 / s[1],
            0.64 / s[2],
            0.64 / s[3],
        ]);
    }
    HsProblem {
        kind: ProblemKind::Inequality,
        num_ineq: 2,
        lower: vec![0.001; 4],
        upper: vec![4e5, 3e5, 2e5, 1e5],
        x0: vec![1.0; 4],
        x0_feasible: false,
        f_star: 727.67937,
        x_star: Some(vec![193.4071, 179.5475, 185.0186, 168.7062]),
        objective: f,
        gradient: g,
        constraints: c,
        constraint_jacobian: j,
        notes: "x0 infeasible. Published f* (8 digits) and x* (7 digits); recomputed optimum \
                727.67935779 (agrees with the published f* to 1.7e-8).",
        ..base(72, "HS72", 4)
    }
}

/// `0.28 x1^2 + 0.19 x2^2 + 20.5 x3^2 + 0.62 x4^2`, the variance term of HS73.
fn hs73_variance(x: &[f64]) -> f64 {
    0.28 * x[0] * x[0] + 0.19 * x[1] * x[1] + 20.5 * x[2] * x[2] + 0.62 * x[3] * x[3]
}

/// HS73 (cattle feed): min `24.55 x1 + 26.75 x2 + 39 x3 + 40.5 x4` s.t.
/// `x1 + x2 + x3 + x4 - 1 = 0`, `2.3 x1 + 5.6 x2 + 11.1 x3 + 1.3 x4 - 5 >= 0`,
/// `12 x1 + 11.9 x2 + 41.8 x3 + 52.1 x4 - 21 - 1.645 sqrt(0.28 x1^2 + 0.19 x2^2 + 20.5 x3^2
/// + 0.62 x4^2) >= 0`, `xi >= 0`; `x0 = (1, 1, 1, 1)`, `f* = 29.894378`.
fn hs73() -> HsProblem {
    fn f(x: &[f64]) -> f64 {
        24.55 * x[0] + 26.75 * x[1] + 39.0 * x[2] + 40.5 * x[3]
    }
    fn g(_: &[f64], g: &mut [f64]) {
        g.copy_from_slice(&[24.55, 26.75, 39.0, 40.5]);
    }
    fn c(x: &[f64], c: &mut [f64]) {
        c[0] = x[0] + x[1] + x[2] + x[3] - 1.0;
        c[1] = 2.3 * x[0] + 5.6 * x[1] + 11.1 * x[2] + 1.3 * x[3] - 5.0;
        c[2] = 12.0 * x[0] + 11.9 * x[1] + 41.8 * x[2] + 52.1 * x[3]
            - 21.0
            - 1.645 * hs73_variance(x).sqrt();
    }
    fn j(x: &[f64], j: &mut [f64]) {
        let k = 1.645 / hs73_variance(x).sqrt();
        j.copy_from_slice(&[
            1.0,
            1.0,
            1.0,
            1.0,
            2.3,
            5.6,
            11.1,
            1.3,
            12.0 - k * 0.28 * x[0],
            11.9 - k * 0.19 * x[1],
            41.8 - k * 20.5 * x[2],
            52.1 - k * 0.62 * x[3],
        ]);
    }
    HsProblem {
        kind: ProblemKind::Mixed,
        num_eq: 1,
        num_ineq: 2,
        lower: vec![0.0; 4],
        upper: vec![INF; 4],
        x0: vec![1.0; 4],
        x0_feasible: false,
        f_star: 29.894378,
        x_star: Some(vec![0.6355216, -0.12e-11, 0.3127019, 0.05177655]),
        objective: f,
        gradient: g,
        constraints: c,
        constraint_jacobian: j,
        notes: "x0 violates the equality (4 - 1 = 3), as published. Published f* (8 digits) and \
                x*, kept as printed: x2* = -0.12e-11 lies 1.2e-12 below its bound 0. Recomputed \
                optimum 29.8943781591. The sqrt term is not differentiable at x = 0, which lies \
                outside the feasible set. The book lists the inequalities first; here the \
                equality comes first.",
        ..base(73, "HS73", 4)
    }
}
