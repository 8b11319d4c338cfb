//! The closed-form spectral integral for the quarter car's fifth-order denominator
//! `Q(s) = den(s) (s + A)` (paper eq. 19-20, rederived in a form that keeps its accuracy).

use crate::scalar::Arithmetic;

/// Weights `J_m` such that, for `Q(s) = den(s) (s + A)` with the monic quartic
/// `den(s) = s^4 + b3 s^3 + b2 s^2 + b1 s + b0` Hurwitz, `A > 0`, and any `P` of degree <= 4,
///
/// ```text
/// (1/2pi) int |P(jw)|^2 / |Q(jw)|^2 dw = sum_{m=0}^{4} c_m J_m
/// ```
///
/// where `c_m` is the coefficient of `s^(2m)` in `P(s) P(-s)`.
///
/// Derivation: the integral is `(-1)^(n+1) M_n / (2 a0 D_n)` (Gradshteyn & Ryzhik 3.112; James,
/// Nichols & Phillips 1947) with `a_i = q_(5-i)`, `D_n` the Hurwitz determinant of `Q` and `M_n`
/// the same determinant with its first row replaced by the coefficients of `P(s) P(-s)`, highest
/// power first. `M_n` is linear in those coefficients; its first-row cofactors over `2 q5 D_5` are
/// the weights. Written in the coefficients of `Q` they lose accuracy when the damping is light
/// (`D_5` is then a small difference of large terms); substituting `Q = den (s + A)` and factoring
/// (with a computer-algebra check) gives `D_5 = q0 H3 den(A)` with the Routh-Hurwitz quantity
///
/// ```text
/// H3 = b1 b2 b3 - b1^2 - b0 b3^2 > 0,    R = -H3 den(A),   den(A) = A^4 + b3 A^3 + b2 A^2 + b1 A + b0
/// J_0 = N0 / (2 A b0 R),  J_1 = N1 / (2R),  J_2 = N2 / (2R),  J_3 = N3 / (2R),  J_4 = N4 / (2R)
/// N0 = -(b2 b3 - b1)(A^3 + b3 A^2) + A (b0 b3 + b1 b2 - b2^2 b3) - H3
/// N1 = A^2 b3 + A b3^2 + (b2 b3 - b1)
/// N2 = -(A^2 b1 + A b1 b3 + b0 b3)
/// N3 = A^2 (b1 b2 - b0 b3) + A b1^2 + b0 b1
/// N4 = -A^3 H3 + A^2 b0 (b1 + b2 b3) - A^2 b1 b2^2 + A b1 (b0 b3 - b1 b2) + b0 (b0 b3 - b1 b2)
/// ```
///
/// in which every difference is a Routh-Hurwitz-type quantity that stays well conditioned as the
/// damping goes to zero (the relative error stays near machine precision down to a few Ns/m).
pub fn fifth_order_weights<T: Arithmetic>(den: &[T; 5], a: T) -> [T; 5] {
    let [b0, b1, b2, b3, _] = *den;
    let h2 = b2 * b3 - b1;
    let h3 = b1 * h2 - b0 * b3 * b3;
    let den_a = (((a + b3) * a + b2) * a + b1) * a + b0;
    let a2 = a * a;
    let inv = (-(h3 * den_a) * 2.0).recip();
    let n0 = -(h2 * (a2 * a + b3 * a2)) + a * (b0 * b3 + b1 * b2 - b2 * b2 * b3) - h3;
    let n1 = a2 * b3 + a * b3 * b3 + h2;
    let n2 = -(a2 * b1 + a * b1 * b3 + b0 * b3);
    let n3 = a2 * (b1 * b2 - b0 * b3) + a * b1 * b1 + b0 * b1;
    let n4 = -(a2 * a * h3) + a2 * b0 * (b1 + b2 * b3) - a2 * b1 * b2 * b2
        + a * b1 * (b0 * b3 - b1 * b2)
        + b0 * (b0 * b3 - b1 * b2);
    [n0 * inv / (a * b0), n1 * inv, n2 * inv, n3 * inv, n4 * inv]
}

/// Bounds on the absolute rounding error of each of [`fifth_order_weights`]`(den, a)` in `f64`
/// (first-order running error analysis: every sum contributes a few `eps` times the sum of its
/// terms' magnitudes, and the Routh-Hurwitz quantities `h2 = b2 b3 - b1`, `h3 = b1 h2 - b0 b3^2`
/// carry their errors into every weight that uses them). Small against the weights for any car
/// of practical damping; large where `h3` or a numerator is a near-total cancellation (a car far
/// outside practical values), which is when the closed form must not be trusted.
pub fn fifth_order_weight_errors(den: &[f64; 5], a: f64) -> [f64; 5] {
    const EPS: f64 = f64::EPSILON;
    let [b0, b1, b2, b3, _] = den.map(f64::abs);
    let a = a.abs();
    let h2 = b2 * b3 - b1;
    let e_h2 = 2.0 * EPS * (b2 * b3 + b1);
    let h3 = b1 * h2 - b0 * b3 * b3;
    let e_h3 = b1 * e_h2 + 3.0 * EPS * (b1 * h2.abs() + b0 * b3 * b3);
    let den_a = (((a + b3) * a + b2) * a + b1) * a + b0;
    let a2 = a * a;
    // magnitudes of the numerators' terms, and their sensitivity to h2 and h3
    let m0 = h2.abs() * (a2 * a + b3 * a2) + a * (b0 * b3 + b1 * b2 + b2 * b2 * b3) + h3.abs();
    let e0 = 6.0 * EPS * m0 + (a2 * a + b3 * a2) * e_h2 + e_h3;
    let m1 = a2 * b3 + a * b3 * b3 + h2.abs();
    let e1 = 4.0 * EPS * m1 + e_h2;
    let m2 = a2 * b1 + a * b1 * b3 + b0 * b3;
    let e2 = 4.0 * EPS * m2;
    let m3 = a2 * (b1 * b2 + b0 * b3) + a * b1 * b1 + b0 * b1;
    let e3 = 6.0 * EPS * m3;
    let m4 = a2 * a * h3.abs()
        + a2 * b0 * (b1 + b2 * b3)
        + a2 * b1 * b2 * b2
        + a * b1 * (b0 * b3 + b1 * b2)
        + b0 * (b0 * b3 + b1 * b2);
    let e4 = 8.0 * EPS * m4 + a2 * a * e_h3;
    // w_m = n_m / (2 h3 den_a) (w_0 also over a b0): relative errors add
    let inv = 1.0 / (2.0 * h3.abs() * den_a);
    let rel_den = e_h3 * (2.0 * den_a) * inv + 8.0 * EPS;
    let inv0 = inv / (a * b0);
    [
        (e0 + m0 * rel_den) * inv0,
        (e1 + m1 * rel_den) * inv,
        (e2 + m2 * rel_den) * inv,
        (e3 + m3 * rel_den) * inv,
        (e4 + m4 * rel_den) * inv,
    ]
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::integral::spectral_integral;
    use crate::polynomial::even_square;

    #[test]
    fn agrees_with_astrom() {
        // den = (s^2 + 0.4 s + 4)(s^2 + 3 s + 2), A = 0.5 (and lightly damped variants)
        for zeta in [0.1, 1e-3, 1e-5] {
            let (p1, p0) = (2.0 * zeta * 2.0, 4.0);
            let den = [p0 * 2.0, p1 * 2.0 + p0 * 3.0, p0 + p1 * 3.0 + 2.0, p1 + 3.0, 1.0];
            let a = 0.5;
            let mut q = [0.0; 6];
            for k in 0..5 {
                q[k] += den[k] * a;
                q[k + 1] += den[k];
            }
            let p = [1.0, 2.0, -1.0, 0.5, 0.1];
            let w = fifth_order_weights(&den, a);
            let c = even_square(&p);
            let closed: f64 = c.iter().zip(w.iter()).map(|(x, y)| x * y).sum();
            let astrom = spectral_integral(&p, &q).unwrap();
            assert!((closed / astrom - 1.0).abs() < 1e-11, "zeta {zeta}: {closed} {astrom}");
        }
    }
}
