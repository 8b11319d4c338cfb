//! Small helpers for polynomials stored as ascending coefficient slices `c[k]` of `s^k`.

use nalgebra::Complex;

use crate::scalar::{Arithmetic, Cx, Scalar, cx};

/// `p(s)` at a complex point, by Horner's rule.
#[inline]
pub(crate) fn eval_complex<T: Scalar>(p: &[T], s: Cx<T>) -> Cx<T> {
    let zero = T::from(0.0);
    p.iter().rev().fold(cx(zero, zero), |acc, &c| (acc * s).add_real(c))
}

/// `p(s)` and `p'(s)` at a complex point for real `f64` coefficients.
pub(crate) fn eval_with_derivative(p: &[f64], s: Complex<f64>) -> (Complex<f64>, Complex<f64>) {
    let mut v = Complex::new(0.0, 0.0);
    let mut d = Complex::new(0.0, 0.0);
    for &c in p.iter().rev() {
        d = d * s + v;
        v = v * s + c;
    }
    (v, d)
}

/// Coefficients `c_m` of `s^(2m)` in the even polynomial `p(s) p(-s)` for `p` of degree <= 4.
///
/// With `p(s) = E(s^2) + s O(s^2)`, `p(s) p(-s) = E^2 - s^2 O^2`:
/// `c = [p0^2, 2 p0 p2 - p1^2, p2^2 + 2 p0 p4 - 2 p1 p3, 2 p2 p4 - p3^2, p4^2]`.
/// On the imaginary axis `|p(jw)|^2 = sum_m c_m (-1)^m w^(2m)`.
#[inline]
pub(crate) fn even_square<T: Arithmetic>(p: &[T; 5]) -> [T; 5] {
    let [p0, p1, p2, p3, p4] = *p;
    [
        p0 * p0,
        p0 * p2 * 2.0 - p1 * p1,
        p2 * p2 + (p0 * p4 - p1 * p3) * 2.0,
        p2 * p4 * 2.0 - p3 * p3,
        p4 * p4,
    ]
}

/// `p(s) p(-s)` for `p` of degree <= 4, given `x = s^2`: `E(x)^2 - x O(x)^2` with
/// `E(x) = p0 + p2 x + p4 x^2`, `O(x) = p1 + p3 x`.
#[inline]
pub(crate) fn reflected_product<T: Scalar>(p: &[T; 5], x: Cx<T>) -> Cx<T> {
    let e = (x.scale(p[4]).add_real(p[2]) * x).add_real(p[0]);
    let o = x.scale(p[3]).add_real(p[1]);
    e.square() - x * o.square()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn even_square_matches_direct_product() {
        let p = [1.5, -2.0, 0.5, 3.0, -0.25];
        let c = even_square(&p);
        for w in [0.0, 0.3, 1.7, 12.0] {
            let s = cx(0.0, w);
            let v = eval_complex(&p, s);
            let direct = v.norm_sqr();
            let series: f64 = c
                .iter()
                .enumerate()
                .map(|(m, cm)| cm * (-1f64).powi(m as i32) * w.powi(2 * m as i32))
                .sum();
            assert!((direct - series).abs() <= 1e-12 * direct.abs().max(1.0), "{direct} {series}");
        }
    }

    #[test]
    fn reflected_product_matches_evaluation() {
        let p = [1.5, -2.0, 0.5, 3.0, -0.25];
        let s = cx(-0.3, 2.2);
        let direct = eval_complex(&p, s) * eval_complex(&p, -s);
        let fast = reflected_product(&p, s.square());
        assert!((direct - fast).norm_sqr() < 1e-24 * direct.norm_sqr());
    }

    #[test]
    fn horner_and_derivative() {
        let p = [1.0, 2.0, 3.0];
        let s = Complex::new(0.5, -1.0);
        let (v, d) = eval_with_derivative(&p, s);
        let expect_v = 1.0 + 2.0 * s + 3.0 * s * s;
        let expect_d = 2.0 + 6.0 * s;
        assert!((v - expect_v).norm() < 1e-15 && (d - expect_d).norm() < 1e-15);
    }
}
