//! Double-double numbers: a value as the unevaluated sum `hi + lo` of two `f64`, about 32
//! significant digits (unit roundoff about `1.2e-32`), by the error-free transformations of
//! Knuth (two-sum) and Dekker (two-product, here with a fused multiply-add): D. H. Bailey, Y.
//! Hida, X. S. Li, "Algorithms for quad-double precision floating point arithmetic", ARITH-15
//! (2001). Only the field operations the closed form of the full band needs
//! ([`crate::scalar::Arithmetic`]); the fallback of `crate::variance` for the cars whose
//! variance is too sensitive to rounding for `f64` (`docs/model.md` §5.2).

use core::ops::{Add, AddAssign, Div, Mul, MulAssign, Neg, Sub, SubAssign};

use crate::scalar::Arithmetic;

/// `hi + lo` with `|lo| <= ulp(hi) / 2`.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Dd {
    /// The leading part.
    pub hi: f64,
    /// The trailing part.
    pub lo: f64,
}

#[inline]
fn two_sum(a: f64, b: f64) -> (f64, f64) {
    let s = a + b;
    let bb = s - a;
    (s, (a - (s - bb)) + (b - bb))
}

#[inline]
fn quick_two_sum(a: f64, b: f64) -> (f64, f64) {
    let s = a + b;
    (s, b - (s - a))
}

#[inline]
fn two_prod(a: f64, b: f64) -> (f64, f64) {
    let p = a * b;
    (p, a.mul_add(b, -p))
}

impl Dd {
    /// The value rounded to `f64`.
    #[inline]
    pub fn to_f64(self) -> f64 {
        self.hi + self.lo
    }
}

impl From<f64> for Dd {
    #[inline]
    fn from(x: f64) -> Self {
        Self { hi: x, lo: 0.0 }
    }
}

impl Add for Dd {
    type Output = Self;
    #[inline]
    fn add(self, y: Self) -> Self {
        let (s, e) = two_sum(self.hi, y.hi);
        let (t, f) = two_sum(self.lo, y.lo);
        let (s, e) = quick_two_sum(s, e + t);
        let (hi, lo) = quick_two_sum(s, e + f);
        Self { hi, lo }
    }
}
impl Neg for Dd {
    type Output = Self;
    #[inline]
    fn neg(self) -> Self {
        Self { hi: -self.hi, lo: -self.lo }
    }
}
impl Sub for Dd {
    type Output = Self;
    #[inline]
    fn sub(self, y: Self) -> Self {
        self + (-y)
    }
}
impl Mul for Dd {
    type Output = Self;
    #[inline]
    fn mul(self, y: Self) -> Self {
        let (p, e) = two_prod(self.hi, y.hi);
        let (hi, lo) = quick_two_sum(p, e + (self.hi * y.lo + self.lo * y.hi));
        Self { hi, lo }
    }
}
impl Div for Dd {
    type Output = Self;
    #[inline]
    fn div(self, y: Self) -> Self {
        // long division: three f64 quotient digits
        let q1 = self.hi / y.hi;
        let r = self - y * Self::from(q1);
        let q2 = r.hi / y.hi;
        let r = r - y * Self::from(q2);
        let q3 = r.hi / y.hi;
        let (hi, lo) = quick_two_sum(q1, q2);
        Self { hi, lo } + Self::from(q3)
    }
}
macro_rules! with_f64 {
    ($($tr:ident $m:ident),*) => {$(
        impl $tr<f64> for Dd {
            type Output = Self;
            #[inline]
            fn $m(self, y: f64) -> Self {
                $tr::$m(self, Self::from(y))
            }
        }
    )*};
}
with_f64!(Add add, Sub sub, Mul mul, Div div);
impl AddAssign for Dd {
    #[inline]
    fn add_assign(&mut self, y: Self) {
        *self = *self + y;
    }
}
impl SubAssign for Dd {
    #[inline]
    fn sub_assign(&mut self, y: Self) {
        *self = *self - y;
    }
}
impl MulAssign for Dd {
    #[inline]
    fn mul_assign(&mut self, y: Self) {
        *self = *self * y;
    }
}

impl Arithmetic for Dd {
    #[inline]
    fn recip(self) -> Self {
        Self::from(1.0) / self
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn keeps_what_f64_loses() {
        // (1 + 2^-60) - 1 = 2^-60, lost entirely in f64
        let tiny = 2f64.powi(-60);
        let x = Dd::from(1.0) + Dd::from(tiny) - Dd::from(1.0);
        assert_eq!(x.to_f64(), tiny);
        // 1/3 * 3 = 1 to about 1e-32
        let third = Dd::from(1.0) / Dd::from(3.0);
        let one = third * 3.0;
        assert!((one - Dd::from(1.0)).to_f64().abs() < 1e-31);
        // (1 + 1e-17)^2 - 1 = 2e-17 + 1e-34
        let a = Dd { hi: 1.0, lo: 1e-17 };
        let d = a * a - Dd::from(1.0);
        assert!((d.to_f64() - 2e-17).abs() < 1e-31, "{d:?}");
        assert_eq!(Dd::from(2.0).recip().to_f64(), 0.5);
    }
}
