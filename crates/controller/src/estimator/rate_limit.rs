//! A slew-rate limiter: the output follows its target by at most `max_step` per sample, so a
//! change of scheduled damping coefficient does not make the force jump.

use crate::error::{ConfigError, check_positive};

/// The largest change per sample.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct RateLimiter {
    max_step: f32,
}

/// The limiter's present output.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct RateLimiterState {
    value: f32,
    primed: bool,
}

impl RateLimiterState {
    /// The present output.
    pub const fn value(&self) -> f32 {
        self.value
    }
}

impl RateLimiter {
    /// A limiter of `rate` units per second at sample rate `sample_rate_hz`
    /// (`max_step = rate / fs`).
    ///
    /// # Errors
    /// [`ConfigError`] naming `field` (the rate) or `sample_rate_hz`.
    pub fn new(field: &'static str, rate: f32, sample_rate_hz: f32) -> Result<Self, ConfigError> {
        let fs = check_positive("sample_rate_hz", sample_rate_hz)?;
        let r = check_positive(field, rate)?;
        Ok(Self { max_step: r / fs })
    }

    /// Moves toward `target` by at most the step; the first call jumps to the target. A
    /// non-finite target holds the output. Returns `(value, limited)`.
    #[inline]
    pub fn update(&self, state: &mut RateLimiterState, target: f32) -> (f32, bool) {
        if !target.is_finite() {
            return (state.value, true);
        }
        if !state.primed {
            state.value = target;
            state.primed = true;
            return (target, false);
        }
        let delta = target - state.value;
        let step = delta.clamp(-self.max_step, self.max_step);
        state.value += step;
        (state.value, step != delta)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn limits_the_slew() {
        let r = RateLimiter::new("rate", 1000.0, 1000.0).unwrap();
        let mut s = RateLimiterState::default();
        assert_eq!(r.update(&mut s, 100.0), (100.0, false));
        assert_eq!(r.update(&mut s, 110.0), (101.0, true));
        for _ in 0..8 {
            r.update(&mut s, 110.0);
        }
        assert_eq!(s.value(), 109.0);
        assert_eq!(r.update(&mut s, 110.0), (110.0, false));
        assert_eq!(r.update(&mut s, 110.0), (110.0, false));
        assert_eq!(r.update(&mut s, 0.0), (109.0, true));
        assert_eq!(r.update(&mut s, f32::NAN), (109.0, true));
        assert_eq!(
            RateLimiter::new("damping_rate", -1.0, 1.0).unwrap_err().field(),
            "damping_rate"
        );
    }
}
