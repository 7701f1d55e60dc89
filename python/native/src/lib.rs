//! `softfinger._native`: the softfinger physics core as a Python extension module. Every
//! computation is the core's own (scenario and sweep parsing, the closed loop, the general
//! model, the metrics, the column names and `runs.csv`); this crate only converts between
//! Python objects and the core's types, and releases the GIL while the core runs. The public
//! API with its docstrings is `softfinger/__init__.py`; `softfinger/_native.pyi` types this
//! module.

use std::path::{Path, PathBuf};

use numpy::ndarray::Array2;
use numpy::{IntoPyArray, PyArray1, PyArray2, PyReadonlyArray1, PyReadonlyArray2};
use pyo3::create_exception;
use pyo3::exceptions::{PyException, PyTypeError, PyValueError};
use pyo3::prelude::*;
use pyo3::types::{PyBool, PyDict, PyFloat, PyInt, PyList, PyString, PyTuple};
use softfinger::analysis;
use softfinger::general::HandDescription;
use softfinger::hand_run::HandRun;
use softfinger::metrics::{Metrics, METRIC_COLUMNS};
use softfinger::simulation::check_sample_count;
use softfinger::sweep::{RunResult, Sweep, SweepError as CoreSweepError};
use softfinger::{ClosedLoop, ContactLaw, GammaMode, Sample, Scenario};

create_exception!(
    _native,
    SoftfingerError,
    PyException,
    "Base of every error of the softfinger core; the message names the file, key and line."
);
create_exception!(
    _native,
    ScenarioError,
    SoftfingerError,
    "A scenario that cannot be used: unknown key, wrong type, missing field, non-physical value."
);
create_exception!(
    _native,
    SweepError,
    SoftfingerError,
    "A sweep file or plan that cannot be used, or a run of it that failed."
);
create_exception!(
    _native,
    HandError,
    SoftfingerError,
    "A hand file that cannot be used or run."
);

/// Where a scenario, sweep or hand file comes from.
enum Source {
    /// A file to read.
    File(PathBuf),
    /// TOML text; `origin` names it in the messages (`<string>`, `<dict>`).
    Text { text: String, origin: PathBuf },
}

impl Source {
    /// A path (str or os.PathLike), TOML text (a str with a newline or `=`), or a dict with the
    /// file's keys, written as TOML so that the core's parser checks it.
    fn from_python(object: &Bound<'_, PyAny>) -> PyResult<Source> {
        if let Ok(dict) = object.cast::<PyDict>() {
            let table = toml_table(dict, "")?;
            let text = toml::to_string(&table)
                .map_err(|error| PyValueError::new_err(format!("<dict>: {error}")))?;
            return Ok(Source::Text {
                text,
                origin: PathBuf::from("<dict>"),
            });
        }
        if let Ok(text) = object.cast::<PyString>() {
            let text: String = text.extract()?;
            if text.contains('\n') || text.contains('=') {
                return Ok(Source::Text {
                    text,
                    origin: PathBuf::from("<string>"),
                });
            }
        }
        object.extract::<PathBuf>().map(Source::File).map_err(|_| {
            PyTypeError::new_err(format!(
                "expected a path, TOML text or a dict, not {}",
                type_name(object)
            ))
        })
    }

    /// The origin used in messages.
    fn origin(&self) -> &Path {
        match self {
            Source::File(path) => path,
            Source::Text { origin, .. } => origin,
        }
    }
}

fn type_name(object: &Bound<'_, PyAny>) -> String {
    object
        .get_type()
        .name()
        .map_or_else(|_| "an unknown type".into(), |name| name.to_string())
}

/// A Python dict as a TOML table; `prefix` is the dotted key of the dict, for messages.
fn toml_table(dict: &Bound<'_, PyDict>, prefix: &str) -> PyResult<toml::Table> {
    let mut table = toml::Table::new();
    for (key, value) in dict.iter() {
        let key: String = key.extract().map_err(|_| {
            PyTypeError::new_err(format!("<dict>: key {key} of `{prefix}` is not a string"))
        })?;
        let path = if prefix.is_empty() {
            key.clone()
        } else {
            format!("{prefix}.{key}")
        };
        table.insert(key, toml_value(&value, &path)?);
    }
    Ok(table)
}

/// A Python value as a TOML value (bool, int, float, str, list or tuple, dict; numpy scalars
/// through float()).
fn toml_value(value: &Bound<'_, PyAny>, key: &str) -> PyResult<toml::Value> {
    Ok(if let Ok(dict) = value.cast::<PyDict>() {
        toml::Value::Table(toml_table(dict, key)?)
    } else if value.is_instance_of::<PyBool>() {
        toml::Value::Boolean(value.extract()?)
    } else if value.is_instance_of::<PyInt>() {
        toml::Value::Integer(value.extract()?)
    } else if let Ok(text) = value.cast::<PyString>() {
        toml::Value::String(text.extract()?)
    } else if value.is_instance_of::<PyList>() || value.is_instance_of::<PyTuple>() {
        let items = value
            .try_iter()?
            .enumerate()
            .map(|(index, item)| toml_value(&item?, &format!("{key}[{index}]")))
            .collect::<PyResult<Vec<_>>>()?;
        toml::Value::Array(items)
    } else if value.is_instance_of::<PyFloat>() || value.hasattr("__float__")? {
        toml::Value::Float(value.call_method0("__float__")?.extract()?)
    } else {
        return Err(PyTypeError::new_err(format!(
            "<dict>: `{key}`: {} is not a TOML value (bool, int, float, str, list, dict)",
            type_name(value)
        )));
    })
}

/// Reads and validates a scenario.
fn load_scenario(source: &Source) -> PyResult<Scenario> {
    match source {
        Source::File(path) => Scenario::load(path),
        Source::Text { text, origin } => Scenario::parse(text, origin),
    }
    .map_err(|error| ScenarioError::new_err(error.to_string()))
}

/// Column name -> numpy array, in column order.
fn columns_dict<'py>(
    py: Python<'py>,
    names: &[String],
    rows: impl Iterator<Item = Vec<f64>>,
) -> PyResult<Bound<'py, PyDict>> {
    let mut columns: Vec<Vec<f64>> = vec![Vec::new(); names.len()];
    for row in rows {
        for (column, value) in columns.iter_mut().zip(row) {
            column.push(value);
        }
    }
    let dict = PyDict::new(py);
    for (name, column) in names.iter().zip(columns) {
        dict.set_item(name, PyArray1::from_vec(py, column))?;
    }
    Ok(dict)
}

/// The metrics as a dict by [`METRIC_COLUMNS`] name; `contact_lost_at` is None when contact
/// was never lost.
fn metrics_dict<'py>(py: Python<'py>, metrics: &Metrics) -> PyResult<Bound<'py, PyDict>> {
    let dict = PyDict::new(py);
    for ((name, _), value) in METRIC_COLUMNS.iter().zip(metrics.values()) {
        dict.set_item(name, value)?;
    }
    Ok(dict)
}

/// The metrics as numbers in [`METRIC_COLUMNS`] order, NaN for a contact never lost.
fn metric_numbers(metrics: &Metrics) -> [f64; 9] {
    metrics.values().map(|value| value.unwrap_or(f64::NAN))
}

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

fn named_values<'py>(
    py: Python<'py>,
    parameters: &softfinger::Parameters,
) -> PyResult<Bound<'py, PyDict>> {
    let dict = PyDict::new(py);
    for (name, value) in parameters.named_values() {
        dict.set_item(name, value)?;
    }
    Ok(dict)
}

fn sweep_error(error: CoreSweepError) -> PyErr {
    SweepError::new_err(error.to_string())
}

/// An expanded sweep: the base scenario and the axis values of every run (or of a chunk of
/// consecutive runs, see `chunk`). It pickles with its base scenario's text, so a chunk can be
/// sent to a worker that has none of the files.
#[pyclass(module = "softfinger._native", frozen)]
struct Plan {
    sweep: Sweep,
    /// The base scenario's TOML text.
    base_text: String,
    /// Index of this plan's first run in the whole sweep.
    first_run: usize,
}

impl Plan {
    /// The runs `start..stop` of this plan's sweep, or an IndexError naming the bounds.
    fn check_range(&self, start: usize, stop: usize) -> PyResult<()> {
        if start > stop || stop > self.sweep.runs.len() {
            return Err(pyo3::exceptions::PyIndexError::new_err(format!(
                "runs {start}..{stop} are not within the plan's {} runs",
                self.sweep.runs.len()
            )));
        }
        Ok(())
    }

    /// A SweepError of run `index` (of this plan) numbered as in the whole sweep.
    fn run_error(&self, error: CoreSweepError) -> PyErr {
        match error {
            CoreSweepError::Run {
                path,
                run,
                assignment,
                source,
            } => sweep_error(CoreSweepError::Run {
                path,
                run: run + self.first_run,
                assignment,
                source,
            }),
            other => sweep_error(other),
        }
    }
}

#[pymethods]
impl Plan {
    /// Expands a sweep file (path, TOML text or dict; a relative `base` is relative to the
    /// file's directory, or to the working directory for text and dicts).
    #[new]
    fn new(py: Python<'_>, sweep: &Bound<'_, PyAny>) -> PyResult<Plan> {
        let source = Source::from_python(sweep)?;
        let sweep = py
            .detach(|| match &source {
                Source::File(path) => Sweep::load(path),
                Source::Text { text, origin } => Sweep::parse(text, origin),
            })
            .map_err(sweep_error)?;
        let base_text = std::fs::read_to_string(&sweep.base_path).map_err(|error| {
            SweepError::new_err(format!(
                "cannot read scenario {}: {error}",
                sweep.base_path.display()
            ))
        })?;
        Ok(Plan {
            sweep,
            base_text,
            first_run: 0,
        })
    }

    /// Rebuilds a pickled plan (see `__reduce__`).
    #[staticmethod]
    #[allow(clippy::too_many_arguments)]
    fn _restore(
        path: PathBuf,
        base_text: String,
        base_path: PathBuf,
        t_stop: f64,
        axes: Vec<String>,
        runs: PyReadonlyArray2<'_, f64>,
        first_run: usize,
    ) -> PyResult<Plan> {
        let base = Scenario::parse(&base_text, &base_path)
            .map_err(|error| ScenarioError::new_err(error.to_string()))?;
        let runs = runs.as_array();
        let runs = runs.rows().into_iter().map(|row| row.to_vec());
        Ok(Plan {
            sweep: Sweep {
                path,
                base,
                base_path,
                t_stop,
                axes,
                runs: runs.collect(),
            },
            base_text,
            first_run,
        })
    }

    fn __reduce__<'py>(
        slf: &Bound<'py, Self>,
    ) -> PyResult<(Bound<'py, PyAny>, Bound<'py, PyTuple>)> {
        let py = slf.py();
        let plan = slf.get();
        let arguments = (
            plan.sweep.path.clone(),
            plan.base_text.clone(),
            plan.sweep.base_path.clone(),
            plan.sweep.t_stop,
            plan.sweep.axes.clone(),
            plan.runs(py)?,
            plan.first_run,
        )
            .into_pyobject(py)?;
        Ok((py.get_type::<Plan>().getattr("_restore")?, arguments))
    }

    fn __len__(&self) -> usize {
        self.sweep.runs.len()
    }

    fn __repr__(&self) -> String {
        format!(
            "<softfinger.Plan {}: runs {}..{} over {}>",
            self.sweep.path.display(),
            self.first_run,
            self.first_run + self.sweep.runs.len(),
            self.sweep.axes.join(", ")
        )
    }

    /// Where the sweep was read from (`<string>` or `<dict>` for text).
    #[getter]
    fn path(&self) -> String {
        self.sweep.path.display().to_string()
    }

    /// The swept parameters by vocabulary name, in column order.
    #[getter]
    fn axes(&self) -> Vec<String> {
        self.sweep.axes.clone()
    }

    /// End of every run (s).
    #[getter]
    fn t_stop(&self) -> f64 {
        self.sweep.t_stop
    }

    /// Control periods of every run (the cost of a run is about proportional to it).
    #[getter]
    fn periods_per_run(&self) -> f64 {
        (self.sweep.t_stop / self.sweep.base.parameters.controller.period).round()
    }

    /// Index of this plan's first run in the whole sweep.
    #[getter]
    fn first_run(&self) -> usize {
        self.first_run
    }

    /// The axis values, one row per run (SI units, gamma modes as their codes).
    #[getter]
    fn runs<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyArray2<f64>>> {
        let flat: Vec<f64> = self.sweep.runs.concat();
        Array2::from_shape_vec((self.sweep.runs.len(), self.sweep.axes.len()), flat)
            .map(|array| array.into_pyarray(py))
            .map_err(|error| PyValueError::new_err(error.to_string()))
    }

    /// The columns of `runs.csv`: `run`, the axes, the metrics.
    #[getter]
    fn columns(&self) -> Vec<String> {
        self.sweep.column_names(true)
    }

    /// The runs `start..stop` of this plan as a plan of their own.
    fn chunk(&self, start: usize, stop: usize) -> PyResult<Plan> {
        self.check_range(start, stop)?;
        let sweep = &self.sweep;
        Ok(Plan {
            sweep: Sweep {
                path: sweep.path.clone(),
                base: sweep.base.clone(),
                base_path: sweep.base_path.clone(),
                t_stop: sweep.t_stop,
                axes: sweep.axes.clone(),
                runs: sweep.runs[start..stop].to_vec(),
            },
            base_text: self.base_text.clone(),
            first_run: self.first_run + start,
        })
    }

    /// Simulates every run of this plan, without the GIL: an array of one row per run with
    /// the metrics in `runs.csv` order (NaN for a contact never lost). `parallel` runs them on
    /// all cores (rayon); otherwise one after the other in the calling thread (a Dask worker's).
    #[pyo3(signature = (parallel=true))]
    fn simulate<'py>(
        &self,
        py: Python<'py>,
        parallel: bool,
    ) -> PyResult<Bound<'py, PyArray2<f64>>> {
        let sweep = &self.sweep;
        let results = py
            .detach(|| {
                if parallel {
                    sweep.simulate_all(|| {})
                } else {
                    (0..sweep.runs.len())
                        .map(|run| sweep.simulate(run))
                        .collect()
                }
            })
            .map_err(|error| self.run_error(error))?;
        let flat: Vec<f64> = results
            .iter()
            .flat_map(|result| metric_numbers(&result.metrics))
            .collect();
        Array2::from_shape_vec((results.len(), METRIC_COLUMNS.len()), flat)
            .map(|array| array.into_pyarray(py))
            .map_err(|error| PyValueError::new_err(error.to_string()))
    }

    /// `runs.csv` of the whole sweep as bytes, from `metrics` (one row per run as `simulate`
    /// returns them), formatted by the core as `softfinger sweep` writes it; only the plan and
    /// no metric columns when `metrics` is None (`plan.csv`).
    #[pyo3(signature = (metrics=None))]
    fn csv(&self, metrics: Option<PyReadonlyArray2<'_, f64>>) -> PyResult<Vec<u8>> {
        if self.first_run != 0 {
            return Err(PyValueError::new_err(
                "runs.csv is written from the whole plan, not from a chunk",
            ));
        }
        let results = match &metrics {
            None => None,
            Some(array) => {
                let array = array.as_array();
                if array.shape() != [self.sweep.runs.len(), METRIC_COLUMNS.len()] {
                    return Err(PyValueError::new_err(format!(
                        "metrics of shape {:?}: the plan needs ({}, {})",
                        array.shape(),
                        self.sweep.runs.len(),
                        METRIC_COLUMNS.len()
                    )));
                }
                let results = array
                    .rows()
                    .into_iter()
                    .enumerate()
                    .map(|(run, row)| {
                        let mut values = [None; 9];
                        for (index, (slot, &value)) in values.iter_mut().zip(row).enumerate() {
                            // Only contact_lost_at stands for "never" with NaN.
                            let never =
                                METRIC_COLUMNS[index].0 == "contact_lost_at" && value.is_nan();
                            *slot = (!never).then_some(value);
                        }
                        Metrics::from_values(&values)
                            .map(|metrics| RunResult {
                                run,
                                values: self.sweep.runs[run].clone(),
                                metrics,
                            })
                            .ok_or_else(|| {
                                PyValueError::new_err(format!("run {run}: incomplete metrics"))
                            })
                    })
                    .collect::<PyResult<Vec<_>>>()?;
                Some(results)
            }
        };
        self.sweep
            .runs_csv(results.as_deref())
            .map_err(|error| PyValueError::new_err(format!("cannot format the CSV: {error}")))
    }

    /// The parameters of run `index` of this plan by vocabulary name (the closed-loop FMU's
    /// parameters; see `Parameters::named_values`).
    fn parameters<'py>(&self, py: Python<'py>, index: usize) -> PyResult<Bound<'py, PyDict>> {
        self.check_range(index, index + 1)?;
        let parameters = self
            .sweep
            .parameters(index)
            .map_err(|error| self.run_error(error))?;
        named_values(py, &parameters)
    }

    /// The core's metrics of run `index` of this plan from its outputs at every control period
    /// (`time`, `e_o`, and per finger `d[i]`, `contact[i]` (1 or 0), `tau[i]`, `gamma[i]`), as
    /// `simulate` returns them: one array in `runs.csv` order. Checks another simulator (the
    /// FMU) with the core's own definition.
    fn metrics<'py>(
        &self,
        py: Python<'py>,
        index: usize,
        columns: &Bound<'py, PyDict>,
    ) -> PyResult<Bound<'py, PyArray1<f64>>> {
        self.check_range(index, index + 1)?;
        let parameters = self
            .sweep
            .parameters(index)
            .map_err(|error| self.run_error(error))?;
        let column = |name: &str| -> PyResult<Vec<f64>> {
            let array = columns
                .get_item(name)?
                .ok_or_else(|| PyValueError::new_err(format!("the outputs have no `{name}`")))?;
            Ok(array
                .extract::<PyReadonlyArray1<'_, f64>>()?
                .as_array()
                .to_vec())
        };
        let per_finger = |name: &str| -> PyResult<Vec<Vec<f64>>> {
            (1..=parameters.finger_count())
                .map(|i| column(&format!("{name}[{i}]")))
                .collect()
        };
        let (time, tracking_error) = (column("time")?, column("e_o")?);
        let (deformation, contact, torque, gamma) = (
            per_finger("d")?,
            per_finger("contact")?,
            per_finger("tau")?,
            per_finger("gamma")?,
        );
        let finger_values = |values: &[Vec<f64>], k: usize| values.iter().map(|v| v[k]).collect();
        let samples = (0..time.len())
            .map(|k| Sample {
                time: time[k],
                e_o: tracking_error[k],
                d: finger_values(&deformation, k),
                contact: contact.iter().map(|c| c[k] != 0.0).collect(),
                tau: finger_values(&torque, k),
                gamma: finger_values(&gamma, k),
                ..Sample::default()
            })
            .collect::<Vec<_>>();
        let metrics = Metrics::of(&samples, &parameters.trajectory);
        Ok(PyArray1::from_slice(py, &metric_numbers(&metrics)))
    }
}

#[pymodule]
fn _native(module: &Bound<'_, PyModule>) -> PyResult<()> {
    let py = module.py();
    module.add_function(wrap_pyfunction!(run, module)?)?;
    module.add_function(wrap_pyfunction!(hand, module)?)?;
    module.add_function(wrap_pyfunction!(analyse, module)?)?;
    module.add_function(wrap_pyfunction!(scenario, module)?)?;
    module.add_class::<Plan>()?;
    module.add("SoftfingerError", py.get_type::<SoftfingerError>())?;
    module.add("ScenarioError", py.get_type::<ScenarioError>())?;
    module.add("SweepError", py.get_type::<SweepError>())?;
    module.add("HandError", py.get_type::<HandError>())?;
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
