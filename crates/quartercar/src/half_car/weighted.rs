//! The ISO 2631-1 weighted seat acceleration `a_w` of the half car, exactly with the delay.
//!
//! The weighting ([`Weighting::sections`]: second-order sections, each realised with the states
//! `[w_n x, x']` of `x'' + d1 x' + d0 x = u`, `w_n = sqrt(d0)`, so that no entry of the matrix
//! exceeds the section's corner frequency) is driven by the seat acceleration, itself a linear
//! function of the half car's state without a direct noise input. The augmented system
//! (10 + 2 per section states) keeps the form `x' = A x + B_f w(t) + B_r w(t - tau)`, so §14.2's
//! exact delayed covariance applies unchanged (`docs/model.md` §14.5).

use nalgebra::{DMatrix, DVector};

use super::plant::{HALF_CAR_STATES, HalfCarOutput, HalfCarPlant};
use super::vehicle::HalfCar;
use crate::comfort::Weighting;
use crate::damping::Damping;
use crate::error::ModelError;
use crate::error::positive;
use crate::road::Road;
use crate::state_space::DelayedCovariance;

/// The augmented system `(A, B_f, B_r, c)` of `plant` with `weighting` on the seat acceleration,
/// `c` the row of the weighted acceleration.
fn augmented(
    plant: &HalfCarPlant,
    weighting: Weighting,
) -> (DMatrix<f64>, DVector<f64>, DVector<f64>, DVector<f64>) {
    let sections = weighting.sections();
    let n = HALF_CAR_STATES + 2 * sections.len();
    let mut a = DMatrix::<f64>::zeros(n, n);
    a.view_mut((0, 0), (HALF_CAR_STATES, HALF_CAR_STATES)).copy_from(&plant.a);
    let (mut bf, mut br) = (DVector::<f64>::zeros(n), DVector::<f64>::zeros(n));
    bf.rows_mut(0, HALF_CAR_STATES).copy_from(&plant.b_front);
    br.rows_mut(0, HALF_CAR_STATES).copy_from(&plant.b_rear);
    // the row (over the augmented state) of the present section's input
    let mut input = DVector::<f64>::zeros(n);
    let seat = plant.outputs[HalfCarOutput::SeatAccel.index()];
    for i in 0..HALF_CAR_STATES {
        input[i] = seat[(0, i)];
    }
    for (k, (num, den)) in sections.iter().enumerate() {
        let (z1, z2) = (HALF_CAR_STATES + 2 * k, HALF_CAR_STATES + 2 * k + 1);
        let (d0, d1) = (den[0], den[1]);
        let wn = d0.sqrt();
        a[(z1, z2)] = wn;
        a[(z2, z1)] = -wn;
        a[(z2, z2)] = -d1;
        for j in 0..n {
            a[(z2, j)] += input[j];
        }
        let mut out = input.clone() * num[2];
        out[z1] += (num[0] - num[2] * d0) / wn;
        out[z2] += num[1] - num[2] * d1;
        input = out;
    }
    (a, bf, br, input)
}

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
    let (a, bf, br, c) = augmented(&plant, weighting);
    let v = DelayedCovariance::new(a, &[(bf, br)], plant.delay_s)?.variance(&c);
    if v.is_finite() && v >= 0.0 {
        Ok(v)
    } else {
        Err(ModelError::Unstable { detail: "the weighted seat acceleration is not finite" })
    }
}
