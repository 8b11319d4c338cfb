//! The online estimators: what the controller infers from the measured relative displacement,
//! the optional body accelerometer and the vehicle speed.
//!
//! Each one is a configuration type (coefficients, validated on construction, `Copy`) and a state
//! type (fixed size, `Default`), after quartiq/idsp, so one configuration can serve several
//! wheels and be swapped without touching the state.

mod accel_fusion;
mod band;
mod biquad;
mod differentiator;
mod inertial;
mod kalman;
mod rate_limit;
mod road_class;
mod selector;
mod speed_table;

pub use accel_fusion::{AccelFusion, AccelFusionState};
pub use band::{BandDetector, BandDetectorState};
pub use biquad::{Biquad, BiquadState};
pub use differentiator::{Differentiator, DifferentiatorState};
pub use inertial::{INERTIAL_NODES, INERTIAL_STAGES, InertialNode, InertialState, InertialTable};
pub use kalman::{KALMAN_NODES, KalmanNode, KalmanState, KalmanTable};
pub use rate_limit::{RateLimiter, RateLimiterState};
pub use road_class::{RMS_SPEED_NODES, RoadClassifier, RoadClassifierState, RoadRmsTable};
pub use selector::Selector;
