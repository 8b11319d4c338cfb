//! Exact gradients of the half car's variances with respect to the four damping coefficients
//! `[c1_front, c2_front, c1_rear, c2_rear]`.
//!
//! The system matrix and the output rows are linear in each coefficient `c_j`:
//! `A = A_0 + sum_j c_j A_j`, `C_l = C_l0 + sum_j c_j C_lj`. Differentiating the three
//! Lyapunov-type equations of [`super::half_car_covariance`] gives equations of the same form
//! (the same Schur form; `crate::state_space::DelayedCovariance::derivative`) for `dP_ff`,
//! `dP_rr`, `dX`:
//!
//! ```text
//! A dP + dP A^T + (A_j P + P A_j^T) = 0,
//! ```
//!
//! and the derivative of `E = e^{A tau}` in the direction `A_j tau` is the upper-right block of
//! `exp([[A tau, A_j tau], [0, A tau]])` (the Fréchet derivative of the exponential, exact).
//! Then `dP = dP_ff + dP_rr + dE X + E dX + (dE X + E dX)^T` and
//! `d sigma_l^2 = C_l dP C_l^T + 2 C_lj P C_l^T` (`docs/model.md` §14.3).

use nalgebra::DMatrix;

use super::covariance::{HalfCarVariances, dynamic_system};
use super::plant::{HALF_CAR_STATES, HalfCarPlant, Matrix10};
use super::vehicle::HalfCar;
use crate::damping::Damping;
use crate::error::ModelError;
use crate::error::positive;
use crate::road::Road;
use crate::state_space::DelayedCovariance;

const N: usize = HALF_CAR_STATES;

/// The variances of every output and their derivatives with respect to
/// `[c1_front, c2_front, c1_rear, c2_rear]` (`(SI unit)^2 / (Ns/m)`), in that order.
///
/// # Errors
/// As [`super::half_car_variances`].
pub fn half_car_variance_gradients(
    car: &HalfCar,
    front: Damping,
    rear: Damping,
    road: &Road,
    speed: f64,
) -> Result<(HalfCarVariances, [HalfCarVariances; 4]), ModelError> {
    let speed = positive("speed", speed)?;
    let plant = HalfCarPlant::new(car, front, rear, road, speed);
    let zero = HalfCarPlant::with_coefficients(car, [0.0; 4], road, speed);
    let (a, sources) = dynamic_system(&plant);
    let cov = DelayedCovariance::new(a, &sources, plant.delay_s)?;
    let p = Matrix10::from_iterator(cov.p().iter().copied());
    let values = plant.outputs.map(|c| (c * p * c.transpose())[(0, 0)]);
    let mut grads = [[0.0; 11]; 4];
    for (j, grad) in grads.iter_mut().enumerate() {
        let mut unit = [0.0; 4];
        unit[j] = 1.0;
        let dir = HalfCarPlant::with_coefficients(car, unit, road, speed);
        let aj = dir.a - zero.a;
        let dp = cov.derivative(&DMatrix::from_iterator(N, N, aj.iter().copied()))?;
        let dp = Matrix10::from_iterator(dp.iter().copied());
        for (l, g) in grad.iter_mut().enumerate() {
            let c = plant.outputs[l];
            let dc = dir.outputs[l] - zero.outputs[l];
            *g = (c * dp * c.transpose())[(0, 0)] + 2.0 * (dc * p * c.transpose())[(0, 0)];
        }
    }
    if values.iter().chain(grads.iter().flatten()).all(|v| v.is_finite()) {
        Ok((HalfCarVariances::new(values), grads.map(HalfCarVariances::new)))
    } else {
        Err(ModelError::Unstable { detail: "the half car's covariance is not finite" })
    }
}
