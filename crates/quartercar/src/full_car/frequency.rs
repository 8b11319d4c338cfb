//! The full car's frequency responses (`docs/model.md` §15.7): each of the twenty outputs'
//! complex response to the road under each wheel, `H_l,i(jw)` (output unit per metre), from the
//! mechanics with linear dampers ([`FullCarMechanics`], `u_i = c1 (z_i' - zu_i') + c2 z_i'`):
//! `(jw - A) X = B_z` with `A = A0 + B_u K`, one 14 x 14 complex LU per frequency. A road
//! input on a path combines them: identical paths under an axle add the left and right columns,
//! the rear wheels' take the factor `e^{-j w tau}`.

use nalgebra::{Complex, SMatrix, SVector};

use super::mechanics::{FULL_CAR_STATES, FullCarMechanics};
use super::model::{FULL_CAR_OUTPUTS, FullCar};
use crate::damping::Damping;
use crate::error::ModelError;

/// Most frequencies of one call.
pub const MAX_RESPONSE_FREQUENCIES: usize = 100_000;

/// The responses at one frequency: `[output][wheel]` (outputs in
/// [`super::FullCarVariances::to_vec`] order, wheels in [`super::Corner::ALL`] order).
pub type FullCarResponse = [[Complex<f64>; 4]; FULL_CAR_OUTPUTS];

type Cx = Complex<f64>;
const N: usize = FULL_CAR_STATES;

/// The response of every output to the road under each wheel at each of `freqs_hz` `Hz`.
///
/// # Errors
/// [`ModelError::InvalidFrequency`] for a negative or non-finite frequency;
/// [`ModelError::NonPositiveParameter`] naming `freqs_hz` for more than
/// [`MAX_RESPONSE_FREQUENCIES`]; [`ModelError::Unstable`] for an unstable car.
pub fn full_car_frequency_response(
    car: &FullCar,
    dampers: &[Damping; 4],
    freqs_hz: &[f64],
) -> Result<Vec<FullCarResponse>, ModelError> {
    if freqs_hz.len() > MAX_RESPONSE_FREQUENCIES {
        return Err(ModelError::NonPositiveParameter {
            field: "freqs_hz",
            value: freqs_hz.len() as f64,
        });
    }
    if let Some(&bad) = freqs_hz.iter().find(|f| !(f.is_finite() && **f >= 0.0)) {
        return Err(ModelError::InvalidFrequency { value: bad });
    }
    let m = FullCarMechanics::new(car);
    // K: the dampers' forces over the state
    let mut k = SMatrix::<f64, 4, N>::zeros();
    for (i, d) in dampers.iter().enumerate() {
        let (x, y) = m.levers[i];
        for (s, lever) in [(7, 1.0), (8, x), (9, y)] {
            k[(i, s)] += (d.c1() + d.c2()) * lever;
        }
        k[(i, 10 + i)] -= d.c1();
    }
    let a = m.a0 + m.b_force * k;
    if !a.complex_eigenvalues().iter().all(|l| l.re < 0.0 && l.re.is_finite()) {
        return Err(ModelError::Unstable { detail: "the full car's closed loop is not stable" });
    }
    // the output rows over [x; zr]: accelerations from x' = A x + B_z zr
    let mut rows = [(SVector::<f64, N>::zeros(), SVector::<f64, 4>::zeros()); FULL_CAR_OUTPUTS];
    let accel = |p: (f64, f64)| {
        let r: SVector<f64, N> =
            a.row(7).transpose() + a.row(8).transpose() * p.0 + a.row(9).transpose() * p.1;
        let z: SVector<f64, 4> = m.b_road.row(7).transpose()
            + m.b_road.row(8).transpose() * p.0
            + m.b_road.row(9).transpose() * p.1;
        (r, z)
    };
    rows[0] = (a.row(7).transpose(), m.b_road.row(7).transpose());
    rows[1] = (a.row(8).transpose(), m.b_road.row(8).transpose());
    rows[2] = (a.row(9).transpose(), m.b_road.row(9).transpose());
    rows[3] = accel(m.seat);
    for i in 0..4 {
        let (x, y) = m.levers[i];
        let mut travel = SVector::<f64, N>::zeros();
        travel[0] = 1.0;
        travel[1] = x;
        travel[2] = y;
        travel[3 + i] = -1.0;
        rows[4 + i].0 = travel;
        let mut load = SVector::<f64, N>::zeros();
        load[3 + i] = -m.kt[i] / m.static_load[i];
        rows[8 + i].0 = load;
        rows[8 + i].1[i] = m.kt[i] / m.static_load[i];
        let mut rel = SVector::<f64, N>::zeros();
        rel[7] = 1.0;
        rel[8] = x;
        rel[9] = y;
        let body = rel;
        rel[10 + i] = -1.0;
        rows[12 + i].0 = rel;
        rows[16 + i].0 = body;
    }
    let bz = m.b_road.map(|v| Cx::new(v, 0.0));
    freqs_hz
        .iter()
        .map(|&f| {
            let w = 2.0 * core::f64::consts::PI * f;
            let mut jw_a: SMatrix<Cx, N, N> = a.map(|v| Cx::new(-v, 0.0));
            for i in 0..N {
                jw_a[(i, i)] += Cx::new(0.0, w);
            }
            let x = jw_a
                .lu()
                .solve(&bz)
                .ok_or(ModelError::Unstable { detail: "the full car's response is singular" })?;
            let mut out = [[Cx::new(0.0, 0.0); 4]; FULL_CAR_OUTPUTS];
            for (l, (r, z)) in rows.iter().enumerate() {
                for wheel in 0..4 {
                    let states: Cx = (0..N).map(|s| x[(s, wheel)] * r[s]).sum();
                    out[l][wheel] = states + z[wheel];
                }
            }
            Ok(out)
        })
        .collect()
}
