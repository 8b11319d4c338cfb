//! The matrix exponential `e^M` and its Fréchet derivatives `L(M, D)` in many directions `D`,
//! sharing the work that depends on `M` alone (`docs/model.md` §14.3).
//!
//! Scaling and squaring with the degree-13 Padé approximant `r_13(M) = (V - U)^{-1} (V + U)`
//! (Higham, "The scaling and squaring method for the matrix exponential revisited", SIAM J.
//! Matrix Anal. Appl. 26 (2005) 1179-1193), differentiated term by term as Al-Mohy and Higham do
//! ("Computing the Fréchet derivative of the matrix exponential, with an application to condition
//! number estimation", SIAM J. Matrix Anal. Appl. 30 (2009) 1639-1657, Algorithm 6.4): with
//! `M_2k` the derivatives of the even powers, `L_U` and `L_V` those of `U` and `V`,
//!
//! ```text
//! (V - U) L_r = L_U + L_V + (L_U - L_V) r,     L(X^2) = L(X) X + X L(X)  (each squaring)
//! ```
//!
//! `M` is scaled by `2^-s` until `||M||_1 <= 4.25`, below the bound Al-Mohy and Higham give for
//! degree 13 with the derivative. The powers, `U`, `V`, the LU factors of `V - U` and every
//! squared `r` are kept, so each direction costs about 13 + 2 s products of `n x n` matrices
//! instead of an exponential of the `2n x 2n` block matrix `[[M, D], [0, M]]`.

use nalgebra::{DMatrix, LU};

/// Padé degree-13 coefficients `b_0 .. b_13` of the exponential.
const PADE_13: [f64; 14] = [
    64_764_752_532_480_000.0,
    32_382_376_266_240_000.0,
    7_771_770_303_897_600.0,
    1_187_353_796_428_800.0,
    129_060_195_264_000.0,
    10_559_470_521_600.0,
    670_442_572_800.0,
    33_522_128_640.0,
    1_323_241_920.0,
    40_840_800.0,
    960_960.0,
    16_380.0,
    182.0,
    1.0,
];

/// The largest 1-norm of the scaled matrix.
const SCALED_NORM: f64 = 4.25;

/// `e^M` and what its Fréchet derivatives share.
#[derive(Debug, Clone)]
pub(crate) struct ExpFrechet {
    /// `2^-s M`
    m: DMatrix<f64>,
    /// `s`
    squarings: i32,
    m2: DMatrix<f64>,
    m4: DMatrix<f64>,
    m6: DMatrix<f64>,
    /// `b13 M6 + b11 M4 + b9 M2`, `b7 M6 + b5 M4 + b3 M2 + b1 I` and `W = M6 W1 + W2`
    w1: DMatrix<f64>,
    w: DMatrix<f64>,
    /// `b12 M6 + b10 M4 + b8 M2`
    z1: DMatrix<f64>,
    lu: LU<f64, nalgebra::Dyn, nalgebra::Dyn>,
    /// `r_0 = r_13(2^-s M)`, then each square: `r_s = e^M` last
    r: Vec<DMatrix<f64>>,
}

impl ExpFrechet {
    /// `e^M` (`None` if `M` is not finite or `V - U` is singular).
    pub(crate) fn new(m: &DMatrix<f64>) -> Option<Self> {
        let n = m.nrows();
        if !m.iter().all(|v| v.is_finite()) {
            return None;
        }
        let norm = (0..n).map(|j| m.column(j).abs().sum()).fold(0.0, f64::max);
        let squarings =
            if norm > SCALED_NORM { (norm / SCALED_NORM).log2().ceil() as i32 } else { 0 };
        let m = m * 2f64.powi(-squarings);
        let b = &PADE_13;
        let eye = DMatrix::<f64>::identity(n, n);
        let m2 = &m * &m;
        let m4 = &m2 * &m2;
        let m6 = &m4 * &m2;
        let w1 = &m6 * b[13] + &m4 * b[11] + &m2 * b[9];
        let w2 = &m6 * b[7] + &m4 * b[5] + &m2 * b[3] + &eye * b[1];
        let z1 = &m6 * b[12] + &m4 * b[10] + &m2 * b[8];
        let z2 = &m6 * b[6] + &m4 * b[4] + &m2 * b[2] + &eye * b[0];
        let w = &m6 * &w1 + w2;
        let u = &m * &w;
        let v = &m6 * &z1 + z2;
        let lu = (&v - &u).lu();
        let mut r = lu.solve(&(&v + &u))?;
        let mut chain = Vec::with_capacity(squarings.max(0) as usize + 1);
        for _ in 0..squarings {
            let next = &r * &r;
            chain.push(r);
            r = next;
        }
        let finite = r.iter().all(|x| x.is_finite());
        chain.push(r);
        finite.then_some(Self { m, squarings, m2, m4, m6, w1, w, z1, lu, r: chain })
    }

    /// `e^M`.
    pub(crate) fn exp(&self) -> &DMatrix<f64> {
        &self.r[self.r.len() - 1]
    }

    /// `L(M, D) = d/de e^{M + e D}` at `e = 0` (`None` if not finite).
    pub(crate) fn derivative(&self, d: &DMatrix<f64>) -> Option<DMatrix<f64>> {
        let b = &PADE_13;
        let d = d * 2f64.powi(-self.squarings);
        let m = &self.m;
        let l2 = m * &d + &d * m;
        let l4 = &self.m2 * &l2 + &l2 * &self.m2;
        let l6 = &self.m4 * &l2 + &l4 * &self.m2;
        let lw1 = &l6 * b[13] + &l4 * b[11] + &l2 * b[9];
        let lw2 = &l6 * b[7] + &l4 * b[5] + &l2 * b[3];
        let lz1 = &l6 * b[12] + &l4 * b[10] + &l2 * b[8];
        let lz2 = &l6 * b[6] + &l4 * b[4] + &l2 * b[2];
        let lw = &self.m6 * lw1 + &l6 * &self.w1 + lw2;
        let lu = m * lw + &d * &self.w;
        let lv = &self.m6 * lz1 + &l6 * &self.z1 + lz2;
        let mut l = self.lu.solve(&(&lu + &lv + (&lu - &lv) * &self.r[0]))?;
        for r in &self.r[..self.r.len() - 1] {
            l = r * &l + &l * r;
        }
        l.iter().all(|x| x.is_finite()).then_some(l)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn matrix(n: usize, scale: f64, seed: u64) -> DMatrix<f64> {
        let mut s = seed;
        DMatrix::from_fn(n, n, |_, _| {
            s = s.wrapping_mul(6_364_136_223_846_793_005).wrapping_add(1_442_695_040_888_963_407);
            (((s >> 11) as f64 / (1u64 << 53) as f64) - 0.5) * scale
        })
    }

    /// Against nalgebra's exponential, and the derivative against the upper-right block of the
    /// exponential of `[[M, D], [0, M]]`, from a small norm (no squaring) to a large one.
    #[test]
    fn agrees_with_the_block_exponential() {
        for (k, scale) in [0.1, 2.0, 30.0, 400.0].into_iter().enumerate() {
            let n = 9;
            let mut a = matrix(n, scale, 7 + k as u64);
            for i in 0..n {
                a[(i, i)] -= 0.5 * scale;
            }
            let d = matrix(n, 1.0, 99 + k as u64);
            let f = ExpFrechet::new(&a).unwrap();
            let e = a.clone().exp();
            assert!((f.exp() - &e).norm() <= 1e-12 * e.norm(), "exp at scale {scale}");
            let mut block = DMatrix::<f64>::zeros(2 * n, 2 * n);
            block.view_mut((0, 0), (n, n)).copy_from(&a);
            block.view_mut((n, n), (n, n)).copy_from(&a);
            block.view_mut((0, n), (n, n)).copy_from(&d);
            let want = block.exp().view((0, n), (n, n)).into_owned();
            let got = f.derivative(&d).unwrap();
            assert!(
                (&got - &want).norm() <= 1e-11 * want.norm(),
                "scale {scale}: {:e}",
                (&got - &want).norm() / want.norm()
            );
        }
    }

    /// Against central differences of the exponential itself.
    #[test]
    fn agrees_with_central_differences() {
        let n = 6;
        let mut a = matrix(n, 3.0, 3);
        for i in 0..n {
            a[(i, i)] -= 2.0;
        }
        let d = matrix(n, 1.0, 5);
        let h = 1e-6;
        let fd = ((&a + &d * h).exp() - (&a - &d * h).exp()) / (2.0 * h);
        let got = ExpFrechet::new(&a).unwrap().derivative(&d).unwrap();
        assert!((&got - &fd).norm() <= 1e-8 * fd.norm());
    }

    #[test]
    fn refuses_non_finite_input() {
        let mut a = DMatrix::<f64>::identity(3, 3);
        a[(1, 2)] = f64::NAN;
        assert!(ExpFrechet::new(&a).is_none());
    }
}
