//! The FMU instance against the controller it wraps, its parameters, phases and files.

use semiactive_controller::{
    AccelEstimator, Config, Measurement, PaperSchedule, RelVelocitySource, State,
};
use semiactive_design::controller_design::{DesignOptions, RmsPrediction, design_settings};
use semiactive_fmu::variables::value_reference;
use semiactive_fmu::{
    ConfigFile, FmuSettings, Instance, Kind, Phase, Status, VARIABLES, Value, export_bytes,
};
use semiactive_quartercar::QuarterCar;

fn settings() -> FmuSettings {
    let options = DesignOptions { rms_prediction: RmsPrediction::Linear, ..Default::default() };
    design_settings(&QuarterCar::default(), &PaperSchedule::paper_table4(), &options).unwrap()
}

fn vr(name: &str) -> u32 {
    value_reference(name).unwrap()
}

fn running(s: FmuSettings) -> Instance {
    let mut i = Instance::new(s);
    i.setup_experiment(0.0).unwrap();
    i.enter_initialization().unwrap();
    i.exit_initialization().unwrap();
    i
}

/// A rough road-like input: a few sines of displacement, speed ramping.
fn signal(k: usize) -> (f64, f64) {
    let t = k as f64 * 1e-3;
    let x = 0.01 * (2.0 * std::f64::consts::PI * 1.3 * t).sin()
        + 0.003 * (2.0 * std::f64::consts::PI * 9.0 * t).sin();
    (x, 15.0 + 0.5 * t)
}

fn real(i: &Instance, name: &str) -> f64 {
    match i.get(vr(name), Kind::Real).unwrap() {
        Value::Real(x) => x,
        v => panic!("{v:?}"),
    }
}

#[test]
fn steps_as_the_controller_does() {
    steps_as_the_controller(false);
}

#[test]
fn steps_as_the_controller_does_with_an_accelerometer() {
    steps_as_the_controller(true);
}

/// Drives the FMU and the controller with the same samples; with `accel`, a body acceleration
/// that drops out for a while (the validity flag cleared) is measured too.
fn steps_as_the_controller(accel: bool) {
    let s = settings();
    let config = Config::new(&s).unwrap();
    let mut state = State::new();
    let mut without = State::new();
    let mut differ = 0;
    let mut fmu = running(s);
    let period_us = 1000;
    let h = 1.0 / f64::from(s.sample_rate_hz);
    let mut changed = 0;
    for k in 0..3000 {
        let (x, v) = signal(k);
        let m = Measurement {
            rel_displacement: x as f32,
            speed: v as f32,
            timestamp_us: (k as u32 + 1) * period_us,
            body_accel: None,
        };
        let a = -0.3 * (2.0 * std::f64::consts::PI * 1.3 * k as f64 * 1e-3).sin() + 9.81;
        let valid = accel && !(1000..1500).contains(&k);
        let m = Measurement { body_accel: valid.then_some(a as f32), ..m };
        let want = config.step(&mut state, &m);
        let blind = config.step(&mut without, &Measurement { body_accel: None, ..m });
        differ += usize::from(blind.body_velocity != want.body_velocity);
        fmu.set(vr("rel_displacement"), Value::Real(x)).unwrap();
        fmu.set(vr("speed"), Value::Real(v)).unwrap();
        fmu.set(vr("body_accel"), Value::Real(a)).unwrap();
        fmu.set(vr("body_accel_valid"), Value::Boolean(valid)).unwrap();
        assert_eq!(fmu.get(vr("body_accel_valid"), Kind::Boolean).unwrap(), Value::Boolean(valid));
        fmu.do_step(k as f64 * h, h).unwrap();
        assert_eq!(fmu.output(), &want, "sample {k}");
        assert_eq!(real(&fmu, "current"), f64::from(want.current));
        assert_eq!(real(&fmu, "force"), f64::from(want.force));
        changed += usize::from(k > 0 && want.current != 0.8);
    }
    assert!(changed > 1000, "the controller left the fallback current: {changed}");
    assert_eq!(fmu.samples(), 3000);
    // the accelerometer reaches the estimator (and only when there is one)
    assert_eq!(differ > 1000, accel, "{differ} samples differ from the displacement-only run");
}

#[test]
fn long_and_short_steps_take_the_same_samples() {
    let s = settings();
    let (mut a, mut b) = (running(s), running(s));
    let h = 1.0e-3;
    for i in [&mut a, &mut b] {
        i.set(vr("rel_displacement"), Value::Real(0.004)).unwrap();
        i.set(vr("speed"), Value::Real(20.0)).unwrap();
    }
    // 10 samples in one step, against 40 steps of a quarter period
    a.do_step(0.0, 10.0 * h).unwrap();
    for k in 0..40 {
        b.do_step(f64::from(k) * 0.25 * h, 0.25 * h).unwrap();
    }
    assert_eq!(a.samples(), 10);
    assert_eq!(b.samples(), 10);
    assert_eq!(a.output(), b.output());
}

#[test]
fn bad_parameters_are_errors_naming_them() {
    let mut i = Instance::new(settings());
    i.set(vr("c_min"), Value::Real(-1.0)).unwrap();
    i.enter_initialization().unwrap();
    let e = i.exit_initialization().unwrap_err();
    assert_eq!(e.status, Status::Error);
    assert!(e.message.contains("c_min"), "{}", e.message);
    assert_eq!(i.phase(), Phase::Error);
    assert!(i.do_step(0.0, 1e-3).is_err());
    i.reset();
    assert_eq!(i.phase(), Phase::Instantiated);

    let e = i.set(vr("rel_velocity_source"), Value::Integer(7)).unwrap_err();
    assert!(e.message.contains("rel_velocity_source"), "{}", e.message);
    let e = i.set(vr("accel_estimator"), Value::Integer(2)).unwrap_err();
    assert!(e.message.contains("accel_estimator"), "{}", e.message);
    let e = i.set(vr("c_min"), Value::Integer(7)).unwrap_err();
    assert!(e.message.contains("c_min"), "{}", e.message);
    assert!(i.set(vr("current"), Value::Real(1.0)).is_err());
    assert!(i.set(99, Value::Real(1.0)).is_err());
    i.set(vr("limits.fallback_current"), Value::Real(9.0)).unwrap();
    i.enter_initialization().unwrap();
    let e = i.exit_initialization().unwrap_err();
    assert!(e.message.contains("limits.fallback_current"), "{}", e.message);
}

#[test]
fn parameters_reach_the_controller() {
    let mut i = Instance::new(settings());
    i.set(vr("rel_velocity_source"), Value::Integer(1)).unwrap();
    i.set(vr("c_min"), Value::Real(900.0)).unwrap();
    assert_eq!(i.settings().rel_velocity_source, RelVelocitySource::Differentiator);
    assert_eq!(i.settings().c_min, 900.0);
    assert_eq!(i.get(vr("accel_estimator"), Kind::Integer).unwrap(), Value::Integer(1));
    i.set(vr("accel_estimator"), Value::Integer(0)).unwrap();
    assert_eq!(i.settings().accel_estimator, AccelEstimator::Complementary);
    i.enter_initialization().unwrap();
    i.exit_initialization().unwrap();
    let e = i.set(vr("c_min"), Value::Real(950.0)).unwrap_err();
    assert!(e.message.contains("fixed"), "{}", e.message);
}

#[test]
fn steps_must_follow_on() {
    let mut i = running(settings());
    assert!(i.do_step(0.0, 0.0).is_err());
    assert!(i.do_step(0.0, f64::NAN).is_err());
    assert!(i.do_step(0.5, 1e-3).is_err(), "a gap in time");
    assert!(i.do_step(0.0, 1e9).is_err(), "too many samples");
    i.do_step(0.0, 1e-3).unwrap();
    i.terminate().unwrap();
    assert!(i.do_step(1e-3, 1e-3).is_err());
}

#[test]
fn the_config_file_round_trips_exactly() {
    let s = settings();
    let file = ConfigFile::from_settings(&s);
    let back = ConfigFile::from_json(file.to_json().as_bytes()).unwrap();
    assert_eq!(back, file);
    assert_eq!(back.settings(), s);
    assert!(ConfigFile::from_json(b"{}").is_err());
    // The damper map is checked as it is read: a velocity grid that is not increasing is refused.
    let mut json: serde_json::Value = serde_json::from_str(&file.to_json()).unwrap();
    json["damper"]["velocities"][1] = json["damper"]["velocities"][0].clone();
    let err = ConfigFile::from_json(json.to_string().as_bytes()).unwrap_err();
    assert!(err.to_string().contains("config.json does not parse"), "{err}");
    // Every setting is in the file: dropping any one is an error naming it.
    for key in ["c_min", "accel_crossover_hz", "band_weights", "limits", "damper"] {
        let mut j: serde_json::Value = serde_json::from_str(&file.to_json()).unwrap();
        j.as_object_mut().unwrap().remove(key);
        let err = ConfigFile::from_json(j.to_string().as_bytes()).unwrap_err();
        assert!(err.to_string().contains(key), "{key}: {err}");
    }
    let other = file.to_json().replace("semiactive-fmu-config", "other");
    assert!(ConfigFile::from_json(other.as_bytes()).is_err());
}

#[test]
fn the_model_description_lists_every_variable() {
    let s = settings();
    let fmu = export_bytes(&s, b"not a library").unwrap();
    assert_eq!(&fmu[..4], b"PK\x03\x04");
    let xml = semiactive_fmu::model_description::model_description(
        &s,
        &semiactive_fmu::model_description::Description {
            guid: "{g}",
            model_name: "m",
            description: "d",
            stop_time: 1.0,
        },
    );
    for (k, v) in VARIABLES.iter().enumerate() {
        assert!(xml.contains(&format!(r#"name="{}" valueReference="{k}""#, v.name)), "{}", v.name);
    }
    let start = format!(r#"start="{:?}" unit="N.s/m""#, f64::from(s.c_min));
    assert!(xml.contains(&start), "c_min's start value {start}");
    let mut bad = s;
    bad.c_min = f32::NAN;
    assert!(export_bytes(&bad, b"x").is_err());
}
