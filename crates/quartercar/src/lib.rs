//! # semiactive-quartercar
//!
//! The quarter-car model of a semi-active suspension with a modified skyhook damper
//! `u = c1 (zs' - zu') + c2 zs'`, driven by a first-order random road:
//!
//! - [`QuarterCar`] and [`Road`] (paper Tables 1 and 2, ISO 8608 classes);
//! - the six outputs of the paper ([`Output`]) and their transfer functions from the road;
//! - closed-form variances, full band and per frequency band, with exact gradients with respect
//!   to the damping coefficients;
//! - frequency responses for plots, and a time-domain simulation of the clipped semi-active system.
//!
//! Units are SI throughout; frequencies are in Hz at the API and in rad/s inside.

mod error;
mod road;
mod vehicle;

pub use error::ModelError;
pub use road::{ISO8608_DEFAULT_CUTOFF, ISO8608_N0, IsoClass, Road, RoadFields};
pub use vehicle::{GRAVITY, QuarterCar, QuarterCarFields};

pub mod observer;
pub mod simulation;
