//! The estimators of the product's controller, run on their own for the loss chain's rung (e):
//! the Kalman filter on the relative displacement and, with a body accelerometer, the inertial
//! filter (`semiactive_controller::estimator::InertialTable`) or the complementary fusion
//! (`semiactive_controller::estimator::AccelFusion`), exactly as `semiactive_controller::step`
//! runs them.

use semiactive_controller::estimator::{
    AccelFusion, AccelFusionState, InertialState, InertialTable, KalmanState, KalmanTable,
};
use semiactive_controller::{AccelEstimator, AccelReference};

use super::sensors::Reading;

/// What the estimators give.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Estimate {
    /// The Kalman state `[zs, zs', zu, zu', zr]` (m, m/s), with the body velocity replaced by
    /// the fused one when an accelerometer is read.
    pub x: [f64; 5],
    /// Relative velocity `zs' - zu'` `m/s` (the Kalman filter's).
    pub rel_velocity: f64,
    /// The accelerometer's reading less the estimated bias `m/s^2`, if read.
    pub body_accel: Option<f64>,
}

/// The estimators and their state.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Estimator {
    kalman: KalmanTable,
    fusion: AccelFusion,
    reference: AccelReference,
    accel: AccelEstimator,
    inertial: InertialTable,
    k: KalmanState,
    f: AccelFusionState,
    i: InertialState,
}

impl Estimator {
    /// The estimators with the given tables and the complementary fusion, at rest.
    pub fn new(kalman: KalmanTable, fusion: AccelFusion, reference: AccelReference) -> Self {
        Self {
            kalman,
            fusion,
            reference,
            accel: AccelEstimator::Complementary,
            inertial: InertialTable::UNSET,
            k: KalmanState::default(),
            f: AccelFusionState::default(),
            i: InertialState::default(),
        }
    }

    /// These estimators with the inertial filter `inertial` for the accelerometer.
    #[must_use]
    pub fn with_inertial(mut self, inertial: InertialTable) -> Self {
        self.accel = AccelEstimator::Inertial;
        self.inertial = inertial;
        self
    }

    /// The measurement update with `reading` at `speed` `m/s`.
    pub fn correct(&mut self, reading: &Reading, speed: f64) -> Estimate {
        let node = self.kalman.node(speed as f32);
        KalmanTable::correct(node, &mut self.k, reading.rel_displacement as f32);
        let kx = *self.k.estimate();
        let mut x = kx.map(f64::from);
        let kalman_rel = f64::from(self.k.relative_velocity());
        let mut accel = None;
        if let Some(a) = reading.body_accel {
            let (v, bias) = match self.accel {
                AccelEstimator::Inertial => {
                    let y = reading.rel_displacement as f32;
                    let v = self.inertial.update(&mut self.i, speed as f32, a as f32, y);
                    (v, self.i.bias())
                }
                AccelEstimator::Complementary => {
                    let reference = match self.reference {
                        AccelReference::Kalman => self.k.body_velocity(),
                        AccelReference::Zero => 0.0,
                    };
                    (self.fusion.update(&mut self.f, a as f32, reference), self.f.bias())
                }
            };
            x[1] = f64::from(v);
            // keep the Kalman's relative velocity: the wheel velocity follows the fused body one
            x[3] = x[1] - kalman_rel;
            accel = Some(a - f64::from(bias));
        }
        Estimate { x, rel_velocity: kalman_rel, body_accel: accel }
    }

    /// The time update with the force `force` `N` held over the next sample.
    pub fn predict(&mut self, speed: f64, force: f64) {
        let node = self.kalman.node(speed as f32);
        KalmanTable::predict(node, &mut self.k, force as f32);
    }
}
