//! One step of the scheduled skyhook controller on the host (target: under 200 ns).
//!
//! The controller is configured by the offline design for the paper's car (Table 4 stand-in
//! schedule, 1 kHz), warmed up on a realistic signal, then timed on a stream of samples (a
//! 1.5 Hz + 11 Hz relative displacement at 20 m/s) so that every estimator runs and nothing is
//! constant-folded. Also timed: the force law with the damper inverse alone.

use std::hint::black_box;

use criterion::{Criterion, criterion_group, criterion_main};
use semiactive::controller::{
    AccelEstimator, Config, DefaultDamperMap, Measurement, PaperSchedule, State, semi_active_force,
};
use semiactive::design::controller_design::{DesignOptions, RmsPrediction, design_config};
use semiactive::quartercar::QuarterCar;

fn samples(n: usize) -> Vec<Measurement> {
    (0..n)
        .map(|k| {
            let t = k as f32 * 1e-3;
            let x = 0.004 * (2.0 * std::f32::consts::PI * 1.5 * t).sin()
                + 0.001 * (2.0 * std::f32::consts::PI * 11.0 * t).sin();
            Measurement {
                rel_displacement: x,
                speed: 20.0,
                timestamp_us: (k as u32) * 1000,
                body_accel: None,
            }
        })
        .collect()
}

fn bench(c: &mut Criterion) {
    let options = DesignOptions { rms_prediction: RmsPrediction::Linear, ..Default::default() };
    let config =
        design_config(&QuarterCar::default(), &PaperSchedule::paper_table4(), &options).unwrap();
    let stream = samples(1 << 16);
    let mut state = State::new();
    for m in stream.iter().take(5000) {
        config.step(&mut state, m);
    }
    assert!(!state.fail_safe());
    let mut k = 5000usize;
    c.bench_function("controller step", |b| {
        b.iter(|| {
            let m = &stream[k & (stream.len() - 1)];
            k += 1;
            // keep the timestamps consecutive across the wrap of the sample buffer
            let m = Measurement { timestamp_us: (k as u32).wrapping_mul(1000), ..*m };
            black_box(config.step(&mut state, black_box(&m)))
        })
    });
    assert!(!state.fail_safe(), "the benchmark must time the normal path");

    // the same stream with a body accelerometer: the inertial filter and the mixed skyhook-ADD
    // law (the design's defaults) run every step
    let with_accel: Vec<Measurement> = stream
        .iter()
        .enumerate()
        .map(|(k, m)| {
            let t = k as f32 * 1e-3;
            let a = 0.3 * (2.0 * std::f32::consts::PI * 1.5 * t).cos() + 0.1;
            Measurement { body_accel: Some(a), ..*m }
        })
        .collect();
    let mut state = State::new();
    for m in with_accel.iter().take(5000) {
        config.step(&mut state, m);
    }
    let mut k = 5000usize;
    c.bench_function("controller step, body accelerometer", |b| {
        b.iter(|| {
            let m = &with_accel[k & (with_accel.len() - 1)];
            k += 1;
            let m = Measurement { timestamp_us: (k as u32).wrapping_mul(1000), ..*m };
            black_box(config.step(&mut state, black_box(&m)))
        })
    });
    assert!(!state.fail_safe(), "the benchmark must time the normal path");

    // ... and with the complementary fusion instead
    let mut settings = *config.settings();
    settings.accel_estimator = AccelEstimator::Complementary;
    let complementary = Config::new(&settings).unwrap();
    let mut state = State::new();
    for m in with_accel.iter().take(5000) {
        complementary.step(&mut state, m);
    }
    let mut k = 5000usize;
    c.bench_function("controller step, body accelerometer, complementary", |b| {
        b.iter(|| {
            let m = &with_accel[k & (with_accel.len() - 1)];
            k += 1;
            let m = Measurement { timestamp_us: (k as u32).wrapping_mul(1000), ..*m };
            black_box(complementary.step(&mut state, black_box(&m)))
        })
    });
    assert!(!state.fail_safe(), "the benchmark must time the normal path");

    // ... and the scheduled law alone (no ADD region) with the inertial filter
    let mut settings = *config.settings();
    settings.add_crossover_hz = 0.0;
    let scheduled_only = Config::new(&settings).unwrap();
    let mut state = State::new();
    for m in with_accel.iter().take(5000) {
        scheduled_only.step(&mut state, m);
    }
    let mut k = 5000usize;
    c.bench_function("controller step, body accelerometer, no ADD", |b| {
        b.iter(|| {
            let m = &with_accel[k & (with_accel.len() - 1)];
            k += 1;
            let m = Measurement { timestamp_us: (k as u32).wrapping_mul(1000), ..*m };
            black_box(scheduled_only.step(&mut state, black_box(&m)))
        })
    });
    assert!(!state.fail_safe(), "the benchmark must time the normal path");

    let damper = DefaultDamperMap::mr_default();
    let mut j = 0usize;
    c.bench_function("force law + damper inverse", |b| {
        b.iter(|| {
            j += 1;
            let v = 0.3 * ((j % 200) as f32 / 100.0 - 1.0);
            let cmd =
                semi_active_force(&damper, 3500.0, 4000.0, 800.0, black_box(v), black_box(0.2));
            black_box(damper.current_for(cmd.force, v))
        })
    });
}

criterion_group!(benches, bench);
criterion_main!(benches);
