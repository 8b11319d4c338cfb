//! The closed-form ISO 2631-1 weighted acceleration against Monte Carlo: the simulated quarter
//! car (RK4, exact road generator) with the linear damper, its body acceleration filtered by a
//! digital `W_k` (each second-order section of Annex A by the bilinear transform with the corner
//! prewarped), the RMS over 1200 s against `sqrt(a_w^2)` from `weighted_accel_variance`.
//! Measured: -0.72 % (asphalt, 1500 Ns/m) and -0.37 % (rough, (800, 3000)), standard errors
//! about 0.45 %.

use core::f64::consts::PI;

use semiactive_quartercar::comfort::{Weighting, weighted_accel_variance};
use semiactive_quartercar::simulation::{
    ForceLaw, ForceSampling, LinearDamper, RoadProfile, SimState, SimulationOptions, simulate,
};
use semiactive_quartercar::{Band, Damping, QuarterCar, Road};

/// A biquad `(b0 + b1 s + b2 s^2) / (a0 + a1 s + a2 s^2)` discretised by the bilinear transform
/// at the sample period `dt`, prewarped at `w` `rad/s`; direct form II transposed.
struct Section {
    b: [f64; 3],
    a: [f64; 2],
    z: [f64; 2],
}

impl Section {
    fn new(num: [f64; 3], den: [f64; 3], w: f64, dt: f64) -> Self {
        let k = w / (w * dt / 2.0).tan();
        let (n, d) = (num, den);
        // s = k (1 - z^-1) / (1 + z^-1)
        let bz = [
            n[0] + n[1] * k + n[2] * k * k,
            2.0 * n[0] - 2.0 * n[2] * k * k,
            n[0] - n[1] * k + n[2] * k * k,
        ];
        let az = [
            d[0] + d[1] * k + d[2] * k * k,
            2.0 * d[0] - 2.0 * d[2] * k * k,
            d[0] - d[1] * k + d[2] * k * k,
        ];
        Self { b: bz.map(|x| x / az[0]), a: [az[1] / az[0], az[2] / az[0]], z: [0.0; 2] }
    }
    fn step(&mut self, x: f64) -> f64 {
        let y = self.b[0] * x + self.z[0];
        self.z[0] = self.b[1] * x - self.a[0] * y + self.z[1];
        self.z[1] = self.b[2] * x - self.a[1] * y;
        y
    }
}

/// The four sections of `W_k` (Annex A), each prewarped at its own corner.
fn wk_sections(dt: f64) -> Vec<Section> {
    let w = |f: f64| 2.0 * PI * f;
    let q = 1.0 / 2f64.sqrt();
    let (w1, w2, w3, w4, w5, w6) = (w(0.4), w(100.0), w(12.5), w(12.5), w(2.37), w(3.35));
    vec![
        Section::new([0.0, 0.0, 1.0], [w1 * w1, w1 / q, 1.0], w1, dt),
        Section::new([w2 * w2, 0.0, 0.0], [w2 * w2, w2 / q, 1.0], w2, dt),
        Section::new([w4 * w4, w4 * w4 / w3, 0.0], [w4 * w4, w4 / 0.63, 1.0], w4, dt),
        Section::new([w5 * w5, w5 / 0.91, 1.0], [w6 * w6, w6 / 0.91, 1.0], (w5 * w6).sqrt(), dt),
    ]
}

/// The linear damper that also filters the body acceleration at the start of every step (where
/// it is exact: `zs'' = (-F - k (zs - zu)) / ms`) and sums the weighted square after a warm-up,
/// in batches of 60 s.
struct Probe {
    car: QuarterCar,
    law: LinearDamper,
    filters: Vec<Section>,
    batch: (f64, usize),
    batches: Vec<f64>,
    per_batch: usize,
}

impl ForceLaw for Probe {
    type Report = ();
    fn force(&mut self, s: &SimState) -> (f64, ()) {
        let (f, ()) = self.law.force(s);
        if s.stage == 0.0 {
            let accel = (-f - self.car.k() * s.car.rattle()) / self.car.ms();
            let y = self.filters.iter_mut().fold(accel, |x, sec| sec.step(x));
            if s.t >= 20.0 {
                self.batch.0 += y * y;
                self.batch.1 += 1;
                if self.batch.1 == self.per_batch {
                    self.batches.push(self.batch.0 / self.per_batch as f64);
                    self.batch = (0.0, 0);
                }
            }
        }
        (f, ())
    }
}

#[test]
fn weighted_acceleration_matches_monte_carlo() {
    let car = QuarterCar::default();
    let dt = 2.5e-4;
    for (road, speed, c1, c2) in
        [(Road::asphalt(), 20.0, 1500.0, 0.0), (Road::rough(), 15.0, 800.0, 3000.0)]
    {
        let profile = RoadProfile::constant(road, speed, 1220.0).unwrap();
        let opts = SimulationOptions {
            dt,
            sampling: ForceSampling::Continuous,
            record_every: 0,
            warm_up: 0.0,
            batch_duration: 60.0,
            seed: 11,
        };
        let mut probe = Probe {
            car,
            law: LinearDamper { c1, c2 },
            filters: wk_sections(dt),
            batch: (0.0, 0),
            batches: Vec::new(),
            per_batch: (60.0 / dt) as usize,
        };
        simulate(&car, &profile, &mut probe, &opts).unwrap();
        let b = &probe.batches;
        let mean = b.iter().sum::<f64>() / b.len() as f64;
        let var = b.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / (b.len() - 1) as f64;
        let se = 0.5 * (var / b.len() as f64).sqrt() / mean;
        let mc = mean.sqrt();
        let damping = Damping::new(c1, c2).unwrap();
        let exact = weighted_accel_variance(&car, &road, speed, damping, Weighting::Wk, Band::FULL)
            .unwrap()
            .sqrt();
        let rel = mc / exact - 1.0;
        println!(
            "({c1}, {c2}) at {speed} m/s: a_w Monte Carlo {mc:.5} vs closed form {exact:.5}: \
             {:+.2} % (standard error {:.2} %, {} batches of 60 s)",
            100.0 * rel,
            100.0 * se,
            b.len()
        );
        assert!(rel.abs() < 0.03, "{rel}");
        assert!(se < 0.01, "{se}");
    }
}
