//! Backtracking (Armijo) line search on the merit function, with safeguarded interpolation and
//! back-off from non-finite trial values.
//!
//! A step length `alpha` is accepted when
//! `phi(x + alpha d) <= phi(x) + eta alpha D + 10 eps |phi(x)|` (`eta` = `armijo`, `D` the
//! predicted directional derivative; the last term forgives rounding near convergence). After a
//! rejection the next step is the minimiser of the quadratic through `phi(0)`, `D` and
//! `phi(alpha)`, safeguarded into `[backtrack_min alpha, backtrack_max alpha]`; a trial whose
//! values are NaN or infinite is not compared at all: the step shrinks by `backtrack_max`.
//! The second-order correction is tried by the solver between the full step and the first
//! backtrack (see `solver.rs`).
//!
//! Near a solution the predicted decrease `-D` of the full step can fall to the size of the
//! rounding error of `phi` itself, and the Armijo test then accepts or rejects by noise (and a
//! run of rejections shrinks the step until it no longer moves `x`). When both `-D` and the
//! actual increase `phi(x + d) - phi(x)` are at most `ROUNDING_LEVEL max(1, |phi(x)|)`, the
//! solver takes the full step without the comparison (at most a few times in a row; the KKT test
//! at the new point decides).

/// Relative size of a merit change that is treated as rounding noise: `1e-11`, about `5e4 eps`
/// (the objectives of the test problems sum terms up to `1e4` times larger than their value).
const ROUNDING_LEVEL: f64 = 1e-11;

/// The acceptance rule and the step-shrinking rule.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Backtracking {
    /// Armijo constant `eta`.
    pub(crate) armijo: f64,
    /// Smallest shrink factor per backtrack.
    pub(crate) shrink_min: f64,
    /// Largest shrink factor per backtrack (also used after a non-finite trial).
    pub(crate) shrink_max: f64,
    /// Below this step length the search fails.
    pub(crate) min_step: f64,
}

impl Backtracking {
    /// Whether `phi_trial = phi(x + alpha d)` is a sufficient decrease from `phi0` with slope `dphi0`.
    pub(crate) fn accepts(&self, phi0: f64, dphi0: f64, alpha: f64, phi_trial: f64) -> bool {
        phi_trial.is_finite()
            && phi_trial <= phi0 + self.armijo * alpha * dphi0 + 10.0 * f64::EPSILON * phi0.abs()
    }

    /// Whether the full step's predicted decrease `-dphi0` and actual change `phi_trial - phi0`
    /// are both within rounding noise of `phi0` (see the module documentation).
    pub(crate) fn within_rounding(&self, phi0: f64, dphi0: f64, phi_trial: f64) -> bool {
        let noise = ROUNDING_LEVEL * phi0.abs().max(1.0);
        phi_trial.is_finite() && -dphi0 <= noise && phi_trial - phi0 <= noise
    }

    /// The next, shorter step after `alpha` was rejected with merit `phi_trial` (`None` when the
    /// trial values were not finite). Returns `None` when it would fall below `min_step`.
    pub(crate) fn next_step(
        &self,
        phi0: f64,
        dphi0: f64,
        alpha: f64,
        phi_trial: Option<f64>,
    ) -> Option<f64> {
        let factor = match phi_trial {
            Some(phi) if phi.is_finite() => {
                // Minimiser of q(t) = phi0 + dphi0 t + c t^2 with q(alpha) = phi.
                let curvature = (phi - phi0 - dphi0 * alpha) / (alpha * alpha);
                if curvature > 0.0 && dphi0 < 0.0 {
                    (-dphi0 / (2.0 * curvature)) / alpha
                } else {
                    self.shrink_max
                }
            }
            _ => self.shrink_max,
        };
        let next = alpha * factor.clamp(self.shrink_min, self.shrink_max);
        (next >= self.min_step).then_some(next)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const LS: Backtracking =
        Backtracking { armijo: 1e-4, shrink_min: 0.1, shrink_max: 0.5, min_step: 1e-10 };

    #[test]
    fn armijo_acceptance() {
        assert!(LS.accepts(1.0, -1.0, 1.0, 0.5));
        assert!(!LS.accepts(1.0, -1.0, 1.0, 1.0));
        assert!(!LS.accepts(1.0, -1.0, 1.0, f64::NAN));
        assert!(!LS.accepts(1.0, -1.0, 1.0, f64::INFINITY));
    }

    #[test]
    fn rounding_level_changes_are_recognised() {
        // Predicted decrease 1e-13 and an increase of 1e-13 on phi = 6.75: noise.
        assert!(LS.within_rounding(6.75, -1e-13, 6.75 + 1e-13));
        // A real predicted decrease, or a real increase, is not.
        assert!(!LS.within_rounding(6.75, -1e-6, 6.75 + 1e-13));
        assert!(!LS.within_rounding(6.75, -1e-13, 6.75 + 1e-6));
        assert!(!LS.within_rounding(6.75, -1e-13, f64::NAN));
    }

    #[test]
    fn interpolation_finds_the_quadratic_minimiser() {
        // phi(t) = 1 - 2t + 4t^2: phi(1) = 3, minimiser 0.25.
        let next = LS.next_step(1.0, -2.0, 1.0, Some(3.0)).unwrap();
        assert!((next - 0.25).abs() < 1e-15);
        // Safeguards: a minimiser beyond 0.5 alpha is clamped, one below 0.1 alpha too.
        assert_eq!(LS.next_step(1.0, -2.0, 1.0, Some(0.9)).unwrap(), 0.5);
        assert_eq!(LS.next_step(1.0, -2.0, 1.0, Some(1e6)).unwrap(), 0.1);
    }

    #[test]
    fn non_finite_trial_backs_off_then_gives_up() {
        let mut alpha = 1.0;
        let mut steps = 0;
        while let Some(next) = LS.next_step(1.0, -1.0, alpha, None) {
            assert_eq!(next, 0.5 * alpha);
            alpha = next;
            steps += 1;
        }
        assert_eq!(steps, 33); // 2^-33 > 1e-10 > 2^-34
    }
}
