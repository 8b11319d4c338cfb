//! The native module `semiactive._native`: thin PyO3 bindings over `semiactive-quartercar`.
//!
//! The pure-Python package `semiactive` re-exports everything here; see
//! `python/semiactive/_native.pyi` for the typed interface. Units are SI, frequencies in Hz.

mod args;
mod broadcast;
mod closed_loop;
mod comfort;
mod damping;
mod errors;
mod fmu;
mod frequency_response;
mod full_car;
mod full_car_loop;
mod half_car;
mod interrupt;
mod minimize;
mod noise;
mod policy_simulation;
mod repr;
mod road;
mod settings;
mod simulation;
mod state_space;
mod sweep;
mod tradeoffs;
mod variance;
mod vehicle;

use pyo3::prelude::*;

/// Native core of semiactive: quarter-car variances, gradients and frequency responses.
#[pymodule]
mod _native {
    use pyo3::prelude::*;
    use semiactive_quartercar::{Band, GRAVITY, Output, Road};

    #[pymodule_export]
    use crate::closed_loop::{PyDamper, loss_chain_run};
    #[pymodule_export]
    use crate::comfort::{comfort_class, weighted_accel_variance, weighted_accel_variance_grad};
    #[pymodule_export]
    use crate::damping::{
        PyDampingResult, PySchedule, optimize_band, optimize_schedule, paper_policy,
    };
    #[pymodule_export]
    use crate::errors::{
        BandError, BoundsError, DamperTableError, DampingError, FrequencyError,
        NumericalRangeError, ParameterError, SemiactiveError, SettingsError, ShapeError,
        SolverError, UnknownNameError,
    };
    #[pymodule_export]
    use crate::fmu::export_fmu;
    #[pymodule_export]
    use crate::frequency_response::frequency_response;
    #[pymodule_export]
    use crate::full_car::{
        PyFullCar, full_car_frequency_response, full_car_variances, full_car_variances_grad,
        full_car_weighted_seat_variance,
    };
    #[pymodule_export]
    use crate::full_car_loop::{full_car_closed_loop_run, full_car_schedule_run};
    #[pymodule_export]
    use crate::half_car::{
        PyHalfCar, half_car_frequency_response, half_car_variances, half_car_variances_grad,
        half_car_weighted_seat_variance, optimize_half_car_axles,
    };
    #[pymodule_export]
    use crate::minimize::sqp_minimize;
    #[pymodule_export]
    use crate::policy_simulation::simulate_policy_run;
    #[pymodule_export]
    use crate::road::PyRoad;
    #[pymodule_export]
    use crate::settings::PyDampingSettings;
    #[pymodule_export]
    use crate::simulation::simulate_run;
    #[pymodule_export]
    use crate::state_space::state_space;
    #[pymodule_export]
    use crate::sweep::{sweep_bands, sweep_schedules, variance_grid};
    #[pymodule_export]
    use crate::tradeoffs::{baselines, pareto_front};
    #[pymodule_export]
    use crate::variance::{variance, variance_grad, variances};
    #[pymodule_export]
    use crate::vehicle::PyQuarterCar;

    /// The unit of an output's value (its variance is in this unit squared): "m/s^2", "m/s",
    /// "m" or "-" (dimensionless). Raises UnknownNameError for an unknown output.
    #[pyfunction]
    fn output_unit(output: &str) -> PyResult<&'static str> {
        crate::args::output(output).map(Output::unit)
    }

    /// A frequency band checked and normalised: None (the full band) or a pair (f1_hz, f2_hz)
    /// in Hz with f2_hz None for infinity, returned as (f1_hz, f2_hz or None). Raises BandError
    /// for an invalid interval (0 <= f1 < f2 <= inf is required), TypeError for a non-pair.
    #[pyfunction]
    #[pyo3(signature = (band=None))]
    fn check_band(band: Option<&Bound<'_, PyAny>>) -> PyResult<(f64, Option<f64>)> {
        crate::args::band(band).map(crate::args::band_tuple)
    }

    #[pymodule_init]
    fn init(m: &Bound<'_, PyModule>) -> PyResult<()> {
        let names: Vec<&str> = Output::ALL.iter().map(|o| o.name()).collect();
        m.add("OUTPUTS", pyo3::types::PyTuple::new(m.py(), names)?)?;
        let bands: Vec<(f64, Option<f64>)> =
            Band::PAPER.iter().map(|b| crate::args::band_tuple(*b)).collect();
        m.add("PAPER_BANDS", pyo3::types::PyTuple::new(m.py(), bands)?)?;
        // the paper's Table 4 (defined once, in the controller crate), keyed by road name
        let table4 = pyo3::types::PyDict::new(m.py());
        for ((name, _), row) in Road::paper_roads().iter().zip(semiactive_design::PAPER_TABLE4) {
            let cells: Vec<(f64, f64)> = row.iter().map(|&[c1, c2]| (c1, c2)).collect();
            table4.set_item(*name, pyo3::types::PyTuple::new(m.py(), cells)?)?;
        }
        m.add("PAPER_TABLE4", table4)?;
        m.add("GRAVITY", GRAVITY)?;
        m.add("__version__", env!("CARGO_PKG_VERSION"))?;
        crate::errors::add_index_error(m)?;
        // load numpy's C API now, so that no later array creation imports it while a signal is
        // pending (which made a KeyboardInterrupt a PanicException)
        let _ = numpy::PyArray1::<f64>::zeros(m.py(), 0, false);
        Ok(())
    }
}
