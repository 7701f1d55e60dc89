//! Parameter studies: a base scenario plus axes of parameters (by their vocabulary names), as a
//! full grid or as seeded random samples; each run is simulated by the core and reduced to its
//! [`Metrics`]. See `examples/sweeps/softness.toml`.

use std::path::{Path, PathBuf};

use indexmap::IndexMap;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use rayon::prelude::*;
use serde::Deserialize;

use crate::metrics::{Metrics, MetricsAccumulator, METRIC_COLUMNS};
use crate::parameters::{GammaMode, ParameterError, Parameters};
use crate::plant::ContactLaw;
use crate::scenario::{parse_toml, read_file, Scenario, ScenarioError, TomlFileError};
use crate::simulation::ClosedLoop;

/// A sweep file or run that cannot be used.
#[derive(Debug, thiserror::Error)]
pub enum SweepError {
    /// The file cannot be read or parsed.
    #[error(transparent)]
    File(#[from] TomlFileError),
    /// The sweep is not valid as a whole.
    #[error("{path}: {what}")]
    Invalid {
        /// The file.
        path: PathBuf,
        /// What is wrong.
        what: String,
    },
    /// Its base scenario cannot be used.
    #[error("{path}: base scenario: {source}")]
    Base {
        /// The file.
        path: PathBuf,
        /// The underlying error.
        source: Box<ScenarioError>,
    },
    /// A run's parameters are not physical.
    #[error("{path}: run {run} ({assignment}): {source}")]
    Run {
        /// The file.
        path: PathBuf,
        /// The run's index (0-based).
        run: usize,
        /// The run's axis values, "axis = value, ...".
        assignment: String,
        /// The underlying error.
        source: ParameterError,
    },
}

/// One value of an axis: a number in the variable's SI unit, or a gamma mode by name.
#[derive(Clone, Debug, Deserialize, PartialEq)]
#[serde(untagged)]
enum AxisValue {
    Number(f64),
    Name(String),
}

/// A grid axis: explicit values, or an evenly spaced (optionally logarithmic) range.
#[derive(Debug, Deserialize)]
#[serde(untagged)]
enum GridAxis {
    Values(Vec<AxisValue>),
    Range(RangeAxis),
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct RangeAxis {
    from: f64,
    to: f64,
    count: usize,
    #[serde(default)]
    logarithmic: bool,
}

/// A random axis: its distribution.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields, rename_all = "snake_case")]
enum Distribution {
    /// Uniform on [low, high].
    Uniform([f64; 2]),
    /// Uniform in log on [low, high], both > 0.
    LogUniform([f64; 2]),
    /// Normal with [mean, standard deviation].
    Normal([f64; 2]),
    /// One of the listed values, each equally likely.
    Choice(Vec<AxisValue>),
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct RandomSection {
    samples: usize,
    seed: u64,
    axes: IndexMap<String, Distribution>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct SweepFile {
    /// Base scenario, relative to the sweep file.
    base: PathBuf,
    /// Overrides the base scenario's t_stop (s).
    #[serde(default)]
    t_stop: Option<f64>,
    #[serde(default)]
    grid: Option<IndexMap<String, GridAxis>>,
    #[serde(default)]
    random: Option<RandomSection>,
}

/// A validated sweep: the base scenario and the parameter assignment of every run.
#[derive(Clone, Debug)]
pub struct Sweep {
    /// Where the sweep was read from (for messages).
    pub path: PathBuf,
    /// The base scenario.
    pub base: Scenario,
    /// Where the base scenario was read from.
    pub base_path: PathBuf,
    /// End of every run (s).
    pub t_stop: f64,
    /// Names of the swept parameters, in column order.
    pub axes: Vec<String>,
    /// For each run, one value per axis (gamma modes as their Integer codes).
    pub runs: Vec<Vec<f64>>,
}

/// The result of one run.
#[derive(Clone, Debug, PartialEq)]
pub struct RunResult {
    /// Index of the run in [`Sweep::runs`].
    pub run: usize,
    /// The run's axis values.
    pub values: Vec<f64>,
    /// Its metrics.
    pub metrics: Metrics,
}

/// Upper bound on the number of runs one sweep may expand to.
pub const MAX_RUNS: usize = 10_000_000;

fn numeric(axis: &str, value: &AxisValue) -> Result<f64, String> {
    match value {
        AxisValue::Number(number) => Ok(*number),
        AxisValue::Name(name) if is_gamma_mode_axis(axis) => GammaMode::ALL
            .into_iter()
            .find(|mode| mode.name() == name)
            .map(|mode| mode.code() as f64)
            .ok_or_else(|| {
                format!("{axis}: unknown gamma mode `{name}` (none, model, planned, delayed)")
            }),
        AxisValue::Name(name) => Err(format!("{axis}: `{name}` is not a number")),
    }
}

fn grid_values(axis: &str, grid: &GridAxis) -> Result<Vec<f64>, String> {
    match grid {
        GridAxis::Values(values) => {
            if values.is_empty() {
                return Err(format!("{axis}: no values"));
            }
            values.iter().map(|value| numeric(axis, value)).collect()
        }
        GridAxis::Range(range) => {
            let RangeAxis {
                from,
                to,
                count,
                logarithmic,
            } = *range;
            if count < 2 || !from.is_finite() || !to.is_finite() {
                return Err(format!(
                    "{axis}: a range needs finite from, to and count >= 2"
                ));
            }
            if logarithmic && (from <= 0.0 || to <= 0.0) {
                return Err(format!("{axis}: a logarithmic range needs from, to > 0"));
            }
            Ok((0..count)
                .map(|k| {
                    let share = k as f64 / (count - 1) as f64;
                    if logarithmic {
                        (from.ln() + share * (to.ln() - from.ln())).exp()
                    } else {
                        from + share * (to - from)
                    }
                })
                .collect())
        }
    }
}

fn sample(axis: &str, distribution: &Distribution, random: &mut ChaCha8Rng) -> Result<f64, String> {
    match distribution {
        Distribution::Uniform([low, high]) if low < high => Ok(random.gen_range(*low..=*high)),
        Distribution::LogUniform([low, high]) if 0.0 < *low && low < high => {
            Ok(random.gen_range(low.ln()..=high.ln()).exp())
        }
        Distribution::Normal([mean, deviation]) if *deviation > 0.0 => {
            let normal = rand_distr::Normal::new(*mean, *deviation).map_err(|e| e.to_string())?;
            Ok(random.sample(normal))
        }
        Distribution::Choice(values) if !values.is_empty() => {
            numeric(axis, &values[random.gen_range(0..values.len())])
        }
        _ => Err(format!(
            "{axis}: the distribution needs low < high (and low > 0 for log_uniform), a positive \
             deviation, or a non-empty choice"
        )),
    }
}

/// Whether a sweep axis names a gamma mode (its values may be written by name): `gamma_mode`
/// in scenario sweeps, `controller.gamma_mode` in hand-file sweeps.
pub fn is_gamma_mode_axis(axis: &str) -> bool {
    axis == "gamma_mode" || axis == "controller.gamma_mode"
}

/// What a sweep file says before its base is read: the base's path, the t_stop override and
/// every run's axis values. The scenario sweeps ([`Sweep`]) and the hand-file sweeps
/// (`crate::hand_sweep`) share it.
#[derive(Clone, Debug)]
pub struct SweepPlan {
    /// Where the sweep was read from (for messages).
    pub path: PathBuf,
    /// The base file (a scenario or a hand file), resolved against the sweep file's directory.
    pub base: PathBuf,
    /// The sweep's `t_stop` (s), when it overrides the base's, checked finite and > 0.
    pub t_stop: Option<f64>,
    /// Names of the swept parameters, in column order.
    pub axes: Vec<String>,
    /// For each run, one value per axis (gamma modes as their Integer codes).
    pub runs: Vec<Vec<f64>>,
}

impl SweepPlan {
    /// Reads a sweep file and expands its grid or random samples into runs.
    pub fn load(path: &Path) -> Result<SweepPlan, SweepError> {
        let text = read_file("sweep", path)?;
        SweepPlan::parse(&text, path)
    }

    /// Parses sweep text read from `path` (used in the messages; the base is relative to its
    /// directory) and expands its grid or random samples into runs.
    pub fn parse(text: &str, path: &Path) -> Result<SweepPlan, SweepError> {
        let file: SweepFile = parse_toml(text, path)?;
        let invalid = |what: String| SweepError::Invalid {
            path: path.to_owned(),
            what,
        };
        if let Some(t_stop) = file.t_stop {
            if !(t_stop.is_finite() && t_stop > 0.0) {
                return Err(invalid(format!("t_stop = {t_stop}: must be > 0 s")));
            }
        }
        let (axes, runs) = match (&file.grid, &file.random) {
            (Some(grid), None) => {
                let mut axes = Vec::new();
                let mut runs: Vec<Vec<f64>> = vec![Vec::new()];
                for (axis, values) in grid {
                    let values = grid_values(axis, values).map_err(invalid)?;
                    if runs.len().saturating_mul(values.len()) > MAX_RUNS {
                        return Err(invalid(format!("the grid has more than {MAX_RUNS} runs")));
                    }
                    runs = runs
                        .iter()
                        .flat_map(|run| {
                            values.iter().map(move |&value| {
                                let mut extended = run.clone();
                                extended.push(value);
                                extended
                            })
                        })
                        .collect();
                    axes.push(axis.clone());
                }
                (axes, runs)
            }
            (None, Some(random)) => {
                if random.samples == 0 || random.samples > MAX_RUNS {
                    return Err(invalid(format!(
                        "random.samples = {}: must be 1 to {MAX_RUNS}",
                        random.samples
                    )));
                }
                let mut generator = ChaCha8Rng::seed_from_u64(random.seed);
                let runs = (0..random.samples)
                    .map(|_| {
                        random
                            .axes
                            .iter()
                            .map(|(axis, distribution)| sample(axis, distribution, &mut generator))
                            .collect::<Result<Vec<f64>, String>>()
                    })
                    .collect::<Result<Vec<_>, String>>()
                    .map_err(invalid)?;
                (random.axes.keys().cloned().collect(), runs)
            }
            _ => return Err(invalid("give exactly one of [grid] and [random]".into())),
        };
        if axes.is_empty() {
            return Err(invalid("the sweep has no axes".into()));
        }
        Ok(SweepPlan {
            path: path.to_owned(),
            base: path.parent().unwrap_or(Path::new(".")).join(&file.base),
            t_stop: file.t_stop,
            axes,
            runs,
        })
    }
}

impl Sweep {
    /// Reads a sweep file and expands it into runs; each run's parameters are checked.
    pub fn load(path: &Path) -> Result<Sweep, SweepError> {
        let text = read_file("sweep", path)?;
        Sweep::parse(&text, path)
    }

    /// Parses sweep text read from `path` (used in the messages; the base scenario is relative
    /// to its directory) and expands it into runs; each run's parameters are checked.
    pub fn parse(text: &str, path: &Path) -> Result<Sweep, SweepError> {
        let plan = SweepPlan::parse(text, path)?;
        let base = Scenario::load(&plan.base).map_err(|source| SweepError::Base {
            path: path.to_owned(),
            source: Box::new(source),
        })?;
        let sweep = Sweep {
            path: plan.path,
            t_stop: plan.t_stop.unwrap_or(base.t_stop),
            base,
            base_path: plan.base,
            axes: plan.axes,
            runs: plan.runs,
        };
        for run in 0..sweep.runs.len() {
            sweep.parameters(run)?;
        }
        Ok(sweep)
    }

    /// The columns of `runs.csv`: `run`, the axes, then the metrics ([`METRIC_COLUMNS`]) when
    /// `with_metrics`.
    pub fn column_names(&self, with_metrics: bool) -> Vec<String> {
        let metric_count = if with_metrics {
            METRIC_COLUMNS.len()
        } else {
            0
        };
        std::iter::once("run".to_string())
            .chain(self.axes.iter().cloned())
            .chain(
                METRIC_COLUMNS
                    .iter()
                    .take(metric_count)
                    .map(|(name, _)| name.to_string()),
            )
            .collect()
    }

    /// `runs.csv`: the run index and the axis values of every run, then its metrics when
    /// `results` (in run order) are given; an empty cell for a contact never lost. Numbers are
    /// written so that they read back exactly.
    pub fn runs_csv(&self, results: Option<&[RunResult]>) -> Result<Vec<u8>, csv::Error> {
        let mut writer = csv::Writer::from_writer(Vec::new());
        writer.write_record(self.column_names(results.is_some()))?;
        for (run, values) in self.runs.iter().enumerate() {
            let metrics = results.map(|results| results[run].metrics.values());
            let row = std::iter::once(run.to_string())
                .chain(values.iter().map(|value| format!("{value:?}")))
                .chain(
                    metrics
                        .iter()
                        .flatten()
                        .map(|value| value.map_or(String::new(), |v| format!("{v:?}"))),
                );
            writer.write_record(row)?;
        }
        writer
            .into_inner()
            .map_err(|error| csv::Error::from(error.into_error()))
    }

    /// "K = 500, gamma_mode = 1" for a run.
    pub fn assignment(&self, run: usize) -> String {
        self.axes
            .iter()
            .zip(&self.runs[run])
            .map(|(axis, value)| format!("{axis} = {value}"))
            .collect::<Vec<_>>()
            .join(", ")
    }

    /// The validated parameters of one run.
    pub fn parameters(&self, run: usize) -> Result<Parameters, SweepError> {
        let mut parameters = self.base.parameters.clone();
        let error = |source| SweepError::Run {
            path: self.path.clone(),
            run,
            assignment: self.assignment(run),
            source,
        };
        for (axis, &value) in self.axes.iter().zip(&self.runs[run]) {
            parameters.set_by_name(axis, value).map_err(error)?;
        }
        parameters.validate().map_err(error)?;
        Ok(parameters)
    }

    /// Simulates one run.
    pub fn simulate(&self, run: usize) -> Result<RunResult, SweepError> {
        let parameters = self.parameters(run)?;
        let closed_loop =
            ClosedLoop::new(&parameters, ContactLaw::Unilateral).map_err(|source| {
                SweepError::Run {
                    path: self.path.clone(),
                    run,
                    assignment: self.assignment(run),
                    source,
                }
            })?;
        let mut accumulator = MetricsAccumulator::new(&parameters.trajectory);
        let mut data = closed_loop.initial_data();
        accumulator.add(&data.sample);
        for _ in 0..(self.t_stop / closed_loop.period()).round() as u64 {
            closed_loop.step(&mut data);
            accumulator.add(&data.sample);
        }
        let metrics = accumulator.finish();
        Ok(RunResult {
            run,
            values: self.runs[run].clone(),
            metrics,
        })
    }

    /// Simulates every run on all cores (rayon); `progress` is called once per finished run.
    /// The results come back in run order.
    pub fn simulate_all(&self, progress: impl Fn() + Sync) -> Result<Vec<RunResult>, SweepError> {
        in_parallel(self.runs.len(), |run| self.simulate(run), progress)
    }
}

/// `simulate(run)` for every run on all cores (rayon), `progress` called once per finished run;
/// the results in run order, or the first error.
pub fn in_parallel<Outcome, Error>(
    runs: usize,
    simulate: impl Fn(usize) -> Result<Outcome, Error> + Sync,
    progress: impl Fn() + Sync,
) -> Result<Vec<Outcome>, Error>
where
    Outcome: Send,
    Error: Send,
{
    (0..runs)
        .into_par_iter()
        .map(|run| {
            let result = simulate(run);
            progress();
            result
        })
        .collect()
}
