//! HS113 and HS116-HS119 (ten to sixteen variables).

use super::{INF, base};
use crate::{HsProblem, ProblemKind};

pub(super) fn all() -> Vec<HsProblem> {
    vec![hs113(), hs116(), hs117(), hs118(), hs119()]
}

/// Writes `(column, value)` entries into row `row` of a dense row-major Jacobian with `n`
/// columns (the other entries are left as they are).
fn set_row(j: &mut [f64], n: usize, row: usize, entries: &[(usize, f64)]) {
    for &(col, v) in entries {
        j[row * n + col] = v;
    }
}

/// HS113 (Wong 2): min `x1^2 + x2^2 + x1 x2 - 14 x1 - 16 x2 + (x3 - 10)^2 + 4 (x4 - 5)^2
/// + (x5 - 3)^2 + 2 (x6 - 1)^2 + 5 x7^2 + 7 (x8 - 11)^2 + 2 (x9 - 10)^2 + (x10 - 7)^2 + 45`
/// s.t. `105 - 4 x1 - 5 x2 + 3 x7 - 9 x8 >= 0`, `-10 x1 + 8 x2 + 17 x7 - 2 x8 >= 0`,
/// `8 x1 - 2 x2 - 5 x9 + 2 x10 + 12 >= 0`,
/// `-3 (x1 - 2)^2 - 4 (x2 - 3)^2 - 2 x3^2 + 7 x4 + 120 >= 0`,
/// `-5 x1^2 - 8 x2 - (x3 - 6)^2 + 2 x4 + 40 >= 0`,
/// `-0.5 (x1 - 8)^2 - 2 (x2 - 4)^2 - 3 x5^2 + x6 + 30 >= 0`,
/// `-x1^2 - 2 (x2 - 2)^2 + 2 x1 x2 - 14 x5 + 6 x6 >= 0`,
/// `3 x1 - 6 x2 - 12 (x9 - 8)^2 + 7 x10 >= 0`;
/// `x0 = (2, 3, 5, 5, 1, 2, 7, 3, 6, 10)`, `f* = 24.3062091`.
fn hs113() -> HsProblem {
    fn f(x: &[f64]) -> f64 {
        x[0] * x[0] + x[1] * x[1] + x[0] * x[1] - 14.0 * x[0] - 16.0 * x[1]
            + (x[2] - 10.0).powi(2)
            + 4.0 * (x[3] - 5.0).powi(2)
            + (x[4] - 3.0).powi(2)
            + 2.0 * (x[5] - 1.0).powi(2)
            + 5.0 * x[6] * x[6]
            + 7.0 * (x[7] - 11.0).powi(2)
            + 2.0 * (x[8] - 10.0).powi(2)
            + (x[9] - 7.0).powi(2)
            + 45.0
    }
    fn g(x: &[f64], g: &mut [f64]) {
        g.copy_from_slice(&[
            2.0 * x[0] + x[1] - 14.0,
            2.0 * x[1] + x[0] - 16.0,
            2.0 * (x[2] - 10.0),
            8.0 * (x[3] - 5.0),
            2.0 * (x[4] - 3.0),
            4.0 * (x[5] - 1.0),
            10.0 * x[6],
            14.0 * (x[7] - 11.0),
            4.0 * (x[8] - 10.0),
            2.0 * (x[9] - 7.0),
        ]);
    }
    fn c(x: &[f64], c: &mut [f64]) {
        c[0] = 105.0 - 4.0 * x[0] - 5.0 * x[1] + 3.0 * x[6] - 9.0 * x[7];
        c[1] = -10.0 * x[0] + 8.0 * x[1] + 17.0 * x[6] - 2.0 * x[7];
        c[2] = 8.0 * x[0] - 2.0 * x[1] - 5.0 * x[8] + 2.0 * x[9] + 12.0;
        c[3] = -3.0 * (x[0] - 2.0).powi(2) - 4.0 * (x[1] - 3.0).powi(2) - 2.0 * x[2] * x[2]
            + 7.0 * x[3]
            + 120.0;
        c[4] = -5.0 * x[0] * x[0] - 8.0 * x[1] - (x[2] - 6.0).powi(2) + 2.0 * x[3] + 40.0;
        c[5] = -0.5 * (x[0] - 8.0).powi(2) - 2.0 * (x[1] - 4.0).powi(2) - 3.0 * x[4] * x[4]
            + x[5]
            + 30.0;
        c[6] = -x[0] * x[0] - 2.0 * (x[1] - 2.0).powi(2) + 2.0 * x[0] * x[1] - 14.0 * x[4]
            + 6.0 * x[5];
        c[7] = 3.0 * x[0] - 6.0 * x[1] - 12.0 * (x[8] - 8.0).powi(2) + 7.0 * x[9];
    }
    fn j(x: &[f64], j: &mut [f64]) {
        let n = 10;
        j.fill(0.0);
        set_row(j, n, 0, &[(0, -4.0), (1, -5.0), (6, 3.0), (7, -9.0)]);
        set_row(j, n, 1, &[(0, -10.0), (1, 8.0), (6, 17.0), (7, -2.0)]);
        set_row(j, n, 2, &[(0, 8.0), (1, -2.0), (8, -5.0), (9, 2.0)]);
        set_row(
            j,
            n,
            3,
            &[(0, -6.0 * (x[0] - 2.0)), (1, -8.0 * (x[1] - 3.0)), (2, -4.0 * x[2]), (3, 7.0)],
        );
        set_row(j, n, 4, &[(0, -10.0 * x[0]), (1, -8.0), (2, -2.0 * (x[2] - 6.0)), (3, 2.0)]);
        set_row(
            j,
            n,
            5,
            &[(0, -(x[0] - 8.0)), (1, -4.0 * (x[1] - 4.0)), (4, -6.0 * x[4]), (5, 1.0)],
        );
        set_row(
            j,
            n,
            6,
            &[
                (0, -2.0 * x[0] + 2.0 * x[1]),
                (1, -4.0 * (x[1] - 2.0) + 2.0 * x[0]),
                (4, -14.0),
                (5, 6.0),
            ],
        );
        set_row(j, n, 7, &[(0, 3.0), (1, -6.0), (8, -24.0 * (x[8] - 8.0)), (9, 7.0)]);
    }
    HsProblem {
        kind: ProblemKind::Inequality,
        num_ineq: 8,
        x0: vec![2.0, 3.0, 5.0, 5.0, 1.0, 2.0, 7.0, 3.0, 6.0, 10.0],
        f_star: 24.3062091,
        x_star: Some(vec![
            2.171996, 2.363683, 8.773926, 5.095984, 0.9906548, 1.430574, 1.321644, 9.828726,
            8.280092, 8.375927,
        ]),
        objective: f,
        gradient: g,
        constraints: c,
        constraint_jacobian: j,
        notes: "x0 feasible. Published f* (9 digits) and x* (7 digits); recomputed optimum \
                24.3062090681 (the well-known 24.30620906818 of this problem as 'g07').",
        ..base(113, "HS113", 10)
    }
}

/// HS116 (3-stage membrane separation): min `x11 + x12 + x13` s.t. (all `>= 0`)
/// `x3 - x2`, `x2 - x1`, `1 - 0.002 x7 + 0.002 x8`, `x11 + x12 + x13 - 50`,
/// `250 - x11 - x12 - x13`, `x13 - 1.262626 x10 + 1.231059 x3 x10`,
/// `x5 - 0.03475 x2 - 0.975 x2 x5 + 0.00975 x2^2`, `x6 - 0.03475 x3 - 0.975 x3 x6 + 0.00975 x3^2`,
/// `x4 - 0.03475 x1 - 0.975 x1 x4 + 0.00975 x1^2`, `x12 - 1.262626 x9 + 1.231059 x2 x9`,
/// `x11 - 1.262626 x8 + 1.231059 x1 x8`, `x5 x7 - x1 x8 - x4 x7 + x4 x8`,
/// `1 - 0.002 (x2 x9 + x5 x8 - x1 x8 - x6 x9) - x5 - x6`,
/// `x2 x9 - x3 x10 - x6 x9 - 500 x2 + 500 x6 + x2 x10`, `x2 - 0.9 - 0.002 (x2 x10 - x3 x10)`,
/// with bounds (see the code); `x0 = (0.5, 0.8, 0.9, 0.1, 0.14, 0.5, 489, 80, 650, 450, 150,
/// 150, 150)`; recomputed `f* = 97.58750955807` (published 97.588409).
fn hs116() -> HsProblem {
    const A: f64 = 0.002;
    const B: f64 = 1.262626;
    const C: f64 = 1.231059;
    const D: f64 = 0.03475;
    const E: f64 = 0.975;
    const F: f64 = 0.00975;
    fn f(x: &[f64]) -> f64 {
        x[10] + x[11] + x[12]
    }
    fn g(_: &[f64], g: &mut [f64]) {
        g.fill(0.0);
        g[10] = 1.0;
        g[11] = 1.0;
        g[12] = 1.0;
    }
    fn c(x: &[f64], c: &mut [f64]) {
        let (x1, x2, x3, x4, x5, x6, x7) = (x[0], x[1], x[2], x[3], x[4], x[5], x[6]);
        let (x8, x9, x10, x11, x12, x13) = (x[7], x[8], x[9], x[10], x[11], x[12]);
        c.copy_from_slice(&[
            x3 - x2,
            x2 - x1,
            1.0 - A * x7 + A * x8,
            x11 + x12 + x13 - 50.0,
            250.0 - x11 - x12 - x13,
            x13 - B * x10 + C * x3 * x10,
            x5 - D * x2 - E * x2 * x5 + F * x2 * x2,
            x6 - D * x3 - E * x3 * x6 + F * x3 * x3,
            x4 - D * x1 - E * x1 * x4 + F * x1 * x1,
            x12 - B * x9 + C * x2 * x9,
            x11 - B * x8 + C * x1 * x8,
            x5 * x7 - x1 * x8 - x4 * x7 + x4 * x8,
            1.0 - A * (x2 * x9 + x5 * x8 - x1 * x8 - x6 * x9) - x5 - x6,
            x2 * x9 - x3 * x10 - x6 * x9 - 500.0 * x2 + 500.0 * x6 + x2 * x10,
            x2 - 0.9 - A * (x2 * x10 - x3 * x10),
        ]);
    }
    fn j(x: &[f64], j: &mut [f64]) {
        let (x1, x2, x3, x4, x5, x6, x7) = (x[0], x[1], x[2], x[3], x[4], x[5], x[6]);
        let (x8, x9, x10) = (x[7], x[8], x[9]);
        let n = 13;
        j.fill(0.0);
        set_row(j, n, 0, &[(1, -1.0), (2, 1.0)]);
        set_row(j, n, 1, &[(0, -1.0), (1, 1.0)]);
        set_row(j, n, 2, &[(6, -A), (7, A)]);
        set_row(j, n, 3, &[(10, 1.0), (11, 1.0), (12, 1.0)]);
        set_row(j, n, 4, &[(10, -1.0), (11, -1.0), (12, -1.0)]);
        set_row(j, n, 5, &[(2, C * x10), (9, -B + C * x3), (12, 1.0)]);
        set_row(j, n, 6, &[(1, -D - E * x5 + 2.0 * F * x2), (4, 1.0 - E * x2)]);
        set_row(j, n, 7, &[(2, -D - E * x6 + 2.0 * F * x3), (5, 1.0 - E * x3)]);
        set_row(j, n, 8, &[(0, -D - E * x4 + 2.0 * F * x1), (3, 1.0 - E * x1)]);
        set_row(j, n, 9, &[(1, C * x9), (8, -B + C * x2), (11, 1.0)]);
        set_row(j, n, 10, &[(0, C * x8), (7, -B + C * x1), (10, 1.0)]);
        set_row(j, n, 11, &[(0, -x8), (3, -x7 + x8), (4, x7), (6, x5 - x4), (7, -x1 + x4)]);
        set_row(
            j,
            n,
            12,
            &[
                (0, A * x8),
                (1, -A * x9),
                (4, -A * x8 - 1.0),
                (5, A * x9 - 1.0),
                (7, -A * (x5 - x1)),
                (8, -A * (x2 - x6)),
            ],
        );
        set_row(
            j,
            n,
            13,
            &[(1, x9 - 500.0 + x10), (2, -x10), (5, -x9 + 500.0), (8, x2 - x6), (9, x2 - x3)],
        );
        set_row(j, n, 14, &[(1, 1.0 - A * x10), (2, A * x10), (9, -A * (x2 - x3))]);
    }
    HsProblem {
        kind: ProblemKind::Inequality,
        num_ineq: 15,
        lower: vec![0.1, 0.1, 0.1, 0.0001, 0.1, 0.1, 0.1, 0.1, 500.0, 0.1, 1.0, 0.0001, 0.0001],
        upper: vec![
            1.0, 1.0, 1.0, 0.1, 0.9, 0.9, 1000.0, 1000.0, 1000.0, 500.0, 150.0, 150.0, 150.0,
        ],
        x0: vec![0.5, 0.8, 0.9, 0.1, 0.14, 0.5, 489.0, 80.0, 650.0, 450.0, 150.0, 150.0, 150.0],
        x0_feasible: false,
        f_star: 97.58750955807,
        x_star: Some(vec![
            0.8037731574,
            0.8999858007,
            0.9709824355,
            0.1,
            0.1908131762,
            0.4606547828,
            574.0775736,
            74.07757358,
            500.0161602,
            0.1,
            20.2330907,
            77.34768993,
            0.006728933396,
        ]),
        objective: f,
        gradient: g,
        constraints: c,
        constraint_jacobian: j,
        notes: "x0 infeasible, as published. DISCREPANCY: the published f* = 97.588409 at \
                x* = (0.8037703, 0.8999860, 0.9709724, 0.09999952, 0.1908154, 0.4605717, \
                574.0803, 74.08043, 500.0162, 0.1, 20.23413, 77.34755, 0.00673039) is not the \
                minimum: refining from it gives f* = 97.58750955807 (9.2e-6 lower, feasible to \
                4e-12) at the x_star stored here, with x4 = 0.1 on its upper bound; a global \
                search in TOMLAB's transcription reports the same 97.5875095537. The published \
                x* itself is feasible only to 3e-5. The 'range' 50 <= x11 + x12 + x13 <= 250 is \
                two rows here.",
        ..base(116, "HS116", 13)
    }
}

/// Data of HS117: `A` (10 x 5, rows k, columns j), `b` (10), `C` (5 x 5, symmetric), `d`, `e`.
pub(super) const HS117_A: [[f64; 5]; 10] = [
    [-16.0, 2.0, 0.0, 1.0, 0.0],
    [0.0, -2.0, 0.0, 4.0, 2.0],
    [-3.5, 0.0, 2.0, 0.0, 0.0],
    [0.0, -2.0, 0.0, -4.0, -1.0],
    [0.0, -9.0, -2.0, 1.0, -2.8],
    [2.0, 0.0, -4.0, 0.0, 0.0],
    [-1.0, -1.0, -1.0, -1.0, -1.0],
    [-1.0, -2.0, -3.0, -2.0, -1.0],
    [1.0, 2.0, 3.0, 4.0, 5.0],
    [1.0, 1.0, 1.0, 1.0, 1.0],
];
/// See [`HS117_A`].
pub(super) const HS117_B: [f64; 10] =
    [-40.0, -2.0, -0.25, -4.0, -4.0, -1.0, -40.0, -60.0, 5.0, 1.0];
/// See [`HS117_A`].
pub(super) const HS117_C: [[f64; 5]; 5] = [
    [30.0, -20.0, -10.0, 32.0, -10.0],
    [-20.0, 39.0, -6.0, -31.0, 32.0],
    [-10.0, -6.0, 10.0, -6.0, -10.0],
    [32.0, -31.0, -6.0, 39.0, -20.0],
    [-10.0, 32.0, -10.0, -20.0, 30.0],
];
/// See [`HS117_A`].
pub(super) const HS117_D: [f64; 5] = [4.0, 8.0, 10.0, 6.0, 2.0];
/// See [`HS117_A`].
pub(super) const HS117_E: [f64; 5] = [-15.0, -27.0, -36.0, -18.0, -12.0];

/// HS117 (Colville 2, dual): with `y = (x11, ..., x15)`, min
/// `-sum_j b_j x_j + sum_{k,j} c_kj y_k y_j + 2 sum_j d_j y_j^3` s.t., for j = 1..5,
/// `2 sum_k c_kj y_k + 3 d_j y_j^2 + e_j - sum_{k=1}^{10} a_kj x_k >= 0`, `x >= 0`;
/// `x0 = 0.001 (1, 1, 1, 1, 1, 1, 60000, 1, ..., 1)`, `f* = 32.348679`.
fn hs117() -> HsProblem {
    fn f(x: &[f64]) -> f64 {
        let y = &x[10..];
        let mut s = 0.0;
        for k in 0..10 {
            s -= HS117_B[k] * x[k];
        }
        for k in 0..5 {
            for jj in 0..5 {
                s += HS117_C[k][jj] * y[k] * y[jj];
            }
            s += 2.0 * HS117_D[k] * y[k].powi(3);
        }
        s
    }
    fn g(x: &[f64], g: &mut [f64]) {
        let y = &x[10..];
        for k in 0..10 {
            g[k] = -HS117_B[k];
        }
        for k in 0..5 {
            let mut s = 6.0 * HS117_D[k] * y[k] * y[k];
            for jj in 0..5 {
                s += (HS117_C[k][jj] + HS117_C[jj][k]) * y[jj];
            }
            g[10 + k] = s;
        }
    }
    fn c(x: &[f64], c: &mut [f64]) {
        let y = &x[10..];
        for jj in 0..5 {
            let mut s = 3.0 * HS117_D[jj] * y[jj] * y[jj] + HS117_E[jj];
            for k in 0..5 {
                s += 2.0 * HS117_C[k][jj] * y[k];
            }
            for k in 0..10 {
                s -= HS117_A[k][jj] * x[k];
            }
            c[jj] = s;
        }
    }
    fn j(x: &[f64], j: &mut [f64]) {
        let n = 15;
        for jj in 0..5 {
            for k in 0..10 {
                j[jj * n + k] = -HS117_A[k][jj];
            }
            for k in 0..5 {
                j[jj * n + 10 + k] = 2.0 * HS117_C[k][jj];
            }
            j[jj * n + 10 + jj] += 6.0 * HS117_D[jj] * x[10 + jj];
        }
    }
    let mut x0 = vec![0.001; 15];
    x0[6] = 60.0;
    HsProblem {
        kind: ProblemKind::Inequality,
        num_ineq: 5,
        lower: vec![0.0; 15],
        upper: vec![INF; 15],
        x0,
        f_star: 32.348679,
        x_star: Some(vec![
            0.0, 0.0, 5.174136, 0.0, 3.061093, 11.83968, 0.0, 0.0, 0.1039071, 0.0, 0.2999929,
            0.3334709, 0.3999910, 0.4283145, 0.2239607,
        ]),
        objective: f,
        gradient: g,
        constraints: c,
        constraint_jacobian: j,
        notes: "x0 feasible. Published f* (8 digits) and x* (7 digits; constraint residuals up \
                to 1e-5, scaled 1e-7); recomputed optimum 32.3486789673. The constraint is \
                2 sum_k c_kj y_k + 3 d_j y_j^2 + e_j - sum_k a_kj x_k; the \
                OptimizationProblems.jl transcription puts 3 d_j y_j^2 inside the sum over k \
                (counting it five times), which does not reproduce f*.",
        ..base(117, "HS117", 15)
    }
}

/// Upper limits of the three ramp ranges of HS118, for the components 1, 2, 3 of each period.
const HS118_RAMP: [f64; 3] = [13.0, 14.0, 13.0];
/// Demands of the five periods of HS118.
const HS118_DEMAND: [f64; 5] = [60.0, 50.0, 70.0, 85.0, 100.0];

/// HS118: min `sum_{k=0}^{4} (2.3 x_{3k+1} + 0.0001 x_{3k+1}^2 + 1.7 x_{3k+2}
/// + 0.0001 x_{3k+2}^2 + 2.2 x_{3k+3} + 0.00015 x_{3k+3}^2)` s.t., for j = 1..4,
/// `0 <= x_{3j+1} - x_{3j-2} + 7 <= 13`, `0 <= x_{3j+2} - x_{3j-1} + 7 <= 14`,
/// `0 <= x_{3j+3} - x_{3j} + 7 <= 13` (24 rows), the demands
/// `x1 + x2 + x3 >= 60`, `x4 + x5 + x6 >= 50`, `x7 + x8 + x9 >= 70`, `x10 + x11 + x12 >= 85`,
/// `x13 + x14 + x15 >= 100`, and bounds; `x0 = (20, 55, 15, 20, 60, 20, ...)`,
/// `x* = (8, 49, 3, 1, 56, 0, 1, 63, 6, 3, 70, 12, 5, 77, 18)`, `f* = 664.82045`.
fn hs118() -> HsProblem {
    fn f(x: &[f64]) -> f64 {
        x.chunks(3)
            .map(|t| {
                2.3 * t[0]
                    + 0.0001 * t[0] * t[0]
                    + 1.7 * t[1]
                    + 0.0001 * t[1] * t[1]
                    + 2.2 * t[2]
                    + 0.00015 * t[2] * t[2]
            })
            .sum()
    }
    fn g(x: &[f64], g: &mut [f64]) {
        for (gt, t) in g.chunks_mut(3).zip(x.chunks(3)) {
            gt[0] = 2.3 + 0.0002 * t[0];
            gt[1] = 1.7 + 0.0002 * t[1];
            gt[2] = 2.2 + 0.0003 * t[2];
        }
    }
    fn c(x: &[f64], c: &mut [f64]) {
        let mut r = 0;
        for jj in 1..5 {
            for m in 0..3 {
                let d = x[3 * jj + m] - x[3 * jj - 3 + m] + 7.0;
                c[r] = d;
                c[r + 1] = HS118_RAMP[m] - d;
                r += 2;
            }
        }
        for k in 0..5 {
            c[r + k] = x[3 * k] + x[3 * k + 1] + x[3 * k + 2] - HS118_DEMAND[k];
        }
    }
    fn j(_: &[f64], j: &mut [f64]) {
        let n = 15;
        j.fill(0.0);
        let mut r = 0;
        for jj in 1..5 {
            for m in 0..3 {
                set_row(j, n, r, &[(3 * jj + m, 1.0), (3 * jj - 3 + m, -1.0)]);
                set_row(j, n, r + 1, &[(3 * jj + m, -1.0), (3 * jj - 3 + m, 1.0)]);
                r += 2;
            }
        }
        for k in 0..5 {
            set_row(j, n, r + k, &[(3 * k, 1.0), (3 * k + 1, 1.0), (3 * k + 2, 1.0)]);
        }
    }
    let mut upper = vec![21.0, 57.0, 16.0];
    for _ in 0..4 {
        upper.extend([90.0, 120.0, 60.0]);
    }
    let mut lower = vec![8.0, 43.0, 3.0];
    lower.extend([0.0; 12]);
    let mut x0 = vec![20.0, 55.0, 15.0];
    for _ in 0..4 {
        x0.extend([20.0, 60.0, 20.0]);
    }
    HsProblem {
        kind: ProblemKind::Inequality,
        num_ineq: 29,
        lower,
        upper,
        x0,
        f_star: 664.82045,
        x_star: Some(vec![
            8.0, 49.0, 3.0, 1.0, 56.0, 0.0, 1.0, 63.0, 6.0, 3.0, 70.0, 12.0, 5.0, 77.0, 18.0,
        ]),
        objective: f,
        gradient: g,
        constraints: c,
        constraint_jacobian: j,
        notes: "x0 feasible. x* is integral and f(x*) = 664.82045 exactly, the published f*. The \
                ramp limits are 13, 14, 13 for the first, second and third component of each \
                period and the demands 60, 50, 70, 85, 100, as in CUTEst's HS118.SIF and as \
                required by x* (x5 - x2 + 7 = 14, x4 + x5 + x6 = 57 >= 50). The \
                OptimizationProblems.jl transcription swaps the 13/14 limits of the second and \
                third component and uses the demands 60, 70, 100, 50, 85, which makes the \
                published x* infeasible. The ranges are two rows each here (29 constraints).",
        ..base(118, "HS118", 15)
    }
}

/// The 0/1 upper-triangular pattern of HS119's objective: `a_ij = 1` for these (1-based)
/// pairs `(i, j)`, 0 elsewhere.
const HS119_A_PAIRS: [(usize, usize); 46] = [
    (1, 1),
    (1, 4),
    (1, 7),
    (1, 8),
    (1, 16),
    (2, 2),
    (2, 3),
    (2, 7),
    (2, 10),
    (3, 3),
    (3, 7),
    (3, 9),
    (3, 10),
    (3, 14),
    (4, 4),
    (4, 7),
    (4, 11),
    (4, 15),
    (5, 5),
    (5, 6),
    (5, 10),
    (5, 12),
    (5, 16),
    (6, 6),
    (6, 8),
    (6, 15),
    (7, 7),
    (7, 11),
    (7, 13),
    (8, 8),
    (8, 10),
    (8, 15),
    (9, 9),
    (9, 12),
    (9, 16),
    (10, 10),
    (10, 14),
    (11, 11),
    (11, 13),
    (12, 12),
    (12, 14),
    (13, 13),
    (13, 14),
    (14, 14),
    (15, 15),
    (16, 16),
];

/// Columns 1-8 of HS119's equality matrix `B` (8 x 16), listed by column; column 9 is
/// `e_1 - 0.36 e_7` and columns 10-16 are `e_2 .. e_8`.
const HS119_B_COLUMNS: [[f64; 8]; 8] = [
    [0.22, -1.46, 1.29, -1.10, 0.0, 0.0, 1.12, 0.0],
    [0.20, 0.0, -0.89, -1.06, 0.0, -1.72, 0.0, 0.45],
    [0.19, -1.30, 0.0, 0.95, 0.0, -0.33, 0.0, 0.26],
    [0.25, 1.82, 0.0, -0.54, -1.43, 0.0, 0.31, -1.10],
    [0.15, -1.15, -1.16, 0.0, 1.51, 1.62, 0.0, 0.58],
    [0.11, 0.0, -0.96, -1.78, 0.59, 1.24, 0.0, 0.0],
    [0.12, 0.80, 0.0, -0.41, -0.33, 0.21, 1.12, -1.03],
    [0.13, 0.0, -0.49, 0.0, -0.43, -0.26, 0.0, 0.10],
];
/// Right-hand side `c` of HS119's equalities `B x = c`.
const HS119_RHS: [f64; 8] = [2.5, 1.1, -3.1, -3.5, 1.3, 2.1, 2.3, -1.5];

/// HS119's equality matrix `B` (8 x 16), row-major.
fn hs119_b() -> [[f64; 16]; 8] {
    let mut b = [[0.0; 16]; 8];
    for (col, values) in HS119_B_COLUMNS.iter().enumerate() {
        for (row, &v) in values.iter().enumerate() {
            b[row][col] = v;
        }
    }
    b[0][8] = 1.0;
    b[6][8] = -0.36;
    for k in 1..8 {
        b[k][8 + k] = 1.0;
    }
    b
}

/// HS119 (Colville 7): min `sum_{i,j} a_ij (x_i^2 + x_i + 1)(x_j^2 + x_j + 1)` s.t.
/// `B x = c` (8 equalities), `0 <= xi <= 5`; `x0 = (10, ..., 10)`, `f* = 244.899698`.
fn hs119() -> HsProblem {
    fn q(v: f64) -> f64 {
        v * v + v + 1.0
    }
    fn f(x: &[f64]) -> f64 {
        HS119_A_PAIRS.iter().map(|&(i, jj)| q(x[i - 1]) * q(x[jj - 1])).sum()
    }
    fn g(x: &[f64], g: &mut [f64]) {
        g.fill(0.0);
        for &(i, jj) in &HS119_A_PAIRS {
            let (i, jj) = (i - 1, jj - 1);
            g[i] += (2.0 * x[i] + 1.0) * q(x[jj]);
            g[jj] += (2.0 * x[jj] + 1.0) * q(x[i]);
        }
    }
    fn c(x: &[f64], c: &mut [f64]) {
        for (k, row) in hs119_b().iter().enumerate() {
            c[k] = row.iter().zip(x).map(|(b, v)| b * v).sum::<f64>() - HS119_RHS[k];
        }
    }
    fn j(_: &[f64], j: &mut [f64]) {
        for (k, row) in hs119_b().iter().enumerate() {
            j[k * 16..(k + 1) * 16].copy_from_slice(row);
        }
    }
    HsProblem {
        kind: ProblemKind::Equality,
        num_eq: 8,
        lower: vec![0.0; 16],
        upper: vec![5.0; 16],
        x0: vec![10.0; 16],
        x0_feasible: false,
        f_star: 244.899698,
        x_star: Some(vec![
            0.03984735, 0.7919832, 0.2028703, 0.8443579, 1.269906, 0.9347387, 1.681962, 0.1553009,
            1.567870, 0.0, 0.0, 0.0, 0.6602041, 0.0, 0.6742559, 0.0,
        ]),
        objective: f,
        gradient: g,
        constraints: c,
        constraint_jacobian: j,
        notes: "x0 = 10 lies outside the bounds 0 <= x <= 5, as published. DISCREPANCY: the \
                published x5* = 1.126991 violates the equalities by 0.23 (TOMLAB's \
                transcription records the same value and the same failure); x5* = 1.269906 \
                (recomputed: the optimum from the published x* has x5 = 1.2699064 and all other \
                components equal to the published ones to 7 digits) is stored. With it \
                f(x*) = 244.8996975, the published f* (9 digits). The objective pattern a_ij \
                counts each listed pair once (a is not symmetrised).",
        ..base(119, "HS119", 16)
    }
}
