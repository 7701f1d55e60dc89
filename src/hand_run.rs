//! A hand file's run through the general closed loop of Fig. 2, sampled once per control
//! period: the rows of `softfinger hand`'s CSV and of the Python package's `hand()`.

use std::path::Path;

use crate::general::{
    GeneralClosedLoop, GeneralError, HandDescription, HandFileError, HandModel, JointInfo,
    ObjectDegreeOfFreedom, ObjectPose,
};
use crate::simulation::check_sample_count;
use crate::GammaMode;

/// A hand file that cannot be run.
#[derive(Debug, thiserror::Error)]
pub enum HandRunError {
    /// The file cannot be read or parsed, or describes no valid hand.
    #[error(transparent)]
    File(#[from] HandFileError),
    /// The hand cannot be run as asked.
    #[error("{origin}: {what}")]
    Invalid {
        /// The file (or text) the hand came from.
        origin: String,
        /// What is wrong.
        what: String,
    },
}

/// The loop's outputs at one sample instant.
#[derive(Clone, Debug, PartialEq)]
pub struct HandRow {
    /// Sample time (s).
    pub time: f64,
    /// Desired coordinates of the active DOFs (m or rad).
    pub desired: Vec<f64>,
    /// Actual coordinates of the active DOFs (m or rad; rotations as the rotation vector
    /// relative to the initial orientation).
    pub actual: Vec<f64>,
    /// Normal contact force per fingertip on the object (N).
    pub normal_force: Vec<f64>,
    /// Friction margin per fingertip (1): 1 - the larger of the tangential and torsional
    /// friction ratios.
    pub friction_margin: Vec<f64>,
    /// Whether the margin is below the hand's slip threshold.
    pub slip_risk: Vec<bool>,
    /// Joint generalised forces held from this sample (N m or N).
    pub torques: Vec<f64>,
    /// Joint positions phi (rad or m).
    pub joint_positions: Vec<f64>,
    /// Object pose: centre of mass (m) and orientation quaternion [w, x, y, z].
    pub object_pose: ObjectPose,
    /// Per fingertip, the deformation in its contact frame (m, m, m, rad), eq. (3).
    pub deformation: Vec<[f64; 4]>,
    /// Per fingertip, the contact force on the object in its contact frame (N, N, N, N m).
    pub contact_force: Vec<[f64; 4]>,
    /// Per fingertip, whether it touches the object.
    pub contact: Vec<bool>,
}

/// A hand description and the closed-loop run it produced.
#[derive(Clone, Debug)]
pub struct HandRun {
    /// The hand file, with the gamma mode the run used.
    pub description: HandDescription,
    /// The object's active DOFs, in column order.
    pub degrees_of_freedom: Vec<ObjectDegreeOfFreedom>,
    /// Every joint of every finger, in column order.
    pub joints: Vec<JointInfo>,
    /// One row per control period from t = 0.
    pub rows: Vec<HandRow>,
    /// When the integration diverged (s), if it did; the rows stop there.
    pub diverged_at: Option<f64>,
}

impl HandRun {
    /// Loads the hand file at `path` and runs it (see [`HandRun::run`]).
    pub fn load(
        path: &Path,
        gamma: Option<GammaMode>,
        t_stop: Option<f64>,
    ) -> Result<HandRun, HandRunError> {
        let description = HandDescription::load(path)?;
        HandRun::run(description, &path.display().to_string(), gamma, t_stop)
    }

    /// Overrides the description's gamma mode if asked and runs its closed loop to `t_stop`
    /// (s), or over its task's duration; `origin` (a path or a label) starts every message.
    pub fn run(
        mut description: HandDescription,
        origin: &str,
        gamma: Option<GammaMode>,
        t_stop: Option<f64>,
    ) -> Result<HandRun, HandRunError> {
        if let Some(mode) = gamma {
            description.controller.gamma_mode = mode;
        }
        let invalid = |what: String| HandRunError::Invalid {
            origin: origin.to_owned(),
            what,
        };
        let hand = HandModel::new(&description)?;
        let t_stop = t_stop.unwrap_or(hand.task_duration());
        check_sample_count(t_stop, hand.control_period()).map_err(invalid)?;
        let periods = (t_stop / hand.control_period()).round();
        let failure = |error: GeneralError| invalid(error.to_string());
        let mut closed_loop = GeneralClosedLoop::new(&hand).map_err(failure)?;
        let mut rows = vec![row(&closed_loop)];
        let mut diverged_at = None;
        for _ in 0..periods as u64 {
            match closed_loop.step() {
                Ok(()) => rows.push(row(&closed_loop)),
                Err(GeneralError::Diverged { time }) => {
                    diverged_at = Some(time);
                    break;
                }
                Err(error) => return Err(failure(error)),
            }
        }
        Ok(HandRun {
            degrees_of_freedom: hand.object_degrees_of_freedom().to_vec(),
            joints: hand.joints().to_vec(),
            description,
            rows,
            diverged_at,
        })
    }

    /// Number of fingers.
    pub fn finger_count(&self) -> usize {
        self.description.fingers.len()
    }

    /// The file name stem of the outputs: the hand's name and the gamma mode.
    pub fn stem(&self) -> String {
        format!(
            "{}-{}",
            self.description.name,
            self.description.controller.gamma_mode.name()
        )
    }

    /// The column names: `time`, per active DOF `<dof>_d`, `<dof>`, `e_<dof>`, per fingertip
    /// `f_n[i]`, `friction_margin[i]`, `slip_risk[i]`, per joint `tau[finger.joint]`; then the
    /// plant's state under the names of the hand's FMU variables (what `softfinger view`
    /// draws): per joint `finger[i].joint[j].phi`, `object.position[1..3]`,
    /// `object.orientation[1..4]`, per fingertip `finger[i].deformation[1..4]`,
    /// `finger[i].contact_force[1..4]` and `finger[i].contact`.
    pub fn column_names(&self) -> Vec<String> {
        let mut names = vec!["time".to_string()];
        for dof in &self.degrees_of_freedom {
            let name = dof.name();
            names.extend([format!("{name}_d"), name.to_string(), format!("e_{name}")]);
        }
        for i in 1..=self.finger_count() {
            names.extend([
                format!("f_n[{i}]"),
                format!("friction_margin[{i}]"),
                format!("slip_risk[{i}]"),
            ]);
        }
        names.extend(self.joints.iter().map(torque_label));
        names.extend(
            self.joints
                .iter()
                .map(|joint| format!("finger[{}].joint[{}].phi", joint.finger, joint.index)),
        );
        names.extend((1..=3).map(|k| format!("object.position[{k}]")));
        names.extend((1..=4).map(|k| format!("object.orientation[{k}]")));
        for i in 1..=self.finger_count() {
            names.extend((1..=4).map(|k| format!("finger[{i}].deformation[{k}]")));
            names.extend((1..=4).map(|k| format!("finger[{i}].contact_force[{k}]")));
            names.push(format!("finger[{i}].contact"));
        }
        names
    }

    /// Each row's values in the order of [`HandRun::column_names`]; slip risk is 1 or 0.
    pub fn row_values(&self) -> impl Iterator<Item = Vec<f64>> + '_ {
        self.rows.iter().map(|row| {
            let mut values = vec![row.time];
            for (desired, actual) in row.desired.iter().zip(&row.actual) {
                values.extend([*desired, *actual, desired - actual]);
            }
            for i in 0..self.finger_count() {
                values.extend([
                    row.normal_force[i],
                    row.friction_margin[i],
                    f64::from(u8::from(row.slip_risk[i])),
                ]);
            }
            values.extend(&row.torques);
            values.extend(&row.joint_positions);
            values.extend(row.object_pose.position);
            values.extend(row.object_pose.orientation);
            for i in 0..self.finger_count() {
                values.extend(row.deformation[i]);
                values.extend(row.contact_force[i]);
                values.push(f64::from(u8::from(row.contact[i])));
            }
            values
        })
    }
}

/// `tau[finger.joint]`, both 1-based.
pub fn torque_label(joint: &JointInfo) -> String {
    format!("tau[{}.{}]", joint.finger, joint.index)
}

/// The loop's outputs at its latest sample.
fn row(closed_loop: &GeneralClosedLoop) -> HandRow {
    let hand = closed_loop.hand();
    let plant = closed_loop.plant();
    HandRow {
        time: closed_loop.time(),
        desired: closed_loop.desired().to_vec(),
        actual: plant.object_coordinates(hand).collect(),
        normal_force: (0..hand.finger_count())
            .map(|finger| plant.contact_forces(finger)[0])
            .collect(),
        friction_margin: closed_loop.friction_margins().to_vec(),
        slip_risk: closed_loop.slip_risk().to_vec(),
        torques: closed_loop.torques().to_vec(),
        joint_positions: plant.joint_positions().to_vec(),
        object_pose: plant.object_pose(),
        deformation: (0..hand.finger_count())
            .map(|finger| plant.deformation(finger))
            .collect(),
        contact_force: (0..hand.finger_count())
            .map(|finger| plant.contact_forces(finger))
            .collect(),
        contact: (0..hand.finger_count())
            .map(|finger| plant.in_contact(finger))
            .collect(),
    }
}
