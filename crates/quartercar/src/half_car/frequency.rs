//! The half car in the frequency domain: its response to the road, and band-limited variances.
//!
//! With the road displacement under the front wheel as the input, the rear wheel's is the same
//! delayed by `tau`: `Z_r(jw) = e^{-j w tau} Z_f(jw)`, so each output responds as
//! `H(jw) = C_m (jw - A_m)^{-1} B_m [1, e^{-j w tau}]^T + D [1, e^{-j w tau}]^T` (the mechanical
//! 8 states of [`HalfCarPlant`], the road columns as inputs). The band variance
//! `(1 / pi) int_{w1}^{w2} |H(jw)|^2 S(w) dw` with the first-order road spectrum
//! `S(w) = 2 alpha sigma^2 / (w^2 + alpha^2)` has no closed form (the delay makes the integrand
//! non-rational): adaptive Gauss-Kronrod quadrature, split at the car's resonances, with its
//! error estimate checked; an open band `[w1, inf)` is the exact full-band value minus
//! `[0, w1)` (`docs/model.md` §14.4).

use nalgebra::{Complex, SMatrix, SVector};

use super::covariance::{HalfCarVariances, check_speed, stable};
use super::half_car_variances;
use super::plant::{HalfCarOutput, HalfCarPlant};
use super::vehicle::HalfCar;
use crate::band::Band;
use crate::damping::Damping;
use crate::error::ModelError;
use crate::integral::{Quadrature, gauss_kronrod_adaptive, inaccurate, resonance_breaks};
use crate::road::Road;

/// Relative error bound (truncation estimate plus the integrand's rounding bound, over the
/// value) above which a band variance is an error ([`ModelError::InaccurateBand`]).
pub const HALF_CAR_BAND_ACCEPT: f64 = 1e-9;

/// Relative rounding bound taken for one evaluation of the integrand (a 10 x 10 complex LU of a
/// matrix whose condition stays below about 1e3 for damped cars: `1e3 x 64 eps`).
const INTEGRAND_ROUNDING: f64 = 1.5e-11;

type Cm = SMatrix<Complex<f64>, 8, 8>;

/// The mechanical part of `plant`: `(A_m, B_m)` (8 x 8, 8 x 2: the road columns).
fn mechanical(plant: &HalfCarPlant) -> (SMatrix<f64, 8, 8>, SMatrix<f64, 8, 2>) {
    (plant.a.fixed_view::<8, 8>(0, 0).into_owned(), plant.a.fixed_view::<8, 2>(0, 8).into_owned())
}

/// The complex responses of every output (in [`HalfCarOutput::ALL`] order) to the front
/// wheel's road at `w` `rad/s`.
fn responses(
    plant: &HalfCarPlant,
    am: &SMatrix<f64, 8, 8>,
    bm: &SMatrix<f64, 8, 2>,
    w: f64,
) -> Option<[Complex<f64>; 11]> {
    let mut m: Cm = am.map(|x| Complex::new(-x, 0.0));
    for i in 0..8 {
        m[(i, i)] += Complex::new(0.0, w);
    }
    let delay = Complex::new(0.0, -w * plant.delay_s).exp();
    let u = SVector::<Complex<f64>, 2>::new(Complex::new(1.0, 0.0), delay);
    let rhs = bm.map(|x| Complex::new(x, 0.0)) * u;
    let x = m.lu().solve(&rhs)?;
    Some(plant.outputs.map(|c| {
        let states: Complex<f64> = (0..8).map(|i| x[i] * c[(0, i)]).sum();
        states + u[0] * c[(0, 8)] + u[1] * c[(0, 9)]
    }))
}

/// The response of every output to the road under the front wheel (the rear wheel's being the
/// same delayed by the wheelbase over `speed`), at `f_hz` `Hz`: `(output, complex gain)` per
/// output (output unit per `m`).
///
/// # Errors
/// [`ModelError::NonPositiveParameter`] for `speed`, [`ModelError::InvalidFrequency`] for a
/// negative or non-finite `f_hz`, [`ModelError::Unstable`] for an unstable car.
pub fn half_car_frequency_response(
    car: &HalfCar,
    front: Damping,
    rear: Damping,
    speed: f64,
    f_hz: f64,
) -> Result<[(HalfCarOutput, Complex<f64>); 11], ModelError> {
    let speed = check_speed(speed)?;
    if !(f_hz.is_finite() && f_hz >= 0.0) {
        return Err(ModelError::InvalidFrequency { value: f_hz });
    }
    // the road's spectrum does not enter the response; any road builds the plant
    let plant = HalfCarPlant::new(car, front, rear, &Road::asphalt(), speed);
    stable(&plant.a)?;
    let (am, bm) = mechanical(&plant);
    let h = responses(&plant, &am, &bm, 2.0 * core::f64::consts::PI * f_hz)
        .ok_or(ModelError::Unstable { detail: "the half car's response is singular" })?;
    let mut out = [(HalfCarOutput::HeaveAccel, Complex::new(0.0, 0.0)); 11];
    for (slot, (o, v)) in out.iter_mut().zip(HalfCarOutput::ALL.iter().zip(h)) {
        *slot = (*o, v);
    }
    Ok(out)
}

/// The variances of every output over `band` (see the module documentation): the exact
/// full-band values for the whole axis, quadrature otherwise.
///
/// # Errors
/// As [`half_car_variances`]; [`ModelError::InaccurateBand`] if an output's quadrature error
/// bound exceeds [`HALF_CAR_BAND_ACCEPT`] of its band variance.
pub fn half_car_band_variances(
    car: &HalfCar,
    front: Damping,
    rear: Damping,
    road: &Road,
    speed: f64,
    band: Band,
) -> Result<HalfCarVariances, ModelError> {
    let (w1, w2) = (band.w1(), band.w2());
    let open = !w2.is_finite();
    // the exact full-band values: the answer for the whole axis, the minuend of an open band
    let full = if open { Some(half_car_variances(car, front, rear, road, speed)?) } else { None };
    if let (true, Some(full)) = (band.is_full(), full) {
        return Ok(full);
    }
    let speed = check_speed(speed)?;
    let plant = HalfCarPlant::new(car, front, rear, road, speed);
    stable(&plant.a)?;
    let (am, bm) = mechanical(&plant);
    let alpha = road.a() * speed;
    let s2 = road.sigma() * road.sigma();
    let mut poles: Vec<Complex<f64>> = am.complex_eigenvalues().iter().copied().collect();
    poles.push(Complex::new(-alpha, 0.0));
    let breaks = resonance_breaks(&poles);
    let (lo, hi) = if open { (0.0, w1) } else { (w1, w2) };
    let mut values = [0.0; 11];
    for (l, o) in HalfCarOutput::ALL.iter().enumerate() {
        let integrand = |w: f64| {
            let s = 2.0 * alpha * s2 / (w * w + alpha * alpha);
            let v = responses(&plant, &am, &bm, w).map_or(f64::NAN, |h| h[l].norm_sqr() * s);
            (v, INTEGRAND_ROUNDING * v.abs())
        };
        let q = if hi > lo {
            gauss_kronrod_adaptive::<f64>(integrand, lo, hi, &breaks, 1e-12)
        } else {
            Quadrature { value: 0.0, truncation: 0.0, rounding: 0.0 }
        };
        let part = q.value / core::f64::consts::PI;
        let value = full.map_or(part, |f| f.get(*o) - part);
        let bound = (q.truncation + q.rounding) / core::f64::consts::PI;
        if !(value.is_finite() && value >= 0.0 && bound <= HALF_CAR_BAND_ACCEPT * value.abs()) {
            // a band variance of zero (an empty band) is exact
            if !(value == 0.0 && bound == 0.0) {
                return Err(inaccurate(w1, w2, bound / value.abs()));
            }
        }
        values[l] = value;
    }
    Ok(HalfCarVariances::new(values))
}
