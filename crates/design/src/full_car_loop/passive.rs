//! The full car's passive reference: linear dampers (`c2 = 0`), `c_front` at both front corners
//! and `c_rear` at both rear ones, each log-spaced over a range (a grid), the seat acceleration
//! and road holding of each exact ([`full_car_variances`]), and the passive dampers of EQUAL road
//! holding for a run.

use semiactive_quartercar::full_car::{FullCar, TrackCoherence, full_car_variances};
use semiactive_quartercar::{Damping, ModelError, Road};

/// Points of the passive grid per axle (log-spaced): 40 x 40 dampers.
pub const FULL_CAR_PASSIVE_POINTS: usize = 40;

/// One passive damper's exact RMS values.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FullCarPassivePoint {
    /// The coefficient at the front corners `Ns/m`.
    pub c_front: f64,
    /// The coefficient at the rear corners `Ns/m`.
    pub c_rear: f64,
    /// RMS seat acceleration `m/s^2`.
    pub seat_accel: f64,
    /// Road holding: `sqrt(mean_i load_i^2)` over the corners `-`.
    pub road_holding: f64,
    /// `true` (in a match) if no passive damper of the range holds the road as well as asked:
    /// the point is then the passive damper of best road holding.
    pub beyond: bool,
}

/// The passive grid of a full car on one road.
#[derive(Debug, Clone, PartialEq)]
pub struct FullCarPassiveCurve {
    /// The points, `c_rear` fastest.
    pub points: Vec<FullCarPassivePoint>,
}

impl FullCarPassiveCurve {
    /// The grid for `car` on `road` at `speed` `m/s`, `c_front` and `c_rear` each log-spaced over
    /// `[c_lo, c_hi]` `Ns/m`.
    ///
    /// # Errors
    /// [`ModelError`] for a bad speed or range, or an unstable car.
    pub fn new(
        car: &FullCar,
        road: &Road,
        speed: f64,
        coherence: TrackCoherence,
        (c_lo, c_hi): (f64, f64),
    ) -> Result<Self, ModelError> {
        if !(c_lo.is_finite() && c_lo > 0.0) {
            return Err(ModelError::NonPositiveParameter { field: "c_lo", value: c_lo });
        }
        if !(c_hi.is_finite() && c_hi > c_lo) {
            return Err(ModelError::NonPositiveParameter { field: "c_hi", value: c_hi });
        }
        let (lo, hi) = (c_lo, c_hi);
        let n = FULL_CAR_PASSIVE_POINTS;
        let at = |j: usize| lo * (hi / lo).powf(j as f64 / (n - 1) as f64);
        let mut points = Vec::with_capacity(n * n);
        for i in 0..n {
            for j in 0..n {
                let (c_front, c_rear) = (at(i), at(j));
                let (f, r) = (Damping::new(c_front, 0.0)?, Damping::new(c_rear, 0.0)?);
                let v = full_car_variances(car, &[f, f, r, r], road, coherence, speed)?;
                points.push(FullCarPassivePoint {
                    c_front,
                    c_rear,
                    seat_accel: v.seat_accel.sqrt(),
                    road_holding: (v.dynamic_load.iter().sum::<f64>() / 4.0).sqrt(),
                    beyond: false,
                });
            }
        }
        Ok(Self { points })
    }

    /// The most comfortable passive damper whose road holding is at most `road_holding` (the
    /// best road holding's, marked `beyond`, if none is).
    pub fn equal_road_holding(&self, road_holding: f64) -> FullCarPassivePoint {
        let ok = self.points.iter().filter(|p| p.road_holding <= road_holding);
        match ok.min_by(|a, b| a.seat_accel.total_cmp(&b.seat_accel)) {
            Some(p) => *p,
            None => {
                let best =
                    self.points.iter().min_by(|a, b| a.road_holding.total_cmp(&b.road_holding));
                // the curve has FULL_CAR_PASSIVE_POINTS > 0 points
                FullCarPassivePoint { beyond: true, ..*best.unwrap_or(&self.points[0]) }
            }
        }
    }

    /// The most comfortable passive damper of the range.
    pub fn most_comfortable(&self) -> FullCarPassivePoint {
        *self
            .points
            .iter()
            .min_by(|a, b| a.seat_accel.total_cmp(&b.seat_accel))
            .unwrap_or(&self.points[0])
    }

    /// The passive damper of best road holding.
    pub fn best_road_holding(&self) -> FullCarPassivePoint {
        *self
            .points
            .iter()
            .min_by(|a, b| a.road_holding.total_cmp(&b.road_holding))
            .unwrap_or(&self.points[0])
    }
}
