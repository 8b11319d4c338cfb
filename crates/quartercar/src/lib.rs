//! # semiactive-quartercar
//!
//! The quarter-car model of a semi-active suspension with a modified skyhook damper
//! `u = c1 (zs' - zu') + c2 zs'`, driven by a first-order random road:
//!
//! - [`QuarterCar`] and [`Road`] (paper Tables 1 and 2, ISO 8608 classes), [`Damping`];
//! - the six outputs of the paper ([`Output`]) and their [`TransferFunction`]s from the road;
//! - closed-form variances, full band and per frequency [`Band`], with exact gradients with
//!   respect to the damping coefficients ([`RandomResponse`], [`variance`], [`variances`],
//!   [`variance_gradient`], [`variance_gradients`]);
//! - the spectral integrals behind them, reusable for larger models ([`integral`]);
//! - frequency responses for plots ([`frequency_response`]);
//! - the half car in the pitch plane with the rear wheel on the front wheel's delayed road
//!   ([`half_car`]);
//! - the one state-space form of the car ([`state_space`]): the matrices behind the Lyapunov
//!   reference variances, the Kalman design ([`observer`]), the simulation ([`simulation`]) and
//!   the exported linear model ([`state_space::state_space`]).
//!
//! Units are SI throughout; frequencies are in Hz at the API and in rad/s inside.

mod band;
pub mod comfort;
mod damping;
mod double_double;
mod error;
mod frequency_response;
pub mod full_car;
pub mod half_car;
pub mod integral;
mod output;
mod polynomial;
mod road;
mod roots;
mod scalar;
pub mod state_space;
mod transfer;
mod variance;
mod vehicle;

pub use band::{Band, BandFields};
pub use damping::{Damping, DampingFields};
pub use error::ModelError;
pub use frequency_response::{frequency_response, frequency_responses};
pub use output::{Output, PerOutput};
pub use road::{ISO8608_DEFAULT_CUTOFF, ISO8608_N0, IsoClass, Road, RoadFields};
pub use roots::polynomial_roots;
pub use transfer::TransferFunction;
pub use variance::{
    RandomResponse, VarianceGradient, variance, variance_gradient, variance_gradients, variances,
};
pub use vehicle::{GRAVITY, QuarterCar, QuarterCarFields};

pub mod observer;
pub mod simulation;
