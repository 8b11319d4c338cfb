//! The inertial filter (body accelerometer as input, relative displacement as measurement, bias
//! state) against the simulated truth: a passive car on the paper's roads, the accelerometer with
//! the default noise and a constant bias, the travel sensor with 0.1 mm noise. Measured (errors
//! from 5 s on, with the default power-on priming and acquisition): 4.1 / 3.2 / 2.5 % of the
//! body velocity's RMS on asphalt / concrete / rough; the steady-state design predicts 3.7 % on
//! asphalt (`InertialDesign::body_velocity_rms_error`).

use semiactive_controller::estimator::{InertialState, InertialTable};
use semiactive_design::controller_design::{DesignOptions, inertial_table};
use semiactive_quartercar::simulation::{
    ForceLaw, ForceSampling, RoadProfile, SimState, SimulationOptions, simulate,
};
use semiactive_quartercar::{QuarterCar, Road};

/// Gaussian noise (xorshift64* and Box-Muller).
struct Noise(u64);
impl Noise {
    fn uniform(&mut self) -> f64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        ((self.0.wrapping_mul(0x2545_F491_4F6C_DD1D) >> 11) as f64 + 0.5) / (1u64 << 53) as f64
    }
    fn gauss(&mut self) -> f64 {
        let (a, b) = (self.uniform(), self.uniform());
        (-2.0 * a.ln()).sqrt() * (2.0 * std::f64::consts::PI * b).cos()
    }
}

/// A viscous damper that runs the inertial filter on the sensors' readings each sample.
struct Probe {
    car: QuarterCar,
    c: f64,
    table: InertialTable,
    state: InertialState,
    noise: Noise,
    bias: f64,
    from_s: f64,
    sums: [f64; 2],
}

impl ForceLaw for Probe {
    type Report = ();
    fn force(&mut self, s: &SimState) -> (f64, ()) {
        let f = self.c * s.car.rel_velocity();
        if s.stage == 0.0 {
            let accel = (-f - self.car.k() * s.car.rattle()) / self.car.ms();
            let a = accel + self.bias + 0.02 * self.noise.gauss();
            let y = s.car.rattle() + 1.0e-4 * self.noise.gauss();
            let v = self.table.update(&mut self.state, s.speed as f32, a as f32, y as f32);
            if s.t >= self.from_s {
                self.sums[0] += (f64::from(v) - s.car.zs_dot).powi(2);
                self.sums[1] += s.car.zs_dot.powi(2);
            }
        }
        (f, ())
    }
}

/// The body-velocity estimate's RMS error over the truth's RMS from `from_s` on, and the final
/// bias estimate.
fn relative_error(road: Road, speed: f64, bias: f64, from_s: f64) -> (f64, f32) {
    let car = QuarterCar::default();
    let speeds = [2.5, 5.0, 10.0, 15.0, 20.0, 25.0, 30.0, 40.0];
    let o = DesignOptions::default();
    let (noise, stages) = (&o.inertial_noise, &o.inertial_acquisition);
    let table =
        inertial_table(&car, &Road::concrete(), 1000.0, &speeds, noise, stages, o.inertial_prime_s)
            .unwrap();
    let mut probe = Probe {
        car,
        c: 1500.0,
        table,
        state: InertialState::default(),
        noise: Noise(0x1234_5678_9ABC_DEF1),
        bias,
        from_s,
        sums: [0.0; 2],
    };
    let profile = RoadProfile::constant(road, speed, 120.0).unwrap();
    let opts = SimulationOptions {
        dt: 5.0e-4,
        sampling: ForceSampling::SampleAndHold { rate_hz: 1000.0 },
        record_every: 0,
        warm_up: 5.0,
        batch_duration: 10.0,
        seed: 7,
    };
    simulate(&car, &profile, &mut probe, &opts).unwrap();
    ((probe.sums[0] / probe.sums[1]).sqrt(), probe.state.bias())
}

#[test]
fn inertial_filter_follows_the_body_velocity_on_the_paper_roads() {
    for (name, road, speed) in [
        ("asphalt", Road::asphalt(), 20.0),
        ("concrete", Road::concrete(), 20.0),
        ("rough", Road::rough(), 15.0),
    ] {
        let (e, b) = relative_error(road, speed, 0.1, 5.0);
        println!("{name}: body-velocity error / RMS {e:.4}, bias estimate {b:.4} (true 0.1)");
        assert!(e < 0.1, "{name}: {e}");
        assert!((b - 0.1).abs() < 0.01, "{name}: {b}");
    }
}

/// Gravity left in the signal (a 9.81 m/s^2 offset): the power-on priming removes it at once.
/// Measured: 4.1 % from 5 s on (without the priming, 343 %: the slow bias dynamics take a
/// minute).
#[test]
fn gravity_left_in_the_signal_is_learnt() {
    let (e, b) = relative_error(Road::asphalt(), 20.0, 9.81, 5.0);
    println!("gravity: error from 5 s {e:.4}, bias {b:.4}");
    assert!(e < 0.1, "{e}");
    assert!((b - 9.81).abs() < 0.01, "{b}");
}
