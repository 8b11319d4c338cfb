//! Closed loop: the no_std controller at 1 kHz drives the MR damper of the simulated quarter car
//! on a road going asphalt -> concrete -> rough, with speed changes and periodic road features
//! (210 s; the MR damper gives the force of its map at the commanded current and the TRUE
//! relative velocity; the sensor has 0.1 mm white noise).
//!
//! What it checks, for two schedules:
//! - the road-class estimate is right most of the time (confusion matrix against the segment's
//!   class, the first 8 s after a class change excluded): asserted above 85 %;
//! - the band estimate is right most of the time: against the controller's own band detector run
//!   on the TRUE noise-free relative velocity (isolates the estimation; asserted above 75 %), and
//!   against the band holding most energy over the last second where it clearly dominates (at
//!   least twice the runner-up; asserted above 60 %); the confusion against that periodogram at
//!   all times is printed too (a random road has no stable dominant band);
//! - the scheduled controller beats a passive 1500 Ns/m damper on RMS sprung acceleration and
//!   RMS dynamic load over the whole run (same road, same seed); 1000 and 2500 Ns/m are printed.
//!
//! Measured (release and debug give the same figures): Table 4: class 92.2 %, band 85.4 % /
//! 73.1 %, sprung acceleration -9.9 %, dynamic load -4.1 % against 1500 Ns/m (-15.9 % / -15.5 %
//! against 1000, -12.8 % / +4.4 % against 2500). Optimised schedule: class 88.0 %, band 83.7 % /
//! 65.5 %, -9.2 % / -4.5 % (-15.2 % / -15.8 % against 1000, -12.0 % / +4.0 % against 2500).
//!
//! Schedules: the paper's Table 4, and the damping optimiser's schedule for the paper's car and
//! roads with the default settings (`DampingSchedule::paper`).

use semiactive_controller::estimator::{BandDetector, BandDetectorState};
use semiactive_controller::{ClipLaw, Config, DefaultDamperMap, Flags, Output, PaperSchedule};
use semiactive_design::controller_design::{ControllerLaw, DesignOptions, design_settings};
use semiactive_design::{DampingSchedule, DampingSettings};
use semiactive_quartercar::simulation::{
    ForceSampling, LinearDamper, RoadProfile, RoadSegment, SimulationOptions, simulate,
};
use semiactive_quartercar::{QuarterCar, Road};

/// A small, seeded Gaussian source for the sensor noise (xorshift64* + Box-Muller), so that the
/// test needs no RNG crate of its own.
fn gaussian(seed: u64, std: f64) -> impl FnMut() -> f64 {
    let mut x = seed | 1;
    let mut uniform = move || {
        x ^= x >> 12;
        x ^= x << 25;
        x ^= x >> 27;
        ((x.wrapping_mul(0x2545_F491_4F6C_DD1D) >> 11) as f64 + 0.5) / (1u64 << 53) as f64
    };
    move || {
        let (u1, u2) = (uniform(), uniform());
        std * (-2.0 * u1.ln()).sqrt() * (2.0 * std::f64::consts::PI * u2).cos()
    }
}

fn profile() -> RoadProfile {
    RoadProfile::new(vec![
        RoadSegment::new(Road::asphalt(), 20.0, 40.0),
        RoadSegment::new(Road::asphalt(), 25.0, 30.0).with_harmonic(0.002, 4.0),
        RoadSegment::new(Road::concrete(), 25.0, 40.0),
        RoadSegment::new(Road::concrete(), 15.0, 30.0).with_harmonic(0.005, 5.0),
        RoadSegment::new(Road::rough(), 15.0, 40.0),
        RoadSegment::new(Road::rough(), 10.0, 30.0).with_harmonic(0.003, 0.6),
    ])
    .unwrap()
}

/// Road class of each segment.
const CLASS: [usize; 6] = [0, 0, 1, 1, 2, 2];

/// The band holding the most energy of `x` (sampled at `fs` `Hz`) over the second before each
/// sample: Hann-windowed periodogram of that second (bins every 1 Hz from 1 to 50 Hz, by the
/// Goertzel recurrence), evaluated every 50 ms; bins are summed per band (`edges` `Hz`).
fn true_bands(x: &[f32], fs: f32, edges: &[f32; 4]) -> Vec<(u8, f64)> {
    let n = fs as usize;
    let hop = (0.05 * fs) as usize;
    let hann: Vec<f64> = (0..n)
        .map(|i| 0.5 - 0.5 * (2.0 * std::f64::consts::PI * i as f64 / n as f64).cos())
        .collect();
    let band_of = |f: f64| edges.iter().rposition(|&e| f >= f64::from(e)).unwrap_or(0);
    let mut bands = Vec::new();
    let mut start = 0;
    while start + n <= x.len() {
        let mut energy = [0.0f64; 4];
        for bin in 1..=50 {
            let f = bin as f64;
            let w = 2.0 * std::f64::consts::PI * f / f64::from(fs);
            let coeff = 2.0 * w.cos();
            let (mut s1, mut s2) = (0.0f64, 0.0f64);
            for i in 0..n {
                let s0 = f64::from(x[start + i]) * hann[i] + coeff * s1 - s2;
                s2 = s1;
                s1 = s0;
            }
            energy[band_of(f)] += s1 * s1 + s2 * s2 - coeff * s1 * s2;
        }
        let mut order = [0usize, 1, 2, 3];
        order.sort_by(|&i, &j| energy[j].total_cmp(&energy[i]));
        bands.push((order[0] as u8, energy[order[0]] / energy[order[1]]));
        start += hop;
    }
    // each sample takes the latest window that ends at or before it
    (0..x.len())
        .map(|i| {
            let k = ((i + 1).saturating_sub(n) / hop).min(bands.len() - 1);
            bands[k]
        })
        .collect()
}

fn print_confusion(name: &str, m: &[[usize; 4]; 4], n: usize) {
    println!("{name} confusion (rows: truth, columns: estimate, % of scored samples):");
    for (i, row) in m.iter().enumerate().take(n) {
        let total: usize = row.iter().sum();
        let cells: Vec<String> = row
            .iter()
            .take(n)
            .map(|&c| format!("{:6.1}", 100.0 * c as f64 / total.max(1) as f64))
            .collect();
        println!("  truth {i}: {}   (n = {total})", cells.join(" "));
    }
}

fn accuracy(m: &[[usize; 4]; 4]) -> f64 {
    let total: usize = m.iter().flatten().sum();
    (0..4).map(|i| m[i][i]).sum::<usize>() as f64 / total.max(1) as f64
}

/// Runs the closed loop with `schedule` and checks the claims (see the module documentation).
fn closed_loop(schedule: PaperSchedule, label: &str) {
    let car = QuarterCar::default();
    println!("schedule ({label}):");
    for row in &schedule.cells {
        let cells: Vec<String> =
            row.iter().map(|c| format!("({:.0}, {:.0})", c.c1, c.c2)).collect();
        println!("  {}", cells.join(" "));
    }
    // The configuration these figures were measured with: the paper's eq. (6) with c_min =
    // 800 Ns/m on the earlier, hard off-state damper map. The defaults are now a soft off-state
    // with c_min = 0, measured at equal road holding in docs/closed-loop.md (the loss
    // chain, crates/design/src/closed_loop); against a fixed 1500 Ns/m damper they trade road
    // holding for comfort, so this test keeps its own configuration.
    let hard = DefaultDamperMap::mr_hard_off_state();
    let options = DesignOptions { damper: hard, c_min: 800.0, ..DesignOptions::default() };
    let mut settings = design_settings(&car, &schedule, &options).unwrap();
    settings.clip_law = ClipLaw::Eq6;
    // and the unweighted band detector (the default weights [1, 1, 1, 3] favour the top band,
    // the better cell on these broadband roads, at some cost in road holding against a fixed
    // 1500 Ns/m damper: -12.9 % sprung acceleration, +3.3 % dynamic load on this drive)
    settings.band_weights = [1.0; 4];
    let config = Config::new(&settings).unwrap();
    let settings = *config.settings();
    let fs = settings.sample_rate_hz;
    let profile = profile();
    let opts = SimulationOptions {
        dt: 5.0e-4,
        sampling: ForceSampling::SampleAndHold { rate_hz: f64::from(fs) },
        record_every: 2,
        warm_up: 5.0,
        batch_duration: 10.0,
        seed: 77,
    };
    let mut law = ControllerLaw::new(config, gaussian(5, 1.0e-4));
    let run = simulate(&car, &profile, &mut law, &opts).unwrap();
    let reports: &[Output] = &run.trace.reports;
    let n = reports.len();
    let t = &run.trace.t;
    let seg = &run.trace.segment;
    let starts: Vec<f64> = {
        let mut t0 = 0.0;
        profile
            .segments()
            .iter()
            .map(|s| {
                let start = t0;
                t0 += s.duration;
                start
            })
            .collect()
    };

    // Band references from the TRUE relative velocity:
    // (1) the controller's own band detector (same filters, windows, hysteresis, dwell) fed the
    //     noise-free true signal: isolates the effect of the estimation (noise, Kalman filter);
    // (2) the band holding most energy over the last second (periodogram): the physical truth,
    //     scored where it is clear (dominant band at least twice the runner-up).
    let v_true: Vec<f32> = run.trace.outputs.iter().map(|y| y[1] as f32).collect();
    let reference = BandDetector::new(
        &schedule.band_lower_hz,
        &settings.band_weights,
        settings.band_window_s,
        settings.band_hysteresis,
        settings.band_dwell_s,
        fs,
    )
    .unwrap();
    let mut ref_state = BandDetectorState::<4>::default();
    let ref_band: Vec<u8> = v_true
        .iter()
        .map(|&v| {
            reference.update(&mut ref_state, v);
            ref_state.band()
        })
        .collect();
    let truth = true_bands(&v_true, fs, &schedule.band_lower_hz);

    let mut class_m = [[0usize; 4]; 4];
    let mut ref_m = [[0usize; 4]; 4];
    let mut clear_m = [[0usize; 4]; 4];
    let mut all_m = [[0usize; 4]; 4];
    let mut fail_safe = 0usize;
    let mut changes = (0usize, 0usize);
    for k in 0..n {
        let out = &reports[k];
        if out.flags.contains(Flags::FAIL_SAFE) {
            fail_safe += 1;
        }
        if out.flags.contains(Flags::ROAD_CHANGED) {
            changes.0 += 1;
        }
        if out.flags.contains(Flags::BAND_CHANGED) {
            changes.1 += 1;
        }
        let class = CLASS[seg[k]];
        let class_start = starts[CLASS.iter().position(|&c| c == class).unwrap()];
        // scored after the RMS window and the dwell have had time (8 s) to follow a class change
        if t[k] - class_start > 8.0 {
            class_m[class][usize::from(out.road)] += 1;
        }
        if t[k] - starts[seg[k]] > 3.0 {
            let est = usize::from(out.band);
            ref_m[usize::from(ref_band[k])][est] += 1;
            let (tb, ratio) = truth[k];
            all_m[usize::from(tb)][est] += 1;
            if ratio >= 2.0 {
                clear_m[usize::from(tb)][est] += 1;
            }
        }
    }
    for s in 0..profile.segments().len() {
        let mut hist = [[0usize; 4]; 3];
        for k in (0..n).filter(|&k| seg[k] == s) {
            hist[0][usize::from(truth[k].0)] += 1;
            hist[1][usize::from(reports[k].band)] += 1;
            hist[2][usize::from(reports[k].road)] += 1;
        }
        println!(
            "segment {s}: truth bands {:?}, estimated bands {:?}, estimated classes {:?}",
            hist[0],
            hist[1],
            &hist[2][..3]
        );
    }
    print_confusion("road class", &class_m, 3);
    print_confusion("band vs the detector on the true signal", &ref_m, 4);
    print_confusion("band vs the clearly dominant band of the last second", &clear_m, 4);
    print_confusion("band vs the dominant band of the last second (all)", &all_m, 4);
    let clear_share = clear_m.iter().flatten().sum::<usize>() as f64
        / all_m.iter().flatten().sum::<usize>() as f64;
    let (class_acc, ref_acc, clear_acc, all_acc) =
        (accuracy(&class_m), accuracy(&ref_m), accuracy(&clear_m), accuracy(&all_m));
    println!(
        "accuracy: class {:.1} %, band vs reference detector {:.1} %, band vs clear truth {:.1} % \
         (clear {:.1} % of the time), band vs truth (all) {:.1} %",
        100.0 * class_acc,
        100.0 * ref_acc,
        100.0 * clear_acc,
        100.0 * clear_share,
        100.0 * all_acc
    );
    println!(
        "class changes {}, band changes {} in {:.0} s; fail-safe samples {fail_safe}",
        changes.0,
        changes.1,
        profile.duration()
    );

    // the same road (same seed) with a passive viscous damper
    let names = [
        "sprung_accel",
        "rel_velocity",
        "sprung_velocity",
        "rattle_space",
        "tyre_deflection",
        "dynamic_load",
    ];
    let a = run.rms();
    let seg_rms = |segment: &[usize], out: &[[f64; 6]], sg: usize, l: usize| {
        let (sum, count) = segment
            .iter()
            .zip(out)
            .filter(|(s, _)| **s == sg)
            .fold((0.0, 0usize), |(sum, n), (_, y)| (sum + y[l] * y[l], n + 1));
        (sum / count.max(1) as f64).sqrt()
    };
    let mut margins = Vec::new();
    for passive_c in [1000.0, 1500.0, 2500.0] {
        let mut passive = LinearDamper { c1: passive_c, c2: 0.0 };
        let popts = SimulationOptions { sampling: ForceSampling::Continuous, ..opts };
        let pr = simulate(&car, &profile, &mut passive, &popts).unwrap();
        let b = pr.rms();
        println!("passive c = {passive_c} Ns/m, whole run:");
        for l in 0..6 {
            println!(
                "  {:>16}: scheduled {:.4e}  passive {:.4e}  change {:+.1} %",
                names[l],
                a[l],
                b[l],
                100.0 * (a[l] / b[l] - 1.0)
            );
        }
        for sg in 0..profile.segments().len() {
            let change = |l: usize| {
                100.0
                    * (seg_rms(&run.trace.segment, &run.trace.outputs, sg, l)
                        / seg_rms(&pr.trace.segment, &pr.trace.outputs, sg, l)
                        - 1.0)
            };
            println!(
                "  segment {sg}: sprung_accel {:+.1} %, dynamic_load {:+.1} %",
                change(0),
                change(5)
            );
        }
        margins.push((passive_c, a[0] / b[0] - 1.0, a[5] / b[5] - 1.0));
    }

    assert!(fail_safe <= 100, "fail-safe beyond the power-on recovery: {fail_safe}");
    assert!(class_acc > 0.85, "class accuracy {class_acc}");
    assert!(ref_acc > 0.75, "band accuracy against the reference detector {ref_acc}");
    assert!(clear_acc > 0.6, "band accuracy where a band clearly dominates {clear_acc}");
    // the typical passive damper (1500 Ns/m) is beaten on both criteria
    let (_, accel, load) = margins[1];
    assert!(accel < 0.0, "sprung acceleration vs passive 1500: {accel:+}");
    assert!(load < 0.0, "dynamic load vs passive 1500: {load:+}");
}

/// The paper's Table 4 as the schedule.
#[test]
fn table_4_schedule_on_a_changing_road() {
    closed_loop(PaperSchedule::paper_table4(), "paper Table 4");
}

/// The damping optimiser's schedule (paper car and roads, default settings).
#[test]
fn optimised_schedule_on_a_changing_road() {
    let schedule = DampingSchedule::paper(&DampingSettings::default())
        .unwrap()
        .to_controller::<3, 4>()
        .unwrap();
    closed_loop(schedule, "optimised schedule (defaults, 20 m/s)");
}
