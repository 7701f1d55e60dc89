//! The `Plan` class: an expanded sweep that runs (whole or in chunks, in parallel), computes
//! the metrics of runs and writes `runs.csv`, and pickles with its base scenario's text.

use std::path::PathBuf;

use numpy::ndarray::Array2;
use numpy::{IntoPyArray, PyArray1, PyArray2, PyReadonlyArray1, PyReadonlyArray2};
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyTuple};
use softfinger::metrics::{Metrics, METRIC_COLUMNS};
use softfinger::sweep::{RunResult, Sweep, SweepError as CoreSweepError};
use softfinger::{Sample, Scenario};

use crate::convert::{metric_numbers, named_values, Source};
use crate::errors::{sweep_error, ScenarioError, SweepError};

/// An expanded sweep: the base scenario and the axis values of every run (or of a chunk of
/// consecutive runs, see `chunk`). It pickles with its base scenario's text, so a chunk can be
/// sent to a worker that has none of the files.
#[pyclass(module = "softfinger._native", frozen)]
pub(crate) struct Plan {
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
