//! The full car's closed loop in the time domain: RK4 on the 14 mechanical states
//! ([`FullCarMechanics`]) with the four wheels' roads ([`WheelRoads`]) linear between samples,
//! each corner's damper force evaluated at every integration stage at the TRUE relative velocity
//! (a linear damper, or the product's controller through the user's damper), the controllers
//! sampled every `hold` steps with the corner's suspension travel and the body's acceleration
//! over the corner (`docs/model.md` §15.4).

use semiactive_controller::Config;
use semiactive_quartercar::Damping;
use semiactive_quartercar::Road;
use semiactive_quartercar::comfort::{DigitalWeighting, Weighting};
use semiactive_quartercar::full_car::{FullCar, FullCarMechanics, FullCarState, TrackCoherence};
use semiactive_quartercar::simulation::{SimulationError, batch_rms_relative_error};

use super::wheel_roads::WheelRoads;
use crate::closed_loop::{CornerController, Damper, SensorSet, Sensors};
use crate::controller_design::DesignError;

/// The longest simulated drive `s`.
pub const MAX_FULL_CAR_DURATION_S: f64 = 3600.0;

/// Steps between interrupt polls (0.5 s of simulated time at the default step).
const POLL_STEPS: usize = 1000;

/// The options of a full-car run.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FullCarLoopOptions {
    /// Simulated time `s`, warm-up included (default 200; at most
    /// [`MAX_FULL_CAR_DURATION_S`]).
    pub duration: f64,
    /// Integration step `s` (default 5e-4; in `[1e-5, 2e-3]`).
    pub dt: f64,
    /// Controller samples per second `Hz` (default 1000; a whole number of steps apart).
    pub sample_rate_hz: f64,
    /// Time before the statistics start `s` (default 5).
    pub warm_up: f64,
    /// Batch length for the statistical errors `s` (default 10).
    pub batch_duration: f64,
    /// Seed of the roads (the difference profile: `seed + 1`) and of the sensors' noise.
    pub seed: u64,
}

impl Default for FullCarLoopOptions {
    fn default() -> Self {
        Self {
            duration: 200.0,
            dt: 5.0e-4,
            sample_rate_hz: 1000.0,
            warm_up: 5.0,
            batch_duration: 10.0,
            seed: 1,
        }
    }
}

impl FullCarLoopOptions {
    /// Checks every field; returns the controller's hold (steps per sample).
    ///
    /// # Errors
    /// [`DesignError::Option`] naming the first bad field.
    pub fn validate(&self) -> Result<usize, DesignError> {
        let bad = |field| Err(DesignError::Option { field });
        if !(self.dt.is_finite() && (1e-5..=2e-3).contains(&self.dt)) {
            return bad("dt");
        }
        if !(self.warm_up.is_finite() && self.warm_up >= 0.0) {
            return bad("warm_up");
        }
        if !(self.batch_duration.is_finite() && self.batch_duration >= self.dt) {
            return bad("batch_duration");
        }
        let d = self.duration;
        if !(d.is_finite()
            && d <= MAX_FULL_CAR_DURATION_S
            && d >= self.warm_up + 2.0 * self.batch_duration)
        {
            return bad("duration");
        }
        let hold = 1.0 / (self.sample_rate_hz * self.dt);
        if !(hold.is_finite() && hold >= 1.0 && (hold - hold.round()).abs() < 1e-9) {
            return bad("sample_rate_hz");
        }
        Ok(hold.round() as usize)
    }
}

/// What damps each corner.
// built once per run: the size of the product's variant (the damper's table) does not matter
#[allow(clippy::large_enum_variant)]
#[derive(Debug, Clone)]
pub enum FullCarLaw<const R: usize, const B: usize> {
    /// A linear modified skyhook damper per corner (`Corner::ALL` order): an ideal, active
    /// force `c1 (z_i' - zu_i') + c2 z_i'` (with `c2 = 0`, a passive damper).
    Linear([Damping; 4]),
    /// The product at every corner: the front axle's controller configuration at both front
    /// corners, the rear axle's at both rear ones, the user's damper and sensors (each corner
    /// its own noise).
    Product {
        /// Front and rear configurations.
        configs: Box<[Config<R, B>; 2]>,
        /// The damper at every corner.
        damper: Damper,
        /// The sensors at every corner.
        sensors: Sensors,
    },
}

/// A full-car run's statistics after the warm-up (RMS values).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FullCarRun {
    /// The seat's vertical acceleration `m/s^2`.
    pub seat_accel: f64,
    /// The seat's ISO 2631-1 `W_k`-weighted acceleration `a_w` `m/s^2`.
    pub seat_weighted: f64,
    /// Heave acceleration `m/s^2`.
    pub heave_accel: f64,
    /// Pitch acceleration `rad/s^2`.
    pub pitch_accel: f64,
    /// Roll acceleration `rad/s^2`.
    pub roll_accel: f64,
    /// Dynamic tyre load over static load per corner `-`.
    pub load: [f64; 4],
    /// Suspension travel per corner `m`.
    pub rattle: [f64; 4],
    /// Road holding: the RMS over the four corners of the dynamic load, `sqrt(mean_i load_i^2)`.
    pub road_holding: f64,
    /// Relative standard errors (batch means) of `seat_accel` and `road_holding`.
    pub rel_error: [f64; 2],
}

/// Sums of squares in batches.
#[derive(Debug, Clone, Default)]
struct Batches {
    sum: f64,
    count: usize,
    batch: (f64, usize),
    means: Vec<f64>,
}

impl Batches {
    fn add(&mut self, x2: f64, per_batch: usize) {
        self.sum += x2;
        self.count += 1;
        self.batch.0 += x2;
        self.batch.1 += 1;
        if self.batch.1 == per_batch {
            self.means.push(self.batch.0 / per_batch as f64);
            self.batch = (0.0, 0);
        }
    }
    fn rms(&self) -> f64 {
        (self.sum / self.count.max(1) as f64).sqrt()
    }
    /// Relative standard error of the RMS (batch means).
    fn rel_error(&self) -> f64 {
        batch_rms_relative_error(&self.means)
    }
}

/// The corners' force laws during a run.
enum Corners<const R: usize, const B: usize> {
    Linear([Damping; 4]),
    Product(Vec<CornerController<R, B>>),
}

impl<const R: usize, const B: usize> Corners<R, B> {
    fn forces(&self, m: &FullCarMechanics, x: &FullCarState) -> [f64; 4] {
        core::array::from_fn(|i| {
            let (_, v_rel) = m.travel(x, i);
            match self {
                Self::Linear(d) => d[i].c1() * v_rel + d[i].c2() * m.body_at(x, i).1,
                Self::Product(c) => c[i].force(v_rel),
            }
        })
    }
}

/// Runs `law` on `car` over `road` at `speed` `m/s`, the wheel paths related by `coherence`,
/// polling `interrupt` every 1000 steps.
///
/// # Errors
/// [`DesignError::Option`] for bad options; [`DesignError::Simulation`] for a bad speed or road,
/// a state that is not finite, or an interrupt ([`SimulationError::Interrupted`]).
#[allow(clippy::too_many_arguments)]
pub fn simulate_full_car<const R: usize, const B: usize>(
    car: &FullCar,
    road: &Road,
    speed: f64,
    coherence: TrackCoherence,
    law: &FullCarLaw<R, B>,
    o: &FullCarLoopOptions,
    interrupt: &dyn Fn() -> bool,
) -> Result<FullCarRun, DesignError> {
    let hold = o.validate()?;
    if !(speed.is_finite() && speed > 0.0) {
        return Err(SimulationError::NonPositive { field: "speed", value: speed }.into());
    }
    let m = FullCarMechanics::new(car);
    let f = car.fields();
    let dt = o.dt;
    let mut roads = WheelRoads::new(road, coherence, speed, f.a + f.b, dt, o.seed)?;
    let mut corners = match law {
        FullCarLaw::Linear(d) => Corners::Linear(*d),
        FullCarLaw::Product { configs, damper, sensors } => {
            sensors.validate().map_err(|field| DesignError::Option { field })?;
            Corners::Product(
                (0..4)
                    .map(|i| {
                        let seed = o.seed.wrapping_mul(31).wrapping_add(17 + i as u64);
                        CornerController::new(
                            configs[i / 2],
                            *damper,
                            SensorSet::new(*sensors, seed),
                        )
                    })
                    .collect(),
            )
        }
    };
    let mut seat_filter =
        DigitalWeighting::new(Weighting::Wk, dt).ok_or(DesignError::Option { field: "dt" })?;
    let steps = (o.duration / dt).round() as usize;
    let warm = (o.warm_up / dt).round() as usize;
    let per_batch = ((o.batch_duration / dt).round() as usize).max(1);
    let mut x = FullCarState::zeros();
    let mut u = [0.0; 4];
    let (mut seat, mut holding) = (Batches::default(), Batches::default());
    let mut sums = [0.0_f64; 12]; // weighted, heave, pitch, roll, 4 loads, 4 rattles
    for k in 0..steps {
        if k % POLL_STEPS == 0 && interrupt() {
            return Err(SimulationError::Interrupted.into());
        }
        let t = k as f64 * dt;
        let (zr0, zrh, zr1) = (roads.at(0.0), roads.at(0.5), roads.at(1.0));
        if let Corners::Product(c) = &mut corners {
            // the true state at the step's start, with the forces applied until now (only
            // when the controllers sample)
            let dx0 = (k % hold == 0).then(|| m.derivative(&x, &u, &zr0));
            for (i, ctl) in c.iter_mut().enumerate() {
                ctl.advance(t);
                if let Some(dx0) = &dx0 {
                    let accel = FullCarMechanics::accel_at(dx0, m.levers[i]);
                    ctl.sample(m.travel(&x, i).0, accel, speed);
                }
            }
        }
        u = corners.forces(&m, &x);
        let k1 = m.derivative(&x, &u, &zr0);
        let a_seat = FullCarMechanics::accel_at(&k1, m.seat);
        let weighted = seat_filter.step(a_seat);
        if k >= warm {
            seat.add(a_seat * a_seat, per_batch);
            let loads: [f64; 4] = core::array::from_fn(|i| m.dynamic_load(&x, &zr0, i));
            holding.add(loads.iter().map(|l| l * l).sum::<f64>() / 4.0, per_batch);
            let mut vals = [0.0; 12];
            vals[0] = weighted;
            vals[1] = k1[7];
            vals[2] = k1[8];
            vals[3] = k1[9];
            for i in 0..4 {
                vals[4 + i] = loads[i];
                vals[8 + i] = m.travel(&x, i).0;
            }
            for (s, v) in sums.iter_mut().zip(vals) {
                *s += v * v;
            }
        }
        let x2 = x + k1 * (0.5 * dt);
        let k2 = m.derivative(&x2, &corners.forces(&m, &x2), &zrh);
        let x3 = x + k2 * (0.5 * dt);
        let k3 = m.derivative(&x3, &corners.forces(&m, &x3), &zrh);
        let x4 = x + k3 * dt;
        let k4 = m.derivative(&x4, &corners.forces(&m, &x4), &zr1);
        x += (k1 + (k2 + k3) * 2.0 + k4) * (dt / 6.0);
        if !x.iter().all(|v| v.is_finite()) {
            return Err(SimulationError::Diverged { t }.into());
        }
        roads.advance();
    }
    let n = (steps - warm).max(1) as f64;
    let rms = |i: usize| (sums[i] / n).sqrt();
    Ok(FullCarRun {
        seat_accel: seat.rms(),
        seat_weighted: rms(0),
        heave_accel: rms(1),
        pitch_accel: rms(2),
        roll_accel: rms(3),
        load: core::array::from_fn(|i| rms(4 + i)),
        rattle: core::array::from_fn(|i| rms(8 + i)),
        road_holding: holding.rms(),
        rel_error: [seat.rel_error(), holding.rel_error()],
    })
}
