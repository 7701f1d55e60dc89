//! The compiler from a hand description to the [`HandModel`] model: the chains and contacts in SI
//! units, the object DOFs in twist order, the task's trajectories, the initial deformations
//! and the finger placement that reaches them.

use nalgebra::{DMatrix, Matrix3, Matrix4, UnitQuaternion, Vector3, Vector4};

use super::dense::lu_solve_in_place;
use super::description::{
    ControllerDescription, FingerDescription, HandDescription, ObjectDescription, TaskDescription,
};
use super::error::{invalid, HandFileError};
use super::grasp::GraspSolver;
use super::hand::{ControllerSettings, Finger, HandModel, InitialState, Joint, ObjectModel};
use super::joint::JointInfo;
use super::kinematics::{contact_map, FingerAngles, FingerTerms, UNSET_ANGLES};
use super::object::ObjectDegreeOfFreedom;
use super::terms::gravity_wrench;
use crate::trajectory::TrapezoidalTrajectory;

fn rotation_from_vector(v: &[f64; 3]) -> UnitQuaternion<f64> {
    UnitQuaternion::from_scaled_axis(Vector3::from(*v))
}

/// The diagonal of a link inertia (kg m^2) whose off-diagonal terms are all zero.
fn principal_diagonal(inertia: &[[f64; 3]; 3]) -> Option<Vector3<f64>> {
    let off_diagonal_zero = (0..3).all(|r| (0..3).all(|c| r == c || inertia[r][c] == 0.0));
    off_diagonal_zero.then(|| Vector3::new(inertia[0][0], inertia[1][1], inertia[2][2]))
}

fn orthonormal_frame(normal_outward: &Vector3<f64>, tangent: Option<&[f64; 3]>) -> Matrix3<f64> {
    let x = -normal_outward.normalize();
    let y = match tangent {
        Some(t) => Vector3::from(*t).normalize(),
        None => {
            // The world axis least aligned with the normal, made perpendicular.
            let mut axis = Vector3::zeros();
            let index = x.iamin();
            axis[index] = 1.0;
            (axis - x * x.dot(&axis)).normalize()
        }
    };
    let y = (y - x * x.dot(&y)).normalize();
    let z = x.cross(&y);
    Matrix3::from_columns(&[x, y, z])
}

/// The joints of a finger's chain in SI units, each also listed in `joints` (finger and joint
/// one-based there, as the names want).
fn compile_chain(
    finger_index: usize,
    finger: &FingerDescription,
    joints: &mut Vec<JointInfo>,
) -> Vec<Joint> {
    finger
        .joints
        .iter()
        .enumerate()
        .map(|(j, joint)| {
            joints.push(JointInfo {
                finger: finger_index + 1,
                index: j + 1,
                kind: joint.kind,
                transmission: joint.transmission,
            });
            Joint {
                kind: joint.kind,
                axis: Vector3::from(joint.axis).normalize(),
                offset: Vector3::from(joint.offset),
                mass: joint.link_mass,
                center_of_mass: Vector3::from(joint.link_center_of_mass),
                inertia: Matrix3::from_fn(|r, c| joint.link_inertia[r][c]),
                principal_inertia: principal_diagonal(&joint.link_inertia),
                reflected_inertia: joint.motor_inertia / (joint.transmission * joint.transmission),
            }
        })
        .collect()
}

/// A finger (0-based `finger_index`) in SI units: its chain, fingertip and contact frame, with
/// the contact directions that have stiffness or damping active.
fn compile_finger(
    finger_index: usize,
    finger: &FingerDescription,
    joints: &mut Vec<JointInfo>,
) -> Finger {
    let first_joint = joints.len();
    let chain = compile_chain(finger_index, finger, joints);
    let tip = &finger.fingertip;
    let stiffness = Matrix4::from_fn(|r, c| tip.stiffness[r][c]);
    let damping = Matrix4::from_fn(|r, c| tip.damping[r][c]);
    let active = std::array::from_fn(|d| {
        (0..4).any(|k| {
            stiffness[(d, k)] != 0.0
                || stiffness[(k, d)] != 0.0
                || damping[(d, k)] != 0.0
                || damping[(k, d)] != 0.0
        })
    });
    let contact_rotation = orthonormal_frame(
        &Vector3::from(finger.contact.normal),
        finger.contact.tangent.as_ref(),
    );
    let inward = contact_rotation.column(0).into_owned();
    Finger {
        base_position: Vector3::from(finger.base_position),
        base_rotation: rotation_from_vector(&finger.base_orientation)
            .to_rotation_matrix()
            .into_inner(),
        joints: chain,
        first_joint,
        tip_offset: Vector3::from(tip.offset),
        tip_axis: Vector3::from(tip.axis).normalize(),
        stiffness,
        damping,
        active,
        friction: tip.friction,
        torsional_friction: tip.torsional_friction,
        contact_rotation,
        undeformed_center: Vector3::from(finger.contact.point) - inward * tip.radius,
    }
}

/// The active object DOFs in twist order, whatever order the file lists them in, and for each
/// its index in the file's list.
fn object_dofs(object: &ObjectDescription) -> (Vec<ObjectDegreeOfFreedom>, Vec<usize>) {
    let mut active = [false; 6];
    for dof in &object.degrees_of_freedom {
        active[dof.twist_index()] = true;
    }
    let dofs: Vec<ObjectDegreeOfFreedom> = ObjectDegreeOfFreedom::ALL
        .into_iter()
        .filter(|dof| active[dof.twist_index()])
        .collect();
    let permutation = dofs
        .iter()
        .map(|dof| {
            object
                .degrees_of_freedom
                .iter()
                .position(|d| d == dof)
                .unwrap()
        })
        .collect();
    (dofs, permutation)
}

/// The controller's settings, its gains in twist order (`permutation` from [`object_dofs`]).
fn controller_settings(
    settings: &ControllerDescription,
    permutation: &[usize],
) -> ControllerSettings {
    let reorder = |gains: &[f64]| permutation.iter().map(|&i| gains[i]).collect();
    ControllerSettings {
        position_gain: reorder(&settings.position_gain),
        velocity_gain: reorder(&settings.velocity_gain),
        gamma_mode: settings.gamma_mode,
        internal_force: settings.internal_force,
        grasp_bandwidth: settings.grasp_bandwidth,
        slip_threshold: settings.slip_threshold,
    }
}

/// The desired motion of each active DOF: its move in the task, or rest at the start (a
/// translation at the object's initial position (m), a rotation at 0 rad).
fn trajectories(
    task: &TaskDescription,
    dofs: &[ObjectDegreeOfFreedom],
    object_position: &Vector3<f64>,
) -> Vec<TrapezoidalTrajectory> {
    dofs.iter()
        .map(|dof| {
            let x_start = if dof.is_rotation() {
                0.0
            } else {
                object_position[dof.twist_index()]
            };
            let rest = TrapezoidalTrajectory {
                x_start,
                x_travel: 0.0,
                t_move: 1.0,
                accel_fraction: 0.25,
                t_start: 0.0,
            };
            task.moves
                .iter()
                .find(|m| m.degree_of_freedom == *dof)
                .map_or(rest, |m| TrapezoidalTrajectory {
                    x_start,
                    x_travel: m.travel,
                    t_move: m.t_move,
                    accel_fraction: m.accel_fraction,
                    t_start: m.t_start,
                })
        })
        .collect()
}

/// The state the file gives at t = 0: its joint positions (the placement refines them), no
/// torsion, and the object's pose.
fn initial_state(description: &HandDescription) -> InitialState {
    InitialState {
        joint_positions: description
            .fingers
            .iter()
            .flat_map(|f| f.initial_joint_positions.iter().copied())
            .collect(),
        torsion: vec![0.0; description.fingers.len()],
        object_position: Vector3::from(description.object.position),
        object_rotation: rotation_from_vector(&description.object.orientation),
    }
}

impl HandModel {
    /// Builds and validates the model: every value, the joint-space inertia, the rank of each
    /// finger's Jacobian in its active contact directions, and that each fingertip reaches
    /// its initial deformation.
    pub fn new(description: &HandDescription) -> Result<HandModel, HandFileError> {
        let origin = format!("hand `{}`", description.name);
        let origin = origin.as_str();
        description.validate(origin)?;
        let mut joints = Vec::new();
        let fingers = (description.fingers.iter().enumerate())
            .map(|(index, finger)| compile_finger(index, finger, &mut joints))
            .collect();
        let object = &description.object;
        let (dofs, permutation) = object_dofs(object);
        let initial = initial_state(description);
        let gravity = if description.gravity {
            Vector3::from(description.gravity_acceleration)
        } else {
            Vector3::zeros()
        };
        let mut hand = HandModel {
            description: description.clone(),
            joints,
            fingers,
            object: ObjectModel {
                mass: object.mass,
                inertia: Matrix3::from_fn(|r, c| object.inertia[r][c]),
            },
            gravity,
            settings: controller_settings(&description.controller, &permutation),
            trajectories: trajectories(&description.task, &dofs, &initial.object_position),
            dofs,
            initial,
        };
        let deformations = hand.initial_deformations(origin)?;
        hand.place_fingers(origin, &deformations)?;
        Ok(hand)
    }

    /// Initial deformations: the file's, or the generalised eq. (34) grasp forces (object
    /// weight and internal forces) divided by the stiffness.
    fn initial_deformations(&self, origin: &str) -> Result<Vec<Vector4<f64>>, HandFileError> {
        let rotation = self
            .initial
            .object_rotation
            .to_rotation_matrix()
            .into_inner();
        let mut grasp = GraspSolver::new(self);
        let contacts: Vec<_> = self
            .fingers
            .iter()
            .map(|f| {
                let centre = self.initial.object_position + rotation * f.undeformed_center;
                let frame = f.contact_frame(&rotation);
                let normal = frame.column(0).into_owned();
                let map = contact_map(&(centre - self.initial.object_position), &normal);
                (map, frame)
            })
            .collect();
        grasp.set_geometry(self, &contacts);
        let weight = gravity_wrench(self, &rotation, &Vector3::zeros());
        let required = -weight;
        let forces = grasp.desired_forces(self, &required);
        let mut result = Vec::with_capacity(self.fingers.len());
        for (i, (finger, description)) in self
            .fingers
            .iter()
            .zip(&self.description.fingers)
            .enumerate()
        {
            if let Some(d) = description.fingertip.initial_deformation {
                result.push(Vector4::from(d));
                continue;
            }
            let key = format!("fingers[{}].fingertip.initial_deformation", i + 1);
            let active: Vec<usize> = (0..4).filter(|&d| finger.active[d]).collect();
            let m = active.len();
            let mut stiffness =
                DMatrix::from_fn(m, m, |r, c| finger.stiffness[(active[r], active[c])]);
            let mut force = DMatrix::from_fn(m, 1, |r, _| forces[i][active[r]]);
            if !lu_solve_in_place(&mut stiffness, &mut force) {
                return Err(invalid(
                    origin,
                    key,
                    "not given, and the grasp forces cannot set it: the stiffness in the active contact directions is singular",
                ));
            }
            let mut deformation = Vector4::zeros();
            for (r, &d) in active.iter().enumerate() {
                deformation[d] = force[(r, 0)];
            }
            result.push(deformation);
        }
        Ok(result)
    }

    /// Solves each finger's joint positions so that its fingertip has the initial deformation
    /// in the active translational directions, and checks the joint-space inertia and the rank
    /// of G in the active directions.
    fn place_fingers(
        &mut self,
        origin: &str,
        deformations: &[Vector4<f64>],
    ) -> Result<(), HandFileError> {
        let rotation = self
            .initial
            .object_rotation
            .to_rotation_matrix()
            .into_inner();
        for (i, finger) in self.fingers.iter().enumerate() {
            let key = format!("fingers[{}]", i + 1);
            let range = finger.first_joint..finger.first_joint + finger.joint_count();
            let mut placement = Placement {
                finger,
                terms: FingerTerms::new(finger),
                angles: UNSET_ANGLES,
                gravity: &self.gravity,
                frame: finger.contact_frame(&rotation),
                object: (&self.initial.object_position, &rotation),
                target: deformations[i],
            };
            let mut q: Vec<f64> = self.initial.joint_positions[range.clone()].to_vec();
            let residual = placement.solve(&mut q);
            if residual.is_nan() || residual >= 1e-10 {
                return Err(invalid(
                    origin,
                    format!("{key}.initial_joint_positions"),
                    format!(
                        "from this starting guess the fingertip does not reach its initial deformation (residual {residual:.3e} m)"
                    ),
                ));
            }
            placement.check(origin, &key, &q)?;
            self.initial.joint_positions[range].copy_from_slice(&q);
            self.initial.torsion[i] = deformations[i][3];
        }
        Ok(())
    }
}

/// One finger to be placed at its initial deformation against the object at its initial pose.
struct Placement<'a> {
    finger: &'a Finger,
    /// The finger's terms, and the sine bases of its joint angles, kept from one iterate to
    /// the next.
    terms: FingerTerms,
    angles: FingerAngles,
    gravity: &'a Vector3<f64>,
    /// The contact frame C (world).
    frame: Matrix3<f64>,
    /// The object's position (m) and rotation.
    object: (&'a Vector3<f64>, &'a Matrix3<f64>),
    /// The initial deformation (m, m, m, rad).
    target: Vector4<f64>,
}

impl Placement<'_> {
    /// Configures the finger's terms at joint positions `q`.
    fn configure(&mut self, q: &[f64]) {
        self.terms.configure(
            self.finger,
            (q, &mut self.angles),
            self.gravity,
            &self.frame,
        );
    }

    /// Damped Gauss-Newton from `q`, the file's guess, on the active translational deformation
    /// components; returns the largest remaining error (m).
    fn solve(&mut self, q: &mut [f64]) -> f64 {
        let finger = self.finger;
        let n = finger.joint_count();
        let rows: Vec<usize> = (0..3).filter(|&d| finger.active[d]).collect();
        let mut residual = f64::INFINITY;
        for _ in 0..100 {
            self.configure(q);
            let (terms, frame) = (&self.terms, &self.frame);
            let deformation = finger.deformation_position(
                frame,
                &terms.tip_position,
                self.object.0,
                self.object.1,
            );
            let error: Vec<f64> = rows
                .iter()
                .map(|&d| self.target[d] - deformation[d])
                .collect();
            residual = error.iter().map(|e| e.abs()).fold(0.0, f64::max);
            if residual < 1e-14 {
                break;
            }
            // Jacobian of the active deformation components: (C^T G_pos) rows.
            let jacobian = DMatrix::from_fn(rows.len(), n, |r, k| {
                (0..3)
                    .map(|a| frame[(a, rows[r])] * terms.jacobian[(a, k)])
                    .sum::<f64>()
            });
            let mut normal = jacobian.transpose() * &jacobian;
            let damping = 1e-12 * normal.diagonal().amax().max(1e-300);
            for k in 0..n {
                normal[(k, k)] += damping;
            }
            let mut step = jacobian.transpose() * DMatrix::from_column_slice(rows.len(), 1, &error);
            if !lu_solve_in_place(&mut normal, &mut step) {
                break;
            }
            for k in 0..n {
                q[k] += step[(k, 0)];
            }
        }
        residual
    }

    /// At the solved `q`: the joint-space inertia is regular and G has full rank in the
    /// active contact directions.
    fn check(&mut self, origin: &str, key: &str, q: &[f64]) -> Result<(), HandFileError> {
        self.configure(q);
        let terms = &self.terms;
        if !terms.mass_ok {
            return Err(invalid(
                origin,
                format!("{key}.joints"),
                "the joint-space inertia is singular: some joint moves no mass and has no motor inertia",
            ));
        }
        if !terms.gram_ok {
            return Err(invalid(
                origin,
                format!("{key}.fingertip.stiffness"),
                format!(
                    "the active contact directions do not determine the finger's {} joint motions (G restricted to them is rank deficient)",
                    self.finger.joint_count()
                ),
            ));
        }
        Ok(())
    }
}
