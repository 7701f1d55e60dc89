//! The joint vocabulary shared by the hand file, the model and the plant: joint kinds and
//! the description of one joint of the joint vector.

use serde::{Deserialize, Serialize};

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
