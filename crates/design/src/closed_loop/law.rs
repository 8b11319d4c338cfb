//! A [`Policy`] in the simulated car, at one of the loss chain's levels of realism
//! ([`Execution`]), as a `ForceLaw` of the quarter-car simulation (run it with continuous
//! sampling: the law keeps its own controller clock and damper lag).

use semiactive_quartercar::QuarterCar;
use semiactive_quartercar::simulation::{ForceLaw, SimState};

use super::damper::Damper;
use super::estimator::Estimator;
use super::plant::DamperPlant;
use super::policy::{Policy, Signals};
use super::sensors::SensorSet;

/// How much of the real car the law meets.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Execution {
    /// The demand itself as the force (an active actuator), continuous, true signals.
    Active,
    /// The demand clipped to the damper's equivalent viscous range
    /// `[c_min v_rel, c_max v_rel]` ([`Damper::dissipative_range`]), continuous, true signals.
    IdealSemiActive,
    /// Sampled at the controller rate; the demand clipped to the damper's map at `v_rel`, turned
    /// into a command by the damper's inverse, through the damper's lag; the force is the map's
    /// at the true relative velocity. `estimated`: the signals come from the configured sensors
    /// through the product's estimators instead of the truth.
    Damper {
        /// Use the estimators.
        estimated: bool,
    },
}

/// Running sums of the body-velocity estimate's error.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct EstimateStats {
    err_sq: f64,
    true_sq: f64,
    n: usize,
}

impl EstimateStats {
    /// Adds one sample of the estimate `est` and the truth `truth` `m/s`.
    pub fn add(&mut self, est: f64, truth: f64) {
        self.err_sq += (est - truth).powi(2);
        self.true_sq += truth * truth;
        self.n += 1;
    }
    /// RMS error over RMS of the truth, `None` without samples.
    pub fn relative_rms_error(&self) -> Option<f64> {
        (self.n > 0 && self.true_sq > 0.0).then(|| (self.err_sq / self.true_sq).sqrt())
    }
}

/// What the law reports at each recorded step.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct LawReport {
    /// The body velocity the law used `m/s`.
    pub body_velocity: f64,
    /// The damper command in force (current `A` or coefficient `Ns/m`; 0 for the active laws).
    pub command: f64,
}

/// A policy in the loop.
#[derive(Debug, Clone)]
pub struct PolicyLaw {
    car: QuarterCar,
    policy: Policy,
    execution: Execution,
    plant: DamperPlant,
    c_range: (f64, f64),
    hold: usize,
    step: usize,
    estimator: Option<(Estimator, SensorSet)>,
    last_force: f64,
    warm_up: f64,
    stats: EstimateStats,
    report: LawReport,
    smoothing_gain: f64,
    smoothed: Option<f64>,
}

impl PolicyLaw {
    /// `policy` on `car` with `damper`, run as `execution`; `hold` integration steps per
    /// controller sample (at least 1); `estimator` and sensors for
    /// `Execution::Damper { estimated: true }`; estimate statistics after `warm_up` `s`.
    pub fn new(
        car: QuarterCar,
        policy: Policy,
        execution: Execution,
        damper: Damper,
        hold: usize,
        estimator: Option<(Estimator, SensorSet)>,
        warm_up: f64,
    ) -> Self {
        Self {
            car,
            policy,
            execution,
            plant: DamperPlant::new(damper),
            c_range: damper.dissipative_range(),
            hold: hold.max(1),
            step: 0,
            estimator,
            last_force: 0.0,
            warm_up,
            stats: EstimateStats::default(),
            report: LawReport::default(),
            smoothing_gain: 1.0,
            smoothed: None,
        }
    }

    /// The same law with the controller's command low-pass of time constant `tau_s` `s` at the
    /// sample rate `sample_rate_hz` (`Settings::command_smoothing_s`; 0: none):
    /// `cmd += (1 - exp(-1 / (fs tau))) (target - cmd)` at each sample.
    #[must_use]
    pub fn with_command_smoothing(mut self, tau_s: f64, sample_rate_hz: f64) -> Self {
        self.smoothing_gain =
            if tau_s > 0.0 { 1.0 - (-1.0 / (sample_rate_hz * tau_s)).exp() } else { 1.0 };
        self
    }

    /// The body-velocity estimate's relative RMS error (estimated execution only).
    pub fn body_velocity_error(&self) -> Option<f64> {
        self.stats.relative_rms_error()
    }

    fn true_signals(&self, s: &SimState) -> Signals {
        let c = &s.car;
        let accel = (-self.last_force - self.car.k() * c.rattle()) / self.car.ms();
        Signals {
            x: [c.zs, c.zs_dot, c.zu, c.zu_dot, s.zr],
            rel_velocity: c.rel_velocity(),
            body_accel: accel,
        }
    }

    fn sample(&mut self, s: &SimState, truth: &Signals) {
        let damper = *self.plant.damper();
        let (sig, v) = match (&mut self.estimator, self.execution) {
            (Some((est, sensors)), Execution::Damper { estimated: true }) => {
                let reading = sensors.read(s.car.rattle(), truth.body_accel);
                let e = est.correct(&reading, s.speed);
                // the law's acceleration: the accelerometer's, else the model's from the
                // measured relative displacement and the force the damper was commanded to give
                let accel = e.body_accel.unwrap_or(
                    (-self.last_force - self.car.k() * reading.rel_displacement) / self.car.ms(),
                );
                if s.t >= self.warm_up {
                    self.stats.add(e.x[1], truth.x[1]);
                }
                (
                    Signals { x: e.x, rel_velocity: e.rel_velocity, body_accel: accel },
                    e.rel_velocity,
                )
            }
            _ => (*truth, truth.rel_velocity),
        };
        let u = self.policy.demand(&sig, s.segment, self.c_range);
        let (lo, hi) = damper.force_limits(v);
        let target = damper.command_for(u.clamp(lo, hi), v);
        let cmd = match self.smoothed {
            Some(c) => c + self.smoothing_gain * (target - c),
            None => target,
        };
        self.smoothed = Some(cmd);
        self.plant.set_target(cmd);
        if let Some((est, _)) = &mut self.estimator {
            est.predict(s.speed, damper.force(v, cmd));
        }
        self.report = LawReport { body_velocity: sig.x[1], command: cmd };
    }
}

impl ForceLaw for PolicyLaw {
    type Report = LawReport;
    fn force(&mut self, s: &SimState) -> (f64, LawReport) {
        let truth = self.true_signals(s);
        if s.stage == 0.0 {
            self.plant.advance(s.t);
            if matches!(self.execution, Execution::Damper { .. })
                && self.step.is_multiple_of(self.hold)
            {
                self.sample(s, &truth);
            }
            self.step += 1;
        }
        let v = truth.rel_velocity;
        let u = match self.execution {
            Execution::Active => self.policy.demand(&truth, s.segment, self.c_range),
            Execution::IdealSemiActive => {
                let (c_min, c_max) = self.c_range;
                let (a, b) = (c_min * v, c_max * v);
                let (lo, hi) = if a <= b { (a, b) } else { (b, a) };
                self.policy.demand(&truth, s.segment, self.c_range).clamp(lo, hi)
            }
            Execution::Damper { .. } => self.plant.force(v),
        };
        if !matches!(self.execution, Execution::Damper { .. }) {
            self.report = LawReport { body_velocity: truth.x[1], command: 0.0 };
        }
        self.last_force = u;
        (u, self.report)
    }
}
