//! Per-finger kinematics and dynamics in a preallocated workspace: the fingertip Jacobian G,
//! its weighted generalised inverse, the velocity-product terms behind the Hessian H, the
//! joint-space inertia I* and the Coriolis terms of the inertia power array P*; the contact
//! map A and its rate; and the allocating [`Hand`] tools built on them.

use nalgebra::{DMatrix, DVector, Matrix3, Matrix4, SMatrix, Vector3, Vector4};

use super::dense::{cholesky_in_place, cholesky_solve_small};
use super::hand::{Finger, Hand};
use super::joint::JointKind;
use super::object::ObjectPose;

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
#[derive(Clone, Copy, Debug, serde::Serialize, serde::Deserialize)]
pub(crate) struct FingerWork {
    joint_count: usize,
    origin: JointVectors,
    axis: JointVectors,
    position: JointVectors,
    center_of_mass: JointVectors,
    inertia_world: [Matrix3<f64>; MAX_FINGER_JOINTS],
    /// Link centre-of-mass Jacobian columns, linear and angular: [link][column], zero for
    /// column > link.
    linear_jacobian: [JointVectors; MAX_FINGER_JOINTS],
    angular_jacobian: [JointVectors; MAX_FINGER_JOINTS],
    pub tip_position: Vector3<f64>,
    pub tip_rotation: Matrix3<f64>,
    pub tip_axis: Vector3<f64>,
    /// G, 4 x n.
    pub jacobian: Matrix4<f64>,
    /// I*, n x n.
    pub mass: Matrix4<f64>,
    /// Cholesky factor of I*.
    mass_factor: Matrix4<f64>,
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
    /// Per revolute joint, where its sine and cosine come from.
    angle_bases: [AngleBase; MAX_FINGER_JOINTS],
}

/// Within this distance (rad) of its base, an angle's sine and cosine come from the base by
/// the angle-sum formula (within 2 ulp, the seventh- and eighth-order Taylor series of the
/// offset being exact to 1e-17 there); beyond it the library computes them and the angle
/// becomes the base.
const NEAR_BASE: f64 = 0.05;

/// An angle (rad) with its sine and cosine from the library. A joint moves little within a
/// control period, so the Runge-Kutta stages take their sines from the base at an eighth of
/// the cost of libm's sincos (which took 5 % of a spatial hand's period).
#[derive(Clone, Copy, Debug, serde::Serialize, serde::Deserialize)]
struct AngleBase {
    angle: f64,
    sin: f64,
    cos: f64,
}

impl AngleBase {
    /// No base yet: an angle no joint reaches, so that the first comes from the library (and
    /// finite, as FMU state snapshots require).
    const UNSET: AngleBase = AngleBase {
        angle: f64::MAX,
        sin: 0.0,
        cos: 1.0,
    };

    /// (sin, cos) of `angle`, from the base when near it; otherwise from the library, and a
    /// finite `angle` becomes the base.
    fn sin_cos(&mut self, angle: f64) -> (f64, f64) {
        let offset = angle - self.angle;
        if offset.abs() <= NEAR_BASE {
            return self.at_offset(offset);
        }
        let (sin, cos) = angle.sin_cos();
        if angle.is_finite() {
            *self = AngleBase { angle, sin, cos };
        }
        (sin, cos)
    }

    /// (sin, cos) of the base angle plus `offset` (|offset| <= NEAR_BASE).
    fn at_offset(&self, offset: f64) -> (f64, f64) {
        let square = offset * offset;
        let sin = offset
            * (1.0
                - square
                    * (1.0 / 6.0)
                    * (1.0 - square * (1.0 / 20.0) * (1.0 - square * (1.0 / 42.0))));
        let cos = 1.0
            - square
                * 0.5
                * (1.0
                    - square
                        * (1.0 / 12.0)
                        * (1.0 - square * (1.0 / 30.0) * (1.0 - square * (1.0 / 56.0))));
        (
            self.sin * cos + self.cos * sin,
            self.cos * cos - self.sin * sin,
        )
    }
}

/// The rotation by an angle with sine `sin` and cosine `cos` about the unit `axis`
/// (Rodrigues: cos I + sin [a]x + (1 - cos) a a^T).
fn axis_rotation(axis: &Vector3<f64>, sin: f64, cos: f64) -> Matrix3<f64> {
    let versine = 1.0 - cos;
    let (x, y, z) = (axis.x, axis.y, axis.z);
    Matrix3::new(
        x * x * versine + cos,
        x * y * versine - z * sin,
        x * z * versine + y * sin,
        x * y * versine + z * sin,
        y * y * versine + cos,
        y * z * versine - x * sin,
        x * z * versine - y * sin,
        y * z * versine + x * sin,
        z * z * versine + cos,
    )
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
            (1..=MAX_FINGER_JOINTS).contains(&n),
            "the hand file validation admits one to {MAX_FINGER_JOINTS} joints per finger"
        );
        FingerWork {
            joint_count: n,
            origin: [Vector3::zeros(); MAX_FINGER_JOINTS],
            axis: [Vector3::zeros(); MAX_FINGER_JOINTS],
            position: [Vector3::zeros(); MAX_FINGER_JOINTS],
            center_of_mass: [Vector3::zeros(); MAX_FINGER_JOINTS],
            inertia_world: [Matrix3::zeros(); MAX_FINGER_JOINTS],
            linear_jacobian: [[Vector3::zeros(); MAX_FINGER_JOINTS]; MAX_FINGER_JOINTS],
            angular_jacobian: [[Vector3::zeros(); MAX_FINGER_JOINTS]; MAX_FINGER_JOINTS],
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
            angle_bases: [AngleBase::UNSET; MAX_FINGER_JOINTS],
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
        // One copy per joint count, so that the loops have fixed bounds and unroll.
        match self.joint_count {
            1 => self.configure_joints::<1>(finger, q, gravity),
            2 => self.configure_joints::<2>(finger, q, gravity),
            3 => self.configure_joints::<3>(finger, q, gravity),
            _ => self.configure_joints::<MAX_FINGER_JOINTS>(finger, q, gravity),
        }
        self.inverse_ready = false;
        if inverse == Inverse::Needed {
            self.factor_inverse(finger, contact_frame);
        }
    }

    /// [`FingerWork::configure`] without the generalised inverse for a finger of `N` joints.
    fn configure_joints<const N: usize>(
        &mut self,
        finger: &Finger,
        q: &[f64],
        gravity: &Vector3<f64>,
    ) {
        let (joints, q) = (&finger.joints[..N], &q[..N]);
        let mut rotation = finger.base_rotation;
        let mut position = finger.base_position;
        for (j, joint) in joints.iter().enumerate() {
            let origin = position + rotation * joint.offset;
            let axis = rotation * joint.axis;
            match joint.kind {
                JointKind::Revolute => {
                    let (sin, cos) = self.angle_bases[j].sin_cos(q[j]);
                    rotation *= axis_rotation(&joint.axis, sin, cos);
                    position = origin;
                }
                JointKind::Prismatic => position = origin + axis * q[j],
            }
            self.origin[j] = origin;
            self.axis[j] = axis;
            self.position[j] = position;
            self.center_of_mass[j] = position + rotation * joint.center_of_mass;
            self.inertia_world[j] = rotation * joint.inertia * rotation.transpose();
        }
        self.tip_position = position + rotation * finger.tip_offset;
        self.tip_rotation = rotation;
        self.tip_axis = rotation * finger.tip_axis;
        for (k, joint) in joints.iter().enumerate() {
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
            for j in k..N {
                let (linear, angular) = match joint.kind {
                    JointKind::Revolute => (
                        self.axis[k].cross(&(self.center_of_mass[j] - self.origin[k])),
                        self.axis[k],
                    ),
                    JointKind::Prismatic => (self.axis[k], Vector3::zeros()),
                };
                self.linear_jacobian[j][k] = linear;
                self.angular_jacobian[j][k] = angular;
            }
        }
        self.mass = Matrix4::zeros();
        self.gravity_torque = Vector4::zeros();
        for (j, joint) in joints.iter().enumerate() {
            self.mass[(j, j)] += joint.reflected_inertia;
            let (linear, angular) = (&self.linear_jacobian[j], &self.angular_jacobian[j]);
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
        for k in 0..N {
            for l in k + 1..N {
                self.mass[(k, l)] = self.mass[(l, k)];
            }
        }
        self.mass_factor = self.mass;
        self.mass_ok = cholesky_in_place(&mut self.mass_factor.fixed_view_mut::<N, N>(0, 0));
    }

    /// The factor of the weighted Gram matrix behind G^+ at the configured joint positions,
    /// for a workspace configured without it.
    pub fn factor_inverse(&mut self, finger: &Finger, contact_frame: &Matrix3<f64>) {
        let n = self.joint_count;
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
        out[..self.joint_count].copy_from_slice(&weighted.as_slice()[..self.joint_count]);
        cholesky_solve_small(&self.gram_factor, &mut out[..self.joint_count]);
    }

    /// v <- I*^-1 v (length n).
    pub fn mass_solve(&self, v: &mut [f64]) {
        cholesky_solve_small(&self.mass_factor, v);
    }

    /// out = I* v.
    pub fn mass_times(&self, v: &[f64], out: &mut [f64]) {
        for k in 0..self.joint_count {
            out[k] = (0..self.joint_count)
                .map(|l| self.mass[(k, l)] * v[l])
                .sum();
        }
    }

    /// out = G^T f.
    pub fn jacobian_transpose_times(&self, f: &Vector4<f64>, out: &mut [f64]) {
        out[..self.joint_count]
            .copy_from_slice(&self.jacobian.tr_mul(f).as_slice()[..self.joint_count]);
    }

    /// One forward pass at joint velocities `qd` (with zero joint acceleration): fills
    /// `coriolis` (phi_dot^T P* phi_dot, length n) and returns G phi_dot and G_dot phi_dot.
    pub fn velocity_pass(
        &self,
        finger: &Finger,
        qd: &[f64],
        coriolis: &mut [f64],
    ) -> VelocityTerms {
        // One copy per joint count, so that the loops have fixed bounds and unroll.
        match self.joint_count {
            1 => self.velocity_pass_joints::<1>(finger, qd, coriolis),
            2 => self.velocity_pass_joints::<2>(finger, qd, coriolis),
            3 => self.velocity_pass_joints::<3>(finger, qd, coriolis),
            _ => self.velocity_pass_joints::<MAX_FINGER_JOINTS>(finger, qd, coriolis),
        }
    }

    /// [`FingerWork::velocity_pass`] for a finger of `N` joints.
    fn velocity_pass_joints<const N: usize>(
        &self,
        finger: &Finger,
        qd: &[f64],
        coriolis: &mut [f64],
    ) -> VelocityTerms {
        let (joints, qd, coriolis) = (&finger.joints[..N], &qd[..N], &mut coriolis[..N]);
        let (mut omega, mut alpha) = (Vector3::zeros(), Vector3::zeros());
        let (mut velocity, mut acceleration) = (Vector3::zeros(), Vector3::zeros());
        let mut previous = finger.base_position;
        coriolis.fill(0.0);
        for (j, joint) in joints.iter().enumerate() {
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
            let arm = self.center_of_mass[j] - self.position[j];
            let com_acceleration =
                acceleration + alpha.cross(&arm) + omega.cross(&omega.cross(&arm));
            let inertia = &self.inertia_world[j];
            let moment = inertia * alpha + omega.cross(&(inertia * omega));
            for k in 0..=j {
                coriolis[k] += joint.mass * self.linear_jacobian[j][k].dot(&com_acceleration)
                    + self.angular_jacobian[j][k].dot(&moment);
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

impl Hand {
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
}

#[cfg(test)]
mod tests {
    use super::{AngleBase, NEAR_BASE};

    #[test]
    fn sines_from_a_base_are_within_two_ulp_of_the_library() {
        let mut worst: f64 = 0.0;
        for base in [-3.0, -1.2, -0.3, 0.0, 0.4, 1.5, 2.9] {
            let mut angle_base = AngleBase::UNSET;
            angle_base.sin_cos(base);
            for step in -1000..=1000 {
                let angle = base + 0.999 * NEAR_BASE * f64::from(step) / 1000.0;
                let (sin, cos) = angle_base.sin_cos(angle);
                assert_eq!(angle_base.angle, base, "stays the base near it");
                worst = worst
                    .max((sin - angle.sin()).abs())
                    .max((cos - angle.cos()).abs());
            }
        }
        assert!(worst <= 2.0 * f64::EPSILON, "{worst:e}");
        // The first angle and those beyond NEAR_BASE: the library's values, and a new base.
        let mut angle_base = AngleBase::UNSET;
        for angle in [0.01, 0.2] {
            assert_eq!(angle_base.sin_cos(angle), angle.sin_cos());
            assert_eq!(angle_base.angle, angle);
        }
        assert!(angle_base.sin_cos(f64::NAN).0.is_nan());
        assert_eq!(angle_base.angle, 0.2, "a NaN does not become the base");
    }
}
