//! The `Plan` class: an expanded sweep of a scenario or of a hand file that runs (whole or in
//! chunks, in parallel; a hand sweep's runs in lanes), computes the metrics of runs and writes
//! `runs.csv`, and pickles with its base file's text.

use std::path::PathBuf;

use numpy::ndarray::Array2;
use numpy::{IntoPyArray, PyArray1, PyArray2, PyReadonlyArray1, PyReadonlyArray2};
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyTuple};
use softfinger::hand_sweep::{GraspMetrics, HandRunResult, HandSweep, LaneCount};
use softfinger::metrics::{Metrics, METRIC_COLUMNS};
use softfinger::sweep::{RunResult, Sweep, SweepPlan};
use softfinger::Sample;

use crate::convert::{metric_numbers, named_values, Source};
use crate::errors::SweepError;
use crate::study::{hand_sweep_error_from, scenario_sweep_error_from, Study};

/// An expanded sweep: the base scenario or hand file and the axis values of every run (or of a
/// chunk of consecutive runs, see `chunk`). It pickles with its base file's text, so a chunk
/// can be sent to a worker that has none of the files.
#[pyclass(module = "softfinger._native", frozen)]
pub(crate) struct Plan {
    study: Study,
    /// The base file's TOML text.
    base_text: String,
    /// Index of this plan's first run in the whole sweep.
    first_run: usize,
}

impl Plan {
    /// The runs `start..stop` of this plan's sweep, or an IndexError naming the bounds.
    fn check_range(&self, start: usize, stop: usize) -> PyResult<()> {
        let runs = self.study.runs().len();
        if start > stop || stop > runs {
            return Err(pyo3::exceptions::PyIndexError::new_err(format!(
                "runs {start}..{stop} are not within the plan's {runs} runs"
            )));
        }
        Ok(())
    }

    /// The scenario sweep, or a ValueError saying that `what` needs one.
    fn scenario_sweep(&self, what: &str) -> PyResult<&Sweep> {
        match &self.study {
            Study::Scenario(sweep) => Ok(sweep),
            Study::Hand(_) => Err(PyValueError::new_err(format!(
                "{what} is a scenario sweep's; {} sweeps a hand file",
                self.study.path().display()
            ))),
        }
    }

    /// The metrics of every run, one row each (without the GIL).
    fn metric_rows(
        &self,
        py: Python<'_>,
        parallel: bool,
        lanes: Option<usize>,
    ) -> PyResult<Vec<Vec<f64>>> {
        match &self.study {
            Study::Scenario(sweep) => {
                if lanes.is_some() {
                    return Err(PyValueError::new_err(
                        "lanes run hand-file sweeps; this plan sweeps a scenario",
                    ));
                }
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
                    .map_err(|error| scenario_sweep_error_from(error, self.first_run))?;
                Ok(results
                    .iter()
                    .map(|result| metric_numbers(&result.metrics).to_vec())
                    .collect())
            }
            Study::Hand(sweep) => {
                let lanes = lanes
                    .map(LaneCount::new)
                    .transpose()
                    .map_err(PyValueError::new_err)?
                    .unwrap_or_else(|| sweep.default_lanes());
                let results = py
                    .detach(|| {
                        if parallel {
                            sweep.simulate_all(lanes, || {})
                        } else {
                            sweep.simulate_in_lanes(lanes, 0..sweep.plan.runs.len(), || {})
                        }
                    })
                    .map_err(|error| hand_sweep_error_from(error, self.first_run))?;
                Ok(results
                    .iter()
                    .map(|result| result.metrics.numbers())
                    .collect())
            }
        }
    }

    /// runs.csv of a hand sweep from its metrics, one row per run.
    fn hand_csv(&self, sweep: &HandSweep, rows: Vec<Vec<f64>>) -> PyResult<Vec<u8>> {
        let results = rows
            .into_iter()
            .enumerate()
            .map(|(run, row)| {
                GraspMetrics::from_numbers(&row)
                    .map(|metrics| HandRunResult {
                        run,
                        values: sweep.plan.runs[run].clone(),
                        metrics,
                    })
                    .map_err(|error| PyValueError::new_err(format!("run {run}: {error}")))
            })
            .collect::<PyResult<Vec<_>>>()?;
        sweep
            .runs_csv(&results)
            .map_err(|error| PyValueError::new_err(format!("cannot format the CSV: {error}")))
    }

    /// runs.csv of a scenario sweep from its metrics, one row per run (None: plan.csv).
    fn scenario_csv(&self, sweep: &Sweep, rows: Option<Vec<Vec<f64>>>) -> PyResult<Vec<u8>> {
        let results = rows.map(|rows| {
            rows.into_iter()
                .enumerate()
                .map(|(run, row)| {
                    let mut values = [None; 9];
                    for (index, (slot, &value)) in values.iter_mut().zip(&row).enumerate() {
                        // Only contact_lost_at stands for "never" with NaN.
                        let never = METRIC_COLUMNS[index].0 == "contact_lost_at" && value.is_nan();
                        *slot = (!never).then_some(value);
                    }
                    Metrics::from_values(&values)
                        .map(|metrics| RunResult {
                            run,
                            values: sweep.runs[run].clone(),
                            metrics,
                        })
                        .ok_or_else(|| {
                            PyValueError::new_err(format!("run {run}: incomplete metrics"))
                        })
                })
                .collect::<PyResult<Vec<_>>>()
        });
        sweep
            .runs_csv(results.transpose()?.as_deref())
            .map_err(|error| PyValueError::new_err(format!("cannot format the CSV: {error}")))
    }
}

#[pymethods]
impl Plan {
    /// Expands a sweep file (path, TOML text or dict; a relative `base` is relative to the
    /// file's directory, or to the working directory for text and dicts). Its base is a
    /// scenario or a hand file.
    #[new]
    fn new(py: Python<'_>, sweep: &Bound<'_, PyAny>) -> PyResult<Plan> {
        let source = Source::from_python(sweep)?;
        let study = py.detach(|| Study::load(&source))?;
        let base_path = study.base_path();
        let base_text = std::fs::read_to_string(base_path).map_err(|error| {
            SweepError::new_err(format!("cannot read {}: {error}", base_path.display()))
        })?;
        Ok(Plan {
            study,
            base_text,
            first_run: 0,
        })
    }

    /// Rebuilds a pickled plan (see `__reduce__`).
    #[staticmethod]
    #[allow(clippy::too_many_arguments)]
    fn _restore(
        path: PathBuf,
        hand: bool,
        base_text: String,
        base_path: PathBuf,
        t_stop: f64,
        axes: Vec<String>,
        runs: PyReadonlyArray2<'_, f64>,
        first_run: usize,
    ) -> PyResult<Plan> {
        let runs = runs.as_array();
        let plan = SweepPlan {
            path,
            base: base_path.clone(),
            t_stop: Some(t_stop),
            axes,
            runs: runs.rows().into_iter().map(|row| row.to_vec()).collect(),
        };
        Ok(Plan {
            study: Study::restore(hand, &base_text, base_path, plan)?,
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
            plan.study.path().to_path_buf(),
            plan.study.is_hand(),
            plan.base_text.clone(),
            plan.study.base_path().to_path_buf(),
            plan.study.t_stop(),
            plan.study.axes().to_vec(),
            plan.runs(py)?,
            plan.first_run,
        )
            .into_pyobject(py)?;
        Ok((py.get_type::<Plan>().getattr("_restore")?, arguments))
    }

    fn __len__(&self) -> usize {
        self.study.runs().len()
    }

    fn __repr__(&self) -> String {
        format!(
            "<softfinger.Plan {}: runs {}..{} over {}>",
            self.study.path().display(),
            self.first_run,
            self.first_run + self.study.runs().len(),
            self.study.axes().join(", ")
        )
    }

    /// Where the sweep was read from (`<string>` or `<dict>` for text).
    #[getter]
    fn path(&self) -> String {
        self.study.path().display().to_string()
    }

    /// Whether the base is a hand file (the runs are its general closed loop's, their metrics
    /// those of `softfinger sweep`'s hand sweeps).
    #[getter]
    fn is_hand_sweep(&self) -> bool {
        self.study.is_hand()
    }

    /// The swept parameters by vocabulary name (a hand sweep's: hand-file key paths), in
    /// column order.
    #[getter]
    fn axes(&self) -> Vec<String> {
        self.study.axes().to_vec()
    }

    /// End of every run (s).
    #[getter]
    fn t_stop(&self) -> f64 {
        self.study.t_stop()
    }

    /// Control periods of every run (the cost of a run is about proportional to it).
    #[getter]
    fn periods_per_run(&self) -> f64 {
        (self.study.t_stop() / self.study.control_period()).round()
    }

    /// Index of this plan's first run in the whole sweep.
    #[getter]
    fn first_run(&self) -> usize {
        self.first_run
    }

    /// The axis values, one row per run (SI units, gamma modes as their codes).
    #[getter]
    fn runs<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyArray2<f64>>> {
        let runs = self.study.runs();
        Array2::from_shape_vec((runs.len(), self.study.axes().len()), runs.concat())
            .map(|array| array.into_pyarray(py))
            .map_err(|error| PyValueError::new_err(error.to_string()))
    }

    /// The columns of `runs.csv`: `run`, the axes, the metrics.
    #[getter]
    fn columns(&self) -> Vec<String> {
        self.study.columns(true)
    }

    /// The metric columns of `runs.csv` (after the axes): `METRIC_COLUMNS` for a scenario
    /// sweep, the grasp metrics for a hand sweep.
    #[getter]
    fn metric_columns(&self) -> Vec<String> {
        self.study.metric_columns()
    }

    /// The runs `start..stop` of this plan as a plan of their own.
    fn chunk(&self, start: usize, stop: usize) -> PyResult<Plan> {
        self.check_range(start, stop)?;
        Ok(Plan {
            study: self.study.chunk(start..stop),
            base_text: self.base_text.clone(),
            first_run: self.first_run + start,
        })
    }

    /// Simulates every run of this plan, without the GIL: an array of one row per run with
    /// the metrics in `runs.csv` order (NaN for a contact never lost, for a hand run that did
    /// not diverge). `parallel` runs them on all cores (rayon); otherwise in the calling
    /// thread (a Dask worker's). A hand sweep runs `lanes` runs at a time on each thread (1, 2,
    /// 4 or 8; by default 4 where the CPU has AVX2 and every finger three joints or more, else
    /// 1), each run bit for bit its scalar run.
    #[pyo3(signature = (parallel=true, lanes=None))]
    fn simulate<'py>(
        &self,
        py: Python<'py>,
        parallel: bool,
        lanes: Option<usize>,
    ) -> PyResult<Bound<'py, PyArray2<f64>>> {
        let rows = self.metric_rows(py, parallel, lanes)?;
        let shape = (rows.len(), self.study.metric_columns().len());
        Array2::from_shape_vec(shape, rows.concat())
            .map(|array| array.into_pyarray(py))
            .map_err(|error| PyValueError::new_err(error.to_string()))
    }

    /// `runs.csv` of the whole sweep as bytes, from `metrics` (one row per run as `simulate`
    /// returns them), formatted by the core as `softfinger sweep` writes it; only the plan and
    /// no metric columns when `metrics` is None (`plan.csv`, scenario sweeps only).
    #[pyo3(signature = (metrics=None))]
    fn csv(&self, metrics: Option<PyReadonlyArray2<'_, f64>>) -> PyResult<Vec<u8>> {
        if self.first_run != 0 {
            return Err(PyValueError::new_err(
                "runs.csv is written from the whole plan, not from a chunk",
            ));
        }
        let expected = [self.study.runs().len(), self.study.metric_columns().len()];
        let rows = metrics
            .map(|array| {
                let array = array.as_array();
                if array.shape() != expected {
                    return Err(PyValueError::new_err(format!(
                        "metrics of shape {:?}: the plan needs ({}, {})",
                        array.shape(),
                        expected[0],
                        expected[1]
                    )));
                }
                Ok(array.rows().into_iter().map(|row| row.to_vec()).collect())
            })
            .transpose()?;
        match (&self.study, rows) {
            (Study::Scenario(sweep), rows) => self.scenario_csv(sweep, rows),
            (Study::Hand(sweep), Some(rows)) => self.hand_csv(sweep, rows),
            (Study::Hand(_), None) => Err(PyValueError::new_err(
                "plan.csv is written for scenario sweeps (as softfinger sweep --plan-only); \
                 this plan sweeps a hand file",
            )),
        }
    }

    /// The parameters of run `index` of this plan by vocabulary name (the closed-loop FMU's
    /// parameters; see `Parameters::named_values`).
    fn parameters<'py>(&self, py: Python<'py>, index: usize) -> PyResult<Bound<'py, PyDict>> {
        self.check_range(index, index + 1)?;
        let parameters = self
            .scenario_sweep("run parameters")?
            .parameters(index)
            .map_err(|error| scenario_sweep_error_from(error, self.first_run))?;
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
            .scenario_sweep("run parameters")?
            .parameters(index)
            .map_err(|error| scenario_sweep_error_from(error, self.first_run))?;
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
