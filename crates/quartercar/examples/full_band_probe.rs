//! The full-band closed form against Åström's algorithm and the Lyapunov solve on the six
//! extreme cars of `tests/extreme_cars` (their 60-digit variances as the reference;
//! `docs/benchmarks.md` section 1).
//!
//! Run: `cargo run --release -p semiactive-quartercar --example full_band_probe`

#[path = "../tests/extreme_cars/mod.rs"]
mod extreme_cars;

use semiactive_quartercar::integral::spectral_integral;
use semiactive_quartercar::state_space::lyapunov_variances;
use semiactive_quartercar::{
    Band, Damping, Output, QuarterCar, RandomResponse, Road, TransferFunction,
};

fn main() {
    let mut worst = [0.0_f64; 3];
    for c in &extreme_cars::CASES {
        let [ms, mu, k, kt, c1, c2, a, sigma, speed] = c.p;
        let car = QuarterCar::new(ms, mu, k, kt, 1.0).unwrap();
        let road = Road::new(a, sigma).unwrap();
        let d = Damping::new(c1, c2).unwrap();
        let r = RandomResponse::new(&car, &road, speed, d).unwrap();
        let lyap = lyapunov_variances(&car, &road, speed, d).unwrap();
        for (l, out) in Output::ALL.into_iter().enumerate() {
            let want = c.exact[l];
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
            let errs = [closed, astrom, lyap[out]].map(|v| ((v - want) / want).abs());
            for (w, e) in worst.iter_mut().zip(errs) {
                *w = w.max(e);
            }
            println!(
                "{out}: closed form {:.1e}, Åström {:.1e}, Lyapunov {:.1e}",
                errs[0], errs[1], errs[2]
            );
        }
    }
    println!(
        "worst: closed form {:.1e}, Åström {:.1e}, Lyapunov {:.1e}",
        worst[0], worst[1], worst[2]
    );
}
