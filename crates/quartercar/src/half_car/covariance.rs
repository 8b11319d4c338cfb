//! The half car's stationary covariance with the delayed rear input, exactly.
//!
//! For `x' = A x + B_f w(t) + B_r w(t - tau)` with `w` unit white noise and `A` stable,
//! `x(t) = int_0^inf e^{A s} (B_f w(t - s) + B_r w(t - s - tau)) ds`, so
//!
//! ```text
//! P = P_ff + P_rr + E X + (E X)^T,    E = e^{A tau},
//! A P_ff + P_ff A^T + B_f B_f^T = 0,   A P_rr + P_rr A^T + B_r B_r^T = 0,
//! A X + X A^T + B_f B_r^T = 0          (X = int_0^inf e^{A u} B_f B_r^T e^{A^T u} du)
//! ```
//!
//! (the cross term: `E[w(t - s) w(t - s' - tau)] = delta(s - s' - tau)` leaves
//! `int_0^inf e^{A (u + tau)} B_f B_r^T e^{A^T u} du`). Three Lyapunov-type solves on one real
//! Schur form of `A` (Bartels-Stewart) and one matrix exponential, no approximation of the delay
//! (`crate::state_space::DelayedCovariance`, shared with the full car; `docs/model.md` §14.2).

use nalgebra::{DMatrix, DVector};

use super::plant::{HALF_CAR_STATES, HalfCarOutput, HalfCarPlant, Matrix10, Vector10};
use super::vehicle::HalfCar;
use crate::damping::Damping;
use crate::error::{ModelError, positive};
use crate::road::Road;
use crate::state_space::{DelayedCovariance, NoiseSource};

/// The variances of every [`HalfCarOutput`] (SI units squared).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct HalfCarVariances {
    values: [f64; 11],
}

impl HalfCarVariances {
    pub(crate) const fn new(values: [f64; 11]) -> Self {
        Self { values }
    }
    /// The variance of `output`.
    pub fn get(&self, output: HalfCarOutput) -> f64 {
        self.values[output.index()]
    }
    /// `(output, variance)` pairs in [`HalfCarOutput::ALL`] order.
    pub fn iter(&self) -> impl Iterator<Item = (HalfCarOutput, f64)> + '_ {
        HalfCarOutput::ALL.iter().copied().zip(self.values.iter().copied())
    }
}

/// The stationary covariance of the state `[zs, th, zuf, zur, zs', th', zuf', zur', zrf, zrr]`
/// (see [`HalfCarPlant`]) of `car` with the modified skyhook dampers `front` and `rear` on
/// `road` at `speed` `m/s`, the rear wheel on the front wheel's road delayed by
/// `(a + b) / speed`.
///
/// # Errors
/// [`ModelError::NonPositiveParameter`] for a bad `speed`; [`ModelError::Unstable`] if the
/// closed loop is not asymptotically stable (or its Lyapunov equation is singular).
pub fn half_car_covariance(
    car: &HalfCar,
    front: Damping,
    rear: Damping,
    road: &Road,
    speed: f64,
) -> Result<Matrix10, ModelError> {
    let speed = positive("speed", speed)?;
    let p = HalfCarPlant::new(car, front, rear, road, speed);
    covariance(&p)
}

/// The variances of every output of `car` (see [`half_car_covariance`]).
///
/// # Errors
/// As [`half_car_covariance`].
pub fn half_car_variances(
    car: &HalfCar,
    front: Damping,
    rear: Damping,
    road: &Road,
    speed: f64,
) -> Result<HalfCarVariances, ModelError> {
    let speed = positive("speed", speed)?;
    let plant = HalfCarPlant::new(car, front, rear, road, speed);
    let p = covariance(&plant)?;
    Ok(HalfCarVariances { values: plant.outputs.map(|c| (c * p * c.transpose())[(0, 0)]) })
}

/// `plant` as the dynamic system of [`DelayedCovariance`]: `(A, [(B_f, B_r)])`.
pub(crate) fn dynamic_system(plant: &HalfCarPlant) -> (DMatrix<f64>, [NoiseSource; 1]) {
    let n = HALF_CAR_STATES;
    let v = |b: &Vector10| DVector::from_iterator(n, b.iter().copied());
    (DMatrix::from_iterator(n, n, plant.a.iter().copied()), [(v(&plant.b_front), v(&plant.b_rear))])
}

/// `P` of `plant` (see the module documentation).
fn covariance(plant: &HalfCarPlant) -> Result<Matrix10, ModelError> {
    let (a, sources) = dynamic_system(plant);
    let p = DelayedCovariance::new(a, &sources, plant.delay_s)?;
    Ok(Matrix10::from_iterator(p.p().iter().copied()))
}
