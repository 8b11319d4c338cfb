//! The stationary covariance of a linear system driven by white noises that each enter twice,
//! once `tau` later (a rear axle on the front axle's road), exactly (`docs/model.md` §14.2-§14.3).
//!
//! For `x' = A x + sum_s (B_f,s w_s(t) + B_r,s w_s(t - tau))`, independent unit white noises
//! `w_s` and `A` stable,
//!
//! ```text
//! P = sum_s (P_ff,s + P_rr,s + E X_s + (E X_s)^T),    E = e^{A tau},
//! A P_ff + P_ff A^T + B_f B_f^T = 0,  A P_rr + P_rr A^T + B_r B_r^T = 0,  A X + X A^T + B_f B_r^T = 0
//! ```
//!
//! all on one Schur form of `A` ([`LyapunovSolver`]). Its derivative in a direction `A_j` of `A`
//! solves the same equations with the sources `A_j M + M A_j^T` (`M` each of `P_ff`, `P_rr`,
//! `X`), and `dE` is the upper-right block of `exp([[A tau, A_j tau], [0, A tau]])` (the Fréchet
//! derivative of the exponential).

use nalgebra::{DMatrix, DVector};

use super::LyapunovSolver;
use crate::error::ModelError;

/// One noise source's inputs `(B_f, B_r)`: now and `tau` later.
pub(crate) type NoiseSource = (DVector<f64>, DVector<f64>);

/// One noise source's parts: `(P_ff, P_rr, X)`.
type Parts = (DMatrix<f64>, DMatrix<f64>, DMatrix<f64>);

/// The covariance and what its derivatives reuse.
#[derive(Debug, Clone)]
pub(crate) struct DelayedCovariance {
    a: DMatrix<f64>,
    tau: f64,
    solver: LyapunovSolver,
    e: DMatrix<f64>,
    parts: Vec<Parts>,
    p: DMatrix<f64>,
}

fn singular() -> ModelError {
    ModelError::Unstable { detail: "the Lyapunov equation is singular" }
}

impl DelayedCovariance {
    /// The covariance of `x' = A x + sum (B_f w(t) + B_r w(t - tau))` over `sources`
    /// `(B_f, B_r)`.
    ///
    /// # Errors
    /// [`ModelError::Unstable`] if `a` is not asymptotically stable, its Schur form does not
    /// converge, or the result is not finite.
    pub(crate) fn new(
        a: DMatrix<f64>,
        sources: &[NoiseSource],
        tau: f64,
    ) -> Result<Self, ModelError> {
        let solver = LyapunovSolver::new(&a)
            .ok_or(ModelError::Unstable { detail: "the Schur form did not converge" })?;
        if !solver.is_stable() {
            return Err(ModelError::Unstable { detail: "the closed loop is not stable" });
        }
        let e = (&a * tau).exp();
        let n = a.nrows();
        let mut p = DMatrix::<f64>::zeros(n, n);
        let mut parts = Vec::with_capacity(sources.len());
        for (bf, br) in sources {
            let solve = |b1: &DVector<f64>, b2: &DVector<f64>| {
                solver.solve(&(b1 * b2.transpose())).ok_or_else(singular)
            };
            let (p_ff, p_rr, x) = (solve(bf, bf)?, solve(br, br)?, solve(bf, br)?);
            let cross = &e * &x;
            p += &p_ff + &p_rr + &cross + cross.transpose();
            parts.push((p_ff, p_rr, x));
        }
        let p = (&p + p.transpose()) * 0.5;
        if !p.iter().all(|v| v.is_finite()) {
            return Err(ModelError::Unstable { detail: "the covariance is not finite" });
        }
        Ok(Self { a, tau, solver, e, parts, p })
    }

    /// The covariance `P`.
    pub(crate) const fn p(&self) -> &DMatrix<f64> {
        &self.p
    }

    /// The variance `c^T P c` of the output with row `c`.
    pub(crate) fn variance(&self, c: &DVector<f64>) -> f64 {
        (c.transpose() * &self.p * c)[(0, 0)]
    }

    /// `dP` in the direction `a_j` of `A` (the derivative of `A` in one parameter).
    ///
    /// # Errors
    /// [`ModelError::Unstable`] if a Lyapunov solve is singular.
    pub(crate) fn derivative(&self, a_j: &DMatrix<f64>) -> Result<DMatrix<f64>, ModelError> {
        let n = self.a.nrows();
        let mut block = DMatrix::<f64>::zeros(2 * n, 2 * n);
        block.view_mut((0, 0), (n, n)).copy_from(&(&self.a * self.tau));
        block.view_mut((n, n), (n, n)).copy_from(&(&self.a * self.tau));
        block.view_mut((0, n), (n, n)).copy_from(&(a_j * self.tau));
        let d_e = block.exp().view((0, n), (n, n)).into_owned();
        let source = |m: &DMatrix<f64>| a_j * m + m * a_j.transpose();
        let mut dp = DMatrix::<f64>::zeros(n, n);
        for (p_ff, p_rr, x) in &self.parts {
            let solve = |m: &DMatrix<f64>| self.solver.solve(&source(m)).ok_or_else(singular);
            // X's equation has a non-symmetric source, but its derivative's is A_j X + X A_j^T
            let (d_ff, d_rr, d_x) = (solve(p_ff)?, solve(p_rr)?, solve(x)?);
            let d_cross = &d_e * x + &self.e * d_x;
            dp += d_ff + d_rr + &d_cross + d_cross.transpose();
        }
        Ok((&dp + dp.transpose()) * 0.5)
    }
}
