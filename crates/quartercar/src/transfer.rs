//! Transfer functions from the road displacement to the six outputs (paper eq. 8-9,
//! `docs/model.md` §3).
//!
//! With `K = kt / (ms mu)` the common denominator is
//!
//! ```text
//! den(s) = s^4 + (c1/mu + (c1 + c2)/ms) s^3 + ((k + kt)/mu + k/ms) s^2 + K (c1 + c2) s + K k
//! ```
//!
//! and the numerators are
//!
//! | output | `num(s)` |
//! |---|---|
//! | `sprung_accel` | `K c1 s^3 + K k s^2` |
//! | `rel_velocity` | `-(kt/mu) s^3 - K c2 s^2` |
//! | `sprung_velocity` | `K c1 s^2 + K k s` |
//! | `rattle_space` | `-(kt/mu) s^2 - K c2 s` |
//! | `tyre_deflection` | `-s^4 - (c1/mu + (c1 + c2)/ms) s^3 - (k (ms + mu)/(ms mu)) s^2` |
//! | `dynamic_load` | `-(kt / ((ms + mu) g)) num_tyre_deflection(s)` |

use nalgebra::Complex;

use crate::damping::Damping;
use crate::output::Output;
use crate::scalar::Arithmetic;
use crate::vehicle::{GRAVITY, QuarterCar};

/// Ascending coefficients of the denominator (degree 4) and of the six numerators (degree <= 4),
/// over any scalar type.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Coefficients<T> {
    /// `den[k]` multiplies `s^k`; `den[4] = 1`.
    pub den: [T; 5],
    /// `num[l][k]` multiplies `s^k` in output `l`'s numerator.
    pub num: [[T; 5]; 6],
}

impl<T: Arithmetic> Coefficients<T> {
    /// The coefficients for damping `(c1, c2)` `Ns/m`, every operation in `T` (for `f64` and
    /// the dual numbers the same operations as on plain `f64` parameters; in double-double the
    /// coefficients keep about 32 digits).
    pub fn new(car: &QuarterCar, c1: T, c2: T) -> Self {
        let [ms, mu, k, kt] = [car.ms(), car.mu(), car.k(), car.kt()].map(T::from);
        let (z, one) = (T::from(0.0), T::from(1.0));
        let big_k = kt / (ms * mu);
        let c12 = c1 + c2;
        let b3 = c1 * (one / mu) + c12 * (one / ms);
        let den = [big_k * k, c12 * big_k, (k + kt) / mu + k / ms, b3, one];
        let tyre = [z, z, -k * (ms + mu) / (ms * mu), -b3, -one];
        let dl = -kt / ((ms + mu) * GRAVITY);
        let num = [
            [z, z, big_k * k, c1 * big_k, z],
            [z, z, -c2 * big_k, -kt / mu, z],
            [z, big_k * k, c1 * big_k, z, z],
            [z, -c2 * big_k, -kt / mu, z, z],
            tyre,
            tyre.map(|c| c * dl),
        ];
        Self { den, num }
    }
}

/// The transfer function `H(s) = num(s) / den(s)` from road displacement `zr` `m` to one output.
///
/// Coefficients are ascending (`num[k]` multiplies `s^k`), `s` in rad/s.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TransferFunction {
    /// Which output this is.
    pub output: Output,
    /// Numerator coefficients, ascending powers of `s`.
    pub num: [f64; 5],
    /// Denominator coefficients, ascending powers of `s` (monic: `den[4] = 1`).
    pub den: [f64; 5],
}

impl TransferFunction {
    /// The transfer function of `output` for the given car and damping.
    pub fn new(car: &QuarterCar, damping: Damping, output: Output) -> Self {
        let c = Coefficients::<f64>::new(car, damping.c1(), damping.c2());
        Self { output, num: c.num[output.index()], den: c.den }
    }

    /// All six transfer functions, in [`Output::ALL`] order.
    pub fn all(car: &QuarterCar, damping: Damping) -> [Self; 6] {
        let c = Coefficients::<f64>::new(car, damping.c1(), damping.c2());
        Output::ALL.map(|o| Self { output: o, num: c.num[o.index()], den: c.den })
    }

    /// `H(s)` at a complex Laplace variable `s` `rad/s`.
    pub fn eval(&self, s: Complex<f64>) -> Complex<f64> {
        let horner =
            |p: &[f64; 5]| p.iter().rev().fold(Complex::new(0.0, 0.0), |acc, &c| acc * s + c);
        horner(&self.num) / horner(&self.den)
    }

    /// The frequency response `H(j 2 pi f)` at `f` `Hz`.
    pub fn at_hz(&self, f_hz: f64) -> Complex<f64> {
        self.eval(Complex::new(0.0, 2.0 * core::f64::consts::PI * f_hz))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn static_gains() {
        // At s -> 0 the body follows the road: zs/zr -> 1, so zs'/(s zr) -> 1 and the
        // accelerations and deflections vanish.
        let car = QuarterCar::default();
        let d = Damping::new(1500.0, 800.0).unwrap();
        let s = Complex::new(0.0, 1e-6);
        let h = TransferFunction::new(&car, d, Output::SprungVelocity).eval(s);
        assert!((h / s - 1.0).norm() < 1e-5);
        for o in [Output::SprungAccel, Output::RattleSpace, Output::TyreDeflection] {
            assert!(TransferFunction::new(&car, d, o).eval(s).norm() < 1e-5);
        }
        // At high frequency the tyre deflection follows -zr.
        let big = Complex::new(0.0, 1e6);
        let h5 = TransferFunction::new(&car, d, Output::TyreDeflection).eval(big);
        assert!((h5 + 1.0).norm() < 1e-3);
    }

    #[test]
    fn rel_velocity_is_s_times_rattle_space() {
        let car = QuarterCar::default();
        let d = Damping::new(700.0, 2500.0).unwrap();
        let s = Complex::new(-0.3, 7.0);
        let h2 = TransferFunction::new(&car, d, Output::RelVelocity).eval(s);
        let h4 = TransferFunction::new(&car, d, Output::RattleSpace).eval(s);
        assert!((h2 - s * h4).norm() < 1e-12 * h2.norm());
    }
}
