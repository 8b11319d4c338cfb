//! One corner's product in a simulated car: the no_std controller (`semiactive_controller::Config`)
//! fed by the corner's sensors, commanding the user's damper through its lag. The quarter car's
//! [`super::ProductLaw`] runs one; the full car's closed loop (`crate::full_car_loop`) runs four.

use semiactive_controller::{Config, Measurement, Output, State};

use super::damper::Damper;
use super::plant::DamperPlant;
use super::sensors::SensorSet;

/// A corner's controller, sensors and damper.
#[derive(Debug, Clone)]
pub struct CornerController<const R: usize, const B: usize> {
    config: Config<R, B>,
    state: State<B>,
    plant: DamperPlant,
    sensors: SensorSet,
    period_us: u32,
    timestamp_us: u32,
    report: Output,
}

impl<const R: usize, const B: usize> CornerController<R, B> {
    /// The controller `config` (its damper map: `damper.controller_map()`) with `sensors`.
    pub fn new(config: Config<R, B>, damper: Damper, sensors: SensorSet) -> Self {
        let period_us = (1.0e6 / config.settings().sample_rate_hz).round() as u32;
        Self {
            config,
            state: State::new(),
            plant: DamperPlant::new(damper),
            sensors,
            period_us,
            timestamp_us: 0,
            report: Output::default(),
        }
    }

    /// Advances the damper's lag to time `t` `s`.
    pub fn advance(&mut self, t: f64) {
        self.plant.advance(t);
    }

    /// One controller sample from the TRUE suspension travel `m` and body acceleration over the
    /// corner `m/s^2` (the sensors add their noise and bias) at `speed` `m/s`: the damper's
    /// command moves toward the controller's current.
    pub fn sample(&mut self, rattle: f64, body_accel: f64, speed: f64) -> &Output {
        let r = self.sensors.read(rattle, body_accel);
        self.timestamp_us = self.timestamp_us.wrapping_add(self.period_us);
        let m = Measurement {
            rel_displacement: r.rel_displacement as f32,
            speed: speed as f32,
            timestamp_us: self.timestamp_us,
            body_accel: r.body_accel.map(|a| a as f32),
        };
        self.report = self.config.step(&mut self.state, &m);
        let cmd = self.plant.damper().command_from_controller(f64::from(self.report.current));
        self.plant.set_target(cmd);
        &self.report
    }

    /// The damper's force `N` at the TRUE relative velocity `v_rel` `m/s` with its present
    /// (lagged) command.
    pub fn force(&self, v_rel: f64) -> f64 {
        self.plant.force(v_rel)
    }

    /// The last sample's output.
    pub const fn report(&self) -> &Output {
        &self.report
    }
}
