//! The inertial estimator of the body velocity: a steady-state Kalman filter whose input is the
//! body accelerometer and whose measurement is the relative displacement, with the
//! accelerometer's bias as a state.
//!
//! Model (designed offline by `semiactive_quartercar::observer::design_inertial`, see there and
//! `docs/model.md` §10.5 and §12): state `x = [zs, zs', zu, zu', zr, b]`, the sum of the two bodies'
//! equations of motion, which holds whatever force the damper gives,
//!
//! ```text
//! zs'' = a_m - b,   zu'' = -(ms / mu)(a_m - b) - (kt / mu)(zu - zr),
//! zr' = -a v zr + road noise,   b' = bias drift,   y = zs - zu
//! ```
//!
//! discretised at the controller's period with the measured acceleration `a_m` held. Each
//! sample: predict `x <- Ad x + Bd (a[k-1] + a[k]) / 2` (the trapezoidal mean of the last two
//! readings), then correct `x <- x + L (y - (x0 - x2))`. `Ad`, `Bd` and `L` depend on speed
//! through the road pole, so they are tabulated at [`INERTIAL_NODES`] speeds and the node nearest
//! the present speed is used.
//!
//! **Bias acquisition.** At power-on the bias is unknown, and the steady-state gain, designed for
//! a bias that drifts slowly, learns it slowly (time constant about 6 s: a 0.1 `m/s^2` offset
//! then costs a body-velocity error of the order of the whole signal for tens of seconds). So
//! each node carries [`INERTIAL_STAGES`] gains, designed for decreasing bias drifts: gain `k` is
//! used until the sample count since power-on reaches `stage_samples[k]`, the last one ever
//! after (a stepwise version of the time-varying Kalman gain that a large initial bias
//! covariance gives). Before that, for the first `prime_samples` samples after power-on, the
//! bias state is the running mean of the readings: exact for a car that stands at power-on, and
//! within `dv / T` (the body's velocity change over the window `T`) for one that is driving. A
//! large offset, such as gravity left in the signal, is so removed at once instead of by the
//! slow bias dynamics.

use super::speed_table::{check_speeds, model_step, nearest};
use crate::error::{ConfigError, check_range};

/// Number of speeds at which the inertial filter is tabulated.
pub const INERTIAL_NODES: usize = super::KALMAN_NODES;

/// Number of gains per node: the acquisition stages, then the steady-state gain.
pub const INERTIAL_STAGES: usize = 3;

/// One tabulated filter: discrete model and steady-state gain at one speed.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct InertialNode {
    /// State transition `Ad` (row-major), sample period `1 / fs`.
    pub ad: [[f32; 6]; 6],
    /// Input column `Bd` for the measured acceleration `m/s^2` held over one period.
    pub bd: [f32; 6],
    /// Filter gains `L` (`x += L (y - C x)`, `C = [1, 0, -1, 0, 0, 0]`) `1/m`, one per stage:
    /// the acquisition gains first, the steady-state gain last.
    pub gains: [[f32; 6]; INERTIAL_STAGES],
}

/// The inertial filter tabulated over speed.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct InertialTable {
    /// Speeds of the nodes `m/s`, strictly increasing (all zero: no table, see
    /// [`InertialTable::is_unset`]).
    pub speeds: [f32; INERTIAL_NODES],
    /// Samples after power-on over which the bias is primed with the readings' mean.
    #[cfg_attr(feature = "serde", serde(default))]
    pub prime_samples: u32,
    /// Sample count since power-on at which each acquisition stage ends (non-decreasing).
    pub stage_samples: [u32; INERTIAL_STAGES - 1],
    /// The filter at each speed.
    pub nodes: [InertialNode; INERTIAL_NODES],
}

/// The filter's memory.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct InertialState {
    x: [f32; 6],
    last_accel: f32,
    primed: bool,
    samples: u32,
}

impl InertialState {
    /// The present estimate `[zs, zs', zu, zu', zr, b]` (m, m/s, m/s^2).
    pub const fn estimate(&self) -> &[f32; 6] {
        &self.x
    }
    /// Estimated body velocity `zs'` `m/s`.
    pub const fn body_velocity(&self) -> f32 {
        self.x[1]
    }
    /// Estimated accelerometer bias `m/s^2`.
    pub const fn bias(&self) -> f32 {
        self.x[5]
    }
    /// Samples processed since power-on (saturating).
    pub const fn samples(&self) -> u32 {
        self.samples
    }
    /// Forget the motion (restarts at rest on the next sample); the bias and the sample count
    /// are kept, as the bias drifts slowly.
    pub fn reset(&mut self) {
        let (b, n) = (self.x[5], self.samples);
        *self = Self::default();
        self.x[5] = b;
        self.samples = n;
    }
}

impl InertialTable {
    /// No table: every value zero (the [`Default`]).
    pub const UNSET: Self = Self {
        speeds: [0.0; INERTIAL_NODES],
        prime_samples: 0,
        stage_samples: [0; INERTIAL_STAGES - 1],
        nodes: [InertialNode {
            ad: [[0.0; 6]; 6],
            bd: [0.0; 6],
            gains: [[0.0; 6]; INERTIAL_STAGES],
        }; INERTIAL_NODES],
    };

    /// `true` for [`InertialTable::UNSET`] (all speeds zero).
    pub fn is_unset(&self) -> bool {
        self.speeds.iter().all(|&v| v == 0.0)
    }

    /// Checks the table: speeds finite, `>= 0` and strictly increasing; every coefficient finite
    /// and within `+-1e9`; each node's `Ad` a sampled model (diagonal within `[0.5, 1.5]`: an
    /// unset or garbled table fails here); the stage ends non-decreasing.
    ///
    /// # Errors
    /// [`ConfigError`] naming `inertial.speeds`, `inertial.stage_samples` or `inertial.nodes`.
    pub fn validate(&self) -> Result<(), ConfigError> {
        check_speeds("inertial.speeds", &self.speeds)?;
        let ends = &self.stage_samples;
        if ends.iter().zip(ends.iter().skip(1)).any(|(a, b)| a > b) {
            return Err(ConfigError::OutOfRange { field: "inertial.stage_samples" });
        }
        for n in &self.nodes {
            let all = n.ad.iter().flatten().chain(n.bd.iter()).chain(n.gains.iter().flatten());
            for &x in all {
                check_range("inertial.nodes", x, -1.0e9, 1.0e9)?;
            }
            for d in n.ad.iter().enumerate().filter_map(|(i, r)| r.get(i)) {
                check_range("inertial.nodes", *d, 0.5, 1.5)?;
            }
        }
        Ok(())
    }

    /// The node whose speed is nearest `speed` `m/s` (the first one for NaN).
    pub fn node(&self, speed: f32) -> &InertialNode {
        nearest(&self.speeds, &self.nodes, speed).unwrap_or(&self.nodes[0])
    }

    /// One sample at `speed` `m/s` with the measured acceleration `accel` `m/s^2` and relative
    /// displacement `y` `m`: predict over the last period, correct with `y` (the nearest node's
    /// gain of the present acquisition stage); returns the body velocity `m/s`. The first sample
    /// (or the first after [`InertialState::reset`]) starts at rest with the travel `y` and
    /// returns 0. Non-finite input or a non-finite result resets the motion and returns 0.
    #[inline]
    pub fn update(&self, state: &mut InertialState, speed: f32, accel: f32, y: f32) -> f32 {
        let node = self.node(speed);
        let stage = self.stage_samples.iter().take_while(|&&n| state.samples >= n).count();
        let Some(gain) = node.gains.get(stage).or_else(|| node.gains.last()) else {
            return 0.0; // no gains at all: impossible, INERTIAL_STAGES >= 1
        };
        if !(accel.is_finite() && y.is_finite()) {
            state.reset();
            return 0.0;
        }
        let n = state.samples;
        state.samples = n.saturating_add(1);
        if n < self.prime_samples {
            // running mean of the readings: b += (a - b) / (n + 1)
            state.x[5] += (accel - state.x[5]) / (n as f32 + 1.0);
        }
        if !state.primed {
            state.x[0] = y;
            state.last_accel = accel;
            state.primed = true;
            return 0.0;
        }
        let u = 0.5 * (state.last_accel + accel);
        state.last_accel = accel;
        let Some(mut next) = model_step(&node.ad, &node.bd, &state.x, u) else {
            *state = InertialState { samples: state.samples, ..InertialState::default() };
            return 0.0;
        };
        let innovation = y - (next[0] - next[2]);
        let mut finite = true;
        for (xi, &li) in next.iter_mut().zip(gain.iter()) {
            *xi += li * innovation;
            finite &= xi.is_finite();
        }
        if n < self.prime_samples {
            next[5] = state.x[5];
        }
        if finite {
            state.x = next;
            state.x[1]
        } else {
            *state = InertialState { samples: state.samples, ..InertialState::default() };
            0.0
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A hand-made two-state filter in the first slots: `zs' += T a`, `zs += T zs'`, with a
    /// gain that pulls `zs` to `y`.
    fn table() -> InertialTable {
        let t = 1.0e-3;
        let mut node = InertialNode::default();
        for i in 0..6 {
            node.ad[i][i] = 1.0;
        }
        node.ad[0][1] = t;
        node.ad[1][5] = -t;
        node.bd[1] = t;
        node.gains = [[0.5, 5.0, 0.0, 0.0, 0.0, -1.0]; INERTIAL_STAGES];
        // stage 0 pulls nothing (a pure integrator) for 10 samples
        node.gains[0] = [0.0; 6];
        let mut tab = InertialTable {
            speeds: [0.0; INERTIAL_NODES],
            prime_samples: 0,
            stage_samples: [10, 10],
            nodes: [node; INERTIAL_NODES],
        };
        for (k, v) in tab.speeds.iter_mut().enumerate() {
            *v = 5.0 * k as f32;
        }
        tab
    }

    #[test]
    fn integrates_the_acceleration_and_is_checked() {
        let tab = table();
        assert!(tab.validate().is_ok());
        assert!(InertialTable::UNSET.is_unset());
        assert_eq!(InertialTable::UNSET.validate().unwrap_err().field(), "inertial.speeds");
        let mut s = InertialState::default();
        assert_eq!(tab.update(&mut s, 12.0, 1.0, 0.0), 0.0);
        // constant 1 m/s^2 with the travel following zs = t^2 / 2: the velocity is t
        let mut v = 0.0;
        for k in 1..=1000 {
            let t = k as f32 * 1.0e-3;
            v = tab.update(&mut s, 12.0, 1.0, 0.5 * t * t);
            if k == 9 {
                // the pure integrator of stage 0: exactly the trapezoidal sum
                assert!((v - 9.0e-3).abs() < 1e-6, "{v}");
            }
        }
        assert!((v - 1.0).abs() < 1e-3, "{v}");
        assert_eq!(s.samples(), 1001);
        assert_eq!(tab.update(&mut s, 12.0, f32::NAN, 0.1), 0.0);
        let mut bad = tab;
        bad.nodes[3].ad[2][2] = 0.0;
        assert_eq!(bad.validate().unwrap_err().field(), "inertial.nodes");
        let mut bad = tab;
        bad.nodes[3].gains[1][1] = f32::INFINITY;
        assert_eq!(bad.validate().unwrap_err().field(), "inertial.nodes");
        let mut bad = tab;
        bad.stage_samples = [11, 10];
        assert_eq!(bad.validate().unwrap_err().field(), "inertial.stage_samples");
    }

    #[test]
    fn the_bias_is_primed_with_the_mean_reading() {
        let mut tab = table();
        tab.prime_samples = 4;
        let mut s = InertialState::default();
        for (k, a) in [9.0_f32, 10.0, 11.0, 10.0, 50.0].iter().enumerate() {
            tab.update(&mut s, 12.0, *a, 0.0);
            if k == 3 {
                assert_eq!(s.bias(), 10.0);
            }
        }
        // after the window the filter's own update takes over (zero innovation here: unchanged)
        assert!((s.bias() - 10.0).abs() < 1e-3, "{}", s.bias());
    }

    #[test]
    fn reset_keeps_the_bias() {
        let mut s = InertialState {
            x: [1.0, 2.0, 3.0, 4.0, 5.0, 0.25],
            last_accel: 1.0,
            primed: true,
            samples: 7,
        };
        s.reset();
        assert_eq!(s.estimate(), &[0.0, 0.0, 0.0, 0.0, 0.0, 0.25]);
        assert_eq!((s.bias(), s.samples()), (0.25, 7));
    }
}
