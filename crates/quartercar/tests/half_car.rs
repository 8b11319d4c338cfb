//! The half car's exact stationary covariance with the delayed rear input, checked three
//! independent ways: the decoupled half car (dynamic index 1) is two quarter cars (the closed
//! forms, 1e-9); the frequency-domain integral with the delay `e^{-j w tau}` by quadrature
//! (1e-7); and a long Monte Carlo run of the car on a generated road whose rear track is the
//! front one delayed (3 %).

use nalgebra::{Complex, SMatrix, SVector};
use semiactive_quartercar::half_car::{
    HALF_CAR_STATES, HalfCar, HalfCarFields, HalfCarOutput, HalfCarPlant, half_car_variances,
};
use semiactive_quartercar::{Band, Damping, ModelError, Output, QuarterCar, Road, variances};

type C10 = SMatrix<Complex<f64>, HALF_CAR_STATES, HALF_CAR_STATES>;
type CV10 = SVector<Complex<f64>, HALF_CAR_STATES>;

fn rel(a: f64, b: f64) -> f64 {
    (a - b).abs() / b.abs()
}

#[test]
fn with_dynamic_index_1_each_axle_is_its_quarter_car() {
    let front = QuarterCar::paper();
    let rear = QuarterCar::new(380.0, 46.0, 38_000.0, 200_000.0, 0.09).unwrap();
    let car = HalfCar::from_axles(&front, &rear, 2.6, 1.0, 0.4).unwrap();
    assert!((car.dynamic_index() - 1.0).abs() < 1e-12);
    let (df, dr) = (Damping::new(900.0, 2500.0).unwrap(), Damping::new(1400.0, 0.0).unwrap());
    for (road, speed) in [(Road::asphalt(), 20.0), (Road::rough(), 15.0), (Road::concrete(), 7.0)] {
        let v = half_car_variances(&car, df, dr, &road, speed).unwrap();
        let qf = variances(&front, &road, speed, df, Band::FULL).unwrap();
        let qr = variances(&rear, &road, speed, dr, Band::FULL).unwrap();
        let pairs = [
            (HalfCarOutput::FrontBodyAccel, qf[Output::SprungAccel]),
            (HalfCarOutput::FrontRattle, qf[Output::RattleSpace]),
            (HalfCarOutput::FrontTyreDeflection, qf[Output::TyreDeflection]),
            (HalfCarOutput::FrontDynamicLoad, qf[Output::DynamicLoad]),
            (HalfCarOutput::RearBodyAccel, qr[Output::SprungAccel]),
            (HalfCarOutput::RearRattle, qr[Output::RattleSpace]),
            (HalfCarOutput::RearTyreDeflection, qr[Output::TyreDeflection]),
            (HalfCarOutput::RearDynamicLoad, qr[Output::DynamicLoad]),
        ];
        for (o, q) in pairs {
            let e = rel(v.get(o), q);
            assert!(e < 1e-9, "{road:?} {speed}: {} {} vs {q} ({e:.2e})", o.name(), v.get(o));
        }
    }
}

/// `(1 / pi) int_0^inf |C (j w - A)^-1 (B_f + B_r e^{-j w tau})|^2 dw` by 16-point
/// Gauss-Legendre on panels from 1e-4 to 1e5 rad/s (geometric, at most a quarter of the delay's
/// period wide), the first panel from 0, and the tail beyond as `c / w^2` fitted at 1e5 rad/s
/// (the slowest decay of these outputs: the tyre deflection follows the road filter's).
fn quadrature(plant: &HalfCarPlant, output: HalfCarOutput) -> f64 {
    // 16-point Gauss-Legendre on [-1, 1]
    const X: [f64; 8] = [
        0.095_012_509_837_637_44,
        0.281_603_550_779_258_9,
        0.458_016_777_657_227_4,
        0.617_876_244_402_643_7,
        0.755_404_408_355_003,
        0.865_631_202_387_831_8,
        0.944_575_023_073_232_6,
        0.989_400_934_991_649_9,
    ];
    const W: [f64; 8] = [
        0.189_450_610_455_068_5,
        0.182_603_415_044_923_6,
        0.169_156_519_395_002_5,
        0.149_595_988_816_576_7,
        0.124_628_971_255_533_9,
        0.095_158_511_682_492_78,
        0.062_253_523_938_647_89,
        0.027_152_459_411_754_1,
    ];
    let c = plant.outputs[output.index()];
    let a: C10 = plant.a.map(|x| Complex::new(x, 0.0));
    let h2 = |w: f64| {
        let mut m = -a;
        for i in 0..HALF_CAR_STATES {
            m[(i, i)] += Complex::new(0.0, w);
        }
        let phase = Complex::new(0.0, -w * plant.delay_s).exp();
        let b: CV10 = plant.b_front.map(|x| Complex::new(x, 0.0))
            + plant.b_rear.map(|x| Complex::new(x, 0.0)) * phase;
        let x = m.lu().solve(&b).unwrap();
        let y: Complex<f64> = (0..HALF_CAR_STATES).map(|i| x[i] * c[(0, i)]).sum();
        y.norm_sqr()
    };
    let panel = |lo: f64, hi: f64| {
        let (m, r) = (0.5 * (lo + hi), 0.5 * (hi - lo));
        (0..8).map(|i| W[i] * r * (h2(m - r * X[i]) + h2(m + r * X[i]))).sum::<f64>()
    };
    let mut total = panel(0.0, 1e-4);
    let mut lo = 1e-4;
    let top = 1e5;
    while lo < top {
        // panels no wider than a quarter period of the delay's oscillation (2 pi / tau)
        let hi = (lo * 1.05_f64).min(lo + 0.5 * core::f64::consts::PI / plant.delay_s).min(top);
        total += panel(lo, hi);
        lo = hi;
    }
    total += top * h2(top);
    total / core::f64::consts::PI
}

#[test]
fn the_delay_is_exact_against_frequency_domain_quadrature() {
    let car = HalfCar::paper_axles();
    let (df, dr) = (Damping::new(700.0, 3000.0).unwrap(), Damping::new(1200.0, 1000.0).unwrap());
    for (road, speed) in [(Road::asphalt(), 20.0), (Road::rough(), 8.0)] {
        let plant = HalfCarPlant::new(&car, df, dr, &road, speed);
        let v = half_car_variances(&car, df, dr, &road, speed).unwrap();
        for o in HalfCarOutput::ALL {
            let q = quadrature(&plant, o);
            let e = rel(v.get(o), q);
            assert!(
                e < 1e-7,
                "{road:?} {speed}: {} exact {} quadrature {q} ({e:.2e})",
                o.name(),
                v.get(o)
            );
        }
    }
    // and at a low speed: a long delay (0.54 s), many oscillations of e^{-j w tau}
    let slow = half_car_variances(&car, df, dr, &Road::asphalt(), 5.0).unwrap();
    let q = quadrature(
        &HalfCarPlant::new(&car, df, dr, &Road::asphalt(), 5.0),
        HalfCarOutput::PitchAccel,
    );
    assert!(rel(slow.get(HalfCarOutput::PitchAccel), q) < 1e-7);
}

/// A long run of the car on a generated road (front track an exact first-order process at
/// `dt`, rear track the same samples `tau / dt` steps later), RK4 with the road linear between
/// samples; the sample variance of each output against the exact one.
#[test]
fn monte_carlo_agrees_within_3_percent() {
    let car = HalfCar::paper_axles();
    let (df, dr) = (Damping::new(800.0, 2500.0).unwrap(), Damping::new(800.0, 2500.0).unwrap());
    let (road, speed) = (Road::concrete(), 20.0);
    let plant = HalfCarPlant::new(&car, df, dr, &road, speed);
    let exact = half_car_variances(&car, df, dr, &road, speed).unwrap();
    let dt = 1e-3;
    let lag = (plant.delay_s / dt).round() as usize;
    assert!((lag as f64 * dt - plant.delay_s).abs() < 1e-12, "dt must divide the delay");
    let a8: SMatrix<f64, 8, 8> = plant.a.fixed_view::<8, 8>(0, 0).into_owned();
    let b8: SMatrix<f64, 8, 2> = plant.a.fixed_view::<8, 2>(0, 8).into_owned();
    let alpha = road.a() * speed;
    let phi = (-alpha * dt).exp();
    let kick = road.sigma() * (1.0 - phi * phi).sqrt();
    // a small deterministic generator (xorshift + Box-Muller): reproducible
    let mut s = 0x2545_F491_4F6C_DD1D_u64;
    let mut uniform = move || {
        s ^= s << 13;
        s ^= s >> 7;
        s ^= s << 17;
        ((s >> 11) as f64 + 0.5) / (1u64 << 53) as f64
    };
    let mut gauss = move || {
        let (u, v) = (uniform(), uniform());
        (-2.0 * u.ln()).sqrt() * (2.0 * core::f64::consts::PI * v).cos()
    };
    let steps = 2_000_000;
    let warm = 20_000;
    let mut zr = vec![0.0; steps + lag + 2];
    zr[0] = road.sigma() * gauss();
    for k in 1..zr.len() {
        zr[k] = phi * zr[k - 1] + kick * gauss();
    }
    // the front wheel at step k sees zr[k + lag], the rear wheel zr[k]
    let input = |k: usize, frac: f64| {
        let f = zr[k + lag] + frac * (zr[k + lag + 1] - zr[k + lag]);
        let r = zr[k] + frac * (zr[k + 1] - zr[k]);
        SVector::<f64, 2>::new(f, r)
    };
    let mut x = SVector::<f64, 8>::zeros();
    let mut sums = [0.0; 11];
    let mut n = 0usize;
    for k in 0..steps {
        let d = |x: &SVector<f64, 8>, u: SVector<f64, 2>| a8 * x + b8 * u;
        let (u0, uh, u1) = (input(k, 0.0), input(k, 0.5), input(k, 1.0));
        let k1 = d(&x, u0);
        let k2 = d(&(x + 0.5 * dt * k1), uh);
        let k3 = d(&(x + 0.5 * dt * k2), uh);
        let k4 = d(&(x + dt * k3), u1);
        x += dt / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
        if k >= warm {
            let u = input(k + 1, 0.0);
            let full =
                SVector::<f64, 10>::from_iterator(x.iter().copied().chain(u.iter().copied()));
            for (i, c) in plant.outputs.iter().enumerate() {
                let y = (c * full)[(0, 0)];
                sums[i] += y * y;
            }
            n += 1;
        }
    }
    for (i, o) in HalfCarOutput::ALL.iter().enumerate() {
        let mc = sums[i] / n as f64;
        let e = rel(mc, exact.get(*o));
        assert!(
            e < 0.03,
            "{}: Monte Carlo {mc} vs exact {} ({:.1} %)",
            o.name(),
            exact.get(*o),
            100.0 * e
        );
    }
}

#[test]
fn bad_input_is_refused_by_name() {
    let car = HalfCar::paper_axles();
    let d = Damping::new(1000.0, 0.0).unwrap();
    let e = half_car_variances(&car, d, d, &Road::asphalt(), 0.0).unwrap_err();
    assert!(matches!(e, ModelError::NonPositiveParameter { field: "speed", .. }));
    let mut f: HalfCarFields = *car.fields();
    f.seat_x = 5.0;
    assert!(matches!(
        HalfCar::new(f),
        Err(ModelError::NonPositiveParameter { field: "seat_x", .. })
    ));
    f.seat_x = 0.0;
    f.iy = -1.0;
    assert!(matches!(HalfCar::new(f), Err(ModelError::NonPositiveParameter { field: "iy", .. })));
    let e = HalfCar::from_axles(&QuarterCar::paper(), &QuarterCar::paper(), 2.7, f64::NAN, 0.0);
    assert!(matches!(e, Err(ModelError::NonPositiveParameter { field: "dynamic_index", .. })));
    // serde round trip validates
    let json = serde_json::to_string(&car).unwrap();
    let back: HalfCar = serde_json::from_str(&json).unwrap();
    assert_eq!(back, car);
    assert!(serde_json::from_str::<HalfCar>(&json.replace("\"iy\":", "\"iy\":-")).is_err());
}

#[test]
fn gradients_match_central_differences() {
    use semiactive_quartercar::half_car::half_car_variance_gradients;
    let car = HalfCar::paper_axles();
    let c = [700.0, 3000.0, 1200.0, 1000.0];
    let (road, speed) = (Road::asphalt(), 20.0);
    let var = |c: [f64; 4]| {
        let (f, r) = (Damping::new(c[0], c[1]).unwrap(), Damping::new(c[2], c[3]).unwrap());
        half_car_variances(&car, f, r, &road, speed).unwrap()
    };
    let (f, r) = (Damping::new(c[0], c[1]).unwrap(), Damping::new(c[2], c[3]).unwrap());
    let (values, grads) = half_car_variance_gradients(&car, f, r, &road, speed).unwrap();
    let plain = var(c);
    for o in HalfCarOutput::ALL {
        assert!(rel(values.get(o), plain.get(o)) < 1e-12, "{}", o.name());
    }
    for j in 0..4 {
        let h = 1e-4 * c[j];
        let (mut up, mut down) = (c, c);
        up[j] += h;
        down[j] -= h;
        let (vu, vd) = (var(up), var(down));
        for o in HalfCarOutput::ALL {
            let fd = (vu.get(o) - vd.get(o)) / (2.0 * h);
            let g = grads[j].get(o);
            // relative to the variance's scale per unit coefficient (some derivatives are ~0)
            let scale = values.get(o) / c[j];
            assert!(
                (g - fd).abs() < 1e-6 * scale.max(fd.abs()),
                "d {} / d c{j}: {g} vs {fd}",
                o.name()
            );
        }
    }
}

#[test]
fn band_variances_match_the_quarter_cars_and_add_up() {
    use semiactive_quartercar::half_car::{half_car_band_variances, half_car_frequency_response};
    let front = QuarterCar::paper();
    let rear = QuarterCar::new(380.0, 46.0, 38_000.0, 200_000.0, 0.09).unwrap();
    let decoupled = HalfCar::from_axles(&front, &rear, 2.6, 1.0, 0.0).unwrap();
    let (df, dr) = (Damping::new(900.0, 2500.0).unwrap(), Damping::new(1400.0, 300.0).unwrap());
    let (road, speed) = (Road::asphalt(), 20.0);
    for band in [
        Band::new(0.0, 4.0).unwrap(),
        Band::new(4.0, 8.0).unwrap(),
        Band::new(12.0, f64::INFINITY).unwrap(),
    ] {
        let v = half_car_band_variances(&decoupled, df, dr, &road, speed, band).unwrap();
        let qf = variances(&front, &road, speed, df, band).unwrap();
        let qr = variances(&rear, &road, speed, dr, band).unwrap();
        for (o, q) in [
            (HalfCarOutput::FrontBodyAccel, qf[Output::SprungAccel]),
            (HalfCarOutput::FrontDynamicLoad, qf[Output::DynamicLoad]),
            (HalfCarOutput::RearRattle, qr[Output::RattleSpace]),
            (HalfCarOutput::RearTyreDeflection, qr[Output::TyreDeflection]),
        ] {
            let e = rel(v.get(o), q);
            assert!(e < 1e-8, "{band:?} {}: {} vs {q} ({e:.2e})", o.name(), v.get(o));
        }
    }
    // the coupled car: the bands add up to the exact full-band value
    let car = HalfCar::paper_axles();
    let edges = [0.0, 1.0, 4.0, 8.0, 12.0, f64::INFINITY];
    let full = half_car_variances(&car, df, dr, &road, speed).unwrap();
    let mut sum = [0.0; 11];
    for w in edges.windows(2) {
        let v = half_car_band_variances(&car, df, dr, &road, speed, Band::new(w[0], w[1]).unwrap())
            .unwrap();
        for (i, o) in HalfCarOutput::ALL.iter().enumerate() {
            sum[i] += v.get(*o);
        }
    }
    for (i, o) in HalfCarOutput::ALL.iter().enumerate() {
        assert!(rel(sum[i], full.get(*o)) < 1e-8, "{}: {} vs {}", o.name(), sum[i], full.get(*o));
    }
    // the decoupled car's response: the front axle's is its quarter car's; the rear axle's is
    // its quarter car's delayed by the wheelbase over the speed
    let tau = decoupled.wheelbase() / speed;
    for f in [0.0, 1.3, 10.0, 40.0] {
        let h = half_car_frequency_response(&decoupled, df, dr, speed, &[f]).unwrap()[0];
        let get = |o: HalfCarOutput| h.iter().find(|x| x.0 == o).unwrap().1;
        let qf = semiactive_quartercar::frequency_response(&front, df, Output::SprungAccel, &[f])
            .unwrap()[0];
        let qr = semiactive_quartercar::frequency_response(&rear, dr, Output::RattleSpace, &[f])
            .unwrap()[0];
        let delay = Complex::new(0.0, -2.0 * core::f64::consts::PI * f * tau).exp();
        let (a, b) = (get(HalfCarOutput::FrontBodyAccel), get(HalfCarOutput::RearRattle));
        assert!((a - qf).norm() <= 1e-9 * qf.norm().max(1e-3), "{f} Hz: {a} vs {qf}");
        assert!(
            (b - qr * delay).norm() <= 1e-9 * qr.norm().max(1e-12),
            "{f} Hz: {b} vs {}",
            qr * delay
        );
    }
    assert!(matches!(
        half_car_frequency_response(&car, df, dr, speed, &[1.0, -1.0]),
        Err(ModelError::InvalidFrequency { .. })
    ));
}

#[test]
fn weighted_seat_acceleration_is_the_quarter_cars_over_a_decoupled_axle_and_matches_quadrature() {
    use semiactive_quartercar::comfort::{Weighting, weighted_accel_variance};
    use semiactive_quartercar::half_car::{
        half_car_frequency_response, half_car_weighted_seat_variance,
    };
    let front = QuarterCar::paper();
    let rear = QuarterCar::new(380.0, 46.0, 38_000.0, 200_000.0, 0.09).unwrap();
    let (df, dr) = (Damping::new(900.0, 2500.0).unwrap(), Damping::new(1400.0, 300.0).unwrap());
    let (road, speed) = (Road::concrete(), 20.0);
    // DI = 1 with the seat over the front axle: the front quarter car's a_w exactly
    let probe = HalfCar::from_axles(&front, &rear, 2.6, 1.0, 0.0).unwrap();
    let a = probe.fields().a;
    let over_front = HalfCar::from_axles(&front, &rear, 2.6, 1.0, a).unwrap();
    for w in [Weighting::Wk, Weighting::Wd] {
        let v = half_car_weighted_seat_variance(&over_front, df, dr, &road, speed, w).unwrap();
        let q = weighted_accel_variance(&front, &road, speed, df, w, Band::FULL).unwrap();
        assert!(rel(v, q) < 1e-9, "{w:?}: {v} vs {q} ({:.2e})", rel(v, q));
    }
    // the coupled car: against the quadrature of |W H_seat|^2 S over the delayed road
    let car = HalfCar::paper_axles();
    let v = half_car_weighted_seat_variance(&car, df, dr, &road, speed, Weighting::Wk).unwrap();
    let alpha = road.a() * speed;
    let s2 = road.sigma() * road.sigma();
    let wk = Weighting::Wk.filter();
    let f = |w: f64| {
        let hz = w / (2.0 * core::f64::consts::PI);
        let h = half_car_frequency_response(&car, df, dr, speed, &[hz]).unwrap()[0];
        let seat = h.iter().find(|x| x.0 == HalfCarOutput::SeatAccel).unwrap().1;
        (seat * wk.at_hz(hz)).norm_sqr() * 2.0 * alpha * s2 / (w * w + alpha * alpha)
    };
    // 16-point Gauss-Legendre on geometric panels (ratio 1.03) from 1e-3 to 1e4 rad/s; the
    // weighting falls as w^-3 above 100 Hz, so the tail is negligible
    let (x, wt) = gauss_legendre_16();
    let mut total = 0.0;
    let mut lo = 1e-3_f64;
    while lo < 1e4 {
        let hi = (lo * 1.03).min(lo + core::f64::consts::PI / (2.0 * car.wheelbase() / speed));
        let (m, r) = (0.5 * (lo + hi), 0.5 * (hi - lo));
        total += (0..16).map(|i| wt[i] * r * f(m + r * x[i])).sum::<f64>();
        lo = hi;
    }
    let q = total / core::f64::consts::PI;
    assert!(rel(v, q) < 1e-7, "{v} vs quadrature {q} ({:.2e})", rel(v, q));
}

/// Nodes and weights of the 16-point Gauss-Legendre rule on `[-1, 1]` (Newton on `P_16`).
fn gauss_legendre_16() -> ([f64; 16], [f64; 16]) {
    // P_16(t) and P_15(t) by the three-term recurrence
    let legendre = |t: f64| {
        let (mut p0, mut p1) = (1.0, t);
        for k in 2..=16 {
            let p2 = ((2 * k - 1) as f64 * t * p1 - (k - 1) as f64 * p0) / k as f64;
            p0 = p1;
            p1 = p2;
        }
        (p1, p0)
    };
    let (mut x, mut w) = ([0.0; 16], [0.0; 16]);
    for i in 0..16 {
        let mut t = (core::f64::consts::PI * (i as f64 + 0.75) / 16.5).cos();
        for _ in 0..100 {
            let (p, q) = legendre(t);
            let step = p / (16.0 * (t * p - q) / (t * t - 1.0));
            t -= step;
            if step.abs() < 1e-15 {
                break;
            }
        }
        let (p, q) = legendre(t);
        let d = 16.0 * (t * p - q) / (t * t - 1.0);
        x[i] = t;
        w[i] = 2.0 / ((1.0 - t * t) * d * d);
    }
    (x, w)
}
