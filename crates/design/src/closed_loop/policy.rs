//! The control laws compared in the closed loop: each gives a damper force DEMAND `N` from the
//! car's signals; the semi-active execution then clips it to what the damper can give.
//!
//! Conventions: `u` `N` positive in extension, resisting `v_rel = zs' - zu' > 0`, acting `-u` on
//! the body and `+u` on the wheel. A demand is dissipative when `u v_rel > 0`.
//!
//! - [`Policy::Linear`]: the modified skyhook `u = c1 v_rel + c2 zs'` (per road segment);
//! - [`Policy::LinearAdd`]: the product's mixed law, the modified skyhook where
//!   `zs''^2 <= alpha^2 zs'^2` and the ADD on-off law (`c_max` if `zs'' v_rel > 0`, else `c_min`)
//!   elsewhere (the linear law alone for `alpha = 0`);
//! - [`Policy::Passive`]: `u = c v_rel`;
//! - [`Policy::SkyhookOnOff`] (Karnopp, Crosby and Harwood, "Vibration control using semi-active
//!   force generators", J. Eng. Industry 96 (1974) 619-626): `c_max` if `zs' v_rel > 0`, else
//!   `c_min`;
//! - [`Policy::Groundhook`] (Valasek, Novak, Sika and Vaculin, "Extended ground-hook - new
//!   concept of semi-active control of truck's suspension", Vehicle System Dynamics 27 (1997)):
//!   `c_max` if `-zu' v_rel > 0`, else `c_min`;
//! - [`Policy::Hybrid`] (Ahmadian, Song and Goncalves, "No-jerk skyhook control methods for
//!   semiactive suspensions", J. Vib. Acoust. 126 (2004)): `u = c_max (alpha s_sky + (1 - alpha)
//!   s_gnd)`, `s_sky = zs'` if `zs' v_rel > 0` else 0, `s_gnd = -zu'` if `-zu' v_rel > 0` else 0;
//! - [`Policy::ShAdd`] (Savaresi and Spelta, "Mixed sky-hook and ADD: approaching the filtering
//!   limits of a semi-active suspension", J. Dyn. Sys., Meas., Control 129 (2007) 382-392):
//!   `c_max` if `(zs''^2 <= alpha^2 zs'^2 and zs' v_rel > 0)` or
//!   `(zs''^2 > alpha^2 zs'^2 and zs'' v_rel > 0)`, else `c_min`;
//! - [`Policy::Lqr`]: `u = -K x`, the H2-optimal full-state feedback of [`super::lqr`].

/// The signals a law reads (true or estimated).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Signals {
    /// `[zs, zs', zu, zu', zr]` (m, m/s).
    pub x: [f64; 5],
    /// Relative velocity `zs' - zu'` `m/s`.
    pub rel_velocity: f64,
    /// Body acceleration `zs''` `m/s^2`.
    pub body_accel: f64,
}

/// A control law.
#[derive(Debug, Clone, PartialEq)]
pub enum Policy {
    /// `u = c1 v_rel + c2 zs'` with `(c1, c2)` `Ns/m` per road segment.
    Linear {
        /// `(c1, c2)` per segment of the drive.
        cells: Vec<(f64, f64)>,
    },
    /// The modified skyhook with the ADD region above the crossover `alpha` `rad/s`.
    LinearAdd {
        /// `(c1, c2)` per segment of the drive.
        cells: Vec<(f64, f64)>,
        /// Crossover `rad/s` (0: no ADD region).
        alpha_rad_s: f64,
    },
    /// `u = c v_rel` `Ns/m`.
    Passive {
        /// The coefficient `Ns/m`.
        c: f64,
    },
    /// Karnopp's on-off skyhook.
    SkyhookOnOff,
    /// On-off groundhook.
    Groundhook,
    /// Hybrid skyhook-groundhook with weight `alpha` in `[0, 1]` on the skyhook.
    Hybrid {
        /// Skyhook weight.
        alpha: f64,
    },
    /// Savaresi and Spelta's mixed skyhook-ADD with crossover `alpha` `rad/s`.
    ShAdd {
        /// Crossover frequency `rad/s`.
        alpha_rad_s: f64,
    },
    /// Full-state feedback `u = -K x` per road segment.
    Lqr {
        /// The gain `K` per segment.
        gains: Vec<[f64; 5]>,
    },
}

impl Policy {
    /// The demand `N` for `s` on road segment `segment`, with the damper's equivalent range
    /// `(c_min, c_max)` `Ns/m` for the on-off laws.
    pub fn demand(&self, s: &Signals, segment: usize, c_range: (f64, f64)) -> f64 {
        let (c_min, c_max) = c_range;
        let v = s.rel_velocity;
        let (zs_dot, zu_dot) = (s.x[1], s.x[3]);
        let on_off = |on: bool| if on { c_max * v } else { c_min * v };
        match self {
            Self::Linear { cells } => {
                let (c1, c2) = cells.get(segment).or(cells.last()).copied().unwrap_or((0.0, 0.0));
                c1 * v + c2 * zs_dot
            }
            Self::LinearAdd { cells, alpha_rad_s } => {
                let a = s.body_accel;
                if *alpha_rad_s > 0.0 && a * a > alpha_rad_s * alpha_rad_s * zs_dot * zs_dot {
                    on_off(a * v > 0.0)
                } else {
                    let (c1, c2) =
                        cells.get(segment).or(cells.last()).copied().unwrap_or((0.0, 0.0));
                    c1 * v + c2 * zs_dot
                }
            }
            Self::Passive { c } => c * v,
            Self::SkyhookOnOff => on_off(zs_dot * v > 0.0),
            Self::Groundhook => on_off(-zu_dot * v > 0.0),
            Self::Hybrid { alpha } => {
                let sky = if zs_dot * v > 0.0 { zs_dot } else { 0.0 };
                let gnd = if -zu_dot * v > 0.0 { -zu_dot } else { 0.0 };
                c_max * (alpha * sky + (1.0 - alpha) * gnd)
            }
            Self::ShAdd { alpha_rad_s } => {
                let a = s.body_accel;
                let sky_region = a * a <= alpha_rad_s * alpha_rad_s * zs_dot * zs_dot;
                on_off(if sky_region { zs_dot * v > 0.0 } else { a * v > 0.0 })
            }
            Self::Lqr { gains } => {
                let k = gains.get(segment).or(gains.last()).copied().unwrap_or([0.0; 5]);
                -(0..5).map(|i| k[i] * s.x[i]).sum::<f64>()
            }
        }
    }
}
