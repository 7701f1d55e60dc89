//! The object vocabulary shared by the hand file, the model and the plant: its degrees of
//! freedom and its pose.

use serde::{Deserialize, Serialize};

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
