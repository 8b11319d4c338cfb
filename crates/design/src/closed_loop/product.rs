//! The product in the simulated car: the no_std controller (`semiactive_controller::Config`)
//! fed by the configured sensors at its sample rate, commanding the user's damper through its
//! lag; the force is the damper's at the true relative velocity, at every integration stage
//! (run with continuous sampling).

use semiactive_controller::{Config, Output};
use semiactive_quartercar::QuarterCar;
use semiactive_quartercar::simulation::{ForceLaw, SimState};

use super::corner_controller::CornerController;
use super::damper::Damper;
use super::law::EstimateStats;
use super::sensors::SensorSet;

/// The controller, its sensors and the damper.
#[derive(Debug, Clone)]
pub struct ProductLaw<const R: usize, const B: usize> {
    car: QuarterCar,
    corner: CornerController<R, B>,
    hold: usize,
    step: usize,
    last_force: f64,
    warm_up: f64,
    stats: EstimateStats,
    road_counts: [usize; R],
    band_counts: [usize; B],
}

impl<const R: usize, const B: usize> ProductLaw<R, B> {
    /// The controller `config` (its damper map: `damper.controller_map()`) with `sensors` on
    /// `car`, `hold` integration steps per controller sample; estimate statistics after
    /// `warm_up` `s`.
    pub fn new(
        car: QuarterCar,
        config: Config<R, B>,
        damper: Damper,
        sensors: SensorSet,
        hold: usize,
        warm_up: f64,
    ) -> Self {
        Self {
            car,
            corner: CornerController::new(config, damper, sensors),
            hold: hold.max(1),
            step: 0,
            last_force: 0.0,
            warm_up,
            stats: EstimateStats::default(),
            road_counts: [0; R],
            band_counts: [0; B],
        }
    }

    /// The body-velocity estimate's relative RMS error after the warm-up.
    pub fn body_velocity_error(&self) -> Option<f64> {
        self.stats.relative_rms_error()
    }

    /// Shares of the samples after the warm-up in each road class and each band.
    pub fn shares(&self) -> (Vec<f64>, Vec<f64>) {
        let n = self.road_counts.iter().sum::<usize>().max(1) as f64;
        (
            self.road_counts.iter().map(|&c| c as f64 / n).collect(),
            self.band_counts.iter().map(|&c| c as f64 / n).collect(),
        )
    }
}

impl<const R: usize, const B: usize> ForceLaw for ProductLaw<R, B> {
    type Report = Output;
    fn force(&mut self, s: &SimState) -> (f64, Output) {
        let c = &s.car;
        if s.stage == 0.0 {
            self.corner.advance(s.t);
            if self.step.is_multiple_of(self.hold) {
                let accel = (-self.last_force - self.car.k() * c.rattle()) / self.car.ms();
                let out = *self.corner.sample(c.rattle(), accel, s.speed);
                if s.t >= self.warm_up {
                    self.stats.add(f64::from(out.body_velocity), c.zs_dot);
                    if let Some(k) = self.road_counts.get_mut(usize::from(out.road)) {
                        *k += 1;
                    }
                    if let Some(k) = self.band_counts.get_mut(usize::from(out.band)) {
                        *k += 1;
                    }
                }
            }
            self.step += 1;
        }
        let u = self.corner.force(c.rel_velocity());
        self.last_force = u;
        (u, *self.corner.report())
    }
}
