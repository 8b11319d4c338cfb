//! The full car's closed loop: the simulation with linear dampers agrees with the exact
//! variances; the product at four corners beats the passive dampers of equal road holding at
//! the seat; bad options, a diverging car and an interrupt are typed errors.

use semiactive_design::DampingSettings;
use semiactive_design::closed_loop::{Damper, Sensors};
use semiactive_design::controller_design::DesignError;
use semiactive_design::full_car_loop::{
    FullCarLaw, FullCarLoopError, FullCarLoopOptions, axle_quarter_cars, axle_schedules,
    full_car_closed_loop, simulate_full_car,
};
use semiactive_quartercar::comfort::Weighting;
use semiactive_quartercar::full_car::{
    FullCar, TrackCoherence, full_car_variances, full_car_weighted_seat_variance,
};
use semiactive_quartercar::simulation::SimulationError;
use semiactive_quartercar::{Damping, QuarterCar, Road};

fn car() -> FullCar {
    FullCar::paper_corners()
}

/// Linear dampers (skyhook at the front, passive at the rear), independent and identical wheel
/// paths: the simulated RMS seat acceleration (raw and `W_k`-weighted), roll and corner loads
/// within 5 % of the exact values (400 s; the runs' batch standard errors are about 2 %).
#[test]
fn linear_dampers_agree_with_the_exact_variances() {
    let car = car();
    let (f, r) = (Damping::new(1200.0, 1500.0).unwrap(), Damping::new(1800.0, 0.0).unwrap());
    let dampers = [f, f, r, r];
    let road = Road::concrete();
    for coherence in [TrackCoherence::Independent, TrackCoherence::Identical] {
        let exact = full_car_variances(&car, &dampers, &road, coherence, 20.0).unwrap();
        let o = FullCarLoopOptions { duration: 400.0, seed: 5, ..FullCarLoopOptions::default() };
        let run = simulate_full_car::<3, 4>(
            &car,
            &road,
            20.0,
            coherence,
            &FullCarLaw::Linear(dampers),
            &o,
            &|| false,
        )
        .unwrap();
        let close = |sim: f64, var: f64, what: &str| {
            let e = var.sqrt();
            assert!((sim / e - 1.0).abs() < 0.05, "{coherence:?} {what}: {sim} vs {e}");
        };
        close(run.seat_accel, exact.seat_accel, "seat");
        close(run.pitch_accel, exact.pitch_accel, "pitch");
        for i in 0..4 {
            close(run.load[i], exact.dynamic_load[i], "load");
            close(run.rattle[i], exact.rattle[i], "travel");
        }
        match coherence {
            TrackCoherence::Identical => assert!(run.roll_accel < 1e-9, "{}", run.roll_accel),
            _ => close(run.roll_accel, exact.roll_accel, "roll"),
        }
        // the simulated a_w (digital W_k) against the exact weighted seat variance
        let aw =
            full_car_weighted_seat_variance(&car, &dampers, &road, coherence, 20.0, Weighting::Wk)
                .unwrap()
                .sqrt();
        assert!((run.seat_weighted / aw - 1.0).abs() < 0.05, "a_w {} vs {aw}", run.seat_weighted);
    }
}

/// The product (each axle's schedule and controller, the default MR damper and sensors) gains
/// more than 10 % at the seat over the passive dampers of equal road holding on asphalt and
/// rough (measured at 200 s: +20.9 % and +14.7 %, docs/full-car-closed-loop.md).
#[test]
fn the_product_beats_the_passive_dampers_of_equal_road_holding() {
    let car = car();
    let damper = Damper::mr_default();
    let axles =
        axle_schedules(&car, QuarterCar::PAPER_RATTLE_SPACE, &DampingSettings::default(), &damper)
            .unwrap();
    // the paper car's corners are the paper's quarter car
    assert!((axles.cars[0].ms() - QuarterCar::PAPER_MS).abs() < 1e-9);
    let o = FullCarLoopOptions { duration: 100.0, ..FullCarLoopOptions::default() };
    for (road, speed) in [(Road::asphalt(), 20.0), (Road::rough(), 15.0)] {
        let r = full_car_closed_loop(
            &car,
            &road,
            speed,
            TrackCoherence::Independent,
            &axles.configs,
            &damper,
            &Sensors::default(),
            (200.0, 6000.0),
            &o,
            &|| false,
        )
        .unwrap();
        assert!(r.product.road_holding >= r.passive_match.road_holding || r.passive_match.beyond);
        assert!(r.comfort_gain > 0.10, "{road:?}: {}", r.comfort_gain);
        assert!(r.weighted_gain > 0.08, "{road:?}: {}", r.weighted_gain);
    }
}

#[test]
fn bad_input_is_a_typed_error() {
    let car = car();
    let d = [Damping::new(1500.0, 0.0).unwrap(); 4];
    let run = |o: FullCarLoopOptions, speed: f64| {
        simulate_full_car::<3, 4>(
            &car,
            &Road::asphalt(),
            speed,
            TrackCoherence::Independent,
            &FullCarLaw::Linear(d),
            &o,
            &|| false,
        )
    };
    let base = FullCarLoopOptions { duration: 30.0, ..FullCarLoopOptions::default() };
    for (o, field) in [
        (FullCarLoopOptions { duration: 1e6, ..base }, "duration"),
        (FullCarLoopOptions { duration: 10.0, ..base }, "duration"),
        (FullCarLoopOptions { dt: 0.01, ..base }, "dt"),
        (FullCarLoopOptions { dt: f64::NAN, ..base }, "dt"),
        (FullCarLoopOptions { sample_rate_hz: 700.0, ..base }, "sample_rate_hz"),
        (FullCarLoopOptions { warm_up: -1.0, ..base }, "warm_up"),
    ] {
        match run(o, 20.0) {
            Err(DesignError::Option { field: f }) => assert_eq!(f, field),
            other => panic!("{field}: {other:?}"),
        }
    }
    assert!(matches!(
        run(base, -3.0),
        Err(DesignError::Simulation(SimulationError::NonPositive { field: "speed", .. }))
    ));
    let stop = simulate_full_car::<3, 4>(
        &car,
        &Road::asphalt(),
        20.0,
        TrackCoherence::Independent,
        &FullCarLaw::Linear(d),
        &base,
        &|| true,
    );
    assert!(matches!(stop, Err(DesignError::Simulation(SimulationError::Interrupted))));
    assert!(axle_quarter_cars(&car, -1.0).is_err());
    let axles = axle_schedules(&car, 0.09, &DampingSettings::default(), &Damper::mr_default());
    let bad_range = full_car_closed_loop(
        &car,
        &Road::asphalt(),
        20.0,
        TrackCoherence::Independent,
        &axles.unwrap().configs,
        &Damper::mr_default(),
        &Sensors::default(),
        (500.0, 100.0),
        &base,
        &|| false,
    );
    assert!(matches!(bad_range, Err(FullCarLoopError::Model(_))), "{bad_range:?}");
}
