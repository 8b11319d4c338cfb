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
//! all on one Schur form of `A` ([`LyapunovSolver`]). The equations are linear in their sources, so
//! two solves serve every source: `S = sum_s (P_ff,s + P_rr,s)` and `X = sum_s X_s`, with
//! `P = S + E X + (E X)^T`. The derivative in a direction `A_j` of `A` solves the same two
//! equations with the sources `A_j M + M A_j^T` (`M` each of `S`, `X`), and `dE` is the
//! Fréchet derivative of the exponential at `A tau` in the direction `A_j tau`
//! ([`ExpFrechet`], which shares its work across directions).

use nalgebra::{DMatrix, DVector};

use super::{ExpFrechet, LyapunovSolver};
use crate::error::ModelError;

/// One noise source's inputs `(B_f, B_r)`: now and `tau` later.
pub(crate) type NoiseSource = (DVector<f64>, DVector<f64>);

/// The covariance and what its derivatives reuse.
#[derive(Debug, Clone)]
pub(crate) struct DelayedCovariance {
    tau: f64,
    solver: LyapunovSolver,
    /// `e^{A tau}` and its derivatives
    exp: ExpFrechet,
    /// `S = sum_s (P_ff,s + P_rr,s)`
    s: DMatrix<f64>,
    /// `X = sum_s X_s`
    x: DMatrix<f64>,
    p: DMatrix<f64>,
    /// `|P|` entrywise, the scale of the variances' round-off
    p_abs: DMatrix<f64>,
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
        let exp = ExpFrechet::new(&(&a * tau))
            .ok_or(ModelError::Unstable { detail: "the exponential e^{A tau} is not finite" })?;
        let n = a.nrows();
        let (mut own, mut cross) = (DMatrix::<f64>::zeros(n, n), DMatrix::<f64>::zeros(n, n));
        for (bf, br) in sources {
            own += bf * bf.transpose() + br * br.transpose();
            cross += bf * br.transpose();
        }
        let s = solver.solve(&own).ok_or_else(singular)?;
        let x = solver.solve(&cross).ok_or_else(singular)?;
        let ex = exp.exp() * &x;
        let p = &s + (&ex + ex.transpose());
        let p = (&p + p.transpose()) * 0.5;
        if !p.iter().all(|v| v.is_finite()) {
            return Err(ModelError::Unstable { detail: "the covariance is not finite" });
        }
        let p_abs = p.abs();
        Ok(Self { tau, solver, exp, s, x, p, p_abs })
    }

    /// The covariance `P`.
    pub(crate) const fn p(&self) -> &DMatrix<f64> {
        &self.p
    }

    /// The variance `c^T P c` of the output with row `c`; a value within the round-off of the
    /// sum, `|c^T P c| <= 1e-12 |c|^T |P| |c|` (an output the noises do not reach, e.g. the roll
    /// of a symmetric car on identical paths), is 0.
    pub(crate) fn variance(&self, c: &DVector<f64>) -> f64 {
        let v = (c.transpose() * &self.p * c)[(0, 0)];
        let a = c.abs();
        let scale = (a.transpose() * &self.p_abs * &a)[(0, 0)];
        if v.abs() <= 1e-12 * scale { 0.0 } else { v }
    }

    /// `dP` in the direction `a_j` of `A` (the derivative of `A` in one parameter).
    ///
    /// # Errors
    /// [`ModelError::Unstable`] if a Lyapunov solve is singular.
    pub(crate) fn derivative(&self, a_j: &DMatrix<f64>) -> Result<DMatrix<f64>, ModelError> {
        let d_e = self
            .exp
            .derivative(&(a_j * self.tau))
            .ok_or(ModelError::Unstable { detail: "the derivative of e^{A tau} is not finite" })?;
        let source = |m: &DMatrix<f64>| a_j * m + m * a_j.transpose();
        let solve = |m: &DMatrix<f64>| self.solver.solve(&source(m)).ok_or_else(singular);
        // X's equation has a non-symmetric source, but its derivative's is A_j X + X A_j^T
        let (d_s, d_x) = (solve(&self.s)?, solve(&self.x)?);
        let d_cross = &d_e * &self.x + self.exp.exp() * d_x;
        let dp = d_s + &d_cross + d_cross.transpose();
        Ok((&dp + dp.transpose()) * 0.5)
    }
}
