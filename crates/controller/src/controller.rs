//! The scheduled skyhook controller (the online half of the paper, its Figure 4).
//!
//! Each sample, from the measured relative displacement `zs - zu` `m` and speed `m/s`:
//!
//! 1. screen the sample ([`crate::fail_safe`]); in the fallback, command the fixed current;
//! 2. estimate the relative and body velocities (steady-state Kalman filter, corrected with this
//!    sample; the filtered differentiator is the alternative relative-velocity source, see
//!    [`RelVelocitySource`]; with a body accelerometer, the body velocity comes from the inertial
//!    filter, [`crate::estimator::InertialTable`], or from the complementary fusion below
//!    `accel_crossover_hz`, [`crate::estimator::AccelFusion`], see [`AccelEstimator`]), the road
//!    class (windowed RMS against the model's prediction) and
//!    the excitation band (filter-bank energies of the relative velocity);
//! 3. look up `(c1, c2)` for `(class, band)` in the schedule and rate-limit the change;
//! 4. the semi-active force: eq. (6) with `c_min`, then eq. (7) limits from the damper map;
//! 5. the coil current from the inverse damper map, and the PWM duty ratio;
//! 6. predict the Kalman state over the next sample with the force commanded.
//!
//! [`Config`] (validated, `Copy`) is kept apart from [`State`] (fixed size), so one configuration
//! can serve all four wheels. Nothing here allocates or panics, whatever the input.

use crate::damper::DefaultDamperMap;
use crate::error::{ConfigError, check_positive, check_range};
use crate::estimator::{
    AccelFusion, AccelFusionState, BandDetector, BandDetectorState, Differentiator,
    DifferentiatorState, InertialState, InertialTable, KalmanState, KalmanTable, RateLimiter,
    RateLimiterState, RoadClassifier, RoadClassifierState, RoadRmsTable,
};
use crate::fail_safe::{FailSafeState, SensorLimits, fault};
use crate::force_law::{
    ClipLaw, add_force_on, clipped_force_on, in_add_region, semi_active_force_on,
};
use crate::pwm::PwmDriver;
use crate::schedule::{MAX_DAMPING, Schedule};

/// Status bits of an [`Output`].
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct Flags(pub u16);

impl Flags {
    /// A measured value is NaN or infinite ([`fault::NON_FINITE`]).
    pub const NON_FINITE: u16 = fault::NON_FINITE;
    /// A measured value is outside its plausible range ([`fault::OUT_OF_RANGE`]).
    pub const OUT_OF_RANGE: u16 = fault::OUT_OF_RANGE;
    /// The sample is stale or missing ([`fault::STALE`]).
    pub const STALE: u16 = fault::STALE;
    /// The fail-safe fallback (fixed current) is in force.
    pub const FAIL_SAFE: u16 = 1 << 3;
    /// Eq. (6) chose the `c_min` branch.
    pub const PASSIVE_BRANCH: u16 = 1 << 4;
    /// Eq. (7) limited the force to the damper's range.
    pub const CLIPPED: u16 = 1 << 5;
    /// The damping coefficients are still slewing toward the scheduled ones.
    pub const RATE_LIMITED: u16 = 1 << 6;
    /// The active schedule cell violates its constraints: the paper's advice is to tell other
    /// systems (ABS, ECS) to slow the vehicle.
    pub const INFEASIBLE_CELL: u16 = 1 << 7;
    /// The speed is below the classifier's minimum: the road class is held.
    pub const LOW_SPEED: u16 = 1 << 8;
    /// The road class changed at this sample.
    pub const ROAD_CHANGED: u16 = 1 << 9;
    /// The band changed at this sample.
    pub const BAND_CHANGED: u16 = 1 << 10;
    /// The force came from the ADD region of the mixed skyhook-ADD law
    /// ([`Settings::add_crossover_hz`]).
    pub const ADD_REGION: u16 = 1 << 11;

    /// `true` if every bit of `bits` is set.
    pub const fn contains(self, bits: u16) -> bool {
        self.0 & bits == bits
    }
}

/// One sample from the sensors.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct Measurement {
    /// Relative displacement `zs - zu` `m` from the static equilibrium (positive: extension).
    pub rel_displacement: f32,
    /// Vehicle speed `m/s`.
    pub speed: f32,
    /// Sample time `us`, free-running and wrapping.
    pub timestamp_us: u32,
    /// Sprung-mass (body) vertical acceleration `m/s^2` from an accelerometer, if the car has
    /// one (positive up, gravity and offset may remain: the estimator removes a slowly varying
    /// bias). `None` (the default): the body velocity comes from the relative displacement alone.
    #[cfg_attr(feature = "serde", serde(default))]
    pub body_accel: Option<f32>,
}

/// What the controller commands and reports for one sample. Every value is finite; `current`
/// lies in the damper map's range and `force` is the map's force at `current` and the estimated
/// relative velocity.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct Output {
    /// Expected damper force `N` (positive: resisting extension).
    pub force: f32,
    /// Coil current command `A`.
    pub current: f32,
    /// PWM duty ratio in `[0, 1]`.
    pub duty: f32,
    /// Active road class (row of the schedule).
    pub road: u8,
    /// Active excitation band (column of the schedule).
    pub band: u8,
    /// Damping coefficient in use on the relative velocity `Ns/m`.
    pub c1: f32,
    /// Damping coefficient in use on the body velocity `Ns/m`.
    pub c2: f32,
    /// Estimated relative velocity `zs' - zu'` `m/s`.
    pub rel_velocity: f32,
    /// Estimated body velocity `zs'` `m/s`.
    pub body_velocity: f32,
    /// Status bits, see [`Flags`].
    pub flags: Flags,
}

/// The low-frequency reference of the body accelerometer's fusion.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub enum AccelReference {
    /// Zero: the body's mean velocity is zero, so below the crossover the estimate leaks to 0
    /// (a high-passed integral of the acceleration with bias removal; the default).
    #[default]
    Zero,
    /// The Kalman filter's body velocity from the relative displacement.
    Kalman,
}

/// How the body velocity is estimated when a [`Measurement`] carries `body_accel`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub enum AccelEstimator {
    /// The complementary filter: the integrated acceleration above `accel_crossover_hz`, the
    /// [`AccelReference`] below ([`crate::estimator::AccelFusion`]; the default of
    /// [`Settings::new`], which has no inertial table).
    #[default]
    Complementary,
    /// The inertial Kalman filter on the accelerometer and the relative displacement, with a
    /// bias state ([`crate::estimator::InertialTable`]; needs [`Settings::inertial`], set with
    /// [`Settings::with_inertial`]; the offline design's default).
    Inertial,
}

/// Which estimate of the relative velocity `zs' - zu'` the force law, the damper inverse and the
/// band detector use.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub enum RelVelocitySource {
    /// The Kalman filter's `x1 - x3` (model-based; the default).
    #[default]
    Kalman,
    /// The filtered differentiator of the measured relative displacement (model-free).
    Differentiator,
}

/// Everything the controller needs, as plain values: a flat settings struct (one field per
/// setting) from which [`Config::new`] derives and checks the filter coefficients.
///
/// [`Settings::new`] fills the tuning with the documented defaults; the tables (`schedule`,
/// `kalman`, `road_rms`) come from the offline design (`semiactive_design::controller_design`).
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct Settings<const ROADS: usize, const BANDS: usize> {
    /// Controller sample rate `Hz` (default 1000).
    pub sample_rate_hz: f32,
    /// The damping schedule.
    pub schedule: Schedule<ROADS, BANDS>,
    /// The damper's force-velocity-current map.
    pub damper: DefaultDamperMap,
    /// The coil driver.
    pub driver: PwmDriver,
    /// The semi-active law (default: the paper's eq. 6 then eq. 7, [`ClipLaw::Eq6`]).
    pub clip_law: ClipLaw,
    /// Eq. (6)'s least damping `c_min` `Ns/m` (default 0: the passive branch gives the damper's
    /// own off-state force, eq. 7's lower limit; only used by [`ClipLaw::Eq6`]).
    pub c_min: f32,
    /// Crossover `f_c` `Hz` of the mixed skyhook-ADD law, in `[0, sample_rate_hz / 2]`; 0 (the
    /// default of [`Settings::new`]) switches it off. With a body accelerometer, where the
    /// estimated body acceleration dominates the body velocity at the crossover,
    /// `zs''^2 > (2 pi f_c)^2 zs'^2` ([`crate::force_law::in_add_region`]), the damper is set
    /// hard when `zs'' v_rel > 0` and soft otherwise (the acceleration-driven damper, Savaresi and
    /// Spelta 2007); elsewhere the scheduled law `clip_law` applies. Without an accelerometer
    /// the scheduled law applies everywhere. The offline design's default is 2 Hz: on the
    /// paper's roads with the default 15 ms MR damper it measured the better product
    /// (`docs/closed-loop.md`, "The product's defaults").
    #[cfg_attr(feature = "serde", serde(default))]
    pub add_crossover_hz: f32,
    /// The ADD law's hard viscous slope `Ns/m` in `[0, 1e6]` (used when `add_crossover_hz > 0`;
    /// default of [`Settings::new`]: the default map's equivalent hardest slope,
    /// [`DefaultDamperMap::equivalent_damping`] at its largest current; the offline design sets
    /// it from the damper it is given).
    #[cfg_attr(feature = "serde", serde(default = "default_add_damping"))]
    pub add_damping: f32,
    /// Time constant `s` of a first-order low-pass on the current command, in `[0, 1]`; 0 (the
    /// default of [`Settings::new`]) switches it off. The ADD law switches the damper between
    /// hard and soft on the sign of `zs'' v_rel`, and the body acceleration jumps with the
    /// force: with a damper much faster than the controller's period allows, the command then
    /// chatters at the sample rate. The offline design sets it to bring a fast damper's
    /// response up to a floor (`semiactive_design::controller_design::DesignOptions`).
    #[cfg_attr(feature = "serde", serde(default))]
    pub command_smoothing_s: f32,
    /// Low-pass corner of the relative-velocity differentiator `Hz` (default 50).
    pub velocity_cutoff_hz: f32,
    /// Which relative-velocity estimate drives the force law (default: the Kalman filter's).
    pub rel_velocity_source: RelVelocitySource,
    /// Crossover of the body accelerometer's fusion with the Kalman estimate `Hz` (default 0.1;
    /// used when a [`Measurement`] carries `body_accel`), see [`crate::estimator::AccelFusion`].
    pub accel_crossover_hz: f32,
    /// Damping ratio of that fusion's error dynamics (default 0.5: the phase error of the
    /// high-passed integral at the body mode, about `2 zeta f_c / f`, is 8 % at 1.2 Hz).
    pub accel_damping: f32,
    /// The fusion's low-frequency reference (default [`AccelReference::Zero`]).
    pub accel_reference: AccelReference,
    /// The body-velocity estimator with an accelerometer (default
    /// [`AccelEstimator::Complementary`]; [`Settings::with_inertial`] selects the inertial one).
    #[cfg_attr(feature = "serde", serde(default))]
    pub accel_estimator: AccelEstimator,
    /// Kalman filter tabulated over speed.
    pub kalman: KalmanTable,
    /// The inertial filter tabulated over speed (default [`InertialTable::UNSET`]; checked only
    /// when [`Settings::accel_estimator`] is [`AccelEstimator::Inertial`]).
    #[cfg_attr(feature = "serde", serde(default))]
    pub inertial: InertialTable,
    /// Predicted RMS of the relative displacement per class and speed.
    pub road_rms: RoadRmsTable<ROADS>,
    /// Time constant of the RMS window `s` (default 2).
    pub road_window_s: f32,
    /// Time constant of the offset-removing mean `s` (default 20).
    pub road_mean_window_s: f32,
    /// Road-class hysteresis in log-RMS units (default 0.15).
    pub road_hysteresis: f32,
    /// Road-class minimum dwell `s` (default 1).
    pub road_dwell_s: f32,
    /// Speed below which the class is held `m/s` (default 2).
    pub min_classify_speed: f32,
    /// Time constant of the band energies `s` (default 0.5).
    pub band_window_s: f32,
    /// Relative band hysteresis (default 0.3: a challenger needs 30 % more energy).
    pub band_hysteresis: f32,
    /// Band minimum dwell `s` (default 0.5).
    pub band_dwell_s: f32,
    /// Weight of each band's energy (default 1, and 3 for the top band: see
    /// [`default_band_weights`]).
    #[cfg_attr(feature = "serde", serde(with = "crate::serde_array"))]
    pub band_weights: [f32; BANDS],
    /// Largest rate of change of `c1` and `c2` `Ns/m per s` (default 20 000: 0-4000 in 0.2 s).
    pub damping_rate: f32,
    /// Sensor screening and fallback.
    pub limits: SensorLimits,
}

impl<const ROADS: usize, const BANDS: usize> Settings<ROADS, BANDS> {
    /// Default tuning at 1 kHz around the given tables, the default damper map and driver.
    pub fn new(
        schedule: Schedule<ROADS, BANDS>,
        kalman: KalmanTable,
        road_rms: RoadRmsTable<ROADS>,
    ) -> Self {
        let sample_rate_hz = 1000.0;
        Self {
            sample_rate_hz,
            schedule,
            damper: DefaultDamperMap::mr_default(),
            driver: PwmDriver::DEFAULT,
            clip_law: ClipLaw::Eq6,
            c_min: 0.0,
            add_crossover_hz: 0.0,
            add_damping: default_add_damping(),
            command_smoothing_s: 0.0,
            velocity_cutoff_hz: 50.0,
            rel_velocity_source: RelVelocitySource::Kalman,
            accel_crossover_hz: 0.1,
            accel_damping: 0.5,
            accel_reference: AccelReference::Zero,
            accel_estimator: AccelEstimator::Complementary,
            kalman,
            inertial: InertialTable::UNSET,
            road_rms,
            road_window_s: 2.0,
            road_mean_window_s: 20.0,
            road_hysteresis: 0.15,
            road_dwell_s: 1.0,
            min_classify_speed: 2.0,
            band_window_s: 0.5,
            band_hysteresis: 0.3,
            band_dwell_s: 0.5,
            band_weights: default_band_weights(),
            damping_rate: 20_000.0,
            limits: SensorLimits::for_vehicle(schedule.vehicle.rattle_space, sample_rate_hz),
        }
    }

    /// These settings with the inertial filter `inertial`, selected as the body-velocity
    /// estimator ([`AccelEstimator::Inertial`]).
    #[must_use]
    pub const fn with_inertial(mut self, inertial: InertialTable) -> Self {
        self.inertial = inertial;
        self.accel_estimator = AccelEstimator::Inertial;
        self
    }
}

/// The default map's equivalent hardest slope `Ns/m` (the default of
/// [`Settings::add_damping`]).
pub fn default_add_damping() -> f32 {
    let m = DefaultDamperMap::mr_default();
    m.equivalent_damping(m.max_current())
}

/// The default weights of the band detector's energies: 1, and 3 for the top band.
///
/// The detector compares the energy of the estimated relative velocity per band; on the paper's
/// broadband roads that energy sits mostly near the wheel hop and the body mode, split between
/// the two top bands, while the best single cell of each road (the loss chain's oracle) is the
/// top band's. Weighting the top band moves the product's choice towards it without freezing it
/// (a lower band with three times the top band's energy still wins). Measured with the inertial
/// body-velocity filter, 200 s per drive (`cargo run --release -p semiactive-design --example
/// loss_chain -- 200 nobase w=1:1:1:W`), comfort gain at equal road holding on asphalt /
/// concrete / rough / mixed: W = 1: 5.6 / 3.2 / -1.0 / -0.9 %; W = 2: 12.0 / 10.1 / 7.6 / 7.5 %;
/// W = 3: 14.6 / 14.2 / 12.7 / 12.4 %; W = 4: 14.6 / 14.5 / 13.2 / 12.7 %. A calibration on
/// those roads, not a law: a car or a road of other spectra may want other weights.
///
/// Those figures are for the scheduled law alone on the paper's 4000 Ns/m bound, which is what
/// a car without a body accelerometer still runs. With the accelerometer the product's mixed
/// skyhook-ADD law on the schedule bounded by the damper's hardest slope is less sensitive and
/// prefers the unweighted detector slightly: 21.2 / 23.2 / 24.5 / 23.4 % with W = 1 against
/// 20.4 / 22.1 / 24.1 / 23.3 % with W = 3 (`... loss_chain -- 200 nobase cmax=7538.3945
/// w=1:1:1:W`), while without it W = 1 costs 2-6 points (`... paper cmax=4000`: 8.8 / 8.2 /
/// 5.3 / 5.9 % against 10.7 / 12.2 / 10.8 / 10.3 %); one default serves both.
pub fn default_band_weights<const BANDS: usize>() -> [f32; BANDS] {
    let mut w = [1.0; BANDS];
    if let (true, Some(top)) = (BANDS > 1, w.last_mut()) {
        *top = 3.0;
    }
    w
}

/// The validated configuration: the settings plus the coefficients derived from them.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Config<const ROADS: usize, const BANDS: usize> {
    settings: Settings<ROADS, BANDS>,
    differentiator: Differentiator,
    road: RoadClassifier<ROADS>,
    band: BandDetector<BANDS>,
    limiter: RateLimiter,
    accel: AccelFusion,
    add_alpha_sq: f32,
    command_gain: f32,
}

/// The sample rates `Hz` a [`Config`] accepts: `[1, 1e6]`.
pub const SAMPLE_RATE_RANGE_HZ: (f32, f32) = (1.0, 1.0e6);

impl<const ROADS: usize, const BANDS: usize> Config<ROADS, BANDS> {
    /// Checks `settings` and derives the filters.
    ///
    /// # Errors
    /// A [`ConfigError`] naming the first offending field.
    pub fn new(settings: &Settings<ROADS, BANDS>) -> Result<Self, ConfigError> {
        let s = settings;
        let (lo, hi) = SAMPLE_RATE_RANGE_HZ;
        let fs = check_range("sample_rate_hz", s.sample_rate_hz, lo, hi)?;
        s.schedule.validate()?;
        let d = &s.damper;
        let damper = DefaultDamperMap::new(*d.velocities(), *d.currents(), *d.forces())?;
        s.kalman.validate()?;
        if s.accel_estimator == AccelEstimator::Inertial {
            s.inertial.validate()?;
        }
        check_range("c_min", s.c_min, 0.0, MAX_DAMPING)?;
        let f_add = check_range("add_crossover_hz", s.add_crossover_hz, 0.0, 0.5 * fs)?;
        let add_alpha = 2.0 * core::f32::consts::PI * f_add;
        check_range("add_damping", s.add_damping, 0.0, MAX_DAMPING)?;
        let smoothing = check_range("command_smoothing_s", s.command_smoothing_s, 0.0, 1.0)?;
        // the low-pass's gain per sample, 1 - exp(-T / tau) (1: no smoothing)
        let command_gain =
            if smoothing > 0.0 { 1.0 - libm::expf(-1.0 / (fs * smoothing)) } else { 1.0 };
        s.limits.validate((damper.min_current(), damper.max_current()))?;
        check_positive("driver.supply_voltage", s.driver.max_current())?;
        let road = RoadClassifier::new(
            &s.road_rms,
            s.road_window_s,
            s.road_mean_window_s,
            s.road_hysteresis,
            s.road_dwell_s,
            s.min_classify_speed,
            fs,
        )?;
        let band = BandDetector::new(
            &s.schedule.band_lower_hz,
            &s.band_weights,
            s.band_window_s,
            s.band_hysteresis,
            s.band_dwell_s,
            fs,
        )?;
        Ok(Self {
            settings: *s,
            differentiator: Differentiator::new(s.velocity_cutoff_hz, fs)?,
            road,
            band,
            limiter: RateLimiter::new("damping_rate", s.damping_rate, fs)?,
            accel: AccelFusion::new(s.accel_crossover_hz, s.accel_damping, fs)?,
            add_alpha_sq: add_alpha * add_alpha,
            command_gain,
        })
    }

    /// The settings this configuration was made from.
    pub const fn settings(&self) -> &Settings<ROADS, BANDS> {
        &self.settings
    }

    /// One controller step: see the module documentation.
    pub fn step(&self, state: &mut State<BANDS>, m: &Measurement) -> Output {
        step(state, self, m)
    }
}

/// Everything the controller remembers between samples (fixed size, no allocation).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct State<const BANDS: usize> {
    fail_safe: FailSafeState,
    differentiator: DifferentiatorState,
    kalman: KalmanState,
    road: RoadClassifierState,
    band: BandDetectorState<BANDS>,
    c1: RateLimiterState,
    c2: RateLimiterState,
    accel: AccelFusionState,
    inertial: InertialState,
    last_rel_velocity: f32,
    /// The smoothed current command `A` (`None` until the first command).
    current: Option<f32>,
}

impl<const BANDS: usize> State<BANDS> {
    /// Power-on state: in the fail-safe fallback, estimators at rest, class and band 0.
    pub fn new() -> Self {
        Self::default()
    }
    /// `true` while the fail-safe fallback is in force.
    pub const fn fail_safe(&self) -> bool {
        self.fail_safe.active()
    }
    /// The Kalman filter's state estimate `[zs, zs', zu, zu', zr]`.
    pub const fn kalman_estimate(&self) -> &[f32; 5] {
        self.kalman.estimate()
    }
    /// The inertial filter's estimate `[zs, zs', zu, zu', zr, b]` (used with
    /// [`AccelEstimator::Inertial`] and an accelerometer).
    pub const fn inertial_estimate(&self) -> &[f32; 6] {
        self.inertial.estimate()
    }
    /// The road classifier's windowed RMS of the relative displacement `m`.
    pub fn road_rms(&self) -> f32 {
        self.road.rms()
    }
    /// The band detector's energies.
    pub const fn band_energies(&self) -> &[f32; BANDS] {
        self.band.energies()
    }
}

/// Bounds `x` to `[lo, hi]`, mapping NaN to `lo`.
fn bounded(x: f32, lo: f32, hi: f32) -> f32 {
    if x >= lo { x.min(hi) } else { lo }
}

/// One controller step (see the module documentation): screens `m`, updates the
/// estimators, and returns the command. Never panics; the output is always finite and within the
/// damper's range.
pub fn step<const ROADS: usize, const BANDS: usize>(
    state: &mut State<BANDS>,
    config: &Config<ROADS, BANDS>,
    m: &Measurement,
) -> Output {
    let s = &config.settings;
    let damper = &s.damper;
    let (i_min, i_max) = (damper.min_current(), damper.max_current());
    let faults = state.fail_safe.screen(&s.limits, m.rel_displacement, m.speed, m.timestamp_us);
    let mut flags = faults;

    if faults != 0 {
        // Faulty sample: keep it away from the estimators, and restart the signal filters on
        // the next good one (the gap would otherwise read as a step).
        state.differentiator.reset();
        state.kalman.reset();
        state.accel.reset();
        state.inertial.reset();
        state.band.reset_filters();
    } else {
        let x = m.rel_displacement;
        let v = m.speed;
        let node = s.kalman.node(v);
        KalmanTable::correct(node, &mut state.kalman, x);
        // the body velocity, and the body acceleration net of the estimated bias
        let (v_body, body_accel) = match (m.body_accel, s.accel_estimator) {
            (Some(a), AccelEstimator::Inertial) => {
                let vb = s.inertial.update(&mut state.inertial, v, a, x);
                (vb, Some(a - state.inertial.bias()))
            }
            (Some(a), AccelEstimator::Complementary) => {
                let reference = match s.accel_reference {
                    AccelReference::Kalman => state.kalman.body_velocity(),
                    AccelReference::Zero => 0.0,
                };
                let vb = config.accel.update(&mut state.accel, a, reference);
                (vb, Some(a - state.accel.bias()))
            }
            (None, _) => (state.kalman.body_velocity(), None),
        };
        let v_rel = match s.rel_velocity_source {
            RelVelocitySource::Kalman => state.kalman.relative_velocity(),
            RelVelocitySource::Differentiator => {
                config.differentiator.update(&mut state.differentiator, x)
            }
        };
        if config.road.update(&mut state.road, x, v) {
            flags |= Flags::ROAD_CHANGED;
        }
        if v < s.min_classify_speed {
            flags |= Flags::LOW_SPEED;
        }
        if config.band.update(&mut state.band, v_rel) {
            flags |= Flags::BAND_CHANGED;
        }
        state.last_rel_velocity = v_rel;

        if !state.fail_safe.active() {
            let road = usize::from(state.road.class());
            let band = usize::from(state.band.band());
            let cell = s.schedule.cell_saturating(road, band);
            if !cell.status.is_feasible() {
                flags |= Flags::INFEASIBLE_CELL;
            }
            let (c1, l1) = config.limiter.update(&mut state.c1, cell.c1);
            let (c2, l2) = config.limiter.update(&mut state.c2, cell.c2);
            if l1 || l2 {
                flags |= Flags::RATE_LIMITED;
            }
            let curve = damper.curve(v_rel);
            let add = body_accel.filter(|&a| {
                config.add_alpha_sq > 0.0 && in_add_region(config.add_alpha_sq, a, v_body)
            });
            let cmd = match (add, s.clip_law) {
                (Some(a), _) => {
                    flags |= Flags::ADD_REGION;
                    add_force_on(&curve, v_rel, a, s.add_damping)
                }
                (None, ClipLaw::Clipped) => clipped_force_on(&curve, c1, c2, v_rel, v_body),
                (None, ClipLaw::Eq6) => {
                    semi_active_force_on(&curve, c1, c2, s.c_min, v_rel, v_body)
                }
            };
            if cmd.passive_branch {
                flags |= Flags::PASSIVE_BRANCH;
            }
            if cmd.clipped {
                flags |= Flags::CLIPPED;
            }
            let target = bounded(curve.current_for(cmd.force), i_min, i_max);
            let current = match state.current {
                Some(c) if c.is_finite() => {
                    bounded(c + config.command_gain * (target - c), i_min, i_max)
                }
                _ => target,
            };
            state.current = Some(current);
            let force = curve.force(current);
            KalmanTable::predict(node, &mut state.kalman, force);
            let out = Output {
                force,
                current,
                duty: s.driver.duty(current),
                road: state.road.class(),
                band: state.band.band(),
                c1,
                c2,
                rel_velocity: v_rel,
                body_velocity: v_body,
                flags: Flags(flags),
            };
            if out.force.is_finite() && out.rel_velocity.is_finite() && v_body.is_finite() {
                return out;
            }
            // unreachable for a validated configuration and finite input; fall through to the
            // fallback rather than return a non-finite value
            state.kalman.reset();
            state.differentiator.reset();
        } else {
            // recovering: the estimators warm up on good samples; the Kalman prediction uses
            // the force the fallback current gives
            let f = damper.force(v_rel, s.limits.fallback_current);
            KalmanTable::predict(node, &mut state.kalman, f);
        }
    }

    // fallback: fixed current
    flags |= Flags::FAIL_SAFE;
    let current = bounded(s.limits.fallback_current, i_min, i_max);
    state.current = Some(current);
    let v_rel = if state.last_rel_velocity.is_finite() { state.last_rel_velocity } else { 0.0 };
    let body = state.kalman.body_velocity();
    Output {
        force: damper.force(v_rel, current),
        current,
        duty: s.driver.duty(current),
        road: state.road.class(),
        band: state.band.band(),
        c1: state.c1.value(),
        c2: state.c2.value(),
        rel_velocity: v_rel,
        body_velocity: if body.is_finite() { body } else { 0.0 },
        flags: Flags(flags),
    }
}
