//! Åström's table algorithm for the spectral integral of any order.

use crate::error::ModelError;
use crate::scalar::Scalar;

/// `(1/2pi) int |P(jw)|^2 / |Q(jw)|^2 dw` for ascending coefficients `p` and `q`, any order.
///
/// Åström's algorithm (K. J. Åström, *Introduction to Stochastic Control Theory*, 1970, ch. 5):
/// write `A(s) = q` with descending coefficients `a_0 .. a_n` and `B(s) = p` with `b_1 .. b_n`. At
/// each step `k = n, n-1, .., 1` the Routh reduction
///
/// ```text
/// alpha_k = a_0 / a_1,  beta_k = b_1 / a_1
/// A_(k-1) = A_k - alpha_k s A_k^odd,  B_(k-1) = B_k - beta_k A_k^odd
/// ```
///
/// (where `A_k^odd = a_1 s^(k-1) + a_3 s^(k-3) + ...`) lowers both degrees by one, and
/// `I = sum_k beta_k^2 / (2 alpha_k)`. All `alpha_k > 0` is exactly the Routh-Hurwitz condition, so
/// the algorithm also checks that `Q` is stable.
///
/// # Errors
/// [`ModelError::InvalidPolynomial`] if `deg P >= deg Q`, `Q` has no leading coefficient, or `Q`
/// is not Hurwitz.
pub fn spectral_integral<T: Scalar>(p: &[T], q: &[T]) -> Result<T, ModelError> {
    let bad = |reason| Err(ModelError::InvalidPolynomial { reason });
    let n = match q.iter().rposition(|c| c.re() != 0.0) {
        Some(n) if n >= 1 => n,
        _ => return bad("Q must have degree >= 1"),
    };
    let deg_p = p.iter().rposition(|c| c.re() != 0.0);
    if deg_p.is_some_and(|d| d >= n) {
        return bad("deg P must be below deg Q");
    }
    if q[..=n].iter().any(|c| !c.re().is_finite()) || p.iter().any(|c| !c.re().is_finite()) {
        return bad("coefficients must be finite");
    }
    // a: descending a_0..a_n; b: descending b_1..b_n (degree n-1 .. 0).
    let sign = if q[n].re() > 0.0 { T::from(1.0) } else { T::from(-1.0) };
    let mut a: Vec<T> = q[..=n].iter().rev().map(|&c| c * sign).collect();
    let zero = T::from(0.0);
    let mut b: Vec<T> = (0..n).map(|i| p.get(n - 1 - i).copied().unwrap_or(zero)).collect();
    let mut total = zero;
    for k in (1..=n).rev() {
        // a has k + 1 entries, b has k entries.
        if a[1].re() <= 0.0 || a[0].re() <= 0.0 {
            return bad("Q is not Hurwitz (Routh test failed)");
        }
        let alpha = a[0] / a[1];
        let beta = b[0] / a[1];
        total += beta * beta / (alpha * 2.0);
        let at = |i: usize| if i <= k { a[i] } else { zero };
        let next_a: Vec<T> = (0..k)
            .map(|i| if i % 2 == 0 { at(i + 1) } else { at(i + 1) - alpha * at(i + 2) })
            .collect();
        let next_b: Vec<T> =
            (1..k).map(|i| if i % 2 == 0 { b[i] - beta * at(i + 1) } else { b[i] }).collect();
        a = next_a;
        b = next_b;
    }
    Ok(total)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn first_order() {
        // (1/2pi) int 1/(w^2 + a^2) dw = 1/(2a)
        let v: f64 = spectral_integral(&[1.0], &[3.0, 1.0]).unwrap();
        assert!((v - 1.0 / 6.0).abs() < 1e-15);
    }

    #[test]
    fn second_order() {
        // H = 1/(s^2 + 2 z w s + w^2): I = 1/(4 z w^3)
        let (z, w) = (0.3f64, 5.0f64);
        let v: f64 = spectral_integral(&[1.0], &[w * w, 2.0 * z * w, 1.0]).unwrap();
        assert!((v - 1.0 / (4.0 * z * w * w * w)).abs() < 1e-15);
    }

    #[test]
    fn rejects_unstable_and_improper() {
        assert!(spectral_integral(&[1.0], &[-1.0, 1.0]).is_err());
        assert!(spectral_integral(&[1.0, 1.0], &[1.0, 1.0]).is_err());
        assert!(spectral_integral(&[1.0], &[1.0, 0.0, 1.0]).is_err());
        assert!(spectral_integral::<f64>(&[1.0], &[2.0]).is_err());
    }
}
