//! Helpers shared by the integration tests: deterministic sample points and finite differences.

#![allow(dead_code)]

use semiactive_hs_suite::HsProblem;

/// A small deterministic pseudo-random generator (64-bit LCG, top 53 bits), so that the sample
/// points are the same on every run and every machine.
pub struct Lcg(u64);

impl Lcg {
    /// A generator seeded with `seed`.
    pub fn new(seed: u64) -> Self {
        Self(seed.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407))
    }

    /// The next value, uniform in [0, 1).
    pub fn next_f64(&mut self) -> f64 {
        self.0 = self.0.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
        (self.0 >> 11) as f64 / (1u64 << 53) as f64
    }
}

/// `x0` and three deterministic points strictly inside the bounds (10%-90% of each bound
/// interval; an infinite bound is replaced by `x0 -+ max(1, |x0|)`).
pub fn sample_points(p: &HsProblem) -> Vec<Vec<f64>> {
    let mut rng = Lcg::new(u64::from(p.number));
    let mut points = vec![p.x0.clone()];
    for _ in 0..3 {
        let x = (0..p.n)
            .map(|i| {
                let width = p.x0[i].abs().max(1.0);
                let lo = if p.lower[i].is_finite() { p.lower[i] } else { p.x0[i] - width };
                let hi = if p.upper[i].is_finite() { p.upper[i] } else { p.x0[i] + width };
                let (lo, hi) = (lo.min(hi), lo.max(hi));
                lo + (0.1 + 0.8 * rng.next_f64()) * (hi - lo)
            })
            .collect();
        points.push(x);
    }
    points
}

/// Fourth-order central difference of `F: R^n -> R^m` at `x`, row-major `m x n`, with step
/// `h_j = 1e-4 max(1, |x_j|)`. Returns the estimate and, per entry, its rounding-error bound
/// `1e3 eps max|F_i| / h_j` (the truncation error, `O(h^4)`, is far below the tolerance used).
pub fn finite_difference_jacobian(
    x: &[f64],
    m: usize,
    eval: impl Fn(&[f64], &mut [f64]),
) -> (Vec<f64>, Vec<f64>) {
    let n = x.len();
    let mut jac = vec![0.0; m * n];
    let mut noise = vec![0.0; m * n];
    let mut xs = x.to_vec();
    let mut values = [vec![0.0; m], vec![0.0; m], vec![0.0; m], vec![0.0; m]];
    for j in 0..n {
        let h = 1e-4 * x[j].abs().max(1.0);
        for (k, offset) in [2.0, 1.0, -1.0, -2.0].iter().enumerate() {
            xs[j] = x[j] + offset * h;
            eval(&xs, &mut values[k]);
        }
        xs[j] = x[j];
        for i in 0..m {
            let v = [values[0][i], values[1][i], values[2][i], values[3][i]];
            jac[i * n + j] = (-v[0] + 8.0 * v[1] - 8.0 * v[2] + v[3]) / (12.0 * h);
            let size = v.iter().fold(0.0f64, |a, b| a.max(b.abs()));
            noise[i * n + j] = 1e3 * f64::EPSILON * size / h;
        }
    }
    (jac, noise)
}

/// Whether `a` (analytic) and `b` (finite-difference, with rounding-error bound `noise`) agree:
/// `|a - b| <= rel max(1, |a|, |b|) + noise`.
pub fn agree(a: f64, b: f64, rel: f64, noise: f64) -> bool {
    (a - b).abs() <= rel * a.abs().max(b.abs()).max(1.0) + noise
}
