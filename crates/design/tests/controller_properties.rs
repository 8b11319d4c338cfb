//! Property tests of the controller: no input, however bad, makes it panic or return anything
//! but a finite command within the damper's range, and the force law is passive.
//!
//! Inputs are arbitrary `f32`s (NaN, infinities, huge values, subnormals, negative speeds) and
//! arbitrary `u32` timestamps (repeated, backwards, wrapping), alone and mixed into stretches of
//! plausible samples so that the estimators run too.

use std::sync::OnceLock;

use proptest::prelude::*;
use semiactive_controller::{
    Config, DefaultDamperMap, Flags, Measurement, Output, PAPER_BANDS, PAPER_ROADS, PaperSchedule,
    State, add_force_on, semi_active_force,
};
use semiactive_design::controller_design::{DesignOptions, RmsPrediction, design_config};
use semiactive_quartercar::QuarterCar;

fn config() -> &'static Config<PAPER_ROADS, PAPER_BANDS> {
    static CONFIG: OnceLock<Config<PAPER_ROADS, PAPER_BANDS>> = OnceLock::new();
    CONFIG.get_or_init(|| {
        let options = DesignOptions { rms_prediction: RmsPrediction::Linear, ..Default::default() };
        design_config(&QuarterCar::default(), &PaperSchedule::paper_table4(), &options).unwrap()
    })
}

/// The output invariants: finite, current and duty in range, force the damper's at the reported
/// relative velocity, of the same sign, between the map's minimum and maximum there.
fn check(out: &Output, damper: &DefaultDamperMap) -> Result<(), TestCaseError> {
    let all =
        [out.force, out.current, out.duty, out.c1, out.c2, out.rel_velocity, out.body_velocity];
    prop_assert!(all.iter().all(|x| x.is_finite()), "{out:?}");
    prop_assert!(out.current >= damper.min_current() && out.current <= damper.max_current());
    prop_assert!((0.0..=1.0).contains(&out.duty));
    prop_assert!(usize::from(out.road) < PAPER_ROADS && usize::from(out.band) < PAPER_BANDS);
    let v = out.rel_velocity;
    prop_assert!(out.force * v >= 0.0, "force against the motion: {out:?}");
    let (lo, hi) = (damper.min_force(v).abs(), damper.max_force(v).abs());
    prop_assert!(
        out.force.abs() >= lo - 1e-3 * hi.max(1.0) && out.force.abs() <= hi + 1e-3 * hi.max(1.0)
    );
    prop_assert!(out.c1 >= 0.0 && out.c2 >= 0.0);
    Ok(())
}

fn any_measurement() -> impl Strategy<Value = Measurement> {
    (proptest::num::f32::ANY, proptest::num::f32::ANY, any::<u32>()).prop_map(|(x, v, t)| {
        Measurement { rel_displacement: x, speed: v, timestamp_us: t, body_accel: None }
    })
}

/// A plausible sample: `|x| < 5 cm`, speed 0-40 m/s, timestamp one period later.
fn plausible(k: u32, x: f32, v: f32) -> Measurement {
    Measurement {
        rel_displacement: x,
        speed: v,
        timestamp_us: k.wrapping_mul(1000),
        body_accel: None,
    }
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 256, ..ProptestConfig::default() })]

    #[test]
    fn arbitrary_samples_give_bounded_finite_commands(ms in proptest::collection::vec(any_measurement(), 1..64)) {
        let c = config();
        let mut s = State::new();
        for m in &ms {
            let out = c.step(&mut s, m);
            check(&out, &c.settings().damper)?;
        }
    }

    #[test]
    fn garbage_mixed_into_plausible_driving(
        base in proptest::collection::vec((-0.05f32..0.05, 0.0f32..40.0), 200..600),
        garbage in proptest::collection::vec((0usize..600, any_measurement()), 0..20),
    ) {
        let c = config();
        let mut s = State::new();
        let mut ms: Vec<Measurement> = base
            .iter()
            .enumerate()
            .map(|(k, &(x, v))| plausible(k as u32, x, v))
            .collect();
        for (at, g) in garbage {
            if let Some(slot) = ms.get_mut(at) {
                *slot = g;
            }
        }
        for m in &ms {
            let out = c.step(&mut s, m);
            check(&out, &c.settings().damper)?;
        }
    }

    #[test]
    fn arbitrary_samples_with_an_accelerometer_give_bounded_finite_commands(
        ms in proptest::collection::vec((any_measurement(), proptest::num::f32::ANY), 1..64),
    ) {
        // the design's configuration: the inertial filter and the ADD region at 2 Hz
        let c = config();
        prop_assert!(c.settings().add_crossover_hz > 0.0);
        let mut s = State::new();
        for (m, a) in &ms {
            let out = c.step(&mut s, &Measurement { body_accel: Some(*a), ..*m });
            check(&out, &c.settings().damper)?;
        }
    }

    #[test]
    fn driving_with_garbage_accelerations_stays_bounded(
        base in proptest::collection::vec((-0.05f32..0.05, 0.0f32..40.0, -20.0f32..20.0), 200..600),
        garbage in proptest::collection::vec((0usize..600, proptest::num::f32::ANY), 0..20),
    ) {
        let c = config();
        let mut s = State::new();
        let mut ms: Vec<Measurement> = base
            .iter()
            .enumerate()
            .map(|(k, &(x, v, a))| Measurement { body_accel: Some(a), ..plausible(k as u32, x, v) })
            .collect();
        for (at, g) in garbage {
            if let Some(slot) = ms.get_mut(at) {
                slot.body_accel = Some(g);
            }
        }
        for m in &ms {
            let out = c.step(&mut s, m);
            check(&out, &c.settings().damper)?;
        }
    }

    #[test]
    fn the_add_force_is_passive_and_within_the_map(
        v_rel in proptest::num::f32::ANY,
        accel in proptest::num::f32::ANY,
        c_hard in 0.0f32..1.0e6,
    ) {
        let damper = DefaultDamperMap::mr_default();
        let cmd = add_force_on(&damper.curve(v_rel), v_rel, accel, c_hard);
        prop_assert!(cmd.force.is_finite());
        if v_rel.is_finite() {
            prop_assert!(cmd.force * v_rel >= 0.0, "{cmd:?} at v_rel {v_rel}");
            let (lo, hi) = (damper.min_force(v_rel).abs(), damper.max_force(v_rel).abs());
            prop_assert!(cmd.force.abs() >= lo && cmd.force.abs() <= hi, "{cmd:?}");
        } else {
            prop_assert_eq!(cmd.force, 0.0);
        }
    }

    #[test]
    fn the_force_law_is_passive_and_within_the_map(
        c1 in proptest::num::f32::ANY,
        c2 in proptest::num::f32::ANY,
        c_min in 0.0f32..5000.0,
        v_rel in proptest::num::f32::ANY,
        v_body in proptest::num::f32::ANY,
    ) {
        let damper = DefaultDamperMap::mr_default();
        let cmd = semi_active_force(&damper, c1, c2, c_min, v_rel, v_body);
        prop_assert!(cmd.force.is_finite());
        if v_rel.is_finite() {
            prop_assert!(cmd.force * v_rel >= 0.0, "{cmd:?} at v_rel {v_rel}");
            let (lo, hi) = (damper.min_force(v_rel).abs(), damper.max_force(v_rel).abs());
            prop_assert!(cmd.force.abs() >= lo && cmd.force.abs() <= hi, "{cmd:?}");
        } else {
            prop_assert_eq!(cmd.force, 0.0);
        }
    }

    #[test]
    fn the_damper_inverse_never_leaves_the_current_range(f in proptest::num::f32::ANY, v in proptest::num::f32::ANY) {
        let d = DefaultDamperMap::mr_default();
        let i = d.current_for(f, v);
        prop_assert!(i.is_finite() && i >= d.min_current() && i <= d.max_current());
        prop_assert!(d.force(v, i).is_finite());
    }
}

/// The share of samples in the ADD region for a body oscillating at `f_hz` (with or without the
/// accelerometer, ADD crossover `crossover` `Hz`), the count of ADD samples that give the ADD
/// force, and the count of ADD samples.
fn add_region_run(f_hz: f32, accel: bool, crossover: f32) -> (f64, usize, usize) {
    let settings =
        semiactive_controller::Settings { add_crossover_hz: crossover, ..*config().settings() };
    let c: Config<PAPER_ROADS, PAPER_BANDS> = Config::new(&settings).unwrap();
    let d: DefaultDamperMap = c.settings().damper;
    let c_hard = c.settings().add_damping;
    let mut s = State::new();
    let (mut add, mut ok, mut n) = (0usize, 0usize, 0usize);
    let w = 2.0 * std::f32::consts::PI * f_hz;
    for k in 0..20_000u32 {
        let t = k as f32 * 1e-3;
        // the body moves 5 mm, the wheel stays: zs - zu = zs
        let x = 0.005 * (w * t).sin();
        let a = -w * w * x;
        let m = Measurement { body_accel: accel.then_some(a), ..plausible(k, x, 20.0) };
        let out = c.step(&mut s, &m);
        if k < 10_000 {
            continue; // the estimators settle
        }
        n += 1;
        if out.flags.contains(Flags::ADD_REGION) {
            add += 1;
            let v = out.rel_velocity;
            let top = d.max_force(v).abs();
            let expect = if a * v > 0.0 { (c_hard * v).clamp(-top, top) } else { d.min_force(v) };
            ok += usize::from((out.force - expect).abs() <= 1e-2 * expect.abs().max(10.0));
        }
    }
    (add as f64 / n as f64, ok, add)
}

/// The ADD region in the controller. For a body oscillating at `w` (`zs = z0 sin wt`), the region
/// `zs''^2 > alpha^2 zs'^2` is `|tan wt| > alpha / w`: a share `1 - 2 atan(alpha / w) / pi` of the
/// time (0.80 at 6 Hz with the 2 Hz crossover, 0.16 at 0.5 Hz), where the ADD law is hard exactly
/// when `zs'' v_rel > 0`; without an accelerometer, or with the crossover at 0, never the ADD law.
#[test]
fn the_add_region_follows_the_body_acceleration() {
    let expected = |f: f64| 1.0 - 2.0 * (2.0 / f).atan() / std::f64::consts::PI;
    let (share, ok, add) = add_region_run(6.0, true, 2.0);
    assert!((share - expected(6.0)).abs() < 0.03, "ADD share at 6 Hz {share} vs {}", expected(6.0));
    assert!(ok as f64 >= 0.99 * add as f64, "{ok} of {add} ADD samples give the ADD force");
    let (share, ..) = add_region_run(0.5, true, 2.0);
    assert!(
        (share - expected(0.5)).abs() < 0.03,
        "ADD share at 0.5 Hz {share} vs {}",
        expected(0.5)
    );
    assert_eq!(add_region_run(6.0, false, 2.0).0, 0.0);
    assert_eq!(add_region_run(6.0, true, 0.0).0, 0.0);
}
