//! The loss chain: the same car, drive and seed through each level of realism, from the limit
//! of any force actuator to the product, each judged by its comfort gain over the passive damper
//! of EQUAL road holding.
//!
//! | rung | law | damper | signals |
//! |---|---|---|---|
//! | (a) `a_active_lqr` | H2-optimal full-state LQR ([`super::lqr`]), tuned to (f)'s RMS dynamic load | active force | true |
//! | (b) `b_linear` | the scheduled linear law `c1 v_rel + c2 zs'`, cell per segment from [`oracle_cells`] | active force | true |
//! | (c) `c_ideal_semi_active` | (b) clipped to the damper's equivalent range `[c_min, c_max]` | ideal, instantaneous | true |
//! | (d) `d_damper` | the product's law ((b)'s cells, the ADD region above `add_crossover_hz` if set) at the controller rate, clipped to the damper's map, through its inverse and lag | the user's | true |
//! | (e) `e_estimators` | (d) with the signals from the configured sensors through the product's estimators | the user's | estimated |
//! | (f) `f_product` | the controller: road-class and band detection, dwell, rate limits | the user's | estimated |
//!
//! Baselines in the same loop as (e) (the user's damper, the product's sensors and estimators):
//! on-off skyhook, groundhook, hybrid, SH-ADD, clipped LQR (the gain of (a)); and the passive
//! damper of best road holding (a plain linear damper). The passive curve is analytic
//! ([`PassiveCurve`], `c2 = 0`, `c` over `passive_range`), weighted over the drive's segments by
//! their share of the statistics; the comfort gain of a run is
//! `1 - rms(zs'') / rms_passive(zs'')` at the passive damper with the run's RMS dynamic load
//! ([`PassiveCurve::equal_road_holding`]).

use semiactive_controller::estimator::AccelFusion;
use semiactive_controller::{AccelEstimator, AccelReference, ClipLaw, Config, Schedule};
use semiactive_quartercar::QuarterCar;
use semiactive_quartercar::simulation::{
    ForceSampling, RoadProfile, SimulationOptions, SimulationResult, hold_steps,
    simulate_with_interrupt,
};

use super::damper::Damper;
use super::estimator::Estimator;
use super::law::{Execution, PolicyLaw};
use super::lqr::lqr_for_load;
use super::oracle::{OracleCell, oracle_cells};
use super::passive::{PassiveCurve, PassiveMatch};
use super::policy::Policy;
use super::product::ProductLaw;
use super::sensors::{SensorSet, Sensors};
use crate::controller_design::{DesignError, DesignOptions, RmsPrediction, design_settings};

/// How the loss chain runs.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LossChainOptions {
    /// Integration step `s` (default 0.5 ms).
    pub dt: f64,
    /// Controller sample rate `Hz` (default 1000; a whole number of steps per period).
    pub sample_rate_hz: f64,
    /// Initial time left out of the statistics `s` (default 5).
    pub warm_up: f64,
    /// Batch length of the statistical error `s` (default 10).
    pub batch_duration: f64,
    /// Seed of the road and of the sensor noise.
    pub seed: u64,
    /// Range of the passive curve's coefficient `Ns/m` (default 200-6000).
    pub passive_range: (f64, f64),
    /// The product's semi-active law (default: the controller's, [`ClipLaw::Eq6`]).
    pub clip_law: ClipLaw,
    /// Eq. (6)'s least damping `c_min` `Ns/m` in the product (default: the design's, 0).
    pub c_min: f64,
    /// Crossover of the product's mixed skyhook-ADD law `Hz`, also run by rungs (d) and (e)
    /// (default: the design's, 2; 0: the scheduled law alone).
    pub add_crossover_hz: f64,
    /// Time constant of the controller's command low-pass `s`, in the product and in every run
    /// through the damper; `None` (the default): [`command_smoothing_for`] the damper.
    pub command_smoothing_s: Option<f64>,
    /// Simulated time per point of the controller's road-class table `s` (default 60).
    pub rms_table_duration_s: f64,
    /// SH-ADD's crossover `Hz` (default 2.0).
    pub sh_add_crossover_hz: f64,
    /// The hybrid law's skyhook weight (default 0.5).
    pub hybrid_alpha: f64,
    /// Run the baselines too (default true).
    pub baselines: bool,
    /// The body accelerometer fusion's crossover `Hz`; `None`: the controller's default.
    pub accel_crossover_hz: Option<f32>,
    /// The fusion's error damping ratio; `None`: the controller's default.
    pub accel_damping: Option<f32>,
    /// Band weights of the extra product run `f_product_weighted` (the detector calibrated to
    /// pick the band the oracle picks on the paper's roads; default `[1, 1, 1, 4]`).
    pub weighted_band_weights: [f32; 4],
    /// The fusion's reference; `None`: the controller's default.
    pub accel_reference: Option<AccelReference>,
    /// The body-velocity estimator with the accelerometer; `None`: the design's default (the
    /// inertial filter).
    pub accel_estimator: Option<AccelEstimator>,
    /// Weights of the band detector's energies (one per band); `None`: the controller's default.
    pub band_weights: Option<[f32; 4]>,
}

impl Default for LossChainOptions {
    fn default() -> Self {
        Self {
            dt: 5.0e-4,
            sample_rate_hz: 1000.0,
            warm_up: 5.0,
            batch_duration: 10.0,
            seed: 1,
            passive_range: (200.0, 6000.0),
            clip_law: ClipLaw::Eq6,
            c_min: DesignOptions::default().c_min,
            add_crossover_hz: DesignOptions::default().add_crossover_hz,
            command_smoothing_s: None,
            rms_table_duration_s: 60.0,
            sh_add_crossover_hz: 2.0,
            hybrid_alpha: 0.5,
            baselines: true,
            accel_crossover_hz: None,
            accel_reference: None,
            accel_estimator: None,
            accel_damping: None,
            weighted_band_weights: [1.0, 1.0, 1.0, 4.0],
            band_weights: None,
        }
    }
}

impl LossChainOptions {
    /// The simulation every run of the chain uses: RK4 at `dt`, the law sampled at every stage
    /// (it keeps its own controller clock), nothing recorded, the warm-up, batches and seed.
    pub fn simulation_options(&self) -> SimulationOptions {
        SimulationOptions {
            dt: self.dt,
            sampling: ForceSampling::Continuous,
            record_every: 0,
            warm_up: self.warm_up,
            batch_duration: self.batch_duration,
            seed: self.seed,
        }
    }
}

/// One run of the chain.
#[derive(Debug, Clone, PartialEq)]
pub struct RunResult {
    /// Short name, e.g. `"c_ideal_semi_active"` or `"sh_add"`.
    pub name: &'static str,
    /// RMS sprung acceleration `m/s^2`.
    pub accel_rms: f64,
    /// RMS dynamic load `-`.
    pub load_rms: f64,
    /// RMS rattle space `m`.
    pub rattle_rms: f64,
    /// Relative standard errors of the three RMS values (batch means; NaN with < 2 batches).
    pub rel_error: [f64; 3],
    /// The passive damper of equal road holding.
    pub passive: PassiveMatch,
    /// `1 - accel_rms / passive.accel_rms`.
    pub comfort_gain: f64,
    /// Relative RMS error of the body-velocity estimate (runs with estimators).
    pub body_velocity_error: Option<f64>,
}

/// The chain's outcome.
#[derive(Debug, Clone, PartialEq)]
pub struct LossChain {
    /// Rungs (a)-(f) in order.
    pub rungs: Vec<RunResult>,
    /// The baselines.
    pub baselines: Vec<RunResult>,
    /// The passive curve of the drive.
    pub passive_curve: PassiveCurve,
    /// The oracle cell of each segment.
    pub oracle: Vec<OracleCell>,
    /// The LQR's weight on the dynamic load.
    pub lqr_rho: f64,
    /// The damper's equivalent range `(c_min, c_max)` `Ns/m`.
    pub damper_range: (f64, f64),
    /// Share of the product's samples after the warm-up in each road class.
    pub product_road_share: Vec<f64>,
    /// Share of the product's samples after the warm-up in each band.
    pub product_band_share: Vec<f64>,
}

impl LossChain {
    /// A run by name (rung or baseline).
    pub fn get(&self, name: &str) -> Option<&RunResult> {
        self.rungs.iter().chain(self.baselines.iter()).find(|r| r.name == name)
    }
    /// Share of the ideal semi-active gain (rung c) the product (rung f) keeps.
    pub fn product_share_of_ideal(&self) -> Option<f64> {
        let c = self.get("c_ideal_semi_active")?.comfort_gain;
        let f = self.get("f_product")?.comfort_gain;
        Some(f / c)
    }
}

/// The drive's segments as `(road, speed, weight)`, weights the seconds each contributes after
/// the warm-up.
pub fn drive_weights(
    profile: &RoadProfile,
    warm_up: f64,
) -> Vec<(semiactive_quartercar::Road, f64, f64)> {
    let mut t0 = 0.0;
    profile
        .segments()
        .iter()
        .map(|s| {
            let t1 = t0 + s.duration;
            let w = (t1 - t0.max(warm_up)).max(0.0);
            t0 = t1;
            (s.road, s.speed, w)
        })
        .collect()
}

fn result<R>(
    name: &'static str,
    run: &SimulationResult<R>,
    curve: &PassiveCurve,
    body_velocity_error: Option<f64>,
) -> RunResult {
    let (rms, e) = (run.rms(), run.rms_relative_error());
    let passive = curve.equal_road_holding(rms[5]);
    RunResult {
        name,
        accel_rms: rms[0],
        load_rms: rms[5],
        rattle_rms: rms[3],
        rel_error: [e[0], e[5], e[3]],
        passive,
        comfort_gain: 1.0 - rms[0] / passive.accel_rms,
        body_velocity_error,
    }
}

/// The product's controller configuration for `damper` (its map, the road-class table simulated
/// with it) with the options' rate, clip law, `c_min`, fusion and band weights.
///
/// # Errors
/// [`DesignError`] from the design or the configuration's check.
pub fn product_config<const R: usize, const B: usize>(
    car: &QuarterCar,
    schedule: &Schedule<R, B>,
    damper: &Damper,
    o: &LossChainOptions,
) -> Result<Config<R, B>, DesignError> {
    let sample_rate_hz = o.sample_rate_hz;
    let rms_table_duration_s = o.rms_table_duration_s;
    let options = DesignOptions {
        sample_rate_hz,
        rms_prediction: RmsPrediction::SemiActive { duration_s: rms_table_duration_s, seed: 2024 },
        damper: damper.controller_map(),
        c_min: o.c_min,
        add_crossover_hz: o.add_crossover_hz,
        ..DesignOptions::default()
    };
    let mut settings = design_settings(car, schedule, &options)?;
    settings.clip_law = o.clip_law;
    let smoothing = o.command_smoothing_s.unwrap_or_else(|| command_smoothing_for(damper));
    if !(smoothing.is_finite() && (0.0..=1.0).contains(&smoothing)) {
        return Err(DesignError::Option { field: "command_smoothing_s" });
    }
    settings.command_smoothing_s = smoothing as f32;
    if let Some(f) = o.accel_crossover_hz {
        settings.accel_crossover_hz = f;
    }
    if let Some(z) = o.accel_damping {
        settings.accel_damping = z;
    }
    if let Some(r) = o.accel_reference {
        settings.accel_reference = r;
    }
    if let Some(e) = o.accel_estimator {
        settings.accel_estimator = e;
    }
    if let Some(w) = o.band_weights {
        for (dst, src) in settings.band_weights.iter_mut().zip(w.iter()) {
            *dst = *src;
        }
    }
    Ok(Config::new(&settings)?)
}

/// The least effective response time the product gives the damper `s`: a faster damper gets a
/// command low-pass making up the difference ([`command_smoothing_for`]).
pub const MIN_EFFECTIVE_RESPONSE_S: f64 = 0.005;

/// The time constant of the controller's command low-pass for `damper` `s`
/// (`Settings::command_smoothing_s`): `max(0, MIN_EFFECTIVE_RESPONSE_S - response time)`. The
/// mixed skyhook-ADD law switches on the sign of `zs'' v_rel`, and the body acceleration jumps
/// with the force: with an instantaneous damper and no low-pass the command chatters at the
/// sample rate and the product's comfort gain falls to -8.7 / -3.4 / +5.6 % on asphalt /
/// concrete / rough, against +25.7 / +28.3 / +29.9 % with the low-pass (and +25.5 / +27.6 /
/// +29.1 % for a 5 ms damper; `docs/closed-loop.md`, "The damper's response time").
pub fn command_smoothing_for(damper: &Damper) -> f64 {
    (MIN_EFFECTIVE_RESPONSE_S - damper.response_time_s()).max(0.0)
}

/// The product's estimators for `config`, as rung (e) runs them.
pub fn product_estimator<const R: usize, const B: usize>(config: &Config<R, B>) -> Estimator {
    let s = config.settings();
    let fusion = AccelFusion::new(s.accel_crossover_hz, s.accel_damping, s.sample_rate_hz)
        .unwrap_or_default();
    let e = Estimator::new(s.kalman, fusion, s.accel_reference);
    match s.accel_estimator {
        AccelEstimator::Inertial => e.with_inertial(s.inertial),
        AccelEstimator::Complementary => e,
    }
}

/// Runs the loss chain of `schedule` on `car` over `profile`, with `damper` and `sensors`.
///
/// # Errors
/// [`DesignError`] for bad options, sensors, roads or schedule, or a failed simulation.
pub fn loss_chain<const R: usize, const B: usize>(
    car: &QuarterCar,
    profile: &RoadProfile,
    schedule: &Schedule<R, B>,
    damper: &Damper,
    sensors: &Sensors,
    o: &LossChainOptions,
) -> Result<LossChain, DesignError> {
    loss_chain_with_interrupt(car, profile, schedule, damper, sensors, o, &|| false)
}

/// [`loss_chain`], polling `interrupt` during every simulation (about every 0.1 s of compute,
/// see `simulate_with_interrupt`); a `true` ends it with
/// `DesignError::Simulation(SimulationError::Interrupted)`.
///
/// # Errors
/// As [`loss_chain`], and the interruption.
#[allow(clippy::too_many_lines)]
pub fn loss_chain_with_interrupt<const R: usize, const B: usize>(
    car: &QuarterCar,
    profile: &RoadProfile,
    schedule: &Schedule<R, B>,
    damper: &Damper,
    sensors: &Sensors,
    o: &LossChainOptions,
    interrupt: &dyn Fn() -> bool,
) -> Result<LossChain, DesignError> {
    sensors.validate().map_err(|field| DesignError::Option { field })?;
    let hold = hold_steps(o.sample_rate_hz, o.dt)?;
    let (lo, hi) = o.passive_range;
    if !(lo.is_finite() && hi.is_finite() && lo > 0.0 && lo < hi) {
        return Err(DesignError::Option { field: "passive_range" });
    }
    let drive = drive_weights(profile, o.warm_up);
    let curve = PassiveCurve::new(car, &drive, lo, hi)?;
    let oracle = oracle_cells(car, schedule, profile)?;
    let cells: Vec<(f64, f64)> = oracle.iter().map(|c| (c.c1, c.c2)).collect();
    let config = product_config(car, schedule, damper, o)?;
    let sim = o.simulation_options();
    let sensor_set = || SensorSet::new(*sensors, o.seed ^ 0x5EED_5EED);
    let estimator = || Some((product_estimator(&config), sensor_set()));
    let run_policy = |name: &'static str, policy: Policy, execution: Execution| {
        let est =
            if execution == (Execution::Damper { estimated: true }) { estimator() } else { None };
        let mut law = PolicyLaw::new(*car, policy, execution, *damper, hold, est, o.warm_up)
            .with_command_smoothing(
                f64::from(config.settings().command_smoothing_s),
                o.sample_rate_hz,
            );
        let run = simulate_with_interrupt(car, profile, &mut law, &sim, interrupt)?;
        Ok::<RunResult, DesignError>(result(name, &run, &curve, law.body_velocity_error()))
    };

    let mut product = ProductLaw::new(*car, config, *damper, sensor_set(), hold, o.warm_up);
    let run_f = simulate_with_interrupt(car, profile, &mut product, &sim, interrupt)?;
    let f = result("f_product", &run_f, &curve, product.body_velocity_error());
    let product_shares = product.shares();

    // (d) and (e) run the product's law: (b)'s cells, with the ADD region if the product has it
    let add_alpha_rad_s = 2.0 * std::f64::consts::PI * o.add_crossover_hz;
    let product_law = Policy::LinearAdd { cells: cells.clone(), alpha_rad_s: add_alpha_rad_s };
    let linear = Policy::Linear { cells };
    let (gains, lqr_rho, _) =
        lqr_for_load(car, &drive, f.load_rms).ok_or(DesignError::Option { field: "lqr" })?;
    let mut rungs = vec![
        run_policy("a_active_lqr", Policy::Lqr { gains: gains.clone() }, Execution::Active)?,
        run_policy("b_linear", linear.clone(), Execution::Active)?,
        run_policy("c_ideal_semi_active", linear, Execution::IdealSemiActive)?,
        run_policy("d_damper", product_law.clone(), Execution::Damper { estimated: false })?,
        run_policy("e_estimators", product_law, Execution::Damper { estimated: true })?,
    ];
    rungs.push(f);

    let mut baselines = Vec::new();
    {
        let wo = LossChainOptions { band_weights: Some(o.weighted_band_weights), ..*o };
        let config_w = product_config(car, schedule, damper, &wo)?;
        let mut pw = ProductLaw::new(*car, config_w, *damper, sensor_set(), hold, o.warm_up);
        let run = simulate_with_interrupt(car, profile, &mut pw, &sim, interrupt)?;
        baselines.push(result("f_product_weighted", &run, &curve, pw.body_velocity_error()));
    }
    if o.baselines {
        let real = Execution::Damper { estimated: true };
        let best = curve.best_road_holding();
        baselines.push(run_policy(
            "passive_best",
            Policy::Passive { c: best.c },
            Execution::Active,
        )?);
        baselines.push(run_policy("skyhook_on_off", Policy::SkyhookOnOff, real)?);
        baselines.push(run_policy("groundhook", Policy::Groundhook, real)?);
        baselines.push(run_policy("hybrid", Policy::Hybrid { alpha: o.hybrid_alpha }, real)?);
        let alpha_rad_s = 2.0 * std::f64::consts::PI * o.sh_add_crossover_hz;
        baselines.push(run_policy("sh_add", Policy::ShAdd { alpha_rad_s }, real)?);
        baselines.push(run_policy("lqr_clipped", Policy::Lqr { gains }, real)?);
    }
    Ok(LossChain {
        rungs,
        baselines,
        passive_curve: curve,
        oracle,
        lqr_rho,
        damper_range: damper.dissipative_range(),
        product_road_share: product_shares.0,
        product_band_share: product_shares.1,
    })
}
