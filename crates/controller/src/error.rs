//! The configuration error of the controller: a `Copy` enum naming the offending field.

use core::fmt;

/// An invalid controller configuration value. Every variant names the field it is about, so that
/// the message says what to fix. It is `Copy` and allocation-free so that `no_std` code can keep it.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ConfigError {
    /// A value is NaN or infinite.
    NonFinite {
        /// The field's name, e.g. `"sample_rate_hz"`.
        field: &'static str,
    },
    /// A value lies outside its documented range (e.g. a negative damping coefficient).
    OutOfRange {
        /// The field's name.
        field: &'static str,
    },
    /// A grid that must be strictly increasing is not.
    NotIncreasing {
        /// The field's name, e.g. `"damper.velocities"`.
        field: &'static str,
    },
    /// A table that must be monotone (non-decreasing) along an axis is not.
    NotMonotone {
        /// The field's name, e.g. `"damper.forces"`.
        field: &'static str,
    },
}

impl ConfigError {
    /// The name of the offending field.
    pub const fn field(&self) -> &'static str {
        match *self {
            Self::NonFinite { field }
            | Self::OutOfRange { field }
            | Self::NotIncreasing { field }
            | Self::NotMonotone { field } => field,
        }
    }
}

impl fmt::Display for ConfigError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match *self {
            Self::NonFinite { field } => write!(f, "{field} must be finite"),
            Self::OutOfRange { field } => write!(f, "{field} is outside its allowed range"),
            Self::NotIncreasing { field } => write!(f, "{field} must be strictly increasing"),
            Self::NotMonotone { field } => write!(f, "{field} must be non-decreasing"),
        }
    }
}

impl core::error::Error for ConfigError {}

/// `Ok(value)` if `value` is finite and `lo <= value <= hi`, else the matching error for `field`.
pub(crate) fn check_range(
    field: &'static str,
    value: f32,
    lo: f32,
    hi: f32,
) -> Result<f32, ConfigError> {
    if !value.is_finite() {
        Err(ConfigError::NonFinite { field })
    } else if value < lo || value > hi {
        Err(ConfigError::OutOfRange { field })
    } else {
        Ok(value)
    }
}

/// `Ok(value)` if `value` is finite and strictly positive.
pub(crate) fn check_positive(field: &'static str, value: f32) -> Result<f32, ConfigError> {
    if !value.is_finite() {
        Err(ConfigError::NonFinite { field })
    } else if value <= 0.0 {
        Err(ConfigError::OutOfRange { field })
    } else {
        Ok(value)
    }
}

/// `Ok(())` if every value is finite and the sequence is strictly increasing.
pub(crate) fn check_increasing(field: &'static str, values: &[f32]) -> Result<(), ConfigError> {
    let mut prev = f32::NEG_INFINITY;
    for &v in values {
        if !v.is_finite() {
            return Err(ConfigError::NonFinite { field });
        }
        if v <= prev {
            return Err(ConfigError::NotIncreasing { field });
        }
        prev = v;
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn messages_name_the_field() {
        let e = ConfigError::OutOfRange { field: "c_min" };
        assert_eq!(e.field(), "c_min");
        assert!(e.to_string().contains("c_min"));
        assert_eq!(
            check_range("x", f32::NAN, 0.0, 1.0),
            Err(ConfigError::NonFinite { field: "x" })
        );
        assert_eq!(check_positive("y", 0.0), Err(ConfigError::OutOfRange { field: "y" }));
        assert!(check_increasing("g", &[0.0, 1.0, 1.0]).is_err());
        assert!(check_increasing("g", &[0.0, 1.0, 2.0]).is_ok());
    }
}
