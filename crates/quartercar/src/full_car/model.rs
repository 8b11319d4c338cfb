//! The full car's parameters, linear system and exact stationary variances.
//!
//! Coordinates: heave `zs`, pitch `th` (nose up positive), roll `ph` (left side up positive);
//! the body moves over corner `i` at `x_i` ahead of and `y_i` left of the centre of mass by
//! `z_i = zs + x_i th + y_i ph` (`x = a` front, `-b` rear; `y = +t/2` left, `-t/2` right). With
//! the modified skyhook force `F_i = k_i (z_i - zu_i) + c1_i (z_i' - zu_i') + c2_i z_i'`:
//!
//! ```text
//! ms zs'' = -sum F_i,   iy th'' = -sum x_i F_i,   ix ph'' = -sum y_i F_i,
//! mu_i zu_i'' = F_i - kt_i (zu_i - zr_i)
//! ```
//!
//! The wheel paths: `zr_left = c + d`, `zr_right = c - d` with a common profile `c` and a
//! difference profile `d`, independent first-order processes (§4.2); the rear axle sees the front
//! axle's `c` and `d` delayed by `tau = (a + b) / v`. Identical paths (`d = 0`) and independent
//! paths of the road's spectrum (`c`, `d` each of half its variance) are the two limits
//! ([`TrackCoherence`]); the coherence of `S_c - S_d` over `S_c + S_d` is frequency-dependent in
//! between. For each of the two independent noises the covariance is §14.2's
//! `P_ff + P_rr + e^{A tau} X + (e^{A tau} X)^T`, and they add (`DelayedCovariance`, shared with
//! the half car).

use nalgebra::{DMatrix, DVector};
use serde::{Deserialize, Serialize};

use crate::damping::Damping;
use crate::error::{ModelError, positive};
use crate::half_car::HalfCar;
use crate::road::Road;
use crate::state_space::DelayedCovariance;

/// All states: heave, pitch, roll, the four wheels and their velocities (14), and the four road
/// states `[c_f, d_f, c_r, d_r]`.
pub(crate) const STATES: usize = 18;

/// A corner of the car.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Corner {
    /// Front left.
    FrontLeft,
    /// Front right.
    FrontRight,
    /// Rear left.
    RearLeft,
    /// Rear right.
    RearRight,
}

impl Corner {
    /// The four corners in this order.
    pub const ALL: [Self; 4] = [Self::FrontLeft, Self::FrontRight, Self::RearLeft, Self::RearRight];
    /// `true` for the front axle.
    pub const fn front(self) -> bool {
        matches!(self, Self::FrontLeft | Self::FrontRight)
    }
    /// `true` for the left side.
    pub const fn left(self) -> bool {
        matches!(self, Self::FrontLeft | Self::RearLeft)
    }
}

/// The full car's parameters (SI): left-right symmetric axles.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct FullCarFields {
    /// Sprung mass `kg`.
    pub ms: f64,
    /// Roll inertia about the centre of mass `kg m^2`.
    pub ix: f64,
    /// Pitch inertia about the centre of mass `kg m^2`.
    pub iy: f64,
    /// Centre of mass to front axle `m`.
    pub a: f64,
    /// Centre of mass to rear axle `m`.
    pub b: f64,
    /// Front track width `m`.
    pub track_front: f64,
    /// Rear track width `m`.
    pub track_rear: f64,
    /// Unsprung mass of a front / rear wheel `kg`.
    pub mu_front: f64,
    /// Unsprung mass of a rear wheel `kg`.
    pub mu_rear: f64,
    /// Suspension stiffness of a front corner `N/m`.
    pub k_front: f64,
    /// Suspension stiffness of a rear corner `N/m`.
    pub k_rear: f64,
    /// Tyre stiffness of a front wheel `N/m`.
    pub kt_front: f64,
    /// Tyre stiffness of a rear wheel `N/m`.
    pub kt_rear: f64,
    /// Seat position ahead of the centre of mass `m`.
    pub seat_x: f64,
    /// Seat position left of the centre of mass `m`.
    pub seat_y: f64,
}

impl FullCarFields {
    /// `(name, value)` of every parameter, in declaration order (the seat's position last).
    pub const fn named(&self) -> [(&'static str, f64); 15] {
        [
            ("ms", self.ms),
            ("ix", self.ix),
            ("iy", self.iy),
            ("a", self.a),
            ("b", self.b),
            ("track_front", self.track_front),
            ("track_rear", self.track_rear),
            ("mu_front", self.mu_front),
            ("mu_rear", self.mu_rear),
            ("k_front", self.k_front),
            ("k_rear", self.k_rear),
            ("kt_front", self.kt_front),
            ("kt_rear", self.kt_rear),
            ("seat_x", self.seat_x),
            ("seat_y", self.seat_y),
        ]
    }
}

/// A validated full car.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FullCar {
    f: FullCarFields,
}

impl FullCar {
    /// The car of `f`.
    ///
    /// # Errors
    /// [`ModelError::NonPositiveParameter`] naming the first parameter that is not positive and
    /// finite, or `seat_x` / `seat_y` outside the wheelbase / the track.
    pub fn new(f: FullCarFields) -> Result<Self, ModelError> {
        // every parameter but the seat's position must be positive
        for (field, value) in f.named().into_iter().take(13) {
            positive(field, value)?;
        }
        if !(f.seat_x.is_finite() && f.seat_x >= -f.b && f.seat_x <= f.a) {
            return Err(ModelError::NonPositiveParameter { field: "seat_x", value: f.seat_x });
        }
        let half_track = 0.5 * f.track_front.min(f.track_rear);
        if !(f.seat_y.is_finite() && f.seat_y.abs() <= half_track) {
            return Err(ModelError::NonPositiveParameter { field: "seat_y", value: f.seat_y });
        }
        Ok(Self { f })
    }

    /// A full car made of `half` on each side: twice its masses and pitch inertia, its axles at
    /// each side, tracks `track_front`, `track_rear` `m`, roll inertia `ix` `kg m^2`, the seat
    /// at the half car's `seat_x` and `seat_y` `m` left of the centre line.
    ///
    /// # Errors
    /// As [`FullCar::new`].
    pub fn from_half_car(
        half: &HalfCar,
        ix: f64,
        track_front: f64,
        track_rear: f64,
        seat_y: f64,
    ) -> Result<Self, ModelError> {
        Self::new(half_car_fields(half, ix, track_front, track_rear, seat_y))
    }

    /// The parameters.
    pub const fn fields(&self) -> &FullCarFields {
        &self.f
    }

    /// The paper's Table 1 corner at each of the four corners: [`HalfCar::paper_axles`] on each
    /// side, roll inertia 450 `kg m^2`, tracks 1.5 / 1.48 `m`, the seat 0.35 `m` left of the
    /// centre line (a stand-in, not a published data set).
    pub fn paper_corners() -> Self {
        // valid by construction: the half car's positive parameters, the seat inside the track
        Self { f: half_car_fields(&HalfCar::paper_axles(), 450.0, 1.5, 1.48, 0.35) }
    }

    /// Corner `c`'s position ahead of the centre of mass `m` (`a` or `-b`).
    pub const fn x(&self, c: Corner) -> f64 {
        if c.front() { self.f.a } else { -self.f.b }
    }
    /// Corner `c`'s position left of the centre of mass `m` (half a track, `+` left).
    pub const fn y(&self, c: Corner) -> f64 {
        let t = if c.front() { self.f.track_front } else { self.f.track_rear };
        if c.left() { 0.5 * t } else { -0.5 * t }
    }
}

/// The full car of [`FullCar::from_half_car`], unchecked.
fn half_car_fields(
    half: &HalfCar,
    ix: f64,
    track_front: f64,
    track_rear: f64,
    seat_y: f64,
) -> FullCarFields {
    let h = half.fields();
    FullCarFields {
        ms: 2.0 * h.ms,
        ix,
        iy: 2.0 * h.iy,
        a: h.a,
        b: h.b,
        track_front,
        track_rear,
        mu_front: h.mu_front,
        mu_rear: h.mu_rear,
        k_front: h.k_front,
        k_rear: h.k_rear,
        kt_front: h.kt_front,
        kt_rear: h.kt_rear,
        seat_x: h.seat_x,
        seat_y,
    }
}

/// How the left and right wheel paths relate (`zr_left = c + d`, `zr_right = c - d`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum TrackCoherence {
    /// The same profile under both wheels of an axle (`d = 0`): no roll excitation.
    Identical,
    /// Independent paths, each with the road's spectrum (`c` and `d` each the road's process
    /// with half its variance).
    Independent,
    /// A common profile `c` and a difference profile `d` of their own first-order spectra.
    CommonDifference {
        /// The common profile's road.
        common: Road,
        /// The difference profile's road.
        difference: Road,
    },
}

impl TrackCoherence {
    /// The common and the difference profiles' roads for `road` (`None`: the profile is zero):
    /// `road` and none for identical paths, `road` with `sigma / sqrt 2` for both for independent
    /// ones.
    pub fn profiles(&self, road: &Road) -> (Option<Road>, Option<Road>) {
        match *self {
            Self::Identical => (Some(*road), None),
            Self::Independent => {
                let half = |r: &Road| Road::new(r.a(), r.sigma() / 2f64.sqrt()).ok();
                (half(road), half(road))
            }
            Self::CommonDifference { common, difference } => (Some(common), Some(difference)),
        }
    }
}

/// The full car's variances (SI units squared).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FullCarVariances {
    /// Heave acceleration `zs''`.
    pub heave_accel: f64,
    /// Pitch acceleration `th''` `(rad/s^2)^2`.
    pub pitch_accel: f64,
    /// Roll acceleration `ph''` `(rad/s^2)^2`.
    pub roll_accel: f64,
    /// Vertical acceleration at the seat `zs'' + seat_x th'' + seat_y ph''`.
    pub seat_accel: f64,
    /// Suspension travel `z_i - zu_i` per corner ([`Corner::ALL`] order).
    pub rattle: [f64; 4],
    /// Dynamic tyre load over the corner's static load per corner.
    pub dynamic_load: [f64; 4],
    /// Relative velocity `z_i' - zu_i'` per corner `(m/s)^2` (the damper's stroke rate).
    pub rel_velocity: [f64; 4],
    /// The body's velocity over the corner `z_i'` per corner `(m/s)^2` (the skyhook term's).
    pub body_velocity: [f64; 4],
}

/// The number of the full car's outputs ([`FullCarVariances::to_vec`]).
pub const FULL_CAR_OUTPUTS: usize = 20;

/// The system `(A, [(B_f, B_r); 2], rows)` of the full car: the two noise sources (common,
/// difference), each entering the front road state and, delayed, the rear one.
#[doc(hidden)]
pub struct System {
    /// System matrix (18 x 18).
    pub a: DMatrix<f64>,
    /// The noise sources' `(B_f, B_r)`.
    pub sources: Vec<(DVector<f64>, DVector<f64>)>,
    /// The rear delay `s`.
    pub delay: f64,
    /// Output rows (heave, pitch, roll, seat, 4 travels, 4 loads).
    pub rows: Vec<DVector<f64>>,
}

/// The full car's linear system (for tests and simulations).
#[doc(hidden)]
pub fn system(
    car: &FullCar,
    dampers: &[Damping; 4],
    coherence: TrackCoherence,
    road: &Road,
    speed: f64,
) -> System {
    system_raw(car, dampers.map(|d| (d.c1(), d.c2())), coherence, road, speed)
}

/// [`system`] with the corners' `(c1, c2)` unchecked (the system is linear in them: the
/// gradients use unit and zero coefficients).
pub(crate) fn system_raw(
    car: &FullCar,
    dampers: [(f64, f64); 4],
    coherence: TrackCoherence,
    road: &Road,
    speed: f64,
) -> System {
    let f = &car.f;
    let mut a = DMatrix::<f64>::zeros(STATES, STATES);
    for i in 0..7 {
        a[(i, i + 7)] = 1.0;
    }
    // the force of corner i as a row over the state
    let force = |k: usize, c: Corner| {
        let (kk, d) = (if c.front() { f.k_front } else { f.k_rear }, dampers[k]);
        let (x, y) = (car.x(c), car.y(c));
        let mut g = DVector::<f64>::zeros(STATES);
        let body = [(0, 1.0), (1, x), (2, y)];
        for (s, lever) in body {
            g[s] += kk * lever;
            g[s + 7] += (d.0 + d.1) * lever;
        }
        g[3 + k] -= kk;
        g[10 + k] -= d.0;
        g
    };
    let forces: Vec<DVector<f64>> =
        Corner::ALL.iter().enumerate().map(|(k, &c)| force(k, c)).collect();
    let mut heave = DVector::<f64>::zeros(STATES);
    let mut pitch = DVector::<f64>::zeros(STATES);
    let mut roll = DVector::<f64>::zeros(STATES);
    for (k, &c) in Corner::ALL.iter().enumerate() {
        heave -= &forces[k] / f.ms;
        pitch -= &forces[k] * (car.x(c) / f.iy);
        roll -= &forces[k] * (car.y(c) / f.ix);
    }
    a.set_row(7, &heave.transpose());
    a.set_row(8, &pitch.transpose());
    a.set_row(9, &roll.transpose());
    // road states [c_f, d_f, c_r, d_r]; the wheel's road: c + d (left) or c - d (right)
    let road_row = |c: Corner| {
        let mut r = DVector::<f64>::zeros(STATES);
        let (ci, di) = if c.front() { (14, 15) } else { (16, 17) };
        r[ci] = 1.0;
        r[di] = if c.left() { 1.0 } else { -1.0 };
        r
    };
    for (k, &c) in Corner::ALL.iter().enumerate() {
        let (mu, kt) = if c.front() { (f.mu_front, f.kt_front) } else { (f.mu_rear, f.kt_rear) };
        let mut row = &forces[k] / mu;
        row[3 + k] -= kt / mu;
        row += road_row(c) * (kt / mu);
        a.set_row(10 + k, &row.transpose());
    }
    let (common, difference) = coherence.profiles(road);
    let mut sources = Vec::new();
    // a profile's filter decays at alpha even without noise (d = 0 stays 0)
    let (ac, ad) =
        (common.map_or(1.0, |r| r.a() * speed), difference.map_or(1.0, |r| r.a() * speed));
    a[(14, 14)] = -ac;
    a[(16, 16)] = -ac;
    a[(15, 15)] = -ad;
    a[(17, 17)] = -ad;
    for (profile, front_state, rear_state) in [(common, 14, 16), (difference, 15, 17)] {
        if let Some(r) = profile {
            let alpha = r.a() * speed;
            let gain = (2.0 * alpha).sqrt() * r.sigma();
            let (mut bf, mut br) = (DVector::zeros(STATES), DVector::zeros(STATES));
            bf[front_state] = gain;
            br[rear_state] = gain;
            sources.push((bf, br));
        }
    }
    let static_load = |c: Corner| {
        let l = f.a + f.b;
        let share = if c.front() { f.b / l } else { f.a / l };
        let mu = if c.front() { f.mu_front } else { f.mu_rear };
        crate::GRAVITY * (0.5 * f.ms * share + mu)
    };
    let mut rows = vec![
        heave.clone(),
        pitch.clone(),
        roll.clone(),
        &heave + &pitch * f.seat_x + &roll * f.seat_y,
    ];
    for (k, &c) in Corner::ALL.iter().enumerate() {
        let mut r = DVector::<f64>::zeros(STATES);
        r[0] = 1.0;
        r[1] = car.x(c);
        r[2] = car.y(c);
        r[3 + k] = -1.0;
        rows.push(r);
    }
    for (k, &c) in Corner::ALL.iter().enumerate() {
        let kt = if c.front() { f.kt_front } else { f.kt_rear };
        let mut r = road_row(c);
        r[3 + k] -= 1.0;
        rows.push(r * (kt / static_load(c)));
    }
    // the corners' relative and body velocities
    for body_only in [false, true] {
        for (k, &c) in Corner::ALL.iter().enumerate() {
            let mut r = DVector::<f64>::zeros(STATES);
            r[7] = 1.0;
            r[8] = car.x(c);
            r[9] = car.y(c);
            if !body_only {
                r[10 + k] = -1.0;
            }
            rows.push(r);
        }
    }
    System { a, sources, delay: (f.a + f.b) / speed, rows }
}

/// The variances of the full car with the corner dampers `dampers` ([`Corner::ALL`] order) on
/// `road` at `speed` `m/s`, the wheel paths related by `coherence`, exactly (no approximation of
/// the delay).
///
/// # Errors
/// [`ModelError::NonPositiveParameter`] for a bad `speed`; [`ModelError::Unstable`] if the car is
/// not stable.
pub fn full_car_variances(
    car: &FullCar,
    dampers: &[Damping; 4],
    road: &Road,
    coherence: TrackCoherence,
    speed: f64,
) -> Result<FullCarVariances, ModelError> {
    let s = system(car, dampers, coherence, road, positive("speed", speed)?);
    let cov = DelayedCovariance::new(s.a.clone(), &s.sources, s.delay)?;
    let v: Vec<f64> = s.rows.iter().map(|r| cov.variance(r)).collect();
    Ok(FullCarVariances::from_slice(&v))
}

impl FullCarVariances {
    /// The values in output order (heave, pitch, roll, seat, 4 travels, 4 loads, 4 relative
    /// and 4 body velocities).
    pub fn to_vec(&self) -> Vec<f64> {
        let mut v = vec![self.heave_accel, self.pitch_accel, self.roll_accel, self.seat_accel];
        v.extend_from_slice(&self.rattle);
        v.extend_from_slice(&self.dynamic_load);
        v.extend_from_slice(&self.rel_velocity);
        v.extend_from_slice(&self.body_velocity);
        v
    }

    /// The variances from their values in [`FullCarVariances::to_vec`]'s order.
    pub fn from_values(v: &[f64; FULL_CAR_OUTPUTS]) -> Self {
        Self::from_slice(v)
    }

    pub(crate) fn from_slice(v: &[f64]) -> Self {
        Self {
            heave_accel: v[0],
            pitch_accel: v[1],
            roll_accel: v[2],
            seat_accel: v[3],
            rattle: [v[4], v[5], v[6], v[7]],
            dynamic_load: [v[8], v[9], v[10], v[11]],
            rel_velocity: [v[12], v[13], v[14], v[15]],
            body_velocity: [v[16], v[17], v[18], v[19]],
        }
    }
}

/// The corners' coefficients with coefficient `j` (`[c1_fl, c2_fl, c1_fr, ...]`) at 1 and the
/// others at 0.
pub(crate) fn unit_coefficient(j: usize) -> [(f64, f64); 4] {
    let mut u = [(0.0, 0.0); 4];
    if j.is_multiple_of(2) {
        u[j / 2].0 = 1.0;
    } else {
        u[j / 2].1 = 1.0;
    }
    u
}

/// The variances of [`full_car_variances`] and their exact derivatives with respect to the eight
/// coefficients `(c1, c2)` of the corners in [`Corner::ALL`] order (`[c1_fl, c2_fl, c1_fr, ...]`),
/// each as a [`FullCarVariances`] of derivatives: the half car's method (`docs/model.md` §14.3)
/// for each of the two noise sources.
///
/// # Errors
/// As [`full_car_variances`].
pub fn full_car_variance_gradients(
    car: &FullCar,
    dampers: &[Damping; 4],
    road: &Road,
    coherence: TrackCoherence,
    speed: f64,
) -> Result<(FullCarVariances, [FullCarVariances; 8]), ModelError> {
    let speed = positive("speed", speed)?;
    let s = system(car, dampers, coherence, road, speed);
    let zero = system_raw(car, [(0.0, 0.0); 4], coherence, road, speed);
    let cov = DelayedCovariance::new(s.a.clone(), &s.sources, s.delay)?;
    let values: Vec<f64> = s.rows.iter().map(|r| cov.variance(r)).collect();
    let mut grads = [FullCarVariances::from_slice(&[0.0; FULL_CAR_OUTPUTS]); 8];
    // the rows as the columns of R: d(r^T P r) = r^T dP r + 2 dr^T P r, all rows at once
    let r = DMatrix::from_columns(&s.rows);
    let pr = cov.p() * &r;
    for (j, grad) in grads.iter_mut().enumerate() {
        let dir = system_raw(car, unit_coefficient(j), coherence, road, speed);
        let dp = cov.derivative(&(&dir.a - &zero.a))?;
        let dpr = &dp * &r;
        let g: Vec<f64> = (0..s.rows.len())
            .map(|l| {
                let dr = &dir.rows[l] - &zero.rows[l];
                let moved = if dr.amax() > 0.0 { 2.0 * dr.dot(&pr.column(l)) } else { 0.0 };
                s.rows[l].dot(&dpr.column(l)) + moved
            })
            .collect();
        *grad = FullCarVariances::from_slice(&g);
    }
    Ok((FullCarVariances::from_slice(&values), grads))
}
