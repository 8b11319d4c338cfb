//! The simulation loop: options, the state handed to the force law, traces and statistics.

use super::error::{SimulationError, positive};
use super::force_law::ForceLaw;
use super::integrator::{CarState, rk4_step};
use super::profile::RoadProfile;
use super::road_generator::RoadGenerator;
use crate::QuarterCar;
use crate::output::{Output, PerOutput};
use crate::state_space::CarPlant;

/// When the force law is evaluated.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum ForceSampling {
    /// At every RK4 stage, as a continuous-time law (its report is taken at the step's start).
    Continuous,
    /// At `rate_hz` (a whole number of steps per period), held constant in between, as a
    /// digital controller with a zero-order-hold output.
    SampleAndHold {
        /// Controller rate `Hz`.
        rate_hz: f64,
    },
}

/// How to run.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SimulationOptions {
    /// Integration step `s` (default 0.5 ms).
    pub dt: f64,
    /// When the force law runs (default continuous).
    pub sampling: ForceSampling,
    /// Record a trace sample every this many steps; 0 records none (default 10).
    pub record_every: usize,
    /// Initial time excluded from the statistics `s` (default 5).
    pub warm_up: f64,
    /// Length of the batches of the batch-means error estimate `s` (default 20).
    pub batch_duration: f64,
    /// Seed of the road generator.
    pub seed: u64,
}

impl Default for SimulationOptions {
    fn default() -> Self {
        Self {
            dt: 5.0e-4,
            sampling: ForceSampling::Continuous,
            record_every: 10,
            warm_up: 5.0,
            batch_duration: 20.0,
            seed: 1,
        }
    }
}

/// What the force law sees.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SimState {
    /// Time `s`.
    pub t: f64,
    /// The masses' positions and velocities.
    pub car: CarState,
    /// Road displacement under the wheel `m`.
    pub zr: f64,
    /// Vehicle speed `m/s`.
    pub speed: f64,
    /// Index of the road segment in force.
    pub segment: usize,
    /// Fraction of the integration step at which the law is evaluated: 0 at a step's start
    /// (always, under sample-and-hold), 0.5 or 1 at the later RK4 stages. A law with discrete
    /// internal state (a sampled controller, a damper lag) advances it only at 0.
    pub stage: f64,
}

/// Time traces, one entry per recorded step.
#[derive(Debug, Clone, PartialEq)]
pub struct Trace<R> {
    /// Time `s`.
    pub t: Vec<f64>,
    /// The six outputs in the order of `docs/model.md` §3: sprung acceleration `m/s^2`, relative velocity
    /// `m/s`, sprung velocity `m/s`, rattle space `m`, tyre deflection `zu - zr` `m`, dynamic
    /// load `kt (zr - zu) / ((ms + mu) g)` `-`.
    pub outputs: Vec<[f64; 6]>,
    /// Road displacement `m`.
    pub road: Vec<f64>,
    /// Damper force applied `N`.
    pub force: Vec<f64>,
    /// Vehicle speed `m/s`.
    pub speed: Vec<f64>,
    /// Road segment index.
    pub segment: Vec<usize>,
    /// The force law's latest report at each recorded step.
    pub reports: Vec<R>,
}

impl<R> Default for Trace<R> {
    fn default() -> Self {
        Self {
            t: Vec::new(),
            outputs: Vec::new(),
            road: Vec::new(),
            force: Vec::new(),
            speed: Vec::new(),
            segment: Vec::new(),
            reports: Vec::new(),
        }
    }
}

/// The outcome of a run.
#[derive(Debug, Clone, PartialEq)]
pub struct SimulationResult<R> {
    /// The recorded traces.
    pub trace: Trace<R>,
    /// Mean squares of the six outputs over every step after the warm-up.
    pub mean_square: [f64; 6],
    /// Mean squares of the six outputs per batch (complete batches only).
    pub batch_mean_square: Vec<[f64; 6]>,
    /// Number of steps in the statistics.
    pub samples: usize,
}

impl<R> SimulationResult<R> {
    /// RMS of the six outputs after the warm-up.
    pub fn rms(&self) -> [f64; 6] {
        self.mean_square.map(f64::sqrt)
    }

    /// Relative standard error of each RMS from the batch means:
    /// `se(rms) / rms = se(ms) / (2 ms)`, `se(ms) = std(batch ms) / sqrt(n_batches)`. NaN with
    /// fewer than two batches.
    pub fn rms_relative_error(&self) -> [f64; 6] {
        core::array::from_fn(|l| {
            let column: Vec<f64> = self.batch_mean_square.iter().map(|b| b[l]).collect();
            batch_rms_relative_error(&column)
        })
    }
}

/// The relative standard error of an RMS from its batches' mean squares:
/// `se(rms) / rms = se(ms) / (2 ms)`, `se(ms) = std(batch ms) / sqrt(n_batches)`. NaN with
/// fewer than two batches.
pub fn batch_rms_relative_error(batch_mean_squares: &[f64]) -> f64 {
    let b = batch_mean_squares;
    if b.len() < 2 {
        return f64::NAN;
    }
    let n = b.len() as f64;
    let mean = b.iter().sum::<f64>() / n;
    let var = b.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / (n - 1.0);
    (var / n).sqrt() / (2.0 * mean)
}

/// The six outputs at state `s`, road `zr` and applied force `u`.
fn outputs(plant: &CarPlant, s: &CarState, zr: f64, u: f64) -> [f64; 6] {
    let x = s.to_vector();
    PerOutput::from_fn(|o: Output| plant.output(o, &x, u, zr)).0
}

/// The number of integration steps of length `dt` `s` in one period of a controller sampling at
/// `rate_hz` `Hz`.
///
/// # Errors
/// [`SimulationError::NonPositive`] for a `rate_hz` or `dt` that is not positive and finite,
/// [`SimulationError::IncommensurateRate`] if the period is not a whole number (>= 1) of steps.
pub fn hold_steps(rate_hz: f64, dt: f64) -> Result<usize, SimulationError> {
    let dt = positive("dt", dt)?;
    let ratio = 1.0 / (positive("sampling.rate_hz", rate_hz)? * dt);
    let n = ratio.round();
    if n < 1.0 || (ratio - n).abs() > 1e-6 * n {
        return Err(SimulationError::IncommensurateRate { rate_hz, dt });
    }
    Ok(n as usize)
}

/// Most integration steps one run may take: `1e9` (about 140 h of road at the default 0.5 ms).
pub const MAX_STEPS: usize = 1_000_000_000;

/// Most samples one run may record (each holds the six outputs and the force law's report):
/// `2e7` (about 1 GB).
pub const MAX_RECORDED: usize = 20_000_000;

/// Simulates `car` over `profile` from rest at the static equilibrium, with the damper force from
/// `law`.
///
/// # Errors
/// [`SimulationError`] naming `dt`, `warm_up`, `batch_duration` or `sampling.rate_hz` if not
/// positive and finite, [`SimulationError::IncommensurateRate`] if the controller period is not a
/// whole number of steps, [`SimulationError::TooLong`] past [`MAX_STEPS`] steps or
/// [`MAX_RECORDED`] recorded samples, [`SimulationError::NonFiniteForce`] if the law returns NaN
/// or infinity.
pub fn simulate<L: ForceLaw>(
    car: &QuarterCar,
    profile: &RoadProfile,
    law: &mut L,
    options: &SimulationOptions,
) -> Result<SimulationResult<L::Report>, SimulationError> {
    simulate_with_interrupt(car, profile, law, options, &|| false)
}

/// Steps between two polls of the interrupt of [`simulate_with_interrupt`] (a few ms of work).
pub const INTERRUPT_POLL_STEPS: usize = 4096;

/// As [`simulate`], calling `interrupt()` every [`INTERRUPT_POLL_STEPS`] steps and stopping with
/// [`SimulationError::Interrupted`] once it returns `true`.
///
/// # Errors
/// As [`simulate`], and [`SimulationError::NoSamples`] for a run no longer than the warm-up,
/// [`SimulationError::AboveNyquist`] for a periodic feature at or above `1 / (2 dt)`.
pub fn simulate_with_interrupt<L: ForceLaw>(
    car: &QuarterCar,
    profile: &RoadProfile,
    law: &mut L,
    options: &SimulationOptions,
    interrupt: &dyn Fn() -> bool,
) -> Result<SimulationResult<L::Report>, SimulationError> {
    let dt = positive("dt", options.dt)?;
    let warm_up = if options.warm_up == 0.0 { 0.0 } else { positive("warm_up", options.warm_up)? };
    let batch_steps =
        (positive("batch_duration", options.batch_duration)? / dt).round().max(1.0) as usize;
    let hold_steps = match options.sampling {
        ForceSampling::Continuous => None,
        ForceSampling::SampleAndHold { rate_hz } => Some(hold_steps(rate_hz, dt)?),
    };
    let steps_f = (profile.duration() / dt).round();
    if steps_f > MAX_STEPS as f64 {
        return Err(SimulationError::TooLong {
            what: "integration steps",
            count: steps_f,
            limit: MAX_STEPS as f64,
        });
    }
    if options.record_every > 0 && steps_f / options.record_every as f64 > MAX_RECORDED as f64 {
        return Err(SimulationError::TooLong {
            what: "recorded samples",
            count: steps_f / options.record_every as f64,
            limit: MAX_RECORDED as f64,
        });
    }
    let steps = steps_f as usize;
    let warm_steps = (warm_up / dt).round() as usize;
    if steps <= warm_steps {
        return Err(SimulationError::NoSamples { duration: profile.duration(), warm_up });
    }
    let nyquist_hz = 0.5 / dt;
    for (segment, seg) in profile.segments().iter().enumerate() {
        if let Some(h) = seg.harmonic {
            let frequency_hz = seg.speed / h.wavelength;
            if h.amplitude > 0.0 && frequency_hz >= nyquist_hz {
                return Err(SimulationError::AboveNyquist {
                    segment,
                    wavelength: h.wavelength,
                    speed: seg.speed,
                    frequency_hz,
                    nyquist_hz,
                });
            }
        }
    }
    let plant = CarPlant::new(car);
    let mut road = RoadGenerator::new(profile, options.seed);
    let mut s = CarState::default();
    let mut trace = Trace::default();
    let mut sum = [0.0; 6];
    let mut batch = [0.0; 6];
    let mut batch_count = 0usize;
    let mut batches = Vec::new();
    let mut samples = 0usize;
    let mut held = 0.0;
    let mut report: Option<L::Report> = None;
    let check = |t: f64, u: f64| {
        if u.is_finite() { Ok(u) } else { Err(SimulationError::NonFiniteForce { t, value: u }) }
    };
    for n in 0..steps {
        if n % INTERRUPT_POLL_STEPS == 0 && interrupt() {
            return Err(SimulationError::Interrupted);
        }
        let t = n as f64 * dt;
        let segment = profile.segment_index(t);
        let speed = profile.segments()[segment].speed;
        let zr0 = road.displacement(profile);
        road.advance(profile, dt);
        let zr1 = road.displacement(profile);
        let road_at = |theta: f64| zr0 + theta * (zr1 - zr0);
        let state_at = |c: &CarState, theta: f64| SimState {
            t: t + theta * dt,
            car: *c,
            zr: road_at(theta),
            speed,
            segment,
            stage: theta,
        };
        let (next, u) = match hold_steps {
            Some(every) => {
                if n % every == 0 {
                    let (u, r) = law.force(&state_at(&s, 0.0));
                    held = check(t, u)?;
                    report = Some(r);
                }
                rk4_step(&plant, &s, dt, road_at, |_, _| Ok::<f64, SimulationError>(held))?
            }
            None => rk4_step(&plant, &s, dt, road_at, |c, theta| {
                let (u, r) = law.force(&state_at(c, theta));
                if theta == 0.0 {
                    report = Some(r);
                }
                check(t + theta * dt, u)
            })?,
        };
        let y = outputs(&plant, &s, zr0, u);
        if options.record_every > 0
            && n % options.record_every == 0
            && let Some(r) = &report
        {
            trace.t.push(t);
            trace.outputs.push(y);
            trace.road.push(zr0);
            trace.force.push(u);
            trace.speed.push(speed);
            trace.segment.push(segment);
            trace.reports.push(r.clone());
        }
        if n >= warm_steps {
            for l in 0..6 {
                let sq = y[l] * y[l];
                sum[l] += sq;
                batch[l] += sq;
            }
            samples += 1;
            batch_count += 1;
            if batch_count == batch_steps {
                batches.push(batch.map(|x| x / batch_steps as f64));
                batch = [0.0; 6];
                batch_count = 0;
            }
        }
        s = next;
    }
    let denom = samples.max(1) as f64;
    Ok(SimulationResult {
        trace,
        mean_square: sum.map(|x| x / denom),
        batch_mean_square: batches,
        samples,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::Road;
    use crate::simulation::LinearDamper;

    #[test]
    fn validates_options_and_is_reproducible() {
        let car = QuarterCar::default();
        let profile = RoadProfile::constant(Road::asphalt(), 20.0, 2.0).unwrap();
        let mut law = LinearDamper { c1: 1500.0, c2: 0.0 };
        let bad = SimulationOptions { dt: 0.0, ..Default::default() };
        assert!(matches!(
            simulate(&car, &profile, &mut law, &bad),
            Err(SimulationError::NonPositive { field: "dt", .. })
        ));
        let bad = SimulationOptions {
            sampling: ForceSampling::SampleAndHold { rate_hz: 300.0 },
            ..Default::default()
        };
        assert!(matches!(
            simulate(&car, &profile, &mut law, &bad),
            Err(SimulationError::IncommensurateRate { .. })
        ));
        // a step far too small for the duration is refused before it runs
        let bad = SimulationOptions { dt: 1e-300, ..Default::default() };
        assert!(matches!(
            simulate(&car, &profile, &mut law, &bad),
            Err(SimulationError::TooLong { what: "integration steps", .. })
        ));
        let long = RoadProfile::constant(Road::asphalt(), 20.0, 2e4).unwrap();
        let bad = SimulationOptions { record_every: 1, ..Default::default() };
        assert!(matches!(
            simulate(&car, &long, &mut law, &bad),
            Err(SimulationError::TooLong { what: "recorded samples", .. })
        ));
        let opts = SimulationOptions { warm_up: 0.5, batch_duration: 0.5, ..Default::default() };
        let a = simulate(&car, &profile, &mut law, &opts).unwrap();
        let b = simulate(&car, &profile, &mut law, &opts).unwrap();
        assert_eq!(a, b);
        assert_eq!(a.trace.t.len(), 400);
        assert_eq!(a.batch_mean_square.len(), 3);
        let mut nan = |_: &SimState| f64::NAN;
        assert!(matches!(
            simulate(&car, &profile, &mut nan, &opts),
            Err(SimulationError::NonFiniteForce { .. })
        ));
        // sample-and-hold at 1 kHz with a 0.5 ms step calls the law every second step
        let mut calls = 0usize;
        let mut counting = |s: &SimState| {
            calls += 1;
            1500.0 * s.car.rel_velocity()
        };
        let opts = SimulationOptions {
            sampling: ForceSampling::SampleAndHold { rate_hz: 1000.0 },
            ..opts
        };
        simulate(&car, &profile, &mut counting, &opts).unwrap();
        assert_eq!(calls, 2000);
    }
}
