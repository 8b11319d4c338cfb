//! # semiactive-controller
//!
//! A `no_std`, allocation-free scheduled skyhook controller for a semi-active (MR-damper)
//! suspension, after Turnip & Hong: from the measured relative displacement `zs - zu` `m` and
//! the vehicle speed `m/s` it estimates the relative and absolute body velocities, the road class
//! and the excitation band, looks up the damping coefficients `(c1, c2)` `Ns/m` of the
//! modified skyhook law `u = c1 (zs' - zu') + c2 zs'` in a [`Schedule`], clips the force to what
//! the damper can give (eq. 6 and 7), and turns it into a coil current and a PWM duty ratio.
//!
//! - [`schedule`]: the `(road, band) -> (c1, c2)` table, with Rust/C export behind `std` (also
//!   for the Kalman and RMS tables, so that firmware can embed a whole design);
//! - [`estimator`]: differentiator, Kalman update, road-class and band estimators, switching
//!   with hysteresis and dwell, rate limiter;
//! - [`force_law`]: eq. (6) and (7);
//! - [`damper`]: the MR damper's force-velocity-current map and its inverse; [`pwm`]: the duty;
//! - [`fail_safe`]: sensor screening and fallback;
//! - [`controller`]: [`Config`], [`State`] and [`step`].
//!
//! `f32` on the hot path, `libm` for float functions, no indexing that can fail, no panics on any
//! input. Features: `std` (default; the export helpers), `serde` (derives, `no_std`-compatible).
#![cfg_attr(not(any(test, feature = "std")), no_std)]
// No panicking path outside the tests: no unwrap/expect/panic, no indexing that can fail
// (constant indices into fixed-size arrays are checked at compile time and allowed by the lint).
#![cfg_attr(
    not(test),
    deny(
        clippy::unwrap_used,
        clippy::expect_used,
        clippy::panic,
        clippy::indexing_slicing,
        clippy::unreachable,
        clippy::todo
    )
)]

pub mod controller;
pub mod damper;
mod error;
pub mod estimator;
pub mod fail_safe;
pub mod force_law;
mod interp;
pub mod pwm;
pub mod schedule;
#[cfg(feature = "std")]
mod schedule_export;
#[cfg(feature = "serde")]
mod serde_array;
#[cfg(feature = "std")]
mod table_export;

pub use controller::{
    AccelEstimator, AccelReference, Config, Flags, Measurement, Output, RelVelocitySource,
    SAMPLE_RATE_RANGE_HZ, Settings, State, default_band_weights, step,
};
pub use damper::{
    DAMPER_CURRENTS, DAMPER_VELOCITIES, DamperMap, DefaultDamperMap, ForceCurve, MrDamperModel,
};
pub use error::ConfigError;
pub use estimator::{
    INERTIAL_NODES, INERTIAL_STAGES, InertialNode, InertialTable, KALMAN_NODES, KalmanNode,
    KalmanTable, RMS_SPEED_NODES, RoadRmsTable,
};
pub use fail_safe::SensorLimits;
pub use force_law::{
    ClipLaw, ForceCommand, add_force_on, clipped_force_on, in_add_region, semi_active_demand,
    semi_active_force, semi_active_force_on,
};
pub use pwm::PwmDriver;
pub use schedule::{
    Cell, CellStatus, PAPER_BAND_LOWER_HZ, PAPER_BANDS, PAPER_ROADS, PAPER_TABLE4, PaperSchedule,
    RoadInfo, Schedule, VehicleInfo,
};
