//! Zero-order-hold discretisation of `x' = A x + Bu u + Bw w` at the period `dt`, with `u` held
//! over each period and `w` white noise of unit intensity:
//!
//! ```text
//! x[k+1] = Ad x[k] + Bd u[k] + w_d[k],   Ad = exp(A dt),  Bd = int_0^dt exp(A s) ds Bu,
//! E[w_d w_d^T] = Qd = int_0^dt exp(A s) Bw Bw^T exp(A^T s) ds
//! ```
//!
//! `Ad` and `Bd` come from one exponential of the augmented matrix `[[A, Bu], [0, 0]] dt`; `Qd`
//! from Van Loan's: `exp([[-A, W], [0, A^T]] dt) = [[., F12], [0, F22]]`, `Ad = F22^T`,
//! `Qd = F22^T F12` (C. F. Van Loan, "Computing integrals involving the matrix exponential",
//! IEEE Trans. Automatic Control 23 (1978) 395-404).

use nalgebra::{DMatrix, SMatrix, SVector};

use crate::state_space::{Matrix5, Vector5};

/// A discretised model of `N` states (the car with its road filter: 5; with an accelerometer
/// bias: 6).
#[derive(Debug, Clone, PartialEq)]
pub struct Discretized<const N: usize = 5> {
    /// State transition `Ad`.
    pub ad: SMatrix<f64, N, N>,
    /// Input column `Bd` (the force, or the measured acceleration).
    pub bd: SVector<f64, N>,
    /// Process-noise covariance `Qd` of one period.
    pub qd: SMatrix<f64, N, N>,
}

/// Discretises `(A, Bu)` with zero-order hold and the noise `W = Bw Qc Bw^T` (the continuous
/// noise intensity, 5 x 5, symmetric positive semi-definite) at the period `dt` `s`.
pub fn discretize(a: &Matrix5, bu: &Vector5, w: &Matrix5, dt: f64) -> Discretized {
    discretize_n(a, bu, w, dt)
}

/// [`discretize`] for any number of states `N`.
pub fn discretize_n<const N: usize>(
    a: &SMatrix<f64, N, N>,
    bu: &SVector<f64, N>,
    w: &SMatrix<f64, N, N>,
    dt: f64,
) -> Discretized<N> {
    let mut aug = DMatrix::<f64>::zeros(N + 1, N + 1);
    aug.view_mut((0, 0), (N, N)).copy_from(&(a * dt));
    aug.view_mut((0, N), (N, 1)).copy_from(&(bu * dt));
    let e = aug.exp();
    let ad = SMatrix::<f64, N, N>::from_fn(|i, j| e[(i, j)]);
    let bd = SVector::<f64, N>::from_fn(|i, _| e[(i, N)]);

    let mut vl = DMatrix::<f64>::zeros(2 * N, 2 * N);
    vl.view_mut((0, 0), (N, N)).copy_from(&(-a * dt));
    vl.view_mut((0, N), (N, N)).copy_from(&(w * dt));
    vl.view_mut((N, N), (N, N)).copy_from(&(a.transpose() * dt));
    let f = vl.exp();
    let f12 = SMatrix::<f64, N, N>::from_fn(|i, j| f[(i, j + N)]);
    let f22 = SMatrix::<f64, N, N>::from_fn(|i, j| f[(i + N, j + N)]);
    let qd = f22.transpose() * f12;
    Discretized { ad, bd, qd: 0.5 * (qd + qd.transpose()) }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn scalar_case_has_the_closed_form() {
        // x' = -p x + u + w: Ad = e^{-p dt}, Bd = (1 - e^{-p dt}) / p, Qd = (1 - e^{-2 p dt}) / 2p
        let p = 3.0;
        let dt = 0.01;
        let mut a = Matrix5::identity() * -1.0;
        a[(0, 0)] = -p;
        let mut bu = Vector5::zeros();
        bu[0] = 1.0;
        let mut w = Matrix5::zeros();
        w[(0, 0)] = 1.0;
        let d = discretize(&a, &bu, &w, dt);
        let e = (-p * dt).exp();
        assert!((d.ad[(0, 0)] - e).abs() < 1e-14);
        assert!((d.bd[0] - (1.0 - e) / p).abs() < 1e-14);
        assert!((d.qd[(0, 0)] - (1.0 - e * e) / (2.0 * p)).abs() < 1e-14);
        assert!(d.qd[(1, 1)].abs() < 1e-15);
    }
}
