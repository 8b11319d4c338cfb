//! Continuous Lyapunov-type equations `A X + X A^T + C = 0` by the Bartels-Stewart method
//! (Bartels and Stewart, "Solution of the matrix equation AX + XB = C", Comm. ACM 15 (1972)
//! 820-826): the real Schur form `A = Q T Q^T` once, then for each right-hand side
//! `T Y + Y T^T = -Q^T C Q` by block back-substitution over the 1 x 1 and 2 x 2 diagonal blocks of
//! `T`, and `X = Q Y Q^T`. `O(n^3)` per solve against the `O(n^6)` of the Kronecker form; `C` need
//! not be symmetric (the delayed cross term's is not).

use nalgebra::{DMatrix, DVector, Matrix4, Vector4};

/// A Lyapunov solver for one stable matrix `A`.
#[derive(Debug, Clone)]
pub(crate) struct LyapunovSolver {
    /// The balancing `D` (powers of 2): the Schur form is of `D^-1 A D`.
    d: Vec<f64>,
    q: DMatrix<f64>,
    t: DMatrix<f64>,
    /// `(start, size)` of the diagonal blocks of `t`.
    blocks: Vec<(usize, usize)>,
}

impl LyapunovSolver {
    /// The Schur form of `a`, balanced first (`None` if it does not converge or is not
    /// finite). Balancing (Parlett and Reinsch's diagonal similarity by powers of 2, exact in
    /// floating point) brings the rows and columns to comparable norms, which the QR iteration
    /// needs when the system's scales differ widely (a car's wheel modes beside a weighting's
    /// 100 Hz corner); with `A = D B D^-1`, `A X + X A^T + C = 0` is
    /// `B Y + Y B^T + D^-1 C D^-1 = 0` and `X = D Y D`.
    pub(crate) fn new(a: &DMatrix<f64>) -> Option<Self> {
        let n = a.nrows();
        let (a, d) = balance(a);
        let a = &a;
        let (q, t) = block_schur(a)?;
        if !(q.iter().chain(t.iter()).all(|x| x.is_finite())) {
            return None;
        }
        let mut blocks = Vec::with_capacity(n);
        let mut k = 0;
        while k < n {
            let two = k + 1 < n && t[(k + 1, k)] != 0.0;
            blocks.push((k, if two { 2 } else { 1 }));
            k += if two { 2 } else { 1 };
        }
        Some(Self { d, q, t, blocks })
    }

    /// `true` if every eigenvalue of `A` has a negative real part (read off the diagonal blocks
    /// of the Schur form: a 1 x 1 block is a real eigenvalue, a 2 x 2 one a complex pair with
    /// real part half its trace).
    pub(crate) fn is_stable(&self) -> bool {
        self.blocks.iter().all(|&(k, size)| {
            let re = if size == 1 {
                self.t[(k, k)]
            } else {
                0.5 * (self.t[(k, k)] + self.t[(k + 1, k + 1)])
            };
            re < 0.0 && re.is_finite()
        })
    }

    /// `X` with `A X + X A^T + C = 0` (`None` if a diagonal block system is singular: `A` and
    /// `-A` share an eigenvalue).
    pub(crate) fn solve(&self, c: &DMatrix<f64>) -> Option<DMatrix<f64>> {
        let n = self.t.nrows();
        let d = &self.d;
        let cb = DMatrix::from_fn(n, n, |i, j| c[(i, j)] / (d[i] * d[j]));
        let g = -(self.q.transpose() * cb * &self.q);
        // column-major slices: `t[r + c n]` is `T_rc`; plain loops, no temporaries per block
        let t = self.t.as_slice();
        let mut y = DMatrix::<f64>::zeros(n, n);
        for &(i0, p) in self.blocks.iter().rev() {
            for &(j0, q) in self.blocks.iter().rev() {
                // R = G_ij - sum_{k > i} T_ik Y_kj - sum_{l > j} Y_il T_jl^T
                let mut r = [0.0_f64; 4];
                {
                    let ys = y.as_slice();
                    for b in 0..q {
                        for a in 0..p {
                            let (i, j) = (i0 + a, j0 + b);
                            let mut s = g[(i, j)];
                            for k in (i0 + p)..n {
                                s -= t[i + k * n] * ys[k + j * n];
                            }
                            for l in (j0 + q)..n {
                                s -= ys[i + l * n] * t[j + l * n];
                            }
                            r[b * p + a] = s;
                        }
                    }
                }
                let sol = Self::block_solve(t, n, (i0, p), (j0, q), r)?;
                for b in 0..q {
                    for a in 0..p {
                        y[(i0 + a, j0 + b)] = sol[b * p + a];
                    }
                }
            }
        }
        let xb = &self.q * y * self.q.transpose();
        let x = DMatrix::from_fn(n, n, |i, j| xb[(i, j)] * d[i] * d[j]);
        x.iter().all(|v| v.is_finite()).then_some(x)
    }

    /// `T_ii Y + Y T_jj^T = R` for one `p x q` block (`p, q` in 1..=2), as
    /// `(I_q (x) T_ii + T_jj (x) I_p) vec(Y) = vec(R)` (`None` if singular).
    fn block_solve(
        t: &[f64],
        n: usize,
        (i0, p): (usize, usize),
        (j0, q): (usize, usize),
        r: [f64; 4],
    ) -> Option<[f64; 4]> {
        let m = p * q;
        if m == 1 {
            let d = t[i0 + i0 * n] + t[j0 + j0 * n];
            return (d != 0.0).then(|| [r[0] / d, 0.0, 0.0, 0.0]);
        }
        let mut k = Matrix4::<f64>::identity();
        let mut rhs = Vector4::<f64>::zeros();
        for col in 0..q {
            for row in 0..p {
                let e = col * p + row;
                rhs[e] = r[e];
                for col2 in 0..q {
                    for row2 in 0..p {
                        let f = col2 * p + row2;
                        let mut v = 0.0;
                        if col == col2 {
                            v += t[(i0 + row) + (i0 + row2) * n];
                        }
                        if row == row2 {
                            v += t[(j0 + col) + (j0 + col2) * n];
                        }
                        k[(e, f)] = v;
                    }
                }
            }
        }
        let sol = if m == 4 {
            k.lu().solve(&rhs)?
        } else {
            // m == 2: the 2 x 2 system in the top-left corner
            let (a, b, c, d) = (k[(0, 0)], k[(0, 1)], k[(1, 0)], k[(1, 1)]);
            let det = a * d - b * c;
            if det == 0.0 {
                return None;
            }
            Vector4::new((d * rhs[0] - b * rhs[1]) / det, (a * rhs[1] - c * rhs[0]) / det, 0.0, 0.0)
        };
        Some([sol[0], sol[1], sol[2], sol[3]])
    }
}

/// The real Schur form `(Q, T)` of `m`, block by block: where `m` is block upper triangular,
/// `[[M11, M12], [0, M22]]` (a weighting driven by a car, a car driven by its road filters),
/// the forms of the diagonal blocks give `Q = diag(Q1, Q2)` and
/// `T = [[T1, Q1^T M12 Q2], [0, T2]]`, itself quasi-upper-triangular; otherwise the QR
/// iteration, its deflation test at machine precision first, then a few eps with more sweeps,
/// then on `H M H` with a fixed Householder reflection `H` (the same eigenvalues; the
/// double-shift iteration can stall on a matrix's exact symmetries; `M = (H Q) T (H Q)^T`).
fn block_schur(m: &DMatrix<f64>) -> Option<(DMatrix<f64>, DMatrix<f64>)> {
    let n = m.nrows();
    let split = (1..n).find(|&k| m.view((k, 0), (n - k, k)).iter().all(|x| *x == 0.0));
    if let Some(k) = split {
        let (q1, t1) = block_schur(&m.view((0, 0), (k, k)).into_owned())?;
        let (q2, t2) = block_schur(&m.view((k, k), (n - k, n - k)).into_owned())?;
        let mut q = DMatrix::<f64>::zeros(n, n);
        let mut t = DMatrix::<f64>::zeros(n, n);
        q.view_mut((0, 0), (k, k)).copy_from(&q1);
        q.view_mut((k, k), (n - k, n - k)).copy_from(&q2);
        t.view_mut((0, 0), (k, k)).copy_from(&t1);
        t.view_mut((k, k), (n - k, n - k)).copy_from(&t2);
        let t12 = q1.transpose() * m.view((0, k), (k, n - k)) * &q2;
        t.view_mut((0, k), (k, n - k)).copy_from(&t12);
        return Some((q, t));
    }
    let tries = |m: &DMatrix<f64>| {
        nalgebra::Schur::try_new(m.clone(), f64::EPSILON, 100 * n.max(1))
            .or_else(|| nalgebra::Schur::try_new(m.clone(), 8.0 * f64::EPSILON, 1000 * n.max(1)))
            .map(|s| s.unpack())
    };
    tries(m).or_else(|| {
        let v = DVector::from_fn(n, |i, _| 1.0 + (i as f64 * 0.618_033_988_749_895).fract());
        let v = &v / v.norm();
        let h = DMatrix::<f64>::identity(n, n) - &v * v.transpose() * 2.0;
        tries(&(&h * m * &h)).map(|(q, t)| (&h * q, t))
    })
}

/// `(D^-1 A D, D)` with `D` diagonal of powers of 2 that make each row's and column's
/// off-diagonal norms comparable (Parlett and Reinsch 1969, as LAPACK's `dgebal` without the
/// permutations).
fn balance(a: &DMatrix<f64>) -> (DMatrix<f64>, Vec<f64>) {
    let n = a.nrows();
    let mut b = a.clone();
    let mut d = vec![1.0; n];
    for _ in 0..100 {
        let mut done = true;
        for i in 0..n {
            let c: f64 = (0..n).filter(|&j| j != i).map(|j| b[(j, i)].abs()).sum();
            let r: f64 = (0..n).filter(|&j| j != i).map(|j| b[(i, j)].abs()).sum();
            if c == 0.0 || r == 0.0 || !(c.is_finite() && r.is_finite()) {
                continue;
            }
            let (mut cc, mut rr, mut f) = (c, r, 1.0);
            while cc < rr / 2.0 {
                cc *= 2.0;
                rr /= 2.0;
                f *= 2.0;
            }
            while cc >= rr * 2.0 {
                cc /= 2.0;
                rr *= 2.0;
                f /= 2.0;
            }
            if cc + rr < 0.95 * (c + r) {
                done = false;
                d[i] *= f;
                for j in 0..n {
                    b[(j, i)] *= f;
                    b[(i, j)] /= f;
                }
            }
        }
        if done {
            break;
        }
    }
    (b, d)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Against the Kronecker form on a random stable matrix with complex eigenvalues, for a
    /// symmetric and a non-symmetric right-hand side.
    #[test]
    fn agrees_with_the_kronecker_form() {
        let n = 7;
        let mut s = 12345_u64;
        let mut rnd = || {
            s = s.wrapping_mul(6_364_136_223_846_793_005).wrapping_add(1_442_695_040_888_963_407);
            ((s >> 11) as f64 / (1u64 << 53) as f64) - 0.5
        };
        let mut a = DMatrix::from_fn(n, n, |_, _| rnd());
        for i in 0..n {
            a[(i, i)] -= 2.0;
        }
        let b1 = DMatrix::from_fn(n, 1, |_, _| rnd());
        let b2 = DMatrix::from_fn(n, 1, |_, _| rnd());
        let solver = LyapunovSolver::new(&a).unwrap();
        assert!(solver.is_stable() && !LyapunovSolver::new(&(-&a)).unwrap().is_stable());
        assert!(solver.blocks.iter().any(|b| b.1 == 2), "the test needs a 2 x 2 block");
        let eye = DMatrix::<f64>::identity(n, n);
        let kron = eye.kronecker(&a) + a.kronecker(&eye);
        for c in [&b1 * b1.transpose(), &b1 * b2.transpose()] {
            let x = solver.solve(&c).unwrap();
            let rhs = DMatrix::from_iterator(n * n, 1, c.iter().map(|v| -v));
            let k = kron.clone().lu().solve(&rhs).unwrap();
            let xk = DMatrix::from_iterator(n, n, k.iter().copied());
            assert!((&x - &xk).norm() < 1e-12 * xk.norm(), "{}", (&x - &xk).norm());
            let residual = &a * &x + &x * a.transpose() + &c;
            assert!(residual.norm() < 1e-12 * c.norm());
        }
    }
}
