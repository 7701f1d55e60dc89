//! What a `Plan` expands: a scenario sweep (the planar closed loop of the paper) or a hand
//! sweep (a hand file's general closed loop, its runs in lanes), decided by the sweep's base
//! file as `softfinger sweep` decides it; with what both kinds answer.

use std::ops::Range;
use std::path::{Path, PathBuf};

use pyo3::prelude::*;
use softfinger::general::HandDescription;
use softfinger::hand_sweep::{is_hand_file, HandSweep, HandSweepError};
use softfinger::metrics::METRIC_COLUMNS;
use softfinger::sweep::{Sweep, SweepError as CoreSweepError, SweepPlan};
use softfinger::Scenario;

use crate::convert::Source;
use crate::errors::{sweep_error, HandError, ScenarioError, SweepError};

/// A scenario sweep or a hand sweep.
#[derive(Clone)]
pub(crate) enum Study {
    /// Runs of a scenario through the planar closed loop.
    Scenario(Sweep),
    /// Runs of a hand file through the general closed loop.
    Hand(HandSweep),
}

impl Study {
    /// The sweep of a sweep file or text, checked run by run.
    pub(crate) fn load(source: &Source) -> Result<Study, PyErr> {
        let plan = match source {
            Source::File(path) => SweepPlan::load(path),
            Source::Text { text, origin } => SweepPlan::parse(text, origin),
        }
        .map_err(sweep_error)?;
        if is_hand_file(&plan.base) {
            return HandSweep::from_plan(plan)
                .map(Study::Hand)
                .map_err(hand_sweep_error);
        }
        match source {
            Source::File(path) => Sweep::load(path),
            Source::Text { text, origin } => Sweep::parse(text, origin),
        }
        .map(Study::Scenario)
        .map_err(sweep_error)
    }

    /// The sweep from its parts (a pickled plan's): `hand` tells the kind, `base_text` is the
    /// base file's text.
    pub(crate) fn restore(
        hand: bool,
        base_text: &str,
        base_path: PathBuf,
        plan: SweepPlan,
    ) -> PyResult<Study> {
        if hand {
            let base = HandDescription::parse(base_text, &base_path.display().to_string())
                .map_err(|error| HandError::new_err(error.to_string()))?;
            return Ok(Study::Hand(HandSweep {
                t_stop: plan.t_stop.unwrap_or(base.task.duration),
                plan: SweepPlan {
                    base: base_path,
                    ..plan
                },
                base,
            }));
        }
        let base = Scenario::parse(base_text, &base_path)
            .map_err(|error| ScenarioError::new_err(error.to_string()))?;
        Ok(Study::Scenario(Sweep {
            path: plan.path,
            t_stop: plan.t_stop.unwrap_or(base.t_stop),
            base,
            base_path,
            axes: plan.axes,
            runs: plan.runs,
        }))
    }

    /// Whether the runs are a hand file's.
    pub(crate) fn is_hand(&self) -> bool {
        matches!(self, Study::Hand(_))
    }

    /// Where the sweep was read from.
    pub(crate) fn path(&self) -> &Path {
        match self {
            Study::Scenario(sweep) => &sweep.path,
            Study::Hand(sweep) => &sweep.plan.path,
        }
    }

    /// The base file.
    pub(crate) fn base_path(&self) -> &Path {
        match self {
            Study::Scenario(sweep) => &sweep.base_path,
            Study::Hand(sweep) => &sweep.plan.base,
        }
    }

    /// End of every run (s).
    pub(crate) fn t_stop(&self) -> f64 {
        match self {
            Study::Scenario(sweep) => sweep.t_stop,
            Study::Hand(sweep) => sweep.t_stop,
        }
    }

    /// The control period of the runs (s).
    pub(crate) fn control_period(&self) -> f64 {
        match self {
            Study::Scenario(sweep) => sweep.base.parameters.controller.period,
            Study::Hand(sweep) => sweep.base.control_period,
        }
    }

    /// The swept parameters, in column order.
    pub(crate) fn axes(&self) -> &[String] {
        match self {
            Study::Scenario(sweep) => &sweep.axes,
            Study::Hand(sweep) => &sweep.plan.axes,
        }
    }

    /// Every run's axis values.
    pub(crate) fn runs(&self) -> &[Vec<f64>] {
        match self {
            Study::Scenario(sweep) => &sweep.runs,
            Study::Hand(sweep) => &sweep.plan.runs,
        }
    }

    /// The sweep of the runs `range` alone.
    pub(crate) fn chunk(&self, range: Range<usize>) -> Study {
        let mut chunk = self.clone();
        let runs = match &mut chunk {
            Study::Scenario(sweep) => &mut sweep.runs,
            Study::Hand(sweep) => &mut sweep.plan.runs,
        };
        *runs = runs[range].to_vec();
        chunk
    }

    /// The metric columns of runs.csv, after the axes.
    pub(crate) fn metric_columns(&self) -> Vec<String> {
        match self {
            Study::Scenario(_) => METRIC_COLUMNS
                .iter()
                .map(|(name, _)| name.to_string())
                .collect(),
            Study::Hand(sweep) => sweep.metric_columns(),
        }
    }

    /// The columns of runs.csv: `run`, the axes, the metrics (without them: plan.csv's).
    pub(crate) fn columns(&self, with_metrics: bool) -> Vec<String> {
        match self {
            Study::Scenario(sweep) => sweep.column_names(with_metrics),
            Study::Hand(_) => std::iter::once("run".to_string())
                .chain(self.axes().iter().cloned())
                .chain(self.metric_columns().into_iter().filter(|_| with_metrics))
                .collect(),
        }
    }
}

/// A hand sweep's error as the Python SweepError, its run numbered from `first_run`.
pub(crate) fn hand_sweep_error_from(error: HandSweepError, first_run: usize) -> PyErr {
    match error {
        HandSweepError::Run {
            path,
            run,
            assignment,
            what,
        } => hand_sweep_error(HandSweepError::Run {
            path,
            run: run + first_run,
            assignment,
            what,
        }),
        other => hand_sweep_error(other),
    }
}

/// A hand sweep's error as the Python SweepError with its message.
fn hand_sweep_error(error: HandSweepError) -> PyErr {
    SweepError::new_err(error.to_string())
}

/// A scenario sweep's error as the Python SweepError, its run numbered from `first_run`.
pub(crate) fn scenario_sweep_error_from(error: CoreSweepError, first_run: usize) -> PyErr {
    match error {
        CoreSweepError::Run {
            path,
            run,
            assignment,
            source,
        } => sweep_error(CoreSweepError::Run {
            path,
            run: run + first_run,
            assignment,
            source,
        }),
        other => sweep_error(other),
    }
}
