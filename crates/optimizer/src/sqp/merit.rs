//! The l1 exact-penalty merit function and its penalty parameter.
//!
//! `phi(x; nu) = w f(x) + nu theta(x)`, with the l1 violation
//! `theta(x) = sum_i max(0, -g_i(x)) + sum_i |h_i(x)|` (bounds always hold) and `w = 1`, except in
//! feasibility restoration where `w = 0` and `phi = theta`.
//!
//! Along a QP step `d` with linearised violation
//! `m(d) = sum_i max(0, -(g_i + grad g_i^T d)) + sum_i |h_i + grad h_i^T d|`, the directional
//! derivative of `phi` is bounded by `D = w grad f^T d - nu (theta - m(d))`; for the exact QP
//! solution `D <= -d^T B d - (nu - ||lambda||_inf) theta < 0` once `nu >= ||lambda||_inf`
//! (Nocedal and Wright 2006, Theorem 18.2). The penalty follows Powell (1978):
//! `nu <- max(r, (nu + r) / 2)` with `r = (1 + margin) ||lambda||_inf`; in elastic mode `nu` is
//! at least the elastic penalty of the step.

use nalgebra::{DMatrix, DVector};

use super::problem::Evaluation;

/// `theta(x) = sum_i max(0, -g_i) + sum_i |h_i|` at `eval`.
pub(crate) fn l1_violation(eval: &Evaluation) -> f64 {
    let ineq: f64 = eval.inequalities.iter().map(|&g| (-g).max(0.0)).sum();
    let eq: f64 = eval.equalities.iter().map(|h| h.abs()).sum();
    ineq + eq
}

/// `m(d)`: the l1 violation of the constraints linearised at `eval`, after the step `d`.
pub(crate) fn linearised_violation(eval: &Evaluation, d: &DVector<f64>) -> f64 {
    linearised_violation_parts(
        &eval.inequalities,
        &eval.inequality_jacobian,
        &eval.equalities,
        &eval.equality_jacobian,
        d,
    )
}

fn linearised_violation_parts(
    g: &DVector<f64>,
    jg: &DMatrix<f64>,
    h: &DVector<f64>,
    jh: &DMatrix<f64>,
    d: &DVector<f64>,
) -> f64 {
    let mut total = 0.0;
    for i in 0..g.len() {
        let v = g[i] + jg.row(i).transpose().dot(d);
        total += (-v).max(0.0);
    }
    for i in 0..h.len() {
        let v = h[i] + jh.row(i).transpose().dot(d);
        total += v.abs();
    }
    total
}

/// The merit function `phi = w f + nu theta`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct L1Merit {
    /// Penalty `nu >= 0`.
    pub(crate) penalty: f64,
    /// Objective weight `w` (1, or 0 in feasibility restoration).
    pub(crate) objective_weight: f64,
}

impl L1Merit {
    /// `phi(x)` from the values at `x`.
    pub(crate) fn value(&self, eval: &Evaluation) -> f64 {
        self.objective_weight * eval.objective + self.penalty * l1_violation(eval)
    }

    /// `D = w grad f^T d - nu (theta - m(d))`, the predicted directional derivative.
    pub(crate) fn directional_derivative(
        &self,
        gradient_dot_step: f64,
        violation: f64,
        linearised_violation: f64,
    ) -> f64 {
        self.objective_weight * gradient_dot_step
            - self.penalty * (violation - linearised_violation)
    }

    /// Powell's update: `nu <- max(r, (nu + r) / 2)` with `r = (1 + margin) lambda_max`, so `nu`
    /// is never below what the step needs for descent but decays towards it when the multipliers
    /// shrink (a penalty fixed at an early, large multiplier would stall a curved valley).
    pub(crate) fn update_for_multipliers(&mut self, lambda_max: f64, margin: f64) {
        let needed = (1.0 + margin) * lambda_max;
        self.penalty = needed.max(0.5 * (self.penalty + needed));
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

    #[test]
    fn violation_and_merit_values() {
        let e = eval_at(&[0.0, 0.25]);
        assert!((l1_violation(&e) - (0.75 + 0.25)).abs() < 1e-15);
        let m = L1Merit { penalty: 2.0, objective_weight: 1.0 };
        assert!((m.value(&e) - (0.0625 + 2.0)).abs() < 1e-15);
        let restoration = L1Merit { penalty: 1.0, objective_weight: 0.0 };
        assert!((restoration.value(&e) - 1.0).abs() < 1e-15);
    }

    #[test]
    fn linear_constraints_have_exact_linearised_violation() {
        let e = eval_at(&[0.0, 0.25]);
        let d = DVector::from_vec(vec![0.3, 0.1]);
        let direct = l1_violation(&eval_at(&[0.3, 0.35]));
        assert!((linearised_violation(&e, &d) - direct).abs() < 1e-15);
    }

    /// Along the exact QP step (here the exact Newton/KKT step of an equality-and-inequality
    /// constrained convex quadratic) with `nu >= ||lambda||`, the merit decreases as predicted:
    /// `D < 0`, and `phi(x + alpha d) <= phi(x) + 1e-4 alpha D` for the full step.
    #[test]
    fn merit_decreases_along_the_qp_step() {
        let x = [0.0, 0.25];
        let e = eval_at(&x);
        // Solution of the problem: x* = (0.5, 0.5) with lambda_g = 1, mu = 0; the QP at x with
        // B = 2I (exact Hessian) has the same solution, so d = x* - x.
        let d = DVector::from_vec(vec![0.5, 0.25]);
        let mut merit = L1Merit { penalty: 0.0, objective_weight: 1.0 };
        merit.update_for_multipliers(1.0, 0.5);
        assert_eq!(merit.penalty, 1.5);
        let mut decaying = L1Merit { penalty: 10.5, objective_weight: 1.0 };
        decaying.update_for_multipliers(1.0, 0.5);
        assert_eq!(decaying.penalty, 6.0);
        let dd = merit.directional_derivative(
            e.gradient.dot(&d),
            l1_violation(&e),
            linearised_violation(&e, &d),
        );
        assert!(dd < 0.0, "D = {dd}");
        let trial = eval_at(&[0.5, 0.5]);
        assert!(merit.value(&trial) <= merit.value(&e) + 1e-4 * dd);
        // And a too-small penalty would not make the step a descent direction.
        let weak = L1Merit { penalty: 0.1, objective_weight: 1.0 };
        let dd_weak = weak.directional_derivative(
            e.gradient.dot(&d),
            l1_violation(&e),
            linearised_violation(&e, &d),
        );
        assert!(dd_weak > 0.0);
    }
}
