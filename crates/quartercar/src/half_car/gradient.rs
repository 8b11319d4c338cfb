//! Exact gradients of the half car's variances with respect to the four damping coefficients
//! `[c1_front, c2_front, c1_rear, c2_rear]`.
//!
//! The system matrix and the output rows are linear in each coefficient `c_j`:
//! `A = A_0 + sum_j c_j A_j`, `C_l = C_l0 + sum_j c_j C_lj`. Differentiating the three
//! Lyapunov-type equations of [`super::half_car_covariance`] gives equations of the same form
//! (the same Schur form) for `dP_ff`, `dP_rr`, `dX`:
//!
//! ```text
//! A dP + dP A^T + (A_j P + P A_j^T) = 0,
//! ```
//!
//! and the derivative of `E = e^{A tau}` in the direction `A_j tau` is the upper-right block of
//! `exp([[A tau, A_j tau], [0, A tau]])` (the Fréchet derivative of the exponential, exact).
//! Then `dP = dP_ff + dP_rr + dE X + E dX + (dE X + E dX)^T` and
//! `d sigma_l^2 = C_l dP C_l^T + 2 C_lj P C_l^T` (`docs/model.md` §14.3).

use nalgebra::{DMatrix, SMatrix};

use super::covariance::{HalfCarVariances, check_speed, lyapunov, lyapunov_solver};
use super::plant::{HALF_CAR_STATES, HalfCarPlant, Matrix10, Vector10};
use super::vehicle::HalfCar;
use crate::damping::Damping;
use crate::error::ModelError;
use crate::road::Road;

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
    let speed = check_speed(speed)?;
    let plant = HalfCarPlant::new(car, front, rear, road, speed);
    let a = &plant.a;
    let zero = HalfCarPlant::with_coefficients(car, [0.0; 4], road, speed);
    let unit = |j: usize| {
        let mut c = [0.0; 4];
        c[j] = 1.0;
        HalfCarPlant::with_coefficients(car, c, road, speed)
    };
    let to_d = |m: &Matrix10| DMatrix::from_iterator(N, N, m.iter().copied());
    let solver = lyapunov_solver(&to_d(a))?;
    let solve = |q: &Matrix10| {
        lyapunov(&solver, &to_d(q)).map(|x| Matrix10::from_iterator(x.iter().copied()))
    };
    let outer = |b1: &Vector10, b2: &Vector10| b1 * b2.transpose();
    let p_ff = solve(&outer(&plant.b_front, &plant.b_front))?;
    let p_rr = solve(&outer(&plant.b_rear, &plant.b_rear))?;
    let x = solve(&outer(&plant.b_front, &plant.b_rear))?;
    let tau = plant.delay_s;
    let e = (a * tau).exp();
    let cross = e * x;
    let p = p_ff + p_rr + cross + cross.transpose();
    let p = 0.5 * (p + p.transpose());
    let values = plant.outputs.map(|c| (c * p * c.transpose())[(0, 0)]);
    let mut grads = [[0.0; 11]; 4];
    for (j, grad) in grads.iter_mut().enumerate() {
        let dir = unit(j);
        let aj = dir.a - zero.a;
        let d_ff = solve(&(aj * p_ff + p_ff * aj.transpose()))?;
        let d_rr = solve(&(aj * p_rr + p_rr * aj.transpose()))?;
        // X solves A X + X A^T + Q = 0 with Q not symmetric: its derivative's source term is
        // A_j X + X A_j^T all the same
        let d_x = solve(&(aj * x + x * aj.transpose()))?;
        let mut block = SMatrix::<f64, 20, 20>::zeros();
        block.fixed_view_mut::<N, N>(0, 0).copy_from(&(a * tau));
        block.fixed_view_mut::<N, N>(N, N).copy_from(&(a * tau));
        block.fixed_view_mut::<N, N>(0, N).copy_from(&(aj * tau));
        let d_e: Matrix10 = block.exp().fixed_view::<N, N>(0, N).into_owned();
        let d_cross = d_e * x + e * d_x;
        let dp = d_ff + d_rr + d_cross + d_cross.transpose();
        let dp = 0.5 * (dp + dp.transpose());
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
