//! What the estimators tabulated over speed share ([`super::KalmanTable`],
//! [`super::InertialTable`]): the speed grid's check, the nearest node, and the step of a
//! discrete linear model `x <- Ad x + Bd u`.

use crate::error::{ConfigError, check_increasing};

/// Checks a speed grid: finite, `>= 0` and strictly increasing.
///
/// # Errors
/// [`ConfigError`] naming `field`.
pub(crate) fn check_speeds(field: &'static str, speeds: &[f32]) -> Result<(), ConfigError> {
    check_increasing(field, speeds)?;
    if speeds.first().is_some_and(|&v| v < 0.0) {
        return Err(ConfigError::OutOfRange { field });
    }
    Ok(())
}

/// The node whose speed is nearest `speed` `m/s` (the first one for NaN).
pub(crate) fn nearest<'a, T, const N: usize>(
    speeds: &[f32; N],
    nodes: &'a [T; N],
    speed: f32,
) -> Option<&'a T> {
    let mut best = nodes.first();
    let mut best_d = f32::INFINITY;
    for (&v, node) in speeds.iter().zip(nodes.iter()) {
        let d = (v - speed).abs();
        if d < best_d {
            best_d = d;
            best = Some(node);
        }
    }
    best
}

/// `Ad x + Bd u`, or `None` if any component is not finite.
#[inline]
pub(crate) fn model_step<const N: usize>(
    ad: &[[f32; N]; N],
    bd: &[f32; N],
    x: &[f32; N],
    u: f32,
) -> Option<[f32; N]> {
    let mut next = [0.0_f32; N];
    let mut finite = true;
    for ((n, row), &b) in next.iter_mut().zip(ad.iter()).zip(bd.iter()) {
        let mut acc = b * u;
        for (&a, &xj) in row.iter().zip(x.iter()) {
            acc += a * xj;
        }
        finite &= acc.is_finite();
        *n = acc;
    }
    finite.then_some(next)
}
