//! The filter's discrete algebraic Riccati equation (DARE), for a scalar measurement,
//!
//! ```text
//! P = Ad P Ad^T - Ad P C^T (C P C^T + r)^-1 C P Ad^T + Qd
//! ```
//!
//! solved by the structured doubling algorithm (SDA) on the dual (control) form with
//! `A0 = Ad^T`, `G0 = C^T C / r`, `H0 = Qd`:
//!
//! ```text
//! W = I + Gk Hk,   A(k+1) = Ak W^-1 Ak,   G(k+1) = Gk + Ak W^-1 Gk Ak^T,
//! H(k+1) = Hk + Ak^T Hk W^-1 Ak   ->   P
//! ```
//!
//! which converges quadratically when the filter's closed loop is stable (E. K.-W. Chu, H.-Y.
//! Fan, W.-W. Lin, "A structure-preserving doubling algorithm for continuous-time algebraic
//! Riccati equations", Linear Algebra Appl. 396 (2005) 55-80, and its discrete-time form).
//! `P` is the a-priori (one-step prediction) error covariance.

use nalgebra::{RowSVector, SMatrix};

use crate::state_space::Matrix5;

/// How the doubling iteration ended.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum RiccatiStatus {
    /// Not run.
    #[default]
    Unsolved,
    /// The iterates stopped changing (relative change below 1e-13).
    Converged,
    /// The iteration limit was reached first.
    MaxIterations,
    /// `I + G H` became singular or an iterate non-finite.
    Breakdown,
}

/// The DARE's solution and how it was obtained.
#[derive(Debug, Clone, PartialEq)]
pub struct RiccatiSolution<const N: usize = 5> {
    /// A-priori error covariance `P`.
    pub p: SMatrix<f64, N, N>,
    /// Outcome of the iteration.
    pub status: RiccatiStatus,
    /// Doubling steps taken.
    pub iterations: usize,
    /// `||P - DARE(P)||_F / ||P||_F` at the returned `P`.
    pub residual: f64,
}

/// The steady-state filter gain `L = P C^T / (C P C^T + r)` for the a-priori covariance `p`, and
/// the a-posteriori covariance `(I - L C) P`, symmetrised.
pub fn filter_gain<const N: usize>(
    p: &SMatrix<f64, N, N>,
    c: &RowSVector<f64, N>,
    r: f64,
) -> (nalgebra::SVector<f64, N>, SMatrix<f64, N, N>) {
    let pc = p * c.transpose();
    let s = (c * pc)[(0, 0)] + r;
    let gain = pc / s;
    let posterior = (SMatrix::<f64, N, N>::identity() - gain * c) * p;
    (gain, 0.5 * (posterior + posterior.transpose()))
}

/// The right-hand side of the DARE at `p`.
fn dare_map<const N: usize>(
    ad: &SMatrix<f64, N, N>,
    c: &RowSVector<f64, N>,
    qd: &SMatrix<f64, N, N>,
    r: f64,
    p: &SMatrix<f64, N, N>,
) -> SMatrix<f64, N, N> {
    let pc = p * c.transpose();
    let s = (c * pc)[(0, 0)] + r;
    let apc = ad * pc;
    ad * p * ad.transpose() - apc * apc.transpose() / s + qd
}

/// Solves the filter DARE for `Ad`, measurement row `c`, process noise `Qd` and measurement
/// variance `r > 0` (callers check `r`).
pub fn solve_filter_dare(
    ad: &Matrix5,
    c: &RowSVector<f64, 5>,
    qd: &Matrix5,
    r: f64,
) -> RiccatiSolution {
    solve_filter_dare_n(ad, c, qd, r)
}

/// [`solve_filter_dare`] for any number of states `N`.
pub fn solve_filter_dare_n<const N: usize>(
    ad: &SMatrix<f64, N, N>,
    c: &RowSVector<f64, N>,
    qd: &SMatrix<f64, N, N>,
    r: f64,
) -> RiccatiSolution<N> {
    let eye = SMatrix::<f64, N, N>::identity();
    let mut a = ad.transpose();
    let mut g = c.transpose() * c / r;
    let mut h = *qd;
    let mut status = RiccatiStatus::MaxIterations;
    let mut iterations = 0;
    for k in 1..=60 {
        iterations = k;
        let Some(w_inv) = (eye + g * h).try_inverse() else {
            status = RiccatiStatus::Breakdown;
            break;
        };
        let a_w = a * w_inv;
        let a_next = a_w * a;
        let g_next = g + a_w * g * a.transpose();
        let h_next = h + a.transpose() * h * w_inv * a;
        let change = (h_next - h).norm();
        let scale = h_next.norm();
        a = a_next;
        g = 0.5 * (g_next + g_next.transpose());
        h = 0.5 * (h_next + h_next.transpose());
        if !scale.is_finite() || !change.is_finite() {
            status = RiccatiStatus::Breakdown;
            break;
        }
        if change <= 1e-13 * scale {
            status = RiccatiStatus::Converged;
            break;
        }
    }
    let residual = (h - dare_map(ad, c, qd, r, &h)).norm() / h.norm();
    RiccatiSolution { p: h, status, iterations, residual }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn scalar_dare_matches_the_quadratic_formula() {
        // 1-state: p = a^2 p - a^2 p^2 / (p + r) + q  =>  p^2 + (r - a^2 r - q) p - q r = 0
        let (a, q, r) = (0.95, 0.3, 0.5);
        let mut ad = Matrix5::identity() * 0.1;
        ad[(0, 0)] = a;
        let c = RowSVector::<f64, 5>::new(1.0, 0.0, 0.0, 0.0, 0.0);
        let mut qd = Matrix5::identity() * 1e-3;
        qd[(0, 0)] = q;
        let s = solve_filter_dare(&ad, &c, &qd, r);
        assert_eq!(s.status, RiccatiStatus::Converged);
        let b = r - a * a * r - q;
        let p = (-b + (b * b + 4.0 * q * r).sqrt()) / 2.0;
        assert!((s.p[(0, 0)] - p).abs() < 1e-12, "{} vs {p}", s.p[(0, 0)]);
        assert!(s.residual < 1e-12);
    }
}
