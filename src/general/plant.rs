//! The general plant: joint-space dynamics of every finger with motors (eq. 15), the rigid
//! object's Newton-Euler equations in its active DOFs under the contact wrenches A^T T_fc and
//! gravity, and the 4-DOF unilateral soft contacts (eq. 2): the plant's state, its equations
//! of motion and its accessors. `plant/stepping.rs` integrates them.

use nalgebra::{DVector, Matrix3, Quaternion, UnitQuaternion, Vector3, Vector4};

use super::error::{ensure_length, GeneralError};
use super::hand::Hand;
use super::joint::JointKind;
use super::kinematics::Inverse;
use super::object::ObjectPose;
use super::scalar::Real;
use super::work::{HandWork, Twist};

mod continuous;
pub(super) mod outputs;
mod stepping;

/// Which state vector the workspace was configured at.
#[derive(Clone, Copy)]
enum Source {
    State,
    Stage,
}

/// Which contact set the forces at a state take.
#[derive(Clone, Copy)]
enum ContactSet {
    /// The set the state implies (the contact rule).
    Implied,
    /// The plant's current set, frozen.
    Frozen,
}

/// State layout: [phi (n), phi_dot (n), p_o (3), q_o (4: w, x, y, z), nu (6), psi (n_f)].
#[derive(Clone, Copy, Debug, serde::Serialize, serde::Deserialize)]
pub(crate) struct Layout {
    joints: usize,
    fingers: usize,
}

impl Layout {
    /// Start of phi_dot.
    pub(crate) fn velocity(self) -> usize {
        self.joints
    }
    /// Start of p_o.
    pub(crate) fn position(self) -> usize {
        2 * self.joints
    }
    fn orientation(self) -> usize {
        2 * self.joints + 3
    }
    /// Start of nu = [v_o, omega_o].
    pub(crate) fn twist(self) -> usize {
        2 * self.joints + 7
    }
    fn torsion(self) -> usize {
        2 * self.joints + 13
    }
    fn dimension(self) -> usize {
        2 * self.joints + 13 + self.fingers
    }
}

/// The mutable plant: state, held torques, contact set and workspace.
#[derive(Clone, Debug, serde::Serialize, serde::Deserialize)]
pub struct GeneralPlant {
    layout: Layout,
    state: DVector<f64>,
    torques: Vec<f64>,
    closed: Vec<bool>,
    time: f64,
    contact_events: u64,
    /// The adaptive integrator's next step length (s).
    step_size: f64,
    // Workspace.
    /// Whether `work` holds the kinematics at `state` (kinematics do not depend on the torques,
    /// so a period starts from the previous period's last evaluation).
    work_at_state: bool,
    /// Whether k[0] holds f(state) with the contact set and with `rate_torques` held: the
    /// last stage of an accepted step (first same as last), so the next step starts without
    /// evaluating the dynamics again.
    rate_at_state: bool,
    /// The joint torques k[0] was evaluated with (N m or N).
    rate_torques: Vec<f64>,
    work: HandWork,
    stage: DVector<f64>,
    /// The embedded pair's error estimate, sum e_r k_r (state units per second).
    estimate: DVector<f64>,
    k: [DVector<f64>; 7],
    accelerations: Vec<f64>,
    object_acceleration: Vec<f64>,
    forces: Vec<Vector4<f64>>,
}

impl GeneralPlant {
    /// The plant at the description's initial state: fingers placed at the initial
    /// deformations, everything at rest, zero torque.
    pub fn new(hand: &Hand) -> GeneralPlant {
        let layout = Layout {
            joints: hand.joint_count(),
            fingers: hand.finger_count(),
        };
        let mut state = DVector::zeros(layout.dimension());
        state
            .rows_mut(0, layout.joints)
            .copy_from_slice(&hand.initial.joint_positions);
        state
            .fixed_rows_mut::<3>(layout.position())
            .copy_from(&hand.initial.object_position);
        let q = hand.initial.object_rotation.quaternion();
        state
            .fixed_rows_mut::<4>(layout.orientation())
            .copy_from_slice(&[q.w, q.i, q.j, q.k]);
        state
            .rows_mut(layout.torsion(), layout.fingers)
            .copy_from_slice(&hand.initial.torsion);
        let n_o = hand.object_degrees_of_freedom().len();
        let dimension = layout.dimension();
        let mut plant = GeneralPlant {
            layout,
            stage: state.clone(),
            estimate: DVector::zeros(dimension),
            state,
            torques: vec![0.0; layout.joints],
            closed: vec![false; layout.fingers],
            time: 0.0,
            contact_events: 0,
            step_size: hand.control_period(),
            work_at_state: false,
            rate_at_state: false,
            rate_torques: vec![0.0; layout.joints],
            work: HandWork::new(hand),
            k: std::array::from_fn(|_| DVector::zeros(dimension)),
            accelerations: vec![0.0; layout.joints],
            object_acceleration: vec![0.0; n_o],
            forces: vec![Vector4::zeros(); layout.fingers],
        };
        plant.refresh(hand);
        plant
    }

    /// Re-evaluates the contact set and forces at the current state.
    fn refresh(&mut self, hand: &Hand) {
        self.evaluate_at_state(hand, ContactSet::Implied);
    }

    /// The kinematics at the state, and the contact forces of the contact set `set`.
    fn evaluate_at_state(&mut self, hand: &Hand, set: ContactSet) {
        configure(
            &mut self.work,
            hand,
            self.layout,
            self.state.as_slice(),
            Inverse::NotNeeded,
        );
        match set {
            ContactSet::Implied => self.work.set_forces(hand, None),
            ContactSet::Frozen => self.work.set_forces(hand, Some(&self.closed)),
        }
        for (i, contact) in self.work.contacts.iter().enumerate() {
            self.closed[i] = contact.closed;
            self.forces[i] = contact.force;
        }
        self.work_at_state = true;
        self.rate_at_state = false;
    }

    /// Time derivative at `self.stage` with the frozen contact set.
    fn derivative(&mut self, hand: &Hand, out: &mut DVector<f64>) {
        configure(
            &mut self.work,
            hand,
            self.layout,
            self.stage.as_slice(),
            Inverse::NotNeeded,
        );
        self.rate_from_work(hand, Source::Stage, out);
    }

    /// Time derivative from the kinematics in `work`, configured at `source`.
    fn rate_from_work(&mut self, hand: &Hand, source: Source, out: &mut DVector<f64>) {
        let layout = self.layout;
        self.work.set_forces(hand, Some(&self.closed));
        dynamics(
            hand,
            &self.work,
            &self.torques,
            &mut self.accelerations,
            &mut self.object_acceleration,
        );
        let values = match source {
            Source::State => &self.state,
            Source::Stage => &self.stage,
        };
        write_rate(
            layout,
            &self.work,
            values.as_slice(),
            &self.accelerations,
            &self.object_acceleration,
            out.as_mut_slice(),
        );
    }

    /// The equations of motion: writes to `rate` the time derivative of the state `values`
    /// (the layout of [`GeneralPlant::state_values`]) with the joint forces `torques` (N m or N)
    /// held and the contact set `closed` imposed. The plant's own state, torques and contact
    /// set are left as they were (allocates; for linearising the plant).
    pub fn state_derivative(
        &mut self,
        hand: &Hand,
        values: &[f64],
        torques: &[f64],
        closed: &[bool],
        rate: &mut [f64],
    ) -> Result<(), GeneralError> {
        let dimension = self.layout.dimension();
        ensure_length("plant state", values, dimension)?;
        ensure_length("joint torques", torques, self.layout.joints)?;
        for (what, expected, got) in [
            ("contact set", self.layout.fingers, closed.len()),
            ("state derivative", dimension, rate.len()),
        ] {
            if got != expected {
                return Err(GeneralError::WrongLength {
                    what,
                    expected,
                    got,
                });
            }
        }
        let held_torques = std::mem::replace(&mut self.torques, torques.to_vec());
        let held_set = std::mem::replace(&mut self.closed, closed.to_vec());
        self.stage.copy_from_slice(values);
        let mut derivative = std::mem::replace(&mut self.k[0], DVector::zeros(0));
        self.derivative(hand, &mut derivative);
        rate.copy_from_slice(derivative.as_slice());
        self.k[0] = derivative;
        self.torques = held_torques;
        self.closed = held_set;
        self.stage.copy_from(&self.state);
        self.work_at_state = false;
        self.rate_at_state = false;
        Ok(())
    }

    /// Factors every finger's generalised inverse into the kinematics at the current state,
    /// when the last step left them at hand, for a controller sampling this state
    /// ([`GeneralPlant::work_at_state`]).
    pub(crate) fn factor_inverses_at_state(&mut self, hand: &Hand) {
        if !self.work_at_state {
            return;
        }
        for (finger, (work, contact)) in hand
            .fingers
            .iter()
            .zip(self.work.fingers.iter_mut().zip(&self.work.contacts))
        {
            work.factor_inverse(finger, &contact.frame);
        }
    }

    /// The kinematics, dynamics and contact forces at the current state, when the last step
    /// left them at hand (after [`GeneralPlant::advance`] it always does); with the
    /// generalised inverses after [`GeneralPlant::factor_inverses_at_state`].
    pub(crate) fn work_at_state(&self) -> Option<&HandWork> {
        self.work_at_state.then_some(&self.work)
    }

    /// Work, joint accelerations and active object accelerations at the current state with
    /// the held torques and the current contact set (allocates; for [`super::model_terms`]).
    pub(crate) fn evaluate(&self, hand: &Hand) -> (HandWork, Vec<f64>, Vec<f64>) {
        let mut work = HandWork::new(hand);
        configure(
            &mut work,
            hand,
            self.layout,
            self.state.as_slice(),
            Inverse::Needed,
        );
        work.set_forces(hand, Some(&self.closed));
        let mut accelerations = vec![0.0; self.layout.joints];
        let mut object = vec![0.0; hand.object_degrees_of_freedom().len()];
        dynamics(hand, &work, &self.torques, &mut accelerations, &mut object);
        (work, accelerations, object)
    }

    /// Simulated time (s).
    pub fn time(&self) -> f64 {
        self.time
    }

    /// Contact changes located since the start.
    pub fn contact_events(&self) -> u64 {
        self.contact_events
    }

    /// Joint positions phi (rad or m).
    pub fn joint_positions(&self) -> &[f64] {
        &self.state.as_slice()[..self.layout.joints]
    }

    /// Joint velocities (rad/s or m/s).
    pub fn joint_velocities(&self) -> &[f64] {
        &self.state.as_slice()[self.layout.joints..2 * self.layout.joints]
    }

    /// The held joint torques.
    pub fn joint_torques(&self) -> &[f64] {
        &self.torques
    }

    /// Object pose.
    pub fn object_pose(&self) -> ObjectPose {
        let (position, rotation) = pose(self.state.as_slice(), self.layout);
        ObjectPose::new(position, rotation)
    }

    /// Object twist [v_o (m/s), omega_o (rad/s)], world frame, v_o of the centre of mass.
    pub fn object_twist(&self) -> [f64; 6] {
        let mut twist = [0.0; 6];
        twist.copy_from_slice(&self.state.as_slice()[self.layout.twist()..self.layout.twist() + 6]);
        twist
    }

    /// Active object coordinates, in the order of [`Hand::object_degrees_of_freedom`]:
    /// positions of the centre of mass (m) and, for rotations, the components of the rotation
    /// vector of R_o R_o(0)^T (world frame, rad; exact angles for rotations about one axis).
    pub fn object_coordinates<'a>(&self, hand: &'a Hand) -> impl Iterator<Item = f64> + 'a {
        let full = object_coordinates_full(hand, &self.object_pose());
        hand.object_degrees_of_freedom()
            .iter()
            .map(move |dof| full[dof.twist_index()])
    }

    /// Contact force of fingertip `finger` (1-based) ON the object in its contact frame
    /// [normal, tangent 1, tangent 2 (N), moment about the normal (N m)]; zero when open.
    pub fn contact_forces(&self, finger: usize) -> [f64; 4] {
        let f = self.forces[finger - 1];
        [f[0], f[1], f[2], f[3]]
    }

    /// Whether fingertip `finger` (1-based) touches the object.
    pub fn in_contact(&self, finger: usize) -> bool {
        self.closed[finger - 1]
    }

    /// Deformation of fingertip `finger` (1-based) in its contact frame (m, m, m, rad), eq. (3).
    pub fn deformation(&self, finger: usize) -> [f64; 4] {
        let d = self.work.contacts[finger - 1].deformation;
        [d[0], d[1], d[2], d[3]]
    }

    /// All measured contact forces, 4 per finger, contact frame (for the controller).
    pub fn contact_force_vector(&self, out: &mut [f64]) {
        for (i, f) in self.forces.iter().enumerate() {
            out[4 * i..4 * i + 4].copy_from_slice(f.as_slice());
        }
    }

    /// Kinetic energy of fingers (with motors) and object plus the elastic energy of the
    /// closed contacts and the gravitational potential (J).
    pub fn energy(&self, hand: &Hand) -> f64 {
        let work = &self.work;
        let qd = self.joint_velocities();
        let mut energy = 0.0;
        for (i, finger) in hand.fingers.iter().enumerate() {
            let range = finger.first_joint..finger.first_joint + finger.joint_count();
            let v = &qd[range.clone()];
            let finger_work = &work.fingers[i];
            for k in 0..v.len() {
                for l in 0..v.len() {
                    energy += 0.5 * v[k] * finger_work.mass[(k, l)] * v[l];
                }
            }
            let contact = &work.contacts[i];
            if contact.closed {
                energy += 0.5
                    * contact
                        .deformation
                        .dot(&(finger.stiffness * contact.deformation));
            }
        }
        let twist = Twist::from_column_slice(&self.object_twist());
        let linear = twist.fixed_rows::<3>(0);
        let omega = twist.fixed_rows::<3>(3);
        let rotation = work.object_rotation;
        energy += 0.5 * hand.object.mass * linear.norm_squared()
            + 0.5 * omega.dot(&(rotation * hand.object.inertia * rotation.transpose() * omega));
        energy -= hand.object.mass * hand.gravity.dot(&work.object_position);
        energy - finger_potential(hand, self)
    }

    /// Linear momentum of the object and the prismatic joints' moving masses along their
    /// axes is not conserved in general (the finger bases react); this is the object's
    /// linear momentum plus, for fingers that are a single prismatic joint, their momentum
    /// along that axis (kg m/s): conserved with tau = 0 for hands like the paper's.
    pub fn linear_momentum(&self, hand: &Hand) -> [f64; 3] {
        let twist = self.object_twist();
        let mut momentum = Vector3::new(twist[0], twist[1], twist[2]) * hand.object.mass;
        let qd = self.joint_velocities();
        for finger in &hand.fingers {
            if finger.joint_count() == 1 && finger.joints[0].kind == JointKind::Prismatic {
                let joint = &finger.joints[0];
                let axis = finger.base_rotation * joint.axis;
                let mass = joint.mass + joint.reflected_inertia;
                momentum += axis * mass * qd[finger.first_joint];
            }
        }
        [momentum.x, momentum.y, momentum.z]
    }

    /// Where each part of [`GeneralPlant::state_values`] starts.
    pub(crate) fn layout(&self) -> Layout {
        self.layout
    }

    /// The raw state vector (for tests and snapshots): [phi, phi_dot, p_o, q_o, nu, psi].
    pub fn state_values(&self) -> &[f64] {
        self.state.as_slice()
    }

    /// Restores a state written by [`GeneralPlant::state_values`].
    pub fn set_state_values(&mut self, hand: &Hand, values: &[f64]) -> Result<(), GeneralError> {
        ensure_length("plant state", values, self.layout.dimension())?;
        self.state.copy_from_slice(values);
        normalise(self.state.as_mut_slice(), self.layout);
        self.refresh(hand);
        for (i, contact) in self.work.contacts.iter().enumerate() {
            self.forces[i] = contact.force;
        }
        Ok(())
    }
}

fn finger_potential(hand: &Hand, plant: &GeneralPlant) -> f64 {
    if hand.gravity == Vector3::zeros() {
        return 0.0;
    }
    // sum m_j g . c_j, the links' centres of mass from the kinematics.
    let mut potential = 0.0;
    for finger in &hand.fingers {
        let range = finger.first_joint..finger.first_joint + finger.joint_count();
        let mut rotation = finger.base_rotation;
        let mut position = finger.base_position;
        for (j, joint) in finger.joints.iter().enumerate() {
            let q = plant.joint_positions()[range.start + j];
            let origin = position + rotation * joint.offset;
            match joint.kind {
                JointKind::Revolute => {
                    rotation *= nalgebra::Rotation3::from_axis_angle(
                        &nalgebra::Unit::new_unchecked(joint.axis),
                        q,
                    )
                    .matrix();
                    position = origin;
                }
                JointKind::Prismatic => position = origin + rotation * joint.axis * q,
            }
            potential += joint.mass
                * hand
                    .gravity
                    .dot(&(position + rotation * joint.center_of_mass));
        }
    }
    potential
}

fn pose<T: Real>(state: &[T], layout: Layout) -> (Vector3<T>, UnitQuaternion<T>) {
    let p = layout.position();
    let o = layout.orientation();
    (
        Vector3::new(state[p], state[p + 1], state[p + 2]),
        UnitQuaternion::new_unchecked(Quaternion::new(
            state[o],
            state[o + 1],
            state[o + 2],
            state[o + 3],
        )),
    )
}

#[inline]
fn normalise<T: Real>(state: &mut [T], layout: Layout) {
    let o = layout.orientation();
    let norm = (0..4)
        .fold(T::zero(), |sum, k| sum + state[o + k] * state[o + k])
        .sqrt();
    if norm > T::zero() {
        for k in 0..4 {
            state[o + k] /= norm;
        }
    }
}

fn configure<T: Real>(
    work: &mut HandWork<T>,
    hand: &Hand,
    layout: Layout,
    state: &[T],
    inverse: Inverse,
) {
    let (position, rotation) = pose(state, layout);
    let rotation: Matrix3<T> = rotation.to_rotation_matrix().into_inner();
    let twist = Twist::from_column_slice(&state[layout.twist()..layout.twist() + 6]);
    let s = state;
    work.configure(
        hand,
        &s[..layout.joints],
        &s[layout.velocity()..layout.velocity() + layout.joints],
        &position,
        &rotation,
        &twist,
        &s[layout.torsion()..layout.torsion() + layout.fingers],
        inverse,
    );
}

/// Joint accelerations I*^-1 (tau + tau_gravity - P* terms - G^T T_fc) per finger and the
/// active object accelerations.
fn dynamics<T: Real>(
    hand: &Hand,
    work: &HandWork<T>,
    torques: &[T],
    accelerations: &mut [T],
    object: &mut [T],
) {
    for (i, finger) in hand.fingers.iter().enumerate() {
        let n = finger.joint_count();
        let start = finger.first_joint;
        let finger_work = &work.fingers[i];
        let contact = &work.contacts[i];
        let out = &mut accelerations[start..start + n];
        finger_work.jacobian_transpose_times(&contact.force_world, out);
        for k in 0..n {
            out[k] = torques[start + k] + finger_work.gravity_torque[k]
                - work.coriolis[start + k]
                - out[k];
        }
        finger_work.mass_solve(out);
    }
    work.object_acceleration(object);
}

/// Writes to `out` the time derivative of the state `values` from the workspace configured
/// there, the joint accelerations and the active object accelerations.
fn write_rate<T: Real>(
    layout: Layout,
    work: &HandWork<T>,
    values: &[T],
    accelerations: &[T],
    object_acceleration: &[T],
    out: &mut [T],
) {
    let n = layout.joints;
    for j in 0..n {
        out[j] = values[layout.velocity() + j];
        out[layout.velocity() + j] = accelerations[j];
    }
    let twist = work.twist;
    for a in 0..3 {
        out[layout.position() + a] = twist[a];
    }
    let o = layout.orientation();
    let q = Quaternion::new(values[o], values[o + 1], values[o + 2], values[o + 3]);
    let rate = Quaternion::new(T::zero(), twist[3], twist[4], twist[5]) * q * T::from(0.5);
    out[o] = rate.w;
    out[o + 1] = rate.i;
    out[o + 2] = rate.j;
    out[o + 3] = rate.k;
    let acceleration = work.expand(object_acceleration);
    for a in 0..6 {
        out[layout.twist() + a] = acceleration[a];
    }
    for (i, contact) in work.contacts.iter().enumerate() {
        out[layout.torsion() + i] = contact.rate_world[3];
    }
}

/// All six object coordinates: position (m) and the rotation vector of R R(0)^T (rad).
pub(crate) fn object_coordinates_full(hand: &Hand, pose: &ObjectPose) -> [f64; 6] {
    coordinates_at(hand, &Vector3::from(pose.position), &pose.rotation())
}

/// [`object_coordinates_full`] of a pose in any scalar.
fn coordinates_at<T: Real>(
    hand: &Hand,
    position: &Vector3<T>,
    rotation: &UnitQuaternion<T>,
) -> [T; 6] {
    let relative = rotation * hand.initial.object_rotation.inverse().cast::<T>();
    let mut vector = relative.scaled_axis();
    if relative.imag() == Vector3::zeros() {
        // At no rotation the vector is zero, but not its derivative: 2 v / |w| to first order.
        let sign = if relative.w < T::zero() {
            -T::one()
        } else {
            T::one()
        };
        vector += relative.imag() * (T::from(2.0) * sign / relative.w.abs());
    }
    [
        position.x, position.y, position.z, vector.x, vector.y, vector.z,
    ]
}
