//! The half car's per-axle design: a feasible, converged optimum no worse than any feasible point
//! of a grid of coefficients shared by both axles.

use semiactive_design::half_car_design::{HalfCarDesignSettings, optimize_half_car_axles};
use semiactive_optimizer::sqp::SqpStatus;
use semiactive_quartercar::half_car::{HalfCar, HalfCarOutput, half_car_variances};
use semiactive_quartercar::{Damping, Road};

#[test]
fn per_axle_optimum_is_feasible_and_beats_the_shared_grid() {
    let car = HalfCar::paper_axles();
    let s = HalfCarDesignSettings::default();
    for (road, speed) in [(Road::asphalt(), 20.0), (Road::rough(), 15.0)] {
        let d = optimize_half_car_axles(&car, &road, speed, s).unwrap();
        assert_eq!(d.status, SqpStatus::Converged, "{road:?}: {d:?}");
        assert!(d.constraints.iter().all(|g| *g >= -1e-6), "{road:?}: {d:?}");
        let feasible = |v: &semiactive_quartercar::half_car::HalfCarVariances| {
            let t = 9.0 / (s.rattle_space * s.rattle_space);
            t * v.get(HalfCarOutput::FrontRattle) <= 1.0
                && t * v.get(HalfCarOutput::RearRattle) <= 1.0
                && 9.0 * v.get(HalfCarOutput::FrontDynamicLoad) <= 1.0
                && 9.0 * v.get(HalfCarOutput::RearDynamicLoad) <= 1.0
        };
        let mut grid_best = f64::INFINITY;
        for c1 in [100.0, 300.0, 600.0, 1000.0, 1500.0, 2500.0, 4000.0, 7000.0] {
            for c2 in [0.0, 1000.0, 2000.0, 4000.0, 7000.0] {
                let dd = Damping::new(c1, c2).unwrap();
                let v = half_car_variances(&car, dd, dd, &road, speed).unwrap();
                if feasible(&v) {
                    grid_best = grid_best.min(v.get(HalfCarOutput::SeatAccel));
                }
            }
        }
        assert!(grid_best.is_finite(), "{road:?}: no feasible grid point");
        assert!(
            d.seat_accel_variance <= grid_best * (1.0 + 1e-9),
            "{road:?}: optimum {} vs shared grid {grid_best}",
            d.seat_accel_variance
        );
        println!(
            "{road:?} {speed}: front {:?} rear {:?} seat {:.4e} (shared grid {:.4e})",
            d.front, d.rear, d.seat_accel_variance, grid_best
        );
    }
}
