//! The immutable hand model built from a description: per-finger serial chains, fingertips,
//! contacts, the object, gravity, controller settings, the task and the initial state, with
//! their accessors. `compile.rs` builds it; `kinematics.rs` evaluates it.

use nalgebra::{Matrix3, Matrix4, UnitQuaternion, Vector3};

use super::description::{HandDescription, DEFAULT_INTEGRATOR_TOLERANCE};
use super::integrator::Integrator;
use super::joint::{JointInfo, JointKind};
use super::object::{ObjectDegreeOfFreedom, ObjectPose};
use super::scalar::Arithmetic;
use crate::parameters::GammaMode;
use crate::trajectory::TrapezoidalTrajectory;

/// One joint of a chain, in SI units, axis normalised.
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub(crate) struct Joint {
    pub kind: JointKind,
    /// Unit axis in the frame before the joint.
    pub axis: Vector3<f64>,
    /// Translation from the previous frame (m).
    pub offset: Vector3<f64>,
    /// Link mass (kg), centre of mass (m) and inertia about it (kg m^2), joint frame.
    pub mass: f64,
    pub center_of_mass: Vector3<f64>,
    pub inertia: Matrix3<f64>,
    /// The inertia's diagonal when the joint frame is a principal frame (off-diagonal terms
    /// zero): R I is then R's columns scaled, a third of the products.
    pub principal_inertia: Option<Vector3<f64>>,
    /// Motor inertia reflected to the joint, I_m / D^2 (kg m^2 or kg).
    pub reflected_inertia: f64,
}

/// One finger with its fingertip and contact.
#[derive(Clone, Debug, serde::Serialize, serde::Deserialize)]
pub(crate) struct Finger {
    pub base_position: Vector3<f64>,
    pub base_rotation: Matrix3<f64>,
    pub joints: Vec<Joint>,
    /// Index of the finger's first joint in the hand's joint vector.
    pub first_joint: usize,
    /// Fingertip sphere centre in the last joint frame (m) and pressing axis (unit).
    pub tip_offset: Vector3<f64>,
    pub tip_axis: Vector3<f64>,
    /// K and B in the contact frame.
    pub stiffness: Matrix4<f64>,
    pub damping: Matrix4<f64>,
    /// Contact directions with stiffness or damping; the others are free.
    pub active: [bool; 4],
    pub friction: f64,
    pub torsional_friction: f64,
    /// Contact frame in the object frame: columns inward normal, tangent 1, tangent 2.
    pub contact_rotation: Matrix3<f64>,
    /// Where the fingertip centre sits at zero deformation, object frame (m).
    pub undeformed_center: Vector3<f64>,
}

impl Finger {
    pub fn joint_count(&self) -> usize {
        self.joints.len()
    }

    /// Whether `other` has this finger's chain, inertias and contact geometry: the fingertip's
    /// stiffness, damping and friction may differ (they are per lane, or the controller's).
    fn same_chain(&self, other: &Finger) -> bool {
        self.base_position == other.base_position
            && self.base_rotation == other.base_rotation
            && self.joints == other.joints
            && self.first_joint == other.first_joint
            && self.tip_offset == other.tip_offset
            && self.tip_axis == other.tip_axis
            && self.active == other.active
            && self.contact_rotation == other.contact_rotation
            && self.undeformed_center == other.undeformed_center
    }

    /// Contact frame in the world for an object orientation.
    #[inline]
    pub fn contact_frame<T: Arithmetic>(&self, object_rotation: &Matrix3<T>) -> Matrix3<T> {
        object_rotation * T::lift(&self.contact_rotation)
    }

    /// Translational deformation in the contact frame `frame` (this finger's
    /// [`Finger::contact_frame`] at `object_rotation`) (m): fingertip centre minus its
    /// undeformed place on the object, eq. (3).
    #[inline]
    pub fn deformation_position<T: Arithmetic>(
        &self,
        frame: &Matrix3<T>,
        tip_position: &Vector3<T>,
        object_position: &Vector3<T>,
        object_rotation: &Matrix3<T>,
    ) -> Vector3<T> {
        frame.transpose()
            * (tip_position
                - (object_position + object_rotation * T::lift(&self.undeformed_center)))
    }
}

/// The object.
#[derive(Clone, Debug, serde::Serialize, serde::Deserialize)]
pub(crate) struct ObjectModel {
    pub mass: f64,
    /// Inertia about the centre of mass, object frame (kg m^2).
    pub inertia: Matrix3<f64>,
}

/// Controller settings from the description.
#[derive(Clone, Debug, serde::Serialize, serde::Deserialize)]
pub(crate) struct ControllerSettings {
    pub position_gain: Vec<f64>,
    pub velocity_gain: Vec<f64>,
    pub gamma_mode: GammaMode,
    pub internal_force: f64,
    pub grasp_bandwidth: f64,
    pub slip_threshold: f64,
}

/// Initial state of the plant.
#[derive(Clone, Debug, serde::Serialize, serde::Deserialize)]
pub(crate) struct InitialState {
    pub joint_positions: Vec<f64>,
    pub torsion: Vec<f64>,
    pub object_position: Vector3<f64>,
    pub object_rotation: UnitQuaternion<f64>,
}

/// The immutable model of a hand, built and validated from a [`HandDescription`].
#[derive(Clone, Debug, serde::Serialize, serde::Deserialize)]
pub struct HandModel {
    pub(super) description: HandDescription,
    pub(super) joints: Vec<JointInfo>,
    pub(super) dofs: Vec<ObjectDegreeOfFreedom>,
    pub(crate) fingers: Vec<Finger>,
    pub(crate) object: ObjectModel,
    /// Gravitational acceleration, zero when gravity is off (m/s^2).
    pub(crate) gravity: Vector3<f64>,
    pub(crate) settings: ControllerSettings,
    /// One trajectory per active DOF (a hold when the task has no move for it).
    pub(crate) trajectories: Vec<TrapezoidalTrajectory>,
    pub(crate) initial: InitialState,
}

impl HandModel {
    /// Whether runs of this hand and of `other` can share SIMD lanes
    /// (`general::lanes::advance_in_lanes`): the same finger chains and inertias, contact
    /// geometry, gravity, object DOFs, integrator and control period. Fingertip stiffness,
    /// damping and friction, the object's mass and inertia, the controller's settings and the
    /// task may differ.
    pub fn can_share_lanes(&self, other: &HandModel) -> bool {
        self.fingers.len() == other.fingers.len()
            && self
                .fingers
                .iter()
                .zip(&other.fingers)
                .all(|(finger, theirs)| finger.same_chain(theirs))
            && self.gravity == other.gravity
            && self.dofs == other.dofs
            && self.integrator() == other.integrator()
            && self.control_period() == other.control_period()
    }

    /// The hand's identifier (from the file).
    pub fn name(&self) -> &str {
        &self.description.name
    }

    /// The description the hand was built from.
    pub fn description(&self) -> &HandDescription {
        &self.description
    }

    /// Number of fingers n_f.
    pub fn finger_count(&self) -> usize {
        self.fingers.len()
    }

    /// All joints, finger by finger, base to tip.
    pub fn joints(&self) -> &[JointInfo] {
        &self.joints
    }

    /// Number of joints n_phi.
    pub fn joint_count(&self) -> usize {
        self.joints.len()
    }

    /// The active object DOFs, in twist order (x, y, z, rx, ry, rz).
    pub fn object_degrees_of_freedom(&self) -> &[ObjectDegreeOfFreedom] {
        &self.dofs
    }

    /// Control period T_c (s).
    pub fn control_period(&self) -> f64 {
        self.description.control_period
    }

    /// How the plant integrates between samples.
    pub fn integrator(&self) -> Integrator {
        match self.description.integrator_substeps {
            Some(substeps) => Integrator::FixedSteps { substeps },
            None => Integrator::Adaptive {
                tolerance: self
                    .description
                    .integrator_tolerance
                    .unwrap_or(DEFAULT_INTEGRATOR_TOLERANCE),
            },
        }
    }

    /// Length of the task (s).
    pub fn task_duration(&self) -> f64 {
        self.description.task.duration
    }

    /// Gravitational acceleration acting (m/s^2), zero when off.
    pub fn gravity(&self) -> [f64; 3] {
        [self.gravity.x, self.gravity.y, self.gravity.z]
    }

    /// Object mass (kg).
    pub fn object_mass(&self) -> f64 {
        self.object.mass
    }

    /// Joint positions of the initial state (rad or m), after placing the fingertips.
    pub fn initial_joint_positions(&self) -> &[f64] {
        &self.initial.joint_positions
    }

    /// Initial object pose.
    pub fn initial_object_pose(&self) -> ObjectPose {
        ObjectPose::new(self.initial.object_position, self.initial.object_rotation)
    }

    /// The desired motion of active DOF `index` (0-based in [`HandModel::object_degrees_of_freedom`]).
    pub fn trajectory(&self, index: usize) -> &TrapezoidalTrajectory {
        &self.trajectories[index]
    }

    /// Stiffness K and damping B of fingertip `finger` (0-based), contact frame.
    pub fn contact_matrices(&self, finger: usize) -> (Matrix4<f64>, Matrix4<f64>) {
        (self.fingers[finger].stiffness, self.fingers[finger].damping)
    }

    /// Friction coefficients (mu, torsional mu in m) of fingertip `finger` (0-based).
    pub fn friction(&self, finger: usize) -> (f64, f64) {
        (
            self.fingers[finger].friction,
            self.fingers[finger].torsional_friction,
        )
    }

    /// Contact frame of fingertip `finger` (0-based) in the world for an object orientation:
    /// columns inward normal, tangent 1, tangent 2.
    pub fn contact_frame(&self, finger: usize, object_pose: &ObjectPose) -> Matrix3<f64> {
        let rotation = object_pose.rotation().to_rotation_matrix().into_inner();
        self.fingers[finger].contact_frame(&rotation)
    }

    /// Index of finger `finger`'s (0-based) joints in the joint vector.
    pub fn finger_joint_range(&self, finger: usize) -> std::ops::Range<usize> {
        let model = &self.fingers[finger];
        model.first_joint..model.first_joint + model.joint_count()
    }
}
