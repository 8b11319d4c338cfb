//! The per-iteration record handed to a solve's callback.

use nalgebra::DVector;

use super::kkt::KktResiduals;

/// Which kind of step an iteration took.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum StepKind {
    /// A step of the plain QP (consistent linearisation).
    Normal,
    /// A step of the elastic (l1-relaxed) QP.
    Elastic,
    /// A feasibility-restoration step that minimises the linearised violation alone.
    Restoration,
}

/// What happened in one SQP iteration, passed to the callback of
/// [`crate::sqp::SqpSolver::solve_with_callback`] after each accepted step.
#[derive(Clone, Copy, Debug)]
pub struct IterationLog<'a> {
    /// Iteration number, from 1.
    pub iteration: usize,
    /// The new point.
    pub x: &'a DVector<f64>,
    /// `f` at the new point.
    pub objective: f64,
    /// Largest constraint violation at the new point.
    pub constraint_violation: f64,
    /// KKT residuals at the new point with the multipliers of the step's QP.
    pub kkt: KktResiduals,
    /// Accepted step length `alpha` in `(0, 1]`.
    pub step_length: f64,
    /// Infinity norm of the QP step `d` (before the step length).
    pub step_norm: f64,
    /// Penalty parameter of the merit function used by the line search.
    pub penalty: f64,
    /// The kind of step taken.
    pub kind: StepKind,
    /// Whether the accepted point came from a second-order correction.
    pub second_order_correction: bool,
    /// Function evaluations so far.
    pub function_evaluations: usize,
    /// Gradient evaluations so far.
    pub gradient_evaluations: usize,
}
