//! The semi-active force law: the modified skyhook demand, clipped to what a passive damper can
//! give (paper eq. 6), then limited to the damper's range at the present velocity (eq. 7).

use crate::damper::{DamperMap, ForceCurve};

/// The force law's result.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ForceCommand {
    /// The damper force to produce `N`; same sign as the relative velocity (or zero).
    pub force: f32,
    /// `true` if eq. (6) chose the `c_min` branch (the demand was not dissipative).
    pub passive_branch: bool,
    /// `true` if eq. (7) limited the force to the damper's range.
    pub clipped: bool,
}

/// Eq. (6): the semi-active demand `N` for relative velocity `v_rel = zs' - zu'` and body
/// velocity `v_body = zs'` `m/s`:
///
/// ```text
/// u = c1 v_rel + c2 v_body    if v_body v_rel > 0
/// u = c_min v_rel             otherwise
/// ```
///
/// Returns `(u, passive_branch)`. Coefficients in Ns/m, assumed `>= 0` and finite (the
/// controller's configuration guarantees it).
pub fn semi_active_demand(c1: f32, c2: f32, c_min: f32, v_rel: f32, v_body: f32) -> (f32, bool) {
    if v_body * v_rel > 0.0 { (c1 * v_rel + c2 * v_body, false) } else { (c_min * v_rel, true) }
}

/// Eq. (6) then eq. (7): `Fd = clamp(u, Fd_min(v_rel), Fd_max(v_rel))`, with the limits from the
/// damper map at `v_rel` (ordered by sign, so for `v_rel < 0` the interval is
/// `[Fd_max, Fd_min]`, both negative). A non-finite demand gives `Fd_min(v_rel)`; a non-finite
/// `v_rel` gives zero force.
pub fn semi_active_force<const NV: usize, const NI: usize>(
    damper: &DamperMap<NV, NI>,
    c1: f32,
    c2: f32,
    c_min: f32,
    v_rel: f32,
    v_body: f32,
) -> ForceCommand {
    semi_active_force_on(&damper.curve(v_rel), c1, c2, c_min, v_rel, v_body)
}

/// [`semi_active_force`] on the damper's force curve at `v_rel` (see [`DamperMap::curve`]), for
/// callers that reuse the curve.
pub fn semi_active_force_on<const NI: usize>(
    curve: &ForceCurve<'_, NI>,
    c1: f32,
    c2: f32,
    c_min: f32,
    v_rel: f32,
    v_body: f32,
) -> ForceCommand {
    if !v_rel.is_finite() {
        return ForceCommand { force: 0.0, passive_branch: true, clipped: true };
    }
    let (u, passive_branch) = semi_active_demand(c1, c2, c_min, v_rel, v_body);
    let f_min = curve.min_force();
    let f_max = curve.max_force();
    let (lo, hi) = if f_min <= f_max { (f_min, f_max) } else { (f_max, f_min) };
    if !u.is_finite() {
        return ForceCommand { force: f_min, passive_branch, clipped: true };
    }
    let force = u.clamp(lo, hi);
    ForceCommand { force, passive_branch, clipped: force != u }
}

/// Which semi-active law turns the skyhook demand into a damper force.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub enum ClipLaw {
    /// The demand `u = c1 v_rel + c2 v_body` projected onto the damper's range at `v_rel`,
    /// `clamp(u, Fd_min, Fd_max)`: whenever the demand is dissipative the damper
    /// gives it, so the `c1` share is kept when `v_body v_rel < 0`.
    Clipped,
    /// The paper's eq. (6) then eq. (7) (the default): `c_min v_rel` whenever
    /// `v_body v_rel <= 0`, even if the demand is dissipative there (it drops the `c1` share in
    /// half of every cycle). In the product it measured better than the projection
    /// (`docs/closed-loop.md`, "The product's defaults").
    #[default]
    Eq6,
}

/// The projection law [`ClipLaw::Clipped`] on the damper's force curve at `v_rel`:
/// `Fd = clamp(c1 v_rel + c2 v_body, Fd_min(v_rel), Fd_max(v_rel))`; `passive_branch` is set
/// when the demand is not dissipative (`u v_rel <= 0`). Non-finite input as for
/// [`semi_active_force_on`].
pub fn clipped_force_on<const NI: usize>(
    curve: &ForceCurve<'_, NI>,
    c1: f32,
    c2: f32,
    v_rel: f32,
    v_body: f32,
) -> ForceCommand {
    if !v_rel.is_finite() {
        return ForceCommand { force: 0.0, passive_branch: true, clipped: true };
    }
    let u = c1 * v_rel + c2 * v_body;
    let f_min = curve.min_force();
    let f_max = curve.max_force();
    let (lo, hi) = if f_min <= f_max { (f_min, f_max) } else { (f_max, f_min) };
    if !u.is_finite() {
        return ForceCommand { force: f_min, passive_branch: true, clipped: true };
    }
    let force = u.clamp(lo, hi);
    ForceCommand { force, passive_branch: u * v_rel <= 0.0, clipped: force != u }
}

/// The acceleration-driven-damper (ADD) region of the mixed skyhook-ADD law (Savaresi and
/// Spelta, "Mixed sky-hook and ADD: approaching the filtering limits of a semi-active
/// suspension", J. Dyn. Sys., Meas., Control 129 (2007) 382-392): `true` where the body
/// acceleration dominates its velocity at the crossover `alpha = 2 pi f_c` `rad/s`,
/// `zs''^2 > alpha^2 zs'^2` (above the crossover, in frequency terms); `alpha_sq = alpha^2`
/// `1/s^2`. `false` for non-finite input.
pub fn in_add_region(alpha_sq: f32, body_accel: f32, v_body: f32) -> bool {
    body_accel * body_accel > alpha_sq * v_body * v_body
}

/// The ADD force on the damper's force curve at `v_rel`: when `zs'' v_rel > 0` (the damper
/// force `-F` on the body then opposes the body's acceleration) the hard viscous force
/// `c_hard v_rel` `N` limited to the damper's range at `v_rel` (`clipped` set if limited),
/// otherwise the softest force (`passive_branch` set). `c_hard` `Ns/m` is the damper's
/// equivalent hardest slope in the product ([`crate::DamperMap::equivalent_damping`] at the
/// largest current): an MR damper's hardest curve, with its yield force, is far harder than that
/// at small velocities. A non-finite `v_rel` gives zero force.
pub fn add_force_on<const NI: usize>(
    curve: &ForceCurve<'_, NI>,
    v_rel: f32,
    body_accel: f32,
    c_hard: f32,
) -> ForceCommand {
    if !v_rel.is_finite() {
        return ForceCommand { force: 0.0, passive_branch: true, clipped: true };
    }
    let f_min = curve.min_force();
    if body_accel * v_rel > 0.0 {
        let f_max = curve.max_force();
        let (lo, hi) = if f_min <= f_max { (f_min, f_max) } else { (f_max, f_min) };
        let u = c_hard * v_rel;
        let force = if u.is_finite() { u.clamp(lo, hi) } else { f_max };
        ForceCommand { force, passive_branch: false, clipped: force != u }
    } else {
        ForceCommand { force: f_min, passive_branch: true, clipped: false }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::DefaultDamperMap;

    #[test]
    fn the_add_region_and_force() {
        let alpha_sq = (2.0 * core::f32::consts::PI * 2.0_f32).powi(2);
        // at 1 Hz the velocity dominates (acceleration 2 pi f |v|), at 4 Hz the acceleration
        let v = 0.1;
        let w1 = 2.0 * core::f32::consts::PI;
        assert!(!in_add_region(alpha_sq, w1 * v, v));
        assert!(in_add_region(alpha_sq, 4.0 * w1 * v, v));
        assert!(!in_add_region(alpha_sq, f32::NAN, v));
        let m = DefaultDamperMap::mr_default();
        let c = m.curve(0.2);
        // the hard side: c_hard v_rel inside the damper's range, else its limit
        let hard = add_force_on(&c, 0.2, 1.0, 5000.0);
        assert!(!hard.passive_branch && !hard.clipped && (hard.force - 1000.0).abs() < 1e-3);
        let top = add_force_on(&c, 0.2, 1.0, 1.0e6);
        assert!(top.clipped && (top.force - m.max_force(0.2)).abs() < 1e-3);
        let soft = add_force_on(&c, 0.2, -1.0, 5000.0);
        assert!(soft.passive_branch && (soft.force - m.min_force(0.2)).abs() < 1e-3);
        let c = m.curve(-0.2);
        assert!((add_force_on(&c, -0.2, -1.0, 5000.0).force + 1000.0).abs() < 1e-3);
        assert_eq!(add_force_on(&c, f32::NAN, 1.0, 5000.0).force, 0.0);
    }

    #[test]
    fn eq6_branches() {
        assert_eq!(semi_active_demand(1000.0, 2000.0, 300.0, 0.1, 0.2), (500.0, false));
        assert_eq!(semi_active_demand(1000.0, 2000.0, 300.0, -0.1, -0.2), (-500.0, false));
        assert_eq!(semi_active_demand(1000.0, 2000.0, 300.0, 0.1, -0.2), (30.0, true));
        assert_eq!(semi_active_demand(1000.0, 2000.0, 300.0, 0.0, 1.0), (0.0, true));
    }

    #[test]
    fn eq7_limits_to_the_damper() {
        let m = DefaultDamperMap::mr_default();
        // a huge demand is limited to Fd_max
        let f = semi_active_force(&m, 1.0e5, 1.0e5, 300.0, 0.2, 0.3);
        assert!(f.clipped && (f.force - m.max_force(0.2)).abs() < 1e-3);
        // a tiny demand is raised to Fd_min (the damper cannot go below it)
        let f = semi_active_force(&m, 0.0, 0.0, 0.0, -0.2, 0.3);
        assert!(f.clipped && f.passive_branch && (f.force - m.min_force(-0.2)).abs() < 1e-3);
        // a demand inside the range passes unchanged
        let f = semi_active_force(&m, 1500.0, 0.0, 300.0, 0.2, 0.3);
        assert!(!f.clipped && (f.force - 300.0).abs() < 1e-3);
        assert_eq!(semi_active_force(&m, 1.0, 1.0, 1.0, f32::NAN, 0.0).force, 0.0);
        let f = semi_active_force(&m, f32::INFINITY, 0.0, 1.0, 0.1, 0.1);
        assert_eq!(f.force, m.min_force(0.1));
    }

    #[test]
    fn the_projection_keeps_a_dissipative_demand() {
        // the default (soft) map: its least force at 0.2 m/s (about 65 N) is below the demand
        let m = DefaultDamperMap::mr_default();
        let c = m.curve(0.2);
        // v_body v_rel < 0 but c1 v_rel + c2 v_body = 200 - 40 > 0: kept, where eq. 6 drops it
        let f = clipped_force_on(&c, 1000.0, 2000.0, 0.2, -0.02);
        assert!(!f.clipped && !f.passive_branch && (f.force - 160.0).abs() < 1e-3);
        assert!(semi_active_force_on(&c, 1000.0, 2000.0, 0.0, 0.2, -0.02).force < 100.0);
        let f = clipped_force_on(&c, 0.0, 2000.0, 0.2, -0.1);
        assert!(f.passive_branch && f.clipped && (f.force - m.min_force(0.2)).abs() < 1e-3);
    }
}
