//! Roots of real polynomials: a closed-form quartic (the quarter car's denominator), and the
//! Aberth-Ehrlich iteration for any degree.

use nalgebra::Complex;

use crate::error::ModelError;
use crate::polynomial::eval_with_derivative;

type C64 = Complex<f64>;

/// The four roots of the monic quartic `s^4 + a s^3 + b s^2 + c s + d` (real coefficients).
///
/// Ferrari's method through the resolvent cubic of the depressed quartic
/// `y^4 + p y^2 + q y + r` (`s = y - a/4`): with `z = u^2` the largest real root of
/// `z^3 + 2p z^2 + (p^2 - 4r) z - q^2` (one is non-negative since the cubic is `-q^2 <= 0` at 0),
/// `y^4 + p y^2 + q y + r = (y^2 + u y + s)(y^2 - u y + t)` with `s, t = (p + z -+ q/u)/2`. Each
/// root is then polished by Newton's method on the original quartic, so the result is accurate to
/// about machine precision for separated roots.
pub(crate) fn quartic_roots(a: f64, b: f64, c: f64, d: f64) -> [C64; 4] {
    let shift = -a / 4.0;
    let a2 = a * a;
    let p = b - 3.0 * a2 / 8.0;
    let q = c - a * b / 2.0 + a2 * a / 8.0;
    let r = d - a * c / 4.0 + a2 * b / 16.0 - 3.0 * a2 * a2 / 256.0;
    // q is negligible (a biquadratic) when tiny against the size p, sqrt(r) of the other terms
    let size = p.abs().max(r.abs().sqrt());
    let ys: [C64; 4] = if q.abs() <= 1e-14 * size * size.sqrt() {
        // biquadratic: y^2 = w with w^2 + p w + r = 0
        let [w1, w2] = quadratic(p, r);
        [w1.sqrt(), -w1.sqrt(), w2.sqrt(), -w2.sqrt()]
    } else {
        let z = largest_real_cubic_root(2.0 * p, p * p - 4.0 * r, -q * q).max(0.0);
        let u = z.sqrt();
        if u == 0.0 {
            let [w1, w2] = quadratic(p, r);
            [w1.sqrt(), -w1.sqrt(), w2.sqrt(), -w2.sqrt()]
        } else {
            let s = 0.5 * (p + z - q / u);
            let t = 0.5 * (p + z + q / u);
            let [y1, y2] = quadratic(u, s);
            let [y3, y4] = quadratic(-u, t);
            [y1, y2, y3, y4]
        }
    };
    let coeffs = [d, c, b, a, 1.0];
    conjugate_pairs(ys.map(|y| polish(&coeffs, y + shift, 3)))
}

/// Makes the roots of a real polynomial exactly closed under conjugation: each root with a
/// positive imaginary part is matched with the nearest root below the axis, which is replaced by
/// its conjugate (the pair's mean is kept), and lone near-real roots are made real.
pub(crate) fn conjugate_pairs<const N: usize>(mut z: [C64; N]) -> [C64; N] {
    let mut used = [false; N];
    for i in 0..N {
        if used[i] || z[i].im <= 0.0 {
            continue;
        }
        let partner = (0..N)
            .filter(|&j| j != i && !used[j] && z[j].im < 0.0)
            .min_by(|&a, &b| (z[a] - z[i].conj()).norm().total_cmp(&(z[b] - z[i].conj()).norm()));
        if let Some(j) = partner {
            let mean = 0.5 * (z[i] + z[j].conj());
            z[i] = mean;
            z[j] = mean.conj();
            used[i] = true;
            used[j] = true;
        }
    }
    for i in 0..N {
        if !used[i] {
            z[i].im = 0.0;
        }
    }
    z
}

/// Roots of `x^2 + b x + c` (real `b`, `c`), computed without cancellation.
fn quadratic(b: f64, c: f64) -> [C64; 2] {
    let disc = b * b - 4.0 * c;
    if disc >= 0.0 {
        let sq = disc.sqrt();
        let x1 = -0.5 * (b + if b >= 0.0 { sq } else { -sq });
        let x2 = if x1 != 0.0 { c / x1 } else { -b - x1 };
        [C64::new(x1, 0.0), C64::new(x2, 0.0)]
    } else {
        let im = 0.5 * (-disc).sqrt();
        [C64::new(-0.5 * b, im), C64::new(-0.5 * b, -im)]
    }
}

/// The largest real root of `z^3 + a z^2 + b z + c`.
fn largest_real_cubic_root(a: f64, b: f64, c: f64) -> f64 {
    let p = b - a * a / 3.0;
    let q = 2.0 * a * a * a / 27.0 - a * b / 3.0 + c;
    let disc = 0.25 * q * q + p * p * p / 27.0;
    let t = if disc > 0.0 {
        // one real root (Cardano, in the form that avoids cancellation)
        let sq = disc.sqrt();
        let u = (-0.5 * q - q.signum() * sq).cbrt();
        if u != 0.0 { u - p / (3.0 * u) } else { 0.0 }
    } else if p < 0.0 {
        // three real roots; the largest is the k = 0 branch
        let m = 2.0 * (-p / 3.0).sqrt();
        let arg = (3.0 * q / (p * m)).clamp(-1.0, 1.0);
        m * (arg.acos() / 3.0).cos()
    } else {
        0.0
    };
    let mut z = t - a / 3.0;
    // Newton polish on the cubic itself
    for _ in 0..2 {
        let f = ((z + a) * z + b) * z + c;
        let df = (3.0 * z + 2.0 * a) * z + b;
        if df == 0.0 {
            break;
        }
        let step = f / df;
        if !step.is_finite() {
            break;
        }
        z -= step;
    }
    z
}

/// Newton steps on `p` (ascending coefficients) from `z`, keeping a step only if it lowers `|p|`,
/// and stopping once the step is at the rounding level of `z`.
fn polish(p: &[f64], mut z: C64, steps: usize) -> C64 {
    let (mut v, mut d) = eval_with_derivative(p, z);
    for _ in 0..steps {
        if d.norm_sqr() == 0.0 || v.norm_sqr() == 0.0 {
            break;
        }
        let step = v / d;
        let tiny = 1e-15 * z.norm_sqr().sqrt();
        if step.norm_sqr() <= tiny * tiny {
            return z - step;
        }
        let next = z - step;
        let (nv, nd) = eval_with_derivative(p, next);
        if nv.norm_sqr() >= v.norm_sqr() || nv.norm_sqr().is_nan() {
            break;
        }
        z = next;
        v = nv;
        d = nd;
    }
    z
}

/// All roots of the real polynomial with ascending coefficients `p` (leading coefficient
/// non-zero), by the Aberth-Ehrlich simultaneous iteration started on a circle of radius given by
/// the Fujiwara bound, followed by a Newton polish.
///
/// # Errors
/// [`ModelError::InvalidPolynomial`] for a constant or non-finite polynomial, or if the iteration
/// does not converge (it does for any polynomial with simple roots in practice).
pub fn polynomial_roots(p: &[f64]) -> Result<Vec<C64>, ModelError> {
    let n = p.iter().rposition(|&c| c != 0.0).unwrap_or(0);
    if n == 0 {
        return Err(ModelError::InvalidPolynomial {
            reason: "polynomial of degree 0 has no roots",
        });
    }
    if p.iter().any(|c| !c.is_finite()) {
        return Err(ModelError::InvalidPolynomial { reason: "coefficients must be finite" });
    }
    let lead = p[n];
    let monic: Vec<f64> = p[..=n].iter().map(|c| c / lead).collect();
    if n == 4 {
        return Ok(quartic_roots(monic[3], monic[2], monic[1], monic[0]).to_vec());
    }
    // Fujiwara bound on the root moduli
    let radius = (0..n)
        .map(|k| {
            let c = monic[k].abs();
            if k == 0 { (c / 2.0).powf(1.0 / n as f64) } else { c.powf(1.0 / (n - k) as f64) }
        })
        .fold(0.0f64, f64::max)
        * 2.0;
    let radius = if radius > 0.0 { radius } else { 1.0 };
    let mut z: Vec<C64> = (0..n)
        .map(|k| {
            C64::from_polar(
                radius,
                2.0 * core::f64::consts::PI * (k as f64 + 0.25) / n as f64 + 0.4,
            )
        })
        .collect();
    let mut converged = false;
    for _ in 0..500 {
        let mut max_step = 0.0f64;
        for i in 0..n {
            let (v, d) = eval_with_derivative(&monic, z[i]);
            if v.norm_sqr() == 0.0 {
                continue;
            }
            let ratio = v / d;
            let repulsion: C64 = (0..n).filter(|&j| j != i).map(|j| (z[i] - z[j]).inv()).sum();
            let step = ratio / (C64::new(1.0, 0.0) - ratio * repulsion);
            if step.re.is_finite() && step.im.is_finite() {
                z[i] -= step;
                max_step = max_step.max(step.norm() / z[i].norm().max(1e-300));
            }
        }
        if max_step < 1e-15 {
            converged = true;
            break;
        }
    }
    if !converged
        && z.iter()
            .any(|&zi| eval_with_derivative(&monic, zi).0.norm() > 1e-8 * radius.powi(n as i32))
    {
        return Err(ModelError::InvalidPolynomial { reason: "root finding did not converge" });
    }
    Ok(z.into_iter().map(|zi| polish(&monic, zi, 2)).collect())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn poly_from_roots(roots: &[C64]) -> Vec<f64> {
        let mut c = vec![C64::new(1.0, 0.0)];
        for &r in roots {
            let mut next = vec![C64::new(0.0, 0.0); c.len() + 1];
            for (k, &ck) in c.iter().enumerate() {
                next[k + 1] += ck;
                next[k] -= ck * r;
            }
            c = next;
        }
        c.into_iter().map(|x| x.re).collect()
    }

    fn assert_same_roots(found: &[C64], expected: &[C64], tol: f64) {
        for e in expected {
            let best = found.iter().map(|f| (f - e).norm()).fold(f64::INFINITY, f64::min);
            assert!(best <= tol * e.norm().max(1.0), "root {e} missing from {found:?} ({best})");
        }
    }

    #[test]
    fn quartic_cases() {
        let cases: Vec<Vec<C64>> = vec![
            // quarter-car-like: body and wheel-hop pairs
            vec![
                C64::new(-1.5, 7.5),
                C64::new(-1.5, -7.5),
                C64::new(-20.0, 60.0),
                C64::new(-20.0, -60.0),
            ],
            // overdamped: four real roots
            vec![
                C64::new(-1.0, 0.0),
                C64::new(-3.0, 0.0),
                C64::new(-10.0, 0.0),
                C64::new(-200.0, 0.0),
            ],
            // one pair, two real
            vec![
                C64::new(-0.2, 6.0),
                C64::new(-0.2, -6.0),
                C64::new(-5.0, 0.0),
                C64::new(-80.0, 0.0),
            ],
            // symmetric (biquadratic after shift)
            vec![
                C64::new(-1.0, 2.0),
                C64::new(-1.0, -2.0),
                C64::new(-1.0, 5.0),
                C64::new(-1.0, -5.0),
            ],
        ];
        for roots in cases {
            let c = poly_from_roots(&roots);
            let found = quartic_roots(c[3], c[2], c[1], c[0]);
            assert_same_roots(&found, &roots, 1e-12);
        }
    }

    #[test]
    fn aberth_general_degree() {
        let roots = vec![
            C64::new(-0.5, 0.0),
            C64::new(-1.0, 3.0),
            C64::new(-1.0, -3.0),
            C64::new(-4.0, 0.5),
            C64::new(-4.0, -0.5),
            C64::new(-30.0, 0.0),
            C64::new(-2.0, 0.0),
        ];
        let c = poly_from_roots(&roots);
        let found = polynomial_roots(&c).unwrap();
        assert_eq!(found.len(), 7);
        assert_same_roots(&found, &roots, 1e-10);
        assert!(polynomial_roots(&[3.0]).is_err());
    }
}
