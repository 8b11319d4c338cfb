//! The full car's closed loop (issue 13, `docs/model.md` §15.4): the product at every corner of
//! a full car (heave, pitch, roll, four wheels; left and right wheel paths related by a
//! [`TrackCoherence`], the rear wheels on the front wheels' paths delayed), judged as the quarter
//! car's loop is ([`crate::closed_loop`]): against the passive damper of EQUAL road holding.
//!
//! - [`axle_schedules`]: each axle's corner as a quarter car (its share of the sprung mass, its
//!   wheel, spring and tyre), the paper's problem solved for it over roads x bands with the
//!   coefficients bounded by the damper ([`DampingSettings::for_damper`]), and the product's
//!   controller configuration for it;
//! - [`simulate_full_car`]: the time-domain run of a [`FullCarLaw`] (linear dampers or the
//!   product), its seat's raw and `W_k`-weighted acceleration, heave, pitch, roll and each
//!   corner's dynamic load and travel;
//! - [`FullCarPassiveCurve`]: passive dampers per axle over a grid, exact, and the match of
//!   equal road holding (`sqrt(mean_i load_i^2)`);
//! - [`full_car_closed_loop`]: the product against its passive match.

mod passive;
mod simulate;
mod wheel_roads;

pub use passive::{FULL_CAR_PASSIVE_POINTS, FullCarPassiveCurve, FullCarPassivePoint};
pub use simulate::{
    FullCarLaw, FullCarLoopOptions, FullCarRun, MAX_FULL_CAR_DURATION_S, simulate_full_car,
};
pub use wheel_roads::WheelRoads;

use semiactive_controller::Config;
use semiactive_quartercar::full_car::{FullCar, TrackCoherence};
use semiactive_quartercar::{Damping, ModelError, QuarterCar, Road};

use crate::closed_loop::{Damper, LossChainOptions, Sensors, product_config};
use crate::controller_design::DesignError;
use crate::{BandPolicy, DampingError, DampingSchedule, DampingSettings, NamedRoad};

/// What can go wrong in a full-car closed loop.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum FullCarLoopError {
    /// The vehicle or a passive damper is invalid, or the car is unstable.
    #[error(transparent)]
    Model(#[from] ModelError),
    /// An axle's schedule could not be designed.
    #[error(transparent)]
    Damping(#[from] DampingError),
    /// A controller configuration, option, sensor or simulation failed.
    #[error(transparent)]
    Design(#[from] DesignError),
}

/// The front and the rear axle's corner as quarter cars: the corner's static share of the sprung
/// mass (`ms b / (2 l)` front, `ms a / (2 l)` rear), its wheel, spring and tyre, and
/// `rattle_space` `m`.
///
/// # Errors
/// [`ModelError`] for a bad `rattle_space`.
pub fn axle_quarter_cars(car: &FullCar, rattle_space: f64) -> Result<[QuarterCar; 2], ModelError> {
    let f = car.fields();
    let l = f.a + f.b;
    Ok([
        QuarterCar::new(0.5 * f.ms * f.b / l, f.mu_front, f.k_front, f.kt_front, rattle_space)?,
        QuarterCar::new(0.5 * f.ms * f.a / l, f.mu_rear, f.k_rear, f.kt_rear, rattle_space)?,
    ])
}

/// Each axle's schedule and controller.
#[derive(Debug, Clone)]
pub struct AxleSchedules {
    /// The front and the rear axle's corner cars.
    pub cars: [QuarterCar; 2],
    /// Their schedules (the paper's roads and bands).
    pub schedules: [DampingSchedule; 2],
    /// Their controller configurations.
    pub configs: Box<[Config<3, 4>; 2]>,
}

/// The paper's problem (its three roads and four bands, [`BandPolicy::PAPER`]) for each axle's
/// corner ([`axle_quarter_cars`]), the coefficients bounded by `damper`'s hardest slope:
/// `(cars, schedules)`, front then rear (no controller configurations: see
/// [`axle_schedules`]).
///
/// # Errors
/// [`FullCarLoopError`] for a bad car, settings or damper.
pub fn axle_tables(
    car: &FullCar,
    rattle_space: f64,
    settings: &DampingSettings,
    damper: &Damper,
) -> Result<([QuarterCar; 2], [DampingSchedule; 2]), FullCarLoopError> {
    let cars = axle_quarter_cars(car, rattle_space)?;
    let settings = settings.clone().for_damper(damper.dissipative_range());
    let design = |q: &QuarterCar| {
        DampingSchedule::optimize(q, &NamedRoad::paper(), &BandPolicy::PAPER, &settings)
    };
    let schedules = [design(&cars[0])?, design(&cars[1])?];
    Ok((cars, schedules))
}

/// [`axle_tables`] and the product's configuration for each axle (as the loss chain's,
/// [`product_config`]).
///
/// # Errors
/// [`FullCarLoopError`] for a bad car, settings or damper.
pub fn axle_schedules(
    car: &FullCar,
    rattle_space: f64,
    settings: &DampingSettings,
    damper: &Damper,
) -> Result<AxleSchedules, FullCarLoopError> {
    let (cars, schedules) = axle_tables(car, rattle_space, settings, damper)?;
    let configs = axle_configs(&cars, &schedules, damper)?;
    Ok(AxleSchedules { cars, schedules, configs })
}

/// The product's configuration of each axle's schedule on its corner car (as the loss
/// chain's, [`product_config`]).
///
/// # Errors
/// [`FullCarLoopError`] if a schedule is not 3 x 4 or a configuration fails.
pub fn axle_configs(
    cars: &[QuarterCar; 2],
    schedules: &[DampingSchedule; 2],
    damper: &Damper,
) -> Result<Box<[Config<3, 4>; 2]>, FullCarLoopError> {
    let config = |k: usize| -> Result<Config<3, 4>, FullCarLoopError> {
        let table = schedules[k].to_controller::<3, 4>()?;
        Ok(product_config(&cars[k], &table, damper, &LossChainOptions::default())?)
    };
    Ok(Box::new([config(0)?, config(1)?]))
}

/// The controller configurations of a schedule designed on the full car
/// ([`crate::full_car_design::optimize_full_car_schedule`], over the same roads and bands as
/// the axles' `schedules`): each axle's table takes the full car's `(c1, c2)` of its corners,
/// with the axle's corner car (`cars`) for the estimators and the RMS tables.
///
/// # Errors
/// [`FullCarLoopError`] if the shapes differ or a configuration fails.
pub fn full_car_configs(
    cars: &[QuarterCar; 2],
    schedules: &[DampingSchedule; 2],
    schedule: &crate::full_car_design::FullCarSchedule,
    damper: &Damper,
) -> Result<Box<[Config<3, 4>; 2]>, FullCarLoopError> {
    let mut tables = schedules.clone();
    for (axle, s) in tables.iter_mut().enumerate() {
        if schedule.cells.len() != s.cells.len()
            || schedule.cells.iter().zip(&s.cells).any(|(a, b)| a.len() != b.len())
        {
            return Err(DampingError::Shape(
                "the full car's schedule and the axles' differ".into(),
            )
            .into());
        }
        for (row, full_row) in s.cells.iter_mut().zip(&schedule.cells) {
            for (cell, full) in row.iter_mut().zip(full_row) {
                (cell.c1, cell.c2) = if axle == 0 { full.front } else { full.rear };
                cell.status = if full.feasible {
                    crate::BandStatus::Optimal
                } else {
                    crate::BandStatus::Infeasible
                };
            }
        }
    }
    axle_configs(cars, &tables, damper)
}

/// The product on a full car against the passive damper of equal road holding.
#[derive(Debug, Clone, PartialEq)]
pub struct FullCarLoop {
    /// The product's run.
    pub product: FullCarRun,
    /// The passive grid (exact).
    pub passive_curve: FullCarPassiveCurve,
    /// The most comfortable passive dampers with the product's road holding or better.
    pub passive_match: FullCarPassivePoint,
    /// That passive damper simulated on the same roads (its weighted seat acceleration, and a
    /// check of the simulation against the exact values).
    pub passive_match_run: FullCarRun,
    /// `1 - product seat RMS / passive match seat RMS (exact)`.
    pub comfort_gain: f64,
    /// `1 - product a_w / passive match a_w`, both simulated.
    pub weighted_gain: f64,
}

/// Runs the product (`configs`: front and rear axle, e.g. from [`axle_schedules`]) with `damper`
/// and `sensors` at every corner of `car` on `road` at `speed` `m/s`, and compares it with the
/// passive dampers (`c_front`, `c_rear` over `passive_range` `Ns/m`) of equal road holding,
/// polling `interrupt`.
///
/// # Errors
/// [`FullCarLoopError`] for bad input, an unstable car or an interrupt.
#[allow(clippy::too_many_arguments)]
pub fn full_car_closed_loop(
    car: &FullCar,
    road: &Road,
    speed: f64,
    coherence: TrackCoherence,
    configs: &[Config<3, 4>; 2],
    damper: &Damper,
    sensors: &Sensors,
    passive_range: (f64, f64),
    options: &FullCarLoopOptions,
    interrupt: &dyn Fn() -> bool,
) -> Result<FullCarLoop, FullCarLoopError> {
    let law =
        FullCarLaw::Product { configs: Box::new(*configs), damper: *damper, sensors: *sensors };
    let product = simulate_full_car(car, road, speed, coherence, &law, options, interrupt)?;
    let passive_curve = FullCarPassiveCurve::new(car, road, speed, coherence, passive_range)?;
    let passive_match = passive_curve.equal_road_holding(product.road_holding);
    let (f, r) =
        (Damping::new(passive_match.c_front, 0.0)?, Damping::new(passive_match.c_rear, 0.0)?);
    let passive = FullCarLaw::<3, 4>::Linear([f, f, r, r]);
    let passive_match_run =
        simulate_full_car(car, road, speed, coherence, &passive, options, interrupt)?;
    Ok(FullCarLoop {
        comfort_gain: 1.0 - product.seat_accel / passive_match.seat_accel,
        weighted_gain: 1.0 - product.seat_weighted / passive_match_run.seat_weighted,
        product,
        passive_curve,
        passive_match,
        passive_match_run,
    })
}
