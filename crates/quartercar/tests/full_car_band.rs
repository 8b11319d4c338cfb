//! The full car's band-limited variances and gradients: the paper's bands add up to the exact
//! full band (values and gradients); on identical paths a symmetric car gives its half car's
//! band variances; an independent fixed-grid quadrature agrees to 1e-10; the gradients match
//! central differences of the band values; a bad speed is an error.

use semiactive_quartercar::full_car::{
    FULL_CAR_OUTPUTS, FullCar, FullCarVariances, TrackCoherence, full_car_band_variance_gradients,
    full_car_band_variances, full_car_variances, system,
};
use semiactive_quartercar::half_car::{HalfCar, HalfCarOutput, half_car_band_variances};
use semiactive_quartercar::{Band, Damping, Road};

fn car() -> (HalfCar, FullCar) {
    let half = HalfCar::paper_axles();
    (half, FullCar::from_half_car(&half, 450.0, 1.5, 1.48, 0.35).unwrap())
}

fn dampers(c: &[f64; 8]) -> [Damping; 4] {
    [0, 1, 2, 3].map(|k| Damping::new(c[2 * k], c[2 * k + 1]).unwrap())
}

const C: [f64; 8] = [800.0, 2500.0, 700.0, 2300.0, 1100.0, 1200.0, 1000.0, 1300.0];

fn rel(a: f64, b: f64) -> f64 {
    (a - b).abs() / b.abs()
}

#[test]
fn paper_bands_add_up_to_the_full_band() {
    let (_, full) = car();
    for (road, speed, coh) in [
        (Road::concrete(), 20.0, TrackCoherence::Independent),
        (Road::rough(), 15.0, TrackCoherence::Identical),
    ] {
        let exact = full_car_variances(&full, &dampers(&C), &road, coh, speed).unwrap().to_vec();
        let mut sum = [0.0; FULL_CAR_OUTPUTS];
        for band in Band::PAPER {
            let v = full_car_band_variances(&full, &dampers(&C), &road, coh, speed, band).unwrap();
            for (s, x) in sum.iter_mut().zip(v.to_vec()) {
                *s += x;
            }
        }
        for (i, (s, e)) in sum.iter().zip(&exact).enumerate() {
            // the roll of identical paths is 0 both ways
            if *e == 0.0 {
                assert!(s.abs() < 1e-15, "output {i}: {s}");
            } else {
                assert!(rel(*s, *e) < 1e-8, "output {i}: {s} vs {e}");
            }
        }
    }
}

#[test]
fn identical_paths_give_the_half_cars_band_variances() {
    let (half, full) = car();
    let (df, dr) = (Damping::new(800.0, 2500.0).unwrap(), Damping::new(1100.0, 1200.0).unwrap());
    let road = Road::asphalt();
    for band in Band::PAPER {
        let v = full_car_band_variances(
            &full,
            &[df, df, dr, dr],
            &road,
            TrackCoherence::Identical,
            20.0,
            band,
        )
        .unwrap();
        let h = half_car_band_variances(&half, df, dr, &road, 20.0, band).unwrap();
        let pairs = [
            (v.heave_accel, h.get(HalfCarOutput::HeaveAccel)),
            (v.pitch_accel, h.get(HalfCarOutput::PitchAccel)),
            (v.rattle[0], h.get(HalfCarOutput::FrontRattle)),
            (v.rattle[3], h.get(HalfCarOutput::RearRattle)),
            (v.dynamic_load[1], h.get(HalfCarOutput::FrontDynamicLoad)),
            (v.dynamic_load[2], h.get(HalfCarOutput::RearDynamicLoad)),
        ];
        for (i, (a, b)) in pairs.iter().enumerate() {
            assert!(rel(*a, *b) < 1e-8, "{band:?} #{i}: {a} vs {b}");
        }
        assert_eq!(v.roll_accel, 0.0);
    }
}

/// An independent check: a composite Gauss-Legendre rule (20 points on each of 4000 equal
/// panels of 4-8 Hz) on the frequency response built here from the public system matrices.
#[test]
fn agrees_with_a_fixed_grid_quadrature() {
    use nalgebra::{Complex, DMatrix, DVector};
    let (_, full) = car();
    let (road, speed, coh) = (Road::concrete(), 20.0, TrackCoherence::Independent);
    let band = Band::new(4.0, 8.0).unwrap();
    let v = full_car_band_variances(&full, &dampers(&C), &road, coh, speed, band).unwrap().to_vec();
    let s = system(&full, &dampers(&C), coh, &road, speed);
    let n = 18;
    let integrand = |w: f64| -> Vec<f64> {
        let mut m = DMatrix::<Complex<f64>>::from_fn(n, n, |i, j| Complex::new(-s.a[(i, j)], 0.0));
        for i in 0..n {
            m[(i, i)] += Complex::new(0.0, w);
        }
        let lu = m.lu();
        let delay = Complex::new(0.0, -w * s.delay).exp();
        let mut out = vec![0.0; FULL_CAR_OUTPUTS];
        for (bf, br) in &s.sources {
            let b = DVector::from_fn(n, |i, _| Complex::new(bf[i], 0.0) + delay * br[i]);
            let g = lu.solve(&b).unwrap();
            for (l, r) in s.rows.iter().enumerate() {
                let y: Complex<f64> = (0..n).map(|i| g[i] * r[i]).sum();
                out[l] += y.norm_sqr() / core::f64::consts::PI;
            }
        }
        out
    };
    // 20-point Gauss-Legendre nodes and weights by Newton on the Legendre polynomial
    let (nodes, weights): (Vec<f64>, Vec<f64>) = (1..=20)
        .map(|k| {
            let mut x = (core::f64::consts::PI * (k as f64 - 0.25) / 20.5).cos();
            let mut dp = 0.0;
            for _ in 0..100 {
                let (mut p0, mut p1) = (1.0, x);
                for m in 2..=20 {
                    let p2 = ((2 * m - 1) as f64 * x * p1 - (m - 1) as f64 * p0) / m as f64;
                    p0 = p1;
                    p1 = p2;
                }
                dp = 20.0 * (x * p1 - p0) / (x * x - 1.0);
                x -= p1 / dp;
            }
            (x, 2.0 / ((1.0 - x * x) * dp * dp))
        })
        .unzip();
    let (w1, w2) = (band.w1(), band.w2());
    let panels = 4000;
    let h = (w2 - w1) / panels as f64;
    let mut sum = vec![0.0; FULL_CAR_OUTPUTS];
    for p in 0..panels {
        let c = w1 + (p as f64 + 0.5) * h;
        for (x, wt) in nodes.iter().zip(&weights) {
            for (s, y) in sum.iter_mut().zip(integrand(c + 0.5 * h * x)) {
                *s += 0.5 * h * wt * y;
            }
        }
    }
    for (i, (a, b)) in v.iter().zip(&sum).enumerate() {
        assert!(rel(*a, *b) < 1e-10, "output {i}: {a} vs {b}");
    }
}

#[test]
fn band_gradients_match_central_differences() {
    let (_, full) = car();
    let (road, speed, coh) = (Road::concrete(), 20.0, TrackCoherence::Independent);
    for band in [Band::new(4.0, 8.0).unwrap(), Band::new(12.0, f64::INFINITY).unwrap()] {
        let (values, grads) =
            full_car_band_variance_gradients(&full, &dampers(&C), &road, coh, speed, band).unwrap();
        let plain = full_car_band_variances(&full, &dampers(&C), &road, coh, speed, band).unwrap();
        for (a, b) in values.to_vec().iter().zip(plain.to_vec()) {
            assert!(rel(*a, b) < 1e-12);
        }
        let flat = |v: &FullCarVariances| v.to_vec();
        for j in 0..8 {
            let h = 1e-4 * C[j];
            let (mut up, mut down) = (C, C);
            up[j] += h;
            down[j] -= h;
            let at = |c: &[f64; 8]| {
                flat(&full_car_band_variances(&full, &dampers(c), &road, coh, speed, band).unwrap())
            };
            let (vu, vd, g, v) = (at(&up), at(&down), flat(&grads[j]), flat(&values));
            for i in 0..FULL_CAR_OUTPUTS {
                let fd = (vu[i] - vd[i]) / (2.0 * h);
                let scale = v[i] / C[j];
                // the differences' own error: the values are accurate to 1e-9
                let noise = 1e-9 * v[i] / h;
                assert!(
                    (g[i] - fd).abs() < 1e-6 * scale.max(fd.abs()) + noise,
                    "{band:?} d output {i} / d c{j}: {} vs {fd} (v {}, scale {scale:e})",
                    g[i],
                    v[i]
                );
            }
        }
    }
}

#[test]
fn bad_input_is_an_error() {
    let (_, full) = car();
    let band = Band::new(4.0, 8.0).unwrap();
    let d = dampers(&C);
    assert!(
        full_car_band_variances(
            &full,
            &d,
            &Road::asphalt(),
            TrackCoherence::Independent,
            -1.0,
            band
        )
        .is_err()
    );
}

/// The paper's four bands' gradients add up to the exact full-band gradients (the Lyapunov
/// derivative, §14.3), to 1e-8 of each gradient's scale.
#[test]
fn band_gradients_add_up_to_the_full_band_gradients() {
    use semiactive_quartercar::full_car::full_car_variance_gradients;
    let (_, full) = car();
    let (road, speed, coh) = (Road::rough(), 15.0, TrackCoherence::Independent);
    let (vf, gf) = full_car_variance_gradients(&full, &dampers(&C), &road, coh, speed).unwrap();
    let mut sum = vec![vec![0.0; FULL_CAR_OUTPUTS]; 8];
    for band in Band::PAPER {
        let (_, g) =
            full_car_band_variance_gradients(&full, &dampers(&C), &road, coh, speed, band).unwrap();
        for j in 0..8 {
            for (s, x) in sum[j].iter_mut().zip(g[j].to_vec()) {
                *s += x;
            }
        }
    }
    let v = vf.to_vec();
    for j in 0..8 {
        for (i, (s, e)) in sum[j].iter().zip(gf[j].to_vec()).enumerate() {
            let scale = e.abs().max(v[i] / C[j]);
            assert!((s - e).abs() < 1e-8 * scale, "d output {i} / d c{j}: {s} vs {e}");
        }
    }
}

/// The selected outputs alone (the design's objective) agree with all twenty, values and
/// gradients, to the acceptance; a bad index is an error.
#[test]
fn selected_outputs_agree_with_all() {
    use semiactive_quartercar::full_car::full_car_band_selected;
    let (_, full) = car();
    let (road, speed, coh) = (Road::asphalt(), 20.0, TrackCoherence::Independent);
    for band in [Band::new(4.0, 8.0).unwrap(), Band::new(12.0, f64::INFINITY).unwrap()] {
        let (v, g) =
            full_car_band_variance_gradients(&full, &dampers(&C), &road, coh, speed, band).unwrap();
        let picked = [3, 8, 10];
        let (sv, sg) =
            full_car_band_selected(&full, &dampers(&C), &road, coh, speed, band, &picked, true)
                .unwrap();
        for (k, &o) in picked.iter().enumerate() {
            assert!(rel(sv[k], v.to_vec()[o]) < 2e-9, "{band:?} output {o}");
            for j in 0..8 {
                let want = g[j].to_vec()[o];
                assert!((sg[k][j] - want).abs() < 1e-6 * (want.abs() + sv[k] / C[j]), "{o} {j}");
            }
        }
    }
    assert!(
        full_car_band_selected(
            &full,
            &dampers(&C),
            &road,
            coh,
            speed,
            Band::PAPER[1],
            &[20],
            false
        )
        .is_err()
    );
}

/// The weighted seat acceleration: a symmetric car on identical paths is its half car (1e-9,
/// `W_k` and `W_d`); on independent paths its exact gradients match central differences.
#[test]
fn weighted_seat_is_the_half_cars_on_identical_paths_and_gradients_are_exact() {
    use semiactive_quartercar::comfort::Weighting;
    use semiactive_quartercar::full_car::{
        full_car_weighted_seat_gradient, full_car_weighted_seat_variance,
    };
    use semiactive_quartercar::half_car::half_car_weighted_seat_variance;
    let (half, full) = car();
    let (df, dr) = (Damping::new(800.0, 2500.0).unwrap(), Damping::new(1100.0, 1200.0).unwrap());
    let road = Road::concrete();
    for w in [Weighting::Wk, Weighting::Wd] {
        let f = full_car_weighted_seat_variance(
            &full,
            &[df, df, dr, dr],
            &road,
            TrackCoherence::Identical,
            20.0,
            w,
        )
        .unwrap();
        let h = half_car_weighted_seat_variance(&half, df, dr, &road, 20.0, w).unwrap();
        assert!(rel(f, h) < 1e-9, "{w:?}: {f} vs {h}");
    }
    let coh = TrackCoherence::Independent;
    let (v, g) =
        full_car_weighted_seat_gradient(&full, &dampers(&C), &road, coh, 20.0, Weighting::Wk)
            .unwrap();
    let plain =
        full_car_weighted_seat_variance(&full, &dampers(&C), &road, coh, 20.0, Weighting::Wk)
            .unwrap();
    assert!(rel(v, plain) < 1e-12);
    for j in 0..8 {
        let h = 1e-4 * C[j];
        let (mut up, mut down) = (C, C);
        up[j] += h;
        down[j] -= h;
        let at = |c: &[f64; 8]| {
            full_car_weighted_seat_variance(&full, &dampers(c), &road, coh, 20.0, Weighting::Wk)
                .unwrap()
        };
        let fd = (at(&up) - at(&down)) / (2.0 * h);
        assert!((g[j] - fd).abs() < 1e-6 * (v / C[j]).max(fd.abs()), "c{j}: {} vs {fd}", g[j]);
    }
}

/// The frequency responses per wheel, combined for independent left and right paths with the
/// rear delayed and integrated over 4-8 Hz against the road's spectrum (composite
/// Gauss-Legendre), give the band variances (1e-8): an independent route to the same numbers.
#[test]
fn frequency_responses_integrate_to_the_band_variances() {
    use semiactive_quartercar::full_car::full_car_frequency_response;
    let (_, full) = car();
    let (road, speed) = (Road::asphalt(), 20.0);
    let band = Band::new(4.0, 8.0).unwrap();
    let want = full_car_band_variances(
        &full,
        &dampers(&C),
        &road,
        TrackCoherence::Independent,
        speed,
        band,
    )
    .unwrap()
    .to_vec();
    let f = full.fields();
    let tau = (f.a + f.b) / speed;
    let alpha = road.a() * speed;
    // 4000 panels of the 5-point Gauss-Legendre rule over 4-8 Hz
    let (x5, w5) = (
        [
            -0.906_179_845_938_664,
            -0.538_469_310_105_683,
            0.0,
            0.538_469_310_105_683,
            0.906_179_845_938_664,
        ],
        [
            0.236_926_885_056_189,
            0.478_628_670_499_366,
            0.568_888_888_888_889,
            0.478_628_670_499_366,
            0.236_926_885_056_189,
        ],
    );
    let panels = 4000;
    let h = 4.0 / panels as f64;
    let mut freqs = Vec::with_capacity(5 * panels);
    let mut weights = Vec::with_capacity(5 * panels);
    for p in 0..panels {
        let c = 4.0 + (p as f64 + 0.5) * h;
        for (x, w) in x5.iter().zip(w5) {
            freqs.push(c + 0.5 * h * x);
            weights.push(0.5 * h * w);
        }
    }
    let resp = full_car_frequency_response(&full, &dampers(&C), &freqs).unwrap();
    let mut got = [0.0; FULL_CAR_OUTPUTS];
    for ((f_hz, wt), r) in freqs.iter().zip(&weights).zip(&resp) {
        let w = 2.0 * core::f64::consts::PI * f_hz;
        let delay = nalgebra::Complex::new(0.0, -w * tau).exp();
        // one-sided density per Hz: 2 pi x 2 sigma^2 alpha / (pi (alpha^2 + w^2))
        let density = 4.0 * road.sigma() * road.sigma() * alpha / (alpha * alpha + w * w);
        for (l, g) in got.iter_mut().enumerate() {
            let left = r[l][0] + r[l][2] * delay;
            let right = r[l][1] + r[l][3] * delay;
            *g += wt * density * (left.norm_sqr() + right.norm_sqr());
        }
    }
    for (l, (g, e)) in got.iter().zip(&want).enumerate() {
        assert!(rel(*g, *e) < 1e-8, "output {l}: {g} vs {e}");
    }
    assert!(full_car_frequency_response(&full, &dampers(&C), &[-1.0]).is_err());
}
