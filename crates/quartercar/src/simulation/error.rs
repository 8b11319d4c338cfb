//! Errors of the time-domain simulation: invalid inputs, each naming its field.

use thiserror::Error;

/// An invalid input to the simulation.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum SimulationError {
    /// A parameter is not positive and finite.
    #[error("{field} must be positive and finite, got {value:?}")]
    NonPositive {
        /// The parameter's name, e.g. `"dt"` or `"segments[2].speed"`.
        field: &'static str,
        /// The value that was given.
        value: f64,
    },
    /// A parameter is negative or not finite.
    #[error("{field} must be finite and >= 0, got {value:?}")]
    Negative {
        /// The parameter's name.
        field: &'static str,
        /// The value that was given.
        value: f64,
    },
    /// The road profile has no segment.
    #[error("the road profile has no segment")]
    EmptyProfile,
    /// The controller period is not a whole number of integration steps.
    #[error("the controller period 1/{rate_hz:?} s is not a whole multiple of dt = {dt:?} s")]
    IncommensurateRate {
        /// The controller rate `Hz`.
        rate_hz: f64,
        /// The integration step `s`.
        dt: f64,
    },
    /// The run would take more integration steps, or record more samples, than
    /// [`MAX_STEPS`](crate::simulation::MAX_STEPS) / [`MAX_RECORDED`](crate::simulation::MAX_RECORDED)
    /// (a duration far too long for `dt`, or a `dt` far too small).
    #[error("{what}: {count:?} exceeds the limit of {limit:?} (duration / dt too large)")]
    TooLong {
        /// `"integration steps"` or `"recorded samples"`.
        what: &'static str,
        /// How many the run would need.
        count: f64,
        /// The limit.
        limit: f64,
    },
    /// The run is no longer than its warm-up: no sample would enter the statistics.
    #[error("the run ({duration:?} s) must be longer than warm_up = {warm_up:?} s")]
    NoSamples {
        /// Length of the road profile `s`.
        duration: f64,
        /// The warm-up `s`.
        warm_up: f64,
    },
    /// A periodic road feature excites the car at or above the Nyquist frequency `1 / (2 dt)`
    /// of the integration step, where it would vanish or alias.
    #[error(
        "segments[{segment}].harmonic.wavelength = {wavelength:?} m gives {frequency_hz:?} Hz at \
         {speed:?} m/s, at or above the Nyquist frequency {nyquist_hz:?} Hz of dt (use a longer \
         wavelength or a smaller dt)"
    )]
    AboveNyquist {
        /// Index of the segment.
        segment: usize,
        /// The wavelength `m`.
        wavelength: f64,
        /// The segment's speed `m/s`.
        speed: f64,
        /// `speed / wavelength` `Hz`.
        frequency_hz: f64,
        /// `1 / (2 dt)` `Hz`.
        nyquist_hz: f64,
    },
    /// The caller asked the run to stop.
    #[error("interrupted")]
    Interrupted,
    /// The force law returned a non-finite force.
    #[error("the force law returned a non-finite force ({value:?}) at t = {t:?} s")]
    NonFiniteForce {
        /// The simulated time `s`.
        t: f64,
        /// The value returned.
        value: f64,
    },
    /// The state became infinite or NaN (an unstable closed loop).
    #[error("the state is not finite at t = {t:?} s (the closed loop diverged)")]
    Diverged {
        /// The simulated time `s`.
        t: f64,
    },
}

pub(crate) fn positive(field: &'static str, value: f64) -> Result<f64, SimulationError> {
    if value.is_finite() && value > 0.0 {
        Ok(value)
    } else {
        Err(SimulationError::NonPositive { field, value })
    }
}

pub(crate) fn non_negative(field: &'static str, value: f64) -> Result<f64, SimulationError> {
    if value.is_finite() && value >= 0.0 {
        Ok(value)
    } else {
        Err(SimulationError::Negative { field, value })
    }
}
