//! Time-domain simulation of the quarter car with a damper force given by a control law.
//!
//! - [`RoadProfile`]: a piecewise schedule of road segments (class, speed, duration and an
//!   optional periodic feature);
//! - [`RoadGenerator`]: the road displacement from the shaping filter, by the exact
//!   discretisation of its Ornstein-Uhlenbeck process, seeded and reproducible;
//! - [`ForceLaw`]: the damper force as a function of the simulated state (closures work);
//! - [`simulate`]: fixed-step RK4 integration, with the force law evaluated at every stage
//!   ([`ForceSampling::Continuous`]) or sample-and-hold at a controller rate
//!   ([`ForceSampling::SampleAndHold`]); returns decimated time traces of the six outputs, the
//!   road, the force and the law's reports, and mean squares over the whole run.

mod error;
mod force_law;
mod integrator;
mod profile;
mod road_generator;
mod run;

pub use error::SimulationError;
pub use force_law::{ForceLaw, LinearDamper};
pub use integrator::{CarState, derivative};
pub use profile::{Harmonic, RoadProfile, RoadSegment};
pub use road_generator::RoadGenerator;
pub use run::{
    ForceSampling, INTERRUPT_POLL_STEPS, MAX_RECORDED, MAX_STEPS, SimState, SimulationOptions,
    SimulationResult, Trace, batch_rms_relative_error, hold_steps, simulate,
    simulate_with_interrupt,
};
