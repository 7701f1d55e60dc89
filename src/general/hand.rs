//! The immutable hand model built from a description: per-finger serial chains, fingertips,
//! contacts, the object, gravity, controller settings and the task; and the per-finger
//! kinematics and dynamics (fingertip Jacobian G, its weighted generalised inverse, the
//! velocity-product terms behind the Hessian H, the joint-space inertia I* and the Coriolis
//! terms of the inertia power array P*), computed in preallocated workspaces.

use nalgebra::{
    DMatrix, DVector, Matrix3, Matrix4, SMatrix, Unit, UnitQuaternion, Vector3, Vector4,
};

use super::dense::{cholesky_in_place, cholesky_solve, lu_solve_in_place};
use super::description::{invalid, HandDescription, DEFAULT_INTEGRATOR_TOLERANCE};
use super::{HandFileError, Integrator, JointInfo, JointKind, ObjectDegreeOfFreedom, ObjectPose};
use crate::parameters::GammaMode;
use crate::trajectory::TrapezoidalTrajectory;

/// One joint of a chain, in SI units, axis normalised.
#[derive(Clone, Debug, serde::Serialize, serde::Deserialize)]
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

    /// Contact frame in the world for an object orientation.
    pub fn contact_frame(&self, object_rotation: &Matrix3<f64>) -> Matrix3<f64> {
        object_rotation * self.contact_rotation
    }

    /// Translational deformation in the contact frame (m): fingertip centre minus its
    /// undeformed place on the object, eq. (3).
    pub fn deformation_position(
        &self,
        tip_position: &Vector3<f64>,
        object_position: &Vector3<f64>,
        object_rotation: &Matrix3<f64>,
    ) -> Vector3<f64> {
        let frame = self.contact_frame(object_rotation);
        frame.transpose()
            * (tip_position - (object_position + object_rotation * self.undeformed_center))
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
pub struct Hand {
    description: HandDescription,
    joints: Vec<JointInfo>,
    dofs: Vec<ObjectDegreeOfFreedom>,
    pub(crate) fingers: Vec<Finger>,
    pub(crate) object: ObjectModel,
    /// Gravitational acceleration, zero when gravity is off (m/s^2).
    pub(crate) gravity: Vector3<f64>,
    pub(crate) settings: ControllerSettings,
    /// One trajectory per active DOF (a hold when the task has no move for it).
    pub(crate) trajectories: Vec<TrapezoidalTrajectory>,
    pub(crate) initial: InitialState,
}

/// Kinematics and dynamics of one finger at one state (allocating; for tests and tools).
#[derive(Clone, Debug, serde::Serialize, serde::Deserialize)]
pub struct FingerKinematics {
    /// Fingertip sphere centre in the world (m).
    pub tip_position: Vector3<f64>,
    /// Orientation of the last link (last joint frame to world).
    pub tip_rotation: Matrix3<f64>,
    /// The fingertip's pressing axis in the world.
    pub tip_axis: Vector3<f64>,
    /// G: 4 x n_i, rows d(x, y, z)/dphi of the centre and the rotation rate about the axis.
    pub jacobian: DMatrix<f64>,
    /// I*: n_i x n_i joint-space inertia with reflected motor inertia.
    pub mass_matrix: DMatrix<f64>,
    /// phi_dot^T P* phi_dot: Coriolis and centrifugal generalised forces.
    pub coriolis: DVector<f64>,
    /// Generalised gravity forces on the joints (zero when gravity is off).
    pub gravity_torque: DVector<f64>,
    /// G_dot phi_dot: the fingertip acceleration at zero joint acceleration.
    pub tip_bias_acceleration: Vector4<f64>,
    /// G phi_dot.
    pub tip_velocity: Vector4<f64>,
}

/// Most joints a finger has (the hand file's limit): the per-finger workspace is sized for
/// it, so its matrices live inline and their loops run to the finger's own count.
pub(crate) const MAX_FINGER_JOINTS: usize = 4;

/// One vector per joint of a finger.
type JointVectors = [Vector3<f64>; MAX_FINGER_JOINTS];

/// The per-finger workspace: everything at one configuration and velocity. The matrices are
/// 4 x 4 with the finger's n joints in their leading rows or columns.
#[derive(Clone, Debug, serde::Serialize, serde::Deserialize)]
pub(crate) struct FingerWork {
    n: usize,
    origin: JointVectors,
    axis: JointVectors,
    position: JointVectors,
    com: JointVectors,
    inertia_world: [Matrix3<f64>; MAX_FINGER_JOINTS],
    /// Link COM Jacobian columns, linear and angular: [link][column], zero for column > link.
    jv: [JointVectors; MAX_FINGER_JOINTS],
    jw: [JointVectors; MAX_FINGER_JOINTS],
    pub tip_position: Vector3<f64>,
    pub tip_rotation: Matrix3<f64>,
    pub tip_axis: Vector3<f64>,
    /// G, 4 x n.
    pub jacobian: Matrix4<f64>,
    /// I*, n x n.
    pub mass: Matrix4<f64>,
    /// Cholesky factor of I*.
    pub mass_factor: Matrix4<f64>,
    pub mass_ok: bool,
    /// Cholesky factor of G^T W G (W: the active contact directions).
    gram_factor: Matrix4<f64>,
    pub gram_ok: bool,
    /// Whether the Gram factor belongs to the current configuration.
    inverse_ready: bool,
    /// Weight on the world fingertip components: the active contact directions.
    weight: Matrix4<f64>,
    /// Generalised gravity forces, n.
    pub gravity_torque: Vector4<f64>,
}

/// Whether a configuration also factors the weighted Gram matrix behind G^+ (the controller
/// and eq. 20's terms need it; the plant's dynamics do not).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Inverse {
    Needed,
    NotNeeded,
}

/// Output of one velocity pass.
#[derive(Clone, Copy, Debug, Default, serde::Serialize, serde::Deserialize)]
pub(crate) struct VelocityTerms {
    /// G phi_dot (world components, rotation about the tip axis last).
    pub tip_velocity: Vector4<f64>,
    /// G_dot phi_dot.
    pub tip_bias: Vector4<f64>,
}

fn skew(v: &Vector3<f64>) -> Matrix3<f64> {
    Matrix3::new(0.0, -v.z, v.y, v.z, 0.0, -v.x, -v.y, v.x, 0.0)
}

impl FingerWork {
    pub fn new(finger: &Finger) -> FingerWork {
        let n = finger.joint_count();
        assert!(
            n <= MAX_FINGER_JOINTS,
            "the hand file validation admits at most {MAX_FINGER_JOINTS} joints per finger"
        );
        FingerWork {
            n,
            origin: [Vector3::zeros(); MAX_FINGER_JOINTS],
            axis: [Vector3::zeros(); MAX_FINGER_JOINTS],
            position: [Vector3::zeros(); MAX_FINGER_JOINTS],
            com: [Vector3::zeros(); MAX_FINGER_JOINTS],
            inertia_world: [Matrix3::zeros(); MAX_FINGER_JOINTS],
            jv: [[Vector3::zeros(); MAX_FINGER_JOINTS]; MAX_FINGER_JOINTS],
            jw: [[Vector3::zeros(); MAX_FINGER_JOINTS]; MAX_FINGER_JOINTS],
            tip_position: Vector3::zeros(),
            tip_rotation: Matrix3::identity(),
            tip_axis: Vector3::zeros(),
            jacobian: Matrix4::zeros(),
            mass: Matrix4::zeros(),
            mass_factor: Matrix4::zeros(),
            mass_ok: false,
            gram_factor: Matrix4::zeros(),
            gram_ok: false,
            inverse_ready: false,
            weight: Matrix4::identity(),
            gravity_torque: Vector4::zeros(),
        }
    }

    /// Frames, Jacobians, I*, gravity forces and, when asked, the factor of the weighted Gram
    /// matrix at joint positions `q`; `contact_frame` is the contact frame in the world (it
    /// sets which world directions are active).
    pub fn configure(
        &mut self,
        finger: &Finger,
        q: &[f64],
        gravity: &Vector3<f64>,
        contact_frame: &Matrix3<f64>,
        inverse: Inverse,
    ) {
        let n = self.n;
        let mut rotation = finger.base_rotation;
        let mut position = finger.base_position;
        for (j, joint) in finger.joints.iter().enumerate() {
            let origin = position + rotation * joint.offset;
            let axis = rotation * joint.axis;
            match joint.kind {
                JointKind::Revolute => {
                    rotation *= nalgebra::Rotation3::from_axis_angle(
                        &Unit::new_unchecked(joint.axis),
                        q[j],
                    )
                    .matrix();
                    position = origin;
                }
                JointKind::Prismatic => position = origin + axis * q[j],
            }
            self.origin[j] = origin;
            self.axis[j] = axis;
            self.position[j] = position;
            self.com[j] = position + rotation * joint.center_of_mass;
            self.inertia_world[j] = rotation * joint.inertia * rotation.transpose();
        }
        self.tip_position = position + rotation * finger.tip_offset;
        self.tip_rotation = rotation;
        self.tip_axis = rotation * finger.tip_axis;
        for (k, joint) in finger.joints.iter().enumerate() {
            let (linear, angular) = match joint.kind {
                JointKind::Revolute => (
                    self.axis[k].cross(&(self.tip_position - self.origin[k])),
                    self.axis[k],
                ),
                JointKind::Prismatic => (self.axis[k], Vector3::zeros()),
            };
            self.jacobian
                .fixed_view_mut::<3, 1>(0, k)
                .copy_from(&linear);
            self.jacobian[(3, k)] = self.tip_axis.dot(&angular);
            for j in k..n {
                let (linear, angular) = match joint.kind {
                    JointKind::Revolute => (
                        self.axis[k].cross(&(self.com[j] - self.origin[k])),
                        self.axis[k],
                    ),
                    JointKind::Prismatic => (self.axis[k], Vector3::zeros()),
                };
                self.jv[j][k] = linear;
                self.jw[j][k] = angular;
            }
        }
        self.mass = Matrix4::zeros();
        self.gravity_torque = Vector4::zeros();
        for (j, joint) in finger.joints.iter().enumerate() {
            self.mass[(j, j)] += joint.reflected_inertia;
            let (linear, angular) = (&self.jv[j], &self.jw[j]);
            let mut inertia_columns = [Vector3::zeros(); MAX_FINGER_JOINTS];
            for l in 0..=j {
                inertia_columns[l] = self.inertia_world[j] * angular[l];
            }
            for k in 0..=j {
                self.gravity_torque[k] += joint.mass * linear[k].dot(gravity);
                for l in 0..=k {
                    self.mass[(k, l)] += joint.mass * linear[k].dot(&linear[l])
                        + angular[k].dot(&inertia_columns[l]);
                }
            }
        }
        for k in 0..n {
            for l in k + 1..n {
                self.mass[(k, l)] = self.mass[(l, k)];
            }
        }
        self.mass_factor = self.mass;
        self.mass_ok = cholesky_in_place(&mut self.mass_factor.view_mut((0, 0), (n, n)));
        self.inverse_ready = false;
        if inverse == Inverse::Needed {
            self.factor_inverse(finger, contact_frame);
        }
    }

    /// The factor of the weighted Gram matrix behind G^+ at the configured joint positions,
    /// for a workspace configured without it.
    pub fn factor_inverse(&mut self, finger: &Finger, contact_frame: &Matrix3<f64>) {
        let n = self.n;
        // W = T E T^T: the active contact directions, expressed in world components.
        let mut weight = Matrix4::zeros();
        for (direction, &active) in finger.active.iter().enumerate().take(3) {
            if active {
                let column = contact_frame.column(direction);
                let outer = column * column.transpose();
                let mut block = weight.fixed_view_mut::<3, 3>(0, 0);
                block += outer;
            }
        }
        weight[(3, 3)] = if finger.active[3] { 1.0 } else { 0.0 };
        self.weight = weight;
        self.inverse_ready = true;
        let scale = self.jacobian.amax().max(1e-300);
        // G^T (W G); the columns beyond n are zero.
        self.gram_factor = self.jacobian.transpose() * (weight * self.jacobian);
        let largest = (0..n).map(|k| self.gram_factor[(k, k)]).fold(0.0, f64::max);
        self.gram_ok = cholesky_in_place(&mut self.gram_factor.view_mut((0, 0), (n, n)))
            && (0..n).all(|k| {
                self.gram_factor[(k, k)].powi(2) > 1e-12 * largest.max(scale * scale * 1e-30)
            });
    }

    /// out = G^+ x, the generalised inverse weighted by the active contact directions
    /// ((G^T W G)^-1 G^T W x): exact, G^+ G = I, for a full-rank weighted G.
    pub fn pseudo_inverse(&self, x: &Vector4<f64>, out: &mut [f64]) {
        debug_assert!(
            self.inverse_ready,
            "configured without the generalised inverse"
        );
        let weighted = self.jacobian.tr_mul(&(self.weight * x));
        out[..self.n].copy_from_slice(&weighted.as_slice()[..self.n]);
        cholesky_solve(&self.gram_factor, &mut out[..self.n]);
    }

    /// out = I* v.
    pub fn mass_times(&self, v: &[f64], out: &mut [f64]) {
        for k in 0..self.n {
            out[k] = (0..self.n).map(|l| self.mass[(k, l)] * v[l]).sum();
        }
    }

    /// out = G^T f.
    pub fn jacobian_transpose_times(&self, f: &Vector4<f64>, out: &mut [f64]) {
        out[..self.n].copy_from_slice(&self.jacobian.tr_mul(f).as_slice()[..self.n]);
    }

    /// One forward pass at joint velocities `qd` (with zero joint acceleration): fills
    /// `coriolis` (phi_dot^T P* phi_dot, length n) and returns G phi_dot and G_dot phi_dot.
    pub fn velocity_pass(
        &self,
        finger: &Finger,
        qd: &[f64],
        coriolis: &mut [f64],
    ) -> VelocityTerms {
        let n = self.n;
        let (mut omega, mut alpha) = (Vector3::zeros(), Vector3::zeros());
        let (mut velocity, mut acceleration) = (Vector3::zeros(), Vector3::zeros());
        let mut previous = finger.base_position;
        coriolis[..n].fill(0.0);
        for (j, joint) in finger.joints.iter().enumerate() {
            let arm = self.origin[j] - previous;
            let origin_velocity = velocity + omega.cross(&arm);
            let origin_acceleration =
                acceleration + alpha.cross(&arm) + omega.cross(&omega.cross(&arm));
            let axis_rate = self.axis[j] * qd[j];
            match joint.kind {
                JointKind::Revolute => {
                    alpha += omega.cross(&axis_rate);
                    omega += axis_rate;
                    velocity = origin_velocity;
                    acceleration = origin_acceleration;
                }
                JointKind::Prismatic => {
                    let slide = self.position[j] - self.origin[j];
                    velocity = origin_velocity + omega.cross(&slide) + axis_rate;
                    acceleration = origin_acceleration
                        + alpha.cross(&slide)
                        + omega.cross(&omega.cross(&slide))
                        + 2.0 * omega.cross(&axis_rate);
                }
            }
            previous = self.position[j];
            let arm = self.com[j] - self.position[j];
            let com_acceleration =
                acceleration + alpha.cross(&arm) + omega.cross(&omega.cross(&arm));
            let inertia = &self.inertia_world[j];
            let moment = inertia * alpha + omega.cross(&(inertia * omega));
            for k in 0..=j {
                coriolis[k] +=
                    joint.mass * self.jv[j][k].dot(&com_acceleration) + self.jw[j][k].dot(&moment);
            }
        }
        let arm = self.tip_position - previous;
        let tip_linear_velocity = velocity + omega.cross(&arm);
        let tip_linear_bias = acceleration + alpha.cross(&arm) + omega.cross(&omega.cross(&arm));
        VelocityTerms {
            tip_velocity: Vector4::new(
                tip_linear_velocity.x,
                tip_linear_velocity.y,
                tip_linear_velocity.z,
                self.tip_axis.dot(&omega),
            ),
            // (d/dt of the tip axis) . omega = (omega x a) . omega = 0.
            tip_bias: Vector4::new(
                tip_linear_bias.x,
                tip_linear_bias.y,
                tip_linear_bias.z,
                self.tip_axis.dot(&alpha),
            ),
        }
    }
}

/// A (4 x 6) of finger i: the fingertip-space velocity of the object's material point at the
/// fingertip centre, [I, -[r]x; 0, n^T] with r = p_tip - p_o and n the contact normal (world),
/// eqs. (4)-(6) as W R.
pub(crate) fn contact_map(
    tip_position: &Vector3<f64>,
    object_position: &Vector3<f64>,
    normal: &Vector3<f64>,
) -> SMatrix<f64, 4, 6> {
    let arm = tip_position - object_position;
    let mut map = SMatrix::<f64, 4, 6>::zeros();
    map.fixed_view_mut::<3, 3>(0, 0).fill_with_identity();
    map.fixed_view_mut::<3, 3>(0, 3).copy_from(&(-skew(&arm)));
    map[(3, 3)] = normal.x;
    map[(3, 4)] = normal.y;
    map[(3, 5)] = normal.z;
    map
}

/// dA/dt for a fingertip moving at `tip_velocity` (m/s) and an object twist [v; omega]:
/// [0, -[v_tip - v_o]x; 0, (omega x n)^T].
pub(crate) fn contact_map_rate(
    tip_velocity: &Vector3<f64>,
    twist: &SMatrix<f64, 6, 1>,
    normal: &Vector3<f64>,
) -> SMatrix<f64, 4, 6> {
    let linear = Vector3::new(twist[0], twist[1], twist[2]);
    let omega = Vector3::new(twist[3], twist[4], twist[5]);
    let mut rate = SMatrix::<f64, 4, 6>::zeros();
    rate.fixed_view_mut::<3, 3>(0, 3)
        .copy_from(&(-skew(&(tip_velocity - linear))));
    let normal_rate = omega.cross(normal);
    rate[(3, 3)] = normal_rate.x;
    rate[(3, 4)] = normal_rate.y;
    rate[(3, 5)] = normal_rate.z;
    rate
}

fn rotation_from_vector(v: &[f64; 3]) -> UnitQuaternion<f64> {
    UnitQuaternion::from_scaled_axis(Vector3::from(*v))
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

impl Hand {
    /// Builds and validates the model: every value, the joint-space inertia, the rank of each
    /// finger's Jacobian in its active contact directions, and that each fingertip reaches
    /// its initial deformation.
    pub fn new(description: &HandDescription) -> Result<Hand, HandFileError> {
        let origin = format!("hand `{}`", description.name);
        let origin = origin.as_str();
        description.validate(origin)?;
        let mut joints = Vec::new();
        let mut fingers = Vec::new();
        for (index, finger) in description.fingers.iter().enumerate() {
            let first_joint = joints.len();
            let chain: Vec<Joint> = finger
                .joints
                .iter()
                .enumerate()
                .map(|(j, joint)| {
                    joints.push(JointInfo {
                        finger: index + 1,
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
                        reflected_inertia: joint.motor_inertia
                            / (joint.transmission * joint.transmission),
                    }
                })
                .collect();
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
            fingers.push(Finger {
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
            });
        }
        let object = &description.object;
        let mut active = [false; 6];
        for dof in &object.degrees_of_freedom {
            active[dof.twist_index()] = true;
        }
        // The DOFs in twist order, whatever order the file lists them in.
        let dofs: Vec<ObjectDegreeOfFreedom> = ObjectDegreeOfFreedom::ALL
            .into_iter()
            .filter(|dof| active[dof.twist_index()])
            .collect();
        let permutation: Vec<usize> = dofs
            .iter()
            .map(|dof| {
                object
                    .degrees_of_freedom
                    .iter()
                    .position(|d| d == dof)
                    .unwrap()
            })
            .collect();
        let settings = &description.controller;
        let settings = ControllerSettings {
            position_gain: permutation
                .iter()
                .map(|&i| settings.position_gain[i])
                .collect(),
            velocity_gain: permutation
                .iter()
                .map(|&i| settings.velocity_gain[i])
                .collect(),
            gamma_mode: settings.gamma_mode,
            internal_force: settings.internal_force,
            grasp_bandwidth: settings.grasp_bandwidth,
            slip_threshold: settings.slip_threshold,
        };
        let object_rotation = rotation_from_vector(&object.orientation);
        let object_position = Vector3::from(object.position);
        let trajectories = dofs
            .iter()
            .map(|dof| {
                let start = if dof.is_rotation() {
                    0.0
                } else {
                    object_position[dof.twist_index()]
                };
                description
                    .task
                    .moves
                    .iter()
                    .find(|m| m.degree_of_freedom == *dof)
                    .map_or(
                        TrapezoidalTrajectory {
                            x_start: start,
                            x_travel: 0.0,
                            t_move: 1.0,
                            accel_fraction: 0.25,
                            t_start: 0.0,
                        },
                        |m| TrapezoidalTrajectory {
                            x_start: start,
                            x_travel: m.travel,
                            t_move: m.t_move,
                            accel_fraction: m.accel_fraction,
                            t_start: m.t_start,
                        },
                    )
            })
            .collect();
        let gravity = if description.gravity {
            Vector3::from(description.gravity_acceleration)
        } else {
            Vector3::zeros()
        };
        let mut hand = Hand {
            description: description.clone(),
            joints,
            dofs,
            fingers,
            object: ObjectModel {
                mass: object.mass,
                inertia: Matrix3::from_fn(|r, c| object.inertia[r][c]),
            },
            gravity,
            settings,
            trajectories,
            initial: InitialState {
                joint_positions: description
                    .fingers
                    .iter()
                    .flat_map(|f| f.initial_joint_positions.iter().copied())
                    .collect(),
                torsion: vec![0.0; description.fingers.len()],
                object_position,
                object_rotation,
            },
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
        let mut grasp = super::terms::GraspSolver::new(self);
        let centres: Vec<Vector3<f64>> = self
            .fingers
            .iter()
            .map(|f| self.initial.object_position + rotation * f.undeformed_center)
            .collect();
        grasp.set_geometry(self, &centres, &self.initial.object_position, &rotation);
        let weight = super::terms::gravity_wrench(self, &rotation, &Vector3::zeros());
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
    /// in the active translational directions (damped Gauss-Newton from the file's guess),
    /// and checks the joint-space inertia and the rank of G in the active directions.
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
        let object_position = self.initial.object_position;
        for (i, finger) in self.fingers.iter().enumerate() {
            let key = format!("fingers[{}]", i + 1);
            let n = finger.joint_count();
            let range = finger.first_joint..finger.first_joint + n;
            let mut q: Vec<f64> = self.initial.joint_positions[range.clone()].to_vec();
            let mut work = FingerWork::new(finger);
            let frame = finger.contact_frame(&rotation);
            let target = deformations[i];
            let rows: Vec<usize> = (0..3).filter(|&d| finger.active[d]).collect();
            let mut residual = f64::INFINITY;
            for _ in 0..100 {
                work.configure(finger, &q, &self.gravity, &frame, Inverse::Needed);
                let deformation =
                    finger.deformation_position(&work.tip_position, &object_position, &rotation);
                let error: Vec<f64> = rows.iter().map(|&d| target[d] - deformation[d]).collect();
                residual = error.iter().map(|e| e.abs()).fold(0.0, f64::max);
                if residual < 1e-14 {
                    break;
                }
                // Jacobian of the active deformation components: (C^T G_pos) rows.
                let jacobian = DMatrix::from_fn(rows.len(), n, |r, k| {
                    (0..3)
                        .map(|a| frame[(a, rows[r])] * work.jacobian[(a, k)])
                        .sum::<f64>()
                });
                let mut normal = jacobian.transpose() * &jacobian;
                let damping = 1e-12 * normal.diagonal().amax().max(1e-300);
                for k in 0..n {
                    normal[(k, k)] += damping;
                }
                let mut step =
                    jacobian.transpose() * DMatrix::from_column_slice(rows.len(), 1, &error);
                if !lu_solve_in_place(&mut normal, &mut step) {
                    break;
                }
                for k in 0..n {
                    q[k] += step[(k, 0)];
                }
            }
            if residual.is_nan() || residual >= 1e-10 {
                return Err(invalid(
                    origin,
                    format!("{key}.initial_joint_positions"),
                    format!(
                        "from this starting guess the fingertip does not reach its initial deformation (residual {residual:.3e} m)"
                    ),
                ));
            }
            work.configure(finger, &q, &self.gravity, &frame, Inverse::Needed);
            if !work.mass_ok {
                return Err(invalid(
                    origin,
                    format!("{key}.joints"),
                    "the joint-space inertia is singular: some joint moves no mass and has no motor inertia",
                ));
            }
            if !work.gram_ok {
                return Err(invalid(
                    origin,
                    format!("{key}.fingertip.stiffness"),
                    format!(
                        "the active contact directions do not determine the finger's {n} joint motions (G restricted to them is rank deficient)"
                    ),
                ));
            }
            self.initial.joint_positions[range].copy_from_slice(&q);
            self.initial.torsion[i] = target[3];
        }
        Ok(())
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

    /// The desired motion of active DOF `index` (0-based in [`Hand::object_degrees_of_freedom`]).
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

    /// A workspace of finger `finger` (0-based) configured at its joint positions, with the
    /// active directions of the contact frame at `object_pose` (allocates).
    fn configured_finger(
        &self,
        finger: usize,
        joint_positions: &[f64],
        object_pose: &ObjectPose,
    ) -> FingerWork {
        let model = &self.fingers[finger];
        let mut work = FingerWork::new(model);
        let frame = self.contact_frame(finger, object_pose);
        work.configure(
            model,
            joint_positions,
            &self.gravity,
            &frame,
            Inverse::Needed,
        );
        work
    }

    /// Kinematics and dynamics of finger `finger` (0-based) at its joint positions and
    /// velocities, with the active directions of the contact frame at `object_pose`.
    pub fn finger_kinematics(
        &self,
        finger: usize,
        joint_positions: &[f64],
        joint_velocities: &[f64],
        object_pose: &ObjectPose,
    ) -> FingerKinematics {
        let model = &self.fingers[finger];
        let work = self.configured_finger(finger, joint_positions, object_pose);
        let n = model.joint_count();
        let mut coriolis = vec![0.0; n];
        let terms = work.velocity_pass(model, joint_velocities, &mut coriolis);
        FingerKinematics {
            tip_position: work.tip_position,
            tip_rotation: work.tip_rotation,
            tip_axis: work.tip_axis,
            jacobian: DMatrix::from_fn(4, n, |r, c| work.jacobian[(r, c)]),
            mass_matrix: DMatrix::from_fn(n, n, |r, c| work.mass[(r, c)]),
            coriolis: DVector::from_vec(coriolis),
            gravity_torque: DVector::from_fn(n, |r, _| work.gravity_torque[r]),
            tip_bias_acceleration: terms.tip_bias,
            tip_velocity: terms.tip_velocity,
        }
    }

    /// G^+ x for finger `finger` (0-based) at its joint positions: the generalised inverse
    /// weighted by the active contact directions, eq. (13).
    pub fn fingertip_pseudo_inverse(
        &self,
        finger: usize,
        joint_positions: &[f64],
        object_pose: &ObjectPose,
        x: &Vector4<f64>,
    ) -> DVector<f64> {
        let work = self.configured_finger(finger, joint_positions, object_pose);
        let mut out = vec![0.0; self.fingers[finger].joint_count()];
        work.pseudo_inverse(x, &mut out);
        DVector::from_vec(out)
    }

    /// A of finger `finger` (0-based): the 4 x 6 block of W R (eqs. 4-6) for a fingertip
    /// centre at `tip_position` and the object at `object_pose`.
    pub fn contact_map(
        &self,
        finger: usize,
        tip_position: &Vector3<f64>,
        object_pose: &ObjectPose,
    ) -> SMatrix<f64, 4, 6> {
        let frame = self.contact_frame(finger, object_pose);
        contact_map(
            tip_position,
            &Vector3::from(object_pose.position),
            &frame.column(0).into_owned(),
        )
    }

    /// dA/dt of finger `finger` (0-based) (the paper's R' terms): fingertip centre velocity
    /// (m/s), object twist [v; omega] (world) and pose.
    pub fn contact_map_rate(
        &self,
        finger: usize,
        tip_velocity: &Vector3<f64>,
        object_twist: &[f64; 6],
        object_pose: &ObjectPose,
    ) -> SMatrix<f64, 4, 6> {
        let frame = self.contact_frame(finger, object_pose);
        contact_map_rate(
            tip_velocity,
            &SMatrix::<f64, 6, 1>::from_column_slice(object_twist),
            &frame.column(0).into_owned(),
        )
    }

    /// Index of finger `finger`'s (0-based) joints in the joint vector.
    pub fn finger_joint_range(&self, finger: usize) -> std::ops::Range<usize> {
        let model = &self.fingers[finger];
        model.first_joint..model.first_joint + model.joint_count()
    }
}
