//! Termination measures: the scaled KKT residuals at a point with multiplier estimates.

use nalgebra::DVector;

use super::problem::Evaluation;
use super::settings::SqpSettings;
use super::solution::Multipliers;

/// KKT residuals at a point `x` with multipliers `(lambda, mu, z_l, z_u)` (see
/// [`crate::sqp::Multipliers`] for the sign convention).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct KktResiduals {
    /// `||grad f - J_g^T lambda - J_h^T mu - z_l + z_u||_inf`.
    pub stationarity: f64,
    /// `S_d = max(||grad f||_inf, max_i |lambda_i| ||grad g_i||_inf, max_i |mu_i| ||grad h_i||_inf,
    /// ||z_l||_inf, ||z_u||_inf)`: the largest term of the sum above.
    pub stationarity_scale: f64,
    /// Largest constraint violation `max(max_i -g_i, max_i |h_i|, 0)`.
    pub feasibility: f64,
    /// `max(max_i |lambda_i g_i|, max_j |z_l,j (x_j - l_j)|, max_j |z_u,j (u_j - x_j)|)`, and also
    /// the largest negative part of `lambda`, `z_l`, `z_u` (dual feasibility).
    pub complementarity: f64,
    /// `max(1, |f(x)|)`, the scale of the relative complementarity tolerance.
    pub complementarity_scale: f64,
}

impl KktResiduals {
    /// Whether all three measures are within the tolerances of `settings`.
    pub fn satisfied(&self, settings: &SqpSettings) -> bool {
        self.stationarity
            <= settings.stationarity_tol_abs
                + settings.stationarity_tol_rel * self.stationarity_scale
            && self.feasibility <= settings.feasibility_tol
            && self.complementarity
                <= settings.complementarity_tol_abs
                    + settings.complementarity_tol_rel * self.complementarity_scale
    }
}

/// Largest violation `max(max_i -g_i, max_i |h_i|, 0)` of the constraints at `eval`.
pub(crate) fn max_violation(eval: &Evaluation) -> f64 {
    let ineq = eval.inequalities.iter().fold(0.0_f64, |m, &g| m.max(-g));
    eval.equalities.iter().fold(ineq, |m, &h| m.max(h.abs()))
}

/// Computes the KKT residuals; `grad_lagrangian` (length `n`) is scratch space that receives the
/// gradient of the Lagrangian.
pub(crate) fn kkt_residuals(
    eval: &Evaluation,
    x: &DVector<f64>,
    lower: &DVector<f64>,
    upper: &DVector<f64>,
    multipliers: &Multipliers,
    grad_lagrangian: &mut DVector<f64>,
) -> KktResiduals {
    grad_lagrangian.copy_from(&eval.gradient);
    grad_lagrangian.gemv_tr(-1.0, &eval.inequality_jacobian, &multipliers.inequalities, 1.0);
    grad_lagrangian.gemv_tr(-1.0, &eval.equality_jacobian, &multipliers.equalities, 1.0);
    *grad_lagrangian -= &multipliers.lower_bounds;
    *grad_lagrangian += &multipliers.upper_bounds;
    let stationarity = grad_lagrangian.amax();

    let mut scale = eval.gradient.amax();
    for (i, lambda) in multipliers.inequalities.iter().enumerate() {
        let row = eval.inequality_jacobian.row(i).amax();
        scale = scale.max(lambda.abs() * row);
    }
    for (i, mu) in multipliers.equalities.iter().enumerate() {
        let row = eval.equality_jacobian.row(i).amax();
        scale = scale.max(mu.abs() * row);
    }
    scale = scale.max(multipliers.lower_bounds.amax()).max(multipliers.upper_bounds.amax());

    let mut complementarity = 0.0_f64;
    for (lambda, g) in multipliers.inequalities.iter().zip(eval.inequalities.iter()) {
        complementarity = complementarity.max((lambda * g).abs()).max(-lambda);
    }
    for j in 0..x.len() {
        let zl = multipliers.lower_bounds[j];
        let zu = multipliers.upper_bounds[j];
        complementarity = complementarity.max(-zl).max(-zu);
        if lower[j].is_finite() {
            complementarity = complementarity.max((zl * (x[j] - lower[j])).abs());
        }
        if upper[j].is_finite() {
            complementarity = complementarity.max((zu * (upper[j] - x[j])).abs());
        }
    }

    KktResiduals {
        stationarity,
        stationarity_scale: scale,
        feasibility: max_violation(eval),
        complementarity,
        complementarity_scale: eval.objective.abs().max(1.0),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::DMatrix;

    #[test]
    fn residuals_vanish_at_a_kkt_point_and_not_elsewhere() {
        // min x0 + x1 s.t. g = 1 - x0^2 - x1^2 >= 0; optimum -(1,1)/sqrt2, lambda = 1/sqrt2.
        let r = std::f64::consts::FRAC_1_SQRT_2;
        let x = DVector::from_vec(vec![-r, -r]);
        let mut eval = Evaluation::zeros(2, 1, 0);
        eval.objective = -2.0 * r;
        eval.gradient = DVector::from_vec(vec![1.0, 1.0]);
        eval.inequalities[0] = 1.0 - x.norm_squared();
        eval.inequality_jacobian = DMatrix::from_row_slice(1, 2, &[-2.0 * x[0], -2.0 * x[1]]);
        let mut m = Multipliers::zeros(2, 1, 0);
        m.inequalities[0] = r;
        let lower = DVector::from_element(2, f64::NEG_INFINITY);
        let upper = DVector::from_element(2, f64::INFINITY);
        let mut work = DVector::zeros(2);
        let k = kkt_residuals(&eval, &x, &lower, &upper, &m, &mut work);
        assert!(k.stationarity < 1e-15 && k.feasibility < 1e-15 && k.complementarity < 1e-15);
        assert!(k.satisfied(&SqpSettings::default()));

        m.inequalities[0] = 0.5;
        let k = kkt_residuals(&eval, &x, &lower, &upper, &m, &mut work);
        assert!(k.stationarity > 0.1);
        assert!(!k.satisfied(&SqpSettings::default()));
    }
}
