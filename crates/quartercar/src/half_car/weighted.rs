//! The ISO 2631-1 weighted seat acceleration `a_w` of the half car, exactly with the delay.
//!
//! The weighting's sections are appended to the seat acceleration, itself a linear function of
//! the half car's state without a direct noise input (`state_space::weighted_augmented`): the
//! augmented system (10 + 2 per section states) keeps the form
//! `x' = A x + B_f w(t) + B_r w(t - tau)`, so §14.2's exact delayed covariance applies unchanged
//! (`docs/model.md` §14.5).

use nalgebra::{DMatrix, DVector};

use super::plant::{HALF_CAR_STATES, HalfCarOutput, HalfCarPlant};
use super::vehicle::HalfCar;
use crate::comfort::Weighting;
use crate::damping::Damping;
use crate::error::ModelError;
use crate::error::positive;
use crate::road::Road;
use crate::state_space::{DelayedCovariance, weighted_augmented};

/// The variance of the seat's vertical acceleration weighted by `weighting` (`W_k` for a seated
/// occupant), `a_w^2` `(m/s^2)^2`, of `car` with the dampers `front` and `rear` on `road` at
/// `speed` `m/s`, the rear wheel on the front wheel's road delayed by the wheelbase over the
/// speed: the full-band value (the standard's overall weighted RMS, squared).
///
/// # Errors
/// As [`super::half_car_variances`].
pub fn half_car_weighted_seat_variance(
    car: &HalfCar,
    front: Damping,
    rear: Damping,
    road: &Road,
    speed: f64,
    weighting: Weighting,
) -> Result<f64, ModelError> {
    let speed = positive("speed", speed)?;
    let plant = HalfCarPlant::new(car, front, rear, road, speed);
    let seat = plant.outputs[HalfCarOutput::SeatAccel.index()];
    let row = DVector::from_iterator(HALF_CAR_STATES, (0..HALF_CAR_STATES).map(|i| seat[(0, i)]));
    let dynamic =
        |v: &super::plant::Vector10| DVector::from_iterator(HALF_CAR_STATES, v.iter().copied());
    let sources = [(dynamic(&plant.b_front), dynamic(&plant.b_rear))];
    let a0 = DMatrix::from_iterator(HALF_CAR_STATES, HALF_CAR_STATES, plant.a.iter().copied());
    let (a, sources, c) = weighted_augmented(&a0, &sources, &row, weighting);
    let v = DelayedCovariance::new(a, &sources, plant.delay_s)?.variance(&c);
    if v.is_finite() && v >= 0.0 {
        Ok(v)
    } else {
        Err(ModelError::Unstable { detail: "the weighted seat acceleration is not finite" })
    }
}
