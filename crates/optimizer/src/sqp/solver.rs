//! The SQP solver: the iteration that ties the pieces together.
//!
//! Each iteration at `x_k` (always within the bounds):
//!
//! 1. solve the plain QP (`qp.rs`) with the damped-BFGS matrix `B_k` (`bfgs.rs`). If it is
//!    inconsistent, if Clarabel fails on it, or if its multipliers exceed
//!    `elastic_multiplier_limit * max(1, ||grad f||_inf)` (a nearly inconsistent
//!    linearisation), solve the elastic QP with penalty `rho`, raised 10x at a time by the
//!    steering rule of Byrd, Lopez-Calva and Nocedal (2012) until the step reduces the
//!    linearised violation by at least a tenth of what the feasibility QP (`w = 0`, Hessian `I`)
//!    achieves; past `elastic_penalty_max` take the feasibility step itself (restoration, merit
//!    `theta` alone);
//! 2. test the KKT conditions at `x_k` with the QP's multipliers (`kkt.rs`), and, if they fail
//!    at a feasible point, with least-squares multipliers on the QP's active set
//!    (`multipliers.rs`); stop if either certifies;
//! 3. update the l1 penalty weights (`merit.rs`, one per constraint, Powell's rule) and
//!    backtrack on the merit function (`line_search.rs`) from `alpha = 1`; if the full step of
//!    a consistent QP is rejected while it increased the violation, try the second-order
//!    correction: the same QP with the constraint values replaced by `c(x_k + d) - J_k d`,
//!    accepted if the corrected point passes the Armijo test of the full step (Nocedal and
//!    Wright 2006, section 18.3, Algorithm 18.3);
//! 4. evaluate the derivatives at the accepted point, test the KKT conditions there with the same
//!    multipliers (stop if they hold), and update `B` with `s = x_{k+1} - x_k` and
//!    `y = grad L(x_{k+1}, lambda) - grad L(x_k, lambda)`.
//!
//! Local infeasibility: when the feasibility QP cannot reduce the violation `theta > 0` (relative
//! `infeasibility_tol`), `x_k` is a first-order stationary point of `theta`. The objective-driven
//! elastic step is still taken (the point may be a saddle or maximum of `theta`, as at a zero
//! constraint gradient); only when that step is negligible or its line search fails is the point
//! a candidate, and then the coordinate probes `x +- delta_j e_j` (`delta_j = 0.01 max(1, |x_j|)`,
//! at most three times per solve) look for a decrease of `theta` that first derivatives cannot
//! see. If none is found the solve ends `Infeasible` at `x_k`, the least-violation point.
//!
//! A QP failure or a line-search failure first resets `B` and retries the iteration; only a
//! second failure with a fresh `B` ends the solve. Trial points are clipped into the bounds, so
//! the problem is never evaluated outside them; non-finite values at a trial point shrink the
//! step. The starting point is projected into the bounds. Every solve starts from the same
//! state (`B = I`, zero penalties, no remembered QP active set), so a reused solver gives the
//! same result as a new one.
//!
//! References: J. Nocedal and S. J. Wright, Numerical Optimization, 2nd ed., Springer 2006,
//! chapter 18; R. H. Byrd, G. Lopez-Calva and J. Nocedal, "A line search exact penalty method
//! using steering rules", Math. Program. 133, 2012; M. J. D. Powell, "A fast algorithm for
//! nonlinearly constrained optimization calculations", LNM 630, 1978.

use std::ops::ControlFlow;

use nalgebra::{DMatrix, DVector};

use super::bfgs::DampedBfgs;
use super::error::{SettingsError, SolveError};
use super::iteration::{IterationLog, StepKind};
use super::kkt::{KktResiduals, kkt_residuals, max_violation};
use super::line_search::Backtracking;
use super::merit::{L1Merit, MeritKind, l1_violation, linearised_violation};
use super::multipliers::LeastSquaresMultipliers;
use super::problem::{Evaluation, EvaluationRequest, NonlinearProgram};
use super::qp::{QpForm, QpInput, QpSettings, QpStep, QpSubproblem};
use super::settings::SqpSettings;
use super::solution::{Multipliers, SqpSolution};
use super::status::SqpStatus;

/// A reusable SQP solver. It keeps its work space (vectors, the quasi-Newton matrix and the
/// Clarabel QP solvers) between solves, so that repeated solves of problems of the same shape
/// (same `n`, `m_I`, `m_E` and the same pattern of finite and fixed bounds), such as a multi-start,
/// allocate nothing beyond Clarabel's own per-solve work. The work spaces of the four most
/// recently solved shapes are kept, so that alternating shapes (the bands of a damping schedule
/// have two or four constraints) do not rebuild them.
pub struct SqpSolver {
    settings: SqpSettings,
    /// Most recently used first.
    workspaces: Vec<Workspace>,
}

/// Number of problem shapes whose work spaces a solver keeps.
const WORK_SPACES: usize = 4;

impl std::fmt::Debug for SqpSolver {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("SqpSolver")
            .field("settings", &self.settings)
            .field("workspaces", &self.workspaces.len())
            .finish()
    }
}

/// Solves `problem` from `x0` with `settings` (a one-shot [`SqpSolver`]).
pub fn minimize<P: NonlinearProgram>(
    problem: &P,
    x0: &DVector<f64>,
    settings: SqpSettings,
) -> Result<SqpSolution, MinimizeError<P::Error>> {
    let mut solver = SqpSolver::new(settings).map_err(MinimizeError::Settings)?;
    solver.solve(problem, x0).map_err(MinimizeError::Solve)
}

/// Error of [`minimize`]: bad settings, or a [`SolveError`].
#[derive(Debug, thiserror::Error, PartialEq)]
pub enum MinimizeError<E> {
    /// The settings are invalid.
    #[error(transparent)]
    Settings(SettingsError),
    /// The solve could not start or was aborted.
    #[error(transparent)]
    Solve(SolveError<E>),
}

impl SqpSolver {
    /// A solver with validated `settings`.
    pub fn new(settings: SqpSettings) -> Result<Self, SettingsError> {
        settings.validate()?;
        Ok(Self { settings, workspaces: Vec::with_capacity(WORK_SPACES) })
    }

    /// The settings in use.
    pub fn settings(&self) -> &SqpSettings {
        &self.settings
    }

    /// Replaces the settings (validated); the work space is kept.
    pub fn set_settings(&mut self, settings: SqpSettings) -> Result<(), SettingsError> {
        settings.validate()?;
        let qp = qp_settings(&settings);
        for ws in &mut self.workspaces {
            ws.qp.plain.set_settings(qp);
            ws.qp.elastic.set_settings(qp);
        }
        self.settings = settings;
        Ok(())
    }

    /// Minimises `problem` from `x0` (projected into the bounds).
    pub fn solve<P: NonlinearProgram>(
        &mut self,
        problem: &P,
        x0: &DVector<f64>,
    ) -> Result<SqpSolution, SolveError<P::Error>> {
        self.solve_with_callback(problem, x0, |_| ControlFlow::Continue(()))
    }

    /// Like [`SqpSolver::solve`], calling `callback` after every accepted step; returning
    /// `ControlFlow::Break(())` ends the solve with status [`SqpStatus::Stopped`].
    pub fn solve_with_callback<P, F>(
        &mut self,
        problem: &P,
        x0: &DVector<f64>,
        mut callback: F,
    ) -> Result<SqpSolution, SolveError<P::Error>>
    where
        P: NonlinearProgram,
        F: FnMut(&IterationLog<'_>) -> ControlFlow<()>,
    {
        let n = problem.num_variables();
        let mi = problem.num_inequalities();
        let me = problem.num_equalities();
        if n == 0 {
            return Err(SolveError::NoVariables);
        }
        if x0.len() != n {
            return Err(SolveError::Dimension { field: "x0", expected: n, found: x0.len() });
        }
        if let Some((index, &value)) = x0.iter().enumerate().find(|(_, v)| !v.is_finite()) {
            return Err(SolveError::NonFiniteStart { index, value });
        }
        let mut lower = DVector::from_element(n, f64::NEG_INFINITY);
        let mut upper = DVector::from_element(n, f64::INFINITY);
        problem.bounds(&mut lower, &mut upper);
        if lower.len() != n {
            return Err(SolveError::Dimension { field: "lower", expected: n, found: lower.len() });
        }
        if upper.len() != n {
            return Err(SolveError::Dimension { field: "upper", expected: n, found: upper.len() });
        }
        for j in 0..n {
            let (l, u) = (lower[j], upper[j]);
            if l.is_nan() || l == f64::INFINITY {
                return Err(SolveError::InvalidBound { field: "lower", index: j, value: l });
            }
            if u.is_nan() || u == f64::NEG_INFINITY {
                return Err(SolveError::InvalidBound { field: "upper", index: j, value: u });
            }
            if l > u {
                return Err(SolveError::InvertedBounds { index: j, lower: l, upper: u });
            }
        }

        match self
            .workspaces
            .iter()
            .position(|ws| ws.n == n && ws.qp.plain.matches(mi, me, &lower, &upper))
        {
            Some(0) => {}
            Some(k) => self.workspaces[..=k].rotate_right(1),
            None => {
                self.workspaces.truncate(WORK_SPACES - 1);
                self.workspaces
                    .insert(0, Workspace::new(n, mi, me, &lower, &upper, &self.settings));
            }
        }
        let ws = &mut self.workspaces[0];
        ws.point.lower.copy_from(&lower);
        ws.point.upper.copy_from(&upper);
        let mut run = Run {
            problem,
            settings: &self.settings,
            ws,
            function_evaluations: 0,
            gradient_evaluations: 0,
            iterations: 0,
            merit: L1Merit::new(mi, me),
            kkt: KktResiduals::default(),
            rounding_steps: 0,
        };
        let qp_solves_before = run.ws.qp.plain.solves + run.ws.qp.elastic.solves;
        let ipm_before = run.ws.qp.plain.clarabel_solves + run.ws.qp.elastic.clarabel_solves;
        let status = run.iterate(x0, &mut callback)?;
        let mut solution = run.solution(status);
        solution.qp_solves -= qp_solves_before;
        solution.qp_interior_point_solves -= ipm_before;
        Ok(solution)
    }
}

fn qp_settings(settings: &SqpSettings) -> QpSettings {
    QpSettings {
        max_iterations: settings.qp_max_iterations,
        tolerance: settings.qp_tol,
        active_set_tol: settings.active_set_tol,
        warm_start: settings.qp_warm_start,
        dual_active_set: settings.qp_dual_active_set,
    }
}

/// An elastic step below this, relative to `max(1, ||x||_inf)`, counts as no step.
const NEGLIGIBLE_STEP: f64 = 1e-9;
/// Relative size `delta_j = PROBE_STEP max(1, |x_j|)` of the coordinate probes of the violation.
const PROBE_STEP: f64 = 1e-2;
/// At most this many probes per solve escape from stationary points of the violation.
const MAX_PROBES: usize = 3;

/// Everything a solve works on, allocated once per problem shape.
struct Workspace {
    n: usize,
    point: PointState,
    x_trial: DVector<f64>,
    trial: Evaluation,
    qp: QpState,
    multipliers: Multipliers,
    estimate: Multipliers,
    least_squares: LeastSquaresMultipliers,
    s: DVector<f64>,
    y: DVector<f64>,
    work: DVector<f64>,
}

/// The current point and what the QPs are built from.
struct PointState {
    lower: DVector<f64>,
    upper: DVector<f64>,
    x: DVector<f64>,
    current: Evaluation,
    corrected_inequalities: DVector<f64>,
    corrected_equalities: DVector<f64>,
    bfgs: DampedBfgs,
    /// `I`, the Hessian of the feasibility QP.
    identity: DMatrix<f64>,
}

/// The two QP forms and the steps they produce.
struct QpState {
    plain: QpSubproblem,
    elastic: QpSubproblem,
    step: QpStep,
    feasibility_step: QpStep,
    correction_step: QpStep,
}

impl Workspace {
    fn new(
        n: usize,
        mi: usize,
        me: usize,
        lower: &DVector<f64>,
        upper: &DVector<f64>,
        settings: &SqpSettings,
    ) -> Self {
        let qp = qp_settings(settings);
        Self {
            n,
            point: PointState {
                lower: lower.clone(),
                upper: upper.clone(),
                x: DVector::zeros(n),
                current: Evaluation::zeros(n, mi, me),
                corrected_inequalities: DVector::zeros(mi),
                corrected_equalities: DVector::zeros(me),
                bfgs: DampedBfgs::new(n, settings.bfgs_damping, settings.bfgs_initial_scaling),
                identity: DMatrix::identity(n, n),
            },
            x_trial: DVector::zeros(n),
            trial: Evaluation::zeros(n, mi, me),
            qp: QpState {
                plain: QpSubproblem::new(QpForm::Plain, mi, me, lower, upper, qp),
                elastic: QpSubproblem::new(QpForm::Elastic, mi, me, lower, upper, qp),
                step: QpStep::zeros(n, mi, me),
                feasibility_step: QpStep::zeros(n, mi, me),
                correction_step: QpStep::zeros(n, mi, me),
            },
            multipliers: Multipliers::zeros(n, mi, me),
            estimate: Multipliers::zeros(n, mi, me),
            least_squares: LeastSquaresMultipliers::new(n, mi, me),
            s: DVector::zeros(n),
            y: DVector::zeros(n),
            work: DVector::zeros(n),
        }
    }
}

/// The outcome of computing a step at the current point.
enum StepOutcome {
    /// A step is in `ws.qp.step`; search along it with `merit`.
    Step {
        kind: StepKind,
        form: QpForm,
        elastic_penalty: f64,
        merit: MeritKind,
        /// The linearisation was consistent, so the multipliers are KKT estimates.
        consistent: bool,
        /// The current point is an infeasible first-order stationary point of the violation
        /// (the step is driven by the objective alone); if it fails, the point is a candidate
        /// for local infeasibility.
        stationary_violation: bool,
    },
    /// The current point is a stationary point of the violation.
    Infeasible,
    /// No QP could be solved.
    QpFailure,
}

/// The outcome of a line search.
enum SearchOutcome {
    /// `x_trial` and `trial` hold the accepted point (values).
    Accepted { alpha: f64, corrected: bool },
    /// No acceptable step.
    Failed,
    /// The evaluation budget ran out.
    Budget,
}

struct Run<'a, P: NonlinearProgram> {
    problem: &'a P,
    settings: &'a SqpSettings,
    ws: &'a mut Workspace,
    function_evaluations: usize,
    gradient_evaluations: usize,
    iterations: usize,
    merit: L1Merit,
    kkt: KktResiduals,
    /// Consecutive full steps accepted at rounding level (see [`MAX_ROUNDING_STEPS`]).
    rounding_steps: usize,
}

/// At most this many consecutive full steps are accepted by the rounding-level rule of
/// [`Backtracking::within_rounding`]; beyond them the point is as good as the arithmetic allows
/// and the search proceeds by the Armijo rule alone (and fails, ending the solve, if it must).
const MAX_ROUNDING_STEPS: usize = 3;

impl<P: NonlinearProgram> Run<'_, P> {
    fn constrained(&self) -> bool {
        self.ws.point.current.inequalities.len() + self.ws.point.current.equalities.len() > 0
    }

    /// Evaluates at `ws.x_trial` into `ws.trial`.
    fn evaluate_trial(&mut self, request: EvaluationRequest) -> Result<(), SolveError<P::Error>> {
        if request.values() {
            self.function_evaluations += 1;
        }
        if request.derivatives() {
            self.gradient_evaluations += 1;
        }
        self.problem
            .evaluate(&self.ws.x_trial, request, &mut self.ws.trial)
            .map_err(SolveError::Aborted)
    }

    fn trial_request(&self) -> EvaluationRequest {
        if self.settings.derivatives_with_values {
            EvaluationRequest::ValuesAndDerivatives
        } else {
            EvaluationRequest::Values
        }
    }

    fn budget_left(&self) -> bool {
        self.function_evaluations < self.settings.max_function_evaluations
    }

    fn iterate<F>(
        &mut self,
        x0: &DVector<f64>,
        callback: &mut F,
    ) -> Result<SqpStatus, SolveError<P::Error>>
    where
        F: FnMut(&IterationLog<'_>) -> ControlFlow<()>,
    {
        let ws = &mut *self.ws;
        for j in 0..ws.n {
            ws.point.x[j] = x0[j].clamp(ws.point.lower[j], ws.point.upper[j]);
        }
        ws.x_trial.copy_from(&ws.point.x);
        ws.point.bfgs.restart();
        self.merit.reset();
        let ws = &mut *self.ws;
        ws.qp.plain.forget_active_set();
        ws.qp.elastic.forget_active_set();
        ws.multipliers.inequalities.fill(0.0);
        ws.multipliers.equalities.fill(0.0);
        ws.multipliers.lower_bounds.fill(0.0);
        ws.multipliers.upper_bounds.fill(0.0);
        self.evaluate_trial(EvaluationRequest::ValuesAndDerivatives)?;
        let ws = &mut *self.ws;
        std::mem::swap(&mut ws.point.current, &mut ws.trial);
        if !ws.point.current.values_are_finite() || !ws.point.current.derivatives_are_finite() {
            self.update_kkt();
            return Ok(SqpStatus::NumericalError);
        }
        self.update_kkt();
        let mut probes = 0;

        loop {
            let outcome = self.compute_step();
            let (kind, form, elastic_penalty, merit, consistent, stationary_violation) =
                match outcome {
                    StepOutcome::Step {
                        kind,
                        form,
                        elastic_penalty,
                        merit,
                        consistent,
                        stationary_violation,
                    } => (kind, form, elastic_penalty, merit, consistent, stationary_violation),
                    StepOutcome::Infeasible => {
                        if probes < MAX_PROBES && self.budget_left() && self.probe_violation()? {
                            probes += 1;
                            continue;
                        }
                        self.update_kkt();
                        return Ok(SqpStatus::Infeasible);
                    }
                    StepOutcome::QpFailure => {
                        if !self.ws.point.bfgs.is_fresh() {
                            self.ws.point.bfgs.reset();
                            continue;
                        }
                        self.update_kkt();
                        return Ok(SqpStatus::QpFailure);
                    }
                };
            if consistent {
                self.ws.multipliers.copy_from(&self.ws.qp.step.multipliers);
                self.update_kkt();
                if self.kkt.satisfied(self.settings) || self.least_squares_certificate() {
                    return Ok(SqpStatus::Converged);
                }
            }
            if self.iterations >= self.settings.max_iterations {
                self.update_kkt();
                return Ok(SqpStatus::MaxIterations);
            }
            if !self.budget_left() {
                self.update_kkt();
                return Ok(SqpStatus::MaxFunctionEvaluations);
            }

            let (alpha, corrected) =
                match self.line_search(merit, form, elastic_penalty, consistent)? {
                    SearchOutcome::Accepted { alpha, corrected } => (alpha, corrected),
                    SearchOutcome::Budget => {
                        self.update_kkt();
                        return Ok(SqpStatus::MaxFunctionEvaluations);
                    }
                    SearchOutcome::Failed if stationary_violation => {
                        // No progress from an infeasible stationary point of the violation.
                        if probes < MAX_PROBES && self.budget_left() && self.probe_violation()? {
                            probes += 1;
                            continue;
                        }
                        self.update_kkt();
                        return Ok(SqpStatus::Infeasible);
                    }
                    SearchOutcome::Failed => {
                        if !self.ws.point.bfgs.is_fresh() {
                            self.ws.point.bfgs.reset();
                            continue;
                        }
                        self.update_kkt();
                        return Ok(SqpStatus::LineSearchFailure);
                    }
                };

            if !self.settings.derivatives_with_values {
                self.evaluate_trial(EvaluationRequest::Derivatives)?;
            }
            if !self.ws.trial.derivatives_are_finite() {
                self.update_kkt();
                return Ok(SqpStatus::NumericalError);
            }
            self.accept_trial();
            self.iterations += 1;
            self.ws.multipliers.copy_from(&self.ws.qp.step.multipliers);
            self.update_kkt();

            let ws = &*self.ws;
            let log = IterationLog {
                iteration: self.iterations,
                x: &ws.point.x,
                objective: ws.point.current.objective,
                constraint_violation: self.kkt.feasibility,
                kkt: self.kkt,
                step_length: alpha,
                step_norm: ws.qp.step.d.amax(),
                penalty: match merit {
                    MeritKind::Penalty => self.merit.max_weight(),
                    MeritKind::Restoration => 1.0,
                },
                kind,
                second_order_correction: corrected,
                function_evaluations: self.function_evaluations,
                gradient_evaluations: self.gradient_evaluations,
            };
            if callback(&log).is_break() {
                return Ok(SqpStatus::Stopped);
            }
            if consistent && self.kkt.satisfied(self.settings) {
                return Ok(SqpStatus::Converged);
            }
        }
    }

    /// At a first-order stationary point of the violation `theta`, before declaring local
    /// infeasibility: evaluates `theta` at the coordinate probes `x +- delta_j e_j` (within the
    /// bounds), and moves to the best one if it reduces `theta` by more than
    /// `infeasibility_tol max(1, theta)` (a saddle of the violation that first derivatives cannot
    /// see; e.g. a point of symmetry). The Hessian approximation is reset. Returns whether it
    /// moved.
    fn probe_violation(&mut self) -> Result<bool, SolveError<P::Error>> {
        let settings = self.settings;
        let theta0 = l1_violation(&self.ws.point.current);
        let mut best = (theta0 - settings.infeasibility_tol * theta0.max(1.0), usize::MAX, 0.0);
        let n = self.ws.n;
        for j in 0..n {
            for sign in [1.0, -1.0] {
                if !self.budget_left() {
                    continue;
                }
                let ws = &mut *self.ws;
                let xj = ws.point.x[j];
                let delta = sign * PROBE_STEP * xj.abs().max(1.0);
                let probe = (xj + delta).clamp(ws.point.lower[j], ws.point.upper[j]);
                if probe == xj {
                    continue;
                }
                ws.x_trial.copy_from(&ws.point.x);
                ws.x_trial[j] = probe;
                self.evaluate_trial(EvaluationRequest::Values)?;
                if self.ws.trial.values_are_finite() {
                    let theta = l1_violation(&self.ws.trial);
                    if theta < best.0 {
                        best = (theta, j, probe);
                    }
                }
            }
        }
        let (_, j, probe) = best;
        if j == usize::MAX {
            return Ok(false);
        }
        let ws = &mut *self.ws;
        ws.x_trial.copy_from(&ws.point.x);
        ws.x_trial[j] = probe;
        self.evaluate_trial(EvaluationRequest::ValuesAndDerivatives)?;
        let ws = &mut *self.ws;
        if !ws.trial.values_are_finite() || !ws.trial.derivatives_are_finite() {
            return Ok(false);
        }
        std::mem::swap(&mut ws.point.x, &mut ws.x_trial);
        std::mem::swap(&mut ws.point.current, &mut ws.trial);
        ws.point.bfgs.reset();
        ws.qp.plain.forget_active_set();
        ws.qp.elastic.forget_active_set();
        Ok(true)
    }

    /// When the QP's multipliers do not certify a feasible point, tries the least-squares
    /// multipliers on the same active set (`multipliers.rs`); on success they become the
    /// solution's multipliers.
    fn least_squares_certificate(&mut self) -> bool {
        if self.kkt.feasibility > self.settings.feasibility_tol {
            return false;
        }
        let ws = &mut *self.ws;
        if !ws.least_squares.estimate(&ws.point.current, &ws.multipliers, &mut ws.estimate) {
            return false;
        }
        let kkt = kkt_residuals(
            &ws.point.current,
            &ws.point.x,
            &ws.point.lower,
            &ws.point.upper,
            &ws.estimate,
            &mut ws.work,
        );
        if kkt.satisfied(self.settings) {
            ws.multipliers.copy_from(&ws.estimate);
            self.kkt = kkt;
            true
        } else {
            false
        }
    }

    fn update_kkt(&mut self) {
        let ws = &mut *self.ws;
        self.kkt = kkt_residuals(
            &ws.point.current,
            &ws.point.x,
            &ws.point.lower,
            &ws.point.upper,
            &ws.multipliers,
            &mut ws.work,
        );
    }

    /// Updates `B` with the pair from `current` to `trial` (multipliers of the step), then makes
    /// the trial point current.
    fn accept_trial(&mut self) {
        let ws = &mut *self.ws;
        let lambda = &ws.qp.step.multipliers;
        ws.s.copy_from(&ws.x_trial);
        ws.s -= &ws.point.x;
        // y = grad f_t - J_t^T lambda - (grad f_c - J_c^T lambda)
        ws.y.copy_from(&ws.trial.gradient);
        ws.y.gemv_tr(-1.0, &ws.trial.inequality_jacobian, &lambda.inequalities, 1.0);
        ws.y.gemv_tr(-1.0, &ws.trial.equality_jacobian, &lambda.equalities, 1.0);
        ws.y -= &ws.point.current.gradient;
        ws.y.gemv_tr(1.0, &ws.point.current.inequality_jacobian, &lambda.inequalities, 1.0);
        ws.y.gemv_tr(1.0, &ws.point.current.equality_jacobian, &lambda.equalities, 1.0);
        ws.point.bfgs.update(&ws.s, &ws.y);
        std::mem::swap(&mut ws.point.x, &mut ws.x_trial);
        std::mem::swap(&mut ws.point.current, &mut ws.trial);
    }

    fn qp_input<'b>(ws: &'b PointState, weight: f64, rho: f64, corrected: bool) -> QpInput<'b> {
        QpInput {
            // The feasibility QP (w = 0) measures the violation's own first-order decrease: its
            // Hessian must not carry the Lagrangian's (possibly huge) multipliers.
            hessian: if weight == 0.0 { &ws.identity } else { ws.bfgs.matrix() },
            gradient: &ws.current.gradient,
            objective_weight: weight,
            inequalities: if corrected {
                &ws.corrected_inequalities
            } else {
                &ws.current.inequalities
            },
            inequality_jacobian: &ws.current.inequality_jacobian,
            equalities: if corrected { &ws.corrected_equalities } else { &ws.current.equalities },
            equality_jacobian: &ws.current.equality_jacobian,
            x: &ws.x,
            lower: &ws.lower,
            upper: &ws.upper,
            elastic_penalty: rho,
        }
    }

    fn compute_step(&mut self) -> StepOutcome {
        let settings = self.settings;
        let ws = &mut *self.ws;
        let input = Self::qp_input(&ws.point, 1.0, 0.0, false);
        let outcome = ws.qp.plain.solve(&input, &mut ws.qp.step);
        // Multipliers beyond the largest elastic penalty mean a nearly inconsistent
        // linearisation: the elastic QP bounds them instead.
        let limit = settings.elastic_multiplier_limit * ws.point.current.gradient.amax().max(1.0);
        let bounded = ws.qp.step.multipliers.constraint_norm_inf() <= limit;
        if outcome.is_usable() && bounded {
            self.merit.update_for_multipliers(&ws.qp.step.multipliers, settings.penalty_margin);
            return StepOutcome::Step {
                kind: StepKind::Normal,
                form: QpForm::Plain,
                elastic_penalty: 0.0,
                merit: MeritKind::Penalty,
                consistent: true,
                stationary_violation: false,
            };
        }
        if !self.constrained() {
            return StepOutcome::QpFailure;
        }
        self.elastic_step()
    }

    /// The elastic QP with the steering rule, or a restoration step, or `Infeasible`.
    fn elastic_step(&mut self) -> StepOutcome {
        let settings = self.settings;
        let ws = &mut *self.ws;
        let theta = l1_violation(&ws.point.current);
        let lin_tol = (1e-3 * settings.feasibility_tol).max(1e-12 * theta);
        let gradient_scale = ws.point.current.gradient.amax().max(1.0);
        let mut rho = self
            .merit
            .max_weight()
            .max(settings.elastic_penalty_initial * gradient_scale)
            .min(settings.elastic_penalty_max);
        let elastic = |rho: f64, consistent: bool, stationary_violation: bool| StepOutcome::Step {
            kind: StepKind::Elastic,
            form: QpForm::Elastic,
            elastic_penalty: rho,
            merit: MeritKind::Penalty,
            consistent,
            stationary_violation,
        };
        let mut best_feasibility: Option<f64> = None;
        while rho <= settings.elastic_penalty_max {
            let input = Self::qp_input(&ws.point, 1.0, rho, false);
            if !ws.qp.elastic.solve(&input, &mut ws.qp.step).is_usable() {
                return StepOutcome::QpFailure;
            }
            let lin = linearised_violation(&ws.point.current, &ws.qp.step.d);
            if lin <= lin_tol {
                self.merit.update_for_multipliers(&ws.qp.step.multipliers, settings.penalty_margin);
                return elastic(rho, true, false);
            }
            let m_inf = match best_feasibility {
                Some(m) => m,
                None => {
                    let input = Self::qp_input(&ws.point, 0.0, 1.0, false);
                    if !ws.qp.elastic.solve(&input, &mut ws.qp.feasibility_step).is_usable() {
                        return StepOutcome::QpFailure;
                    }
                    let m = linearised_violation(&ws.point.current, &ws.qp.feasibility_step.d);
                    if theta - m <= settings.infeasibility_tol * theta.max(1.0) {
                        // x is a first-order stationary point of the violation. If it is not
                        // feasible and the elastic step is negligible too (x is stationary for
                        // f + rho theta as well), it is a candidate for local infeasibility;
                        // otherwise the elastic step (driven by the objective) is taken.
                        let x_scale = ws.point.x.amax().max(1.0);
                        let negligible = ws.qp.step.d.amax() <= NEGLIGIBLE_STEP * x_scale;
                        let infeasible =
                            max_violation(&ws.point.current) > settings.feasibility_tol;
                        if infeasible && negligible {
                            return StepOutcome::Infeasible;
                        }
                        self.merit.raise_to(rho);
                        return elastic(rho, false, infeasible);
                    }
                    best_feasibility = Some(m);
                    m
                }
            };
            if m_inf > lin_tol && theta - lin >= 0.1 * (theta - m_inf) {
                self.merit.raise_to(rho);
                return elastic(rho, false, false);
            }
            rho *= 10.0;
        }
        // Restoration: the feasibility step, with the violation alone as merit.
        if best_feasibility.is_none() {
            return StepOutcome::QpFailure;
        }
        ws.qp.step.d.copy_from(&ws.qp.feasibility_step.d);
        ws.qp.step.multipliers.copy_from(&ws.qp.feasibility_step.multipliers);
        StepOutcome::Step {
            kind: StepKind::Restoration,
            form: QpForm::Elastic,
            elastic_penalty: 1.0,
            merit: MeritKind::Restoration,
            consistent: false,
            stationary_violation: false,
        }
    }

    /// Sets `x_trial = clip(x + alpha d)`.
    fn set_trial(ws: &mut Workspace, alpha: f64, use_correction: bool) {
        let d = if use_correction { &ws.qp.correction_step.d } else { &ws.qp.step.d };
        for j in 0..ws.n {
            ws.x_trial[j] =
                (ws.point.x[j] + alpha * d[j]).clamp(ws.point.lower[j], ws.point.upper[j]);
        }
    }

    fn line_search(
        &mut self,
        merit: MeritKind,
        form: QpForm,
        elastic_penalty: f64,
        consistent: bool,
    ) -> Result<SearchOutcome, SolveError<P::Error>> {
        let settings = self.settings;
        let search = Backtracking {
            armijo: settings.armijo,
            shrink_min: settings.backtrack_min,
            shrink_max: settings.backtrack_max,
            min_step: settings.min_step_length,
        };
        let phi0 = self.merit.value(merit, &self.ws.point.current);
        let theta0 = l1_violation(&self.ws.point.current);
        let slope = self.merit.slope(merit, &self.ws.point.current, &self.ws.qp.step.d);
        if slope.is_nan() || slope >= 0.0 || self.ws.qp.step.d.amax() == 0.0 {
            return Ok(SearchOutcome::Failed);
        }
        let request = self.trial_request();
        let mut alpha = 1.0;
        loop {
            if !self.budget_left() {
                return Ok(SearchOutcome::Budget);
            }
            Self::set_trial(self.ws, alpha, false);
            if self.ws.x_trial == self.ws.point.x {
                // The step no longer changes x in floating point: no progress is possible.
                return Ok(SearchOutcome::Failed);
            }
            self.evaluate_trial(request)?;
            let finite = self.ws.trial.values_are_finite();
            let phi = finite.then(|| self.merit.value(merit, &self.ws.trial));
            if let Some(phi) = phi
                && search.accepts(phi0, slope, alpha, phi)
            {
                self.rounding_steps = 0;
                return Ok(SearchOutcome::Accepted { alpha, corrected: false });
            }
            if alpha == 1.0
                && let Some(phi) = phi
                && self.rounding_steps < MAX_ROUNDING_STEPS
                && search.within_rounding(phi0, slope, phi)
                && l1_violation(&self.ws.trial) <= theta0.max(settings.feasibility_tol)
            {
                // Predicted and actual change of the merit are both at rounding level, where
                // the Armijo comparison decides nothing: take the full step and let the KKT
                // test at the new point judge it.
                self.rounding_steps += 1;
                return Ok(SearchOutcome::Accepted { alpha, corrected: false });
            }
            if alpha == 1.0
                && finite
                && settings.second_order_correction
                && consistent
                && self.constrained()
                && l1_violation(&self.ws.trial) > theta0
                && self.budget_left()
                && self.second_order_correction(form, elastic_penalty)
            {
                Self::set_trial(self.ws, 1.0, true);
                self.evaluate_trial(request)?;
                if self.ws.trial.values_are_finite()
                    && search.accepts(phi0, slope, 1.0, self.merit.value(merit, &self.ws.trial))
                {
                    return Ok(SearchOutcome::Accepted { alpha: 1.0, corrected: true });
                }
            }
            match search.next_step(phi0, slope, alpha, phi) {
                Some(next) => alpha = next,
                None => return Ok(SearchOutcome::Failed),
            }
        }
    }

    /// Solves the correction QP from the values at `x + d` (in `trial`); the step goes to
    /// `correction_step`. Returns whether it succeeded.
    fn second_order_correction(&mut self, form: QpForm, elastic_penalty: f64) -> bool {
        let ws = &mut *self.ws;
        // c_corr = c(x + d) - J d
        ws.point.corrected_inequalities.copy_from(&ws.trial.inequalities);
        ws.point.corrected_inequalities.gemv(
            -1.0,
            &ws.point.current.inequality_jacobian,
            &ws.qp.step.d,
            1.0,
        );
        ws.point.corrected_equalities.copy_from(&ws.trial.equalities);
        ws.point.corrected_equalities.gemv(
            -1.0,
            &ws.point.current.equality_jacobian,
            &ws.qp.step.d,
            1.0,
        );
        let input = Self::qp_input(&ws.point, 1.0, elastic_penalty, true);
        let qp = match form {
            QpForm::Plain => &mut ws.qp.plain,
            QpForm::Elastic => &mut ws.qp.elastic,
        };
        qp.solve(&input, &mut ws.qp.correction_step).is_usable()
    }

    fn solution(&self, status: SqpStatus) -> SqpSolution {
        let ws = &*self.ws;
        SqpSolution {
            status,
            x: ws.point.x.clone(),
            objective: ws.point.current.objective,
            multipliers: ws.multipliers.clone(),
            constraint_violation: max_violation(&ws.point.current),
            kkt: self.kkt,
            iterations: self.iterations,
            function_evaluations: self.function_evaluations,
            gradient_evaluations: self.gradient_evaluations,
            qp_solves: ws.qp.plain.solves + ws.qp.elastic.solves,
            qp_interior_point_solves: ws.qp.plain.clarabel_solves + ws.qp.elastic.clarabel_solves,
            penalty: self.merit.max_weight(),
        }
    }
}
