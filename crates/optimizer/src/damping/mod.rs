//! The paper's damping optimisation (Turnip & Hong, section 4): for each road and each band of
//! road excitation frequency, the coefficients `(c1, c2)` of the modified skyhook law
//! `u = c1 (zs' - zu') + c2 zs'` that minimise a band variance (body acceleration for comfort,
//! dynamic tyre load for road holding) under the force, rattle-space and tyre-deflection
//! constraints (23)-(26), over the box `[0, c_max]^2`; and the schedule that gathers them.
//!
//! - [`BandProblem`]: the nonlinear program of one band (exact gradients from the quarter-car
//!   crate, one model evaluation per point);
//! - [`BandOptimizer`] / [`optimize_band`]: its global solution by a grid-seeded multi-start SQP;
//! - [`DampingSettings`], [`BandPolicy`], [`RmsScope`], [`DampingConstraint`]: every choice the
//!   paper leaves open, with documented defaults.

mod band_optimizer;
mod constraint;
mod error;
mod problem;
mod result;
mod settings;

pub use band_optimizer::{BandOptimizer, MARGIN_TOL, optimize_band};
pub use constraint::{ConstraintSet, DampingConstraint};
pub use error::DampingError;
pub use problem::{BandProblem, Measurement};
pub use result::{BandOptimum, BandStatus, BoundSide, ConstraintReport};
pub use settings::{BandPolicy, DampingSettings, RmsScope};
