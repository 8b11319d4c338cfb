//! What a solve returns: the point, its multipliers, residuals and counts.

use nalgebra::DVector;

use super::kkt::KktResiduals;
use super::status::SqpStatus;

/// Lagrange multipliers, with the Lagrangian
/// `L(x) = f(x) - lambda^T g(x) - mu^T h(x) - z_l^T (x - l) - z_u^T (u - x)`,
/// so that at a KKT point `grad f = J_g^T lambda + J_h^T mu + z_l - z_u` with `lambda, z_l, z_u >= 0`.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Multipliers {
    /// `lambda >= 0` of the inequalities `g(x) >= 0` (length `m_I`).
    pub inequalities: DVector<f64>,
    /// `mu` (free sign) of the equalities `h(x) = 0` (length `m_E`).
    pub equalities: DVector<f64>,
    /// `z_l >= 0` of the lower bounds (length `n`; zero where there is no bound).
    pub lower_bounds: DVector<f64>,
    /// `z_u >= 0` of the upper bounds (length `n`; zero where there is no bound).
    pub upper_bounds: DVector<f64>,
}

impl Multipliers {
    /// Zero multipliers for `n` variables, `num_inequalities` and `num_equalities` constraints.
    pub fn zeros(n: usize, num_inequalities: usize, num_equalities: usize) -> Self {
        Self {
            inequalities: DVector::zeros(num_inequalities),
            equalities: DVector::zeros(num_equalities),
            lower_bounds: DVector::zeros(n),
            upper_bounds: DVector::zeros(n),
        }
    }

    /// Largest absolute constraint multiplier `max(||lambda||_inf, ||mu||_inf)` (bounds excluded).
    pub fn constraint_norm_inf(&self) -> f64 {
        self.inequalities.iter().chain(self.equalities.iter()).fold(0.0, |m, v| m.max(v.abs()))
    }

    pub(crate) fn copy_from(&mut self, other: &Self) {
        self.inequalities.copy_from(&other.inequalities);
        self.equalities.copy_from(&other.equalities);
        self.lower_bounds.copy_from(&other.lower_bounds);
        self.upper_bounds.copy_from(&other.upper_bounds);
    }
}

/// The result of one solve. Whatever the status, `x` is the best point found (for `Infeasible`,
/// the least-violation point) and lies within the bounds.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct SqpSolution {
    /// How the solve ended.
    pub status: SqpStatus,
    /// The final point.
    pub x: DVector<f64>,
    /// `f(x)`.
    pub objective: f64,
    /// Multiplier estimates at `x` (from the last QP subproblem).
    pub multipliers: Multipliers,
    /// Largest constraint violation `max(max_i -g_i(x), max_i |h_i(x)|, 0)`.
    pub constraint_violation: f64,
    /// KKT residuals at `x` with `multipliers`.
    pub kkt: KktResiduals,
    /// Number of SQP iterations (accepted steps).
    pub iterations: usize,
    /// Number of points at which the function values (`f`, `g`, `h`) were evaluated.
    pub function_evaluations: usize,
    /// Number of points at which the derivatives (gradient, Jacobians) were evaluated.
    pub gradient_evaluations: usize,
    /// Number of QP subproblems solved (including elastic, feasibility and correction QPs).
    pub qp_solves: usize,
    /// How many of them needed Clarabel (the others were solved on the remembered active set).
    pub qp_interior_point_solves: usize,
    /// Final l1 penalty parameter of the merit function.
    pub penalty: f64,
}
