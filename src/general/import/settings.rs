//! What an MJCF or URDF file does not say and a hand file needs, with their defaults: the
//! soft fingertips' radius, stiffness, damping and friction, the object and its pose, the
//! initial joint positions, the controller and the task. Given as a small TOML sidecar file
//! (`softfinger hand import --settings FILE`) or a dict in Python; every key is optional.

use indexmap::IndexMap;
use serde::{Deserialize, Serialize};

use crate::general::{ControllerDescription, ObjectDegreeOfFreedom, TaskDescription};

/// The import's settings. Unknown keys are errors.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct ImportSettings {
    /// The hand's identifier; default: the model's file name made an identifier.
    pub name: Option<String>,
    /// What the hand is; default: where it was imported from.
    pub description: Option<String>,
    /// Control period T_c (s), default 0.002.
    pub control_period: f64,
    /// The adaptive integrator's error tolerance (the hand file's key, docs/general-model.md
    /// Sec. 6); default the hand file's, 1e-10.
    pub integrator_tolerance: Option<f64>,
    /// Whether gravity acts (default true; its vector is the model's).
    pub gravity: bool,
    /// The soft fingertips (all alike).
    pub fingertip: SoftTipSettings,
    /// The grasped object.
    pub object: ObjectSettings,
    /// Initial joint positions by the source's joint names (rad or m); unnamed joints start
    /// at 0. The fingertips are placed at their initial deformation from there.
    pub initial_joint_positions: IndexMap<String, f64>,
    /// Joints held at a position (rad or m), by name: each becomes part of its body's pose
    /// and leaves the hand file (a finger of four joints with one locked needs no torsional
    /// contact stiffness for its Jacobian's rank).
    pub locked_joints: IndexMap<String, f64>,
    /// The controller section of the hand file; default: [`default_controller`].
    pub controller: Option<ControllerDescription>,
    /// The task section; default: hold the object for 1 s.
    pub task: Option<TaskDescription>,
}

impl Default for ImportSettings {
    fn default() -> Self {
        ImportSettings {
            name: None,
            description: None,
            control_period: 0.002,
            integrator_tolerance: None,
            gravity: true,
            fingertip: SoftTipSettings::default(),
            object: ObjectSettings::default(),
            initial_joint_positions: IndexMap::new(),
            locked_joints: IndexMap::new(),
            controller: None,
            task: None,
        }
    }
}

impl ImportSettings {
    /// Parses settings from TOML text.
    pub fn parse(text: &str) -> Result<ImportSettings, String> {
        toml::from_str(text).map_err(|error| error.to_string())
    }
}

/// The soft-tip parameters that MJCF and URDF do not carry (eq. 2).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct SoftTipSettings {
    /// Sphere radius r_tip (m) where no sphere geom gives it; default 0.01.
    pub radius: f64,
    /// Diagonal of K in the contact frame [normal (N/m), tangent 1 (N/m), tangent 2 (N/m),
    /// torsion (N m/rad)]; default [1000, 500, 500, 0.05]. Torsion is on by default: a
    /// finger with four joints needs all four contact directions for its Jacobian's rank.
    pub stiffness: [f64; 4],
    /// Diagonal of B [N s/m, N s/m, N s/m, N m s/rad]; default zero.
    pub damping: [f64; 4],
    /// Coulomb friction coefficient mu; default 1.
    pub friction: f64,
    /// Torsional friction coefficient (m); default 0.005.
    pub torsional_friction: f64,
}

impl Default for SoftTipSettings {
    fn default() -> Self {
        SoftTipSettings {
            radius: 0.01,
            stiffness: [1000.0, 500.0, 500.0, 0.05],
            damping: [0.0; 4],
            friction: 1.0,
            torsional_friction: 0.005,
        }
    }
}

/// The object's shape.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum ObjectShape {
    /// A solid sphere of `radius`.
    Sphere,
    /// A solid box of `half_size`.
    Box,
}

/// The grasped object and its desired initial pose.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct ObjectSettings {
    /// sphere (default) or box.
    pub shape: ObjectShape,
    /// Sphere radius (m); default: the mean distance of the fingertip centres from the
    /// object's centre less the tip radius, so that the tips touch it on average.
    pub radius: Option<f64>,
    /// Box half-sizes along the object's x, y, z (m).
    pub half_size: Option<[f64; 3]>,
    /// Mass (kg), uniform density; default 0.1.
    pub mass: f64,
    /// Centre in the world (m); default: the centroid of the fingertip centres at the
    /// initial joint positions.
    pub position: Option<[f64; 3]>,
    /// Orientation, rotation vector (rad).
    pub orientation: [f64; 3],
    /// The DOFs that move; default all six.
    pub degrees_of_freedom: Vec<ObjectDegreeOfFreedom>,
}

impl Default for ObjectSettings {
    fn default() -> Self {
        ObjectSettings {
            shape: ObjectShape::Sphere,
            radius: None,
            half_size: None,
            mass: 0.1,
            position: None,
            orientation: [0.0; 3],
            degrees_of_freedom: ObjectDegreeOfFreedom::ALL.to_vec(),
        }
    }
}

/// The controller an imported hand gets unless the settings give one: model gamma,
/// Kp = 100 1/s^2 and Kv = 20 1/s per DOF, internal forces of 2 N regulated at 20 rad/s.
pub fn default_controller(degrees_of_freedom: usize) -> ControllerDescription {
    ControllerDescription {
        position_gain: vec![100.0; degrees_of_freedom],
        velocity_gain: vec![20.0; degrees_of_freedom],
        gamma_mode: crate::GammaMode::Model,
        internal_force: 2.0,
        grasp_bandwidth: 20.0,
        slip_threshold: 0.1,
    }
}
