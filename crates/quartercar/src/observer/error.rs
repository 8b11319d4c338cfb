//! Errors of the observer design: invalid inputs, each naming its field.

use thiserror::Error;

/// An invalid input to an observer-design or covariance computation.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum ObserverError {
    /// A parameter is not positive and finite.
    #[error("{field} must be positive and finite, got {value}")]
    NonPositive {
        /// The parameter's name, e.g. `"sample_rate_hz"`.
        field: &'static str,
        /// The value that was given.
        value: f64,
    },
    /// A parameter is negative or not finite.
    #[error("{field} must be finite and >= 0, got {value}")]
    Negative {
        /// The parameter's name, e.g. `"c1"`.
        field: &'static str,
        /// The value that was given.
        value: f64,
    },
    /// `c1 = c2 = 0`: the masses are undamped and the stationary covariance does not exist.
    #[error("c1 = c2 = 0 leaves the suspension undamped: the stationary covariance is infinite")]
    Undamped,
    /// A linear solve failed (a singular system; should not happen for valid inputs).
    #[error("singular linear system in {what}")]
    Singular {
        /// Which solve failed.
        what: &'static str,
    },
}

pub(crate) fn positive(field: &'static str, value: f64) -> Result<f64, ObserverError> {
    if value.is_finite() && value > 0.0 {
        Ok(value)
    } else {
        Err(ObserverError::NonPositive { field, value })
    }
}

pub(crate) fn non_negative(field: &'static str, value: f64) -> Result<f64, ObserverError> {
    if value.is_finite() && value >= 0.0 {
        Ok(value)
    } else {
        Err(ObserverError::Negative { field, value })
    }
}
