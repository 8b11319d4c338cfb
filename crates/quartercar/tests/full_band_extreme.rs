//! Full-band variances of extreme cars (wheel-to-body mass ratios of 180 to 36 000, tyres down
//! to 3.7 N/m) that the accuracy sweep (`examples/band_accuracy.rs`) found more than 1e-9 from
//! the double-double oracle with the `f64` closed form alone (up to 3.3e-7). The reference values
//! are 60-digit evaluations (`tests/extreme_cars`). Against them the oracle itself is off by up
//! to 3.3e-8 on two of these cars (its quadrature, not ours).

use semiactive_quartercar::{Band, Damping, Output, QuarterCar, RandomResponse, Road};

mod extreme_cars;

use extreme_cars::CASES;

#[test]
fn extreme_cars_get_their_full_band_variances_to_1e_11() {
    let mut worst = 0.0_f64;
    for c in &CASES {
        let [ms, mu, k, kt, c1, c2, a, sigma, speed] = c.p;
        let car = QuarterCar::new(ms, mu, k, kt, 1.0).unwrap();
        let road = Road::new(a, sigma).unwrap();
        let r = RandomResponse::new(&car, &road, speed, Damping::new(c1, c2).unwrap()).unwrap();
        let all = r.variances(Band::FULL).unwrap();
        for (l, o) in Output::ALL.into_iter().enumerate() {
            let want = c.exact[l];
            let one = r.variance(o, Band::FULL).unwrap();
            let grad = r.variance_gradient(o, Band::FULL).unwrap();
            assert_eq!(one, grad.value, "{o}: value and gradient paths");
            assert_eq!(one, all[o], "{o}: one output and all six");
            let rel = ((one - want) / want).abs();
            worst = worst.max(rel);
            assert!(rel < 1e-11, "{o} of {:?}: {one:e} vs {want:e} ({rel:.1e})", c.p);
        }
    }
    println!("worst relative error {worst:.1e}");
}
