//! The half car's parameters.

use serde::{Deserialize, Serialize};

use crate::error::{ModelError, positive};
use crate::vehicle::QuarterCar;

/// A half car in the pitch plane: a rigid body of mass `ms` and pitch inertia `iy` on two axles
/// at distances `a` (front) and `b` (rear) from its centre of mass, each with its suspension
/// spring, unsprung mass and tyre. The seat (driver) sits at `seat_x` ahead of the centre of
/// mass (negative: behind). All parameters SI (`kg`, `kg m^2`, `m`, `N/m`).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(try_from = "HalfCarFields", into = "HalfCarFields")]
pub struct HalfCar {
    f: HalfCarFields,
}

/// The plain serialised form of [`HalfCar`] (validated into one on deserialisation).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct HalfCarFields {
    /// Sprung (body) mass `kg`.
    pub ms: f64,
    /// Pitch moment of inertia of the body about its centre of mass `kg m^2`.
    pub iy: f64,
    /// Distance from the centre of mass to the front axle `m`.
    pub a: f64,
    /// Distance from the centre of mass to the rear axle `m`.
    pub b: f64,
    /// Front unsprung mass `kg`.
    pub mu_front: f64,
    /// Rear unsprung mass `kg`.
    pub mu_rear: f64,
    /// Front suspension stiffness `N/m`.
    pub k_front: f64,
    /// Rear suspension stiffness `N/m`.
    pub k_rear: f64,
    /// Front tyre stiffness `N/m`.
    pub kt_front: f64,
    /// Rear tyre stiffness `N/m`.
    pub kt_rear: f64,
    /// Position of the seat ahead of the centre of mass `m`, in `[-b, a]`.
    pub seat_x: f64,
}

impl HalfCarFields {
    /// `(name, value)` of every parameter, in declaration order (`seat_x` last).
    pub const fn named(&self) -> [(&'static str, f64); 11] {
        [
            ("ms", self.ms),
            ("iy", self.iy),
            ("a", self.a),
            ("b", self.b),
            ("mu_front", self.mu_front),
            ("mu_rear", self.mu_rear),
            ("k_front", self.k_front),
            ("k_rear", self.k_rear),
            ("kt_front", self.kt_front),
            ("kt_rear", self.kt_rear),
            ("seat_x", self.seat_x),
        ]
    }
}

impl TryFrom<HalfCarFields> for HalfCar {
    type Error = ModelError;
    fn try_from(f: HalfCarFields) -> Result<Self, ModelError> {
        Self::new(f)
    }
}

impl From<HalfCar> for HalfCarFields {
    fn from(c: HalfCar) -> Self {
        c.f
    }
}

/// The fields of [`HalfCar::from_axles`] (unchecked).
fn axle_fields(
    front: &QuarterCar,
    rear: &QuarterCar,
    l: f64,
    di: f64,
    seat_x: f64,
) -> HalfCarFields {
    let ms = front.ms() + rear.ms();
    let (a, b) = (l * rear.ms() / ms, l * front.ms() / ms);
    HalfCarFields {
        ms,
        iy: di * ms * a * b,
        a,
        b,
        mu_front: front.mu(),
        mu_rear: rear.mu(),
        k_front: front.k(),
        k_rear: rear.k(),
        kt_front: front.kt(),
        kt_rear: rear.kt(),
        seat_x,
    }
}

impl HalfCar {
    /// A typical passenger car's wheelbase `m` (the default of [`HalfCar::paper_axles`]).
    pub const DEFAULT_WHEELBASE: f64 = 2.7;
    /// A typical passenger car's dynamic index `iy / (ms a b)` (the default of
    /// [`HalfCar::paper_axles`]; 1 decouples the axles).
    pub const DEFAULT_DYNAMIC_INDEX: f64 = 1.2;

    /// The half car of `fields`.
    ///
    /// # Errors
    /// [`ModelError::NonPositiveParameter`] naming the first parameter that is not positive and
    /// finite, or `seat_x` if it is not finite or outside `[-b, a]`.
    pub fn new(fields: HalfCarFields) -> Result<Self, ModelError> {
        let f = fields;
        // every parameter but the seat's position must be positive
        for (name, v) in f.named().into_iter().take(10) {
            positive(name, v)?;
        }
        if !(f.seat_x.is_finite() && f.seat_x >= -f.b && f.seat_x <= f.a) {
            return Err(ModelError::NonPositiveParameter { field: "seat_x", value: f.seat_x });
        }
        Ok(Self { f })
    }

    /// Two quarter cars as the axles of one body: the body mass is the sum of their sprung
    /// masses, its centre of mass divides the wheelbase `l` `m` so that each axle carries its
    /// quarter car's sprung mass statically (`a = l ms_rear / ms`, `b = l ms_front / ms`), and
    /// the pitch inertia is `dynamic_index ms a b` (a dynamic index of 1 makes the two axles
    /// independent quarter cars). The seat is at `seat_x` `m` ahead of the centre of mass.
    ///
    /// # Errors
    /// [`ModelError::NonPositiveParameter`] for a bad `l`, `dynamic_index` or `seat_x`.
    pub fn from_axles(
        front: &QuarterCar,
        rear: &QuarterCar,
        l: f64,
        dynamic_index: f64,
        seat_x: f64,
    ) -> Result<Self, ModelError> {
        let l = positive("wheelbase", l)?;
        let di = positive("dynamic_index", dynamic_index)?;
        Self::new(axle_fields(front, rear, l, di, seat_x))
    }

    /// The paper's Table 1 quarter car at both axles, wheelbase [`Self::DEFAULT_WHEELBASE`],
    /// dynamic index [`Self::DEFAULT_DYNAMIC_INDEX`], the seat 0.3 m ahead of the centre of
    /// mass. (Not a published data set: a stand-in built from the paper's car until one is
    /// chosen.)
    pub fn paper_axles() -> Self {
        let q = QuarterCar::paper();
        // valid by construction: positive parameters, the seat between the axles (a = 1.35 m)
        Self { f: axle_fields(&q, &q, Self::DEFAULT_WHEELBASE, Self::DEFAULT_DYNAMIC_INDEX, 0.3) }
    }

    /// The parameters.
    pub const fn fields(&self) -> &HalfCarFields {
        &self.f
    }

    /// Wheelbase `a + b` `m`.
    pub fn wheelbase(&self) -> f64 {
        self.f.a + self.f.b
    }

    /// Dynamic index `iy / (ms a b)` (1: the axles decouple).
    pub fn dynamic_index(&self) -> f64 {
        self.f.iy / (self.f.ms * self.f.a * self.f.b)
    }

    /// Static loads of the front and rear wheels `N`: the body's share
    /// (`ms g b / l`, `ms g a / l`) plus the unsprung mass's weight.
    pub fn static_axle_loads(&self) -> (f64, f64) {
        let f = &self.f;
        let l = self.wheelbase();
        (
            crate::GRAVITY * (f.ms * f.b / l + f.mu_front),
            crate::GRAVITY * (f.ms * f.a / l + f.mu_rear),
        )
    }
}

impl Default for HalfCar {
    fn default() -> Self {
        Self::paper_axles()
    }
}
