//! The l1 exact-penalty merit function with one penalty weight per constraint.
//!
//! `phi(x) = f(x) + sum_i nu_i max(0, -g_i(x)) + sum_i nu_i |h_i(x)|` (bounds always hold), and in
//! feasibility restoration the unweighted violation
//! `theta(x) = sum_i max(0, -g_i(x)) + sum_i |h_i(x)|` alone.
//!
//! Along a QP step `d`, with the linearised violations `v_i(d)` (the same terms for
//! `c_i + grad c_i^T d`), the directional derivative of `phi` is bounded by
//! `D = grad f^T d - sum_i nu_i (v_i(0) - v_i(d))`; for the exact solution of a consistent QP,
//! `D <= -d^T B d < 0` as soon as every `nu_i >= |lambda_i|` (Nocedal and Wright 2006,
//! Theorem 18.2, applied per constraint). The weights follow Powell (1978), as in SLSQP:
//! `nu_i <- max(r_i, (nu_i + r_i) / 2)` with `r_i = (1 + margin) |lambda_i|`, so a weight is never
//! below what the step needs and decays towards it when its multiplier shrinks. Weights per
//! constraint keep badly scaled constraints (HS106, HS116: gradients from `1e-3` to `1e3`) from
//! inheriting the penalty of the largest multiplier. In elastic mode every weight is at least
//! the elastic penalty `rho` of the step.

use nalgebra::{DMatrix, DVector};

use super::problem::Evaluation;
use super::solution::Multipliers;

/// `J[i, :] d` without allocating.
fn row_dot(jacobian: &DMatrix<f64>, i: usize, d: &DVector<f64>) -> f64 {
    jacobian.row(i).iter().zip(d.iter()).map(|(a, b)| a * b).sum()
}

/// `theta(x) = sum_i max(0, -g_i) + sum_i |h_i|` at `eval`.
pub(crate) fn l1_violation(eval: &Evaluation) -> f64 {
    let ineq: f64 = eval.inequalities.iter().map(|&g| (-g).max(0.0)).sum();
    let eq: f64 = eval.equalities.iter().map(|h| h.abs()).sum();
    ineq + eq
}

/// `m(d)`: the l1 violation of the constraints linearised at `eval`, after the step `d`.
pub(crate) fn linearised_violation(eval: &Evaluation, d: &DVector<f64>) -> f64 {
    let mut total = 0.0;
    for i in 0..eval.inequalities.len() {
        let v = eval.inequalities[i] + row_dot(&eval.inequality_jacobian, i, d);
        total += (-v).max(0.0);
    }
    for i in 0..eval.equalities.len() {
        let v = eval.equalities[i] + row_dot(&eval.equality_jacobian, i, d);
        total += v.abs();
    }
    total
}

/// Which merit function a line search uses.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum MeritKind {
    /// `phi = f + sum nu_i violation_i`.
    Penalty,
    /// `theta` alone (feasibility restoration).
    Restoration,
}

/// The penalty weights `nu_i` of the merit function.
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct L1Merit {
    inequality_weights: DVector<f64>,
    equality_weights: DVector<f64>,
}

impl L1Merit {
    /// Zero weights for `mi` inequalities and `me` equalities.
    pub(crate) fn new(mi: usize, me: usize) -> Self {
        Self { inequality_weights: DVector::zeros(mi), equality_weights: DVector::zeros(me) }
    }

    /// Sets every weight to zero (a new solve).
    pub(crate) fn reset(&mut self) {
        self.inequality_weights.fill(0.0);
        self.equality_weights.fill(0.0);
    }

    /// The largest weight.
    pub(crate) fn max_weight(&self) -> f64 {
        self.inequality_weights
            .iter()
            .chain(self.equality_weights.iter())
            .fold(0.0, |m, &w| m.max(w))
    }

    /// Powell's update of every weight from the multipliers of the step.
    pub(crate) fn update_for_multipliers(&mut self, multipliers: &Multipliers, margin: f64) {
        let update = |w: &mut f64, lambda: f64| {
            let needed = (1.0 + margin) * lambda.abs();
            *w = needed.max(0.5 * (*w + needed));
        };
        for (w, &l) in self.inequality_weights.iter_mut().zip(multipliers.inequalities.iter()) {
            update(w, l);
        }
        for (w, &l) in self.equality_weights.iter_mut().zip(multipliers.equalities.iter()) {
            update(w, l);
        }
    }

    /// Raises every weight to at least `rho`.
    pub(crate) fn raise_to(&mut self, rho: f64) {
        for w in self.inequality_weights.iter_mut().chain(self.equality_weights.iter_mut()) {
            *w = w.max(rho);
        }
    }

    /// `sum_i nu_i violation_i` at `eval`.
    pub(crate) fn weighted_violation(&self, eval: &Evaluation) -> f64 {
        let ineq: f64 = eval
            .inequalities
            .iter()
            .zip(self.inequality_weights.iter())
            .map(|(&g, &w)| w * (-g).max(0.0))
            .sum();
        let eq: f64 = eval
            .equalities
            .iter()
            .zip(self.equality_weights.iter())
            .map(|(h, &w)| w * h.abs())
            .sum();
        ineq + eq
    }

    /// `sum_i nu_i v_i(d)`: the weighted violation of the constraints linearised at `eval`.
    pub(crate) fn weighted_linearised_violation(&self, eval: &Evaluation, d: &DVector<f64>) -> f64 {
        let mut total = 0.0;
        for i in 0..eval.inequalities.len() {
            let v = eval.inequalities[i] + row_dot(&eval.inequality_jacobian, i, d);
            total += self.inequality_weights[i] * (-v).max(0.0);
        }
        for i in 0..eval.equalities.len() {
            let v = eval.equalities[i] + row_dot(&eval.equality_jacobian, i, d);
            total += self.equality_weights[i] * v.abs();
        }
        total
    }

    /// The merit value of `kind` at `eval`.
    pub(crate) fn value(&self, kind: MeritKind, eval: &Evaluation) -> f64 {
        match kind {
            MeritKind::Penalty => eval.objective + self.weighted_violation(eval),
            MeritKind::Restoration => l1_violation(eval),
        }
    }

    /// The predicted directional derivative `D` of the merit of `kind` at `eval` along `d`.
    pub(crate) fn slope(&self, kind: MeritKind, eval: &Evaluation, d: &DVector<f64>) -> f64 {
        match kind {
            MeritKind::Penalty => {
                eval.gradient.dot(d) - self.weighted_violation(eval)
                    + self.weighted_linearised_violation(eval, d)
            }
            MeritKind::Restoration => -(l1_violation(eval) - linearised_violation(eval, d)),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn eval_at(x: &[f64]) -> Evaluation {
        // f = x0^2 + x1^2, g = x0 + x1 - 1 >= 0, h = x0 - x1 = 0
        let mut e = Evaluation::zeros(2, 1, 1);
        e.objective = x[0] * x[0] + x[1] * x[1];
        e.gradient = DVector::from_vec(vec![2.0 * x[0], 2.0 * x[1]]);
        e.inequalities[0] = x[0] + x[1] - 1.0;
        e.inequality_jacobian = DMatrix::from_row_slice(1, 2, &[1.0, 1.0]);
        e.equalities[0] = x[0] - x[1];
        e.equality_jacobian = DMatrix::from_row_slice(1, 2, &[1.0, -1.0]);
        e
    }

    fn multipliers(lambda: f64, mu: f64) -> Multipliers {
        let mut m = Multipliers::zeros(2, 1, 1);
        m.inequalities[0] = lambda;
        m.equalities[0] = mu;
        m
    }

    #[test]
    fn violation_and_merit_values() {
        let e = eval_at(&[0.0, 0.25]);
        assert!((l1_violation(&e) - (0.75 + 0.25)).abs() < 1e-15);
        let mut m = L1Merit::new(1, 1);
        m.update_for_multipliers(&multipliers(2.0, -4.0), 0.0);
        // 0.0625 + 2 * 0.75 + 4 * 0.25
        assert!((m.value(MeritKind::Penalty, &e) - (0.0625 + 1.5 + 1.0)).abs() < 1e-15);
        assert!((m.value(MeritKind::Restoration, &e) - 1.0).abs() < 1e-15);
        assert_eq!(m.max_weight(), 4.0);
    }

    #[test]
    fn powell_weights_decay_towards_the_multipliers_and_rise_at_once() {
        let mut m = L1Merit::new(1, 1);
        m.update_for_multipliers(&multipliers(1.0, 10.0), 0.5);
        assert_eq!((m.inequality_weights[0], m.equality_weights[0]), (1.5, 15.0));
        m.update_for_multipliers(&multipliers(1.0, 1.0), 0.5);
        assert_eq!((m.inequality_weights[0], m.equality_weights[0]), (1.5, 8.25));
        m.raise_to(100.0);
        assert_eq!(m.max_weight(), 100.0);
        assert_eq!(m.inequality_weights[0], 100.0);
    }

    #[test]
    fn linear_constraints_have_exact_linearised_violation() {
        let e = eval_at(&[0.0, 0.25]);
        let d = DVector::from_vec(vec![0.3, 0.1]);
        let direct = l1_violation(&eval_at(&[0.3, 0.35]));
        assert!((linearised_violation(&e, &d) - direct).abs() < 1e-15);
    }

    /// Along the exact QP step (here the exact Newton/KKT step of a convex quadratic with one
    /// inequality and one equality) with `nu_i >= |lambda_i|`, the merit decreases as predicted:
    /// `D < 0`, and `phi(x + d) <= phi(x) + 1e-4 D`; with too small weights `D > 0`.
    #[test]
    fn merit_decreases_along_the_qp_step() {
        let e = eval_at(&[0.0, 0.25]);
        // x* = (0.5, 0.5), lambda = 1, mu = 0; the QP at x with B = 2I (the exact Hessian) has
        // the same solution, so d = x* - x.
        let d = DVector::from_vec(vec![0.5, 0.25]);
        let mut merit = L1Merit::new(1, 1);
        merit.update_for_multipliers(&multipliers(1.0, 0.0), 0.5);
        let slope = merit.slope(MeritKind::Penalty, &e, &d);
        assert!(slope < 0.0, "D = {slope}");
        let trial = eval_at(&[0.5, 0.5]);
        assert!(
            merit.value(MeritKind::Penalty, &trial)
                <= merit.value(MeritKind::Penalty, &e) + 1e-4 * slope
        );
        assert!(merit.slope(MeritKind::Restoration, &e, &d) < 0.0);
        let mut weak = L1Merit::new(1, 1);
        weak.update_for_multipliers(&multipliers(0.05, 0.05), 0.0);
        assert!(weak.slope(MeritKind::Penalty, &e, &d) > 0.0);
    }
}
