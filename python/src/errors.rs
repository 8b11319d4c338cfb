//! The Python exception classes of the package, and the one mapping from the Rust error enums.
//!
//! Bad input raises a subclass of [`SemiactiveError`], itself a subclass of Python's
//! `ValueError`, so `except ValueError` catches it; each message names the bad field. A numerical
//! breakdown of a solver (not bad input) raises [`SolverError`], a `RuntimeError`.

use pyo3::create_exception;
use pyo3::exceptions::{PyRuntimeError, PyValueError};
use pyo3::prelude::*;
use semiactive_design::controller_design::DesignError;
use semiactive_design::{DampingError as RustDampingError, SweepError};
use semiactive_optimizer::sqp::{SettingsError as SqpSettingsError, SolveError};
use semiactive_quartercar::ModelError;
use semiactive_quartercar::simulation::SimulationError;

create_exception!(
    semiactive._native,
    SemiactiveError,
    PyValueError,
    "Bad input to a semiactive function (a ValueError); the message names the bad field."
);
create_exception!(
    semiactive._native,
    ParameterError,
    SemiactiveError,
    "A physical parameter (ms, mu, k, kt, rattle_space, a, sigma, speed, cutoff) is not a \
     positive finite number."
);
create_exception!(
    semiactive._native,
    DampingError,
    SemiactiveError,
    "A damping coefficient c1 or c2 [Ns/m] is negative or not finite, or both are zero \
     (undamped car: infinite variances)."
);
create_exception!(
    semiactive._native,
    BandError,
    SemiactiveError,
    "A frequency band is not a valid pair (f1_hz, f2_hz) with 0 <= f1 < f2 <= inf (f2 None = inf)."
);
create_exception!(
    semiactive._native,
    FrequencyError,
    SemiactiveError,
    "A frequency [Hz] at which a response is requested is negative or not finite."
);
create_exception!(
    semiactive._native,
    UnknownNameError,
    SemiactiveError,
    "An unknown name of an output, a road preset or an ISO 8608 class; the message lists the \
     accepted names."
);
create_exception!(
    semiactive._native,
    ShapeError,
    SemiactiveError,
    "Array arguments (speed, c1, c2) whose shapes do not broadcast together."
);
create_exception!(
    semiactive._native,
    NumericalRangeError,
    SemiactiveError,
    "Valid but extreme parameters for which the closed form does not stay finite in double \
     precision (e.g. a tyre stiffness of 1e100 N/m): reported instead of returning NaN or inf."
);
create_exception!(
    semiactive._native,
    BoundsError,
    SemiactiveError,
    "Invalid bounds of an optimisation: NaN, a lower bound of +inf, an upper bound of -inf, or a \
     lower bound above its upper bound."
);
create_exception!(
    semiactive._native,
    SettingsError,
    SemiactiveError,
    "An invalid solver or optimisation setting (tol, maxiter, c_max, ...); the message names it."
);
create_exception!(
    semiactive._native,
    DamperTableError,
    SemiactiveError,
    "A damper table (CSV text or arrays) that breaks a rule: the message names its row and column."
);
create_exception!(
    semiactive._native,
    SolverError,
    PyRuntimeError,
    "A numerical breakdown of a solver (not bad input)."
);

/// The Python exception for a [`ModelError`], with the Rust message followed by `context`
/// (e.g. the position of the bad element in a batch; empty for none).
///
/// This is the only place where quarter-car errors become Python exceptions.
pub fn model_error_with(err: &ModelError, context: &str) -> PyErr {
    model_error_message(err, format!("{err}{context}"))
}

/// The exception class of a [`ModelError`], with the message `msg`.
fn model_error_message(err: &ModelError, msg: String) -> PyErr {
    match err {
        ModelError::NonPositiveParameter { .. } => ParameterError::new_err(msg),
        ModelError::InvalidDamping { .. } | ModelError::Undamped => DampingError::new_err(msg),
        ModelError::InvalidBand { .. } => BandError::new_err(msg),
        ModelError::InvalidFrequency { .. } => FrequencyError::new_err(msg),
        ModelError::UnknownName { .. } => UnknownNameError::new_err(msg),
        ModelError::InvalidOutputs { .. } => ShapeError::new_err(msg),
        ModelError::NumericalRange { .. } | ModelError::InaccurateBand { .. } => {
            NumericalRangeError::new_err(msg)
        }
        // Neither can come from valid Python input; both still describe the input, not a bug in
        // a solver, so they are the base ValueError class.
        ModelError::InvalidPolynomial { .. } | ModelError::Unstable { .. } => {
            SemiactiveError::new_err(msg)
        }
    }
}

/// Checks the coefficients of a time-domain run: each finite and `>= 0` `Ns/m`. Both zero is
/// allowed here (a simulated undamped car stays finite), unlike `Damping::new` for variances.
pub fn check_coefficients(c1: f64, c2: f64) -> PyResult<()> {
    for (field, value) in [("c1", c1), ("c2", c2)] {
        if !(value.is_finite() && value >= 0.0) {
            return Err(DampingError::new_err(format!(
                "damping coefficient {field} must be finite and >= 0 Ns/m, got {value}"
            )));
        }
    }
    Ok(())
}

/// The Python exception for a [`ModelError`] (see [`model_error_with`]).
pub fn model_error(err: ModelError) -> PyErr {
    model_error_with(&err, "")
}

/// The Python exception for an SQP [`SolveError`]; an aborted solve re-raises the callback's
/// own exception unchanged.
pub fn solve_error(err: SolveError<PyErr>) -> PyErr {
    match err {
        SolveError::Aborted(e) => e,
        SolveError::Dimension { .. } | SolveError::NoVariables => {
            ShapeError::new_err(err.to_string())
        }
        SolveError::NonFiniteStart { .. } => ParameterError::new_err(err.to_string()),
        SolveError::InvalidBound { .. } | SolveError::InvertedBounds { .. } => {
            BoundsError::new_err(err.to_string())
        }
    }
}

/// The Python exception for invalid SQP settings.
pub fn sqp_settings_error(err: SqpSettingsError) -> PyErr {
    SettingsError::new_err(err.to_string())
}

/// The Python exception for a damping-optimisation error.
pub fn damping_error(err: RustDampingError) -> PyErr {
    let msg = err.to_string();
    damping_error_with(&err, msg)
}

/// The exception class of a damping-optimisation error, with the message `msg`.
fn damping_error_with(err: &RustDampingError, msg: String) -> PyErr {
    match err {
        RustDampingError::Model(m) => model_error_message(m, msg),
        RustDampingError::InvalidSetting { .. }
        | RustDampingError::UnknownSetting { .. }
        | RustDampingError::SettingValue { .. }
        | RustDampingError::Sqp(_) => SettingsError::new_err(msg),
        RustDampingError::Interrupted => pyo3::exceptions::PyKeyboardInterrupt::new_err(msg),
        RustDampingError::UnknownName { .. } => UnknownNameError::new_err(msg),
        RustDampingError::Shape(_) => ShapeError::new_err(msg),
        RustDampingError::Solver(_) => SolverError::new_err(msg),
        RustDampingError::DegenerateBand { .. } => BandError::new_err(msg),
    }
}

/// The Python exception for a sweep error: the class of the underlying damping or model error,
/// the message naming the bad item ("sweep design point 3: speed ..."); a thread pool the
/// operating system refused is a SolverError (a RuntimeError).
pub fn sweep_error(err: SweepError) -> PyErr {
    let msg = err.to_string();
    match &err {
        SweepError::Item { source, .. } => damping_error_with(source, msg),
        SweepError::Damping(source) => damping_error_with(source, msg),
        SweepError::ThreadPool(_) => SolverError::new_err(msg),
    }
}

/// The Python exception for a simulation error.
pub fn simulation_error(err: SimulationError) -> PyErr {
    let msg = err.to_string();
    match err {
        SimulationError::NonPositive { .. } | SimulationError::Negative { .. } => {
            ParameterError::new_err(msg)
        }
        SimulationError::EmptyProfile => ShapeError::new_err(msg),
        SimulationError::IncommensurateRate { .. } | SimulationError::TooLong { .. } => {
            SettingsError::new_err(msg)
        }
        SimulationError::NonFiniteForce { .. } | SimulationError::Diverged { .. } => {
            SolverError::new_err(msg)
        }
        SimulationError::NoSamples { .. } | SimulationError::AboveNyquist { .. } => {
            SettingsError::new_err(msg)
        }
        SimulationError::Interrupted => pyo3::exceptions::PyKeyboardInterrupt::new_err(msg),
        #[allow(unreachable_patterns)]
        _ => SemiactiveError::new_err(msg),
    }
}

/// The Python exception for an error of the controller's offline design.
pub fn design_error(err: DesignError) -> PyErr {
    match err {
        DesignError::Model(m) => model_error(m),
        DesignError::Simulation(s) => simulation_error(s),
        DesignError::KalmanNotConverged { .. } => SolverError::new_err(err.to_string()),
        _ => SettingsError::new_err(err.to_string()),
    }
}

/// Name of the exception class for an index out of range: a subclass of both
/// [`SemiactiveError`] (so of `ValueError`) and Python's `IndexError`, created when the module
/// initialises (`create_exception!` takes one base only).
pub const INDEX_ERROR_NAME: &str = "IndexOutOfRangeError";

/// Creates the [`INDEX_ERROR_NAME`] class and adds it to the module `m`.
pub fn add_index_error(m: &Bound<'_, PyModule>) -> PyResult<()> {
    let py = m.py();
    let bases = pyo3::types::PyTuple::new(
        py,
        [
            py.get_type::<SemiactiveError>().into_any(),
            py.get_type::<pyo3::exceptions::PyIndexError>().into_any(),
        ],
    )?;
    let dict = pyo3::types::PyDict::new(py);
    dict.set_item("__module__", "semiactive._native")?;
    dict.set_item(
        "__doc__",
        "An index (a schedule's road or band index) out of range: a SemiactiveError (so a \
         ValueError) and an IndexError.",
    )?;
    let cls = py.import("builtins")?.getattr("type")?.call1((INDEX_ERROR_NAME, bases, dict))?;
    m.add(INDEX_ERROR_NAME, cls)
}

/// The [`INDEX_ERROR_NAME`] exception with message `msg`.
pub fn index_error(py: Python<'_>, msg: String) -> PyErr {
    let made = py
        .import("semiactive._native")
        .and_then(|m| m.getattr(INDEX_ERROR_NAME))
        .and_then(|cls| cls.call1((msg.clone(),)));
    match made {
        Ok(value) => PyErr::from_value(value),
        Err(_) => pyo3::exceptions::PyIndexError::new_err(msg),
    }
}
