//! Full-band variances of extreme cars (wheel-to-body mass ratios of 180 to 36 000, tyres down
//! to 3.7 N/m) that the accuracy sweep (`examples/band_accuracy.rs`) found more than 1e-9 from
//! the double-double oracle with the `f64` closed form alone (up to 3.3e-7). The reference values
//! are the closed form evaluated with 60-digit arithmetic (mpmath) from the same binary inputs:
//! the Routh table of Åström's algorithm on the exact rational coefficients (the script is in
//! the header of `docs/benchmarks.md` section 1). Against them the oracle itself is off by up to
//! 3.3e-8 on two of these cars (its quadrature, not ours).

use semiactive_quartercar::{Band, Damping, Output, QuarterCar, RandomResponse, Road};

struct Case {
    /// `ms, mu, k, kt, c1, c2, a, sigma, speed`
    p: [f64; 9],
    /// The six variances in `Output::ALL` order, to 20 digits.
    exact: [f64; 6],
}

#[allow(clippy::excessive_precision)]
const CASES: [Case; 6] = [
    Case {
        p: [
            142.470880733754,
            63555.56378084106,
            5672297.178108451,
            4082.4845815800577,
            90853.3341397236,
            0.7815571553664354,
            1.9203917954991232,
            0.002091573667734644,
            0.46402351672505077,
        ],
        exact: [
            51.004694559084947162,
            2.0631927182482511052e-9,
            795.81410477881724993,
            3.2191495026383927496e-8,
            12416.858025703850689,
            0.52999374175830113978,
        ],
    },
    Case {
        p: [
            11.185115197274511,
            2044.4071914735428,
            6080.95094677803,
            6.297991883037153,
            1346.7111534183612,
            0.0,
            0.01690665260337663,
            0.013510270244379329,
            1.2702571174720059,
        ],
        exact: [
            1.5373328054730634541,
            1.5933297891125840246e-8,
            501.76780834907190747,
            5.2004456377017674499e-6,
            163769.41634644814113,
            0.015974416825406974877,
        ],
    },
    Case {
        p: [
            1.350755054502452,
            48362.83205823799,
            8959023.967601927,
            40875882.50974433,
            382696.0355755727,
            8.390139329335112,
            2.541260868957278,
            0.6461005814461195,
            2.06866883367125,
        ],
        exact: [
            25624860234281.844094,
            202.49759721217496289,
            30319233485.867939095,
            0.2395943574528088985,
            35870955.528284767417,
            266251158992.33396322,
        ],
    },
    Case {
        p: [
            8.926960561748437,
            3266.8608272375695,
            773658.9829895558,
            3.662861087244552,
            2084.21673641786,
            0.021664084198972106,
            0.012436229647294897,
            0.00016820071919450803,
            0.6287479225602013,
        ],
        exact: [
            0.0030696421861283674111,
            4.5939048413734734639e-16,
            2.7452573676892717878,
            4.1084432556960748638e-13,
            2455.1518917900174476,
            0.000031896991951413071612,
        ],
    },
    Case {
        p: [
            1.8653860132884077,
            62081.74697214122,
            691252.5796651662,
            3294930.1990968655,
            3.675420973286432,
            0.01841721044460284,
            0.014412684344837428,
            0.2837919951097065,
            0.38143614061240805,
        ],
        exact: [
            28537667477.752105857,
            11.029414988159101583,
            537711388.65593458339,
            0.20781800545239208512,
            10128743.868768686363,
            296453139.99320810564,
        ],
    },
    Case {
        p: [
            4.025780724727132,
            6737.0818822445735,
            148714.90004592837,
            5.101669480164005,
            4776.110868200656,
            0.002870459266680195,
            0.30296339371707376,
            2.4903265079571644e-05,
            0.799516051325928,
        ],
        exact: [
            0.00012145585991800977861,
            6.7403448413184079276e-17,
            0.16048609797182581615,
            8.9063764567201902801e-14,
            212.05882206481767669,
            1.2620612737277001687e-6,
        ],
    },
];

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
