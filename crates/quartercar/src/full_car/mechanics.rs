//! The full car's equations of motion with the damper forces and the wheels' roads as inputs,
//! for time-domain simulation with any damper (`docs/model.md` §15.4).
//!
//! State `x = [zs, th, ph, zu_1..zu_4, zs', th', ph', zu_1'..zu_4']` (14), corners in
//! [`Corner::ALL`] order. With the body over corner `i` at `z_i = zs + x_i th + y_i ph`, the
//! suspension force `F_i = k_i (z_i - zu_i) + u_i` (`u_i` the damper's force, as for the quarter
//! car: `-u_i` on the body, `+u_i` on the wheel) and the road under wheel `i` `zr_i`:
//!
//! ```text
//! x' = A0 x + Bu u + Bz zr
//! ms zs'' = -sum F_i,   iy th'' = -sum x_i F_i,   ix ph'' = -sum y_i F_i,
//! mu_i zu_i'' = F_i - kt_i (zu_i - zr_i)
//! ```

use nalgebra::{SMatrix, SVector};

use super::model::{Corner, FullCar};

/// Mechanical states of the full car.
pub const FULL_CAR_STATES: usize = 14;

/// A full-car state vector.
pub type FullCarState = SVector<f64, FULL_CAR_STATES>;

/// The full car's linear mechanics without dampers.
#[derive(Debug, Clone, PartialEq)]
pub struct FullCarMechanics {
    /// `A0` (14 x 14): springs, tyres, inertia.
    pub a0: SMatrix<f64, FULL_CAR_STATES, FULL_CAR_STATES>,
    /// `Bu` (14 x 4): the damper forces.
    pub b_force: SMatrix<f64, FULL_CAR_STATES, 4>,
    /// `Bz` (14 x 4): the roads under the wheels `m`.
    pub b_road: SMatrix<f64, FULL_CAR_STATES, 4>,
    /// Lever arms `(x_i, y_i)` `m` of the corners.
    pub levers: [(f64, f64); 4],
    /// Lever arms `(x, y)` `m` of the seat.
    pub seat: (f64, f64),
    /// Tyre stiffness per corner `N/m`.
    pub kt: [f64; 4],
    /// Static wheel load per corner `N` (the body's share plus the wheel's weight).
    pub static_load: [f64; 4],
}

impl FullCarMechanics {
    /// The mechanics of `car`.
    pub fn new(car: &FullCar) -> Self {
        let f = car.fields();
        let levers = Corner::ALL.map(|c| (car.x(c), car.y(c)));
        let per_axle = |c: Corner, front: f64, rear: f64| if c.front() { front } else { rear };
        let k = Corner::ALL.map(|c| per_axle(c, f.k_front, f.k_rear));
        let kt = Corner::ALL.map(|c| per_axle(c, f.kt_front, f.kt_rear));
        let mu = Corner::ALL.map(|c| per_axle(c, f.mu_front, f.mu_rear));
        let inertia = [f.ms, f.iy, f.ix];
        let n = FULL_CAR_STATES;
        let mut a0 = SMatrix::<f64, FULL_CAR_STATES, FULL_CAR_STATES>::zeros();
        let mut b_force = SMatrix::<f64, FULL_CAR_STATES, 4>::zeros();
        let mut b_road = SMatrix::<f64, FULL_CAR_STATES, 4>::zeros();
        for i in 0..7 {
            a0[(i, i + 7)] = 1.0;
        }
        for (i, &(x, y)) in levers.iter().enumerate() {
            // F_i's spring part over the state: k (zs + x th + y ph - zu_i)
            let mut spring = SVector::<f64, FULL_CAR_STATES>::zeros();
            spring[0] = k[i];
            spring[1] = k[i] * x;
            spring[2] = k[i] * y;
            spring[3 + i] = -k[i];
            let arms = [1.0, x, y];
            for (b, (&arm, &m)) in arms.iter().zip(inertia.iter()).enumerate() {
                for s in 0..n {
                    a0[(7 + b, s)] -= arm * spring[s] / m;
                }
                b_force[(7 + b, i)] = -arm / m;
            }
            for s in 0..n {
                a0[(10 + i, s)] += spring[s] / mu[i];
            }
            a0[(10 + i, 3 + i)] -= kt[i] / mu[i];
            b_force[(10 + i, i)] = 1.0 / mu[i];
            b_road[(10 + i, i)] = kt[i] / mu[i];
        }
        let l = f.a + f.b;
        let static_load = Corner::ALL.map(|c| {
            let share = if c.front() { f.b / l } else { f.a / l };
            crate::GRAVITY * (0.5 * f.ms * share + per_axle(c, f.mu_front, f.mu_rear))
        });
        Self { a0, b_force, b_road, levers, seat: (f.seat_x, f.seat_y), kt, static_load }
    }

    /// `x'` for damper forces `u` `N` and roads `zr` `m`.
    pub fn derivative(&self, x: &FullCarState, u: &[f64; 4], zr: &[f64; 4]) -> FullCarState {
        self.a0 * x + self.b_force * SVector::from(*u) + self.b_road * SVector::from(*zr)
    }

    /// The body's displacement `m` and velocity `m/s` over corner `i`.
    pub fn body_at(&self, x: &FullCarState, i: usize) -> (f64, f64) {
        let (lx, ly) = self.levers[i];
        (x[0] + lx * x[1] + ly * x[2], x[7] + lx * x[8] + ly * x[9])
    }

    /// Suspension travel `z_i - zu_i` `m` and its rate `m/s` at corner `i`.
    pub fn travel(&self, x: &FullCarState, i: usize) -> (f64, f64) {
        let (z, v) = self.body_at(x, i);
        (z - x[3 + i], v - x[10 + i])
    }

    /// The vertical acceleration `m/s^2` of the body at the point `(px, py)` `m` from the
    /// derivative `dx` of the state.
    pub fn accel_at(dx: &FullCarState, (px, py): (f64, f64)) -> f64 {
        dx[7] + px * dx[8] + py * dx[9]
    }

    /// The dynamic tyre load of corner `i` over its static load `-`.
    pub fn dynamic_load(&self, x: &FullCarState, zr: &[f64; 4], i: usize) -> f64 {
        self.kt[i] * (zr[i] - x[3 + i]) / self.static_load[i]
    }
}
