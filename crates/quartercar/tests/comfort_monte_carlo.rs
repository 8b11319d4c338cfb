//! The closed-form ISO 2631-1 weighted acceleration against Monte Carlo: the simulated quarter
//! car (RK4, exact road generator) with the linear damper, its body acceleration filtered by a
//! digital `W_k` (`DigitalWeighting`: each second-order section of Annex A by the bilinear
//! transform with the corner prewarped), the RMS over 1200 s against `sqrt(a_w^2)` from `weighted_accel_variance`.
//! Measured: -0.72 % (asphalt, 1500 Ns/m) and -0.37 % (rough, (800, 3000)), standard errors
//! about 0.45 %.

use semiactive_quartercar::comfort::{DigitalWeighting, Weighting, weighted_accel_variance};
use semiactive_quartercar::simulation::{
    ForceLaw, ForceSampling, LinearDamper, RoadProfile, SimState, SimulationOptions, simulate,
};
use semiactive_quartercar::{Band, Damping, QuarterCar, Road};

/// The linear damper that also filters the body acceleration at the start of every step (where
/// it is exact: `zs'' = (-F - k (zs - zu)) / ms`) and sums the weighted square after a warm-up,
/// in batches of 60 s.
struct Probe {
    car: QuarterCar,
    law: LinearDamper,
    filter: DigitalWeighting,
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
            let y = self.filter.step(accel);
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
            filter: DigitalWeighting::new(Weighting::Wk, dt).unwrap(),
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
