//! The update of the steady-state Kalman filter that estimates the body's absolute velocity.
//!
//! Model (designed offline, e.g. by `semiactive_quartercar::observer`): the quarter car without
//! its controllable damper, plus the road's shaping filter, state
//! `x = [zs, zs', zu, zu', zr]` (m, m/s), discretised at the controller's sample period with the
//! damper force `u` `N` (acting `-u` on the body, `+u` on the wheel) held constant over a sample:
//!
//! ```text
//! x[k+1] = Ad x[k] + Bd u[k] + w[k],      y[k] = zs[k] - zu[k] + v[k]
//! ```
//!
//! Each sample: correct `x <- x + L (y - (x0 - x2))` with the stored filter gain `L`, read the
//! estimate, then predict `x <- Ad x + Bd u` with the force actually commanded. `Ad`, `Bd` and `L`
//! depend on speed through the road pole `-a v`, so they are tabulated at [`KALMAN_NODES`]
//! speeds and the node nearest the present speed is used.

use super::speed_table::{check_speeds, model_step, nearest};
use crate::error::{ConfigError, check_range};

/// Number of speeds at which the Kalman filter is tabulated.
pub const KALMAN_NODES: usize = 8;

/// One tabulated filter: discrete model and steady-state filter gain at one speed.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct KalmanNode {
    /// State transition `Ad` (row-major), sample period `1 / fs`.
    pub ad: [[f32; 5]; 5],
    /// Input column `Bd` for the damper force `N`.
    pub bd: [f32; 5],
    /// Filter gain `L` (measurement update `x += L (y - C x)`, `C = [1, 0, -1, 0, 0]`) `1/m`.
    pub gain: [f32; 5],
}

/// The filter tabulated over speed.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct KalmanTable {
    /// Speeds of the nodes `m/s`, strictly increasing.
    pub speeds: [f32; KALMAN_NODES],
    /// The filter at each speed.
    pub nodes: [KalmanNode; KALMAN_NODES],
}

/// The filter's state estimate.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct KalmanState {
    x: [f32; 5],
}

impl KalmanState {
    /// The current estimate `[zs, zs', zu, zu', zr]`.
    pub const fn estimate(&self) -> &[f32; 5] {
        &self.x
    }
    /// Estimated body velocity `zs'` `m/s`.
    pub const fn body_velocity(&self) -> f32 {
        self.x[1]
    }
    /// Estimated relative velocity `zs' - zu'` `m/s`.
    pub const fn relative_velocity(&self) -> f32 {
        self.x[1] - self.x[3]
    }
    /// Back to the zero (equilibrium) estimate.
    pub fn reset(&mut self) {
        *self = Self::default();
    }
}

impl KalmanTable {
    /// Checks the table: speeds finite, `>= 0` and strictly increasing; every coefficient finite.
    ///
    /// # Errors
    /// [`ConfigError`] naming `kalman.speeds` or `kalman.nodes`.
    pub fn validate(&self) -> Result<(), ConfigError> {
        check_speeds("kalman.speeds", &self.speeds)?;
        for n in &self.nodes {
            let all = n.ad.iter().flatten().chain(n.bd.iter()).chain(n.gain.iter());
            for &x in all {
                check_range("kalman.nodes", x, -1.0e9, 1.0e9)?;
            }
        }
        Ok(())
    }

    /// The node whose speed is nearest `speed` `m/s` (the first one for NaN).
    pub fn node(&self, speed: f32) -> &KalmanNode {
        nearest(&self.speeds, &self.nodes, speed).unwrap_or(&self.nodes[0])
    }

    /// Measurement update with the relative displacement `y` `m`; returns the innovation `m`.
    #[inline]
    pub fn correct(node: &KalmanNode, state: &mut KalmanState, y: f32) -> f32 {
        let x = &mut state.x;
        let innovation = y - (x[0] - x[2]);
        for (xi, &li) in x.iter_mut().zip(node.gain.iter()) {
            *xi += li * innovation;
        }
        innovation
    }

    /// Time update with the damper force `u` `N` held over the next sample. A non-finite result
    /// (impossible for finite inputs and a validated table, but cheap to rule out) resets the
    /// estimate.
    #[inline]
    pub fn predict(node: &KalmanNode, state: &mut KalmanState, u: f32) {
        state.x = model_step(&node.ad, &node.bd, &state.x, u).unwrap_or([0.0; 5]);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn table() -> KalmanTable {
        let mut nodes = [KalmanNode::default(); KALMAN_NODES];
        for (k, n) in nodes.iter_mut().enumerate() {
            for i in 0..5 {
                n.ad[i][i] = 1.0;
            }
            n.gain = [k as f32, 0.0, 0.0, 0.0, 0.0];
        }
        KalmanTable { speeds: [0.0, 5.0, 10.0, 15.0, 20.0, 25.0, 30.0, 40.0], nodes }
    }

    #[test]
    fn nearest_node_and_update() {
        let t = table();
        assert!(t.validate().is_ok());
        assert_eq!(t.node(12.6).gain[0], 3.0);
        assert_eq!(t.node(-4.0).gain[0], 0.0);
        assert_eq!(t.node(1e9).gain[0], 7.0);
        assert_eq!(t.node(f32::NAN).gain[0], 0.0);
        let mut s = KalmanState::default();
        let n = t.node(5.0);
        assert_eq!(KalmanTable::correct(n, &mut s, 0.5), 0.5);
        assert_eq!(s.estimate()[0], 0.5);
        KalmanTable::predict(n, &mut s, 1.0);
        assert_eq!(s.estimate()[0], 0.5);
        let mut bad = t;
        bad.nodes[2].ad[1][1] = f32::NAN;
        assert_eq!(bad.validate().unwrap_err().field(), "kalman.nodes");
        let mut bad = t;
        bad.speeds[3] = 1.0;
        assert_eq!(bad.validate().unwrap_err().field(), "kalman.speeds");
    }
}
