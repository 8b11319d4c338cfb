//! Accuracy of the band-limited variances over wide random accepted inputs, against an
//! independent double-double quadrature oracle (`tests/oracle`). Prints the worst relative error
//! of the value and of the gradient path's value, the share above 1e-9, and how many inputs end
//! with a typed `NumericalRange` error.
//!
//! Run: `cargo run --release -p semiactive-quartercar --example band_accuracy `N` [seed]`

#[path = "../tests/oracle/mod.rs"]
mod oracle;

use rand_xoshiro::Xoshiro256PlusPlus;
use rand_xoshiro::rand_core::{Rng, SeedableRng};
use semiactive_quartercar::{Band, Damping, ModelError, Output, QuarterCar, RandomResponse, Road};

fn main() {
    let mut args = std::env::args().skip(1);
    let n: usize = args.next().and_then(|s| s.parse().ok()).unwrap_or(2000);
    let seed: u64 = args.next().and_then(|s| s.parse().ok()).unwrap_or(1);
    let mut rng = Xoshiro256PlusPlus::seed_from_u64(seed);
    let mut u = move || (rng.next_u64() >> 11) as f64 / (1u64 << 53) as f64;
    let (mut accepted, mut above, mut range_errors, mut disagree) =
        (0usize, 0usize, 0usize, 0usize);
    let mut worst = (0.0f64, String::new());
    while accepted < n {
        let (c, f1, f2, l) = oracle::random_case(&mut u);
        let Ok(car) = QuarterCar::new(c.ms, c.mu, c.k, c.kt, 1.0) else { continue };
        let Ok(road) = Road::new(c.a, c.sigma) else { continue };
        let Ok(damping) = Damping::new(c.c1, c.c2) else { continue };
        let Ok(band) = Band::new(f1, f2) else { continue };
        let Ok(r) = RandomResponse::new(&car, &road, c.speed, damping) else { continue };
        accepted += 1;
        let output = Output::ALL[l];
        let (value, dual) = match evaluate(&r, output, band) {
            Ok(v) => v,
            Err(ModelError::NumericalRange { .. } | ModelError::InaccurateBand { .. }) => {
                range_errors += 1;
                if std::env::var_os("SHOW_ERRORS").is_some() {
                    eprintln!(
                        "{c:?} {output} [{f1}, {f2}): {:?}",
                        evaluate(&r, output, band).err()
                    );
                }
                continue;
            }
            Err(e) => panic!("unexpected error {e} at {c:?}"),
        };
        let want = oracle::band_variance(&c, l, f1, f2);
        if value != dual {
            disagree += 1;
        }
        let rel = ((value - want) / want).abs().max(((dual - want) / want).abs());
        let rel = if rel.is_nan() { f64::INFINITY } else { rel };
        if rel > 1e-9 {
            above += 1;
            if std::env::var_os("SHOW_ABOVE").is_some() {
                eprintln!("{rel:.2e}: {c:?} {output} [{f1}, {f2}) Hz: {value:e} vs {want:e}");
            }
        }
        if rel > worst.0 {
            worst = (rel, format!("{c:?} {output} [{f1}, {f2}) Hz: {value:e} vs {want:e}"));
        }
    }
    println!("accepted inputs: {n} (seed {seed})");
    println!("worst relative error: {:.3e}", worst.0);
    println!("  at {}", worst.1);
    println!(
        "above 1e-9: {above} ({:.2} %); NumericalRange or InaccurateBand errors: {range_errors}; value != gradient-path value: {disagree}",
        100.0 * above as f64 / n as f64
    );
}

/// The value and the gradient path's value of one band variance.
fn evaluate(r: &RandomResponse, o: Output, band: Band) -> Result<(f64, f64), ModelError> {
    Ok((r.variance(o, band)?, r.variance_gradient(o, band)?.value))
}
