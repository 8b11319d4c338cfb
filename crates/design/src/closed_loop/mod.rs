//! The closed loop as the car has it, and what it loses on the way from the design: the user's
//! [`Damper`] (table, CSV, parametric or ideal viscous, with its response time), the
//! [`Sensors`] (relative displacement, body accelerometer), the field's control laws
//! ([`Policy`]) at each level of realism ([`Execution`]), the product itself ([`ProductLaw`]),
//! the H2-optimal active limit ([`lqr`]), the passive reference of equal road holding
//! ([`PassiveCurve`]) and the [`loss_chain`] that puts them side by side.

mod corner_controller;
mod damper;
mod estimator;
mod law;
mod loss_chain;
pub mod lqr;
mod oracle;
mod passive;
mod plant;
mod policy;
mod product;
mod sensors;

pub use corner_controller::CornerController;
pub use damper::{
    Damper, DamperError, DamperKind, MAX_TABLE_POINTS, MR_DEFAULT_MODEL, MR_DEFAULT_RESPONSE_TIME_S,
};
pub use estimator::{Estimate, Estimator};
pub use law::{EstimateStats, Execution, LawReport, PolicyLaw};
pub use loss_chain::{
    LossChain, LossChainOptions, MIN_EFFECTIVE_RESPONSE_S, RunResult, command_smoothing_for,
    drive_weights, loss_chain, loss_chain_with_interrupt, product_config, product_estimator,
};
pub use oracle::{OracleCell, oracle_cells};
pub use passive::{PASSIVE_POINTS, PassiveCurve, PassiveMatch};
pub use plant::DamperPlant;
pub use policy::{Policy, Signals};
pub use product::ProductLaw;
pub use sensors::{Accelerometer, Gaussian, Reading, SensorSet, Sensors};
