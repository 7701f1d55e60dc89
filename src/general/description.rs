//! Hand description files (TOML): fingers, fingertips, the object, the controller and the task.
//! `examples/hands/*.toml` are the shipped hands. Value checks name the key with its path
//! (`fingers[2].joints[1].axis`); syntax and type errors come from the TOML parser with the
//! line and the key.

use std::path::Path;

use serde::{Deserialize, Serialize};

use super::error::{invalid, HandFileError};
use super::joint::JointKind;
use super::object::ObjectDegreeOfFreedom;
use crate::parameters::{GammaMode, Parameters};

/// A 3-vector in a TOML file.
pub type Vector3Field = [f64; 3];
/// A 3x3 matrix in a TOML file, row by row.
pub type Matrix3Field = [[f64; 3]; 3];
/// A 4x4 matrix in a TOML file, row by row (contact frame: x = normal, y, z, phi).
pub type Matrix4Field = [[f64; 4]; 4];

/// The plant's default local error bound: every shipped hand's object pose stays within
/// 1e-9 m and 1e-8 rad of a converged reference over its task (docs/general-model.md Sec. 6).
pub const DEFAULT_INTEGRATOR_TOLERANCE: f64 = 1e-10;

fn default_gravity() -> Vector3Field {
    [0.0, 0.0, -9.81]
}
fn default_slip_threshold() -> f64 {
    0.1
}
fn default_accel_fraction() -> f64 {
    0.25
}

/// The whole hand file.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct HandDescription {
    /// Identifier of the hand ([A-Za-z_][A-Za-z0-9_]*), used for FMU model names.
    pub name: String,
    /// What the hand is.
    #[serde(default)]
    pub description: String,
    /// Control period T_c (s): sample and zero-order hold of the joint torques.
    pub control_period: f64,
    /// Local error bound of the plant's adaptive integrator (Dormand-Prince 5(4)), mixed
    /// absolute and relative per state component (1e-14 to 1e-3; default
    /// [`DEFAULT_INTEGRATOR_TOLERANCE`]). Not with `integrator_substeps`.
    #[serde(default)]
    pub integrator_tolerance: Option<f64>,
    /// Fixed RK4 substeps per control period instead (1-4096), for studies of the integration
    /// error. Not with `integrator_tolerance`.
    #[serde(default)]
    pub integrator_substeps: Option<usize>,
    /// Whether gravity acts on the object and the finger links.
    #[serde(default)]
    pub gravity: bool,
    /// Gravitational acceleration in the world frame (m/s^2), default [0, 0, -9.81].
    #[serde(default = "default_gravity")]
    pub gravity_acceleration: Vector3Field,
    /// The rigid object.
    pub object: ObjectDescription,
    /// The fingers, finger 1 first.
    pub fingers: Vec<FingerDescription>,
    /// The controller of eq. (33).
    pub controller: ControllerDescription,
    /// The desired object motion.
    pub task: TaskDescription,
}

/// The rigid object. Its frame's origin is its centre of mass.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ObjectDescription {
    /// Mass m_o (kg).
    pub mass: f64,
    /// Inertia tensor about the centre of mass in the object frame (kg m^2), symmetric
    /// positive definite.
    pub inertia: Matrix3Field,
    /// Initial position of the centre of mass in the world (m).
    pub position: Vector3Field,
    /// Initial orientation as a rotation vector (axis times angle, rad), object to world.
    #[serde(default)]
    pub orientation: Vector3Field,
    /// The object degrees of freedom that move ("x", "y", "z", "rx", "ry", "rz"); the others
    /// are held (the object is on a frictionless guide in them).
    pub degrees_of_freedom: Vec<ObjectDegreeOfFreedom>,
}

/// One finger: a base pose, a serial chain, a fingertip and where it touches the object.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct FingerDescription {
    /// Position of the finger's base frame in the world (m).
    pub base_position: Vector3Field,
    /// Orientation of the base frame, rotation vector (rad).
    #[serde(default)]
    pub base_orientation: Vector3Field,
    /// Starting guess of the joint positions (rad or m) for placing the fingertip at its
    /// initial deformation; one per joint.
    pub initial_joint_positions: Vec<f64>,
    /// The chain, base to tip (1 to 4 joints).
    pub joints: Vec<JointDescription>,
    /// The soft fingertip at the end of the chain.
    pub fingertip: FingertipDescription,
    /// The contact on the object.
    pub contact: ContactDescription,
}

/// One joint and the link it moves.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct JointDescription {
    /// "revolute" or "prismatic".
    pub kind: JointKind,
    /// Joint axis in the frame before the joint (unit length after normalisation).
    pub axis: Vector3Field,
    /// Translation from the previous frame (the base, or the previous link) to this joint,
    /// in the previous frame (m).
    #[serde(default)]
    pub offset: Vector3Field,
    /// Mass of the link moved by this joint (kg).
    pub link_mass: f64,
    /// Centre of mass of the link in the joint's frame (m).
    #[serde(default)]
    pub link_center_of_mass: Vector3Field,
    /// Inertia of the link about its centre of mass, in the joint's frame (kg m^2).
    #[serde(default)]
    pub link_inertia: Matrix3Field,
    /// Rotor inertia of the joint's motor, I_m (kg m^2).
    #[serde(default)]
    pub motor_inertia: f64,
    /// Joint travel per motor radian, D (rad/rad or m/rad); the motor adds I_m / D^2.
    pub transmission: f64,
}

/// The soft fingertip (eq. 2): a sphere with 4-DOF spring-damper contact.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct FingertipDescription {
    /// Centre of the fingertip sphere in the last joint's frame (m).
    #[serde(default)]
    pub offset: Vector3Field,
    /// Direction in which the fingertip presses, in the last joint's frame; its rotation rate
    /// about this axis is the fingertip's phi rate.
    pub axis: Vector3Field,
    /// Radius r_tip (m).
    pub radius: f64,
    /// Stiffness K in the contact frame [normal, tangent 1, tangent 2, phi] (N/m, N/rad,
    /// N m/rad), symmetric positive semi-definite. A direction whose row and column are zero
    /// in K and B is free.
    pub stiffness: Matrix4Field,
    /// Damping B in the contact frame (N s/m, N m s/rad), symmetric positive semi-definite.
    pub damping: Matrix4Field,
    /// Coulomb friction coefficient mu: tangential force <= mu f_n.
    pub friction: f64,
    /// Torsional friction coefficient (m): moment about the normal <= this times f_n.
    pub torsional_friction: f64,
    /// Deformation at t = 0 in the contact frame (m, m, m, rad); when absent it follows from
    /// the generalised eq. (34) grasp forces of the controller section.
    #[serde(default)]
    pub initial_deformation: Option<[f64; 4]>,
}

/// Where a fingertip touches the object, in the object frame.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ContactDescription {
    /// Contact point on the object's surface (m).
    pub point: Vector3Field,
    /// Outward surface normal there; the contact frame's x axis is its opposite (into the
    /// object).
    pub normal: Vector3Field,
    /// First tangent (contact frame y); when absent one is chosen.
    #[serde(default)]
    pub tangent: Option<Vector3Field>,
}

/// Gains and options of the controller (eq. 33).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ControllerDescription {
    /// Kp per active object DOF (1/s^2).
    pub position_gain: Vec<f64>,
    /// Kv per active object DOF (1/s).
    pub velocity_gain: Vec<f64>,
    /// none, model, planned or delayed (as in the planar core).
    pub gamma_mode: GammaMode,
    /// Magnitude of the internal grasp forces (N), generalised eq. (34): the mean normal
    /// component of f_int in the null space of the grasp map.
    #[serde(default)]
    pub internal_force: f64,
    /// Bandwidth of the internal-force regulation (rad/s); 0 leaves the internal forces to
    /// the plant, as the paper's controller does.
    #[serde(default)]
    pub grasp_bandwidth: f64,
    /// Friction margin below which a fingertip is flagged at slip risk (0 to 1).
    #[serde(default = "default_slip_threshold")]
    pub slip_threshold: f64,
}

/// The desired object motion: trapezoidal moves per DOF (the planar planner's profile), from
/// the DOF's initial value.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TaskDescription {
    /// Length of a run (s).
    pub duration: f64,
    /// Moves; a DOF without a move is held at its initial value.
    #[serde(default)]
    pub moves: Vec<MoveDescription>,
}

/// One rest-to-rest move of one DOF.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct MoveDescription {
    /// The DOF that moves (must be active).
    pub degree_of_freedom: ObjectDegreeOfFreedom,
    /// Distance (m) or angle (rad).
    pub travel: f64,
    /// Duration of the move (s).
    pub t_move: f64,
    /// Share of t_move accelerating (and braking), (0, 0.5].
    #[serde(default = "default_accel_fraction")]
    pub accel_fraction: f64,
    /// Start of the move (s).
    #[serde(default)]
    pub t_start: f64,
}

fn check_finite(origin: &str, key: &str, values: &[f64]) -> Result<(), HandFileError> {
    match values.iter().find(|v| !v.is_finite()) {
        Some(value) => Err(invalid(
            origin,
            key,
            format!("{value} is not a finite number"),
        )),
        None => Ok(()),
    }
}

fn check_range(
    origin: &str,
    key: &str,
    value: f64,
    ok: bool,
    bound: &str,
) -> Result<(), HandFileError> {
    check_finite(origin, key, &[value])?;
    if ok {
        Ok(())
    } else {
        Err(invalid(origin, key, format!("{value}: {bound}")))
    }
}

fn check_nonzero_vector(origin: &str, key: &str, v: &Vector3Field) -> Result<(), HandFileError> {
    check_finite(origin, key, v)?;
    if v.iter().map(|x| x * x).sum::<f64>() < 1e-24 {
        return Err(invalid(origin, key, "must be a non-zero direction"));
    }
    Ok(())
}

fn check_symmetric_psd<const N: usize>(
    origin: &str,
    key: &str,
    rows: &[[f64; N]; N],
    definite: bool,
) -> Result<(), HandFileError> {
    check_finite(origin, key, rows.as_flattened())?;
    let matrix = nalgebra::DMatrix::<f64>::from_fn(N, N, |i, j| rows[i][j]);
    let scale = matrix.amax().max(f64::MIN_POSITIVE);
    if (&matrix - matrix.transpose()).amax() > 1e-12 * scale {
        return Err(invalid(origin, key, "must be symmetric"));
    }
    let smallest = matrix.symmetric_eigen().eigenvalues.min();
    if definite && smallest <= 1e-12 * scale {
        return Err(invalid(origin, key, "must be positive definite"));
    }
    if smallest < -1e-12 * scale {
        return Err(invalid(
            origin,
            key,
            format!("must be positive semi-definite (eigenvalue {smallest:e})"),
        ));
    }
    Ok(())
}

impl HandDescription {
    /// Parses and checks hand-file text; `origin` (a path or a label) starts every message.
    pub fn parse(text: &str, origin: &str) -> Result<HandDescription, HandFileError> {
        let description: HandDescription =
            toml::from_str(text).map_err(|source| HandFileError::Syntax {
                origin: origin.to_owned(),
                source: Box::new(source),
            })?;
        description.validate(origin)?;
        Ok(description)
    }

    /// Reads, parses and checks a hand file.
    pub fn load(path: &Path) -> Result<HandDescription, HandFileError> {
        let text = std::fs::read_to_string(path).map_err(|source| HandFileError::Read {
            path: path.to_owned(),
            source,
        })?;
        HandDescription::parse(&text, &path.display().to_string())
    }

    /// Checks every value that can be checked without building the model (ranges, lengths,
    /// symmetry, names); [`super::Hand::new`] checks the rest (reachability, rank).
    pub fn validate(&self, origin: &str) -> Result<(), HandFileError> {
        let mut characters = self.name.chars();
        let identifier = characters
            .next()
            .is_some_and(|c| c.is_ascii_alphabetic() || c == '_')
            && characters.all(|c| c.is_ascii_alphanumeric() || c == '_');
        if !identifier {
            return Err(invalid(
                origin,
                "name",
                format!(
                    "`{}` is not an identifier ([A-Za-z_][A-Za-z0-9_]*)",
                    self.name
                ),
            ));
        }
        check_range(
            origin,
            "control_period",
            self.control_period,
            self.control_period > 0.0,
            "must be > 0 s",
        )?;
        match (self.integrator_tolerance, self.integrator_substeps) {
            (Some(_), Some(_)) => {
                return Err(invalid(
                    origin,
                    "integrator_substeps",
                    "give either integrator_tolerance (adaptive steps) or integrator_substeps \
                     (fixed RK4 steps), not both",
                ))
            }
            (Some(tolerance), None) => check_range(
                origin,
                "integrator_tolerance",
                tolerance,
                (1e-14..=1e-3).contains(&tolerance),
                "must lie in [1e-14, 1e-3]",
            )?,
            (None, Some(substeps)) if !(1..=4096).contains(&substeps) => {
                return Err(invalid(
                    origin,
                    "integrator_substeps",
                    format!("{substeps}: must lie in 1..=4096"),
                ))
            }
            _ => {}
        }
        check_finite(origin, "gravity_acceleration", &self.gravity_acceleration)?;
        let object = &self.object;
        check_range(
            origin,
            "object.mass",
            object.mass,
            object.mass > 0.0,
            "must be > 0 kg",
        )?;
        check_symmetric_psd(origin, "object.inertia", &object.inertia, true)?;
        check_finite(origin, "object.position", &object.position)?;
        check_finite(origin, "object.orientation", &object.orientation)?;
        let dofs = &object.degrees_of_freedom;
        if dofs.is_empty() {
            return Err(invalid(
                origin,
                "object.degrees_of_freedom",
                "name at least one DOF",
            ));
        }
        for (index, dof) in dofs.iter().enumerate() {
            if dofs[..index].contains(dof) {
                return Err(invalid(
                    origin,
                    "object.degrees_of_freedom",
                    format!("`{}` is listed twice", dof.name()),
                ));
            }
        }
        if self.fingers.is_empty() {
            return Err(invalid(
                origin,
                "fingers",
                "the hand needs at least one finger",
            ));
        }
        for (index, finger) in self.fingers.iter().enumerate() {
            finger.validate(origin, &format!("fingers[{}]", index + 1))?;
        }
        let controller = &self.controller;
        for (key, gains) in [
            ("controller.position_gain", &controller.position_gain),
            ("controller.velocity_gain", &controller.velocity_gain),
        ] {
            if gains.len() != dofs.len() {
                return Err(invalid(
                    origin,
                    key,
                    format!(
                        "has {} values for {} active object DOFs: one per DOF",
                        gains.len(),
                        dofs.len()
                    ),
                ));
            }
            for &gain in gains.iter() {
                check_range(origin, key, gain, gain >= 0.0, "must be >= 0")?;
            }
        }
        for (key, value) in [
            ("controller.internal_force", controller.internal_force),
            ("controller.grasp_bandwidth", controller.grasp_bandwidth),
        ] {
            check_range(origin, key, value, value >= 0.0, "must be >= 0")?;
        }
        check_range(
            origin,
            "controller.slip_threshold",
            controller.slip_threshold,
            (0.0..1.0).contains(&controller.slip_threshold),
            "must lie in [0, 1)",
        )?;
        let task = &self.task;
        check_range(
            origin,
            "task.duration",
            task.duration,
            task.duration > 0.0,
            "must be > 0 s",
        )?;
        for (index, step) in task.moves.iter().enumerate() {
            let key = format!("task.moves[{}]", index + 1);
            if !dofs.contains(&step.degree_of_freedom) {
                return Err(invalid(
                    origin,
                    format!("{key}.degree_of_freedom"),
                    format!(
                        "`{}` is not among object.degrees_of_freedom",
                        step.degree_of_freedom.name()
                    ),
                ));
            }
            let trajectory = crate::trajectory::TrapezoidalTrajectory {
                x_start: 0.0,
                x_travel: step.travel,
                t_move: step.t_move,
                accel_fraction: step.accel_fraction,
                t_start: step.t_start,
            };
            trajectory.validate().map_err(|error| {
                let message = error.to_string();
                // The trajectory's own names map onto the move's keys.
                let field = ["x_travel", "t_move", "accel_fraction", "t_start"]
                    .into_iter()
                    .find(|name| message.starts_with(name))
                    .map(|name| if name == "x_travel" { "travel" } else { name })
                    .unwrap_or("travel");
                invalid(origin, format!("{key}.{field}"), message)
            })?;
        }
        Ok(())
    }
}

impl FingerDescription {
    fn validate(&self, origin: &str, key: &str) -> Result<(), HandFileError> {
        check_finite(origin, &format!("{key}.base_position"), &self.base_position)?;
        check_finite(
            origin,
            &format!("{key}.base_orientation"),
            &self.base_orientation,
        )?;
        if self.joints.is_empty() || self.joints.len() > 4 {
            return Err(invalid(
                origin,
                format!("{key}.joints"),
                format!("a finger has 1 to 4 joints, got {}", self.joints.len()),
            ));
        }
        if self.initial_joint_positions.len() != self.joints.len() {
            return Err(invalid(
                origin,
                format!("{key}.initial_joint_positions"),
                format!(
                    "has {} values for {} joints",
                    self.initial_joint_positions.len(),
                    self.joints.len()
                ),
            ));
        }
        check_finite(
            origin,
            &format!("{key}.initial_joint_positions"),
            &self.initial_joint_positions,
        )?;
        for (index, joint) in self.joints.iter().enumerate() {
            let key = format!("{key}.joints[{}]", index + 1);
            check_nonzero_vector(origin, &format!("{key}.axis"), &joint.axis)?;
            check_finite(origin, &format!("{key}.offset"), &joint.offset)?;
            check_finite(
                origin,
                &format!("{key}.link_center_of_mass"),
                &joint.link_center_of_mass,
            )?;
            check_range(
                origin,
                &format!("{key}.link_mass"),
                joint.link_mass,
                joint.link_mass >= 0.0,
                "must be >= 0 kg",
            )?;
            check_symmetric_psd(
                origin,
                &format!("{key}.link_inertia"),
                &joint.link_inertia,
                false,
            )?;
            check_range(
                origin,
                &format!("{key}.motor_inertia"),
                joint.motor_inertia,
                joint.motor_inertia >= 0.0,
                "must be >= 0 kg m^2",
            )?;
            check_range(
                origin,
                &format!("{key}.transmission"),
                joint.transmission,
                joint.transmission != 0.0,
                "must be non-zero (joint travel per motor radian)",
            )?;
        }
        let tip = &self.fingertip;
        let tip_key = format!("{key}.fingertip");
        check_finite(origin, &format!("{tip_key}.offset"), &tip.offset)?;
        check_nonzero_vector(origin, &format!("{tip_key}.axis"), &tip.axis)?;
        check_range(
            origin,
            &format!("{tip_key}.radius"),
            tip.radius,
            tip.radius >= 0.0,
            "must be >= 0 m",
        )?;
        check_symmetric_psd(
            origin,
            &format!("{tip_key}.stiffness"),
            &tip.stiffness,
            false,
        )?;
        check_symmetric_psd(origin, &format!("{tip_key}.damping"), &tip.damping, false)?;
        if tip.stiffness[0][0] <= 0.0 && tip.damping[0][0] <= 0.0 {
            return Err(invalid(
                origin,
                format!("{tip_key}.stiffness"),
                "the normal direction (row 1) needs stiffness or damping: the contact acts through it",
            ));
        }
        check_range(
            origin,
            &format!("{tip_key}.friction"),
            tip.friction,
            tip.friction > 0.0,
            "must be > 0",
        )?;
        check_range(
            origin,
            &format!("{tip_key}.torsional_friction"),
            tip.torsional_friction,
            tip.torsional_friction >= 0.0,
            "must be >= 0 m",
        )?;
        if let Some(deformation) = &tip.initial_deformation {
            check_finite(
                origin,
                &format!("{tip_key}.initial_deformation"),
                deformation,
            )?;
        }
        let contact_key = format!("{key}.contact");
        check_finite(origin, &format!("{contact_key}.point"), &self.contact.point)?;
        check_nonzero_vector(
            origin,
            &format!("{contact_key}.normal"),
            &self.contact.normal,
        )?;
        if let Some(tangent) = &self.contact.tangent {
            let tangent_key = format!("{contact_key}.tangent");
            check_nonzero_vector(origin, &tangent_key, tangent)?;
            let n = nalgebra::Vector3::from(self.contact.normal).normalize();
            let t = nalgebra::Vector3::from(*tangent).normalize();
            if n.dot(&t).abs() > 1e-9 {
                return Err(invalid(
                    origin,
                    tangent_key,
                    "must be perpendicular to the normal",
                ));
            }
        }
        Ok(())
    }
}

impl HandDescription {
    /// The planar hand of the core (fingers along x, each one prismatic joint driven through
    /// its transmission) as a general hand: contact x only, object x only, no gravity, the
    /// planar controller's gains and gamma mode, its trapezoidal move as the task.
    pub fn from_planar(parameters: &Parameters) -> HandDescription {
        let fingers = parameters
            .fingers
            .iter()
            .zip(&parameters.fingertips)
            .zip(&parameters.object.contacts)
            .map(|((finger, tip), contact)| {
                let side = contact.side.sign();
                let mut stiffness = [[0.0; 4]; 4];
                stiffness[0][0] = tip.normal_stiffness();
                let mut damping = [[0.0; 4]; 4];
                damping[0][0] = tip.normal_damping();
                FingerDescription {
                    base_position: [0.0; 3],
                    base_orientation: [0.0; 3],
                    initial_joint_positions: vec![0.0],
                    joints: vec![JointDescription {
                        kind: JointKind::Prismatic,
                        axis: [1.0, 0.0, 0.0],
                        offset: [0.0; 3],
                        link_mass: finger.mass,
                        link_center_of_mass: [0.0; 3],
                        link_inertia: [[0.0; 3]; 3],
                        motor_inertia: finger.motor_inertia,
                        transmission: finger.transmission,
                    }],
                    fingertip: FingertipDescription {
                        offset: [0.0; 3],
                        axis: [side, 0.0, 0.0],
                        radius: tip.radius,
                        stiffness,
                        damping,
                        friction: 1.0,
                        torsional_friction: 0.01,
                        // The planar d is along +x; the contact frame's x points into the
                        // object, so a left fingertip (side +1) keeps its sign, a right one
                        // flips it: both are compressed when positive.
                        initial_deformation: Some([
                            side * tip.initial_deformation[0],
                            0.0,
                            0.0,
                            0.0,
                        ]),
                    },
                    contact: ContactDescription {
                        point: [-side * contact.half_width, 0.0, 0.0],
                        normal: [-side, 0.0, 0.0],
                        tangent: Some([0.0, 1.0, 0.0]),
                    },
                }
            })
            .collect();
        let trajectory = &parameters.trajectory;
        let controller = &parameters.controller;
        let translation = parameters.object.initial_pose.translation.vector;
        let rotation = parameters.object.initial_pose.rotation.scaled_axis();
        HandDescription {
            name: "kim_two_finger".into(),
            description: "The paper's two-finger hand (Sec. 4.1, Fig. 3) as a general hand".into(),
            control_period: controller.period,
            integrator_tolerance: None,
            integrator_substeps: None,
            gravity: false,
            gravity_acceleration: default_gravity(),
            object: ObjectDescription {
                mass: parameters.object.mass,
                // The x-only object never rotates; any positive inertia gives the same motion.
                inertia: [[1e-3, 0.0, 0.0], [0.0, 1e-3, 0.0], [0.0, 0.0, 1e-3]],
                position: [translation.x, translation.y, translation.z],
                orientation: [rotation.x, rotation.y, rotation.z],
                degrees_of_freedom: vec![ObjectDegreeOfFreedom::X],
            },
            fingers,
            controller: ControllerDescription {
                position_gain: vec![controller.position_gain],
                velocity_gain: vec![controller.velocity_gain],
                gamma_mode: controller.gamma_mode,
                internal_force: 0.0,
                grasp_bandwidth: 0.0,
                slip_threshold: default_slip_threshold(),
            },
            task: TaskDescription {
                duration: trajectory.t_start + trajectory.t_move,
                moves: vec![MoveDescription {
                    degree_of_freedom: ObjectDegreeOfFreedom::X,
                    travel: trajectory.x_travel,
                    t_move: trajectory.t_move,
                    accel_fraction: trajectory.accel_fraction,
                    t_start: trajectory.t_start,
                }],
            },
        }
    }

    /// A generated hand for scaling studies: `finger_count` (>= 2) three-joint fingers (yaw,
    /// pitch, pitch) spaced evenly around the equator of a sphere of radius 0.04 m, pressing
    /// towards its centre; the object moves in x, y, z and rz; no gravity; model gamma; a
    /// 5 mm move in x over 1 s.
    pub fn fingers_around_sphere(finger_count: usize) -> HandDescription {
        let sphere_radius = 0.04;
        let link = 0.05;
        let elbow: f64 = 30f64.to_radians();
        let tip_radius = 0.01;
        let normal_force = 2.0;
        let (normal_stiffness, tangent_stiffness) = (1000.0, 500.0);
        let reach = 2.0 * link * elbow.cos();
        let distance = sphere_radius + tip_radius + reach - normal_force / normal_stiffness;
        let fingers = (0..finger_count)
            .map(|i| {
                let angle = 2.0 * std::f64::consts::PI * i as f64 / finger_count as f64;
                let (sin, cos) = angle.sin_cos();
                // The base's x axis points at the sphere's centre.
                let yaw = angle + std::f64::consts::PI;
                let joint =
                    |axis: Vector3Field, offset: Vector3Field, mass: f64| JointDescription {
                        kind: JointKind::Revolute,
                        axis,
                        offset,
                        link_mass: mass,
                        link_center_of_mass: [if mass > 0.0 { link / 2.0 } else { 0.0 }, 0.0, 0.0],
                        link_inertia: [[1e-6, 0.0, 0.0], [0.0, 2e-5, 0.0], [0.0, 0.0, 2e-5]],
                        motor_inertia: 1e-6,
                        transmission: 0.01,
                    };
                let mut stiffness = [[0.0; 4]; 4];
                stiffness[0][0] = normal_stiffness;
                stiffness[1][1] = tangent_stiffness;
                stiffness[2][2] = tangent_stiffness;
                FingerDescription {
                    base_position: [distance * cos, distance * sin, 0.0],
                    base_orientation: [0.0, 0.0, yaw],
                    initial_joint_positions: vec![0.0, elbow, -2.0 * elbow],
                    joints: vec![
                        joint([0.0, 0.0, 1.0], [0.0; 3], 0.02),
                        joint([0.0, 1.0, 0.0], [0.0; 3], 0.03),
                        joint([0.0, 1.0, 0.0], [link, 0.0, 0.0], 0.03),
                    ],
                    fingertip: FingertipDescription {
                        offset: [link, 0.0, 0.0],
                        axis: [elbow.cos(), 0.0, -elbow.sin()],
                        radius: tip_radius,
                        stiffness,
                        damping: [[0.0; 4]; 4],
                        friction: 0.8,
                        torsional_friction: 0.005,
                        initial_deformation: None,
                    },
                    contact: ContactDescription {
                        point: [sphere_radius * cos, sphere_radius * sin, 0.0],
                        normal: [cos, sin, 0.0],
                        tangent: Some([0.0, 0.0, 1.0]),
                    },
                }
            })
            .collect();
        let dofs = [
            ObjectDegreeOfFreedom::X,
            ObjectDegreeOfFreedom::Y,
            ObjectDegreeOfFreedom::Z,
            ObjectDegreeOfFreedom::Rz,
        ];
        HandDescription {
            name: format!("sphere_{finger_count}_fingers"),
            description: "generated: fingers around a sphere".into(),
            control_period: 0.002,
            integrator_tolerance: None,
            integrator_substeps: None,
            gravity: false,
            gravity_acceleration: default_gravity(),
            object: ObjectDescription {
                mass: 0.3,
                inertia: [[1.9e-4, 0.0, 0.0], [0.0, 1.9e-4, 0.0], [0.0, 0.0, 1.9e-4]],
                position: [0.0; 3],
                orientation: [0.0; 3],
                degrees_of_freedom: dofs.to_vec(),
            },
            fingers,
            controller: ControllerDescription {
                position_gain: vec![50.0; dofs.len()],
                velocity_gain: vec![10.0; dofs.len()],
                gamma_mode: GammaMode::Model,
                internal_force: normal_force,
                grasp_bandwidth: 0.0,
                slip_threshold: default_slip_threshold(),
            },
            task: TaskDescription {
                duration: 1.0,
                moves: vec![MoveDescription {
                    degree_of_freedom: ObjectDegreeOfFreedom::X,
                    travel: 0.005,
                    t_move: 1.0,
                    accel_fraction: 0.25,
                    t_start: 0.0,
                }],
            },
        }
    }
}
