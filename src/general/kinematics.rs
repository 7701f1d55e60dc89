//! Per-finger kinematics and dynamics preallocated, at one state: the fingertip Jacobian G,
//! its weighted generalised inverse, the velocity-product terms behind the Hessian H, the
//! joint-space inertia I* and the Coriolis terms of the inertia power array P*; the contact
//! map A and its rate; and the allocating [`HandModel`] tools built on them.

use nalgebra::{DMatrix, DVector, Matrix3, Matrix4, SMatrix, Vector3, Vector4};

use super::dense::{cholesky_in_place, cholesky_solve_small, product};
use super::hand::{Finger, HandModel, Joint};
use super::joint::JointKind;
use super::object::ObjectPose;
use super::scalar::{Arithmetic, Masked, Real};
pub(crate) use super::scalar::{FingerAngles, JointSines, MAX_FINGER_JOINTS, UNSET_ANGLES};

mod velocity;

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

/// One vector per joint of a finger.
type JointVectors<T> = [Vector3<T>; MAX_FINGER_JOINTS];

/// The per-finger terms: everything at one configuration and velocity. The matrices are
/// 4 x 4 with the finger's n joints in their leading rows or columns.
#[derive(Clone, Copy, Debug, serde::Serialize, serde::Deserialize)]
pub(crate) struct FingerTerms<T: Arithmetic = f64> {
    joint_count: usize,
    origin: JointVectors<T>,
    axis: JointVectors<T>,
    position: JointVectors<T>,
    center_of_mass: JointVectors<T>,
    inertia_world: [Matrix3<T>; MAX_FINGER_JOINTS],
    /// Link centre-of-mass Jacobian columns, linear and angular: [link][column], zero for
    /// column > link.
    linear_jacobian: [JointVectors<T>; MAX_FINGER_JOINTS],
    angular_jacobian: [JointVectors<T>; MAX_FINGER_JOINTS],
    pub tip_position: Vector3<T>,
    pub tip_rotation: Matrix3<T>,
    pub tip_axis: Vector3<T>,
    /// G, 4 x n.
    pub jacobian: Matrix4<T>,
    /// I*, n x n.
    pub mass: Matrix4<T>,
    /// Cholesky factor of I*.
    mass_factor: Matrix4<T>,
    pub mass_ok: bool,
    /// Cholesky factor of G^T W G (W: the active contact directions).
    gram_factor: Matrix4<T>,
    pub gram_ok: bool,
    /// Whether the Gram factor belongs to the current configuration.
    inverse_ready: bool,
    /// Weight on the world fingertip components: the active contact directions.
    weight: Matrix4<T>,
    /// Generalised gravity forces, n.
    pub gravity_torque: Vector4<T>,
}

/// The rotation by an angle with sine `sin` and cosine `cos` about the unit `axis`
/// (Rodrigues: cos I + sin [a]x + (1 - cos) a a^T).
#[inline(always)]
fn axis_rotation<T: Arithmetic>(axis: &Vector3<f64>, sin: T, cos: T) -> Matrix3<T> {
    let versine = T::one() - cos;
    let (x, y, z) = (T::from(axis.x), T::from(axis.y), T::from(axis.z));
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

/// Output of one velocity pass.
#[derive(Clone, Copy, Debug, serde::Serialize, serde::Deserialize)]
pub(crate) struct VelocityTerms<T: Arithmetic = f64> {
    /// G phi_dot (world components, rotation about the tip axis last).
    pub tip_velocity: Vector4<T>,
    /// G_dot phi_dot.
    pub tip_bias: Vector4<T>,
}

impl<T: Arithmetic> Default for VelocityTerms<T> {
    fn default() -> Self {
        VelocityTerms {
            tip_velocity: Vector4::zeros(),
            tip_bias: Vector4::zeros(),
        }
    }
}

#[inline]
fn skew<T: Arithmetic>(v: &Vector3<T>) -> Matrix3<T> {
    let zero = T::zero();
    Matrix3::new(zero, -v.z, v.y, v.z, zero, -v.x, -v.y, v.x, zero)
}

impl<T: Arithmetic> FingerTerms<T> {
    pub fn new(finger: &Finger) -> FingerTerms<T> {
        let n = finger.joint_count();
        assert!(
            (1..=MAX_FINGER_JOINTS).contains(&n),
            "the hand file validation admits one to {MAX_FINGER_JOINTS} joints per finger"
        );
        FingerTerms {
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
        }
    }

    /// Frames, Jacobians, I* (with its factor) and gravity forces at joint positions `q`
    /// whose revolute joints have the sines and cosines `sines`.
    #[inline(always)]
    pub fn configure_with_sines(
        &mut self,
        finger: &Finger,
        q: &[T],
        sines: &JointSines<T>,
        gravity: &Vector3<f64>,
    ) {
        // One copy per joint count, so that the loops have fixed bounds and unroll.
        match self.joint_count {
            1 => self.configure_joints::<1>(finger, q, sines, gravity),
            2 => self.configure_joints::<2>(finger, q, sines, gravity),
            3 => self.configure_joints::<3>(finger, q, sines, gravity),
            _ => self.configure_joints::<MAX_FINGER_JOINTS>(finger, q, sines, gravity),
        }
    }

    /// [`FingerTerms::configure_with_sines`] for a finger of `N` joints.
    #[inline(always)]
    fn configure_joints<const N: usize>(
        &mut self,
        finger: &Finger,
        q: &[T],
        sines: &JointSines<T>,
        gravity: &Vector3<f64>,
    ) {
        let joints = &finger.joints[..N];
        self.place_links::<N>(finger, &q[..N], sines);
        self.link_jacobians::<N>(joints);
        self.joint_space_inertia::<N>(joints, gravity);
        self.mass_factor = self.mass;
        self.mass_ok = cholesky_in_place(&mut self.mass_factor.fixed_view_mut::<N, N>(0, 0));
    }

    /// The joint frames, link centres of mass and world inertias, and the fingertip's pose
    /// (eq. 1), from the base outwards.
    #[inline(always)]
    fn place_links<const N: usize>(&mut self, finger: &Finger, q: &[T], sines: &JointSines<T>) {
        let mut rotation: Matrix3<T> = T::lift(&finger.base_rotation);
        let mut position: Vector3<T> = T::lift(&finger.base_position);
        for (j, joint) in finger.joints[..N].iter().enumerate() {
            let origin = position + product(&rotation, &T::lift(&joint.offset));
            let axis = product(&rotation, &T::lift(&joint.axis));
            match joint.kind {
                JointKind::Revolute => {
                    let (sin, cos) = sines[j];
                    rotation = product(&rotation, &axis_rotation(&joint.axis, sin, cos));
                    position = origin;
                }
                JointKind::Prismatic => position = origin + axis * q[j],
            }
            self.origin[j] = origin;
            self.axis[j] = axis;
            self.position[j] = position;
            self.center_of_mass[j] = position + product(&rotation, &T::lift(&joint.center_of_mass));
            let body_to_world = match &joint.principal_inertia {
                // R I with I diagonal: R's columns scaled.
                Some(diagonal) => {
                    let diagonal: Vector3<T> = T::lift(diagonal);
                    Matrix3::from_fn(|r, c| rotation[(r, c)] * diagonal[c])
                }
                None => product(&rotation, &T::lift(&joint.inertia)),
            };
            self.inertia_world[j] = product(&body_to_world, &rotation.transpose());
        }
        self.tip_position = position + product(&rotation, &T::lift(&finger.tip_offset));
        self.tip_rotation = rotation;
        self.tip_axis = product(&rotation, &T::lift(&finger.tip_axis));
    }

    /// The fingertip Jacobian G and every link centre of mass's Jacobian columns.
    #[inline(always)]
    fn link_jacobians<const N: usize>(&mut self, joints: &[Joint]) {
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
    }

    /// I* (eq. 15: links and reflected motor inertia) and the generalised gravity forces.
    #[inline(always)]
    fn joint_space_inertia<const N: usize>(&mut self, joints: &[Joint], gravity: &Vector3<f64>) {
        let gravity: Vector3<T> = T::lift(gravity);
        self.mass = Matrix4::zeros();
        self.gravity_torque = Vector4::zeros();
        for (j, joint) in joints.iter().enumerate() {
            let mass = T::from(joint.mass);
            self.mass[(j, j)] += T::from(joint.reflected_inertia);
            let (linear, angular) = (&self.linear_jacobian[j], &self.angular_jacobian[j]);
            let mut inertia_columns = [Vector3::zeros(); MAX_FINGER_JOINTS];
            // `0..j + 1`, not `0..=j`: an inclusive range's extra end test keeps these loops
            // from unrolling (docs/performance.md).
            for l in 0..j + 1 {
                inertia_columns[l] = product(&self.inertia_world[j], &angular[l]);
            }
            for k in 0..j + 1 {
                self.gravity_torque[k] += mass * linear[k].dot(&gravity);
                for l in 0..k + 1 {
                    self.mass[(k, l)] +=
                        mass * linear[k].dot(&linear[l]) + angular[k].dot(&inertia_columns[l]);
                }
            }
        }
        for k in 0..N {
            for l in k + 1..N {
                self.mass[(k, l)] = self.mass[(l, k)];
            }
        }
    }
}

impl<T: Masked> FingerTerms<T> {
    /// Frames, Jacobians, I* and gravity forces at joint positions `q` (sines from the
    /// joints' bases `bases`), without the generalised inverse.
    #[inline(always)]
    pub fn configure_state(
        &mut self,
        finger: &Finger,
        (q, bases): (&[T], &mut T::Bases),
        gravity: &Vector3<f64>,
    ) {
        let sines = T::joint_sines(finger.joints.iter().map(|joint| joint.kind), q, bases);
        self.configure_with_sines(finger, q, &sines, gravity);
        self.inverse_ready = false;
    }

    /// v <- I*^-1 v (length n).
    #[inline(always)]
    pub fn mass_solve(&self, v: &mut [T]) {
        cholesky_solve_small(&self.mass_factor, v);
    }

    /// out = G^T f.
    #[inline(always)]
    pub fn jacobian_transpose_times(&self, f: &Vector4<T>, out: &mut [T]) {
        // Element by element: a slice copy of at most four values would call memcpy.
        for (k, value) in out[..self.joint_count].iter_mut().enumerate() {
            *value = self.jacobian.column(k).dot(f);
        }
    }

    /// The same terms with every number mapped by `value` (one lane of laned terms).
    pub fn map_values<U: Arithmetic>(&self, value: impl Fn(T) -> U + Copy) -> FingerTerms<U> {
        let vectors = |set: &JointVectors<T>| set.map(|vector| vector.map(value));
        FingerTerms {
            joint_count: self.joint_count,
            origin: vectors(&self.origin),
            axis: vectors(&self.axis),
            position: vectors(&self.position),
            center_of_mass: vectors(&self.center_of_mass),
            inertia_world: self.inertia_world.map(|matrix| matrix.map(value)),
            linear_jacobian: self.linear_jacobian.map(|set| vectors(&set)),
            angular_jacobian: self.angular_jacobian.map(|set| vectors(&set)),
            tip_position: self.tip_position.map(value),
            tip_rotation: self.tip_rotation.map(value),
            tip_axis: self.tip_axis.map(value),
            jacobian: self.jacobian.map(value),
            mass: self.mass.map(value),
            mass_factor: self.mass_factor.map(value),
            mass_ok: self.mass_ok,
            gram_factor: self.gram_factor.map(value),
            gram_ok: self.gram_ok,
            inverse_ready: self.inverse_ready,
            weight: self.weight.map(value),
            gravity_torque: self.gravity_torque.map(value),
        }
    }
}

impl<T: Real> FingerTerms<T> {
    /// [`FingerTerms::configure_state`] and the factor of the weighted Gram matrix behind G^+;
    /// `contact_frame` is the contact frame in the world (it sets which world directions are
    /// active).
    pub fn configure(
        &mut self,
        finger: &Finger,
        (q, angles): (&[T], &mut FingerAngles),
        gravity: &Vector3<f64>,
        contact_frame: &Matrix3<T>,
    ) {
        self.configure_state(finger, (q, angles), gravity);
        self.factor_inverse(finger, contact_frame);
    }

    /// The factor of the weighted Gram matrix behind G^+ at the configured joint positions,
    /// for terms configured without it.
    pub fn factor_inverse(&mut self, finger: &Finger, contact_frame: &Matrix3<T>) {
        // One copy per joint count, so that the products are n columns wide, not four.
        match self.joint_count {
            1 => self.factor_inverse_joints::<1>(finger, contact_frame),
            2 => self.factor_inverse_joints::<2>(finger, contact_frame),
            3 => self.factor_inverse_joints::<3>(finger, contact_frame),
            _ => self.factor_inverse_joints::<MAX_FINGER_JOINTS>(finger, contact_frame),
        }
    }

    /// [`FingerTerms::factor_inverse`] for a finger of `N` joints.
    fn factor_inverse_joints<const N: usize>(
        &mut self,
        finger: &Finger,
        contact_frame: &Matrix3<T>,
    ) {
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
        weight[(3, 3)] = if finger.active[3] {
            T::one()
        } else {
            T::zero()
        };
        self.weight = weight;
        self.inverse_ready = true;
        let jacobian = self.jacobian.fixed_columns::<N>(0);
        let scale = jacobian.amax().max(T::from(1e-300));
        let mut gram = self.gram_factor.fixed_view_mut::<N, N>(0, 0);
        // G^T (W G).
        gram.copy_from(&(jacobian.transpose() * (weight * jacobian)));
        let largest = (0..N)
            .map(|k| gram[(k, k)])
            .fold(T::zero(), |a, b| a.max(b));
        let floor = T::from(1e-12) * largest.max(scale * scale * T::from(1e-30));
        self.gram_ok = cholesky_in_place(&mut gram) && (0..N).all(|k| gram[(k, k)].powi(2) > floor);
    }

    /// out = G^+ x, the generalised inverse weighted by the active contact directions
    /// ((G^T W G)^-1 G^T W x): exact, G^+ G = I, for a full-rank weighted G.
    pub fn pseudo_inverse(&self, x: &Vector4<T>, out: &mut [T]) {
        debug_assert!(
            self.inverse_ready,
            "configured without the generalised inverse"
        );
        self.jacobian_transpose_times(&(self.weight * x), out);
        cholesky_solve_small(&self.gram_factor, &mut out[..self.joint_count]);
    }

    /// out = I* v.
    pub fn mass_times(&self, v: &[T], out: &mut [T]) {
        for k in 0..self.joint_count {
            out[k] = (0..self.joint_count).fold(T::zero(), |sum, l| sum + self.mass[(k, l)] * v[l]);
        }
    }
}

/// A (4 x 6) of finger i: the fingertip-space velocity of the object's material point at the
/// fingertip centre, [I, -[r]x; 0, n^T] with the arm r = p_tip - p_o and n the contact normal
/// (world), eqs. (4)-(6) as W R.
#[inline]
pub(crate) fn contact_map<T: Arithmetic>(
    arm: &Vector3<T>,
    normal: &Vector3<T>,
) -> SMatrix<T, 4, 6> {
    let mut map = SMatrix::<T, 4, 6>::zeros();
    map.fixed_view_mut::<3, 3>(0, 0).fill_with_identity();
    map.fixed_view_mut::<3, 3>(0, 3).copy_from(&(-skew(arm)));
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

impl HandModel {
    /// The terms of finger `finger` (0-based) configured at its joint positions, with the
    /// active directions of the contact frame at `object_pose` (allocates).
    fn configured_finger(
        &self,
        finger: usize,
        joint_positions: &[f64],
        object_pose: &ObjectPose,
    ) -> FingerTerms {
        let model = &self.fingers[finger];
        let mut terms = FingerTerms::new(model);
        let frame = self.contact_frame(finger, object_pose);
        terms.configure(
            model,
            (joint_positions, &mut UNSET_ANGLES.clone()),
            &self.gravity,
            &frame,
        );
        terms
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
        let terms = self.configured_finger(finger, joint_positions, object_pose);
        let n = model.joint_count();
        let mut coriolis = vec![0.0; n];
        let velocity = terms.velocity_pass(model, joint_velocities, &mut coriolis);
        FingerKinematics {
            tip_position: terms.tip_position,
            tip_rotation: terms.tip_rotation,
            tip_axis: terms.tip_axis,
            jacobian: DMatrix::from_fn(4, n, |r, c| terms.jacobian[(r, c)]),
            mass_matrix: DMatrix::from_fn(n, n, |r, c| terms.mass[(r, c)]),
            coriolis: DVector::from_vec(coriolis),
            gravity_torque: DVector::from_fn(n, |r, _| terms.gravity_torque[r]),
            tip_bias_acceleration: velocity.tip_bias,
            tip_velocity: velocity.tip_velocity,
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
        let terms = self.configured_finger(finger, joint_positions, object_pose);
        let mut out = vec![0.0; self.fingers[finger].joint_count()];
        terms.pseudo_inverse(x, &mut out);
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
            &(tip_position - Vector3::from(object_pose.position)),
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
