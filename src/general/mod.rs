//! The general n_f-fingered soft-fingertip manipulation model of B.-H. Kim's paper, Secs. 2-3
//! (eqs. 1-34): serial-chain fingers with motors, 4-DOF soft contacts (x, y, z and the rotation
//! about the contact normal), a rigid object with a full 6-DOF pose, the object-space model of
//! eq. (20) and the controller of eq. (33) with the gamma modes of the planar core.
//!
//! Shape (as in the planar core): an immutable [`Hand`] built and validated from a
//! [`HandDescription`] (a TOML hand file), mutable [`GeneralPlant`] and [`GeneralController`]
//! data that every call takes the hand with, preallocated workspaces so that nothing allocates
//! inside a step. `docs/general-model.md` states the formulation and the interpretation choices.
// Index loops run over several same-sized small blocks at once (G, I*, forces); iterator
// chains over four slices would hide that.
#![allow(clippy::needless_range_loop)]

mod closed_loop;
mod controller;
mod dense;
mod description;
mod hand;
mod modal;
mod plant;
mod terms;

pub use closed_loop::GeneralClosedLoop;
pub use controller::{GeneralController, GeneralMeasurement, GeneralReference};
pub use description::{
    ContactDescription, ControllerDescription, FingerDescription, FingertipDescription,
    HandDescription, JointDescription, MoveDescription, ObjectDescription, TaskDescription,
    DEFAULT_INTEGRATOR_TOLERANCE,
};
pub use hand::{FingerKinematics, Hand};
pub use plant::GeneralPlant;
pub use terms::{model_terms, ModelTerms};

use serde::{Deserialize, Serialize};

/// How the general plant integrates between control samples (torques held).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub enum Integrator {
    /// Dormand-Prince 5(4) with error control: each step's local error estimate, per state
    /// component, stays below `tolerance` (1 + |x|) in the root-mean-square over the state.
    Adaptive {
        /// Mixed absolute (SI units of each state component) and relative error bound.
        tolerance: f64,
    },
    /// Classic RK4 with this many equal substeps per control period.
    FixedSteps {
        /// Substeps per control period.
        substeps: usize,
    },
}

/// Joint type of one joint of a finger's serial chain.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum JointKind {
    /// Rotation about the joint axis; position in rad, generalised force in N m.
    Revolute,
    /// Translation along the joint axis; position in m, generalised force in N.
    Prismatic,
}

/// One joint of the hand, in the order of the joint vector phi (finger by finger, base to tip).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct JointInfo {
    /// Finger number, 1-based.
    pub finger: usize,
    /// Joint number within its finger, 1-based from the base.
    pub index: usize,
    /// Revolute or prismatic.
    pub kind: JointKind,
    /// Joint travel per motor radian, D (rad/rad or m/rad): the motor torque that produces the
    /// joint's generalised force F is D F (N m).
    pub transmission: f64,
}

impl JointInfo {
    /// Unit of the joint position: "rad" (revolute) or "m" (prismatic).
    pub fn unit(&self) -> &'static str {
        match self.kind {
            JointKind::Revolute => "rad",
            JointKind::Prismatic => "m",
        }
    }

    /// Unit of the joint's generalised force (the plant's input): "N.m" (revolute) or "N"
    /// (prismatic).
    pub fn torque_unit(&self) -> &'static str {
        match self.kind {
            JointKind::Revolute => "N.m",
            JointKind::Prismatic => "N",
        }
    }
}

/// One of the six object degrees of freedom: translations of the object's origin (its centre
/// of mass) along the world axes, rotations about the world axes.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum ObjectDegreeOfFreedom {
    /// Translation along the world x axis (m).
    X,
    /// Translation along the world y axis (m).
    Y,
    /// Translation along the world z axis (m).
    Z,
    /// Rotation about the world x axis (rad).
    Rx,
    /// Rotation about the world y axis (rad).
    Ry,
    /// Rotation about the world z axis (rad).
    Rz,
}

impl ObjectDegreeOfFreedom {
    /// All six, in the order of the twist [v_x, v_y, v_z, omega_x, omega_y, omega_z].
    pub const ALL: [ObjectDegreeOfFreedom; 6] = [
        ObjectDegreeOfFreedom::X,
        ObjectDegreeOfFreedom::Y,
        ObjectDegreeOfFreedom::Z,
        ObjectDegreeOfFreedom::Rx,
        ObjectDegreeOfFreedom::Ry,
        ObjectDegreeOfFreedom::Rz,
    ];

    /// "x", "y", "z", "rx", "ry" or "rz".
    pub fn name(self) -> &'static str {
        match self {
            ObjectDegreeOfFreedom::X => "x",
            ObjectDegreeOfFreedom::Y => "y",
            ObjectDegreeOfFreedom::Z => "z",
            ObjectDegreeOfFreedom::Rx => "rx",
            ObjectDegreeOfFreedom::Ry => "ry",
            ObjectDegreeOfFreedom::Rz => "rz",
        }
    }

    /// "m" for translations, "rad" for rotations.
    pub fn unit(self) -> &'static str {
        if self.is_rotation() {
            "rad"
        } else {
            "m"
        }
    }

    /// Whether this is a rotation.
    pub fn is_rotation(self) -> bool {
        self.twist_index() >= 3
    }

    /// Position of this DOF in the twist [v; omega] (0-5).
    pub fn twist_index(self) -> usize {
        match self {
            ObjectDegreeOfFreedom::X => 0,
            ObjectDegreeOfFreedom::Y => 1,
            ObjectDegreeOfFreedom::Z => 2,
            ObjectDegreeOfFreedom::Rx => 3,
            ObjectDegreeOfFreedom::Ry => 4,
            ObjectDegreeOfFreedom::Rz => 5,
        }
    }
}

/// Pose of the object: position of its origin (centre of mass) in the world (m) and its
/// orientation as a unit quaternion [w, x, y, z] (object frame to world).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ObjectPose {
    /// Position of the object's origin (m).
    pub position: [f64; 3],
    /// Orientation quaternion [w, x, y, z], unit norm.
    pub orientation: [f64; 4],
}

impl ObjectPose {
    /// The orientation as a nalgebra unit quaternion.
    pub fn rotation(&self) -> nalgebra::UnitQuaternion<f64> {
        let [w, x, y, z] = self.orientation;
        nalgebra::UnitQuaternion::new_normalize(nalgebra::Quaternion::new(w, x, y, z))
    }

    /// The pose from a position and a rotation.
    pub fn new(position: nalgebra::Vector3<f64>, rotation: nalgebra::UnitQuaternion<f64>) -> Self {
        let q = rotation.quaternion();
        ObjectPose {
            position: [position.x, position.y, position.z],
            orientation: [q.w, q.i, q.j, q.k],
        }
    }
}

/// A hand file that cannot be used: the message names the key (and the line for syntax and
/// type errors, which the TOML parser locates).
#[derive(Debug, thiserror::Error)]
pub enum HandFileError {
    /// The file cannot be read.
    #[error("cannot read hand file {path}: {source}")]
    Read {
        /// The file.
        path: std::path::PathBuf,
        /// The underlying error.
        source: std::io::Error,
    },
    /// The file is not TOML of the expected keys and types.
    #[error("{origin}: {source}")]
    Syntax {
        /// The file (or text) the hand came from.
        origin: String,
        /// The underlying error.
        source: Box<toml::de::Error>,
    },
    /// A value is not valid for a hand.
    #[error("{origin}: `{key}`: {message}")]
    Invalid {
        /// The file (or text) the hand came from.
        origin: String,
        /// The key, as written in the file.
        key: String,
        /// What is wrong with it.
        message: String,
    },
}

/// A step, a controller call or a closed-loop period that cannot be made. No call returns a
/// NaN silently: a non-finite input or state is this error.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum GeneralError {
    /// The step duration (s) is negative or not finite.
    #[error("step duration {0} s must be finite and >= 0")]
    InvalidDuration(f64),
    /// An input slice has the wrong length for the hand.
    #[error("{what} has {got} values, the hand needs {expected}")]
    WrongLength {
        /// Which input.
        what: &'static str,
        /// How many values the hand needs.
        expected: usize,
        /// How many were given.
        got: usize,
    },
    /// An input or state is NaN or infinite.
    #[error("{what} is not finite ({value})")]
    NotFinite {
        /// Which input or state value.
        what: String,
        /// The value.
        value: f64,
    },
    /// The plant state diverged.
    #[error("the plant state diverged at t = {time} s (an unstable closed loop leaving the grasp, or a hand stiffer than the integrator resolves within its step limits)")]
    Diverged {
        /// When the state stopped being finite (s).
        time: f64,
    },
}

pub(crate) fn ensure_length(
    what: &'static str,
    values: &[f64],
    expected: usize,
) -> Result<(), GeneralError> {
    if values.len() != expected {
        return Err(GeneralError::WrongLength {
            what,
            expected,
            got: values.len(),
        });
    }
    if let Some((index, &value)) = values.iter().enumerate().find(|(_, v)| !v.is_finite()) {
        return Err(GeneralError::NotFinite {
            what: format!("{what}[{}]", index + 1),
            value,
        });
    }
    Ok(())
}
