//! The full-band closed form against Åström's algorithm and the Lyapunov solve on the six
//! extreme cars whose full-band values the accuracy sweep (`band_accuracy`) finds above 1e-9,
//! each against the double-double oracle of `tests/oracle` (`docs/benchmarks.md` section 1).
//!
//! Run: `cargo run --release -p semiactive-quartercar --example full_band_probe`
#[path = "../tests/oracle/mod.rs"]
mod oracle;

use semiactive_quartercar::integral::spectral_integral;
use semiactive_quartercar::state_space::lyapunov_variances;
use semiactive_quartercar::{
    Band, Damping, Output, QuarterCar, RandomResponse, Road, TransferFunction,
};

fn main() {
    let cases = [
        (
            142.470880733754,
            63555.56378084106,
            5672297.178108451,
            4082.4845815800577,
            90853.3341397236,
            0.7815571553664354,
            1.9203917954991232,
            0.002091573667734644,
            0.46402351672505077,
            0usize,
        ),
        (
            11.185115197274511,
            2044.4071914735428,
            6080.95094677803,
            6.297991883037153,
            1346.7111534183612,
            0.0,
            0.01690665260337663,
            0.013510270244379329,
            1.2702571174720059,
            3,
        ),
        (
            1.350755054502452,
            48362.83205823799,
            8959023.967601927,
            40875882.50974433,
            382696.0355755727,
            8.390139329335112,
            2.541260868957278,
            0.6461005814461195,
            2.06866883367125,
            5,
        ),
        (
            8.926960561748437,
            3266.8608272375695,
            773658.9829895558,
            3.662861087244552,
            2084.21673641786,
            0.021664084198972106,
            0.012436229647294897,
            0.00016820071919450803,
            0.6287479225602013,
            3,
        ),
        (
            1.8653860132884077,
            62081.74697214122,
            691252.5796651662,
            3294930.1990968655,
            3.675420973286432,
            0.01841721044460284,
            0.014412684344837428,
            0.2837919951097065,
            0.38143614061240805,
            5,
        ),
        (
            4.025780724727132,
            6737.0818822445735,
            148714.90004592837,
            5.101669480164005,
            4776.110868200656,
            0.002870459266680195,
            0.30296339371707376,
            2.4903265079571644e-5,
            0.799516051325928,
            2,
        ),
    ];
    for (ms, mu, k, kt, c1, c2, a, sigma, speed, l) in cases {
        let c = oracle::Case { ms, mu, k, kt, c1, c2, a, sigma, speed };
        let car = QuarterCar::new(ms, mu, k, kt, 1.0).unwrap();
        let road = Road::new(a, sigma).unwrap();
        let d = Damping::new(c1, c2).unwrap();
        let out = Output::ALL[l];
        let r = RandomResponse::new(&car, &road, speed, d).unwrap();
        let closed = r.variance(out, Band::FULL).unwrap();
        let tf = TransferFunction::new(&car, d, out);
        let pole = a * speed;
        let g = (2.0 * sigma * sigma * pole).sqrt();
        let p: Vec<f64> = tf.num.iter().map(|x| x * g).collect();
        let mut q = vec![0.0; 6];
        for (i, &x) in tf.den.iter().enumerate() {
            q[i] += x * pole;
            q[i + 1] += x;
        }
        let astrom = spectral_integral(&p, &q).unwrap();
        let lyap = lyapunov_variances(&car, &road, speed, d).unwrap()[out];
        let want = oracle::band_variance(&c, l, 0.0, f64::INFINITY);
        println!(
            "{out}: closed {:.2e}  astrom {:.2e}  lyapunov {:.2e}",
            (closed - want).abs() / want,
            (astrom - want).abs() / want,
            (lyap - want).abs() / want
        );
    }
}
