//! Per-axle damping of the half car (issue 13, full band): the four coefficients
//! `(c1_front, c2_front, c1_rear, c2_rear)` that minimise the seat's vertical acceleration
//! variance on one road and speed, under the paper's constraints at each axle,
//! `3 RMS(travel_i) <= rattle_space` (25) and `3 RMS(dynamic load_i) <= 1` (26), solved by the SQP
//! with the half car's exact gradients (`docs/model.md` §14.3).
//!
//! Variables are scaled to `kNs/m`; `c1` of each axle is bounded below by `c1_min` (a damper
//! that is all skyhook and no relative damping leaves the wheel undamped).

use nalgebra::{DMatrix, DVector};
use semiactive_optimizer::sqp::{
    Bounds, ConstraintJacobian, Constraints, Evaluation, EvaluationRequest, Gradient,
    NonlinearProgram, Objective, ProblemSize, SqpSettings, SqpStatus, minimize,
};
use semiactive_quartercar::half_car::{
    HalfCar, HalfCarOutput, half_car_variance_gradients, half_car_variances,
};
use semiactive_quartercar::{Damping, ModelError, Road};

/// The per-axle problem's settings.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct HalfCarDesignSettings {
    /// Upper bound of every coefficient `Ns/m` (default 7538: the default MR damper's hardest
    /// slope).
    pub c_max: f64,
    /// Lower bound of each axle's `c1` `Ns/m` (default 100).
    pub c1_min: f64,
    /// Maximum suspension travel of constraint (25) `m` (default the paper's 0.091).
    pub rattle_space: f64,
}

impl Default for HalfCarDesignSettings {
    fn default() -> Self {
        Self { c_max: 7538.0, c1_min: 100.0, rattle_space: 0.091 }
    }
}

/// The per-axle optimum.
#[derive(Debug, Clone, PartialEq)]
pub struct HalfCarDesign {
    /// `(c1, c2)` of the front axle `Ns/m`.
    pub front: (f64, f64),
    /// `(c1, c2)` of the rear axle `Ns/m`.
    pub rear: (f64, f64),
    /// The seat acceleration's variance there `(m/s^2)^2`.
    pub seat_accel_variance: f64,
    /// The SQP's outcome (a status, not an error).
    pub status: SqpStatus,
    /// The constraints `g >= 0` there: travel front, rear; load front, rear.
    pub constraints: [f64; 4],
}

struct Problem<'a> {
    car: &'a HalfCar,
    road: &'a Road,
    speed: f64,
    s: HalfCarDesignSettings,
}

const SCALE: f64 = 1000.0;

impl Problem<'_> {
    fn dampers(x: &DVector<f64>) -> Result<(Damping, Damping), ModelError> {
        Ok((Damping::new(SCALE * x[0], SCALE * x[1])?, Damping::new(SCALE * x[2], SCALE * x[3])?))
    }
}

impl ProblemSize for Problem<'_> {
    type Error = ModelError;
    fn num_variables(&self) -> usize {
        4
    }
    fn num_inequalities(&self) -> usize {
        4
    }
}

impl Objective for Problem<'_> {
    fn objective(&self, x: &DVector<f64>) -> Result<f64, ModelError> {
        let mut e = Evaluation::zeros(4, 4, 0);
        self.evaluate(x, EvaluationRequest::Values, &mut e)?;
        Ok(e.objective)
    }
}

impl Gradient for Problem<'_> {
    fn gradient(&self, x: &DVector<f64>, g: &mut DVector<f64>) -> Result<(), ModelError> {
        let mut e = Evaluation::zeros(4, 4, 0);
        self.evaluate(x, EvaluationRequest::Derivatives, &mut e)?;
        g.copy_from(&e.gradient);
        Ok(())
    }
}

impl Constraints for Problem<'_> {
    fn inequalities(&self, x: &DVector<f64>, v: &mut DVector<f64>) -> Result<(), ModelError> {
        let mut e = Evaluation::zeros(4, 4, 0);
        self.evaluate(x, EvaluationRequest::Values, &mut e)?;
        v.copy_from(&e.inequalities);
        Ok(())
    }
}

impl ConstraintJacobian for Problem<'_> {
    fn inequality_jacobian(
        &self,
        x: &DVector<f64>,
        j: &mut DMatrix<f64>,
    ) -> Result<(), ModelError> {
        let mut e = Evaluation::zeros(4, 4, 0);
        self.evaluate(x, EvaluationRequest::Derivatives, &mut e)?;
        j.copy_from(&e.inequality_jacobian);
        Ok(())
    }
}

impl Bounds for Problem<'_> {
    fn bounds(&self, lower: &mut DVector<f64>, upper: &mut DVector<f64>) {
        let (lo1, hi) = (self.s.c1_min / SCALE, self.s.c_max / SCALE);
        lower.copy_from_slice(&[lo1, 0.0, lo1, 0.0]);
        upper.fill(hi);
    }
}

impl NonlinearProgram for Problem<'_> {
    fn evaluate(
        &self,
        x: &DVector<f64>,
        request: EvaluationRequest,
        out: &mut Evaluation,
    ) -> Result<(), ModelError> {
        let (f, r) = Self::dampers(x)?;
        // the gradients cost about six times the values: only when asked for
        let result = if request.derivatives() {
            half_car_variance_gradients(self.car, f, r, self.road, self.speed)
                .map(|(v, g)| (v, Some(g)))
        } else {
            half_car_variances(self.car, f, r, self.road, self.speed).map(|v| (v, None))
        };
        let (v, g) = match result {
            Ok(vg) => vg,
            // an unstable trial point: the line search backs off from a NaN
            Err(ModelError::Unstable { .. }) => {
                out.objective = f64::NAN;
                out.inequalities.fill(f64::NAN);
                return Ok(());
            }
            Err(e) => return Err(e),
        };
        let seat = HalfCarOutput::SeatAccel;
        let travel = 9.0 / (self.s.rattle_space * self.s.rattle_space);
        let cons = [
            (HalfCarOutput::FrontRattle, travel),
            (HalfCarOutput::RearRattle, travel),
            (HalfCarOutput::FrontDynamicLoad, 9.0),
            (HalfCarOutput::RearDynamicLoad, 9.0),
        ];
        if request.values() {
            out.objective = v.get(seat);
            for (i, (o, w)) in cons.iter().enumerate() {
                out.inequalities[i] = 1.0 - w * v.get(*o);
            }
        }
        if let Some(g) = g {
            for (i, (o, w)) in cons.iter().enumerate() {
                for (j, gj) in g.iter().enumerate() {
                    out.inequality_jacobian[(i, j)] = -w * gj.get(*o) * SCALE;
                }
            }
            for (j, gj) in g.iter().enumerate() {
                out.gradient[j] = gj.get(seat) * SCALE;
            }
        }
        Ok(())
    }
}

/// The per-axle optimum of `car` on `road` at `speed` `m/s`, from the best of the starts
/// `(c, 0.5 c_max)` for `c` in {500, 1500, 3000} `Ns/m` at both axles.
///
/// # Errors
/// [`ModelError`] for a bad speed or an error of the model at a start point.
pub fn optimize_half_car_axles(
    car: &HalfCar,
    road: &Road,
    speed: f64,
    settings: HalfCarDesignSettings,
) -> Result<HalfCarDesign, ModelError> {
    if !(speed.is_finite() && speed > 0.0) {
        return Err(ModelError::NonPositiveParameter { field: "speed", value: speed });
    }
    let problem = Problem { car, road, speed, s: settings };
    let mut best: Option<HalfCarDesign> = None;
    for c in [500.0, 1500.0, 3000.0] {
        let c2 = 0.5 * settings.c_max;
        let x0 = DVector::from_vec(vec![c / SCALE, c2 / SCALE, c / SCALE, c2 / SCALE]);
        let sol = match minimize(&problem, &x0, SqpSettings::default()) {
            Ok(s) => s,
            Err(semiactive_optimizer::sqp::MinimizeError::Solve(
                semiactive_optimizer::sqp::SolveError::Aborted(e),
            )) => return Err(e),
            Err(_) => continue,
        };
        let x = &sol.x;
        let mut e = Evaluation::zeros(4, 4, 0);
        problem.evaluate(x, EvaluationRequest::Values, &mut e)?;
        let feasible = e.inequalities.iter().all(|g| *g >= -1e-6);
        let candidate = HalfCarDesign {
            front: (SCALE * x[0], SCALE * x[1]),
            rear: (SCALE * x[2], SCALE * x[3]),
            seat_accel_variance: e.objective,
            status: sol.status,
            constraints: [
                e.inequalities[0],
                e.inequalities[1],
                e.inequalities[2],
                e.inequalities[3],
            ],
        };
        let better = match &best {
            None => true,
            Some(b) => {
                let b_feasible = b.constraints.iter().all(|g| *g >= -1e-6);
                (feasible && !b_feasible)
                    || (feasible == b_feasible
                        && candidate.seat_accel_variance < b.seat_accel_variance)
            }
        };
        if better {
            best = Some(candidate);
        }
    }
    best.ok_or(ModelError::Unstable { detail: "no SQP start of the half car's design finished" })
}
