//! The steady-state Kalman filter of the quarter car with the road's shaping filter, measured
//! through the relative displacement `y = zs - zu + n`, with the damper force as a known input.
//!
//! Model: [`crate::state_space::CarPlant::with_road_filter`] (the undamped car; the damper force `u` is an input,
//! so one filter serves every damping), discretised with zero-order hold at the controller's
//! period ([`super::discretize`]). Process noise: the road's white noise (from the road model)
//! plus a white force error of intensity `force_intensity` [N^2 s] acting like the damper force
//! (the difference between the force the controller believes it commands and the one the damper
//! gives). Measurement noise: white, standard deviation `measurement_std` `m` per sample.
//!
//! The filter, in the controller's order each sample: correct `x += L (y - C x)` with the filter
//! gain `L = P C^T / (C P C^T + r)` (`P` the a-priori covariance from [`super::solve_filter_dare`]),
//! use the estimate, then predict `x = Ad x + Bd u`.

use nalgebra::RowSVector;

use super::discretize::discretize;
use super::riccati::{RiccatiStatus, filter_gain, solve_filter_dare};
use crate::error::{ModelError, positive};
use crate::state_space::{CarPlant, Matrix5, Vector5};
use crate::{QuarterCar, Road};

/// Noise levels assumed by the filter.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct KalmanNoise {
    /// Standard deviation of the relative-displacement sensor `m` (default 0.1 mm).
    pub measurement_std: f64,
    /// Intensity of the white force error [N^2 s] (default 20: e.g. a 30 N error correlated
    /// over 10 ms; in the closed loop with the default MR damper map, 5-50 give the same
    /// estimation error within 10 %, larger values a worse one).
    pub force_intensity: f64,
}

impl Default for KalmanNoise {
    fn default() -> Self {
        Self { measurement_std: 1.0e-4, force_intensity: 20.0 }
    }
}

/// A designed filter at one speed.
#[derive(Debug, Clone, PartialEq)]
pub struct KalmanDesign {
    /// Speed `m/s` it was designed for.
    pub speed: f64,
    /// Sample rate `Hz`.
    pub sample_rate_hz: f64,
    /// State transition over one period.
    pub ad: Matrix5,
    /// Force input over one period [per N].
    pub bd: Vector5,
    /// Measurement row `C = [1, 0, -1, 0, 0]`.
    pub c: RowSVector<f64, 5>,
    /// Filter gain `L` `1/m`.
    pub gain: Vector5,
    /// A-priori error covariance.
    pub prior: Matrix5,
    /// A-posteriori error covariance `(I - L C) P`.
    pub posterior: Matrix5,
    /// Outcome of the Riccati solve.
    pub status: RiccatiStatus,
    /// Relative residual of the Riccati solve.
    pub residual: f64,
}

impl KalmanDesign {
    /// Steady-state RMS error of the filtered body-velocity estimate `zs'` `m/s`.
    pub fn body_velocity_rms_error(&self) -> f64 {
        self.posterior[(1, 1)].max(0.0).sqrt()
    }

    /// Spectral radius of the filter's error dynamics `(I - L C) Ad`; below 1 for a stable filter.
    pub fn error_spectral_radius(&self) -> f64 {
        let m = (Matrix5::identity() - self.gain * self.c) * self.ad;
        m.complex_eigenvalues().iter().map(|z| z.norm()).fold(0.0, f64::max)
    }
}

/// Designs the filter for `car` on the nominal `road` at `speed` `m/s` and `sample_rate_hz`.
///
/// # Errors
/// [`ModelError::NonPositiveParameter`] naming `speed`, `sample_rate_hz`,
/// `noise.measurement_std` or `noise.force_intensity`.
pub fn design_kalman(
    car: &QuarterCar,
    road: &Road,
    speed: f64,
    sample_rate_hz: f64,
    noise: &KalmanNoise,
) -> Result<KalmanDesign, ModelError> {
    positive("speed", speed)?;
    let fs = positive("sample_rate_hz", sample_rate_hz)?;
    let r_std = positive("noise.measurement_std", noise.measurement_std)?;
    let qf = positive("noise.force_intensity", noise.force_intensity)?;
    let (a, bu, bw) = CarPlant::new(car).with_road_filter(road, speed);
    let w = bw * bw.transpose() + bu * bu.transpose() * qf;
    let d = discretize(&a, &bu, &w, 1.0 / fs);
    let c = RowSVector::<f64, 5>::new(1.0, 0.0, -1.0, 0.0, 0.0);
    let r = r_std * r_std;
    let sol = solve_filter_dare(&d.ad, &c, &d.qd, r);
    let p = sol.p;
    let (gain, posterior) = filter_gain(&p, &c, r);
    Ok(KalmanDesign {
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

    #[test]
    fn converges_and_gives_a_stable_filter() {
        let car = QuarterCar::default();
        for speed in [2.0, 10.0, 20.0, 40.0] {
            let k = design_kalman(&car, &Road::concrete(), speed, 1000.0, &KalmanNoise::default())
                .unwrap();
            assert_eq!(k.status, RiccatiStatus::Converged, "{speed}");
            assert!(k.residual < 1e-8, "{speed}: {}", k.residual);
            let rho = k.error_spectral_radius();
            assert!(rho < 1.0, "{speed}: {rho}");
            // the estimate is worth having: its error is well below the body velocity's own RMS
            // with a typical passive damper
            let d = crate::Damping::passive(1500.0).unwrap();
            let v =
                crate::state_space::lyapunov_variances(&car, &Road::concrete(), speed, d).unwrap();
            let ratio = k.body_velocity_rms_error() / v[crate::Output::SprungVelocity].sqrt();
            eprintln!("speed {speed}: body-velocity error / RMS = {ratio:.3}");
            assert!(ratio < 0.5, "{speed}: {ratio}");
        }
        assert!(matches!(
            design_kalman(&car, &Road::concrete(), 20.0, 0.0, &KalmanNoise::default()),
            Err(ModelError::NonPositiveParameter { field: "sample_rate_hz", .. })
        ));
    }
}
