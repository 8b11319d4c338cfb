//! The ISO 2631-1 weighted seat acceleration `a_w` of the full car, exactly with the delay, and
//! its exact gradients (`docs/model.md` §15.6): the weighting's sections appended to the seat
//! acceleration (`state_space::weighted_augmented`); the augmented system is affine in the
//! corner coefficients (the seat acceleration's row is), so its derivative in a coefficient is
//! the difference of the systems at that coefficient 1 and at all 0, and §14.3's derivative of
//! the delayed covariance applies.

use nalgebra::DVector;

use super::model::{FullCar, TrackCoherence, system_raw, unit_coefficient};
use crate::comfort::Weighting;
use crate::damping::Damping;
use crate::error::{ModelError, positive};
use crate::road::Road;
use crate::state_space::{DelayedCovariance, weighted_augmented};

/// The seat acceleration's output index in the system's rows.
const SEAT: usize = 3;

type Augmented = (nalgebra::DMatrix<f64>, Vec<(DVector<f64>, DVector<f64>)>, DVector<f64>, f64);

fn augmented(
    car: &FullCar,
    c: [(f64, f64); 4],
    coherence: TrackCoherence,
    road: &Road,
    speed: f64,
    weighting: Weighting,
) -> Augmented {
    let s = system_raw(car, c, coherence, road, speed);
    let (a, sources, row) = weighted_augmented(&s.a, &s.sources, &s.rows[SEAT], weighting);
    (a, sources, row, s.delay)
}

fn checked(v: f64) -> Result<f64, ModelError> {
    if v.is_finite() && v >= 0.0 {
        Ok(v)
    } else {
        Err(ModelError::Unstable { detail: "the weighted seat acceleration is not finite" })
    }
}

/// The variance `a_w^2` `(m/s^2)^2` of the seat's vertical acceleration weighted by `weighting`
/// (`W_k` for a seated occupant) of `car` with the corner dampers `dampers` on `road` at `speed`
/// `m/s`, the wheel paths related by `coherence`: the full-band value (the standard's overall
/// weighted RMS, squared).
///
/// # Errors
/// As [`super::full_car_variances`].
pub fn full_car_weighted_seat_variance(
    car: &FullCar,
    dampers: &[Damping; 4],
    road: &Road,
    coherence: TrackCoherence,
    speed: f64,
    weighting: Weighting,
) -> Result<f64, ModelError> {
    let speed = positive("speed", speed)?;
    let c = dampers.map(|d| (d.c1(), d.c2()));
    let (a, sources, row, tau) = augmented(car, c, coherence, road, speed, weighting);
    checked(DelayedCovariance::new(a, &sources, tau)?.variance(&row))
}

/// [`full_car_weighted_seat_variance`] and its exact derivatives in the eight corner
/// coefficients (`[c1_fl, c2_fl, c1_fr, ...]`).
///
/// # Errors
/// As [`full_car_weighted_seat_variance`].
pub fn full_car_weighted_seat_gradient(
    car: &FullCar,
    dampers: &[Damping; 4],
    road: &Road,
    coherence: TrackCoherence,
    speed: f64,
    weighting: Weighting,
) -> Result<(f64, [f64; 8]), ModelError> {
    let speed = positive("speed", speed)?;
    let c = dampers.map(|d| (d.c1(), d.c2()));
    let (a, sources, row, tau) = augmented(car, c, coherence, road, speed, weighting);
    let cov = DelayedCovariance::new(a, &sources, tau)?;
    let value = checked(cov.variance(&row))?;
    let (a0, _, r0, _) = augmented(car, [(0.0, 0.0); 4], coherence, road, speed, weighting);
    let pr = cov.p() * &row;
    let mut grad = [0.0; 8];
    for (j, g) in grad.iter_mut().enumerate() {
        let (aj, _, rj, _) = augmented(car, unit_coefficient(j), coherence, road, speed, weighting);
        let dp = cov.derivative(&(&aj - &a0))?;
        *g = row.dot(&(&dp * &row)) + 2.0 * (&rj - &r0).dot(&pr);
    }
    Ok((value, grad))
}
