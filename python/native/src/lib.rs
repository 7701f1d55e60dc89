//! `softfinger._native`: the softfinger physics core as a Python extension module. Every
//! computation is the core's own (scenario and sweep parsing, the closed loop, the general
//! model, the metrics, the column names and `runs.csv`); this crate only converts between
//! Python objects and the core's types, and releases the GIL while the core runs. The public
//! API with its docstrings is `softfinger/__init__.py`; `softfinger/_native.pyi` types this
//! module.
//!
//! This file holds the module's functions and its registration; the conversions from and to
//! Python are in `convert`, the exceptions in `errors`, the sweep plan class in `plan`, the model import in `hand_import`.

mod convert;
mod errors;
mod hand_import;
mod plan;
mod study;

use numpy::PyArray1;
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use pyo3::types::PyDict;
use softfinger::analysis;
use softfinger::general::HandDescription;
use softfinger::hand_run::HandRun;
use softfinger::metrics::{Metrics, METRIC_COLUMNS};
use softfinger::simulation::check_sample_count;
use softfinger::{ClosedLoop, ContactLaw, GammaMode, Sample};

use convert::{columns_dict, load_scenario, metrics_dict, named_values, Source};
use errors::{HandError, ModelImportError, ScenarioError, SoftfingerError, SweepError};
use plan::Plan;

/// Runs one scenario through the closed loop (unilateral contacts): dict with `name`,
/// `description`, `columns` (the CSV columns of `softfinger run`) and `metrics`.
#[pyfunction]
#[pyo3(signature = (scenario, t_stop=None))]
fn run<'py>(
    py: Python<'py>,
    scenario: &Bound<'py, PyAny>,
    t_stop: Option<f64>,
) -> PyResult<Bound<'py, PyDict>> {
    let source = Source::from_python(scenario)?;
    let scenario = load_scenario(&source)?;
    let origin = source.origin().display().to_string();
    let invalid = |what: String| ScenarioError::new_err(format!("{origin}: {what}"));
    let t_stop = match t_stop {
        Some(seconds) if !(seconds.is_finite() && seconds > 0.0) => {
            return Err(invalid(format!(
                "t_stop = {seconds} s: must be a finite time > 0"
            )))
        }
        Some(seconds) => seconds,
        None => scenario.t_stop,
    };
    let parameters = &scenario.parameters;
    check_sample_count(t_stop, parameters.controller.period).map_err(invalid)?;
    let closed_loop = ClosedLoop::new(parameters, ContactLaw::Unilateral)
        .map_err(|error| invalid(error.to_string()))?;
    let (samples, metrics) = py.detach(|| {
        let samples = closed_loop.run(t_stop);
        let metrics = Metrics::of(&samples, closed_loop.trajectory());
        (samples, metrics)
    });
    let names = Sample::column_names(parameters.finger_count());
    let result = PyDict::new(py);
    result.set_item("name", &scenario.name)?;
    result.set_item("description", &scenario.description)?;
    result.set_item(
        "columns",
        columns_dict(py, &names, samples.iter().map(Sample::values))?,
    )?;
    result.set_item("metrics", metrics_dict(py, &metrics)?)?;
    Ok(result)
}

/// The gamma mode named `name` (none, model, planned, delayed).
fn gamma_mode(name: &str) -> PyResult<GammaMode> {
    GammaMode::ALL
        .into_iter()
        .find(|mode| mode.name() == name)
        .ok_or_else(|| {
            PyValueError::new_err(format!(
                "`{name}` is not a gamma mode: none, model, planned or delayed"
            ))
        })
}

/// Runs a hand file through the general closed loop: dict with `name`, `gamma`, `columns`
/// (the CSV columns of `softfinger hand`) and `diverged_at` (s, or None).
#[pyfunction]
#[pyo3(signature = (hand, gamma=None, t_stop=None))]
fn hand<'py>(
    py: Python<'py>,
    hand: &Bound<'py, PyAny>,
    gamma: Option<&str>,
    t_stop: Option<f64>,
) -> PyResult<Bound<'py, PyDict>> {
    let source = Source::from_python(hand)?;
    let gamma = gamma.map(gamma_mode).transpose()?;
    if let Some(seconds) = t_stop.filter(|s| !(s.is_finite() && *s > 0.0)) {
        return Err(PyValueError::new_err(format!(
            "t_stop = {seconds} s: must be a finite time > 0"
        )));
    }
    let hand_error = |error: String| HandError::new_err(error);
    let run = py
        .detach(|| match &source {
            Source::File(path) => HandRun::load(path, gamma, t_stop),
            Source::Text { text, origin } => {
                let origin = origin.display().to_string();
                HandDescription::parse(text, &origin)
                    .map_err(Into::into)
                    .and_then(|description| HandRun::run(description, &origin, gamma, t_stop))
            }
        })
        .map_err(|error| hand_error(error.to_string()))?;
    let result = PyDict::new(py);
    result.set_item("name", &run.description.name)?;
    result.set_item("gamma", run.description.controller.gamma_mode.name())?;
    result.set_item(
        "columns",
        columns_dict(py, &run.column_names(), run.row_values())?,
    )?;
    result.set_item("diverged_at", run.diverged_at)?;
    Ok(result)
}

/// The linear analysis of a scenario for every gamma mode: dict mode name -> dict with
/// `coefficients` (continuous characteristic polynomial, highest power first; empty when the
/// mode has none), `roots`, `note`, `poles` (sampled-data, largest modulus first),
/// `spectral_radius` and `growth_rate` (1/s).
#[pyfunction]
fn analyse<'py>(py: Python<'py>, scenario: &Bound<'py, PyAny>) -> PyResult<Bound<'py, PyDict>> {
    let source = Source::from_python(scenario)?;
    let scenario = load_scenario(&source)?;
    let origin = source.origin().display().to_string();
    let parameters = &scenario.parameters;
    let analyses = py
        .detach(|| {
            GammaMode::ALL
                .into_iter()
                .map(|mode| {
                    analysis::sampled(parameters, mode)
                        .map(|sampled| (mode, analysis::continuous(parameters, mode), sampled))
                })
                .collect::<Result<Vec<_>, _>>()
        })
        .map_err(|error| ScenarioError::new_err(format!("{origin}: {error}")))?;
    let complex = |values: &[numpy::Complex64]| PyArray1::from_slice(py, values);
    let result = PyDict::new(py);
    for (mode, continuous, sampled) in analyses {
        let entry = PyDict::new(py);
        entry.set_item(
            "coefficients",
            PyArray1::from_slice(py, &continuous.coefficients),
        )?;
        entry.set_item("roots", complex(&continuous.roots))?;
        entry.set_item("note", continuous.note)?;
        entry.set_item("poles", complex(&sampled.poles))?;
        entry.set_item("spectral_radius", sampled.spectral_radius)?;
        entry.set_item("growth_rate", sampled.growth_rate)?;
        result.set_item(mode.name(), entry)?;
    }
    Ok(result)
}

/// A scenario's name, description, notes, t_stop (s), gamma mode (by name) and parameters by vocabulary name (see
/// `Parameters::named_values`).
#[pyfunction]
fn scenario<'py>(py: Python<'py>, scenario: &Bound<'py, PyAny>) -> PyResult<Bound<'py, PyDict>> {
    let scenario = load_scenario(&Source::from_python(scenario)?)?;
    let result = PyDict::new(py);
    result.set_item("name", &scenario.name)?;
    result.set_item("description", &scenario.description)?;
    result.set_item("notes", &scenario.notes)?;
    result.set_item("t_stop", scenario.t_stop)?;
    result.set_item(
        "gamma_mode",
        scenario.parameters.controller.gamma_mode.name(),
    )?;
    result.set_item("parameters", named_values(py, &scenario.parameters)?)?;
    Ok(result)
}

#[pymodule]
fn _native(module: &Bound<'_, PyModule>) -> PyResult<()> {
    let py = module.py();
    module.add_function(wrap_pyfunction!(run, module)?)?;
    module.add_function(wrap_pyfunction!(hand, module)?)?;
    module.add_function(wrap_pyfunction!(analyse, module)?)?;
    module.add_function(wrap_pyfunction!(scenario, module)?)?;
    module.add_function(wrap_pyfunction!(hand_import::import_hand, module)?)?;
    module.add_function(wrap_pyfunction!(hand_import::hand_kinematics, module)?)?;
    module.add_class::<Plan>()?;
    module.add("SoftfingerError", py.get_type::<SoftfingerError>())?;
    module.add("ScenarioError", py.get_type::<ScenarioError>())?;
    module.add("SweepError", py.get_type::<SweepError>())?;
    module.add("HandError", py.get_type::<HandError>())?;
    module.add("ModelImportError", py.get_type::<ModelImportError>())?;
    module.add(
        "METRIC_COLUMNS",
        METRIC_COLUMNS
            .iter()
            .map(|(name, _)| *name)
            .collect::<Vec<_>>(),
    )?;
    module.add(
        "METRIC_UNITS",
        METRIC_COLUMNS
            .iter()
            .map(|(_, unit)| *unit)
            .collect::<Vec<_>>(),
    )?;
    module.add("PAPER_CASES", softfinger::scenario::PAPER_CASES.to_vec())?;
    Ok(())
}
