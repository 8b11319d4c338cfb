//! The FMU's variables: one table, [`VARIABLES`], that the model description is generated from
//! and that the instance reads and writes through. A variable's value reference is its index.
//!
//! Inputs are mapped onto the controller's `Measurement` by [`measurement`], the one place that
//! knows how; a further sensor is a field of [`Inputs`], a row here and a line there. The body
//! accelerometer is an input with a validity flag (`body_accel_valid`, default false): a car
//! without one leaves the flag unset, a car whose accelerometer drops out clears it, and the
//! controller falls back to the relative displacement alone.

use semiactive_controller::{AccelEstimator, Flags, Measurement, Output, RelVelocitySource};

use crate::FmuSettings;

/// The FMI base type of a variable.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Kind {
    /// `fmi2Real` (`f64`).
    Real,
    /// `fmi2Integer` (`i32`).
    Integer,
    /// `fmi2Boolean`.
    Boolean,
}

/// FMI causality.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Causality {
    /// Set by the importer before each `doStep`.
    Input,
    /// Computed by the FMU.
    Output,
    /// Set by the importer before initialisation ends.
    Parameter,
    /// Internal value the importer may read.
    Local,
}

/// FMI variability.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Variability {
    /// Never changes.
    Constant,
    /// Fixed after initialisation.
    Fixed,
    /// Changes only at the controller's samples.
    Discrete,
    /// May change at any time.
    Continuous,
}

/// A value of any of the FMU's types.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Value {
    /// A real.
    Real(f64),
    /// An integer.
    Integer(i32),
    /// A boolean.
    Boolean(bool),
}

/// The sensor signals as set by the importer (kept at full `f64`; rounded to the controller's
/// `f32` at each sample).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Inputs {
    /// Relative displacement `zs - zu` `m`.
    pub rel_displacement: f64,
    /// Vehicle speed `m/s`.
    pub speed: f64,
    /// Body (sprung-mass) vertical acceleration `m/s^2`, used when `body_accel_valid`.
    pub body_accel: f64,
    /// Whether `body_accel` carries a measurement.
    pub body_accel_valid: bool,
}

/// The controller's measurement from the inputs and the sample's timestamp `us`.
pub fn measurement(inputs: &Inputs, timestamp_us: u32) -> Measurement {
    Measurement {
        rel_displacement: inputs.rel_displacement as f32,
        speed: inputs.speed as f32,
        timestamp_us,
        body_accel: inputs.body_accel_valid.then_some(inputs.body_accel as f32),
    }
}

/// How the instance reaches a variable's value.
#[derive(Debug, Clone, Copy)]
pub(crate) enum Access {
    /// A real input: where it is stored.
    Input(fn(&mut Inputs) -> &mut f64),
    /// A boolean input: where it is stored.
    BooleanInput(fn(&mut Inputs) -> &mut bool),
    /// An output: read from the last controller output.
    Output(fn(&Output) -> Value),
    /// A parameter: read from and written into the settings; the setter refuses values of
    /// the wrong shape (ranges are checked by the controller at the end of initialisation).
    Parameter(fn(&FmuSettings) -> Value, fn(&mut FmuSettings, Value) -> Result<(), String>),
    /// A constant of the configuration.
    Constant(fn(&FmuSettings) -> Value),
}

/// One variable of the FMU.
#[derive(Debug, Clone, Copy)]
pub struct Variable {
    /// Its name in the model description.
    pub name: &'static str,
    /// Its base type.
    pub kind: Kind,
    /// Its causality.
    pub causality: Causality,
    /// Its variability.
    pub variability: Variability,
    /// Its unit, if it has one (defined in the model description's `UnitDefinitions`).
    pub unit: Option<&'static str>,
    /// What it is.
    pub description: &'static str,
    pub(crate) access: Access,
}

impl Variable {
    /// The value in `settings` of a parameter or constant; `None` for inputs and outputs.
    pub fn setting(&self, settings: &FmuSettings) -> Option<Value> {
        match self.access {
            Access::Parameter(get, _) | Access::Constant(get) => Some(get(settings)),
            Access::Input(_) | Access::BooleanInput(_) | Access::Output(_) => None,
        }
    }
}

const fn input(
    name: &'static str,
    unit: &'static str,
    description: &'static str,
    at: fn(&mut Inputs) -> &mut f64,
) -> Variable {
    Variable {
        name,
        kind: Kind::Real,
        causality: Causality::Input,
        variability: Variability::Continuous,
        unit: Some(unit),
        description,
        access: Access::Input(at),
    }
}

const fn output(
    name: &'static str,
    kind: Kind,
    unit: Option<&'static str>,
    description: &'static str,
    get: fn(&Output) -> Value,
) -> Variable {
    Variable {
        name,
        kind,
        causality: Causality::Output,
        variability: Variability::Discrete,
        unit,
        description,
        access: Access::Output(get),
    }
}

const fn real_parameter(
    name: &'static str,
    unit: &'static str,
    description: &'static str,
    get: fn(&FmuSettings) -> Value,
    set: fn(&mut FmuSettings, Value) -> Result<(), String>,
) -> Variable {
    Variable {
        name,
        kind: Kind::Real,
        causality: Causality::Parameter,
        variability: Variability::Fixed,
        unit: Some(unit),
        description,
        access: Access::Parameter(get, set),
    }
}

fn real(v: f32) -> Value {
    Value::Real(f64::from(v))
}

/// The `f32` a real parameter value becomes (a value beyond `f32`'s range becomes infinite,
/// which the controller's check refuses by name).
fn to_f32(v: Value) -> Result<f32, String> {
    match v {
        Value::Real(x) => Ok(x as f32),
        _ => Err("expects a Real".to_owned()),
    }
}

/// Generates a real parameter row over a settings field path.
macro_rules! real_param {
    ($name:literal, $unit:literal, $desc:literal, $($field:ident).+) => {
        real_parameter(
            $name,
            $unit,
            $desc,
            |s| real(s.$($field).+),
            |s, v| {
                s.$($field).+ = to_f32(v)?;
                Ok(())
            },
        )
    };
}

fn flag(o: &Output, bits: u16) -> Value {
    Value::Boolean(o.flags.0 & bits != 0)
}

/// Every variable of the FMU; the value reference of `VARIABLES[i]` is `i`.
pub static VARIABLES: [Variable; 35] = [
    input(
        "rel_displacement",
        "m",
        "Measured relative displacement zs - zu from the static equilibrium (positive: extension)",
        |i| &mut i.rel_displacement,
    ),
    input("speed", "m/s", "Vehicle speed", |i| &mut i.speed),
    output("current", Kind::Real, Some("A"), "Coil current command", |o| real(o.current)),
    output("duty", Kind::Real, Some("1"), "PWM duty ratio of the coil driver, in [0, 1]", |o| {
        real(o.duty)
    }),
    output(
        "force",
        Kind::Real,
        Some("N"),
        "Damper force command: the damper map's force at the commanded current and the estimated relative velocity (positive: resisting extension)",
        |o| real(o.force),
    ),
    output(
        "road_class",
        Kind::Integer,
        None,
        "Estimated road class (row of the schedule, 0 = smoothest)",
        |o| Value::Integer(i32::from(o.road)),
    ),
    output(
        "band",
        Kind::Integer,
        None,
        "Estimated excitation band (column of the schedule, 0 = lowest)",
        |o| Value::Integer(i32::from(o.band)),
    ),
    output(
        "c1",
        Kind::Real,
        Some("N.s/m"),
        "Damping coefficient in use on the relative velocity",
        |o| real(o.c1),
    ),
    output(
        "c2",
        Kind::Real,
        Some("N.s/m"),
        "Damping coefficient in use on the body velocity",
        |o| real(o.c2),
    ),
    output("rel_velocity", Kind::Real, Some("m/s"), "Estimated relative velocity zs' - zu'", |o| {
        real(o.rel_velocity)
    }),
    output("body_velocity", Kind::Real, Some("m/s"), "Estimated body velocity zs'", |o| {
        real(o.body_velocity)
    }),
    output(
        "flags",
        Kind::Integer,
        None,
        "Status bits: 1 non-finite input, 2 input out of range, 4 stale sample, 8 fail-safe, 16 passive branch, 32 clipped, 64 rate-limited, 128 infeasible cell, 256 low speed, 512 road changed, 1024 band changed, 2048 ADD region",
        |o| Value::Integer(i32::from(o.flags.0)),
    ),
    output(
        "fail_safe",
        Kind::Boolean,
        None,
        "The fail-safe fallback (fixed current) is in force",
        |o| flag(o, Flags::FAIL_SAFE),
    ),
    output(
        "sensor_fault",
        Kind::Boolean,
        None,
        "The last sample was faulty (non-finite, out of range or stale)",
        |o| flag(o, Flags::NON_FINITE | Flags::OUT_OF_RANGE | Flags::STALE),
    ),
    real_param!("c_min", "N.s/m", "Least damping of eq. (6)", c_min),
    real_param!("damping_rate", "N.s/m/s", "Largest rate of change of c1 and c2", damping_rate),
    real_param!(
        "velocity_cutoff_hz",
        "Hz",
        "Low-pass corner of the relative-velocity differentiator",
        velocity_cutoff_hz
    ),
    real_param!("road_hysteresis", "1", "Road-class hysteresis in log-RMS units", road_hysteresis),
    real_param!("road_dwell_s", "s", "Road-class minimum dwell", road_dwell_s),
    real_param!(
        "min_classify_speed",
        "m/s",
        "Speed below which the road class is held",
        min_classify_speed
    ),
    real_param!("band_hysteresis", "1", "Relative band hysteresis", band_hysteresis),
    real_param!("band_dwell_s", "s", "Band minimum dwell", band_dwell_s),
    real_param!(
        "limits.fallback_current",
        "A",
        "Coil current of the fail-safe fallback",
        limits.fallback_current
    ),
    real_param!(
        "limits.max_rel_displacement",
        "m",
        "Largest plausible |zs - zu|",
        limits.max_rel_displacement
    ),
    real_param!("limits.max_speed", "m/s", "Largest plausible speed", limits.max_speed),
    Variable {
        name: "rel_velocity_source",
        kind: Kind::Integer,
        causality: Causality::Parameter,
        variability: Variability::Fixed,
        unit: None,
        description: "Relative-velocity estimate of the force law: 0 Kalman filter, 1 filtered differentiator",
        access: Access::Parameter(
            |s| {
                Value::Integer(match s.rel_velocity_source {
                    RelVelocitySource::Kalman => 0,
                    RelVelocitySource::Differentiator => 1,
                })
            },
            |s, v| {
                s.rel_velocity_source = match v {
                    Value::Integer(0) => RelVelocitySource::Kalman,
                    Value::Integer(1) => RelVelocitySource::Differentiator,
                    Value::Integer(n) => {
                        return Err(format!("must be 0 (Kalman) or 1 (differentiator), got {n}"));
                    }
                    _ => return Err("expects an Integer".to_owned()),
                };
                Ok(())
            },
        ),
    },
    Variable {
        name: "sample_rate_hz",
        kind: Kind::Real,
        causality: Causality::Local,
        variability: Variability::Constant,
        unit: Some("Hz"),
        description: "Controller sample rate (baked in with the Kalman filter designed for it)",
        access: Access::Constant(|s| real(s.sample_rate_hz)),
    },
    // After the first 27 so that value references of earlier exports stay valid.
    input(
        "body_accel",
        "m/s2",
        "Measured body (sprung-mass) vertical acceleration, positive up; gravity and a slow offset may remain (used when body_accel_valid)",
        |i| &mut i.body_accel,
    ),
    Variable {
        name: "body_accel_valid",
        kind: Kind::Boolean,
        causality: Causality::Input,
        variability: Variability::Discrete,
        unit: None,
        description: "body_accel carries a measurement (false: no accelerometer or a dropout; the body velocity then comes from the relative displacement alone)",
        access: Access::BooleanInput(|i| &mut i.body_accel_valid),
    },
    real_param!(
        "accel_crossover_hz",
        "Hz",
        "Crossover of the body accelerometer's fusion with the Kalman estimate",
        accel_crossover_hz
    ),
    real_param!(
        "accel_damping",
        "1",
        "Damping ratio of the accelerometer fusion's error dynamics",
        accel_damping
    ),
    Variable {
        name: "accel_estimator",
        kind: Kind::Integer,
        causality: Causality::Parameter,
        variability: Variability::Fixed,
        unit: None,
        description: "Body-velocity estimate with the accelerometer: 0 complementary filter (accel_crossover_hz, accel_damping), 1 inertial Kalman filter with bias state (needs the configuration's inertial table)",
        access: Access::Parameter(
            |s| {
                Value::Integer(match s.accel_estimator {
                    AccelEstimator::Complementary => 0,
                    AccelEstimator::Inertial => 1,
                })
            },
            |s, v| {
                s.accel_estimator = match v {
                    Value::Integer(0) => AccelEstimator::Complementary,
                    Value::Integer(1) => AccelEstimator::Inertial,
                    Value::Integer(n) => {
                        return Err(format!("must be 0 (complementary) or 1 (inertial), got {n}"));
                    }
                    _ => return Err("expects an Integer".to_owned()),
                };
                Ok(())
            },
        ),
    },
    real_param!(
        "add_crossover_hz",
        "Hz",
        "Crossover of the mixed skyhook-ADD law: with the accelerometer, where zs''^2 > (2 pi f)^2 zs'^2 the damper is hard if zs'' v_rel > 0, else soft (0: the scheduled law alone)",
        add_crossover_hz
    ),
    real_param!(
        "add_damping",
        "N.s/m",
        "Hard viscous slope of the ADD region (the damper's equivalent hardest slope)",
        add_damping
    ),
    real_param!(
        "command_smoothing_s",
        "s",
        "Time constant of the low-pass on the current command (0: none; for a damper faster than 5 ms, 5 ms minus its response time keeps the ADD law from chattering)",
        command_smoothing_s
    ),
];

/// The units of [`VARIABLES`] with their SI base-unit exponents `(kg, m, s, A)`.
pub const UNITS: [(&str, [i8; 4]); 10] = [
    ("m", [0, 1, 0, 0]),
    ("m/s", [0, 1, -1, 0]),
    ("m/s2", [0, 1, -2, 0]),
    ("A", [0, 0, 0, 1]),
    ("N", [1, 1, -2, 0]),
    ("N.s/m", [1, 0, -1, 0]),
    ("N.s/m/s", [1, 0, -2, 0]),
    ("Hz", [0, 0, -1, 0]),
    ("s", [0, 0, 1, 0]),
    ("1", [0, 0, 0, 0]),
];

/// The value reference of the variable called `name`.
pub fn value_reference(name: &str) -> Option<u32> {
    VARIABLES.iter().position(|v| v.name == name).and_then(|i| u32::try_from(i).ok())
}

/// The variable with value reference `vr`.
pub fn variable(vr: u32) -> Option<&'static Variable> {
    usize::try_from(vr).ok().and_then(|i| VARIABLES.get(i))
}
