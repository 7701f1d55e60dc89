//! Parameter studies of a hand file: a sweep file whose `base` is a hand file
//! (`examples/hands/`) instead of a scenario. Its axes are the hand file's own key paths
//! (`object.mass`, `controller.internal_force`, `fingers[*].fingertip.friction` for every
//! finger, `fingers[2].fingertip.friction` for one, ...; [`AXES`] lists them), and every run is
//! the hand's whole task through [`GeneralClosedLoop`], reduced to its grasp metrics: the
//! smallest friction margin, the samples at slip risk, the largest tracking error per object
//! DOF, and whether (and when) the integration diverged. See
//! `examples/sweeps/spatial-grasp.toml`.

use std::path::{Path, PathBuf};

use crate::general::{GeneralClosedLoop, HandDescription, HandModel};
use crate::parameters::GammaMode;
use crate::sweep::{SweepError, SweepPlan};

mod lanes;
mod table;
pub use crate::general::LaneCount;

/// A hand-file sweep or one of its runs that cannot be used; the message names the sweep file,
/// the run and the key.
#[derive(Debug, thiserror::Error)]
pub enum HandSweepError {
    /// The sweep file cannot be used.
    #[error(transparent)]
    Plan(#[from] SweepError),
    /// Its base hand file cannot be used.
    #[error("{path}: base hand file: {source}")]
    Base {
        /// The file.
        path: PathBuf,
        /// The underlying error.
        source: Box<crate::general::HandFileError>,
    },
    /// A run cannot be made from the hand file.
    #[error("{path}: run {run} ({assignment}): {what}")]
    Run {
        /// The file.
        path: PathBuf,
        /// The run's index (0-based).
        run: usize,
        /// The run's axis values, "axis = value, ...".
        assignment: String,
        /// What is wrong.
        what: String,
    },
}

/// The axes a hand-file sweep accepts, with what each value does. `fingers[*]` sets every
/// finger, `fingers[i]` (1-based) one; `[k]` after a gain selects one active object DOF
/// (1-based, in the order of `object.degrees_of_freedom`), without it every DOF's gain is set.
pub const AXES: [(&str, &str); 11] = [
    (
        "fingers[*].fingertip.friction",
        "Coulomb friction coefficient mu (1)",
    ),
    (
        "fingers[*].fingertip.torsional_friction",
        "torsional friction coefficient (m)",
    ),
    (
        "fingers[*].fingertip.stiffness_scale",
        "factor on the file's 4x4 fingertip stiffness K (1)",
    ),
    (
        "fingers[*].fingertip.damping_scale",
        "factor on the file's 4x4 fingertip damping B (1)",
    ),
    (
        "object.mass",
        "object mass (kg); its inertia stays the file's",
    ),
    ("controller.internal_force", "mean normal grasp force (N)"),
    (
        "controller.grasp_bandwidth",
        "internal-force regulation (rad/s)",
    ),
    ("controller.position_gain", "Kp per active DOF (1/s^2)"),
    ("controller.velocity_gain", "Kv per active DOF (1/s)"),
    ("controller.gamma_mode", "none, model, planned or delayed"),
    (
        "controller.slip_threshold",
        "friction margin flagged as slip risk (1)",
    ),
];

/// The SI unit of a hand-sweep axis, for axis labels.
pub fn axis_unit(axis: &str) -> &'static str {
    let field = axis.rsplit('.').next().unwrap_or(axis);
    match field.split('[').next().unwrap_or(field) {
        "torsional_friction" => "m",
        "mass" => "kg",
        "internal_force" => "N",
        "grasp_bandwidth" => "rad/s",
        "position_gain" => "1/s2",
        "velocity_gain" => "1/s",
        _ => "1",
    }
}

/// "unknown axis `x`: use one of ..." for a key that is not in [`AXES`].
fn unknown_axis(axis: &str) -> String {
    let names: Vec<&str> = AXES.iter().map(|(name, _)| *name).collect();
    format!(
        "unknown hand-sweep axis `{axis}`: use one of {} (fingers[i] for one finger, \
         gain[k] for one active DOF)",
        names.join(", ")
    )
}

/// Parses `name[index]` into the name and the 0-based index (`*` and no brackets: `None`);
/// the index must be 1 to `count`.
fn indexed<'a>(axis: &str, key: &'a str, count: usize) -> Result<(&'a str, Option<usize>), String> {
    let Some((name, rest)) = key.split_once('[') else {
        return Ok((key, None));
    };
    let inside = rest.strip_suffix(']').ok_or_else(|| unknown_axis(axis))?;
    if inside == "*" {
        return Ok((name, None));
    }
    match inside.parse::<usize>() {
        Ok(index) if (1..=count).contains(&index) => Ok((name, Some(index - 1))),
        _ => Err(format!("`{axis}`: the index must be * or 1 to {count}")),
    }
}

/// The indices `selected` picks out of `0..count`: one, or all.
fn selection(selected: Option<usize>, count: usize) -> std::ops::Range<usize> {
    match selected {
        Some(index) => index..index + 1,
        None => 0..count,
    }
}

/// Sets the hand-file value that `axis` names to `value` (gamma modes by their code).
pub fn set_by_key(description: &mut HandDescription, axis: &str, value: f64) -> Result<(), String> {
    let finger_count = description.fingers.len();
    if let Some(rest) = axis.strip_prefix("fingers") {
        let (finger_part, field) = rest.split_once('.').ok_or_else(|| unknown_axis(axis))?;
        let finger_key = format!("fingers{finger_part}");
        let (name, finger) = indexed(axis, &finger_key, finger_count)?;
        if name != "fingers" {
            return Err(unknown_axis(axis));
        }
        for index in selection(finger, finger_count) {
            let tip = &mut description.fingers[index].fingertip;
            match field {
                "fingertip.friction" => tip.friction = value,
                "fingertip.torsional_friction" => tip.torsional_friction = value,
                "fingertip.stiffness_scale" => tip
                    .stiffness
                    .as_flattened_mut()
                    .iter_mut()
                    .for_each(|entry| *entry *= value),
                "fingertip.damping_scale" => tip
                    .damping
                    .as_flattened_mut()
                    .iter_mut()
                    .for_each(|entry| *entry *= value),
                _ => return Err(unknown_axis(axis)),
            }
        }
        return Ok(());
    }
    let controller = &mut description.controller;
    let key = axis.split('[').next().unwrap_or(axis);
    let gains = match key {
        "controller.position_gain" => Some(&mut controller.position_gain),
        "controller.velocity_gain" => Some(&mut controller.velocity_gain),
        _ => None,
    };
    if let Some(gains) = gains {
        let (_, dof) = indexed(axis, axis, gains.len())?;
        for index in selection(dof, gains.len()) {
            gains[index] = value;
        }
        return Ok(());
    }
    match axis {
        "object.mass" => description.object.mass = value,
        "controller.internal_force" => controller.internal_force = value,
        "controller.grasp_bandwidth" => controller.grasp_bandwidth = value,
        "controller.slip_threshold" => controller.slip_threshold = value,
        "controller.gamma_mode" if value.fract() != 0.0 => {
            return Err(format!("`{axis}` = {value}: not a gamma mode code"));
        }
        "controller.gamma_mode" => {
            controller.gamma_mode =
                GammaMode::from_code(value as i32).map_err(|error| format!("`{axis}`: {error}"))?;
        }
        // Anything else, an index on any of these included.
        _ => return Err(unknown_axis(axis)),
    }
    Ok(())
}

/// Whether the file at `path` is a hand file (it has `[[fingers]]`), not a scenario. An
/// unreadable or malformed file is not: the scenario loader then reports why.
pub fn is_hand_file(path: &Path) -> bool {
    std::fs::read_to_string(path)
        .ok()
        .and_then(|text| text.parse::<toml::Table>().ok())
        .is_some_and(|table| table.contains_key("fingers"))
}

/// A validated hand-file sweep: the base hand and every run's axis values (the plan's axes are
/// hand-file key paths).
#[derive(Clone, Debug)]
pub struct HandSweep {
    /// The sweep file's plan: its path, axes and runs.
    pub plan: SweepPlan,
    /// The base hand file.
    pub base: HandDescription,
    /// Length of every run (s): the sweep's `t_stop`, or the hand's task duration.
    pub t_stop: f64,
}

/// What one run of the hand's task gave.
#[derive(Clone, Debug, PartialEq)]
pub struct GraspMetrics {
    /// Smallest friction margin over every fingertip and sample (1; < 0: the force needs more
    /// friction than there is, 0 for an open contact).
    pub min_friction_margin: f64,
    /// Samples at which at least one fingertip was at slip risk.
    pub slip_risk_samples: u64,
    /// Smallest normal contact force over every fingertip and sample (N).
    pub min_normal_force: f64,
    /// Largest |desired - actual| per active object DOF, in the order of
    /// `object.degrees_of_freedom` (m or rad).
    pub max_error: Vec<f64>,
    /// Largest norm of the translation errors (m); 0 without translation DOFs.
    pub max_position_error: f64,
    /// Largest norm of the rotation errors (rad); 0 without rotation DOFs.
    pub max_rotation_error: f64,
    /// Samples taken, t = 0 included.
    pub samples: u64,
    /// When the integration diverged (s), if it did; the metrics cover the samples before.
    pub diverged_at: Option<f64>,
}

/// Accumulates [`GraspMetrics`] sample by sample.
struct GraspAccumulator {
    metrics: GraspMetrics,
    rotation: Vec<bool>,
}

impl GraspAccumulator {
    fn new(hand: &HandModel) -> GraspAccumulator {
        let rotation: Vec<bool> = hand
            .object_degrees_of_freedom()
            .iter()
            .map(|dof| dof.is_rotation())
            .collect();
        GraspAccumulator {
            metrics: GraspMetrics {
                min_friction_margin: f64::INFINITY,
                slip_risk_samples: 0,
                min_normal_force: f64::INFINITY,
                max_error: vec![0.0; rotation.len()],
                max_position_error: 0.0,
                max_rotation_error: 0.0,
                samples: 0,
                diverged_at: None,
            },
            rotation,
        }
    }

    fn add(&mut self, closed_loop: &GeneralClosedLoop) {
        let metrics = &mut self.metrics;
        let (hand, plant) = (closed_loop.hand(), closed_loop.plant());
        metrics.samples += 1;
        for &margin in closed_loop.friction_margins() {
            metrics.min_friction_margin = metrics.min_friction_margin.min(margin);
        }
        if closed_loop.slip_risk().iter().any(|&risk| risk) {
            metrics.slip_risk_samples += 1;
        }
        for finger in 0..hand.finger_count() {
            metrics.min_normal_force = metrics
                .min_normal_force
                .min(plant.contact_forces(finger)[0]);
        }
        let mut squared = [0.0; 2];
        for (index, (actual, desired)) in plant
            .object_coordinates(hand)
            .zip(closed_loop.desired())
            .enumerate()
        {
            let error = desired - actual;
            metrics.max_error[index] = metrics.max_error[index].max(error.abs());
            squared[usize::from(self.rotation[index])] += error * error;
        }
        metrics.max_position_error = metrics.max_position_error.max(squared[0].sqrt());
        metrics.max_rotation_error = metrics.max_rotation_error.max(squared[1].sqrt());
    }
}

/// The result of one run.
#[derive(Clone, Debug, PartialEq)]
pub struct HandRunResult {
    /// Index of the run in the plan's runs.
    pub run: usize,
    /// The run's axis values.
    pub values: Vec<f64>,
    /// Its grasp metrics.
    pub metrics: GraspMetrics,
}

impl HandSweep {
    /// Reads a sweep file whose base is a hand file and checks every run's hand file.
    pub fn load(path: &Path) -> Result<HandSweep, HandSweepError> {
        HandSweep::from_plan(SweepPlan::load(path)?)
    }

    /// The sweep of an expanded plan whose base is a hand file; every run's hand is checked.
    pub fn from_plan(plan: SweepPlan) -> Result<HandSweep, HandSweepError> {
        let base = HandDescription::load(&plan.base).map_err(|source| HandSweepError::Base {
            path: plan.path.clone(),
            source: Box::new(source),
        })?;
        let sweep = HandSweep {
            t_stop: plan.t_stop.unwrap_or(base.task.duration),
            plan,
            base,
        };
        for run in 0..sweep.plan.runs.len() {
            sweep.description(run)?;
        }
        Ok(sweep)
    }

    /// `"controller.internal_force = 3, fingers[*].fingertip.friction = 0.8"` for a run.
    pub fn assignment(&self, run: usize) -> String {
        self.plan
            .axes
            .iter()
            .zip(&self.plan.runs[run])
            .map(|(axis, value)| format!("{axis} = {value}"))
            .collect::<Vec<_>>()
            .join(", ")
    }

    fn run_error(&self, run: usize, what: String) -> HandSweepError {
        HandSweepError::Run {
            path: self.plan.path.clone(),
            run,
            assignment: self.assignment(run),
            what,
        }
    }

    /// The base hand with one run's values, checked as a hand file.
    pub fn description(&self, run: usize) -> Result<HandDescription, HandSweepError> {
        let mut description = self.base.clone();
        for (axis, &value) in self.plan.axes.iter().zip(&self.plan.runs[run]) {
            set_by_key(&mut description, axis, value).map_err(|what| self.run_error(run, what))?;
        }
        description
            .validate("hand")
            .map_err(|error| self.run_error(run, error.to_string()))?;
        Ok(description)
    }
}
