//! HS76-HS81, HS83 and HS93 (four to six variables).

use super::{INF, base, product_except};
use crate::{HsProblem, ProblemKind};

pub(super) fn all() -> Vec<HsProblem> {
    vec![hs76(), hs77(), hs78(), hs79(), hs80(), hs81(), hs83(), hs93()]
}

/// HS76: min `x1^2 + 0.5 x2^2 + x3^2 + 0.5 x4^2 - x1 x3 + x3 x4 - x1 - 3 x2 + x3 - x4` s.t.
/// `5 - x1 - 2 x2 - x3 - x4 >= 0`, `4 - 3 x1 - x2 - 2 x3 + x4 >= 0`, `x2 + 4 x3 - 1.5 >= 0`,
/// `xi >= 0`; `x0 = (0.5, 0.5, 0.5, 0.5)`, `f* = -4.681818181`.
fn hs76() -> HsProblem {
    fn f(x: &[f64]) -> f64 {
        x[0] * x[0] + 0.5 * x[1] * x[1] + x[2] * x[2] + 0.5 * x[3] * x[3] - x[0] * x[2]
            + x[2] * x[3]
            - x[0]
            - 3.0 * x[1]
            + x[2]
            - x[3]
    }
    fn g(x: &[f64], g: &mut [f64]) {
        g.copy_from_slice(&[
            2.0 * x[0] - x[2] - 1.0,
            x[1] - 3.0,
            2.0 * x[2] - x[0] + x[3] + 1.0,
            x[3] + x[2] - 1.0,
        ]);
    }
    fn c(x: &[f64], c: &mut [f64]) {
        c[0] = 5.0 - x[0] - 2.0 * x[1] - x[2] - x[3];
        c[1] = 4.0 - 3.0 * x[0] - x[1] - 2.0 * x[2] + x[3];
        c[2] = x[1] + 4.0 * x[2] - 1.5;
    }
    fn j(_: &[f64], j: &mut [f64]) {
        j.copy_from_slice(&[-1.0, -2.0, -1.0, -1.0, -3.0, -1.0, -2.0, 1.0, 0.0, 1.0, 4.0, 0.0]);
    }
    HsProblem {
        kind: ProblemKind::Inequality,
        num_ineq: 3,
        lower: vec![0.0; 4],
        upper: vec![INF; 4],
        x0: vec![0.5; 4],
        f_star: -4.681818181,
        x_star: Some(vec![0.2727273, 2.090909, -0.26e-10, 0.5454545]),
        objective: f,
        gradient: g,
        constraints: c,
        constraint_jacobian: j,
        notes: "x0 feasible. Published f* and x* kept as printed (x3* = -0.26e-10 lies 2.6e-11 \
                below its bound 0); the exact solution is x* = (3/11, 23/11, 0, 6/11), \
                f* = -103/22 = -4.681818181818.",
        ..base(76, "HS76", 4)
    }
}

/// HS77: min `(x1 - 1)^2 + (x1 - x2)^2 + (x3 - 1)^2 + (x4 - 1)^4 + (x5 - 1)^6` s.t.
/// `x1^2 x4 + sin(x4 - x5) - 2 sqrt 2 = 0`, `x2 + x3^4 x4^2 - 8 - sqrt 2 = 0`;
/// `x0 = (2, 2, 2, 2, 2)`, `f* = 0.24150513`.
fn hs77() -> HsProblem {
    fn f(x: &[f64]) -> f64 {
        (x[0] - 1.0).powi(2)
            + (x[0] - x[1]).powi(2)
            + (x[2] - 1.0).powi(2)
            + (x[3] - 1.0).powi(4)
            + (x[4] - 1.0).powi(6)
    }
    fn g(x: &[f64], g: &mut [f64]) {
        let d = 2.0 * (x[0] - x[1]);
        g.copy_from_slice(&[
            2.0 * (x[0] - 1.0) + d,
            -d,
            2.0 * (x[2] - 1.0),
            4.0 * (x[3] - 1.0).powi(3),
            6.0 * (x[4] - 1.0).powi(5),
        ]);
    }
    fn c(x: &[f64], c: &mut [f64]) {
        let r2 = std::f64::consts::SQRT_2;
        c[0] = x[0] * x[0] * x[3] + (x[3] - x[4]).sin() - 2.0 * r2;
        c[1] = x[1] + x[2].powi(4) * x[3] * x[3] - 8.0 - r2;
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
        x0: vec![2.0; 5],
        x0_feasible: false,
        f_star: 0.24150513,
        x_star: Some(vec![1.166172, 1.182111, 1.380257, 1.506036, 0.6109203]),
        objective: f,
        gradient: g,
        constraints: c,
        constraint_jacobian: j,
        notes: "x0 infeasible. Published f* (8 digits) and x* (7 digits); the equalities hold \
                at x* only to 4e-6 (scaled residual 1.5e-7, consistent with 7 digits). \
                Recomputed optimum 0.24150512879.",
        ..base(77, "HS77", 5)
    }
}

/// Constraints of HS78, HS80 and HS81: `sum xi^2 - 10 = 0`, `x2 x3 - 5 x4 x5 = 0`,
/// `x1^3 + x2^3 + 1 = 0`.
fn hs78_constraints(x: &[f64], c: &mut [f64]) {
    c[0] = x.iter().map(|v| v * v).sum::<f64>() - 10.0;
    c[1] = x[1] * x[2] - 5.0 * x[3] * x[4];
    c[2] = x[0].powi(3) + x[1].powi(3) + 1.0;
}

/// Jacobian of [`hs78_constraints`].
fn hs78_jacobian(x: &[f64], j: &mut [f64]) {
    j.copy_from_slice(&[
        2.0 * x[0],
        2.0 * x[1],
        2.0 * x[2],
        2.0 * x[3],
        2.0 * x[4],
        0.0,
        x[2],
        x[1],
        -5.0 * x[4],
        -5.0 * x[3],
        3.0 * x[0] * x[0],
        3.0 * x[1] * x[1],
        0.0,
        0.0,
        0.0,
    ]);
}

/// The published optimum of HS78, also that of HS80 and HS81.
const HS78_X_STAR: [f64; 5] = [-1.717143, 1.595709, 1.827247, -0.7636413, -0.7636450];

/// Bounds of HS80 and HS81: `-2.3 <= x1, x2 <= 2.3`, `-3.2 <= x3, x4, x5 <= 3.2`.
const HS80_UPPER: [f64; 5] = [2.3, 2.3, 3.2, 3.2, 3.2];

/// HS78: min `x1 x2 x3 x4 x5` s.t. the constraints of [`hs78_constraints`];
/// `x0 = (-2, 1.5, 2, -1, -1)`, `f* = -2.91970041`.
fn hs78() -> HsProblem {
    fn f(x: &[f64]) -> f64 {
        x.iter().product()
    }
    fn g(x: &[f64], g: &mut [f64]) {
        for (i, gi) in g.iter_mut().enumerate() {
            *gi = product_except(x, i);
        }
    }
    HsProblem {
        kind: ProblemKind::Equality,
        num_eq: 3,
        x0: vec![-2.0, 1.5, 2.0, -1.0, -1.0],
        x0_feasible: false,
        f_star: -2.91970041,
        x_star: Some(HS78_X_STAR.to_vec()),
        objective: f,
        gradient: g,
        constraints: hs78_constraints,
        constraint_jacobian: hs78_jacobian,
        notes: "x0 infeasible. Published f* (9 digits) and x* (7 digits); recomputed optimum \
                -2.91970040896.",
        ..base(78, "HS78", 5)
    }
}

/// HS79: min `(x1 - 1)^2 + (x1 - x2)^2 + (x2 - x3)^2 + (x3 - x4)^4 + (x4 - x5)^4` s.t.
/// `x1 + x2^2 + x3^3 - 2 - 3 sqrt 2 = 0`, `x2 - x3^2 + x4 + 2 - 2 sqrt 2 = 0`, `x1 x5 - 2 = 0`;
/// `x0 = (2, 2, 2, 2, 2)`, `f* = 0.0787768209`.
fn hs79() -> HsProblem {
    fn f(x: &[f64]) -> f64 {
        (x[0] - 1.0).powi(2)
            + (x[0] - x[1]).powi(2)
            + (x[1] - x[2]).powi(2)
            + (x[2] - x[3]).powi(4)
            + (x[3] - x[4]).powi(4)
    }
    fn g(x: &[f64], g: &mut [f64]) {
        let a = 2.0 * (x[0] - x[1]);
        let b = 2.0 * (x[1] - x[2]);
        let p = 4.0 * (x[2] - x[3]).powi(3);
        let q = 4.0 * (x[3] - x[4]).powi(3);
        g.copy_from_slice(&[2.0 * (x[0] - 1.0) + a, -a + b, -b + p, -p + q, -q]);
    }
    fn c(x: &[f64], c: &mut [f64]) {
        let r2 = std::f64::consts::SQRT_2;
        c[0] = x[0] + x[1] * x[1] + x[2].powi(3) - 2.0 - 3.0 * r2;
        c[1] = x[1] - x[2] * x[2] + x[3] + 2.0 - 2.0 * r2;
        c[2] = x[0] * x[4] - 2.0;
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
    HsProblem {
        kind: ProblemKind::Equality,
        num_eq: 3,
        x0: vec![2.0; 5],
        x0_feasible: false,
        f_star: 0.0787768209,
        x_star: Some(vec![1.191127, 1.362603, 1.472818, 1.635017, 1.679081]),
        objective: f,
        gradient: g,
        constraints: c,
        constraint_jacobian: j,
        notes: "x0 infeasible. Published f* (9 digits) and x* (7 digits; equality residuals \
                1.3e-6, scaled 2.6e-7). Recomputed optimum 0.0787768208711.",
        ..base(79, "HS79", 5)
    }
}

/// HS80: min `exp(x1 x2 x3 x4 x5)` s.t. the constraints of [`hs78_constraints`],
/// `-2.3 <= x1, x2 <= 2.3`, `-3.2 <= x3, x4, x5 <= 3.2`; `x0 = (-2, 2, 2, -1, -1)`,
/// `f* = 0.0539498478`.
fn hs80() -> HsProblem {
    fn f(x: &[f64]) -> f64 {
        x.iter().product::<f64>().exp()
    }
    fn g(x: &[f64], g: &mut [f64]) {
        let e = x.iter().product::<f64>().exp();
        for (i, gi) in g.iter_mut().enumerate() {
            *gi = e * product_except(x, i);
        }
    }
    HsProblem {
        kind: ProblemKind::Equality,
        num_eq: 3,
        lower: HS80_UPPER.iter().map(|v| -v).collect(),
        upper: HS80_UPPER.to_vec(),
        x0: vec![-2.0, 2.0, 2.0, -1.0, -1.0],
        x0_feasible: false,
        f_star: 0.0539498478,
        x_star: Some(HS78_X_STAR.to_vec()),
        objective: f,
        gradient: g,
        constraints: hs78_constraints,
        constraint_jacobian: hs78_jacobian,
        notes: "x0 infeasible. Published f* (9 digits), x* that of HS78; recomputed optimum \
                0.0539498477703.",
        ..base(80, "HS80", 5)
    }
}

/// HS81: min `exp(x1 x2 x3 x4 x5) - 0.5 (x1^3 + x2^3 + 1)^2` s.t. the constraints and bounds
/// of HS80; `x0 = (-2, 2, 2, -1, -1)`, `f* = 0.0539498478`.
fn hs81() -> HsProblem {
    fn f(x: &[f64]) -> f64 {
        x.iter().product::<f64>().exp() - 0.5 * (x[0].powi(3) + x[1].powi(3) + 1.0).powi(2)
    }
    fn g(x: &[f64], g: &mut [f64]) {
        let e = x.iter().product::<f64>().exp();
        let s = x[0].powi(3) + x[1].powi(3) + 1.0;
        for (i, gi) in g.iter_mut().enumerate() {
            *gi = e * product_except(x, i);
        }
        g[0] -= s * 3.0 * x[0] * x[0];
        g[1] -= s * 3.0 * x[1] * x[1];
    }
    HsProblem {
        kind: ProblemKind::Equality,
        num_eq: 3,
        lower: HS80_UPPER.iter().map(|v| -v).collect(),
        upper: HS80_UPPER.to_vec(),
        x0: vec![-2.0, 2.0, 2.0, -1.0, -1.0],
        x0_feasible: false,
        f_star: 0.0539498478,
        x_star: Some(HS78_X_STAR.to_vec()),
        objective: f,
        gradient: g,
        constraints: hs78_constraints,
        constraint_jacobian: hs78_jacobian,
        notes: "x0 infeasible. Published f* (9 digits), x* that of HS78 (the extra term vanishes \
                on the third equality); recomputed optimum 0.0539498477703.",
        ..base(81, "HS81", 5)
    }
}

/// The three ranged expressions of HS83 at `x`.
fn hs83_ranges(x: &[f64]) -> [f64; 3] {
    [
        85.334407 + 0.0056858 * x[1] * x[4] + 0.0006262 * x[0] * x[3] - 0.0022053 * x[2] * x[4],
        80.51249 + 0.0071317 * x[1] * x[4] + 0.0029955 * x[0] * x[1] + 0.0021813 * x[2] * x[2],
        9.300961 + 0.0047026 * x[2] * x[4] + 0.0012547 * x[0] * x[2] + 0.0019085 * x[2] * x[3],
    ]
}

/// HS83 (Colville 3): min `5.3578547 x3^2 + 0.8356891 x1 x5 + 37.293239 x1 - 40792.141` s.t.
/// `0 <= r1 <= 92`, `90 <= r2 <= 110`, `20 <= r3 <= 25` with
/// `r1 = 85.334407 + 0.0056858 x2 x5 + 0.0006262 x1 x4 - 0.0022053 x3 x5`,
/// `r2 = 80.51249 + 0.0071317 x2 x5 + 0.0029955 x1 x2 + 0.0021813 x3^2`,
/// `r3 = 9.300961 + 0.0047026 x3 x5 + 0.0012547 x1 x3 + 0.0019085 x3 x4`
/// (six inequalities: `r1`, `92 - r1`, `r2 - 90`, `110 - r2`, `r3 - 20`, `25 - r3`),
/// `78 <= x1 <= 102`, `33 <= x2 <= 45`, `27 <= x3, x4, x5 <= 45`;
/// `x0 = (78, 33, 27, 27, 27)`, `f* = -30665.53867`.
fn hs83() -> HsProblem {
    fn f(x: &[f64]) -> f64 {
        5.3578547 * x[2] * x[2] + 0.8356891 * x[0] * x[4] + 37.293239 * x[0] - 40792.141
    }
    fn g(x: &[f64], g: &mut [f64]) {
        g.copy_from_slice(&[
            0.8356891 * x[4] + 37.293239,
            0.0,
            2.0 * 5.3578547 * x[2],
            0.0,
            0.8356891 * x[0],
        ]);
    }
    fn c(x: &[f64], c: &mut [f64]) {
        let [r1, r2, r3] = hs83_ranges(x);
        c.copy_from_slice(&[r1, 92.0 - r1, r2 - 90.0, 110.0 - r2, r3 - 20.0, 25.0 - r3]);
    }
    fn j(x: &[f64], j: &mut [f64]) {
        let d1 = [
            0.0006262 * x[3],
            0.0056858 * x[4],
            -0.0022053 * x[4],
            0.0006262 * x[0],
            0.0056858 * x[1] - 0.0022053 * x[2],
        ];
        let d2 = [
            0.0029955 * x[1],
            0.0071317 * x[4] + 0.0029955 * x[0],
            2.0 * 0.0021813 * x[2],
            0.0,
            0.0071317 * x[1],
        ];
        let d3 = [
            0.0012547 * x[2],
            0.0,
            0.0047026 * x[4] + 0.0012547 * x[0] + 0.0019085 * x[3],
            0.0019085 * x[2],
            0.0047026 * x[2],
        ];
        for (k, d) in [d1, d2, d3].iter().enumerate() {
            for i in 0..5 {
                j[2 * k * 5 + i] = d[i];
                j[(2 * k + 1) * 5 + i] = -d[i];
            }
        }
    }
    HsProblem {
        kind: ProblemKind::Inequality,
        num_ineq: 6,
        lower: vec![78.0, 33.0, 27.0, 27.0, 27.0],
        upper: vec![102.0, 45.0, 45.0, 45.0, 45.0],
        x0: vec![78.0, 33.0, 27.0, 27.0, 27.0],
        x0_feasible: false,
        f_star: -30665.53867,
        x_star: Some(vec![78.0, 33.0, 29.99526, 45.0, 36.77581]),
        objective: f,
        gradient: g,
        constraints: c,
        constraint_jacobian: j,
        notes: "x0 (all variables at their lower bounds) violates r3 >= 20, as published. \
                Published f* (10 digits) and x* (7 digits); recomputed optimum -30665.5386718.",
        ..base(83, "HS83", 5)
    }
}

/// HS93 (transformer design): min `0.0204 x1 x4 a + 0.0187 x2 x3 b + 0.0607 x1 x4 x5^2 a
/// + 0.0437 x2 x3 x6^2 b` with `a = x1 + x2 + x3`, `b = x1 + 1.57 x2 + x4`, s.t.
/// `0.001 x1 x2 x3 x4 x5 x6 - 2.07 >= 0`, `1 - 0.00062 x1 x4 x5^2 a - 0.00058 x2 x3 x6^2 b >= 0`,
/// `xi >= 0`; `x0 = (5.54, 4.4, 12.02, 11.82, 0.702, 0.852)`, `f* = 135.075961`.
fn hs93() -> HsProblem {
    /// `p u a + q v b` and its gradient, with `u = x1 x4`, `v = x2 x3`, for coefficients `p`,
    /// `q` that do not depend on x1..x4 (x5, x6 enter through `p`, `q` and are handled by the
    /// callers).
    fn pq_gradient(x: &[f64], p: f64, q: f64) -> [f64; 4] {
        let a = x[0] + x[1] + x[2];
        let b = x[0] + 1.57 * x[1] + x[3];
        let u = x[0] * x[3];
        let v = x[1] * x[2];
        [
            p * (x[3] * a + u) + q * v,
            p * u + q * (x[2] * b + 1.57 * v),
            p * u + q * x[1] * b,
            p * x[0] * a + q * v,
        ]
    }
    fn f(x: &[f64]) -> f64 {
        let a = x[0] + x[1] + x[2];
        let b = x[0] + 1.57 * x[1] + x[3];
        0.0204 * x[0] * x[3] * a
            + 0.0187 * x[1] * x[2] * b
            + 0.0607 * x[0] * x[3] * x[4] * x[4] * a
            + 0.0437 * x[1] * x[2] * x[5] * x[5] * b
    }
    fn g(x: &[f64], g: &mut [f64]) {
        let a = x[0] + x[1] + x[2];
        let b = x[0] + 1.57 * x[1] + x[3];
        let d = pq_gradient(x, 0.0204 + 0.0607 * x[4] * x[4], 0.0187 + 0.0437 * x[5] * x[5]);
        g[..4].copy_from_slice(&d);
        g[4] = 2.0 * 0.0607 * x[4] * x[0] * x[3] * a;
        g[5] = 2.0 * 0.0437 * x[5] * x[1] * x[2] * b;
    }
    fn c(x: &[f64], c: &mut [f64]) {
        let a = x[0] + x[1] + x[2];
        let b = x[0] + 1.57 * x[1] + x[3];
        c[0] = 0.001 * x.iter().product::<f64>() - 2.07;
        c[1] =
            1.0 - 0.00062 * x[0] * x[3] * x[4] * x[4] * a - 0.00058 * x[1] * x[2] * x[5] * x[5] * b;
    }
    fn j(x: &[f64], j: &mut [f64]) {
        let a = x[0] + x[1] + x[2];
        let b = x[0] + 1.57 * x[1] + x[3];
        for (i, ji) in j[..6].iter_mut().enumerate() {
            *ji = 0.001 * product_except(x, i);
        }
        let d = pq_gradient(x, 0.00062 * x[4] * x[4], 0.00058 * x[5] * x[5]);
        for (ji, di) in j[6..10].iter_mut().zip(d) {
            *ji = -di;
        }
        j[10] = -2.0 * 0.00062 * x[4] * x[0] * x[3] * a;
        j[11] = -2.0 * 0.00058 * x[5] * x[1] * x[2] * b;
    }
    HsProblem {
        kind: ProblemKind::Inequality,
        num_ineq: 2,
        lower: vec![0.0; 6],
        upper: vec![INF; 6],
        x0: vec![5.54, 4.4, 12.02, 11.82, 0.702, 0.852],
        f_star: 135.075961,
        x_star: Some(vec![5.332666, 4.656744, 10.43299, 12.08230, 0.7526074, 0.87865084]),
        objective: f,
        gradient: g,
        constraints: c,
        constraint_jacobian: j,
        notes: "x0 feasible. Published f* (9 digits) and x* (7 digits); f(x*) = 135.0758749 \
                (x* is slightly infeasible, scaled residual 1.4e-7). Recomputed optimum \
                135.075962716 (1.3e-8 above the published f*).",
        ..base(93, "HS93", 6)
    }
}
