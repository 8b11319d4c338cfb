//! The quadratic subproblem, solved by Clarabel with a fixed sparsity pattern.
//!
//! At the current point `x` (bounds `l <= x <= u`), with `B` the quasi-Newton Hessian, the
//! **plain** QP in the step `d` is
//!
//! ```text
//! min  w grad f^T d + 1/2 d^T B d
//! s.t. h + J_h d = 0,   g + J_g d >= 0,   l - x <= d <= u - x
//! ```
//!
//! and the **elastic** QP (l1 relaxation, used when the plain one is inconsistent) adds
//! `t_g >= 0`, `t_h` and the penalty `rho`:
//!
//! ```text
//! min  w grad f^T d + 1/2 d^T B d + rho (sum t_g + sum t_h)
//! s.t. g + J_g d + t_g >= 0,   -t_h <= h + J_h d <= t_h,   t_g >= 0,   l - x <= d <= u - x
//! ```
//!
//! which is always feasible (`d = 0`, `t` large). `w = 1`, or `w = 0` for the feasibility
//! problem that measures how far the linearised violation can be reduced.
//!
//! Clarabel form: `min 1/2 v^T P v + q^T v` s.t. `A v + s = b`, `s` in a zero cone (equalities
//! and fixed variables) times a nonnegative cone. A QP is solved, in this order, (1) on the
//! active set remembered from the previous QP of the same form (`polish.rs`), (2) for the plain
//! form, by the dense dual active-set method of Goldfarb and Idnani (`dual_active_set.rs`), and
//! (3) by Clarabel; (1) and (2) are accepted only if the result passes the polisher's optimality
//! checks, and far from an SQP solution (2) leaves solutions with weakly active rows to
//! Clarabel. For the small problems of the SQP (1) and (2) cost a few dense factorisations,
//! Clarabel a few hundred thousand instructions (its set-up, timers and some ten interior-point
//! iterations), so Clarabel is the fallback (the elastic form, whose `P` is singular in the
//! elastic variables; infeasible or ill-conditioned QPs). One `DefaultSolver` per form is created
//! at the first solve and updated in place afterwards (`presolve_enable = false`, equilibration
//! off: its scaling would be frozen at the first data), dense blocks in CSC with structural zeros
//! kept.
//! Instead, every solve scales each row of `A` to unit infinity norm and the objective by
//! `1 / max(1, ||q||_inf, max|B|)`; multipliers are mapped back. A solve that does not end
//! `Solved` is checked against its own residuals (a reduced-accuracy result, `AlmostSolved`,
//! `InsufficientProgress`, `MaxIterations` and the like, is accepted when the primal and dual
//! residuals are below `1e-6` of the data, the multipliers are nonnegative and the
//! complementarity gap is below `1e-8` of the objective's terms); otherwise it is retried once with
//! fallback settings (a fresh solver with Clarabel's equilibration on, twice the iterations,
//! looser tolerances). Interior-point solutions are never exactly on active constraints: a row
//! counts as active when its scaled slack is below its scaled multiplier; the multipliers of
//! inactive rows are set to zero and steps onto active bounds are snapped onto the bound.

use clarabel::algebra::CscMatrix;
use clarabel::solver::{
    DefaultSettings, DefaultSettingsBuilder, DefaultSolver, IPSolver, SolverStatus, SupportedConeT,
};
use nalgebra::{DMatrix, DVector};

use super::dual_active_set::DualActiveSet;
use super::polish::{CscQp, Polisher};
use super::solution::Multipliers;

/// Which QP of the two.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum QpForm {
    /// The plain QP.
    Plain,
    /// The elastic (l1-relaxed) QP.
    Elastic,
}

/// The data of one QP, all at the current point.
pub(crate) struct QpInput<'a> {
    pub(crate) hessian: &'a DMatrix<f64>,
    pub(crate) gradient: &'a DVector<f64>,
    /// `w`: 1, or 0 for the feasibility problem.
    pub(crate) objective_weight: f64,
    pub(crate) inequalities: &'a DVector<f64>,
    pub(crate) inequality_jacobian: &'a DMatrix<f64>,
    pub(crate) equalities: &'a DVector<f64>,
    pub(crate) equality_jacobian: &'a DMatrix<f64>,
    pub(crate) x: &'a DVector<f64>,
    pub(crate) lower: &'a DVector<f64>,
    pub(crate) upper: &'a DVector<f64>,
    /// `rho` of the elastic QP (ignored by the plain one).
    pub(crate) elastic_penalty: f64,
}

/// How a QP solve ended.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum QpOutcome {
    /// Solved to the QP tolerances.
    Solved,
    /// Reduced accuracy, but the residuals are small.
    Inexact,
    /// Clarabel reports the QP primal infeasible.
    Infeasible,
    /// No usable solution.
    Failed,
}

impl QpOutcome {
    pub(crate) fn is_usable(self) -> bool {
        matches!(self, Self::Solved | Self::Inexact)
    }
}

/// The step and multipliers of a solved QP.
#[derive(Clone, Debug)]
pub(crate) struct QpStep {
    pub(crate) d: DVector<f64>,
    pub(crate) multipliers: Multipliers,
}

impl QpStep {
    pub(crate) fn zeros(n: usize, mi: usize, me: usize) -> Self {
        Self { d: DVector::zeros(n), multipliers: Multipliers::zeros(n, mi, me) }
    }
}

#[derive(Clone, Copy, Debug)]
enum Entry {
    /// `sign * J_g[i, j]`
    Ineq(usize, usize, f64),
    /// `sign * J_h[i, j]`
    Eq(usize, usize, f64),
    Const(f64),
}

const NONE: usize = usize::MAX;
/// Steps below this, relative to `max(1, ||x||_inf)`, let polishing resolve ambiguous rows.
const SMALL_STEP: f64 = 1e-3;
/// Scaled multiplier below which an active row of an active-set solution is weakly active.
const DEGENERATE: f64 = 1e-6;

/// The scaled QP data of a layout in the polisher's form.
fn csc<'a>(
    l: &'a Layout,
    p_nz: &'a [f64],
    a_nz: &'a [f64],
    q: &'a [f64],
    b: &'a [f64],
) -> CscQp<'a> {
    CscQp {
        num_vars: l.num_vars,
        num_rows: l.num_rows,
        num_zero_rows: l.num_zero_rows,
        p_colptr: &l.p_colptr,
        p_rowval: &l.p_rowval,
        p_nz,
        a_colptr: &l.a_colptr,
        a_rowval: &l.a_rowval,
        a_nz,
        q,
        b,
    }
}

/// The fixed structure of a QP form for one problem shape.
#[derive(Clone, Debug)]
struct Layout {
    form: QpForm,
    n: usize,
    mi: usize,
    me: usize,
    num_vars: usize,
    num_zero_rows: usize,
    num_rows: usize,
    row_eq: usize,
    row_eq_minus: usize,
    row_ineq: usize,
    fixed_row: Vec<usize>,
    upper_row: Vec<usize>,
    lower_row: Vec<usize>,
    a_colptr: Vec<usize>,
    a_rowval: Vec<usize>,
    a_entries: Vec<Entry>,
    p_colptr: Vec<usize>,
    p_rowval: Vec<usize>,
}

impl Layout {
    fn new(form: QpForm, mi: usize, me: usize, lower: &DVector<f64>, upper: &DVector<f64>) -> Self {
        let n = lower.len();
        let fixed: Vec<bool> = (0..n).map(|j| lower[j] == upper[j]).collect();
        let nf = fixed.iter().filter(|&&f| f).count();
        let has_upper: Vec<bool> = (0..n).map(|j| !fixed[j] && upper[j].is_finite()).collect();
        let has_lower: Vec<bool> = (0..n).map(|j| !fixed[j] && lower[j].is_finite()).collect();
        let nu = has_upper.iter().filter(|&&f| f).count();
        let nl = has_lower.iter().filter(|&&f| f).count();

        let (num_vars, row_eq, row_fixed, row_ineq, row_eq_minus, row_t, row_upper, num_zero_rows);
        match form {
            QpForm::Plain => {
                num_vars = n;
                row_eq = 0;
                row_fixed = me;
                num_zero_rows = me + nf;
                row_ineq = num_zero_rows;
                row_eq_minus = NONE;
                row_t = NONE;
                row_upper = row_ineq + mi;
            }
            QpForm::Elastic => {
                num_vars = n + mi + me;
                row_fixed = 0;
                num_zero_rows = nf;
                row_ineq = nf;
                row_eq = row_ineq + mi;
                row_eq_minus = row_eq + me;
                row_t = row_eq_minus + me;
                row_upper = row_t + mi;
            }
        }
        let row_lower = row_upper + nu;
        let num_rows = row_lower + nl;

        let mut fixed_row = vec![NONE; n];
        let mut upper_row = vec![NONE; n];
        let mut lower_row = vec![NONE; n];
        let (mut kf, mut ku, mut kl) = (0, 0, 0);
        for j in 0..n {
            if fixed[j] {
                fixed_row[j] = row_fixed + kf;
                kf += 1;
            }
            if has_upper[j] {
                upper_row[j] = row_upper + ku;
                ku += 1;
            }
            if has_lower[j] {
                lower_row[j] = row_lower + kl;
                kl += 1;
            }
        }

        let mut a_colptr = Vec::with_capacity(num_vars + 1);
        let mut a_rowval = Vec::new();
        let mut a_entries = Vec::new();
        let mut column: Vec<(usize, Entry)> = Vec::new();
        for col in 0..num_vars {
            column.clear();
            if col < n {
                let j = col;
                match form {
                    QpForm::Plain => {
                        column.extend((0..me).map(|i| (row_eq + i, Entry::Eq(i, j, 1.0))));
                    }
                    QpForm::Elastic => {
                        column.extend((0..me).map(|i| (row_eq + i, Entry::Eq(i, j, 1.0))));
                        column.extend((0..me).map(|i| (row_eq_minus + i, Entry::Eq(i, j, -1.0))));
                    }
                }
                column.extend((0..mi).map(|i| (row_ineq + i, Entry::Ineq(i, j, -1.0))));
                if fixed_row[j] != NONE {
                    column.push((fixed_row[j], Entry::Const(1.0)));
                }
                if upper_row[j] != NONE {
                    column.push((upper_row[j], Entry::Const(1.0)));
                }
                if lower_row[j] != NONE {
                    column.push((lower_row[j], Entry::Const(-1.0)));
                }
            } else if col < n + mi {
                let i = col - n;
                column.push((row_ineq + i, Entry::Const(-1.0)));
                column.push((row_t + i, Entry::Const(-1.0)));
            } else {
                let i = col - n - mi;
                column.push((row_eq + i, Entry::Const(-1.0)));
                column.push((row_eq_minus + i, Entry::Const(-1.0)));
            }
            column.sort_by_key(|&(row, _)| row);
            a_colptr.push(a_rowval.len());
            for &(row, entry) in &column {
                a_rowval.push(row);
                a_entries.push(entry);
            }
        }
        a_colptr.push(a_rowval.len());

        let mut p_colptr = Vec::with_capacity(num_vars + 1);
        let mut p_rowval = Vec::new();
        for col in 0..num_vars {
            p_colptr.push(p_rowval.len());
            if col < n {
                p_rowval.extend(0..=col);
            }
        }
        p_colptr.push(p_rowval.len());

        Self {
            form,
            n,
            mi,
            me,
            num_vars,
            num_zero_rows,
            num_rows,
            row_eq,
            row_eq_minus,
            row_ineq,
            fixed_row,
            upper_row,
            lower_row,
            a_colptr,
            a_rowval,
            a_entries,
            p_colptr,
            p_rowval,
        }
    }

    fn cones(&self) -> Vec<SupportedConeT<f64>> {
        let mut cones = Vec::with_capacity(2);
        if self.num_zero_rows > 0 {
            cones.push(SupportedConeT::ZeroConeT(self.num_zero_rows));
        }
        if self.num_rows > self.num_zero_rows {
            cones.push(SupportedConeT::NonnegativeConeT(self.num_rows - self.num_zero_rows));
        }
        cones
    }
}

/// Settings of the Clarabel solves.
#[derive(Clone, Copy, Debug)]
pub(crate) struct QpSettings {
    pub(crate) max_iterations: u32,
    pub(crate) tolerance: f64,
    pub(crate) active_set_tol: f64,
    /// Try the remembered active set before Clarabel.
    pub(crate) warm_start: bool,
    /// Then try the dual active-set method before Clarabel (plain QPs).
    pub(crate) dual_active_set: bool,
}

/// One QP form for one problem shape: pattern, value buffers, the persistent Clarabel solver.
pub(crate) struct QpSubproblem {
    layout: Layout,
    settings: QpSettings,
    p_nz: Vec<f64>,
    a_nz: Vec<f64>,
    q: Vec<f64>,
    b: Vec<f64>,
    row_scale: Vec<f64>,
    objective_scale: f64,
    solver: Option<DefaultSolver<f64>>,
    /// Scaled primal solution, slacks and multipliers of the last usable solve.
    v: Vec<f64>,
    s: Vec<f64>,
    z: Vec<f64>,
    /// Scratch for the residual check.
    residual: Vec<f64>,
    /// Cholesky buffer for the unconstrained case.
    cholesky: DMatrix<f64>,
    /// Active-set polishing scratch.
    polisher: Polisher,
    /// The dual active-set method (plain form only) and the working set it found.
    dual: DualActiveSet,
    working_set: Vec<usize>,
    /// Number of solves whose interior-point solution was replaced by the polished one.
    pub(crate) polished: usize,
    /// Number of solves done on the remembered active set, without Clarabel.
    pub(crate) warm_solves: usize,
    /// Number of solves done by the dual active-set method, without Clarabel.
    pub(crate) active_set_solves: usize,
    /// Number of Clarabel solves (including fallback retries).
    pub(crate) clarabel_solves: usize,
    /// Number of QP solves run (including retries).
    pub(crate) solves: usize,
}

impl QpSubproblem {
    /// Builds the pattern of `form` for `mi` inequalities, `me` equalities and these bounds
    /// (only which bounds are finite or fixed matters).
    pub(crate) fn new(
        form: QpForm,
        mi: usize,
        me: usize,
        lower: &DVector<f64>,
        upper: &DVector<f64>,
        settings: QpSettings,
    ) -> Self {
        let layout = Layout::new(form, mi, me, lower, upper);
        let (nv, m) = (layout.num_vars, layout.num_rows);
        Self {
            p_nz: vec![0.0; layout.p_rowval.len()],
            a_nz: vec![0.0; layout.a_rowval.len()],
            q: vec![0.0; nv],
            b: vec![0.0; m],
            row_scale: vec![1.0; m],
            objective_scale: 1.0,
            solver: None,
            v: vec![0.0; nv],
            s: vec![0.0; m],
            z: vec![0.0; m],
            residual: vec![0.0; nv.max(m)],
            cholesky: if m == 0 { DMatrix::zeros(nv, nv) } else { DMatrix::zeros(0, 0) },
            polisher: Polisher::new(nv, m),
            dual: DualActiveSet::new(nv, m),
            working_set: Vec::with_capacity(nv),
            polished: 0,
            warm_solves: 0,
            active_set_solves: 0,
            clarabel_solves: 0,
            solves: 0,
            layout,
            settings,
        }
    }

    /// Whether this subproblem was built for the same shape and bound pattern.
    pub(crate) fn matches(
        &self,
        mi: usize,
        me: usize,
        lower: &DVector<f64>,
        upper: &DVector<f64>,
    ) -> bool {
        let l = &self.layout;
        l.mi == mi
            && l.me == me
            && l.n == lower.len()
            && (0..l.n).all(|j| {
                let fixed = lower[j] == upper[j];
                (l.fixed_row[j] != NONE) == fixed
                    && (l.upper_row[j] != NONE) == (!fixed && upper[j].is_finite())
                    && (l.lower_row[j] != NONE) == (!fixed && lower[j].is_finite())
            })
    }

    /// Replaces the Clarabel settings (takes effect at the next solve).
    pub(crate) fn set_settings(&mut self, settings: QpSettings) {
        if settings.max_iterations != self.settings.max_iterations
            || settings.tolerance != self.settings.tolerance
        {
            self.solver = None;
        }
        self.settings = settings;
    }

    fn fill(&mut self, input: &QpInput<'_>) {
        let l = &self.layout;
        let (n, mi, me) = (l.n, l.mi, l.me);
        // b, unscaled.
        self.b.fill(0.0);
        match l.form {
            QpForm::Plain => {
                for i in 0..me {
                    self.b[l.row_eq + i] = -input.equalities[i];
                }
            }
            QpForm::Elastic => {
                for i in 0..me {
                    self.b[l.row_eq + i] = -input.equalities[i];
                    self.b[l.row_eq_minus + i] = input.equalities[i];
                }
            }
        }
        for i in 0..mi {
            self.b[l.row_ineq + i] = input.inequalities[i];
        }
        for j in 0..n {
            if l.upper_row[j] != NONE {
                self.b[l.upper_row[j]] = (input.upper[j] - input.x[j]).max(0.0);
            }
            if l.lower_row[j] != NONE {
                self.b[l.lower_row[j]] = (input.x[j] - input.lower[j]).max(0.0);
            }
        }
        // A, unscaled, and its row norms.
        self.row_scale.fill(0.0);
        for (k, entry) in l.a_entries.iter().enumerate() {
            let value = match *entry {
                Entry::Ineq(i, j, sign) => sign * input.inequality_jacobian[(i, j)],
                Entry::Eq(i, j, sign) => sign * input.equality_jacobian[(i, j)],
                Entry::Const(c) => c,
            };
            self.a_nz[k] = value;
            let row = l.a_rowval[k];
            self.row_scale[row] = self.row_scale[row].max(value.abs());
        }
        for r in self.row_scale.iter_mut() {
            *r = if *r > 0.0 && r.is_finite() { (1.0 / *r).clamp(1e-8, 1e8) } else { 1.0 };
        }
        for (k, value) in self.a_nz.iter_mut().enumerate() {
            *value *= self.row_scale[l.a_rowval[k]];
        }
        for (bi, r) in self.b.iter_mut().zip(&self.row_scale) {
            *bi *= r;
        }
        // q and P, then the objective scale.
        let mut big = 1.0_f64;
        for j in 0..n {
            self.q[j] = input.objective_weight * input.gradient[j];
            big = big.max(self.q[j].abs());
        }
        for k in n..l.num_vars {
            self.q[k] = input.elastic_penalty;
            big = big.max(input.elastic_penalty.abs());
        }
        let mut k = 0;
        for col in 0..n {
            for row in 0..=col {
                let v = input.hessian[(row, col)];
                self.p_nz[k] = v;
                big = big.max(v.abs());
                k += 1;
            }
        }
        self.objective_scale = 1.0 / big;
        for v in self.q.iter_mut().chain(self.p_nz.iter_mut()) {
            *v *= self.objective_scale;
        }
    }

    fn clarabel_settings(&self, fallback: bool) -> DefaultSettings<f64> {
        let s = &self.settings;
        let mut builder = DefaultSettingsBuilder::default();
        builder
            .verbose(false)
            .presolve_enable(false)
            .input_sparse_dropzeros(false)
            .equilibrate_enable(fallback)
            .max_iter(if fallback { 2 * s.max_iterations } else { s.max_iterations })
            .tol_gap_abs(if fallback { 1e3 * s.tolerance } else { s.tolerance })
            .tol_gap_rel(if fallback { 1e3 * s.tolerance } else { s.tolerance })
            .tol_feas(if fallback { 1e3 * s.tolerance } else { s.tolerance })
            .direct_solve_method("qdldl".to_string());
        builder.build().expect("constant Clarabel settings are valid")
    }

    fn new_solver(&self, fallback: bool) -> Option<DefaultSolver<f64>> {
        let l = &self.layout;
        let p = CscMatrix::new(
            l.num_vars,
            l.num_vars,
            l.p_colptr.clone(),
            l.p_rowval.clone(),
            self.p_nz.clone(),
        );
        let a = CscMatrix::new(
            l.num_rows,
            l.num_vars,
            l.a_colptr.clone(),
            l.a_rowval.clone(),
            self.a_nz.clone(),
        );
        DefaultSolver::new(&p, &self.q, &a, &self.b, &l.cones(), self.clarabel_settings(fallback))
            .ok()
    }

    fn run_primary(&mut self) -> SolverStatus {
        let updated = match self.solver.as_mut() {
            Some(solver) => solver
                .update_P(&self.p_nz)
                .and_then(|_| solver.update_q(&self.q))
                .and_then(|_| solver.update_A(&self.a_nz))
                .and_then(|_| solver.update_b(&self.b))
                .is_ok(),
            None => false,
        };
        if !updated {
            self.solver = self.new_solver(false);
        }
        let Some(mut solver) = self.solver.take() else {
            return SolverStatus::NumericalError;
        };
        let status = self.solve_with(&mut solver);
        self.solver = Some(solver);
        status
    }

    fn run_fallback(&mut self) -> SolverStatus {
        let Some(mut solver) = self.new_solver(true) else {
            return SolverStatus::NumericalError;
        };
        self.solve_with(&mut solver)
    }

    /// Runs `solver` and copies its primal `x`, slack `s` and dual `z` into this workspace.
    fn solve_with(&mut self, solver: &mut DefaultSolver<f64>) -> SolverStatus {
        solver.solve();
        self.solves += 1;
        self.clarabel_solves += 1;
        let sol = &solver.solution;
        self.v.copy_from_slice(&sol.x);
        self.s.copy_from_slice(&sol.s);
        self.z.copy_from_slice(&sol.z);
        sol.status
    }

    /// Primal and dual residuals of the scaled QP at `(v, z)`, relative to the data.
    fn residuals_are_small(&mut self) -> bool {
        let l = &self.layout;
        if !self.v.iter().chain(self.z.iter()).all(|x| x.is_finite()) {
            return false;
        }
        // Primal: A v - b, compared with the cone.
        let r = &mut self.residual[..l.num_rows];
        r.iter_mut().zip(&self.b).for_each(|(ri, bi)| *ri = -bi);
        for col in 0..l.num_vars {
            for k in l.a_colptr[col]..l.a_colptr[col + 1] {
                r[l.a_rowval[k]] += self.a_nz[k] * self.v[col];
            }
        }
        let b_norm = self.b.iter().fold(1.0_f64, |m, v| m.max(v.abs()));
        let primal = r
            .iter()
            .enumerate()
            .map(|(i, &ri)| if i < l.num_zero_rows { ri.abs() } else { ri.max(0.0) })
            .fold(0.0_f64, f64::max);
        if primal > 1e-6 * b_norm {
            return false;
        }
        // Complementarity and dual sign: sum_i |(b - A v)_i z_i| over the nonnegative rows,
        // relative to the size of the objective's terms, and z >= 0 there. Without it a feasible
        // v and any z balancing P v + q would pass.
        let mut gap = 0.0;
        for (ri, &z) in r.iter().zip(&self.z).skip(l.num_zero_rows) {
            let slack = -ri;
            if z < -1e-9 {
                return false;
            }
            gap += (slack.max(0.0) * z.max(0.0)).abs();
        }
        let mut objective_scale = 1.0_f64;
        for col in 0..l.num_vars {
            objective_scale = objective_scale.max((self.q[col] * self.v[col]).abs());
            for k in l.p_colptr[col]..l.p_colptr[col + 1] {
                objective_scale =
                    objective_scale.max((self.p_nz[k] * self.v[col] * self.v[l.p_rowval[k]]).abs());
            }
        }
        if gap > 1e-8 * objective_scale {
            return false;
        }
        // Dual: P v + q + A^T z (P symmetric, upper triangle stored).
        let r = &mut self.residual[..l.num_vars];
        r.copy_from_slice(&self.q);
        for col in 0..l.num_vars {
            for k in l.p_colptr[col]..l.p_colptr[col + 1] {
                let row = l.p_rowval[k];
                r[row] += self.p_nz[k] * self.v[col];
                if row != col {
                    r[col] += self.p_nz[k] * self.v[row];
                }
            }
            for k in l.a_colptr[col]..l.a_colptr[col + 1] {
                r[col] += self.a_nz[k] * self.z[l.a_rowval[k]];
            }
        }
        let q_norm = self.q.iter().fold(1.0_f64, |m, v| m.max(v.abs()));
        r.iter().fold(0.0_f64, |m, v| m.max(v.abs())) <= 1e-6 * q_norm
    }

    fn classify(&mut self, status: SolverStatus) -> QpOutcome {
        match status {
            SolverStatus::Solved => QpOutcome::Solved,
            SolverStatus::PrimalInfeasible | SolverStatus::AlmostPrimalInfeasible => {
                QpOutcome::Infeasible
            }
            _ if self.residuals_are_small() => QpOutcome::Inexact,
            _ => QpOutcome::Failed,
        }
    }

    /// Solves the QP for `input`; on a usable outcome writes the step and multipliers to `step`.
    pub(crate) fn solve(&mut self, input: &QpInput<'_>, step: &mut QpStep) -> QpOutcome {
        self.fill(input);
        if self.layout.num_rows == 0 {
            return self.solve_unconstrained(input, step);
        }
        if self.settings.warm_start && self.solve_warm() {
            self.warm_solves += 1;
            self.solves += 1;
            self.extract(input, step);
            return QpOutcome::Solved;
        }
        if self.settings.warm_start
            && self.settings.dual_active_set
            && self.layout.form == QpForm::Plain
            && self.solve_dual_active_set(input)
        {
            self.active_set_solves += 1;
            self.solves += 1;
            self.extract(input, step);
            return QpOutcome::Solved;
        }
        let status = self.run_primary();
        let mut outcome = self.classify(status);
        let infeasible_elastic =
            outcome == QpOutcome::Infeasible && self.layout.form == QpForm::Elastic;
        if outcome == QpOutcome::Failed || infeasible_elastic {
            let status = self.run_fallback();
            outcome = self.classify(status);
            if outcome == QpOutcome::Infeasible && self.layout.form == QpForm::Elastic {
                // The elastic QP is feasible by construction: this is a numerical failure.
                outcome = QpOutcome::Failed;
            }
        }
        if outcome.is_usable() {
            let n = self.layout.n;
            let step_norm = self.v[..n].iter().fold(0.0_f64, |m, v| m.max(v.abs()));
            let x_norm = input.x.amax().max(1.0);
            self.polish(step_norm <= SMALL_STEP * x_norm);
            self.extract(input, step);
        }
        outcome
    }

    /// Forgets the remembered active set (at the start of a solve, for reproducibility).
    pub(crate) fn forget_active_set(&mut self) {
        self.polisher.forget();
    }

    fn solve_warm(&mut self) -> bool {
        let qp = csc(&self.layout, &self.p_nz, &self.a_nz, &self.q, &self.b);
        self.polisher.solve_warm(&qp, &mut self.v, &mut self.s, &mut self.z)
    }

    /// The plain QP by the dual active-set method (`dual_active_set.rs`), verified by the
    /// polisher. Far from an SQP solution (a step above `SMALL_STEP`) a degenerate solution with
    /// a weakly active row (active, multiplier below `DEGENERATE`) is left to Clarabel, whose
    /// interior-point step keeps a little off such a row (see `polish.rs`: HS33 needs it). Rows
    /// that are inactive at zero slack do not need this (HS116 has them at most iterations).
    fn solve_dual_active_set(&mut self, input: &QpInput<'_>) -> bool {
        let qp = csc(&self.layout, &self.p_nz, &self.a_nz, &self.q, &self.b);
        if !self.dual.solve(&qp, &mut self.working_set)
            || !self.polisher.solve_on_rows(
                &qp,
                &self.working_set,
                &mut self.v,
                &mut self.s,
                &mut self.z,
            )
        {
            return false;
        }
        let l = &self.layout;
        let step_norm = self.v[..l.n].iter().fold(0.0_f64, |m, v| m.max(v.abs()));
        if step_norm > SMALL_STEP * input.x.amax().max(1.0) {
            let degenerate = (l.num_zero_rows..l.num_rows)
                .any(|row| self.s[row] == 0.0 && self.z[row] <= DEGENERATE);
            if degenerate {
                self.polisher.forget();
                return false;
            }
        }
        true
    }

    fn polish(&mut self, resolve_ambiguous: bool) {
        let qp = csc(&self.layout, &self.p_nz, &self.a_nz, &self.q, &self.b);
        if self.polisher.polish(&qp, resolve_ambiguous, &mut self.v, &mut self.s, &mut self.z) {
            self.polished += 1;
        }
    }

    /// No rows at all (no constraints, no bounds): `d = -B^{-1} w grad f` by an in-place
    /// Cholesky factorisation.
    fn solve_unconstrained(&mut self, input: &QpInput<'_>, step: &mut QpStep) -> QpOutcome {
        let n = self.layout.n;
        let chol = &mut self.cholesky;
        chol.copy_from(input.hessian);
        for j in 0..n {
            let mut diag = chol[(j, j)];
            for k in 0..j {
                diag -= chol[(j, k)] * chol[(j, k)];
            }
            if !(diag > 0.0 && diag.is_finite()) {
                return QpOutcome::Failed;
            }
            let diag = diag.sqrt();
            chol[(j, j)] = diag;
            for i in j + 1..n {
                let mut v = chol[(i, j)];
                for k in 0..j {
                    v -= chol[(i, k)] * chol[(j, k)];
                }
                chol[(i, j)] = v / diag;
            }
        }
        // Solve L L^T d = -w grad f.
        for i in 0..n {
            let mut v = -input.objective_weight * input.gradient[i];
            for k in 0..i {
                v -= chol[(i, k)] * step.d[k];
            }
            step.d[i] = v / chol[(i, i)];
        }
        for i in (0..n).rev() {
            let mut v = step.d[i];
            for k in i + 1..n {
                v -= chol[(k, i)] * step.d[k];
            }
            step.d[i] = v / chol[(i, i)];
        }
        step.multipliers.lower_bounds.fill(0.0);
        step.multipliers.upper_bounds.fill(0.0);
        self.solves += 1;
        QpOutcome::Solved
    }

    fn extract(&self, input: &QpInput<'_>, step: &mut QpStep) {
        let l = &self.layout;
        let n = l.n;
        let tol = self.settings.active_set_tol;
        // Unscaled multiplier of row `i`, zero when the row is inactive.
        let multiplier = |row: usize| -> f64 {
            let (s, z) = (self.s[row], self.z[row]);
            if row >= l.num_zero_rows && (s > z || z < 0.0) {
                0.0
            } else {
                self.row_scale[row] * z / self.objective_scale
            }
        };
        let m = &mut step.multipliers;
        for i in 0..l.mi {
            m.inequalities[i] = multiplier(l.row_ineq + i);
        }
        for i in 0..l.me {
            m.equalities[i] = match l.form {
                QpForm::Plain => -multiplier(l.row_eq + i),
                QpForm::Elastic => multiplier(l.row_eq_minus + i) - multiplier(l.row_eq + i),
            };
        }
        for j in 0..n {
            let (lo, hi) = (input.lower[j] - input.x[j], input.upper[j] - input.x[j]);
            let mut d = self.v[j].clamp(lo.min(0.0), hi.max(0.0));
            m.lower_bounds[j] = 0.0;
            m.upper_bounds[j] = 0.0;
            if l.fixed_row[j] != NONE {
                let zf = multiplier(l.fixed_row[j]);
                if zf >= 0.0 {
                    m.upper_bounds[j] = zf;
                } else {
                    m.lower_bounds[j] = -zf;
                }
                d = 0.0;
            }
            if l.upper_row[j] != NONE {
                let zu = multiplier(l.upper_row[j]);
                m.upper_bounds[j] = zu;
                if zu > 0.0 && (hi - d) <= tol * input.upper[j].abs().max(1.0) {
                    d = hi;
                }
            }
            if l.lower_row[j] != NONE {
                let zl = multiplier(l.lower_row[j]);
                m.lower_bounds[j] = zl;
                if zl > 0.0 && (d - lo) <= tol * input.lower[j].abs().max(1.0) {
                    d = lo;
                }
            }
            step.d[j] = d;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    struct Data {
        hessian: DMatrix<f64>,
        gradient: DVector<f64>,
        g: DVector<f64>,
        jg: DMatrix<f64>,
        h: DVector<f64>,
        jh: DMatrix<f64>,
        x: DVector<f64>,
        lower: DVector<f64>,
        upper: DVector<f64>,
    }

    impl Data {
        fn input(&self, rho: f64, w: f64) -> QpInput<'_> {
            QpInput {
                hessian: &self.hessian,
                gradient: &self.gradient,
                objective_weight: w,
                inequalities: &self.g,
                inequality_jacobian: &self.jg,
                equalities: &self.h,
                equality_jacobian: &self.jh,
                x: &self.x,
                lower: &self.lower,
                upper: &self.upper,
                elastic_penalty: rho,
            }
        }
    }

    const SETTINGS: QpSettings = QpSettings {
        max_iterations: 100,
        tolerance: 1e-10,
        active_set_tol: 1e-7,
        warm_start: false,
        dual_active_set: false,
    };

    /// min (d0 - 1)^2 + (d1 - 2)^2 (as 1/2 d^T 2I d - 2 d0 - 4 d1) s.t. g = 1 - d0 - d1 >= 0,
    /// h = d0 - 0.25 = 0, d1 <= 10: solution d = (0.25, 0.75), lambda = 2.5, and the
    /// stationarity 2 d - (2, 4) + lambda (1, 1) - mu (1, 0) = 0 gives mu = 1.
    fn small() -> Data {
        Data {
            hessian: DMatrix::identity(2, 2) * 2.0,
            gradient: DVector::from_vec(vec![-2.0, -4.0]),
            g: DVector::from_vec(vec![1.0]),
            jg: DMatrix::from_row_slice(1, 2, &[-1.0, -1.0]),
            h: DVector::from_vec(vec![-0.25]),
            jh: DMatrix::from_row_slice(1, 2, &[1.0, 0.0]),
            x: DVector::zeros(2),
            lower: DVector::from_element(2, f64::NEG_INFINITY),
            upper: DVector::from_vec(vec![f64::INFINITY, 10.0]),
        }
    }

    #[test]
    fn plain_qp_solution_and_multipliers() {
        let data = small();
        let mut qp = QpSubproblem::new(QpForm::Plain, 1, 1, &data.lower, &data.upper, SETTINGS);
        let mut step = QpStep::zeros(2, 1, 1);
        assert!(qp.solve(&data.input(0.0, 1.0), &mut step).is_usable());
        assert!((step.d[0] - 0.25).abs() < 1e-8 && (step.d[1] - 0.75).abs() < 1e-8, "{}", step.d);
        assert!((step.multipliers.inequalities[0] - 2.5).abs() < 1e-6);
        assert!((step.multipliers.equalities[0] - 1.0).abs() < 1e-6);
        assert_eq!(step.multipliers.upper_bounds[1], 0.0);
        // Reuse with new data (in place): move the equality to d0 = 0.5.
        let mut data2 = small();
        data2.h[0] = -0.5;
        assert!(qp.solve(&data2.input(0.0, 1.0), &mut step).is_usable());
        assert!((step.d[0] - 0.5).abs() < 1e-8 && (step.d[1] - 0.5).abs() < 1e-8);
        assert_eq!(qp.solves, 2);
        assert!(qp.matches(1, 1, &data.lower, &data.upper));
    }

    /// Inconsistent linearisation: g1 = d0 - 1 >= 0 and g2 = -d0 >= 0 cannot both hold.
    /// The plain QP is infeasible; the elastic QP is not, and with w = 0 it splits the unit
    /// violation (any d0 in [0, 1] has m(d) = 1).
    #[test]
    fn elastic_qp_on_an_inconsistent_linearisation() {
        let mut data = small();
        data.g = DVector::from_vec(vec![-1.0, 0.0]);
        data.jg = DMatrix::from_row_slice(2, 2, &[1.0, 0.0, -1.0, 0.0]);
        data.h = DVector::zeros(0);
        data.jh = DMatrix::zeros(0, 2);
        let mut plain = QpSubproblem::new(QpForm::Plain, 2, 0, &data.lower, &data.upper, SETTINGS);
        let mut step = QpStep::zeros(2, 2, 0);
        assert_eq!(plain.solve(&data.input(0.0, 1.0), &mut step), QpOutcome::Infeasible);

        let mut elastic =
            QpSubproblem::new(QpForm::Elastic, 2, 0, &data.lower, &data.upper, SETTINGS);
        assert!(elastic.solve(&data.input(100.0, 1.0), &mut step).is_usable());
        let d0 = step.d[0];
        let m = (1.0 - d0).max(0.0) + d0.max(0.0);
        assert!((m - 1.0).abs() < 1e-6, "linearised violation {m}");
        // Multipliers are bounded by the penalty: both rows active at rho = 100.
        for &lambda in step.multipliers.inequalities.iter() {
            assert!((0.0..=100.0 + 1e-6).contains(&lambda));
        }
        // d1 minimises (d1 - 2)^2 freely.
        assert!((step.d[1] - 2.0).abs() < 1e-6);
    }

    #[test]
    fn active_bounds_are_snapped_and_inactive_multipliers_zeroed() {
        let mut data = small();
        data.upper = DVector::from_vec(vec![f64::INFINITY, 0.5]);
        data.lower = DVector::from_vec(vec![-3.0, f64::NEG_INFINITY]);
        let mut qp = QpSubproblem::new(QpForm::Plain, 1, 1, &data.lower, &data.upper, SETTINGS);
        let mut step = QpStep::zeros(2, 1, 1);
        assert!(qp.solve(&data.input(0.0, 1.0), &mut step).is_usable());
        // d1 = 0.5 exactly on its bound; d0 = 0.25; g inactive (0.25 + 0.5 < 1).
        assert_eq!(step.d[1], 0.5);
        assert_eq!(step.multipliers.inequalities[0], 0.0);
        assert!((step.multipliers.upper_bounds[1] - 3.0).abs() < 1e-6);
        assert_eq!(step.multipliers.lower_bounds[0], 0.0);
    }
}

#[cfg(test)]
mod fallback_tests {
    use super::*;

    /// With too few interior-point iterations the primary solve ends `MaxIterations`; the
    /// residual check or the fallback solve (equilibration on, twice the iterations) must still
    /// produce the solution, and never a silently wrong one.
    #[test]
    fn iteration_limit_goes_to_the_residual_check_or_the_fallback() {
        let hessian = DMatrix::identity(2, 2) * 2.0;
        let gradient = DVector::from_vec(vec![-2.0, -4.0]);
        let g = DVector::from_vec(vec![1.0]);
        let jg = DMatrix::from_row_slice(1, 2, &[-1.0, -1.0]);
        let h = DVector::from_vec(vec![-0.25]);
        let jh = DMatrix::from_row_slice(1, 2, &[1.0, 0.0]);
        let x = DVector::zeros(2);
        let lower = DVector::from_element(2, f64::NEG_INFINITY);
        let upper = DVector::from_vec(vec![f64::INFINITY, 10.0]);
        let input = QpInput {
            hessian: &hessian,
            gradient: &gradient,
            objective_weight: 1.0,
            inequalities: &g,
            inequality_jacobian: &jg,
            equalities: &h,
            equality_jacobian: &jh,
            x: &x,
            lower: &lower,
            upper: &upper,
            elastic_penalty: 0.0,
        };
        for max_iterations in [2, 4, 6] {
            let settings = QpSettings {
                max_iterations,
                tolerance: 1e-10,
                active_set_tol: 1e-7,
                warm_start: false,
                dual_active_set: false,
            };
            let mut qp = QpSubproblem::new(QpForm::Plain, 1, 1, &lower, &upper, settings);
            let mut step = QpStep::zeros(2, 1, 1);
            let outcome = qp.solve(&input, &mut step);
            if outcome.is_usable() {
                assert!((step.d[0] - 0.25).abs() < 1e-6 && (step.d[1] - 0.75).abs() < 1e-6);
            } else {
                assert_eq!(outcome, QpOutcome::Failed);
                assert_eq!(qp.clarabel_solves, 2, "a failure is reported only after the fallback");
            }
            println!(
                "max_iterations {max_iterations}: {outcome:?}, {} Clarabel solves",
                qp.clarabel_solves
            );
        }
    }
}
