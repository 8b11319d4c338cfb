//! HS100, HS104-HS106, HS108 and HS110 (seven to ten variables).

use super::{INF, base, no_constraints};
use crate::{HsProblem, ProblemKind};

pub(super) fn all() -> Vec<HsProblem> {
    vec![hs100(), hs104(), hs105(), hs106(), hs108(), hs110()]
}

/// HS100: min `(x1 - 10)^2 + 5 (x2 - 12)^2 + x3^4 + 3 (x4 - 11)^2 + 10 x5^6 + 7 x6^2 + x7^4
/// - 4 x6 x7 - 10 x6 - 8 x7` s.t. `127 - 2 x1^2 - 3 x2^4 - x3 - 4 x4^2 - 5 x5 >= 0`,
/// `282 - 7 x1 - 3 x2 - 10 x3^2 - x4 + x5 >= 0`, `196 - 23 x1 - x2^2 - 6 x6^2 + 8 x7 >= 0`,
/// `-4 x1^2 - x2^2 + 3 x1 x2 - 2 x3^2 - 5 x6 + 11 x7 >= 0`; `x0 = (1, 2, 0, 4, 0, 1, 1)`,
/// `f* = 680.6300573`.
fn hs100() -> HsProblem {
    fn f(x: &[f64]) -> f64 {
        (x[0] - 10.0).powi(2)
            + 5.0 * (x[1] - 12.0).powi(2)
            + x[2].powi(4)
            + 3.0 * (x[3] - 11.0).powi(2)
            + 10.0 * x[4].powi(6)
            + 7.0 * x[5] * x[5]
            + x[6].powi(4)
            - 4.0 * x[5] * x[6]
            - 10.0 * x[5]
            - 8.0 * x[6]
    }
    fn g(x: &[f64], g: &mut [f64]) {
        g.copy_from_slice(&[
            2.0 * (x[0] - 10.0),
            10.0 * (x[1] - 12.0),
            4.0 * x[2].powi(3),
            6.0 * (x[3] - 11.0),
            60.0 * x[4].powi(5),
            14.0 * x[5] - 4.0 * x[6] - 10.0,
            4.0 * x[6].powi(3) - 4.0 * x[5] - 8.0,
        ]);
    }
    fn c(x: &[f64], c: &mut [f64]) {
        c[0] =
            127.0 - 2.0 * x[0] * x[0] - 3.0 * x[1].powi(4) - x[2] - 4.0 * x[3] * x[3] - 5.0 * x[4];
        c[1] = 282.0 - 7.0 * x[0] - 3.0 * x[1] - 10.0 * x[2] * x[2] - x[3] + x[4];
        c[2] = 196.0 - 23.0 * x[0] - x[1] * x[1] - 6.0 * x[5] * x[5] + 8.0 * x[6];
        c[3] =
            -4.0 * x[0] * x[0] - x[1] * x[1] + 3.0 * x[0] * x[1] - 2.0 * x[2] * x[2] - 5.0 * x[5]
                + 11.0 * x[6];
    }
    fn j(x: &[f64], j: &mut [f64]) {
        j.copy_from_slice(&[
            -4.0 * x[0],
            -12.0 * x[1].powi(3),
            -1.0,
            -8.0 * x[3],
            -5.0,
            0.0,
            0.0,
            -7.0,
            -3.0,
            -20.0 * x[2],
            -1.0,
            1.0,
            0.0,
            0.0,
            -23.0,
            -2.0 * x[1],
            0.0,
            0.0,
            0.0,
            -12.0 * x[5],
            8.0,
            -8.0 * x[0] + 3.0 * x[1],
            -2.0 * x[1] + 3.0 * x[0],
            -4.0 * x[2],
            0.0,
            0.0,
            -5.0,
            11.0,
        ]);
    }
    HsProblem {
        kind: ProblemKind::Inequality,
        num_ineq: 4,
        x0: vec![1.0, 2.0, 0.0, 4.0, 0.0, 1.0, 1.0],
        f_star: 680.6300573,
        x_star: Some(vec![
            2.330499, 1.951372, -0.4775414, 4.365726, -0.6244870, 1.038131, 1.594227,
        ]),
        objective: f,
        gradient: g,
        constraints: c,
        constraint_jacobian: j,
        notes: "x0 feasible. Published f* (10 digits) and x* (7 digits); recomputed optimum \
                680.630057363.",
        ..base(100, "HS100", 7)
    }
}

/// The objective of HS104, `0.4 x1^0.67 x7^-0.67 + 0.4 x2^0.67 x8^-0.67 + 10 - x1 - x2`.
fn hs104_objective(x: &[f64]) -> f64 {
    0.4 * x[0].powf(0.67) * x[6].powf(-0.67) + 0.4 * x[1].powf(0.67) * x[7].powf(-0.67) + 10.0
        - x[0]
        - x[1]
}

/// Gradient of [`hs104_objective`].
fn hs104_gradient(x: &[f64], g: &mut [f64]) {
    g.fill(0.0);
    g[0] = 0.4 * 0.67 * x[0].powf(-0.33) * x[6].powf(-0.67) - 1.0;
    g[1] = 0.4 * 0.67 * x[1].powf(-0.33) * x[7].powf(-0.67) - 1.0;
    g[6] = -0.4 * 0.67 * x[0].powf(0.67) * x[6].powf(-1.67);
    g[7] = -0.4 * 0.67 * x[1].powf(0.67) * x[7].powf(-1.67);
}

/// HS104 (reactor design): min `f(x) = 0.4 x1^0.67 x7^-0.67 + 0.4 x2^0.67 x8^-0.67 + 10 - x1
/// - x2` s.t. `1 - 0.0588 x5 x7 - 0.1 x1 >= 0`, `1 - 0.0588 x6 x8 - 0.1 x1 - 0.1 x2 >= 0`,
/// `1 - 4 x3/x5 - 2 x3^-0.71/x5 - 0.0588 x3^-1.3 x7 >= 0`,
/// `1 - 4 x4/x6 - 2 x4^-0.71/x6 - 0.0588 x4^-1.3 x8 >= 0`, `1 <= f(x) <= 4.2` (two rows),
/// `0.1 <= xi <= 10`; `x0 = (6, 3, 0.4, 0.2, 6, 6, 1, 0.5)`, `f* = 3.9511634396`.
fn hs104() -> HsProblem {
    fn c(x: &[f64], c: &mut [f64]) {
        let f = hs104_objective(x);
        c[0] = 1.0 - 0.0588 * x[4] * x[6] - 0.1 * x[0];
        c[1] = 1.0 - 0.0588 * x[5] * x[7] - 0.1 * x[0] - 0.1 * x[1];
        c[2] = 1.0
            - 4.0 * x[2] / x[4]
            - 2.0 * x[2].powf(-0.71) / x[4]
            - 0.0588 * x[2].powf(-1.3) * x[6];
        c[3] = 1.0
            - 4.0 * x[3] / x[5]
            - 2.0 * x[3].powf(-0.71) / x[5]
            - 0.0588 * x[3].powf(-1.3) * x[7];
        c[4] = f - 1.0;
        c[5] = 4.2 - f;
    }
    fn j(x: &[f64], j: &mut [f64]) {
        let n = 8;
        j.fill(0.0);
        j[0] = -0.1;
        j[4] = -0.0588 * x[6];
        j[6] = -0.0588 * x[4];
        j[n] = -0.1;
        j[n + 1] = -0.1;
        j[n + 5] = -0.0588 * x[7];
        j[n + 7] = -0.0588 * x[5];
        for (row, (k, s, t)) in [(2usize, 4usize, 6usize), (3, 5, 7)].iter().enumerate() {
            // 1 - 4 xk/xs - 2 xk^-0.71/xs - 0.0588 xk^-1.3 xt
            let r = (2 + row) * n;
            let (xk, xs, xt) = (x[*k], x[*s], x[*t]);
            j[r + k] = -4.0 / xs + 1.42 * xk.powf(-1.71) / xs + 1.3 * 0.0588 * xk.powf(-2.3) * xt;
            j[r + s] = (4.0 * xk + 2.0 * xk.powf(-0.71)) / (xs * xs);
            j[r + t] = -0.0588 * xk.powf(-1.3);
        }
        let mut g = [0.0; 8];
        hs104_gradient(x, &mut g);
        for i in 0..n {
            j[4 * n + i] = g[i];
            j[5 * n + i] = -g[i];
        }
    }
    HsProblem {
        kind: ProblemKind::Inequality,
        num_ineq: 6,
        lower: vec![0.1; 8],
        upper: vec![10.0; 8],
        x0: vec![6.0, 3.0, 0.4, 0.2, 6.0, 6.0, 1.0, 0.5],
        x0_feasible: false,
        f_star: 3.9511634396,
        x_star: Some(vec![
            6.465114, 2.232709, 0.6673975, 0.5957564, 5.932676, 5.527235, 1.013322, 0.4006682,
        ]),
        objective: hs104_objective,
        gradient: hs104_gradient,
        constraints: c,
        constraint_jacobian: j,
        notes: "x0 infeasible (the first two constraints are violated), as published. The range \
                1 <= f <= 4.2 follows the OptimizationProblems.jl and TOMLAB transcriptions; it is \
                inactive at x* and at x0. Published f* (11 digits) and x* (7 digits); recomputed optimum \
                3.9511634401.",
        ..base(104, "HS104", 8)
    }
}

/// The data of HS105 as (value, count) runs: `y_1 = 95`, `y_2 = 105`, `y_3..y_6 = 110`, ...,
/// `y_234 = y_235 = 250` (235 values).
const HS105_Y_RUNS: [(f64, usize); 30] = [
    (95.0, 1),
    (105.0, 1),
    (110.0, 4),
    (115.0, 4),
    (120.0, 15),
    (125.0, 15),
    (130.0, 15),
    (135.0, 13),
    (140.0, 21),
    (145.0, 12),
    (150.0, 17),
    (155.0, 4),
    (160.0, 20),
    (165.0, 8),
    (170.0, 17),
    (175.0, 8),
    (180.0, 6),
    (185.0, 6),
    (190.0, 7),
    (195.0, 4),
    (200.0, 3),
    (205.0, 3),
    (210.0, 8),
    (215.0, 1),
    (220.0, 6),
    (230.0, 5),
    (235.0, 1),
    (240.0, 7),
    (245.0, 1),
    (250.0, 2),
];

/// Calls `term(count, mix, [(w_k, s_k, z_k, d_k); 3])` for each distinct data value `y`, with
/// the component weights `w = (x1, x2, 1 - x1 - x2)`, standard deviations `s = (x6, x7, x8)`,
/// standardised values `z_k = (y - m_k)/s_k` (means `m = (x3, x4, x5)`), scaled densities
/// `d_k = exp(-z_k^2 / 2) / s_k` and `mix = sum_k w_k d_k`.
fn hs105_for_each(x: &[f64], mut term: impl FnMut(f64, f64, [(f64, f64, f64, f64); 3])) {
    let w = [x[0], x[1], 1.0 - x[0] - x[1]];
    for (y, count) in HS105_Y_RUNS {
        let mut parts = [(0.0, 0.0, 0.0, 0.0); 3];
        let mut mix = 0.0;
        for k in 0..3 {
            let s = x[5 + k];
            let z = (y - x[2 + k]) / s;
            let d = (-0.5 * z * z).exp() / s;
            parts[k] = (w[k], s, z, d);
            mix += w[k] * d;
        }
        term(count as f64, mix, parts);
    }
}

/// HS105 (maximum-likelihood mixture of three normals): min
/// `-sum_{i=1}^{235} ln((a_i + b_i + c_i) / sqrt(2 pi))` with
/// `a_i = x1/x6 exp(-(y_i - x3)^2 / (2 x6^2))`, `b_i = x2/x7 exp(-(y_i - x4)^2 / (2 x7^2))`,
/// `c_i = (1 - x1 - x2)/x8 exp(-(y_i - x5)^2 / (2 x8^2))`, s.t. `1 - x1 - x2 >= 0` and the
/// bounds `0.001 <= x1, x2 <= 0.499`, `100 <= x3 <= 180`, `130 <= x4 <= 210`,
/// `170 <= x5 <= 240`, `5 <= x6, x7, x8 <= 25`; `x0 = (0.1, 0.2, 100, 125, 175, 11.2, 13.2,
/// 15.8)`; recomputed `f* = 1136.307303574` (published 1138.416240, see the notes).
fn hs105() -> HsProblem {
    fn f(x: &[f64]) -> f64 {
        let ln_sqrt_2pi = 0.5 * (2.0 * std::f64::consts::PI).ln();
        let mut s = 0.0;
        hs105_for_each(x, |count, mix, _| s -= count * (mix.ln() - ln_sqrt_2pi));
        s
    }
    fn g(x: &[f64], g: &mut [f64]) {
        g.fill(0.0);
        hs105_for_each(x, |count, mix, p| {
            let k = count / mix;
            let [(w1, s1, z1, d1), (w2, s2, z2, d2), (w3, s3, z3, d3)] = p;
            g[0] -= k * (d1 - d3);
            g[1] -= k * (d2 - d3);
            g[2] -= k * w1 * d1 * z1 / s1;
            g[3] -= k * w2 * d2 * z2 / s2;
            g[4] -= k * w3 * d3 * z3 / s3;
            g[5] -= k * w1 * d1 * (z1 * z1 - 1.0) / s1;
            g[6] -= k * w2 * d2 * (z2 * z2 - 1.0) / s2;
            g[7] -= k * w3 * d3 * (z3 * z3 - 1.0) / s3;
        });
    }
    fn c(x: &[f64], c: &mut [f64]) {
        c[0] = 1.0 - x[0] - x[1];
    }
    fn j(_: &[f64], j: &mut [f64]) {
        j.fill(0.0);
        j[0] = -1.0;
        j[1] = -1.0;
    }
    HsProblem {
        kind: ProblemKind::Inequality,
        num_ineq: 1,
        lower: vec![0.001, 0.001, 100.0, 130.0, 170.0, 5.0, 5.0, 5.0],
        upper: vec![0.499, 0.499, 180.0, 210.0, 240.0, 25.0, 25.0, 25.0],
        x0: vec![0.1, 0.2, 100.0, 125.0, 175.0, 11.2, 13.2, 15.8],
        x0_feasible: false,
        f_star: 1136.307303574,
        x_star: Some(vec![
            0.3527630304,
            0.499,
            130.2456142,
            163.0582182,
            222.7669429,
            11.87831636,
            19.53736808,
            16.41489361,
        ]),
        objective: f,
        gradient: g,
        constraints: c,
        constraint_jacobian: j,
        notes: "x0 violates the bound x4 >= 130 (x4 = 125), as published. DISCREPANCY: with the \
                data as published (and as transcribed identically in CUTEst's HS105.SIF and \
                OptimizationProblems.jl), the published x* = (0.4128928, 0.4033526, 131.2613, \
                164.3135, 217.4222, 12.28018, 15.77170, 20.74682) gives f = 1136.670 and is not \
                stationary (df/dx8 = 0.18), and the published f* = 1138.416240 is not attained: \
                from the published x* (and in 25 random starts) the best local minimum is \
                f* = 1136.307303574 at the x_star stored here (x2 on its upper bound 0.499), \
                which is recorded as f_star. Evidence for the cause: changing the last two data \
                values y234 = y235 from 250 to 260 makes f(published x*) = 1138.416240008, the \
                published f* to 10 digits, so the published solution was computed with that \
                data; the problem definition as published is kept.",
        ..base(105, "HS105", 8)
    }
}

/// HS106 (heat exchanger design): min `x1 + x2 + x3` s.t. `1 - 0.0025 (x4 + x6) >= 0`,
/// `1 - 0.0025 (x5 + x7 - x4) >= 0`, `1 - 0.01 (x8 - x5) >= 0`,
/// `x1 x6 - 833.33252 x4 - 100 x1 + 83333.333 >= 0`,
/// `x2 x7 - 1250 x5 - x2 x4 + 1250 x4 >= 0`, `x3 x8 - 1250000 - x3 x5 + 2500 x5 >= 0`,
/// `100 <= x1 <= 10000`, `1000 <= x2, x3 <= 10000`, `10 <= x4..x8 <= 1000`;
/// `x0 = (5000, 5000, 5000, 200, 350, 150, 225, 425)`; recomputed `f* = 7049.248020508`.
fn hs106() -> HsProblem {
    fn f(x: &[f64]) -> f64 {
        x[0] + x[1] + x[2]
    }
    fn g(_: &[f64], g: &mut [f64]) {
        g.copy_from_slice(&[1.0, 1.0, 1.0, 0.0, 0.0, 0.0, 0.0, 0.0]);
    }
    fn c(x: &[f64], c: &mut [f64]) {
        c[0] = 1.0 - 0.0025 * (x[3] + x[5]);
        c[1] = 1.0 - 0.0025 * (x[4] + x[6] - x[3]);
        c[2] = 1.0 - 0.01 * (x[7] - x[4]);
        c[3] = x[0] * x[5] - 833.33252 * x[3] - 100.0 * x[0] + 83333.333;
        c[4] = x[1] * x[6] - 1250.0 * x[4] - x[1] * x[3] + 1250.0 * x[3];
        c[5] = x[2] * x[7] - 1250000.0 - x[2] * x[4] + 2500.0 * x[4];
    }
    fn j(x: &[f64], j: &mut [f64]) {
        j.copy_from_slice(&[
            0.0,
            0.0,
            0.0,
            -0.0025,
            0.0,
            -0.0025,
            0.0,
            0.0, //
            0.0,
            0.0,
            0.0,
            0.0025,
            -0.0025,
            0.0,
            -0.0025,
            0.0, //
            0.0,
            0.0,
            0.0,
            0.0,
            0.01,
            0.0,
            0.0,
            -0.01, //
            x[5] - 100.0,
            0.0,
            0.0,
            -833.33252,
            0.0,
            x[0],
            0.0,
            0.0, //
            0.0,
            x[6] - x[3],
            0.0,
            1250.0 - x[1],
            -1250.0,
            0.0,
            x[1],
            0.0, //
            0.0,
            0.0,
            x[7] - x[4],
            0.0,
            2500.0 - x[2],
            0.0,
            0.0,
            x[2],
        ]);
    }
    HsProblem {
        kind: ProblemKind::Inequality,
        num_ineq: 6,
        lower: vec![100.0, 1000.0, 1000.0, 10.0, 10.0, 10.0, 10.0, 10.0],
        upper: vec![10000.0, 10000.0, 10000.0, 1000.0, 1000.0, 1000.0, 1000.0, 1000.0],
        x0: vec![5000.0, 5000.0, 5000.0, 200.0, 350.0, 150.0, 225.0, 425.0],
        x0_feasible: false,
        f_star: 7049.248020508,
        x_star: Some(vec![
            579.3066844,
            1359.970668,
            5109.970668,
            182.0176996,
            295.6011733,
            217.9823004,
            286.4165263,
            395.6011733,
        ]),
        objective: f,
        gradient: g,
        constraints: c,
        constraint_jacobian: j,
        notes: "x0 infeasible, as published. DISCREPANCY: the 1981 book gives f* = 7049.330923 at \
                x* = (579.3167, 1359.943, 5110.071, 182.0174, 295.5985, 217.9799, 286.4162, \
                395.5979), which is feasible but not optimal: from it the optimum is \
                f* = 7049.248020508 (recomputed, 1.2e-5 lower) at the x_star stored here. The \
                lower value agrees with the 7049.24 that TOMLAB's transcription records for HS369, \
                the same heat-exchanger design in Schittkowski's 1987 collection. The problem is badly scaled (constraints of size \
                1e6 next to ones of size 1).",
        ..base(106, "HS106", 8)
    }
}

/// HS108 (largest hexagon of diameter 1): min
/// `-0.5 (x1 x4 - x2 x3 + x3 x9 - x5 x9 + x5 x8 - x6 x7)` s.t. the 13 inequalities
/// `1 - x3^2 - x4^2`, `1 - x9^2`, `1 - x5^2 - x6^2`, `1 - x1^2 - (x2 - x9)^2`,
/// `1 - (x1 - x5)^2 - (x2 - x6)^2`, `1 - (x1 - x7)^2 - (x2 - x8)^2`,
/// `1 - (x3 - x5)^2 - (x4 - x6)^2`, `1 - (x3 - x7)^2 - (x4 - x8)^2`, `1 - x7^2 - (x8 - x9)^2`,
/// `x1 x4 - x2 x3`, `x3 x9`, `-x5 x9`, `x5 x8 - x6 x7` (all `>= 0`), `x9 >= 0`;
/// `x0 = (1, ..., 1)`, `f* = -0.8660254038`.
fn hs108() -> HsProblem {
    fn f(x: &[f64]) -> f64 {
        -0.5 * (x[0] * x[3] - x[1] * x[2] + x[2] * x[8] - x[4] * x[8] + x[4] * x[7] - x[5] * x[6])
    }
    fn g(x: &[f64], g: &mut [f64]) {
        g.copy_from_slice(&[
            -0.5 * x[3],
            0.5 * x[2],
            -0.5 * (x[8] - x[1]),
            -0.5 * x[0],
            -0.5 * (x[7] - x[8]),
            0.5 * x[6],
            0.5 * x[5],
            -0.5 * x[4],
            -0.5 * (x[2] - x[4]),
        ]);
    }
    /// The 0-based variable holding one coordinate of a vertex, `None` for a zero coordinate.
    type Coordinate = Option<usize>;
    /// The distance rows `1 - (ax - bx)^2 - (ay - by)^2 >= 0` between two vertices `a`, `b`,
    /// as `(ax, ay, bx, by)`.
    const DISTANCE_ROWS: [(Coordinate, Coordinate, Coordinate, Coordinate); 9] = [
        (Some(2), Some(3), None, None),
        (None, Some(8), None, None),
        (Some(4), Some(5), None, None),
        (Some(0), Some(1), None, Some(8)),
        (Some(0), Some(1), Some(4), Some(5)),
        (Some(0), Some(1), Some(6), Some(7)),
        (Some(2), Some(3), Some(4), Some(5)),
        (Some(2), Some(3), Some(6), Some(7)),
        (Some(6), Some(7), None, Some(8)),
    ];
    fn coordinate(x: &[f64], i: Option<usize>) -> f64 {
        i.map_or(0.0, |i| x[i])
    }
    fn c(x: &[f64], c: &mut [f64]) {
        for (r, &(ax, ay, bx, by)) in DISTANCE_ROWS.iter().enumerate() {
            let dx = coordinate(x, ax) - coordinate(x, bx);
            let dy = coordinate(x, ay) - coordinate(x, by);
            c[r] = 1.0 - dx * dx - dy * dy;
        }
        c[9] = x[0] * x[3] - x[1] * x[2];
        c[10] = x[2] * x[8];
        c[11] = -x[4] * x[8];
        c[12] = x[4] * x[7] - x[5] * x[6];
    }
    fn j(x: &[f64], j: &mut [f64]) {
        let n = 9;
        j.fill(0.0);
        for (r, &(ax, ay, bx, by)) in DISTANCE_ROWS.iter().enumerate() {
            let dx = coordinate(x, ax) - coordinate(x, bx);
            let dy = coordinate(x, ay) - coordinate(x, by);
            for (idx, v) in [(ax, -2.0 * dx), (bx, 2.0 * dx), (ay, -2.0 * dy), (by, 2.0 * dy)] {
                if let Some(i) = idx {
                    j[r * n + i] += v;
                }
            }
        }
        let mut set = |r: usize, entries: &[(usize, f64)]| {
            for &(i, v) in entries {
                j[r * n + i] = v;
            }
        };
        set(9, &[(0, x[3]), (1, -x[2]), (2, -x[1]), (3, x[0])]);
        set(10, &[(2, x[8]), (8, x[2])]);
        set(11, &[(4, -x[8]), (8, -x[4])]);
        set(12, &[(4, x[7]), (5, -x[6]), (6, -x[5]), (7, x[4])]);
    }
    let mut lower = vec![-INF; 9];
    lower[8] = 0.0;
    HsProblem {
        kind: ProblemKind::Inequality,
        num_ineq: 13,
        lower,
        x0: vec![1.0; 9],
        x0_feasible: false,
        f_star: -0.8660254038,
        x_star: Some(vec![
            0.8841292, 0.4672425, 0.03742076, 0.9992996, 0.8841292, 0.4672424, 0.03742076,
            0.9992996, 0.26e-19,
        ]),
        objective: f,
        gradient: g,
        constraints: c,
        constraint_jacobian: j,
        notes: "x0 infeasible. Published f* = -0.8660254038 (= -sqrt(3)/2) and x* (7 digits). \
                The constraint 1 - x7^2 - (x8 - x9)^2 >= 0 (the ninth) is part of the problem \
                (13 constraints, active at x*); the OptimizationProblems.jl transcription omits \
                it. The solution set is not unique (rotations and reflections of the hexagon).",
        ..base(108, "HS108", 9)
    }
}

/// HS110: min `sum_{i=1}^{10} [ln^2(xi - 2) + ln^2(10 - xi)] - (prod xi)^0.2` s.t.
/// `2.001 <= xi <= 9.999`; `x0 = (9, ..., 9)`, `x* = (9.35025655, ...)`, `f* = -45.77846971`.
fn hs110() -> HsProblem {
    fn f(x: &[f64]) -> f64 {
        let s: f64 = x.iter().map(|v| (v - 2.0).ln().powi(2) + (10.0 - v).ln().powi(2)).sum();
        s - x.iter().product::<f64>().powf(0.2)
    }
    fn g(x: &[f64], g: &mut [f64]) {
        let p = x.iter().product::<f64>().powf(0.2);
        for (gi, &v) in g.iter_mut().zip(x) {
            *gi =
                2.0 * (v - 2.0).ln() / (v - 2.0) - 2.0 * (10.0 - v).ln() / (10.0 - v) - 0.2 * p / v;
        }
    }
    HsProblem {
        kind: ProblemKind::BoundOnly,
        lower: vec![2.001; 10],
        upper: vec![9.999; 10],
        x0: vec![9.0; 10],
        f_star: -45.77846971,
        x_star: Some(vec![9.35025655; 10]),
        objective: f,
        gradient: g,
        constraints: no_constraints,
        constraint_jacobian: no_constraints,
        notes: "x0 feasible. Published f* (10 digits) and x* (9 digits); recomputed optimum \
                -45.7784697074.",
        ..base(110, "HS110", 10)
    }
}
