//! # semiactive
//!
//! Road-adaptive semi-active suspension control, after Turnip & Hong (road-frequency based
//! optimisation of damping coefficients).
//!
//! This facade re-exports the three parts of the project:
//!
//! - [`quartercar`]: the quarter-car model, road spectra, transfer functions, analytic variances
//!   (full band and per frequency band) with exact gradients, frequency responses and time-domain
//!   simulation;
//! - [`optimizer`]: the hand-written SQP solver and the paper's damping problem and schedule;
//! - [`controller`]: the `no_std` scheduled skyhook controller for the embedded target;
//! - [`controller_design`]: the offline (std) design of the controller's configuration from the
//!   quarter-car model, and the force laws that put it into the simulation.

pub use semiactive_controller as controller;
pub use semiactive_optimizer as optimizer;
pub use semiactive_quartercar as quartercar;

pub mod controller_design;
