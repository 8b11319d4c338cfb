//! The scaled problem of [`crate::sqp::Scaling`]: `x = D x~`, `f~ = s_f f`, `c~_i = s_i c_i`.
//!
//! In the scaled variables the derivatives are `grad f~ = s_f D grad f`, `J~ = S J D` and the
//! Hessian of the Lagrangian `H~ = D (sigma s_f grad^2 f - sum_i s_i lambda~_i grad^2 c_i) D`;
//! the bounds are `l / d`, `u / d`. A solution maps back by [`ScaleFactors::unscale`].

use std::cell::RefCell;

use nalgebra::{DMatrix, DVector};

use super::kkt::{kkt_residuals, max_violation};
use super::problem::{
    Bounds, ConstraintJacobian, Constraints, Evaluation, EvaluationRequest, Gradient,
    NonlinearProgram, Objective, ProblemSize,
};
use super::settings::Scaling;
use super::solution::SqpSolution;

/// The factors `s_f`, `d` (variables) and `s` (inequalities, then equalities).
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct ScaleFactors {
    pub(crate) objective: f64,
    pub(crate) variables: DVector<f64>,
    pub(crate) constraints: DVector<f64>,
}

/// Largest factor, relative, of IPOPT's gradient-based rule: `min(1, g_max / ||grad||_inf)`,
/// but never below this (IPOPT's `nlp_scaling_min_value`).
const MIN_FACTOR: f64 = 1e-8;

/// The automatic scale of a variable from its start value: `|x0|`, floored at `1e-3`; 1 for a
/// start at 0 (or non-finite), which says nothing about the variable's scale.
fn typical_magnitude(x0: f64) -> f64 {
    if x0 == 0.0 || !x0.is_finite() { 1.0 } else { x0.abs().max(1e-3) }
}

impl ScaleFactors {
    /// The factors of `scaling` for a problem with `n` variables and `m` constraints;
    /// `at_start` is the evaluation at the projected start `x0` (values and derivatives) for the
    /// gradient-based and automatic rules. `None` when every factor is 1 (the problem is solved
    /// as given). `Err` names a user vector of the wrong length.
    pub(crate) fn new(
        scaling: &Scaling,
        n: usize,
        m: usize,
        x0: &DVector<f64>,
        at_start: Option<&Evaluation>,
    ) -> Result<Option<Self>, (&'static str, usize, usize)> {
        let factors = match scaling {
            Scaling::None => return Ok(None),
            Scaling::User { objective, variables, constraints } => {
                if variables.len() != n {
                    return Err(("scaling.variables", n, variables.len()));
                }
                if constraints.len() != m {
                    return Err(("scaling.constraints", m, constraints.len()));
                }
                Self {
                    objective: *objective,
                    variables: DVector::from_column_slice(variables),
                    constraints: DVector::from_column_slice(constraints),
                }
            }
            Scaling::GradientBased { max_gradient } | Scaling::Automatic { max_gradient } => {
                let Some(e) = at_start else { return Ok(None) };
                let d = if matches!(scaling, Scaling::Automatic { .. }) {
                    x0.map(typical_magnitude)
                } else {
                    DVector::from_element(n, 1.0)
                };
                let rule = |norm: f64| {
                    if norm > *max_gradient { (max_gradient / norm).max(MIN_FACTOR) } else { 1.0 }
                };
                // the derivatives in the scaled variables: D grad f, J D
                let scaled_norm = |row: &mut dyn Iterator<Item = f64>| {
                    row.zip(d.iter()).map(|(g, dj)| (g * dj).abs()).fold(0.0, f64::max)
                };
                let objective = rule(scaled_norm(&mut e.gradient.iter().copied()));
                let rows = e.inequality_jacobian.row_iter().chain(e.equality_jacobian.row_iter());
                let constraints = DVector::from_iterator(
                    e.inequalities.len() + e.equalities.len(),
                    rows.map(|r| rule(scaled_norm(&mut r.iter().copied()))),
                );
                Self { objective, variables: d, constraints }
            }
        };
        let trivial = factors.objective == 1.0
            && factors.variables.iter().all(|&v| v == 1.0)
            && factors.constraints.iter().all(|&v| v == 1.0);
        Ok((!trivial).then_some(factors))
    }

    /// `x~ = x / d`.
    pub(crate) fn scale_x(&self, x: &DVector<f64>) -> DVector<f64> {
        x.component_div(&self.variables)
    }

    /// Maps a solution of the scaled problem back; `scaled` is the final evaluation of the
    /// scaled problem (unscaled here to recompute the violation and the KKT residuals).
    pub(crate) fn unscale(
        &self,
        solution: &mut SqpSolution,
        scaled: &Evaluation,
        lower: &DVector<f64>,
        upper: &DVector<f64>,
    ) {
        let mi = scaled.inequalities.len();
        let (sf, d) = (self.objective, &self.variables);
        solution.x.component_mul_assign(d);
        for j in 0..d.len() {
            solution.x[j] = solution.x[j].clamp(lower[j], upper[j]);
        }
        solution.objective /= sf;
        let m = &mut solution.multipliers;
        for i in 0..mi {
            m.inequalities[i] *= self.constraints[i] / sf;
        }
        for i in 0..m.equalities.len() {
            m.equalities[i] *= self.constraints[mi + i] / sf;
        }
        for j in 0..d.len() {
            m.lower_bounds[j] /= sf * d[j];
            m.upper_bounds[j] /= sf * d[j];
        }
        let mut eval = scaled.clone();
        self.unscale_evaluation(&mut eval);
        solution.constraint_violation = max_violation(&eval);
        let mut work = DVector::zeros(d.len());
        solution.kkt = kkt_residuals(&eval, &solution.x, lower, upper, m, &mut work);
    }

    /// Undoes [`Scaled::evaluate`]'s scaling of `eval` (values and derivatives).
    fn unscale_evaluation(&self, eval: &mut Evaluation) {
        let mi = eval.inequalities.len();
        let (sf, d, s) = (self.objective, &self.variables, &self.constraints);
        eval.objective /= sf;
        for j in 0..d.len() {
            eval.gradient[j] /= sf * d[j];
        }
        for i in 0..mi {
            eval.inequalities[i] /= s[i];
            for j in 0..d.len() {
                eval.inequality_jacobian[(i, j)] /= s[i] * d[j];
            }
        }
        for i in 0..eval.equalities.len() {
            eval.equalities[i] /= s[mi + i];
            for j in 0..d.len() {
                eval.equality_jacobian[(i, j)] /= s[mi + i] * d[j];
            }
        }
    }
}

/// A problem seen through [`ScaleFactors`].
pub(crate) struct Scaled<'a, P> {
    pub(crate) inner: &'a P,
    pub(crate) factors: &'a ScaleFactors,
    /// `x = D x~`, the point handed to the inner problem.
    x: RefCell<DVector<f64>>,
}

impl<'a, P: NonlinearProgram> Scaled<'a, P> {
    pub(crate) fn new(inner: &'a P, factors: &'a ScaleFactors) -> Self {
        let n = factors.variables.len();
        Self { inner, factors, x: RefCell::new(DVector::zeros(n)) }
    }

    /// `D x~` into the buffer, clipped into the inner bounds' representable range.
    fn unscaled_x(&self, xs: &DVector<f64>) -> std::cell::Ref<'_, DVector<f64>> {
        {
            let mut x = self.x.borrow_mut();
            x.copy_from(xs);
            x.component_mul_assign(&self.factors.variables);
        }
        self.x.borrow()
    }
}

impl<P: NonlinearProgram> ProblemSize for Scaled<'_, P> {
    type Error = P::Error;
    fn num_variables(&self) -> usize {
        self.inner.num_variables()
    }
    fn num_inequalities(&self) -> usize {
        self.inner.num_inequalities()
    }
    fn num_equalities(&self) -> usize {
        self.inner.num_equalities()
    }
}

impl<P: NonlinearProgram> Objective for Scaled<'_, P> {
    fn objective(&self, x: &DVector<f64>) -> Result<f64, P::Error> {
        Ok(self.factors.objective * self.inner.objective(&self.unscaled_x(x))?)
    }
}

impl<P: NonlinearProgram> Gradient for Scaled<'_, P> {
    fn gradient(&self, x: &DVector<f64>, g: &mut DVector<f64>) -> Result<(), P::Error> {
        self.inner.gradient(&self.unscaled_x(x), g)?;
        for j in 0..g.len() {
            g[j] *= self.factors.objective * self.factors.variables[j];
        }
        Ok(())
    }
}

impl<P: NonlinearProgram> Constraints for Scaled<'_, P> {
    fn inequalities(&self, x: &DVector<f64>, c: &mut DVector<f64>) -> Result<(), P::Error> {
        self.inner.inequalities(&self.unscaled_x(x), c)?;
        for i in 0..c.len() {
            c[i] *= self.factors.constraints[i];
        }
        Ok(())
    }
    fn equalities(&self, x: &DVector<f64>, c: &mut DVector<f64>) -> Result<(), P::Error> {
        self.inner.equalities(&self.unscaled_x(x), c)?;
        let mi = self.inner.num_inequalities();
        for i in 0..c.len() {
            c[i] *= self.factors.constraints[mi + i];
        }
        Ok(())
    }
}

impl<P: NonlinearProgram> ConstraintJacobian for Scaled<'_, P> {
    fn inequality_jacobian(&self, x: &DVector<f64>, j: &mut DMatrix<f64>) -> Result<(), P::Error> {
        self.inner.inequality_jacobian(&self.unscaled_x(x), j)?;
        scale_rows_cols(
            j,
            &self.factors.constraints.as_slice()[..j.nrows()],
            &self.factors.variables,
        );
        Ok(())
    }
    fn equality_jacobian(&self, x: &DVector<f64>, j: &mut DMatrix<f64>) -> Result<(), P::Error> {
        self.inner.equality_jacobian(&self.unscaled_x(x), j)?;
        let mi = self.inner.num_inequalities();
        scale_rows_cols(j, &self.factors.constraints.as_slice()[mi..], &self.factors.variables);
        Ok(())
    }
}

fn scale_rows_cols(j: &mut DMatrix<f64>, rows: &[f64], cols: &DVector<f64>) {
    for r in 0..j.nrows() {
        for c in 0..j.ncols() {
            j[(r, c)] *= rows[r] * cols[c];
        }
    }
}

impl<P: NonlinearProgram> Bounds for Scaled<'_, P> {
    fn bounds(&self, lower: &mut DVector<f64>, upper: &mut DVector<f64>) {
        self.inner.bounds(lower, upper);
        for j in 0..lower.len() {
            lower[j] /= self.factors.variables[j];
            upper[j] /= self.factors.variables[j];
        }
    }
}

impl<P: NonlinearProgram> NonlinearProgram for Scaled<'_, P> {
    fn evaluate(
        &self,
        x: &DVector<f64>,
        request: EvaluationRequest,
        out: &mut Evaluation,
    ) -> Result<(), P::Error> {
        self.inner.evaluate(&self.unscaled_x(x), request, out)?;
        let (sf, d, s) =
            (self.factors.objective, &self.factors.variables, &self.factors.constraints);
        let mi = out.inequalities.len();
        if request.values() {
            out.objective *= sf;
            for i in 0..mi {
                out.inequalities[i] *= s[i];
            }
            for i in 0..out.equalities.len() {
                out.equalities[i] *= s[mi + i];
            }
        }
        if request.derivatives() {
            for j in 0..d.len() {
                out.gradient[j] *= sf * d[j];
            }
            scale_rows_cols(&mut out.inequality_jacobian, &s.as_slice()[..mi], d);
            scale_rows_cols(&mut out.equality_jacobian, &s.as_slice()[mi..], d);
        }
        Ok(())
    }

    fn lagrangian_hessian(
        &self,
        x: &DVector<f64>,
        sigma: f64,
        lambda: &DVector<f64>,
        mu: &DVector<f64>,
        hessian: &mut DMatrix<f64>,
    ) -> Result<bool, P::Error> {
        let (sf, d, s) =
            (self.factors.objective, &self.factors.variables, &self.factors.constraints);
        let mi = lambda.len();
        let lambda = DVector::from_fn(mi, |i, _| lambda[i] * s[i]);
        let mu = DVector::from_fn(mu.len(), |i, _| mu[i] * s[mi + i]);
        let x = self.unscaled_x(x).clone();
        if !self.inner.lagrangian_hessian(&x, sigma * sf, &lambda, &mu, hessian)? {
            return Ok(false);
        }
        let n = d.len();
        for r in 0..n {
            for c in 0..n {
                hessian[(r, c)] *= d[r] * d[c];
            }
        }
        Ok(true)
    }
}
