//! A frequency weighting appended to a linear system's output (`docs/model.md` §14.5): the
//! weighting's second-order sections ([`Weighting::sections`]), each realised with the states
//! `[w_n x, x']` of `x'' + d1 x' + d0 x = u` (`w_n = sqrt(d0)`, so that no entry of the matrix
//! exceeds the section's corner frequency), driven in series by an output `y = c x` that has no
//! direct noise input. The augmented system keeps the noise sources' form, so the delayed
//! covariance ([`super::DelayedCovariance`]) applies unchanged. The weighting's states come
//! first: the section `k` is driven by the sections before it and by the system, never by the
//! ones after, so the matrix is block upper triangular.

use nalgebra::{DMatrix, DVector};

use super::NoiseSource;
use crate::comfort::Weighting;

/// The system `(A, sources)` with `weighting` on the output row `c`: the augmented `(A, sources,
/// row of the weighted output)`.
pub(crate) fn weighted_augmented(
    a0: &DMatrix<f64>,
    sources: &[NoiseSource],
    c: &DVector<f64>,
    weighting: Weighting,
) -> (DMatrix<f64>, Vec<NoiseSource>, DVector<f64>) {
    // the weighting's states first: the matrix is then block upper triangular,
    // [[A_w, E], [0, A]], which the Lyapunov solver decomposes block by block
    let m = a0.nrows();
    let sections = weighting.sections();
    let w = 2 * sections.len();
    let n = m + w;
    let mut a = DMatrix::<f64>::zeros(n, n);
    a.view_mut((w, w), (m, m)).copy_from(a0);
    let widen = |v: &DVector<f64>| {
        let mut out = DVector::<f64>::zeros(n);
        out.rows_mut(w, m).copy_from(v);
        out
    };
    let sources = sources.iter().map(|(f, r)| (widen(f), widen(r))).collect();
    // the row (over the augmented state) of the present section's input
    let mut input = widen(c);
    for (k, (num, den)) in sections.iter().enumerate() {
        let (z1, z2) = (2 * k, 2 * k + 1);
        let (d0, d1) = (den[0], den[1]);
        let wn = d0.sqrt();
        a[(z1, z2)] = wn;
        a[(z2, z1)] = -wn;
        a[(z2, z2)] = -d1;
        for j in 0..n {
            a[(z2, j)] += input[j];
        }
        let mut out = input.clone() * num[2];
        out[z1] += (num[0] - num[2] * d0) / wn;
        out[z2] += num[1] - num[2] * d1;
        input = out;
    }
    (a, sources, input)
}
