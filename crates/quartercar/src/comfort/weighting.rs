//! The frequency weightings of ISO 2631-1 (1997), Annex A, as rational transfer functions in the
//! Laplace variable `s` `rad/s` (parameters as tabulated in ISO 8041, Table 3.1 of its annex).
//!
//! ```text
//! W(s) = K H_h(s) H_l(s) H_t(s) H_s(s)
//! H_h = s^2 / (s^2 + w1 s / Q1 + w1^2)                  band-limiting high-pass
//! H_l = w2^2 / (s^2 + w2 s / Q2 + w2^2)                 band-limiting low-pass
//! H_t = (1 + s / w3) / (1 + s / (Q4 w4) + s^2 / w4^2)   acceleration-velocity transition
//! H_s = (s^2 + w5 s / Q5 + w5^2) / (s^2 + w6 s / Q6 + w6^2)   upward step (W_k only)
//! ```
//!
//! with `w_i = 2 pi f_i`. `W_k` (vertical, seated, standing, recumbent: the axis of a car body's
//! heave): `f1 = 0.4`, `Q1 = Q2 = 1/sqrt(2)`, `f2 = 100`, `f3 = f4 = 12.5` Hz, `Q4 = 0.63`,
//! `f5 = 2.37` Hz, `Q5 = 0.91`, `f6 = 3.35` Hz, `Q6 = 0.91`, `K = 1`. `W_d` (horizontal): the same
//! band limits, `f3 = f4 = 2` Hz, `Q4 = 0.63`, no upward step. The upward step has unit gain at
//! high frequency and `(f5 / f6)^2` at low frequency, so `|W_k|` is 0.482 at 1 Hz and peaks at
//! about 1.05 near 6 Hz.

use core::f64::consts::{PI, SQRT_2};

use nalgebra::Complex;

use crate::scalar::Arithmetic;

/// An ISO 2631-1 frequency weighting.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Weighting {
    /// `W_k`: vertical acceleration (z axis) for comfort and health.
    Wk,
    /// `W_d`: horizontal acceleration (x, y axes).
    Wd,
}

/// A weighting as a ratio of polynomials, ascending coefficients in `s` `rad/s`.
#[derive(Debug, Clone, PartialEq)]
pub struct WeightingFilter {
    /// Numerator `num[k] s^k`.
    pub num: Vec<f64>,
    /// Denominator `den[k] s^k`.
    pub den: Vec<f64>,
}

/// Product of two ascending polynomials over any scalar (empty if either is).
pub(super) fn multiply<T: Arithmetic>(a: &[T], b: &[T]) -> Vec<T> {
    if a.is_empty() || b.is_empty() {
        return Vec::new();
    }
    let mut out = vec![T::from(0.0); a.len() + b.len() - 1];
    for (i, &x) in a.iter().enumerate() {
        for (j, &y) in b.iter().enumerate() {
            out[i + j] += x * y;
        }
    }
    out
}

impl Weighting {
    /// The standard's name: `"Wk"` or `"Wd"`.
    pub const fn name(self) -> &'static str {
        match self {
            Self::Wk => "Wk",
            Self::Wd => "Wd",
        }
    }

    /// The weighting as a cascade of second-order sections `(num, den)`, ascending coefficients
    /// in `s` `rad/s`, each denominator monic: `H_h`, `H_l`, `H_t` and (`W_k` only) `H_s` of the
    /// module documentation, in that order; their product is [`Self::filter`].
    pub fn sections(self) -> Vec<([f64; 3], [f64; 3])> {
        let w = |f: f64| 2.0 * PI * f;
        let (w1, q1, w2, q2) = (w(0.4), 1.0 / SQRT_2, w(100.0), 1.0 / SQRT_2);
        let (w3, w4, q4) = match self {
            Self::Wk => (w(12.5), w(12.5), 0.63),
            Self::Wd => (w(2.0), w(2.0), 0.63),
        };
        let mut out = vec![
            // H_h = s^2 / (s^2 + w1 s/Q1 + w1^2), H_l = w2^2 / (s^2 + w2 s/Q2 + w2^2)
            ([0.0, 0.0, 1.0], [w1 * w1, w1 / q1, 1.0]),
            ([w2 * w2, 0.0, 0.0], [w2 * w2, w2 / q2, 1.0]),
            // H_t = (1 + s/w3) / (1 + s/(Q4 w4) + s^2/w4^2) = (w4^2 / w3)(s + w3) / (s^2 + w4 s/Q4 + w4^2)
            ([w4 * w4, w4 * w4 / w3, 0.0], [w4 * w4, w4 / q4, 1.0]),
        ];
        if self == Self::Wk {
            let (w5, q5, w6, q6) = (w(2.37), 0.91, w(3.35), 0.91);
            out.push(([w5 * w5, w5 / q5, 1.0], [w6 * w6, w6 / q6, 1.0]));
        }
        out
    }

    /// The weighting's transfer function `W(s)` as polynomials (degree 5 over 8 for `W_k`, 3 over
    /// 6 for `W_d`: strictly proper, stable): the product of [`Self::sections`].
    pub fn filter(self) -> WeightingFilter {
        let (mut num, mut den) = (vec![1.0], vec![1.0]);
        for (n, d) in self.sections() {
            num = multiply(&num, &n);
            den = multiply(&den, &d);
        }
        // drop the leading zeros of the numerator (H_l, H_t are of lower degree)
        while num.len() > 1 && num.last() == Some(&0.0) {
            num.pop();
        }
        WeightingFilter { num, den }
    }

    /// `|W(j 2 pi f)|` at `f` `Hz`.
    pub fn magnitude_at_hz(self, f_hz: f64) -> f64 {
        self.filter().at_hz(f_hz).norm()
    }
}

impl WeightingFilter {
    /// `W(j 2 pi f)` at `f` `Hz`.
    pub fn at_hz(&self, f_hz: f64) -> Complex<f64> {
        let s = Complex::new(0.0, 2.0 * PI * f_hz);
        let horner = |p: &[f64]| p.iter().rev().fold(Complex::new(0.0, 0.0), |acc, &c| acc * s + c);
        horner(&self.num) / horner(&self.den)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// `W_k` of ISO 2631-1 (1997) Table 3 (factors x 1000) at the nominal one-third-octave
    /// frequencies 0.1-400 Hz, and `W_d` of the same table at 0.5-8 Hz (at the exact centres
    /// `10^(n/10)` the formula differs from the table by up to 2.5 %: the table is the
    /// weighting at the nominal frequencies).
    const WK_TABLE: [(f64, f64); 37] = [
        (0.1, 31.2),
        (0.125, 48.6),
        (0.16, 79.0),
        (0.2, 121.0),
        (0.25, 182.0),
        (0.315, 263.0),
        (0.4, 352.0),
        (0.5, 418.0),
        (0.63, 459.0),
        (0.8, 477.0),
        (1.0, 482.0),
        (1.25, 484.0),
        (1.6, 494.0),
        (2.0, 531.0),
        (2.5, 631.0),
        (3.15, 804.0),
        (4.0, 967.0),
        (5.0, 1039.0),
        (6.3, 1054.0),
        (8.0, 1036.0),
        (10.0, 988.0),
        (12.5, 902.0),
        (16.0, 768.0),
        (20.0, 636.0),
        (25.0, 513.0),
        (31.5, 405.0),
        (40.0, 314.0),
        (50.0, 246.0),
        (63.0, 186.0),
        (80.0, 132.0),
        (100.0, 88.7),
        (125.0, 54.0),
        (160.0, 28.5),
        (200.0, 15.2),
        (250.0, 7.9),
        (315.0, 3.98),
        (400.0, 1.95),
    ];
    const WD_TABLE: [(f64, f64); 5] =
        [(0.5, 853.0), (1.0, 1011.0), (2.0, 890.0), (4.0, 512.0), (8.0, 253.0)];

    #[test]
    fn magnitudes_match_the_standards_table() {
        let mut worst = 0.0_f64;
        for (weighting, table) in [(Weighting::Wk, &WK_TABLE[..]), (Weighting::Wd, &WD_TABLE[..])] {
            for &(f, factor) in table {
                let m = 1000.0 * weighting.magnitude_at_hz(f);
                let rel = (m - factor).abs() / factor;
                worst = worst.max(rel);
                // the table gives three figures (measured worst: 2.8e-3, 132.37 for 132 at 80 Hz)
                assert!(rel < 3e-3, "{} at {f} Hz: {m} vs {factor}", weighting.name());
            }
        }
        eprintln!("worst relative deviation from the table: {worst:.2e}");
    }

    #[test]
    fn hand_computed_values_and_shape() {
        // |W_k(1 Hz)| from the factors by hand: 0.987 (high-pass) x 0.488 (upward step)
        assert!((Weighting::Wk.magnitude_at_hz(1.0) - 0.482).abs() < 1e-3);
        let f = Weighting::Wk.filter();
        assert_eq!((f.num.len(), f.den.len()), (6, 9));
        let f = Weighting::Wd.filter();
        assert_eq!((f.num.len(), f.den.len()), (4, 7));
    }
}
