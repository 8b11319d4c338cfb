//! The half car as a linear system driven by two road filters.
//!
//! State `x = [zs, th, zuf, zur, zs', th', zuf', zur', zrf, zrr]` (`m`, `rad`, `m/s`, `rad/s`):
//! body heave `zs` and pitch `th` (nose up positive), the unsprung masses, and the road under
//! each wheel. The body's vertical displacement at the axles is `zbf = zs + a th`,
//! `zbr = zs - b th`. With the modified skyhook force at axle `i`,
//! `F_i = k_i (zb_i - zu_i) + c1_i (zb_i' - zu_i') + c2_i zb_i'` (positive in extension):
//!
//! ```text
//! ms zs''   = -F_f - F_r
//! iy th''   = -a F_f + b F_r
//! mu_i zu_i'' = F_i - kt_i (zu_i - zr_i)
//! zr_i'     = -alpha zr_i + sqrt(2 alpha) sigma w_i,    alpha = a_road v
//! ```
//!
//! with `w_f(t) = w(t)` and `w_r(t) = w(t - tau)`, `tau = (a + b) / v`: the rear wheel rolls
//! over the front wheel's road (the filter is linear and time-invariant, so delaying its input
//! delays its output).

use nalgebra::{SMatrix, SVector};

use super::vehicle::HalfCar;
use crate::damping::Damping;
use crate::road::Road;

/// Number of states of [`HalfCarPlant`].
pub const HALF_CAR_STATES: usize = 10;

/// A 10 x 10 matrix.
pub type Matrix10 = SMatrix<f64, HALF_CAR_STATES, HALF_CAR_STATES>;
/// A 10-vector.
pub type Vector10 = SVector<f64, HALF_CAR_STATES>;

/// The half car's outputs.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum HalfCarOutput {
    /// Body heave acceleration `zs''` at the centre of mass `m/s^2`.
    HeaveAccel,
    /// Body pitch acceleration `th''` `rad/s^2`.
    PitchAccel,
    /// Vertical acceleration at the seat `zs'' + seat_x th''` `m/s^2`.
    SeatAccel,
    /// Body vertical acceleration over the front axle `zs'' + a th''` `m/s^2`.
    FrontBodyAccel,
    /// Body vertical acceleration over the rear axle `zs'' - b th''` `m/s^2`.
    RearBodyAccel,
    /// Front suspension travel `zbf - zuf` `m`.
    FrontRattle,
    /// Rear suspension travel `zbr - zur` `m`.
    RearRattle,
    /// Front tyre deflection `zuf - zrf` `m`.
    FrontTyreDeflection,
    /// Rear tyre deflection `zur - zrr` `m`.
    RearTyreDeflection,
    /// Front dynamic tyre load over the front wheel's static load `kt_f (zrf - zuf) / W_f` [-].
    FrontDynamicLoad,
    /// Rear dynamic tyre load over the rear wheel's static load `kt_r (zrr - zur) / W_r` [-].
    RearDynamicLoad,
}

impl HalfCarOutput {
    /// Every output, in this order.
    pub const ALL: [Self; 11] = [
        Self::HeaveAccel,
        Self::PitchAccel,
        Self::SeatAccel,
        Self::FrontBodyAccel,
        Self::RearBodyAccel,
        Self::FrontRattle,
        Self::RearRattle,
        Self::FrontTyreDeflection,
        Self::RearTyreDeflection,
        Self::FrontDynamicLoad,
        Self::RearDynamicLoad,
    ];

    /// The snake_case name used by every API.
    pub const fn name(self) -> &'static str {
        match self {
            Self::HeaveAccel => "heave_accel",
            Self::PitchAccel => "pitch_accel",
            Self::SeatAccel => "seat_accel",
            Self::FrontBodyAccel => "front_body_accel",
            Self::RearBodyAccel => "rear_body_accel",
            Self::FrontRattle => "front_rattle",
            Self::RearRattle => "rear_rattle",
            Self::FrontTyreDeflection => "front_tyre_deflection",
            Self::RearTyreDeflection => "rear_tyre_deflection",
            Self::FrontDynamicLoad => "front_dynamic_load",
            Self::RearDynamicLoad => "rear_dynamic_load",
        }
    }

    /// Position in [`Self::ALL`].
    pub const fn index(self) -> usize {
        // the declaration order is `ALL`'s
        self as usize
    }
}

/// The closed-loop half car with its road filters, `x' = A x + B_f w(t) + B_r w(t - tau)`,
/// and its output rows `y = C x`.
#[derive(Debug, Clone, PartialEq)]
pub struct HalfCarPlant {
    /// System matrix.
    pub a: Matrix10,
    /// Input of the front road filter's white noise (unit intensity).
    pub b_front: Vector10,
    /// Input of the rear road filter's white noise (the front one delayed by `delay_s`).
    pub b_rear: Vector10,
    /// The rear input's delay `(a + b) / v` `s`.
    pub delay_s: f64,
    /// Output rows in [`HalfCarOutput::ALL`] order.
    pub outputs: [SMatrix<f64, 1, HALF_CAR_STATES>; 11],
}

impl HalfCarPlant {
    /// The system of `car` with the dampers `front` and `rear` on `road` at `speed` `m/s`
    /// (positive and finite, checked by the callers).
    pub fn new(car: &HalfCar, front: Damping, rear: Damping, road: &Road, speed: f64) -> Self {
        Self::with_coefficients(car, [front.c1(), front.c2(), rear.c1(), rear.c2()], road, speed)
    }

    /// [`Self::new`] with the coefficients `[c1_front, c2_front, c1_rear, c2_rear]` `Ns/m`
    /// unchecked (the system is linear in them: the gradients use unit and zero coefficients).
    pub(crate) fn with_coefficients(car: &HalfCar, c: [f64; 4], road: &Road, speed: f64) -> Self {
        let f = car.fields();
        let (ms, iy, a, b) = (f.ms, f.iy, f.a, f.b);
        // each axle's force F_i = g_i . x (spring and damper on the body point's motion)
        let (mut gf, mut gr) = (Vector10::zeros(), Vector10::zeros());
        let axle = |g: &mut Vector10, k: f64, (c1, c2): (f64, f64), lever: f64, zu: usize| {
            g[0] = k; // zs
            g[1] = k * lever; // th
            g[zu] = -k;
            g[4] = c1 + c2; // zs'
            g[5] = (c1 + c2) * lever; // th'
            g[zu + 4] = -c1;
        };
        axle(&mut gf, f.k_front, (c[0], c[1]), a, 2);
        axle(&mut gr, f.k_rear, (c[2], c[3]), -b, 3);
        let mut m = Matrix10::zeros();
        for i in 0..4 {
            m[(i, i + 4)] = 1.0;
        }
        let heave = -(gf + gr) / ms;
        let pitch = (-a * gf + b * gr) / iy;
        let mut zuf = gf / f.mu_front;
        zuf[2] -= f.kt_front / f.mu_front;
        zuf[8] += f.kt_front / f.mu_front;
        let mut zur = gr / f.mu_rear;
        zur[3] -= f.kt_rear / f.mu_rear;
        zur[9] += f.kt_rear / f.mu_rear;
        for (row, v) in [(4, heave), (5, pitch), (6, zuf), (7, zur)] {
            m.set_row(row, &v.transpose());
        }
        let alpha = road.a() * speed;
        m[(8, 8)] = -alpha;
        m[(9, 9)] = -alpha;
        let gain = (2.0 * alpha).sqrt() * road.sigma();
        let (mut b_front, mut b_rear) = (Vector10::zeros(), Vector10::zeros());
        b_front[8] = gain;
        b_rear[9] = gain;
        let (wf, wr) = car.static_axle_loads();
        let row = |v: Vector10| v.transpose();
        let unit = |i: usize| {
            let mut v = Vector10::zeros();
            v[i] = 1.0;
            v
        };
        let outputs = HalfCarOutput::ALL.map(|o| match o {
            HalfCarOutput::HeaveAccel => row(heave),
            HalfCarOutput::PitchAccel => row(pitch),
            HalfCarOutput::SeatAccel => row(heave + f.seat_x * pitch),
            HalfCarOutput::FrontBodyAccel => row(heave + a * pitch),
            HalfCarOutput::RearBodyAccel => row(heave - b * pitch),
            HalfCarOutput::FrontRattle => row(unit(0) + a * unit(1) - unit(2)),
            HalfCarOutput::RearRattle => row(unit(0) - b * unit(1) - unit(3)),
            HalfCarOutput::FrontTyreDeflection => row(unit(2) - unit(8)),
            HalfCarOutput::RearTyreDeflection => row(unit(3) - unit(9)),
            HalfCarOutput::FrontDynamicLoad => row((unit(8) - unit(2)) * (f.kt_front / wf)),
            HalfCarOutput::RearDynamicLoad => row((unit(9) - unit(3)) * (f.kt_rear / wr)),
        });
        Self { a: m, b_front, b_rear, delay_s: car.wheelbase() / speed, outputs }
    }
}
