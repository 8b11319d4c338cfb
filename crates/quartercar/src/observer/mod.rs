//! Offline design of the controller's body-velocity estimator: the steady-state Kalman filter of
//! the quarter car plus the road's shaping filter, measured through the relative displacement.
//!
//! - the model: [`crate::state_space::CarPlant::with_road_filter`] (the car with the road state,
//!   `docs/model.md` §2.4, the damper force as an input);
//! - [`discretize`]: zero-order-hold discretisation and Van Loan's process-noise integral;
//! - `riccati`: the discrete algebraic Riccati equation by the structured doubling algorithm;
//! - `kalman`: the filter design the controller's `KalmanTable` is filled from;
//! - `inertial`: the filter that takes the body accelerometer as its input (with a bias state),
//!   the controller's `InertialTable`.
//!
//! Bad input is a [`crate::ModelError`] naming the field. The stationary covariances of the
//! linear system are [`crate::state_space::lyapunov_covariance`].

mod discretize;
mod inertial;
mod kalman;
mod riccati;

pub use discretize::{Discretized, discretize, discretize_n};
pub use inertial::{InertialDesign, InertialNoise, Matrix6, Vector6, design_inertial};
pub use kalman::{KalmanDesign, KalmanNoise, design_kalman};
pub use riccati::{
    RiccatiSolution, RiccatiStatus, filter_gain, solve_filter_dare, solve_filter_dare_n,
};
