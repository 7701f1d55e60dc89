//! The general plant: joint-space dynamics of every finger with motors (eq. 15), the rigid
//! object's Newton-Euler equations in its active DOFs under the contact wrenches A^T T_fc and
//! gravity, and the 4-DOF unilateral soft contacts (eq. 2). Integrated with the torques held
//! (zero-order hold) by an explicit Runge-Kutta method: Dormand-Prince 5(4) with error control
//! by default, or classic RK4 in fixed substeps ([`Integrator`]); the quaternion is
//! renormalised after every stage. The contact set is frozen within a step; when the state at
//! the end of a step implies another set, the change is located by bisection of the step
//! length to 2^-20 of it and the rest of the period runs with the new set.

use nalgebra::{DVector, Matrix3, Quaternion, UnitQuaternion, Vector3, Vector4};

use super::hand::{Hand, Inverse};
use super::terms::{HandWork, Twist};
use super::{ensure_length, GeneralError, Integrator, ObjectPose};

/// Bisection steps that locate a contact change inside a step (2^-20 of it).
const BISECTIONS: usize = 20;
/// Contact changes located in one call of [`GeneralPlant::step`] before the rest runs with the
/// state's set (a chattering contact cannot stall the plant).
const MAX_EVENTS_PER_STEP: usize = 64;
/// The adaptive step never shrinks below this share of the control period, and a control
/// period takes at most this many steps: a solution that needs more is blowing up.
const SMALLEST_STEP: f64 = 1e-9;
const MAX_STEPS_PER_PERIOD: f64 = 4096.0;

/// An explicit Runge-Kutta method: stages k_0..k_{s-1} with k_0 = f(x), the new state
/// x + h sum b_r k_r, and for an embedded pair the error weights of k_0..k_{s-1} and of
/// f(new state) (first same as last).
struct Tableau {
    nodes: &'static [&'static [f64]],
    weights: &'static [f64],
    error: Option<(&'static [f64], f64)>,
    order: f64,
}

/// Dormand and Prince (1980), RK5(4)7M.
const DORMAND_PRINCE: Tableau = Tableau {
    nodes: &[
        &[],
        &[1.0 / 5.0],
        &[3.0 / 40.0, 9.0 / 40.0],
        &[44.0 / 45.0, -56.0 / 15.0, 32.0 / 9.0],
        &[
            19372.0 / 6561.0,
            -25360.0 / 2187.0,
            64448.0 / 6561.0,
            -212.0 / 729.0,
        ],
        &[
            9017.0 / 3168.0,
            -355.0 / 33.0,
            46732.0 / 5247.0,
            49.0 / 176.0,
            -5103.0 / 18656.0,
        ],
    ],
    weights: &[
        35.0 / 384.0,
        0.0,
        500.0 / 1113.0,
        125.0 / 192.0,
        -2187.0 / 6784.0,
        11.0 / 84.0,
    ],
    error: Some((
        &[
            71.0 / 57600.0,
            0.0,
            -71.0 / 16695.0,
            71.0 / 1920.0,
            -17253.0 / 339200.0,
            22.0 / 525.0,
        ],
        -1.0 / 40.0,
    )),
    order: 5.0,
};

/// The classic fourth-order method.
const CLASSIC_RK4: Tableau = Tableau {
    nodes: &[&[], &[0.5], &[0.0, 0.5], &[0.0, 0.0, 1.0]],
    weights: &[1.0 / 6.0, 1.0 / 3.0, 1.0 / 3.0, 1.0 / 6.0],
    error: None,
    order: 4.0,
};

/// Which state vector the workspace was configured at.
#[derive(Clone, Copy)]
enum Source {
    State,
    Stage,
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
        configure(
            &mut self.work,
            hand,
            self.layout,
            &self.state,
            Inverse::NotNeeded,
        );
        self.work.set_forces(hand, None);
        for (i, contact) in self.work.contacts.iter().enumerate() {
            self.closed[i] = contact.closed;
            self.forces[i] = contact.force;
        }
        self.work_at_state = true;
    }

    /// Advances `duration` seconds (>= 0) with the joint torques held (N m for revolute, N for
    /// prismatic joints): adaptive steps under the hand's tolerance, or RK4 steps of at most
    /// T_c / substeps.
    pub fn step(
        &mut self,
        hand: &Hand,
        joint_torques: &[f64],
        duration: f64,
    ) -> Result<(), GeneralError> {
        if !(duration.is_finite() && duration >= 0.0) {
            return Err(GeneralError::InvalidDuration(duration));
        }
        ensure_length("joint torques", joint_torques, self.layout.joints)?;
        self.torques.copy_from_slice(joint_torques);
        match hand.integrator() {
            Integrator::Adaptive { tolerance } => {
                self.integrate_adaptive(hand, duration, tolerance)?
            }
            Integrator::FixedSteps { substeps } => {
                let largest = hand.control_period() / substeps as f64;
                // A duration within 1e-9 of a whole number of substeps is that number.
                let count = ((duration / largest) * (1.0 - 1e-9)).ceil().max(0.0) as usize;
                let mut events = 0;
                let mut remaining = duration;
                for index in 0..count {
                    let h = duration / count as f64;
                    let mut left = if index + 1 == count { remaining } else { h };
                    // A step cut short by a contact change continues in the new set.
                    while left > 0.0 {
                        let (_, advanced) =
                            self.advance(hand, left, &CLASSIC_RK4, None, &mut events);
                        left -= advanced;
                        remaining -= advanced;
                    }
                }
            }
        }
        self.time += duration;
        if !self.state.iter().all(|v| v.is_finite()) {
            return Err(GeneralError::Diverged { time: self.time });
        }
        if !self.work_at_state {
            self.refresh(hand);
        }
        for (i, contact) in self.work.contacts.iter().enumerate() {
            self.forces[i] = contact.force;
        }
        Ok(())
    }

    /// Dormand-Prince steps over `duration`, each step's error estimate within `tolerance`.
    fn integrate_adaptive(
        &mut self,
        hand: &Hand,
        duration: f64,
        tolerance: f64,
    ) -> Result<(), GeneralError> {
        let smallest = SMALLEST_STEP * hand.control_period();
        let exponent = -1.0 / DORMAND_PRINCE.order;
        let mut remaining = duration;
        let mut events = 0;
        let mut budget =
            (MAX_STEPS_PER_PERIOD * (duration / hand.control_period()).max(1.0)) as u64;
        while remaining > 0.0 {
            budget = budget.saturating_sub(1);
            if budget == 0 {
                return Err(GeneralError::Diverged {
                    time: self.time + duration - remaining,
                });
            }
            let clipped = self.step_size >= remaining;
            let h = if clipped { remaining } else { self.step_size };
            let (error, advanced) =
                self.advance(hand, h, &DORMAND_PRINCE, Some(tolerance), &mut events);
            let factor = if error.is_finite() {
                (0.9 * error.max(1e-12).powf(exponent)).clamp(0.2, 5.0)
            } else {
                0.2
            };
            if error <= 1.0 {
                remaining -= advanced;
                let proposal = (h * factor).min(hand.control_period());
                // The last sliver of a period does not shrink the step of the next.
                self.step_size = if clipped {
                    proposal.max(self.step_size.min(hand.control_period()))
                } else {
                    proposal
                };
            } else {
                // Rejected (or NaN): the state is unchanged; retry shorter.
                self.step_size = h * factor;
                if self.step_size < smallest {
                    return Err(GeneralError::Diverged {
                        time: self.time + duration - remaining,
                    });
                }
            }
        }
        Ok(())
    }
    /// One step of `tableau` over at most `h` from the state with the contact set frozen.
    /// Returns the error estimate in units of the tolerance (0 without one; above 1: rejected,
    /// the state unchanged) and how far the state advanced: `h`, or less when the step's end
    /// implies another contact set, then the set changes where the bisection located it.
    fn advance(
        &mut self,
        hand: &Hand,
        h: f64,
        tableau: &Tableau,
        tolerance: Option<f64>,
        events: &mut usize,
    ) -> (f64, f64) {
        // k_0 = f(state): the kinematics of the previous step's end, when they are at hand.
        let mut first = std::mem::replace(&mut self.k[0], DVector::zeros(0));
        if self.work_at_state {
            self.rate_from_work(hand, Source::State, &mut first);
        } else {
            self.stage.copy_from(&self.state);
            self.derivative(hand, &mut first);
            self.work_at_state = true;
        }
        self.k[0] = first;
        self.stages(hand, h, tableau);
        let error = match (tolerance, tableau.error) {
            (Some(tolerance), Some((weights, last))) => {
                let stages = tableau.weights.len();
                self.estimate.copy_from(&self.k[stages]);
                self.estimate.scale_mut(last);
                for (r, &weight) in weights.iter().enumerate() {
                    if weight != 0.0 {
                        self.estimate.axpy(weight, &self.k[r], 1.0);
                    }
                }
                let sum: f64 = self
                    .estimate
                    .iter()
                    .zip(self.state.iter().zip(self.stage.iter()))
                    .map(|(estimate, (old, new))| {
                        let scale = tolerance * (1.0 + old.abs().max(new.abs()));
                        (h * estimate / scale).powi(2)
                    })
                    .sum();
                (sum / self.layout.dimension() as f64).sqrt()
            }
            _ => 0.0,
        };
        self.work_at_state = false;
        let accepted = error <= 1.0;
        if !accepted {
            return (error, 0.0);
        }
        if self.implied_set_matches(hand) || *events >= MAX_EVENTS_PER_STEP {
            std::mem::swap(&mut self.state, &mut self.stage);
            if self.implied_set_matches(hand) {
                self.work_at_state = true;
            } else {
                self.refresh(hand);
            }
            return (error, h);
        }
        // Largest share of h over which the set is unchanged.
        let (mut low, mut high) = (0.0, h);
        for _ in 0..BISECTIONS {
            let middle = 0.5 * (low + high);
            self.stages(hand, middle, tableau);
            if self.implied_set_matches(hand) {
                low = middle;
            } else {
                high = middle;
            }
        }
        self.stages(hand, high, tableau);
        std::mem::swap(&mut self.state, &mut self.stage);
        self.refresh(hand);
        *events += 1;
        self.contact_events += 1;
        (error, high)
    }

    /// The stages of `tableau` over h from the state (k_0 set): the new state in `stage`, and
    /// f of it, with the frozen set, in k[stages] (its kinematics stay in `work`).
    fn stages(&mut self, hand: &Hand, h: f64, tableau: &Tableau) {
        let count = tableau.weights.len();
        for stage in 1..=count {
            let coefficients = if stage < count {
                tableau.nodes[stage]
            } else {
                tableau.weights
            };
            self.stage.copy_from(&self.state);
            for (r, &coefficient) in coefficients.iter().enumerate() {
                if coefficient != 0.0 {
                    self.stage.axpy(h * coefficient, &self.k[r], 1.0);
                }
            }
            normalise(&mut self.stage, self.layout);
            let mut derivative = std::mem::replace(&mut self.k[stage], DVector::zeros(0));
            self.derivative(hand, &mut derivative);
            self.k[stage] = derivative;
        }
    }

    /// Whether the state whose kinematics `work` holds implies the frozen contact set.
    fn implied_set_matches(&self, hand: &Hand) -> bool {
        (0..self.layout.fingers).all(|i| self.work.implied_closed(hand, i) == self.closed[i])
    }

    /// Time derivative at `self.stage` with the frozen contact set.
    fn derivative(&mut self, hand: &Hand, out: &mut DVector<f64>) {
        configure(
            &mut self.work,
            hand,
            self.layout,
            &self.stage,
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
        let n = layout.joints;
        for j in 0..n {
            out[j] = values[layout.velocity() + j];
            out[layout.velocity() + j] = self.accelerations[j];
        }
        let twist = self.work.twist;
        for a in 0..3 {
            out[layout.position() + a] = twist[a];
        }
        let o = layout.orientation();
        let q = Quaternion::new(values[o], values[o + 1], values[o + 2], values[o + 3]);
        let rate = Quaternion::new(0.0, twist[3], twist[4], twist[5]) * q * 0.5;
        out[o] = rate.w;
        out[o + 1] = rate.i;
        out[o + 2] = rate.j;
        out[o + 3] = rate.k;
        let acceleration = self.work.expand(&self.object_acceleration);
        for a in 0..6 {
            out[layout.twist() + a] = acceleration[a];
        }
        for (i, contact) in self.work.contacts.iter().enumerate() {
            out[layout.torsion() + i] = contact.rate_world[3];
        }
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
        Ok(())
    }

    /// The kinematics, dynamics and contact forces at the current state, when the last step
    /// left them at hand (after [`GeneralPlant::step`] it always does); without the
    /// generalised inverse.
    pub(crate) fn work_at_state(&self) -> Option<&HandWork> {
        self.work_at_state.then_some(&self.work)
    }

    /// Work, joint accelerations and active object accelerations at the current state with
    /// the held torques and the current contact set (allocates; for [`super::model_terms`]).
    pub(crate) fn evaluate(&self, hand: &Hand) -> (HandWork, Vec<f64>, Vec<f64>) {
        let mut work = HandWork::new(hand);
        configure(&mut work, hand, self.layout, &self.state, Inverse::Needed);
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
        let (position, rotation) = pose(&self.state, self.layout);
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
            let fw = &work.fingers[i];
            for k in 0..v.len() {
                for l in 0..v.len() {
                    energy += 0.5 * v[k] * fw.mass[(k, l)] * v[l];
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
            if finger.joint_count() == 1 && finger.joints[0].kind == super::JointKind::Prismatic {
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
        normalise(&mut self.state, self.layout);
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
                super::JointKind::Revolute => {
                    rotation *= nalgebra::Rotation3::from_axis_angle(
                        &nalgebra::Unit::new_unchecked(joint.axis),
                        q,
                    )
                    .matrix();
                    position = origin;
                }
                super::JointKind::Prismatic => position = origin + rotation * joint.axis * q,
            }
            potential += joint.mass
                * hand
                    .gravity
                    .dot(&(position + rotation * joint.center_of_mass));
        }
    }
    potential
}

fn pose(state: &DVector<f64>, layout: Layout) -> (Vector3<f64>, UnitQuaternion<f64>) {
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

fn normalise(state: &mut DVector<f64>, layout: Layout) {
    let o = layout.orientation();
    let norm = (0..4)
        .map(|k| state[o + k] * state[o + k])
        .sum::<f64>()
        .sqrt();
    if norm > 0.0 {
        for k in 0..4 {
            state[o + k] /= norm;
        }
    }
}

fn configure(
    work: &mut HandWork,
    hand: &Hand,
    layout: Layout,
    state: &DVector<f64>,
    inverse: Inverse,
) {
    let (position, rotation) = pose(state, layout);
    let rotation: Matrix3<f64> = rotation.to_rotation_matrix().into_inner();
    let twist = Twist::from_column_slice(&state.as_slice()[layout.twist()..layout.twist() + 6]);
    let s = state.as_slice();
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
fn dynamics(
    hand: &Hand,
    work: &HandWork,
    torques: &[f64],
    accelerations: &mut [f64],
    object: &mut [f64],
) {
    for (i, finger) in hand.fingers.iter().enumerate() {
        let n = finger.joint_count();
        let start = finger.first_joint;
        let fw = &work.fingers[i];
        let contact = &work.contacts[i];
        let out = &mut accelerations[start..start + n];
        fw.jacobian_transpose_times(&contact.force_world, out);
        for k in 0..n {
            out[k] = torques[start + k] + fw.gravity_torque[k] - work.coriolis[start + k] - out[k];
        }
        super::dense::cholesky_solve(&fw.mass_factor, out);
    }
    work.object_acceleration(object);
}

/// All six object coordinates: position (m) and the rotation vector of R R(0)^T (rad).
pub(crate) fn object_coordinates_full(hand: &Hand, pose: &ObjectPose) -> [f64; 6] {
    let relative = pose.rotation() * hand.initial.object_rotation.inverse();
    let rotation = relative.scaled_axis();
    [
        pose.position[0],
        pose.position[1],
        pose.position[2],
        rotation.x,
        rotation.y,
        rotation.z,
    ]
}
