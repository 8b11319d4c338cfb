//! The number types the model is generic over: `f64` for values, and [`Grad2`], a forward-mode
//! dual number carrying the two partial derivatives with respect to `(c1, c2)`, for exact
//! gradients; plus a minimal complex type over either.
//!
//! `Grad2` is written here rather than taken from the num-dual crate: num-dual's vector duals
//! keep their derivative in an `Option` of a nalgebra vector, which made the band-limited variance
//! with gradient about ten times slower than this plain struct (measured with `cargo bench --bench
//! variance`; the complex arithmetic of the partial fractions is where the time goes).

use core::ops::{Add, AddAssign, Div, Mul, MulAssign, Neg, Sub, SubAssign};

/// The arithmetic the closed forms need: field operations, with `f64` on the right, and `1/x`.
pub trait Arithmetic:
    Copy
    + core::fmt::Debug
    + From<f64>
    + Add<Output = Self>
    + Sub<Output = Self>
    + Mul<Output = Self>
    + Div<Output = Self>
    + Neg<Output = Self>
    + Add<f64, Output = Self>
    + Sub<f64, Output = Self>
    + Mul<f64, Output = Self>
    + Div<f64, Output = Self>
    + AddAssign
    + SubAssign
    + MulAssign
{
    /// `1 / self`.
    fn recip(self) -> Self;
}

/// A real number the model can be evaluated with (its band integrals too).
pub trait Scalar: Arithmetic {
    /// Whether the type carries derivatives (lets the value-only path skip derivative work).
    const CARRIES_DERIVATIVES: bool;
    /// The value (real part of a dual number).
    fn re(self) -> f64;
    /// The same number with its value replaced by `v` (derivatives kept).
    fn with_re(self, v: f64) -> Self;
    /// `atan2(self, x)`.
    fn atan2(self, x: Self) -> Self;
    /// `ln(1 + self)`.
    fn ln_1p(self) -> Self;
}

impl Arithmetic for f64 {
    #[inline]
    fn recip(self) -> Self {
        1.0 / self
    }
}

impl Scalar for f64 {
    const CARRIES_DERIVATIVES: bool = false;
    #[inline]
    fn re(self) -> f64 {
        self
    }
    #[inline]
    fn with_re(self, v: f64) -> Self {
        v
    }
    #[inline]
    fn atan2(self, x: Self) -> Self {
        f64::atan2(self, x)
    }
    #[inline]
    fn ln_1p(self) -> Self {
        f64::ln_1p(self)
    }
}

/// A dual number `v + d[0] e1 + d[1] e2` with `e_i e_j = 0`: the value and the partial
/// derivatives with respect to two inputs, propagated exactly by the chain rule.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Grad2 {
    /// The value.
    pub v: f64,
    /// The two partial derivatives.
    pub d: [f64; 2],
}

impl Grad2 {
    /// A constant (zero derivatives).
    #[inline]
    pub const fn constant(v: f64) -> Self {
        Self { v, d: [0.0, 0.0] }
    }

    /// The input variable number `i` (0 or 1) with value `v`.
    #[inline]
    pub const fn variable(v: f64, i: usize) -> Self {
        let mut d = [0.0, 0.0];
        d[i] = 1.0;
        Self { v, d }
    }

    /// `f(self)` given `f(v)` and `f'(v)`.
    #[inline]
    fn chain(self, f: f64, df: f64) -> Self {
        Self { v: f, d: [self.d[0] * df, self.d[1] * df] }
    }
}

impl From<f64> for Grad2 {
    #[inline]
    fn from(v: f64) -> Self {
        Self::constant(v)
    }
}

impl Add for Grad2 {
    type Output = Self;
    #[inline]
    fn add(self, o: Self) -> Self {
        Self { v: self.v + o.v, d: [self.d[0] + o.d[0], self.d[1] + o.d[1]] }
    }
}
impl Sub for Grad2 {
    type Output = Self;
    #[inline]
    fn sub(self, o: Self) -> Self {
        Self { v: self.v - o.v, d: [self.d[0] - o.d[0], self.d[1] - o.d[1]] }
    }
}
impl Mul for Grad2 {
    type Output = Self;
    #[inline]
    fn mul(self, o: Self) -> Self {
        Self {
            v: self.v * o.v,
            d: [self.d[0] * o.v + self.v * o.d[0], self.d[1] * o.v + self.v * o.d[1]],
        }
    }
}
impl Div for Grad2 {
    type Output = Self;
    #[inline]
    fn div(self, o: Self) -> Self {
        // the value as f64 division gives it, so that value and gradient paths agree bit for bit
        let inv = 1.0 / o.v;
        let v = self.v / o.v;
        Self { v, d: [(self.d[0] - v * o.d[0]) * inv, (self.d[1] - v * o.d[1]) * inv] }
    }
}
impl Neg for Grad2 {
    type Output = Self;
    #[inline]
    fn neg(self) -> Self {
        Self { v: -self.v, d: [-self.d[0], -self.d[1]] }
    }
}
impl Add<f64> for Grad2 {
    type Output = Self;
    #[inline]
    fn add(self, o: f64) -> Self {
        Self { v: self.v + o, d: self.d }
    }
}
impl Sub<f64> for Grad2 {
    type Output = Self;
    #[inline]
    fn sub(self, o: f64) -> Self {
        Self { v: self.v - o, d: self.d }
    }
}
impl Mul<f64> for Grad2 {
    type Output = Self;
    #[inline]
    fn mul(self, o: f64) -> Self {
        Self { v: self.v * o, d: [self.d[0] * o, self.d[1] * o] }
    }
}
impl Div<f64> for Grad2 {
    type Output = Self;
    #[inline]
    fn div(self, o: f64) -> Self {
        let inv = 1.0 / o;
        Self { v: self.v / o, d: [self.d[0] * inv, self.d[1] * inv] }
    }
}
impl AddAssign for Grad2 {
    #[inline]
    fn add_assign(&mut self, o: Self) {
        *self = *self + o;
    }
}
impl SubAssign for Grad2 {
    #[inline]
    fn sub_assign(&mut self, o: Self) {
        *self = *self - o;
    }
}
impl MulAssign for Grad2 {
    #[inline]
    fn mul_assign(&mut self, o: Self) {
        *self = *self * o;
    }
}

impl Arithmetic for Grad2 {
    #[inline]
    fn recip(self) -> Self {
        let r = 1.0 / self.v;
        self.chain(r, -r * r)
    }
}

impl Scalar for Grad2 {
    const CARRIES_DERIVATIVES: bool = true;
    #[inline]
    fn re(self) -> f64 {
        self.v
    }
    #[inline]
    fn with_re(self, v: f64) -> Self {
        Self { v, d: self.d }
    }
    #[inline]
    fn atan2(self, x: Self) -> Self {
        // d atan2(y, x) = (x dy - y dx) / (x^2 + y^2)
        let r2 = self.v * self.v + x.v * x.v;
        let (gy, gx) = (x.v / r2, -self.v / r2);
        Self {
            v: self.v.atan2(x.v),
            d: [gy * self.d[0] + gx * x.d[0], gy * self.d[1] + gx * x.d[1]],
        }
    }
    #[inline]
    fn ln_1p(self) -> Self {
        self.chain(self.v.ln_1p(), 1.0 / (1.0 + self.v))
    }
}

/// `(c1, c2)` as dual numbers seeded for the gradient with respect to both.
pub(crate) fn seeded(c1: f64, c2: f64) -> (Grad2, Grad2) {
    (Grad2::variable(c1, 0), Grad2::variable(c2, 1))
}

/// A complex number over a [`Scalar`] (only what the partial fractions need).
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Cx<T> {
    /// Real part.
    pub re: T,
    /// Imaginary part.
    pub im: T,
}

/// `re + j im`.
#[inline]
pub(crate) fn cx<T>(re: T, im: T) -> Cx<T> {
    Cx { re, im }
}

/// A complex `f64` lifted to the scalar type (zero derivative).
#[inline]
pub(crate) fn lift<T: Scalar>(z: nalgebra::Complex<f64>) -> Cx<T> {
    Cx { re: T::from(z.re), im: T::from(z.im) }
}

impl<T: Scalar> Cx<T> {
    /// `|z|^2`.
    #[inline]
    pub fn norm_sqr(self) -> T {
        self.re * self.re + self.im * self.im
    }
    /// `1 / z`.
    #[inline]
    pub fn inv(self) -> Self {
        let n = self.norm_sqr().recip();
        Self { re: self.re * n, im: -(self.im * n) }
    }
    /// `z^2`.
    #[inline]
    pub fn square(self) -> Self {
        Self { re: self.re * self.re - self.im * self.im, im: self.re * self.im * 2.0 }
    }
    /// `z * s` for a real scalar `s`.
    #[inline]
    pub fn scale(self, s: T) -> Self {
        Self { re: self.re * s, im: self.im * s }
    }
    /// `z + s` for a real scalar `s`.
    #[inline]
    pub fn add_real(self, s: T) -> Self {
        Self { re: self.re + s, im: self.im }
    }
}

impl<T: Scalar> Add for Cx<T> {
    type Output = Self;
    #[inline]
    fn add(self, o: Self) -> Self {
        Self { re: self.re + o.re, im: self.im + o.im }
    }
}
impl<T: Scalar> Sub for Cx<T> {
    type Output = Self;
    #[inline]
    fn sub(self, o: Self) -> Self {
        Self { re: self.re - o.re, im: self.im - o.im }
    }
}
impl<T: Scalar> Mul for Cx<T> {
    type Output = Self;
    #[inline]
    fn mul(self, o: Self) -> Self {
        Self { re: self.re * o.re - self.im * o.im, im: self.re * o.im + self.im * o.re }
    }
}
impl<T: Scalar> Div for Cx<T> {
    type Output = Self;
    #[inline]
    #[allow(clippy::suspicious_arithmetic_impl)] // a / b = a * (1 / b)
    fn div(self, o: Self) -> Self {
        self * o.inv()
    }
}
impl<T: Scalar> Neg for Cx<T> {
    type Output = Self;
    #[inline]
    fn neg(self) -> Self {
        Self { re: -self.re, im: -self.im }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn dual_rules() {
        let x = Grad2::variable(1.5, 0);
        let y = Grad2::variable(-0.7, 1);
        let f = (x * y + x / y - y.recip()) * 2.0 + 1.0;
        // df/dx = 2 (y + 1/y), df/dy = 2 (x - x/y^2 + 1/y^2)
        let (xv, yv) = (1.5f64, -0.7f64);
        assert!((f.d[0] - 2.0 * (yv + 1.0 / yv)).abs() < 1e-14);
        assert!((f.d[1] - 2.0 * (xv - xv / (yv * yv) + 1.0 / (yv * yv))).abs() < 1e-13);
        let a = y.atan2(x);
        // d atan2(y, x)/dx = -y/(x^2+y^2), /dy = x/(x^2+y^2)
        let r2 = xv * xv + yv * yv;
        assert!((a.d[0] + yv / r2).abs() < 1e-15 && (a.d[1] - xv / r2).abs() < 1e-15);
        let l = (x * 0.1).ln_1p();
        assert!((l.d[0] - 0.1 / (1.0 + 0.15)).abs() < 1e-15);
    }

    #[test]
    fn complex_ops() {
        let a = cx(1.0, 2.0);
        let b = cx(-0.5, 0.25);
        let q = a / b * b;
        assert!((q.re - 1.0).abs() < 1e-15 && (q.im - 2.0).abs() < 1e-15);
        let s = a.square();
        assert_eq!((s.re, s.im), (-3.0, 4.0));
    }
}
