//! HS46-HS53 and HS56 (five and seven variables, equality constrained).

use super::base;
use crate::{HsProblem, ProblemKind};

pub(super) fn all() -> Vec<HsProblem> {
    vec![hs46(), hs47(), hs48(), hs49(), hs50(), hs51(), hs52(), hs53(), hs56()]
}

/// `(x1 - x2)^2 + (x3 - 1)^2 + (x4 - 1)^4 + (x5 - 1)^6`: objective of HS46 and HS49.
fn hs46_objective(x: &[f64]) -> f64 {
    (x[0] - x[1]).powi(2) + (x[2] - 1.0).powi(2) + (x[3] - 1.0).powi(4) + (x[4] - 1.0).powi(6)
}

/// Gradient of [`hs46_objective`].
fn hs46_gradient(x: &[f64], g: &mut [f64]) {
    let d = 2.0 * (x[0] - x[1]);
    g.copy_from_slice(&[
        d,
        -d,
        2.0 * (x[2] - 1.0),
        4.0 * (x[3] - 1.0).powi(3),
        6.0 * (x[4] - 1.0).powi(5),
    ]);
}

/// HS46: min `(x1 - x2)^2 + (x3 - 1)^2 + (x4 - 1)^4 + (x5 - 1)^6` s.t.
/// `x1^2 x4 + sin(x4 - x5) - 1 = 0`, `x2 + x3^4 x4^2 - 2 = 0`;
/// `x0 = (sqrt(2)/2, 1.75, 0.5, 2, 2)`, `x* = (1, 1, 1, 1, 1)`, `f* = 0`.
fn hs46() -> HsProblem {
    fn c(x: &[f64], c: &mut [f64]) {
        c[0] = x[0] * x[0] * x[3] + (x[3] - x[4]).sin() - 1.0;
        c[1] = x[1] + x[2].powi(4) * x[3] * x[3] - 2.0;
    }
    fn j(x: &[f64], j: &mut [f64]) {
        let cs = (x[3] - x[4]).cos();
        j.copy_from_slice(&[
            2.0 * x[0] * x[3],
            0.0,
            0.0,
            x[0] * x[0] + cs,
            -cs,
            0.0,
            1.0,
            4.0 * x[2].powi(3) * x[3] * x[3],
            2.0 * x[2].powi(4) * x[3],
            0.0,
        ]);
    }
    HsProblem {
        kind: ProblemKind::Equality,
        num_eq: 2,
        x0: vec![0.5 * std::f64::consts::SQRT_2, 1.75, 0.5, 2.0, 2.0],
        f_star: 0.0,
        x_star: Some(vec![1.0; 5]),
        objective: hs46_objective,
        gradient: hs46_gradient,
        constraints: c,
        constraint_jacobian: j,
        notes: "x0 is feasible (both equalities hold exactly). f*, x* exact as published; the \
                minimum is degenerate (quartic and sixth powers).",
        ..base(46, "HS46", 5)
    }
}

/// HS47: min `(x1 - x2)^2 + (x2 - x3)^3 + (x3 - x4)^4 + (x4 - x5)^4` s.t.
/// `x1 + x2^2 + x3^3 - 3 = 0`, `x2 - x3^2 + x4 - 1 = 0`, `x1 x5 - 1 = 0`;
/// `x0 = (2, sqrt 2, -1, 2 - sqrt 2, 0.5)`, `x* = (1, 1, 1, 1, 1)`, `f* = 0`.
fn hs47() -> HsProblem {
    fn f(x: &[f64]) -> f64 {
        (x[0] - x[1]).powi(2)
            + (x[1] - x[2]).powi(3)
            + (x[2] - x[3]).powi(4)
            + (x[3] - x[4]).powi(4)
    }
    fn g(x: &[f64], g: &mut [f64]) {
        let a = 2.0 * (x[0] - x[1]);
        let b = 3.0 * (x[1] - x[2]).powi(2);
        let p = 4.0 * (x[2] - x[3]).powi(3);
        let q = 4.0 * (x[3] - x[4]).powi(3);
        g.copy_from_slice(&[a, -a + b, -b + p, -p + q, -q]);
    }
    fn c(x: &[f64], c: &mut [f64]) {
        c[0] = x[0] + x[1] * x[1] + x[2].powi(3) - 3.0;
        c[1] = x[1] - x[2] * x[2] + x[3] - 1.0;
        c[2] = x[0] * x[4] - 1.0;
    }
    fn j(x: &[f64], j: &mut [f64]) {
        j.copy_from_slice(&[
            1.0,
            2.0 * x[1],
            3.0 * x[2] * x[2],
            0.0,
            0.0,
            0.0,
            1.0,
            -2.0 * x[2],
            1.0,
            0.0,
            x[4],
            0.0,
            0.0,
            0.0,
            x[0],
        ]);
    }
    let r2 = std::f64::consts::SQRT_2;
    HsProblem {
        kind: ProblemKind::Equality,
        num_eq: 3,
        x0: vec![2.0, r2, -1.0, 2.0 - r2, 0.5],
        f_star: 0.0,
        x_star: Some(vec![1.0; 5]),
        objective: f,
        gradient: g,
        constraints: c,
        constraint_jacobian: j,
        notes: "x0 is feasible (all three equalities hold exactly). f* = 0, x* = 1 as published \
                is a local minimum only: the cubic term (x2 - x3)^3 lets f go below 0 on the \
                feasible set (a global search reports f = -0.0267 at \
                x = (0.677, 0.726, 1.215, 1.751, 1.477)). Solvers from x0 normally reach x*.",
        ..base(47, "HS47", 5)
    }
}

/// HS48: min `(x1 - 1)^2 + (x2 - x3)^2 + (x4 - x5)^2` s.t. `x1 + ... + x5 - 5 = 0`,
/// `x3 - 2 (x4 + x5) + 3 = 0`; `x0 = (3, 5, -3, 2, -2)`, `x* = 1`, `f* = 0`.
fn hs48() -> HsProblem {
    fn f(x: &[f64]) -> f64 {
        (x[0] - 1.0).powi(2) + (x[1] - x[2]).powi(2) + (x[3] - x[4]).powi(2)
    }
    fn g(x: &[f64], g: &mut [f64]) {
        let a = 2.0 * (x[1] - x[2]);
        let b = 2.0 * (x[3] - x[4]);
        g.copy_from_slice(&[2.0 * (x[0] - 1.0), a, -a, b, -b]);
    }
    fn c(x: &[f64], c: &mut [f64]) {
        c[0] = x.iter().sum::<f64>() - 5.0;
        c[1] = x[2] - 2.0 * (x[3] + x[4]) + 3.0;
    }
    fn j(_: &[f64], j: &mut [f64]) {
        j.copy_from_slice(&[1.0, 1.0, 1.0, 1.0, 1.0, 0.0, 0.0, 1.0, -2.0, -2.0]);
    }
    HsProblem {
        kind: ProblemKind::Equality,
        num_eq: 2,
        x0: vec![3.0, 5.0, -3.0, 2.0, -2.0],
        f_star: 0.0,
        x_star: Some(vec![1.0; 5]),
        objective: f,
        gradient: g,
        constraints: c,
        constraint_jacobian: j,
        notes: "x0 feasible. f*, x* exact as published.",
        ..base(48, "HS48", 5)
    }
}

/// HS49: min `(x1 - x2)^2 + (x3 - 1)^2 + (x4 - 1)^4 + (x5 - 1)^6` s.t.
/// `x1 + x2 + x3 + 4 x4 - 7 = 0`, `x3 + 5 x5 - 6 = 0`; `x0 = (10, 7, 2, -3, 0.8)`, `x* = 1`,
/// `f* = 0`.
fn hs49() -> HsProblem {
    fn c(x: &[f64], c: &mut [f64]) {
        c[0] = x[0] + x[1] + x[2] + 4.0 * x[3] - 7.0;
        c[1] = x[2] + 5.0 * x[4] - 6.0;
    }
    fn j(_: &[f64], j: &mut [f64]) {
        j.copy_from_slice(&[1.0, 1.0, 1.0, 4.0, 0.0, 0.0, 0.0, 1.0, 0.0, 5.0]);
    }
    HsProblem {
        kind: ProblemKind::Equality,
        num_eq: 2,
        x0: vec![10.0, 7.0, 2.0, -3.0, 0.8],
        f_star: 0.0,
        x_star: Some(vec![1.0; 5]),
        objective: hs46_objective,
        gradient: hs46_gradient,
        constraints: c,
        constraint_jacobian: j,
        notes: "x0 feasible. f*, x* exact as published; the minimum is degenerate (quartic and \
                sixth powers), so convergence is slow.",
        ..base(49, "HS49", 5)
    }
}

/// HS50: min `(x1 - x2)^2 + (x2 - x3)^2 + (x3 - x4)^4 + (x4 - x5)^2` s.t.
/// `x1 + 2 x2 + 3 x3 - 6 = 0`, `x2 + 2 x3 + 3 x4 - 6 = 0`, `x3 + 2 x4 + 3 x5 - 6 = 0`;
/// `x0 = (35, -31, 11, 5, -5)`, `x* = 1`, `f* = 0`.
fn hs50() -> HsProblem {
    fn f(x: &[f64]) -> f64 {
        (x[0] - x[1]).powi(2)
            + (x[1] - x[2]).powi(2)
            + (x[2] - x[3]).powi(4)
            + (x[3] - x[4]).powi(2)
    }
    fn g(x: &[f64], g: &mut [f64]) {
        let a = 2.0 * (x[0] - x[1]);
        let b = 2.0 * (x[1] - x[2]);
        let p = 4.0 * (x[2] - x[3]).powi(3);
        let q = 2.0 * (x[3] - x[4]);
        g.copy_from_slice(&[a, -a + b, -b + p, -p + q, -q]);
    }
    fn c(x: &[f64], c: &mut [f64]) {
        c[0] = x[0] + 2.0 * x[1] + 3.0 * x[2] - 6.0;
        c[1] = x[1] + 2.0 * x[2] + 3.0 * x[3] - 6.0;
        c[2] = x[2] + 2.0 * x[3] + 3.0 * x[4] - 6.0;
    }
    fn j(_: &[f64], j: &mut [f64]) {
        j.copy_from_slice(&[
            1.0, 2.0, 3.0, 0.0, 0.0, 0.0, 1.0, 2.0, 3.0, 0.0, 0.0, 0.0, 1.0, 2.0, 3.0,
        ]);
    }
    HsProblem {
        kind: ProblemKind::Equality,
        num_eq: 3,
        x0: vec![35.0, -31.0, 11.0, 5.0, -5.0],
        f_star: 0.0,
        x_star: Some(vec![1.0; 5]),
        objective: f,
        gradient: g,
        constraints: c,
        constraint_jacobian: j,
        notes: "x0 feasible. f*, x* exact as published.",
        ..base(50, "HS50", 5)
    }
}

/// `(x1 - x2)^2 + (x2 + x3 - 2)^2 + (x4 - 1)^2 + (x5 - 1)^2`: objective of HS51 and HS53.
fn hs51_objective(x: &[f64]) -> f64 {
    (x[0] - x[1]).powi(2)
        + (x[1] + x[2] - 2.0).powi(2)
        + (x[3] - 1.0).powi(2)
        + (x[4] - 1.0).powi(2)
}

/// Gradient of [`hs51_objective`].
fn hs51_gradient(x: &[f64], g: &mut [f64]) {
    let a = 2.0 * (x[0] - x[1]);
    let b = 2.0 * (x[1] + x[2] - 2.0);
    g.copy_from_slice(&[a, -a + b, b, 2.0 * (x[3] - 1.0), 2.0 * (x[4] - 1.0)]);
}

/// HS51: min `(x1 - x2)^2 + (x2 + x3 - 2)^2 + (x4 - 1)^2 + (x5 - 1)^2` s.t.
/// `x1 + 3 x2 - 4 = 0`, `x3 + x4 - 2 x5 = 0`, `x2 - x5 = 0`; `x0 = (2.5, 0.5, 2, -1, 0.5)`,
/// `x* = 1`, `f* = 0`.
fn hs51() -> HsProblem {
    fn c(x: &[f64], c: &mut [f64]) {
        c[0] = x[0] + 3.0 * x[1] - 4.0;
        c[1] = x[2] + x[3] - 2.0 * x[4];
        c[2] = x[1] - x[4];
    }
    fn j(_: &[f64], j: &mut [f64]) {
        j.copy_from_slice(&[
            1.0, 3.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0, 1.0, -2.0, 0.0, 1.0, 0.0, 0.0, -1.0,
        ]);
    }
    HsProblem {
        kind: ProblemKind::Equality,
        num_eq: 3,
        x0: vec![2.5, 0.5, 2.0, -1.0, 0.5],
        f_star: 0.0,
        x_star: Some(vec![1.0; 5]),
        objective: hs51_objective,
        gradient: hs51_gradient,
        constraints: c,
        constraint_jacobian: j,
        notes: "x0 feasible. f*, x* exact as published.",
        ..base(51, "HS51", 5)
    }
}

/// Constraints of HS52 and HS53: `x1 + 3 x2 = 0`, `x3 + x4 - 2 x5 = 0`, `x2 - x5 = 0`.
fn hs52_constraints(x: &[f64], c: &mut [f64]) {
    c[0] = x[0] + 3.0 * x[1];
    c[1] = x[2] + x[3] - 2.0 * x[4];
    c[2] = x[1] - x[4];
}

/// Jacobian of [`hs52_constraints`].
fn hs52_jacobian(_: &[f64], j: &mut [f64]) {
    j.copy_from_slice(&[
        1.0, 3.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0, 1.0, -2.0, 0.0, 1.0, 0.0, 0.0, -1.0,
    ]);
}

/// HS52: min `(4 x1 - x2)^2 + (x2 + x3 - 2)^2 + (x4 - 1)^2 + (x5 - 1)^2` s.t.
/// `x1 + 3 x2 = 0`, `x3 + x4 - 2 x5 = 0`, `x2 - x5 = 0`; `x0 = (2, 2, 2, 2, 2)`,
/// `x* = (-33, 11, 180, -158, 11)/349`, `f* = 1859/349`.
fn hs52() -> HsProblem {
    fn f(x: &[f64]) -> f64 {
        (4.0 * x[0] - x[1]).powi(2)
            + (x[1] + x[2] - 2.0).powi(2)
            + (x[3] - 1.0).powi(2)
            + (x[4] - 1.0).powi(2)
    }
    fn g(x: &[f64], g: &mut [f64]) {
        let a = 2.0 * (4.0 * x[0] - x[1]);
        let b = 2.0 * (x[1] + x[2] - 2.0);
        g.copy_from_slice(&[4.0 * a, -a + b, b, 2.0 * (x[3] - 1.0), 2.0 * (x[4] - 1.0)]);
    }
    HsProblem {
        kind: ProblemKind::Equality,
        num_eq: 3,
        x0: vec![2.0; 5],
        x0_feasible: false,
        f_star: 1859.0 / 349.0,
        x_star: Some([-33.0, 11.0, 180.0, -158.0, 11.0].iter().map(|v| v / 349.0).collect()),
        objective: f,
        gradient: g,
        constraints: hs52_constraints,
        constraint_jacobian: hs52_jacobian,
        notes: "x0 infeasible. f* = 1859/349, x* exact (rationals) as published.",
        ..base(52, "HS52", 5)
    }
}

/// HS53: the objective of HS51 with the constraints of HS52 and `-10 <= xi <= 10`;
/// `x0 = (2, 2, 2, 2, 2)`, `x* = (-33, 11, 27, -5, 11)/43`, `f* = 176/43`.
fn hs53() -> HsProblem {
    HsProblem {
        kind: ProblemKind::Equality,
        num_eq: 3,
        lower: vec![-10.0; 5],
        upper: vec![10.0; 5],
        x0: vec![2.0; 5],
        x0_feasible: false,
        f_star: 176.0 / 43.0,
        x_star: Some([-33.0, 11.0, 27.0, -5.0, 11.0].iter().map(|v| v / 43.0).collect()),
        objective: hs51_objective,
        gradient: hs51_gradient,
        constraints: hs52_constraints,
        constraint_jacobian: hs52_jacobian,
        notes: "x0 infeasible. f* = 176/43, x* exact (rationals) as published. The objective \
                is (x1 - x2)^2 + ... (that of HS51), not (4 x1 - x2)^2 (that of HS52): with the \
                latter f(x*) = 14.1, with the former exactly 176/43, which settles it.",
        ..base(53, "HS53", 5)
    }
}

/// HS56: min `-x1 x2 x3` s.t. `x1 - 4.2 sin^2 x4 = 0`, `x2 - 4.2 sin^2 x5 = 0`,
/// `x3 - 4.2 sin^2 x6 = 0`, `x1 + 2 x2 + 2 x3 - 7.2 sin^2 x7 = 0`;
/// `x0 = (1, 1, 1, a, a, a, b)` with `a = asin sqrt(1/4.2)`, `b = asin sqrt(5/7.2)`;
/// `x* = (2.4, 1.2, 1.2, asin sqrt(4/7), asin sqrt(2/7), asin sqrt(2/7), pi/2)`, `f* = -3.456`.
fn hs56() -> HsProblem {
    fn f(x: &[f64]) -> f64 {
        -x[0] * x[1] * x[2]
    }
    fn g(x: &[f64], g: &mut [f64]) {
        g.copy_from_slice(&[-x[1] * x[2], -x[0] * x[2], -x[0] * x[1], 0.0, 0.0, 0.0, 0.0]);
    }
    fn c(x: &[f64], c: &mut [f64]) {
        c[0] = x[0] - 4.2 * x[3].sin().powi(2);
        c[1] = x[1] - 4.2 * x[4].sin().powi(2);
        c[2] = x[2] - 4.2 * x[5].sin().powi(2);
        c[3] = x[0] + 2.0 * x[1] + 2.0 * x[2] - 7.2 * x[6].sin().powi(2);
    }
    fn j(x: &[f64], j: &mut [f64]) {
        // d/dt sin^2 t = sin 2t.
        j.fill(0.0);
        let n = 7;
        j[0] = 1.0;
        j[3] = -4.2 * (2.0 * x[3]).sin();
        j[n + 1] = 1.0;
        j[n + 4] = -4.2 * (2.0 * x[4]).sin();
        j[2 * n + 2] = 1.0;
        j[2 * n + 5] = -4.2 * (2.0 * x[5]).sin();
        j[3 * n] = 1.0;
        j[3 * n + 1] = 2.0;
        j[3 * n + 2] = 2.0;
        j[3 * n + 6] = -7.2 * (2.0 * x[6]).sin();
    }
    let a = (1.0f64 / 4.2).sqrt().asin();
    let b = (5.0f64 / 7.2).sqrt().asin();
    HsProblem {
        kind: ProblemKind::Equality,
        num_eq: 4,
        x0: vec![1.0, 1.0, 1.0, a, a, a, b],
        f_star: -3.456,
        x_star: Some(vec![
            2.4,
            1.2,
            1.2,
            (4.0f64 / 7.0).sqrt().asin(),
            (2.0f64 / 7.0).sqrt().asin(),
            (2.0f64 / 7.0).sqrt().asin(),
            std::f64::consts::FRAC_PI_2,
        ]),
        objective: f,
        gradient: g,
        constraints: c,
        constraint_jacobian: j,
        notes: "x0 is feasible (each equality holds by the choice of a and b). f* = -3.456, x* \
                exact as published; the angles x4..x7 are determined only up to sign and \
                multiples of pi.",
        ..base(56, "HS56", 7)
    }
}
