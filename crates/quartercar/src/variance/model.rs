//! The model's polynomials over a scalar type (`f64`, or dual numbers for the gradients), its
//! poles, and the band integrals with the choice of method.

use core::f64::consts::PI;

use nalgebra::Complex;

use super::RandomResponse;
use super::residues::{PartialFractions, SWITCH};
use crate::band::Band;
use crate::double_double::Dd;
use crate::error::ModelError;
use crate::integral::{
    BandEdges, EPS, QUADRATURE_ACCEPT, fifth_order_weight_errors, fifth_order_weights, inaccurate,
    poles_are_separated, resonance_breaks, spectral_band_quadrature,
};
use crate::output::Output;
use crate::polynomial::{eval_complex, eval_with_derivative, even_square};
use crate::roots::quartic_roots;
use crate::scalar::{Cx, Scalar, cx, lift};
use crate::transfer::Coefficients;

/// The model's polynomials over a scalar type, for all six outputs or for one.
pub(super) struct Model<T> {
    den: [T; 5],
    /// The numerators of the selected outputs (the first `n` entries).
    nums: [[T; 5]; 6],
    n: usize,
    av: f64,
    /// `2 a v sigma^2`
    scale: f64,
    /// The inputs, for the double-double evaluation of the full band.
    inputs: Inputs,
}

/// What the model was built from.
#[derive(Clone, Copy)]
struct Inputs {
    car: crate::vehicle::QuarterCar,
    a: f64,
    sigma: f64,
    speed: f64,
    c: [f64; 2],
    output: Option<Output>,
}

/// Largest running error bound of the `f64` closed form, relative to the value, at which it is
/// returned (the bound is a worst case: a car damped at 1 Ns/m bounds at 1e-11 while its value
/// is within 3e-13 of the oracle); above it the full band is evaluated in double-double.
const FULL_BAND_ACCEPT: f64 = 1e-10;

/// Largest `f64` bound (relative) for which the double-double evaluation, whose rounding is
/// about `1e-16` of `f64`'s, still keeps `1e-10`: beyond it the variance is a
/// `ModelError::NumericalRange`.
const FULL_BAND_EXTENDED_LIMIT: f64 = 1e5;

/// The poles of `Q` and, where they are separated, the partial fractions over them.
pub(super) struct Prepared<T> {
    plain: [Complex<f64>; 5],
    fractions: Option<PartialFractions<T>>,
}

impl<T: Scalar> Model<T> {
    /// All six outputs, or only `output`.
    pub(super) fn new(r: &RandomResponse, c1: T, c2: T, output: Option<Output>) -> Self {
        let coeffs = Coefficients::new(&r.car, c1, c2);
        let av = r.road.a() * r.speed;
        let scale = 2.0 * av * r.road.sigma() * r.road.sigma();
        let (mut nums, n) = (coeffs.num, 6);
        let n = match output {
            Some(o) => {
                nums[0] = coeffs.num[o.index()];
                1
            }
            None => n,
        };
        let inputs = Inputs {
            car: r.car,
            a: r.road.a(),
            sigma: r.road.sigma(),
            speed: r.speed,
            c: [c1.re(), c2.re()],
            output,
        };
        Self { den: coeffs.den, nums, n, av, scale, inputs }
    }

    /// The full-band variances by the closed form (`docs/model.md` §5.2). Each value's running
    /// error bound (rounding in the weights, in `P(s) P(-s)` and in the final sum,
    /// [`fifth_order_weight_errors`]) decides: within [`FULL_BAND_ACCEPT`] of the value, the
    /// `f64` result; within [`FULL_BAND_EXTENDED_LIMIT`], the value evaluated again in
    /// double-double from the car's parameters (the gradient, if any, stays the `f64` one);
    /// beyond, an error. The choice depends on `f64` values only, so the value and gradient
    /// paths choose alike and return the same value.
    fn full_band(&self) -> Result<[T; 6], ModelError> {
        let w = fifth_order_weights(&self.den, T::from(self.av));
        let den_re: [f64; 5] = self.den.map(|c| c.re());
        let w_err = fifth_order_weight_errors(&den_re, self.av);
        let w_re = w.map(|x| x.re().abs());
        let mut out = [T::from(0.0); 6];
        let mut worst = 0.0_f64;
        for (o, num) in out.iter_mut().zip(&self.nums).take(self.n) {
            let c = even_square(num);
            let value =
                (c[0] * w[0] + c[1] * w[1] + c[2] * w[2] + c[3] * w[3] + c[4] * w[4]) * self.scale;
            let c_mag = even_square::<f64>(&num.map(|x| x.re().abs()));
            let mut bound = 0.0;
            for m in 0..5 {
                let cm = c[m].re().abs();
                // the weight's error, the coefficient's rounding (its terms' magnitudes), the sum
                bound += cm * w_err[m] + 4.0 * EPS * c_mag[m] * w_re[m] + 6.0 * EPS * cm * w_re[m];
            }
            let v = value.re();
            let rel = if v > 0.0 { bound * self.scale / v } else { f64::INFINITY };
            worst = worst.max(if rel.is_nan() { f64::INFINITY } else { rel });
            *o = value;
        }
        if worst <= FULL_BAND_ACCEPT {
            return Ok(out);
        }
        if worst > FULL_BAND_EXTENDED_LIMIT {
            return Err(ModelError::NumericalRange {
                detail: "full-band variance (rounding bound relative to the value, double-double \
                         included)",
                value: worst,
            });
        }
        let extended = self.full_band_extended();
        for (o, e) in out.iter_mut().zip(extended).take(self.n) {
            *o = o.with_re(e);
        }
        Ok(out)
    }

    /// The selected full-band variances evaluated in double-double from the car's parameters
    /// (coefficients, road pole and closed form), rounded to `f64`.
    fn full_band_extended(&self) -> [f64; 6] {
        let i = &self.inputs;
        let coeffs = Coefficients::<Dd>::new(&i.car, Dd::from(i.c[0]), Dd::from(i.c[1]));
        let av = Dd::from(i.a) * i.speed;
        let sigma = Dd::from(i.sigma);
        let scale = av * sigma * sigma * 2.0;
        let w = fifth_order_weights(&coeffs.den, av);
        let mut out = [0.0; 6];
        let selected: &[usize] = match i.output {
            Some(o) => &[o.index()],
            None => &[0, 1, 2, 3, 4, 5],
        };
        for (o, &l) in out.iter_mut().zip(selected) {
            let c = even_square(&coeffs.num[l]);
            *o = ((c[0] * w[0] + c[1] * w[1] + c[2] * w[2] + c[3] * w[3] + c[4] * w[4]) * scale)
                .to_f64();
        }
        out
    }

    /// The poles of `Q` (roots of `den`, and `-av`) in `f64` with a bound on each one's error,
    /// and over `T`.
    fn poles(&self) -> ([Complex<f64>; 5], [f64; 5], [Cx<T>; 5]) {
        let den_re: [f64; 5] = self.den.map(|c| c.re());
        let r = quartic_roots(den_re[3], den_re[2], den_re[1], den_re[0]);
        let plain = [r[0], r[1], r[2], r[3], Complex::new(-self.av, 0.0)];
        let zero = T::from(0.0);
        let mut lifted = [cx(T::from(-self.av), zero); 5];
        let mut delta = [0.0; 5];
        let abs_den = den_re.map(f64::abs);
        for (i, &root) in r.iter().enumerate() {
            // the Newton correction, and the noise floor of evaluating den at the root
            let (value, slope) = eval_with_derivative(&den_re, root);
            let noise = 4.0 * EPS * abs_den.iter().rev().fold(0.0, |acc, c| acc * root.norm() + c);
            delta[i] = (value.norm() + noise) / slope.norm();
            if !T::CARRIES_DERIVATIVES {
                lifted[i] = lift(root);
                continue;
            }
            // The derivative of the root is the implicit-function one, -den_c(p) / den_s(p): the
            // derivative part of one Newton step in dual arithmetic. Its value part (a further
            // Newton correction) is dropped so the roots stay exact conjugate pairs.
            let z: Cx<T> = lift(root);
            let step = eval_complex(&self.den, z) / lift::<T>(slope);
            let step_derivative =
                cx(step.re - T::from(step.re.re()), step.im - T::from(step.im.re()));
            lifted[i] = z - step_derivative;
        }
        (plain, delta, lifted)
    }

    /// The poles and partial fractions shared by every band.
    pub(super) fn prepare(&self) -> Prepared<T> {
        let (plain, delta, poles) = self.poles();
        let fractions = poles_are_separated(&plain)
            .then(|| PartialFractions::new(&plain, &delta, &poles, &self.nums[..self.n]));
        Prepared { plain, fractions }
    }

    /// Whether the poles are separated enough for the partial fractions.
    #[cfg(test)]
    pub(super) fn uses_partial_fractions(&self) -> bool {
        self.prepare().fractions.is_some()
    }

    /// The partial-fraction values and error bounds of one band (`None` for coincident poles).
    #[cfg(test)]
    pub(super) fn partial_fraction_bounds(&self, band: Band) -> Option<([f64; 6], [f64; 6])> {
        let edges = BandEdges { w1: band.w1(), w2: band.w2() };
        let (v, e) = self.prepare().fractions?.integrate(edges, self.scale / PI);
        Some((v.map(|x| x.re()), e))
    }

    /// The selected variances over one band (no allocation on the closed-form paths).
    pub(super) fn band(&self, band: Band) -> Result<[T; 6], ModelError> {
        if band.is_full() {
            return self.full_band();
        }
        self.band_in(&self.prepare(), band)
    }

    /// The selected variances over each band, sharing the poles and residues.
    pub(super) fn bands(&self, bands: &[Band]) -> Result<Vec<[T; 6]>, ModelError> {
        let prepared = self.prepare();
        bands.iter().map(|&band| self.band_in(&prepared, band)).collect()
    }

    /// One band: the partial-fraction sum of each output where its error bound is within
    /// [`SWITCH`] of its (positive) value, adaptive quadrature elsewhere. The choice depends on
    /// `f64` values only, so the value and gradient paths choose alike.
    fn band_in(&self, prepared: &Prepared<T>, band: Band) -> Result<[T; 6], ModelError> {
        if band.is_full() {
            return self.full_band();
        }
        let zero = T::from(0.0);
        let k = self.scale / PI;
        let edges = BandEdges { w1: band.w1(), w2: band.w2() };
        let (mut out, error) = match &prepared.fractions {
            Some(pf) => pf.integrate(edges, k),
            None => ([zero; 6], [f64::INFINITY; 6]),
        };
        let mut full = None;
        for l in 0..self.n {
            let v = out[l].re();
            if !(v > 0.0 && error[l] <= SWITCH * v) {
                out[l] = match self.open_band_complement(l, band, &prepared.plain, &mut full)? {
                    Some(x) => x,
                    None => self.quadrature(l, band, &prepared.plain)?,
                };
            }
        }
        Ok(out)
    }

    /// An open band `[f1, inf)` as the full band (the guarded closed form) less `[0, f1)` by
    /// quadrature, when that low part is at most half the full variance (so the difference
    /// loses at most one bit): the low band holds no resonance above `f1`, which is where the
    /// quadrature of the open band itself can be optimistic about its error (a lightly damped
    /// mode far below a large real pole). `None` for other bands, or when the complement does
    /// not apply. `full` caches the full-band values across outputs.
    fn open_band_complement(
        &self,
        l: usize,
        band: Band,
        plain: &[Complex<f64>; 5],
        full: &mut Option<[T; 6]>,
    ) -> Result<Option<T>, ModelError> {
        if band.f2_hz().is_finite() || band.f1_hz() <= 0.0 {
            return Ok(None);
        }
        let total = match full {
            Some(f) => f[l],
            None => {
                let f = self.full_band()?;
                *full = Some(f);
                f[l]
            }
        };
        let Ok(low_band) = Band::new(0.0, band.f1_hz()) else { return Ok(None) };
        let Ok(low) = self.quadrature(l, low_band, plain) else { return Ok(None) };
        if total.re() > 0.0 && low.re() <= 0.5 * total.re() {
            Ok(Some(total - low))
        } else {
            Ok(None)
        }
    }

    /// The band integral of output `l` by adaptive quadrature, or
    /// [`ModelError::InaccurateBand`] if its error bound exceeds [`QUADRATURE_ACCEPT`].
    fn quadrature(&self, l: usize, band: Band, plain: &[Complex<f64>; 5]) -> Result<T, ModelError> {
        let breaks = resonance_breaks(plain);
        let quad =
            spectral_band_quadrature(&self.nums[l], &self.q(), band.w1(), band.w2(), &breaks);
        let rel = quad.relative_error();
        if rel.is_nan() || rel > QUADRATURE_ACCEPT {
            return Err(inaccurate(band.w1(), band.w2(), rel));
        }
        Ok(quad.value * (self.scale / PI))
    }

    /// `Q = den (s + av)`, ascending.
    fn q(&self) -> [T; 6] {
        let d = self.den;
        let mut q = [T::from(0.0); 6];
        for i in 0..5 {
            q[i] += d[i] * self.av;
            q[i + 1] += d[i];
        }
        q
    }
}

/// Largest (and inverse of the smallest) magnitude a non-zero model coefficient may have: the
/// closed forms multiply up to about eight of them, which stays finite in `f64` below
/// `1e30^8 = 1e240`. Vehicle-dynamics values are many orders of magnitude inside.
const COEFFICIENT_RANGE: f64 = 1e30;

/// Rejects parameter combinations whose coefficients leave [`COEFFICIENT_RANGE`]: every
/// coefficient must be below it in magnitude, and the ones the closed forms divide by (the
/// denominator's, which are all positive for valid input, and the road's pole and intensity) must
/// also be above its inverse. Tiny numerator coefficients are harmless (they only vanish).
pub(super) fn check_range(
    c: &Coefficients<f64>,
    road: &crate::road::Road,
    speed: f64,
) -> Result<(), ModelError> {
    let av = road.a() * speed;
    let bounded_below = |v: f64| (1.0 / COEFFICIENT_RANGE..=COEFFICIENT_RANGE).contains(&v.abs());
    for &value in &c.den[..4] {
        if !bounded_below(value) {
            return Err(ModelError::NumericalRange { detail: "denominator", value });
        }
    }
    for &value in c.num.as_flattened() {
        if value.abs() > COEFFICIENT_RANGE || value.is_nan() {
            return Err(ModelError::NumericalRange { detail: "numerator", value });
        }
    }
    for (detail, value) in
        [("road pole a v", av), ("road variance sigma^2 a v", road.sigma() * road.sigma() * av)]
    {
        if !bounded_below(value) {
            return Err(ModelError::NumericalRange { detail, value });
        }
    }
    Ok(())
}

/// Routh-Hurwitz test of the monic quartic `den`.
pub(super) fn check_hurwitz(den: &[f64; 5]) -> Result<(), ModelError> {
    let [a0, a1, a2, a3, _] = *den;
    let ok = a0 > 0.0
        && a1 > 0.0
        && a2 > 0.0
        && a3 > 0.0
        && a3 * a2 - a1 > 0.0
        && (a3 * a2 - a1) * a1 - a3 * a3 * a0 > 0.0;
    if ok { Ok(()) } else { Err(ModelError::Unstable { detail: "Routh-Hurwitz test of den(s)" }) }
}
