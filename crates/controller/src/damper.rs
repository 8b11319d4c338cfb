//! The MR damper's steady-state force map `F(v, I)`: force `N` against relative velocity `v`
//! `m/s` and coil current `I` `A`, by bilinear interpolation in a look-up table, and its inverse
//! in the current.
//!
//! The table holds `v >= 0` only; the map is odd in `v`, `F(-v, I) = -F(v, I)`, so the damper is
//! passive: its force never opposes the sign of the relative velocity. Beyond the last tabulated
//! velocity the force is held at the last row (make the table reach past the largest relative
//! velocity expected; the default goes to 1.5 m/s). Currents outside the grid are saturated to it.

use crate::error::{ConfigError, check_increasing};
use crate::interp::{lerp, locate};

/// Velocity points of the default map.
pub const DAMPER_VELOCITIES: usize = 12;
/// Current points of the default map.
pub const DAMPER_CURRENTS: usize = 6;

/// The damper map used by the controller's configuration.
pub type DefaultDamperMap = DamperMap<DAMPER_VELOCITIES, DAMPER_CURRENTS>;

/// A force-velocity-current table of `NV` velocities by `NI` currents. With the `serde` feature
/// it (de)serialises as `{velocities, currents, forces}` and is checked by [`DamperMap::new`] on
/// load.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(
    feature = "serde",
    derive(serde::Serialize, serde::Deserialize),
    serde(try_from = "DamperMapFields<NV, NI>", into = "DamperMapFields<NV, NI>")
)]
pub struct DamperMap<const NV: usize, const NI: usize> {
    velocities: [f32; NV],
    currents: [f32; NI],
    forces: [[f32; NI]; NV],
}

/// The serialised form of a [`DamperMap`] (unchecked until converted).
#[cfg(feature = "serde")]
#[derive(Debug, Clone, Copy, serde::Serialize, serde::Deserialize)]
pub struct DamperMapFields<const NV: usize, const NI: usize> {
    /// Velocity grid `m/s`.
    #[serde(with = "crate::serde_array")]
    pub velocities: [f32; NV],
    /// Current grid `A`.
    #[serde(with = "crate::serde_array")]
    pub currents: [f32; NI],
    /// `forces[velocity][current]` `N`.
    #[serde(with = "crate::serde_array::nested")]
    pub forces: [[f32; NI]; NV],
}

#[cfg(feature = "serde")]
impl<const NV: usize, const NI: usize> TryFrom<DamperMapFields<NV, NI>> for DamperMap<NV, NI> {
    type Error = ConfigError;

    fn try_from(f: DamperMapFields<NV, NI>) -> Result<Self, ConfigError> {
        Self::new(f.velocities, f.currents, f.forces)
    }
}

#[cfg(feature = "serde")]
impl<const NV: usize, const NI: usize> From<DamperMap<NV, NI>> for DamperMapFields<NV, NI> {
    fn from(m: DamperMap<NV, NI>) -> Self {
        Self { velocities: m.velocities, currents: m.currents, forces: m.forces }
    }
}

/// Parameters of the steady-state MR damper model used for the default table (see
/// [`DamperMap::from_model`]).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MrDamperModel {
    /// Off-state viscous coefficient `c0` `Ns/m`.
    pub c0: f32,
    /// Growth of the viscous coefficient with current `c_i` [Ns/(m A)].
    pub c_per_amp: f32,
    /// Off-state yield force `f0` `N`.
    pub f0: f32,
    /// Saturated field-dependent yield force `fs` `N`.
    pub fs: f32,
    /// Saturation current `Is` `A`.
    pub i_sat: f32,
    /// Velocity scale of the pre-yield region `v_y` `m/s`.
    pub v_yield: f32,
}

impl MrDamperModel {
    /// Values for a passenger-car MR damper with the soft off-state real MR dampers have (see
    /// [`DefaultDamperMap::mr_default`]): `c0 = 250` Ns/m, `c_i = 500` Ns/(m A), `f0 = 15` N,
    /// `fs = 2200` N, `Is = 1` A, `v_y = 0.05` m/s.
    pub const PASSENGER_CAR: Self =
        Self { c0: 250.0, c_per_amp: 500.0, f0: 15.0, fs: 2200.0, i_sat: 1.0, v_yield: 0.05 };

    /// The earlier default (see [`DefaultDamperMap::mr_hard_off_state`]): `c0 = 800` Ns/m,
    /// `c_i = 400` Ns/(m A), `f0 = 60` N, `fs = 2000` N, `Is = 1` A, `v_y = 0.04` m/s; an
    /// off-state about as hard as the best passive damper at asphalt's relative velocities.
    pub const HARD_OFF_STATE: Self =
        Self { c0: 800.0, c_per_amp: 400.0, f0: 60.0, fs: 2000.0, i_sat: 1.0, v_yield: 0.04 };

    /// `F(v, I) = (c0 + c_i I) v + (f0 + fs tanh(I / Is)) tanh(v / v_y)` `N`.
    pub fn force(&self, v: f32, i: f32) -> f32 {
        let c = self.c0 + self.c_per_amp * i;
        let fy = self.f0 + self.fs * libm::tanhf(i / self.i_sat);
        c * v + fy * libm::tanhf(v / self.v_yield)
    }
}

/// Velocity grid of the default tables `m/s`.
const DEFAULT_VELOCITIES: [f32; DAMPER_VELOCITIES] =
    [0.0, 0.01, 0.02, 0.04, 0.07, 0.1, 0.15, 0.25, 0.4, 0.6, 1.0, 1.5];
/// Current grid of the default tables `A`.
const DEFAULT_CURRENTS: [f32; DAMPER_CURRENTS] = [0.0, 0.4, 0.8, 1.2, 1.6, 2.0];

impl DefaultDamperMap {
    /// The default table: [`MrDamperModel::PASSENGER_CAR`] sampled on velocities
    /// `0, 0.01, 0.02, 0.04, 0.07, 0.1, 0.15, 0.25, 0.4, 0.6, 1.0, 1.5` m/s and currents
    /// `0, 0.4, ..., 2.0` A.
    ///
    /// The paper's measured table (its Figure 2) is not published, so the table comes from a
    /// parametric model. Its form is the steady-state (non-hysteretic) part of the
    /// hyperbolic-tangent model of Kwok, Ha, Nguyen, Li and Samali, "A novel hysteretic model for
    /// magnetorheological fluid dampers and parameter identification using particle swarm
    /// optimization", Sensors and Actuators A 132 (2006) 441-451,
    /// `F = c v + alpha tanh(beta v) + ...`, with current-dependent coefficients as in Spencer,
    /// Dyke, Sain and Carlson, "Phenomenological model for magnetorheological dampers", J. Eng.
    /// Mech. 123 (1997) 230-238 (affine in the current; the yield force here saturates as
    /// `tanh(I / Is)`, as the MR fluid's magnetisation does). The parameter values are NOT
    /// identified from one measured damper: they are chosen for the shape passenger-car MR
    /// dampers show in published force-velocity characterisations (a soft off-state, roughly
    /// 300-500 Ns/m equivalent below 0.5 m/s with a small residual yield force, and a yield
    /// force of about 2 kN saturating near 1-2 A), spanning the paper's coefficient range (more
    /// than an equivalent 5000 Ns/m at 0.5 m/s at 2 A).
    ///
    /// The off-state matters: the semi-active law falls back to the least force whenever the
    /// demand is not dissipative, about half of every cycle. The earlier default
    /// ([`Self::mr_hard_off_state`], 800 Ns/m plus a 60 N yield force: about 1800 Ns/m at
    /// 0.05 m/s) was as hard as the best passive damper at asphalt's relative velocities, so the
    /// controller could only stiffen; `docs/closed-loop.md` measures what each costs.
    pub fn mr_default() -> Self {
        Self::from_model(&MrDamperModel::PASSENGER_CAR, DEFAULT_VELOCITIES, DEFAULT_CURRENTS)
    }

    /// [`MrDamperModel::HARD_OFF_STATE`] (about 1800 Ns/m at 0.05 m/s off-state) on the
    /// default grid.
    pub fn mr_hard_off_state() -> Self {
        Self::from_model(&MrDamperModel::HARD_OFF_STATE, DEFAULT_VELOCITIES, DEFAULT_CURRENTS)
    }
}

impl<const NV: usize, const NI: usize> DamperMap<NV, NI> {
    /// A table checked for use: at least two velocities and currents; velocities finite,
    /// strictly increasing and starting at 0 m/s; currents finite, strictly increasing and
    /// `>= 0` A; forces finite, `>= 0`, zero at `v = 0`, non-decreasing in velocity and in current.
    ///
    /// # Errors
    /// A [`ConfigError`] naming `damper.velocities`, `damper.currents` or `damper.forces`.
    pub fn new(
        velocities: [f32; NV],
        currents: [f32; NI],
        forces: [[f32; NI]; NV],
    ) -> Result<Self, ConfigError> {
        if NV < 2 {
            return Err(ConfigError::OutOfRange { field: "damper.velocities" });
        }
        if NI < 2 {
            return Err(ConfigError::OutOfRange { field: "damper.currents" });
        }
        check_increasing("damper.velocities", &velocities)?;
        if velocities.first().copied() != Some(0.0) {
            return Err(ConfigError::OutOfRange { field: "damper.velocities" });
        }
        check_increasing("damper.currents", &currents)?;
        if currents.first().is_some_and(|&i| i < 0.0) {
            return Err(ConfigError::OutOfRange { field: "damper.currents" });
        }
        let field = "damper.forces";
        let mut prev_row: Option<&[f32; NI]> = None;
        for (iv, row) in forces.iter().enumerate() {
            let mut prev = 0.0_f32;
            for (j, &f) in row.iter().enumerate() {
                if !f.is_finite() {
                    return Err(ConfigError::NonFinite { field });
                }
                if f < 0.0 || (iv == 0 && f != 0.0) {
                    return Err(ConfigError::OutOfRange { field });
                }
                if f < prev {
                    return Err(ConfigError::NotMonotone { field });
                }
                if prev_row.and_then(|p| p.get(j)).is_some_and(|&below| f < below) {
                    return Err(ConfigError::NotMonotone { field });
                }
                prev = f;
            }
            prev_row = Some(row);
        }
        Ok(Self { velocities, currents, forces })
    }

    /// The table of `model` sampled at `velocities` x `currents` (grids as for
    /// [`DamperMap::new`], which the model's monotone shape satisfies for non-negative
    /// parameters).
    ///
    /// If the grids or the model are invalid, the forces are still finite but the table may be
    /// non-monotone; use [`DamperMap::new`] on [`DamperMap::forces`] to check a custom one.
    pub fn from_model(model: &MrDamperModel, velocities: [f32; NV], currents: [f32; NI]) -> Self {
        let mut forces = [[0.0; NI]; NV];
        for (row, &v) in forces.iter_mut().zip(velocities.iter()) {
            for (f, &i) in row.iter_mut().zip(currents.iter()) {
                let x = model.force(v, i);
                *f = if x.is_finite() { x.max(0.0) } else { 0.0 };
            }
        }
        Self { velocities, currents, forces }
    }

    /// The velocity grid `m/s`.
    pub const fn velocities(&self) -> &[f32; NV] {
        &self.velocities
    }
    /// The current grid `A`.
    pub const fn currents(&self) -> &[f32; NI] {
        &self.currents
    }
    /// The force table `forces[velocity][current]` `N`.
    pub const fn forces(&self) -> &[[f32; NI]; NV] {
        &self.forces
    }

    /// Smallest current of the grid `A`.
    pub fn min_current(&self) -> f32 {
        self.currents.first().copied().unwrap_or(0.0)
    }
    /// Largest current of the grid `A`.
    pub fn max_current(&self) -> f32 {
        self.currents.last().copied().unwrap_or(0.0)
    }

    /// The force-current curve at the relative velocity `v` `m/s`: the table interpolated in
    /// velocity once, so that the limits, the inverse and the force at a current all reuse it.
    /// NaN gives the zero curve.
    pub fn curve(&self, v: f32) -> ForceCurve<'_, NI> {
        let (iv, t) = locate(&self.velocities, v.abs());
        let lo = self.forces.get(iv);
        let hi = self.forces.get(iv + 1).or(lo);
        let mut magnitudes = [0.0; NI];
        if let (Some(lo), Some(hi)) = (lo, hi) {
            for ((o, &a), &b) in magnitudes.iter_mut().zip(lo.iter()).zip(hi.iter()) {
                *o = lerp(a, b, t);
            }
        }
        let sign = if v > 0.0 {
            1.0
        } else if v < 0.0 {
            -1.0
        } else {
            0.0
        };
        ForceCurve { currents: &self.currents, magnitudes, sign }
    }

    /// The damper force `F(v, I)` `N` by bilinear interpolation; odd in `v`. NaN input gives 0.
    pub fn force(&self, v: f32, current: f32) -> f32 {
        self.curve(v).force(current)
    }

    /// The equivalent viscous coefficient `Ns/m` of the curve at `current` `A`: the
    /// least-squares slope `c = sum F(v_k) v_k / sum v_k^2` over 50 evenly spaced velocities
    /// `v_k = 0.01 k` in `(0, 0.5]` m/s (the range of road-induced relative velocities).
    pub fn equivalent_damping(&self, current: f32) -> f32 {
        let (mut fv, mut vv) = (0.0_f64, 0.0_f64);
        for k in 1..=50_u8 {
            let v = 0.01 * f64::from(k);
            fv += f64::from(self.force(v as f32, current)) * v;
            vv += v * v;
        }
        (fv / vv) as f32
    }

    /// `Fd_min(v)`: the force at the smallest current `N` (eq. 7's lower limit in magnitude).
    pub fn min_force(&self, v: f32) -> f32 {
        self.curve(v).min_force()
    }

    /// `Fd_max(v)`: the force at the largest current `N` (eq. 7's upper limit in magnitude).
    pub fn max_force(&self, v: f32) -> f32 {
        self.curve(v).max_force()
    }

    /// The coil current `A` that makes the damper give `force` `N` at relative velocity `v`
    /// (see [`ForceCurve::current_for`]).
    pub fn current_for(&self, force: f32, v: f32) -> f32 {
        self.curve(v).current_for(force)
    }
}

/// The damper's force against coil current at one relative velocity.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ForceCurve<'a, const NI: usize> {
    currents: &'a [f32; NI],
    magnitudes: [f32; NI],
    sign: f32,
}

impl<const NI: usize> ForceCurve<'_, NI> {
    /// The force `N` at `current` `A` (saturated to the grid), signed like the velocity.
    pub fn force(&self, current: f32) -> f32 {
        let (ii, t) = locate(self.currents, current);
        let f0 = self.magnitudes.get(ii).copied().unwrap_or(0.0);
        let f1 = self.magnitudes.get(ii + 1).copied().unwrap_or(f0);
        self.sign * lerp(f0, f1, t)
    }

    /// The force at the smallest current `N`.
    pub fn min_force(&self) -> f32 {
        self.sign * self.magnitudes.first().copied().unwrap_or(0.0)
    }

    /// The force at the largest current `N`.
    pub fn max_force(&self) -> f32 {
        self.sign * self.magnitudes.last().copied().unwrap_or(0.0)
    }

    /// The coil current `A` that gives `force` `N`: the inverse of [`ForceCurve::force`], which
    /// is monotone in the current.
    ///
    /// Forces beyond what the damper can give saturate to the grid's extreme currents; a force
    /// of the wrong sign (which a passive damper cannot give), zero velocity or NaN give the
    /// smallest current. Where the curve is flat, the smallest current that gives the force is
    /// returned.
    pub fn current_for(&self, force: f32) -> f32 {
        let i_min = self.currents.first().copied().unwrap_or(0.0);
        // the force's component in the direction of motion
        let target = self.sign * force;
        if target.is_nan() || target <= 0.0 {
            return i_min;
        }
        let mut result = self.currents.last().copied().unwrap_or(0.0);
        let mut prev: Option<(f32, f32)> = None;
        for (&f, &i) in self.magnitudes.iter().zip(self.currents.iter()) {
            if target <= f {
                result = match prev {
                    Some((f_lo, i_lo)) => {
                        let span = f - f_lo;
                        let t =
                            if span > 0.0 { ((target - f_lo) / span).clamp(0.0, 1.0) } else { 0.0 };
                        lerp(i_lo, i, t)
                    }
                    None => i,
                };
                break;
            }
            prev = Some((f, i));
        }
        result
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn default_map_is_valid_and_spans_the_schedule() {
        let m = DefaultDamperMap::mr_default();
        let checked = DamperMap::new(*m.velocities(), *m.currents(), *m.forces()).unwrap();
        assert_eq!(checked, m);
        // at 0.5 m/s the damper reaches more than an equivalent 4000 Ns/m ...
        assert!(m.max_force(0.5) > 4000.0 * 0.5);
        // ... and goes down to about 1000 Ns/m off-state
        assert!(m.min_force(0.5) < 1000.0 * 0.5);
        assert_eq!(m.force(-0.3, 1.0), -m.force(0.3, 1.0));
        assert_eq!(m.force(0.0, 2.0), 0.0);
        assert_eq!(m.force(f32::NAN, 1.0), 0.0);
    }

    #[test]
    fn bilinear_matches_the_model_on_the_grid_and_between() {
        for (model, m) in [
            (MrDamperModel::PASSENGER_CAR, DefaultDamperMap::mr_default()),
            (MrDamperModel::HARD_OFF_STATE, DefaultDamperMap::mr_hard_off_state()),
        ] {
            for &v in m.velocities() {
                for &i in m.currents() {
                    assert!((m.force(v, i) - model.force(v, i)).abs() < 1e-3);
                }
            }
            // between grid points the interpolation stays within 10 % of the model where it
            // is smooth
            for &(v, i) in &[(0.3, 0.6), (0.8, 1.4), (0.12, 1.0)] {
                let rel = (m.force(v, i) / model.force(v, i) - 1.0).abs();
                assert!(rel < 0.1, "{v} {i} {rel}");
            }
        }
    }

    #[test]
    fn inverse_round_trips_and_is_monotone() {
        let m = DefaultDamperMap::mr_default();
        for &v in &[-1.2_f32, -0.4, -0.05, 0.003, 0.02, 0.2, 0.9, 2.0] {
            let (lo, hi) = (m.min_force(v).abs(), m.max_force(v).abs());
            let mut last_i = -1.0;
            for k in 0..=50 {
                let f = (lo + (hi - lo) * k as f32 / 50.0) * v.signum();
                let i = m.current_for(f, v);
                assert!(i >= last_i - 1e-6, "not monotone at v={v}");
                last_i = i;
                let back = m.force(v, i);
                assert!((back - f).abs() <= 1e-3 * hi.max(1.0), "v={v} f={f} i={i} back={back}");
            }
            assert_eq!(m.current_for(hi * 10.0 * v.signum(), v), m.max_current());
            assert_eq!(m.current_for(-v.signum() * 100.0, v), m.min_current());
        }
        assert_eq!(m.current_for(100.0, 0.0), 0.0);
        assert_eq!(m.current_for(f32::NAN, 0.5), 0.0);
    }

    #[test]
    fn new_rejects_bad_tables() {
        let m = DefaultDamperMap::mr_default();
        let mut f = *m.forces();
        f[3][2] = f[3][1] - 1.0;
        assert_eq!(
            DamperMap::new(*m.velocities(), *m.currents(), f),
            Err(ConfigError::NotMonotone { field: "damper.forces" })
        );
        let mut f = *m.forces();
        f[0][1] = 5.0;
        assert!(DamperMap::new(*m.velocities(), *m.currents(), f).is_err());
        let mut v = *m.velocities();
        v[4] = v[3];
        assert_eq!(
            DamperMap::new(v, *m.currents(), *m.forces()).unwrap_err().field(),
            "damper.velocities"
        );
        let mut i = *m.currents();
        i[0] = -0.1;
        assert!(DamperMap::new(*m.velocities(), i, *m.forces()).is_err());
    }
}
