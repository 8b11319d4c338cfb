//! The steady-state Kalman filter that takes the body accelerometer as its input: the inertial
//! estimator of the body velocity (`docs/model.md` §10.5 and §12).
//!
//! Adding the two bodies' equations of motion eliminates the suspension (spring, damper and
//! whatever force the damper really gives): `ms zs'' + mu zu'' = -kt (zu - zr)`. With the body
//! acceleration measured, `a_m = zs'' + b + n` (`b` the accelerometer's slowly drifting bias, `n`
//! its white noise), the car's kinematics need neither the damper's force nor its model:
//!
//! ```text
//! zs'' = a_m - b - n
//! zu'' = -(ms / mu) (a_m - b - n) - (kt / mu) (zu - zr)
//! zr'  = -a v zr + sqrt(2 a v) sigma w            (the road's shaping filter)
//! b'   = q_b w_b                                  (a random walk)
//! ```
//!
//! state `x = [zs, zs', zu, zu', zr, b]`, input `a_m`, measured through the relative displacement
//! `y = zs - zu + v`. The absolute level of `zs` (which the accelerometer alone cannot fix) is
//! observable through the tyre and the road filter's stationarity; the bias through the
//! requirement that the integrated body velocity stay consistent with the measured travel.
//! Discretised with the accelerometer held over the period (zero-order hold, [`discretize_n`]);
//! its noise, white with standard deviation `accel_std` per sample, enters as
//! `accel_std^2 Bd Bd^T`. The controller applies the trapezoidal mean of two successive readings
//! as the held input (second-order accurate in the sample period).

use nalgebra::{RowSVector, SMatrix, SVector};

use super::discretize::discretize_n;
use super::riccati::{RiccatiStatus, filter_gain, solve_filter_dare_n};
use crate::error::{ModelError, positive};
use crate::{QuarterCar, Road};

/// The inertial filter's model matrices.
pub type Matrix6 = SMatrix<f64, 6, 6>;
/// The inertial filter's state and gain columns.
pub type Vector6 = SVector<f64, 6>;

/// Noise levels the inertial filter assumes.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct InertialNoise {
    /// Standard deviation of the relative-displacement sensor `m` per sample (default 0.1 mm).
    pub measurement_std: f64,
    /// Standard deviation of the accelerometer's white noise `m/s^2` per sample (default 0.02).
    pub accel_std: f64,
    /// Random-walk intensity of the accelerometer's bias `m/s^2/sqrt(s)` (default 1e-4: a bias
    /// that wanders by about 0.1 mm/s^2 in a second, 6 mm/s^2 in an hour; larger values track a
    /// faster drift at the price of a noisier velocity).
    pub bias_drift: f64,
}

impl Default for InertialNoise {
    fn default() -> Self {
        Self { measurement_std: 1.0e-4, accel_std: 0.02, bias_drift: 1.0e-4 }
    }
}

/// A designed inertial filter at one speed.
#[derive(Debug, Clone, PartialEq)]
pub struct InertialDesign {
    /// Speed `m/s` it was designed for.
    pub speed: f64,
    /// Sample rate `Hz`.
    pub sample_rate_hz: f64,
    /// State transition over one period.
    pub ad: Matrix6,
    /// Input column for the measured acceleration held over one period [per `m/s^2`].
    pub bd: Vector6,
    /// Measurement row `C = [1, 0, -1, 0, 0, 0]`.
    pub c: RowSVector<f64, 6>,
    /// Filter gain `L` `1/m` (measurement update `x += L (y - C x)`).
    pub gain: Vector6,
    /// A-priori error covariance.
    pub prior: Matrix6,
    /// A-posteriori error covariance `(I - L C) P`.
    pub posterior: Matrix6,
    /// Outcome of the Riccati solve.
    pub status: RiccatiStatus,
    /// Relative residual of the Riccati solve.
    pub residual: f64,
}

impl InertialDesign {
    /// Steady-state RMS error of the filtered body velocity `zs'` `m/s`.
    pub fn body_velocity_rms_error(&self) -> f64 {
        self.posterior[(1, 1)].max(0.0).sqrt()
    }

    /// Steady-state RMS error of the filtered bias `m/s^2`.
    pub fn bias_rms_error(&self) -> f64 {
        self.posterior[(5, 5)].max(0.0).sqrt()
    }

    /// Spectral radius of the error dynamics `(I - L C) Ad`; below 1 for a stable filter.
    pub fn error_spectral_radius(&self) -> f64 {
        let m = (Matrix6::identity() - self.gain * self.c) * self.ad;
        m.complex_eigenvalues().iter().map(|z| z.norm()).fold(0.0, f64::max)
    }
}

/// The continuous model `(A, B_a)` of the inertial filter for `car` at the road pole `a v`.
fn continuous_model(car: &QuarterCar, road_pole: f64) -> (Matrix6, Vector6) {
    let (ms, mu, kt) = (car.ms(), car.mu(), car.kt());
    let mut a = Matrix6::zeros();
    a[(0, 1)] = 1.0;
    a[(1, 5)] = -1.0;
    a[(2, 3)] = 1.0;
    a[(3, 2)] = -kt / mu;
    a[(3, 4)] = kt / mu;
    a[(3, 5)] = ms / mu;
    a[(4, 4)] = -road_pole;
    let b = Vector6::new(0.0, 1.0, 0.0, -ms / mu, 0.0, 0.0);
    (a, b)
}

/// Designs the inertial filter for `car` on the nominal `road` at `speed` `m/s` and
/// `sample_rate_hz`.
///
/// # Errors
/// [`ModelError::NonPositiveParameter`] naming `speed`, `sample_rate_hz`,
/// `noise.measurement_std`, `noise.accel_std` or `noise.bias_drift`.
pub fn design_inertial(
    car: &QuarterCar,
    road: &Road,
    speed: f64,
    sample_rate_hz: f64,
    noise: &InertialNoise,
) -> Result<InertialDesign, ModelError> {
    positive("speed", speed)?;
    let fs = positive("sample_rate_hz", sample_rate_hz)?;
    let r_std = positive("noise.measurement_std", noise.measurement_std)?;
    let a_std = positive("noise.accel_std", noise.accel_std)?;
    let drift = positive("noise.bias_drift", noise.bias_drift)?;
    let pole = road.a() * speed;
    let (a, b) = continuous_model(car, pole);
    let mut w = Matrix6::zeros();
    w[(4, 4)] = 2.0 * pole * road.sigma().powi(2);
    w[(5, 5)] = drift * drift;
    let d = discretize_n(&a, &b, &w, 1.0 / fs);
    let qd = d.qd + d.bd * d.bd.transpose() * (a_std * a_std);
    let c = RowSVector::<f64, 6>::new(1.0, 0.0, -1.0, 0.0, 0.0, 0.0);
    let r = r_std * r_std;
    let sol = solve_filter_dare_n(&d.ad, &c, &qd, r);
    let p = sol.p;
    let (gain, posterior) = filter_gain(&p, &c, r);
    Ok(InertialDesign {
        speed,
        sample_rate_hz: fs,
        ad: d.ad,
        bd: d.bd,
        c,
        gain,
        prior: p,
        posterior,
        status: sol.status,
        residual: sol.residual,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::Damping;
    use crate::state_space::lyapunov_covariance;

    #[test]
    fn converges_to_a_stable_filter_far_better_than_the_travel_alone() {
        let car = QuarterCar::default();
        for (road, speed) in
            [(Road::asphalt(), 20.0), (Road::rough(), 15.0), (Road::asphalt(), 2.0)]
        {
            let d = design_inertial(&car, &road, speed, 1000.0, &InertialNoise::default()).unwrap();
            assert_eq!(d.status, RiccatiStatus::Converged, "{speed}");
            assert!(d.residual < 1e-8, "{}", d.residual);
            let rho = d.error_spectral_radius();
            assert!(rho < 1.0, "{rho}");
            // the passive car's body-velocity RMS at 1500 Ns/m, from the Lyapunov equation
            let x =
                lyapunov_covariance(&car, &road, speed, Damping::passive(1500.0).unwrap()).unwrap();
            let ratio = d.body_velocity_rms_error() / x[(1, 1)].sqrt();
            // at walking pace the body barely moves and the noise weighs more
            let bound = if speed >= 10.0 { 0.1 } else { 0.2 };
            eprintln!("{speed} m/s: body-velocity error / RMS {ratio:.4}");
            assert!(ratio < bound, "{speed}: {ratio}");
        }
    }

    #[test]
    fn bad_noise_is_named() {
        let car = QuarterCar::default();
        let n = InertialNoise { bias_drift: 0.0, ..InertialNoise::default() };
        let e = design_inertial(&car, &Road::asphalt(), 20.0, 1000.0, &n).unwrap_err();
        assert!(e.to_string().contains("bias_drift"), "{e}");
    }
}
