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
//! Schur form of `A` (Bartels-Stewart) and one matrix exponential: no approximation of the delay
//! (`docs/model.md` §14.2).

use nalgebra::{DMatrix, DVector};

use super::plant::{HALF_CAR_STATES, HalfCarOutput, HalfCarPlant, Matrix10, Vector10};
use super::vehicle::HalfCar;
use crate::damping::Damping;
use crate::error::ModelError;
use crate::road::Road;
use crate::state_space::LyapunovSolver;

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

pub(crate) fn check_speed(speed: f64) -> Result<f64, ModelError> {
    if speed.is_finite() && speed > 0.0 {
        Ok(speed)
    } else {
        Err(ModelError::NonPositiveParameter { field: "speed", value: speed })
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
    let speed = check_speed(speed)?;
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
    let speed = check_speed(speed)?;
    let plant = HalfCarPlant::new(car, front, rear, road, speed);
    let p = covariance(&plant)?;
    Ok(HalfCarVariances { values: plant.outputs.map(|c| (c * p * c.transpose())[(0, 0)]) })
}

/// `P` of `plant` (see the module documentation).
/// `Ok` if every eigenvalue of `a` has a negative real part.
pub(crate) fn stable(a: &Matrix10) -> Result<(), ModelError> {
    if a.complex_eigenvalues().iter().all(|l| l.re < 0.0 && l.re.is_finite()) {
        Ok(())
    } else {
        Err(ModelError::Unstable { detail: "the half car's closed loop is not stable" })
    }
}

fn covariance(plant: &HalfCarPlant) -> Result<Matrix10, ModelError> {
    let d =
        |m: &Matrix10| DMatrix::from_iterator(HALF_CAR_STATES, HALF_CAR_STATES, m.iter().copied());
    let v = |b: &Vector10| DVector::from_iterator(HALF_CAR_STATES, b.iter().copied());
    let p =
        delayed_covariance_dyn(&d(&plant.a), &v(&plant.b_front), &v(&plant.b_rear), plant.delay_s)?;
    Ok(Matrix10::from_iterator(p.iter().copied()))
}

/// The Bartels-Stewart solver of `a`, which must be stable.
pub(crate) fn lyapunov_solver(a: &DMatrix<f64>) -> Result<LyapunovSolver, ModelError> {
    let s = LyapunovSolver::new(a)
        .ok_or(ModelError::Unstable { detail: "the half car's Schur form did not converge" })?;
    if s.is_stable() {
        Ok(s)
    } else {
        Err(ModelError::Unstable { detail: "the half car's closed loop is not stable" })
    }
}

/// `X` with `A X + X A^T + C = 0` by `solver`.
pub(crate) fn lyapunov(
    solver: &LyapunovSolver,
    c: &DMatrix<f64>,
) -> Result<DMatrix<f64>, ModelError> {
    solver
        .solve(c)
        .ok_or(ModelError::Unstable { detail: "the half car's Lyapunov equation is singular" })
}

/// The stationary covariance of `x' = A x + B_f w(t) + B_r w(t - tau)` for a system of any size
/// (dynamic matrices; the three Lyapunov-type equations by Bartels-Stewart on one Schur form).
pub(crate) fn delayed_covariance_dyn(
    a: &DMatrix<f64>,
    b_front: &DVector<f64>,
    b_rear: &DVector<f64>,
    tau: f64,
) -> Result<DMatrix<f64>, ModelError> {
    let solver = lyapunov_solver(a)?;
    let solve = |b1: &DVector<f64>, b2: &DVector<f64>| lyapunov(&solver, &(b1 * b2.transpose()));
    let p_ff = solve(b_front, b_front)?;
    let p_rr = solve(b_rear, b_rear)?;
    let x = solve(b_front, b_rear)?;
    let cross = (a * tau).exp() * x;
    let p = p_ff + p_rr + &cross + cross.transpose();
    let p = (&p + p.transpose()) * 0.5;
    if p.iter().all(|v| v.is_finite()) {
        Ok(p)
    } else {
        Err(ModelError::Unstable { detail: "the half car's covariance is not finite" })
    }
}
