//! The controller of eq. (33) for any hand, sampled: tau = alpha (u_o_ddot^d + K_v e_dot +
//! K_p e) + beta + tau_phic, plus the gamma compensation of the chosen mode (as in the planar core,
//! generalised to the active object DOFs), the optional regulation of the internal grasp
//! forces of the generalised eq. (34), and the friction margin of every soft-finger contact.

use nalgebra::{DMatrix, DVector, Matrix3, Matrix4, UnitQuaternion, Vector3, Vector4};

use super::constraint::ConstraintWork;
use super::dense::lu_solve_in_place;
use super::error::{ensure_length, GeneralError};
use super::grasp::{friction_margin, GraspSolver};
use super::hand::Hand;
use super::kinematics::Inverse;
use super::object::ObjectPose;
use super::plant::{object_coordinates_full, GeneralPlant};
use super::work::{
    inertia_inverse, map_rate_parts, velocity_products, ContactMap, HandWork, Twist,
};
use crate::parameters::GammaMode;

/// What the controller measures at a sample.
#[derive(Clone, Copy, Debug)]
pub struct GeneralMeasurement<'a> {
    /// Joint positions (rad or m), in the order of [`Hand::joints`].
    pub joint_positions: &'a [f64],
    /// Joint velocities (rad/s or m/s).
    pub joint_velocities: &'a [f64],
    /// Object pose.
    pub object_pose: ObjectPose,
    /// Object twist [v (m/s), omega (rad/s)], world frame.
    pub object_twist: [f64; 6],
    /// Measured contact forces ON the object, 4 per finger in the contact frame (N, N, N,
    /// N m), as the planar controller uses the sampled force; None: computed from the
    /// kinematic deformation (with the controller's own estimate of the torsional
    /// deformation, integrated from the measured rates).
    pub contact_forces: Option<&'a [f64]>,
}

impl<'a> GeneralMeasurement<'a> {
    /// The measurement of a plant's current state with the contact forces `contact_forces` (4
    /// per finger, as [`GeneralPlant::contact_force_vector`] writes them).
    pub fn of_plant(plant: &'a GeneralPlant, contact_forces: &'a [f64]) -> GeneralMeasurement<'a> {
        GeneralMeasurement {
            joint_positions: plant.joint_positions(),
            joint_velocities: plant.joint_velocities(),
            object_pose: plant.object_pose(),
            object_twist: plant.object_twist(),
            contact_forces: Some(contact_forces),
        }
    }
}

/// The desired motion of the active object DOFs at a sample (coordinates as in
/// [`super::GeneralPlant::object_coordinates`]; rates are twist components).
#[derive(Clone, Copy, Debug)]
pub struct GeneralReference<'a> {
    /// Desired coordinates of the active DOFs (m or rad).
    pub position: &'a [f64],
    /// Desired rates (m/s or rad/s).
    pub velocity: &'a [f64],
    /// Desired accelerations (m/s^2 or rad/s^2).
    pub acceleration: &'a [f64],
}

fn to_world(frame: &Matrix3<f64>, local: &Vector4<f64>) -> Vector4<f64> {
    let linear = frame * local.fixed_rows::<3>(0);
    Vector4::new(linear.x, linear.y, linear.z, local[3])
}

/// The controller with its memory and workspace.
#[derive(Clone, Debug, serde::Serialize, serde::Deserialize)]
pub struct GeneralController {
    /// The kinematics at a measured state; a sample at a plant's own state reads the plant's.
    work: HandWork,
    law: Law,
}

/// Eq. (33)'s memory and workspace, apart from the kinematics it reads.
#[derive(Clone, Debug, serde::Serialize, serde::Deserialize)]
struct Law {
    mode: GammaMode,
    period: f64,
    grasp: GraspSolver,
    constraint: ConstraintWork,
    /// Planned mode: its own y-model with all contacts closed.
    planned_model: ConstraintWork,
    /// K^-1 on each contact's active directions (contact frame), for the grasp regulation.
    compliance: Vec<Option<Matrix4<f64>>>,
    torques: Vec<f64>,
    gamma_torques: Vec<f64>,
    margins: Vec<f64>,
    slip: Vec<bool>,
    commanded: Vec<f64>,
    errors: Vec<f64>,
    // Memory.
    started: bool,
    commanded_velocity: Vec<f64>,
    previous_rate: Vec<Vector4<f64>>,
    planned: DVector<f64>,
    torsion: Vec<f64>,
    // Scratch.
    scratch: Vec<f64>,
    velocity: Vec<f64>,
    coriolis: Vec<f64>,
    part: Vec<f64>,
    state: DVector<f64>,
    delta: Vec<f64>,
    offset: Vec<f64>,
    deviation: Vec<f64>,
    /// Each finger's contact map and frame, for the grasp solver.
    contacts: Vec<(ContactMap, Matrix3<f64>)>,
    force_error: Vec<Vector4<f64>>,
}

impl GeneralController {
    /// A fresh controller for a hand.
    pub fn new(hand: &Hand) -> GeneralController {
        let m = hand.object_degrees_of_freedom().len();
        let n = hand.joint_count();
        let f = hand.finger_count();
        let largest = hand
            .fingers
            .iter()
            .map(|f| f.joint_count())
            .max()
            .unwrap_or(1);
        let compliance = hand
            .fingers
            .iter()
            .map(|finger| {
                let active: Vec<usize> = (0..4).filter(|&d| finger.active[d]).collect();
                let k = active.len();
                let mut lhs =
                    DMatrix::from_fn(k, k, |r, c| finger.stiffness[(active[r], active[c])]);
                let mut rhs = DMatrix::identity(k, k);
                lu_solve_in_place(&mut lhs, &mut rhs).then(|| {
                    let mut inverse = Matrix4::zeros();
                    for (r, &a) in active.iter().enumerate() {
                        for (c, &b) in active.iter().enumerate() {
                            inverse[(a, b)] = rhs[(r, c)];
                        }
                    }
                    inverse
                })
            })
            .collect();
        let law = Law {
            mode: hand.settings.gamma_mode,
            period: hand.control_period(),
            grasp: GraspSolver::new(hand),
            constraint: ConstraintWork::new(m),
            planned_model: ConstraintWork::new(m),
            compliance,
            torques: vec![0.0; n],
            gamma_torques: vec![0.0; n],
            margins: vec![1.0; f],
            slip: vec![false; f],
            commanded: vec![0.0; m],
            errors: vec![0.0; m],
            started: false,
            commanded_velocity: vec![0.0; m],
            previous_rate: vec![Vector4::zeros(); f],
            planned: DVector::zeros(2 * m),
            torsion: hand.initial.torsion.clone(),
            scratch: vec![0.0; largest],
            velocity: vec![0.0; largest],
            coriolis: vec![0.0; largest],
            part: vec![0.0; largest],
            state: DVector::zeros(3 * m),
            delta: vec![0.0; m],
            offset: vec![0.0; 2 * m],
            deviation: vec![0.0; 2 * m],
            contacts: vec![(ContactMap::zeros(), Matrix3::identity()); f],
            force_error: vec![Vector4::zeros(); f],
        };
        GeneralController {
            work: HandWork::new(hand),
            law,
        }
    }

    /// Forgets the memory (the next sample starts afresh).
    pub fn reset(&mut self, hand: &Hand) {
        self.law.started = false;
        self.law.torsion.copy_from_slice(&hand.initial.torsion);
    }

    /// Joint torques of the latest sample (N m or N), to hold until the next.
    pub fn torques(&self) -> &[f64] {
        &self.law.torques
    }

    /// The gamma compensation they contain.
    pub fn gamma_torques(&self) -> &[f64] {
        &self.law.gamma_torques
    }

    /// Friction margin per fingertip: 1 - max(|f_t| / (mu f_n), |m_n| / (mu_t f_n)); 0 for an
    /// open contact (the grasp assumption is broken there too).
    pub fn friction_margins(&self) -> &[f64] {
        &self.law.margins
    }

    /// Margin below the hand's slip threshold.
    pub fn slip_risk(&self) -> &[bool] {
        &self.law.slip
    }

    /// The commanded object acceleration u_o_ddot^d + K_v e_dot + K_p e (active DOFs).
    pub fn commanded_acceleration(&self) -> &[f64] {
        &self.law.commanded
    }

    /// The tracking error e_o (active DOFs; rotations as rotation-vector components).
    pub fn tracking_error(&self) -> &[f64] {
        &self.law.errors
    }

    /// Eq. (33) at one sample; the torques are then [`GeneralController::torques`].
    pub fn compute(
        &mut self,
        hand: &Hand,
        measurement: &GeneralMeasurement,
        reference: &GeneralReference,
    ) -> Result<(), GeneralError> {
        self.compute_from(hand, measurement, reference, None)
    }

    /// Eq. (33) at a sample of a plant's own state, reading the kinematics, contact set and
    /// forces the plant computed at that state (`plant_work`, with the generalised inverse)
    /// instead of configuring its own: the closed loop's path. The measurement must be that
    /// state's.
    pub(crate) fn compute_at_plant_state(
        &mut self,
        hand: &Hand,
        measurement: &GeneralMeasurement,
        reference: &GeneralReference,
        plant_work: &HandWork,
    ) -> Result<(), GeneralError> {
        self.compute_from(hand, measurement, reference, Some(plant_work))
    }

    fn compute_from(
        &mut self,
        hand: &Hand,
        measurement: &GeneralMeasurement,
        reference: &GeneralReference,
        plant_work: Option<&HandWork>,
    ) -> Result<(), GeneralError> {
        let n = hand.joint_count();
        let m = hand.object_degrees_of_freedom().len();
        ensure_length("joint positions", measurement.joint_positions, n)?;
        ensure_length("joint velocities", measurement.joint_velocities, n)?;
        ensure_length("object position", &measurement.object_pose.position, 3)?;
        ensure_length(
            "object orientation",
            &measurement.object_pose.orientation,
            4,
        )?;
        ensure_length("object twist", &measurement.object_twist, 6)?;
        ensure_length("desired position", reference.position, m)?;
        ensure_length("desired velocity", reference.velocity, m)?;
        ensure_length("desired acceleration", reference.acceleration, m)?;
        if let Some(forces) = measurement.contact_forces {
            ensure_length("contact forces", forces, 4 * hand.finger_count())?;
        }
        let rotation = measurement.object_pose.rotation();
        let twist = Twist::from_column_slice(&measurement.object_twist);
        let work = match plant_work {
            Some(work) => {
                debug_assert!(
                    measurement.contact_forces.is_none_or(|forces| work
                        .contacts
                        .iter()
                        .enumerate()
                        .all(|(i, c)| c.force.as_slice() == &forces[4 * i..4 * i + 4])),
                    "the measured forces are the plant's at its state"
                );
                work
            }
            None => {
                let pose = &measurement.object_pose;
                self.work.configure(
                    hand,
                    measurement.joint_positions,
                    measurement.joint_velocities,
                    &Vector3::from(pose.position),
                    &rotation.to_rotation_matrix().into_inner(),
                    &twist,
                    &self.law.torsion,
                    Inverse::Needed,
                );
                match measurement.contact_forces {
                    Some(forces) => {
                        for i in 0..hand.finger_count() {
                            let force = Vector4::from_column_slice(&forces[4 * i..4 * i + 4]);
                            self.work.contacts[i].force = force;
                            self.work.contacts[i].closed = force != Vector4::zeros();
                            self.work.update_world_force(i);
                        }
                    }
                    None => self.work.set_forces(hand, None),
                }
                &self.work
            }
        };
        let pose = &measurement.object_pose;
        self.law
            .sample(hand, work, pose, &rotation, &twist, reference)
    }
}

impl Law {
    /// Eq. (33) from the kinematics and contact forces at the measured state (`work`) and the
    /// measured pose (`rotation` its normalised orientation).
    fn sample(
        &mut self,
        hand: &Hand,
        work: &HandWork,
        pose: &ObjectPose,
        rotation: &UnitQuaternion<f64>,
        twist: &Twist,
        reference: &GeneralReference,
    ) -> Result<(), GeneralError> {
        let m = hand.object_degrees_of_freedom().len();
        self.tracking(hand, pose, rotation, twist, reference);
        let wrench = work.contact_wrench() + work.bias_wrench;
        let any_closed = work.contacts.iter().any(|c| c.closed);
        if !self.started {
            for (r, &a) in work.active.iter().enumerate() {
                self.commanded_velocity[r] = twist[a];
                self.planned[r] = wrench[a];
            }
            // As the planar core: the measured S over the closed contacts.
            self.set_stiffness_rate(hand, work, true);
            self.planned
                .rows_mut(m, m)
                .copy_from(&self.state.rows(2 * m, m));
            for (i, contact) in work.contacts.iter().enumerate() {
                self.previous_rate[i] = contact.rate_world;
            }
            self.started = true;
        }
        self.delta.fill(0.0);
        match self.mode {
            GammaMode::Model => {
                self.set_stiffness_rate(hand, work, true);
                for (r, &a) in work.active.iter().enumerate() {
                    self.state[r] = twist[a] - self.commanded_velocity[r];
                    self.state[m + r] = wrench[a];
                }
                // P = M (nu - v_c), y = w + g - M a.
                let mass = &work.object_mass;
                for r in 0..m {
                    let (mut p, mut y) = (0.0, 0.0);
                    for c in 0..m {
                        p += mass[(r, c)] * (twist[work.active[c]] - self.commanded_velocity[c]);
                        y += mass[(r, c)] * self.commanded[c];
                    }
                    self.state[r] = p;
                    self.state[m + r] -= y;
                }
                for r in 0..m {
                    let base = if any_closed {
                        self.commanded_velocity[r]
                    } else {
                        twist[work.active[r]]
                    };
                    self.commanded_velocity[r] = base + self.commanded[r] * self.period;
                }
                self.constraint.set_contacts(hand, work, true);
                self.constraint.momentum_correction(
                    work,
                    self.period,
                    &self.state,
                    &mut self.delta,
                );
            }
            GammaMode::Planned => {
                self.planned_model.set_contacts(hand, work, false);
                self.planned_delta(work, reference);
            }
            GammaMode::None | GammaMode::Delayed => {}
        }
        self.assemble(hand, work, twist, &Vector3::from(pose.position));
        self.friction(hand, work);
        // The torsion estimate for force-free measurements.
        for (i, contact) in work.contacts.iter().enumerate() {
            self.torsion[i] += self.period * contact.rate_world[3];
        }
        if let Some((index, value)) = self
            .torques
            .iter()
            .enumerate()
            .find(|(_, t)| !t.is_finite())
        {
            return Err(GeneralError::NotFinite {
                what: format!("controller torque[{}]", index + 1),
                value: *value,
            });
        }
        Ok(())
    }

    /// state[2m..3m] <- S = S^T sum A^T K_w d_dot over the contacts (closed ones only, or all).
    fn set_stiffness_rate(&mut self, hand: &Hand, work: &HandWork, closed_only: bool) {
        let m = self.commanded.len();
        self.state.rows_mut(2 * m, m).fill(0.0);
        for (i, finger) in hand.fingers.iter().enumerate() {
            let contact = &work.contacts[i];
            if closed_only && !contact.closed {
                continue;
            }
            let world = to_world(&contact.frame, &(finger.stiffness * contact.rate));
            let wrench = contact.map_transpose_times(&world);
            for (r, &a) in work.active.iter().enumerate() {
                self.state[2 * m + r] += wrench[a];
            }
        }
    }

    /// Errors and the commanded acceleration.
    fn tracking(
        &mut self,
        hand: &Hand,
        pose: &ObjectPose,
        rotation: &UnitQuaternion<f64>,
        twist: &Twist,
        reference: &GeneralReference,
    ) {
        let actual = object_coordinates_full(hand, pose);
        let mut desired_rotation = Vector3::zeros();
        for (r, dof) in hand.object_degrees_of_freedom().iter().enumerate() {
            if dof.is_rotation() {
                desired_rotation[dof.twist_index() - 3] = reference.position[r];
            }
        }
        let desired =
            UnitQuaternion::from_scaled_axis(desired_rotation) * hand.initial.object_rotation;
        let rotation_error = (desired * rotation.inverse()).scaled_axis();
        for (r, dof) in hand.object_degrees_of_freedom().iter().enumerate() {
            let a = dof.twist_index();
            self.errors[r] = if dof.is_rotation() {
                rotation_error[a - 3]
            } else {
                reference.position[r] - actual[a]
            };
            self.commanded[r] = reference.acceleration[r]
                + hand.settings.velocity_gain[r] * (reference.velocity[r] - twist[a])
                + hand.settings.position_gain[r] * self.errors[r];
        }
    }

    /// Feed-forward along the plan: the y-model with all contacts closed run open loop towards
    /// M a_d (the planar `planned` mode): deviation = yhat - [M a_d, 0], delta = -L deviation,
    /// yhat <- Phi deviation + Gamma delta + [M a_d, 0].
    fn planned_delta(&mut self, work: &HandWork, reference: &GeneralReference) {
        let m = self.commanded.len();
        for r in 0..m {
            self.offset[r] = (0..m)
                .map(|c| work.object_mass[(r, c)] * reference.acceleration[c])
                .sum::<f64>();
        }
        for r in 0..2 * m {
            self.deviation[r] = self.planned[r] - self.offset[r];
        }
        let model = &mut self.planned_model;
        if model.undamped() {
            if model
                .modal
                .update(&work.object_mass_factor, &model.stiffness)
            {
                model.modal.planned_step(
                    self.period,
                    &self.deviation,
                    &self.offset,
                    &mut self.delta,
                    self.planned.as_mut_slice(),
                );
            }
            return;
        }
        model.discretise(work, self.period);
        if !model.planned_gain() {
            return;
        }
        for r in 0..m {
            self.delta[r] = -(0..2 * m)
                .map(|c| model.y_gain[(r, c)] * self.deviation[c])
                .sum::<f64>();
        }
        for r in 0..2 * m {
            self.planned[r] = (0..2 * m)
                .map(|c| model.y_transition[(r, c)] * self.deviation[c])
                .sum::<f64>()
                + (0..m)
                    .map(|c| model.y_input[(r, c)] * self.delta[c])
                    .sum::<f64>()
                + self.offset[r];
        }
    }

    /// tau = alpha (a + delta) + beta + tau_c + mode terms + grasp regulation.
    fn assemble(
        &mut self,
        hand: &Hand,
        work: &HandWork,
        twist: &Twist,
        object_position: &Vector3<f64>,
    ) {
        let m = self.commanded.len();
        let mut target = [0.0; 6];
        for r in 0..m {
            target[work.active[r]] = self.commanded[r] + self.delta[r];
        }
        let target = Twist::from_column_slice(&target);
        let mut delta_only = [0.0; 6];
        for r in 0..m {
            delta_only[work.active[r]] = self.delta[r];
        }
        let delta_only = Twist::from_column_slice(&delta_only);
        let regulate = hand.settings.grasp_bandwidth > 0.0;
        if regulate {
            self.regulate_grasp(hand, work);
        }
        for (i, finger) in hand.fingers.iter().enumerate() {
            let k = finger.joint_count();
            let start = finger.first_joint;
            let finger_work = &work.fingers[i];
            let contact = &work.contacts[i];
            let (scratch, velocity, rigid_coriolis, part) = (
                &mut self.scratch[..k],
                &mut self.velocity[..k],
                &mut self.coriolis[..k],
                &mut self.part[..k],
            );
            let torque = &mut self.torques[start..start + k];
            let gamma = &mut self.gamma_torques[start..start + k];
            let rigid_rate = contact.map_times(twist);
            let (rigid, deformation) = map_rate_parts(finger_work, contact, object_position, twist);
            // Every term of the form I* G^+ x is linear in x: the fingertip accelerations are
            // summed first, the torque's (alpha (a + delta), beta's rigid part, the mode's
            // part, the grasp regulation) and gamma's (delta, the mode's part).
            let mode_acceleration = match self.mode {
                // gamma3: I* G^+ [omega x d_dot; 0].
                GammaMode::Model => deformation,
                GammaMode::Delayed => {
                    let acceleration = (contact.rate_world - self.previous_rate[i]) / self.period;
                    self.previous_rate[i] = contact.rate_world;
                    acceleration
                }
                GammaMode::None | GammaMode::Planned => Vector4::zeros(),
            };
            let mut gamma_acceleration = contact.map_times(&delta_only) + mode_acceleration;
            let mut acceleration = contact.map_times(&target) + rigid + mode_acceleration;
            if regulate {
                acceleration += to_world(&contact.frame, &self.force_error[i]);
            }
            // The velocity products Q(x) = C(G^+ x) - I* G^+ G_dot(G^+ x) G^+ x (eq. 19) join
            // those sums through their bias accelerations. beta holds Q(A nu); the model mode
            // adds gamma2 = Q(A nu + d_dot) - Q(A nu), where A nu + d_dot = G phi_dot, whose
            // pass is the sampled state's own: the torque then holds Q(G phi_dot) alone.
            let rigid_bias =
                velocity_products(finger, finger_work, &rigid_rate, velocity, rigid_coriolis);
            let coriolis = if self.mode == GammaMode::Model {
                let state_bias = contact.velocity.tip_bias;
                acceleration -= state_bias;
                gamma_acceleration += rigid_bias - state_bias;
                &work.coriolis[start..start + k]
            } else {
                acceleration -= rigid_bias;
                &rigid_coriolis[..]
            };
            inertia_inverse(finger_work, &acceleration, scratch, torque);
            inertia_inverse(finger_work, &gamma_acceleration, scratch, gamma);
            // tau_phic: G^T f.
            finger_work.jacobian_transpose_times(&contact.force_world, part);
            for j in 0..k {
                torque[j] += coriolis[j] + part[j] - finger_work.gravity_torque[j];
            }
            if self.mode == GammaMode::Model {
                for j in 0..k {
                    gamma[j] += coriolis[j] - rigid_coriolis[j];
                }
            }
        }
    }

    /// The generalised eq. (34) with regulation: desired contact forces for the commanded
    /// object acceleration plus internal forces; the internal part of the force error and of
    /// the force rate drive a deformation acceleration K^-1 (w^2 e - 2 w f_dot) in the null
    /// space of the grasp map. Leaves the command (contact frame) in `force_error`.
    fn regulate_grasp(&mut self, hand: &Hand, work: &HandWork) {
        for (geometry, contact) in self.contacts.iter_mut().zip(&work.contacts) {
            *geometry = (contact.map, contact.frame);
        }
        self.grasp.set_geometry(hand, &self.contacts);
        let mut required = [0.0; 6];
        for (r, &a) in work.active.iter().enumerate() {
            required[a] = (0..self.commanded.len())
                .map(|c| work.object_mass[(r, c)] * self.commanded[c])
                .sum::<f64>()
                - work.bias_wrench[a];
        }
        let desired = self
            .grasp
            .desired_forces(hand, &Twist::from_column_slice(&required));
        // The projection is linear: one projection of w^2 e - 2 w f_dot.
        let w = hand.settings.grasp_bandwidth;
        for (i, finger) in hand.fingers.iter().enumerate() {
            let contact = &work.contacts[i];
            let force_rate = finger.stiffness * contact.rate;
            self.force_error[i] = (desired[i] - contact.force) * (w * w) - force_rate * (2.0 * w);
        }
        self.grasp.project_internal(&mut self.force_error);
        for (i, compliance) in self.compliance.iter().enumerate() {
            self.force_error[i] = match compliance {
                Some(c) => c * self.force_error[i],
                None => Vector4::zeros(),
            };
        }
    }

    /// Friction margins and slip flags from the contact forces.
    fn friction(&mut self, hand: &Hand, work: &HandWork) {
        for (i, finger) in hand.fingers.iter().enumerate() {
            let contact = &work.contacts[i];
            self.margins[i] = friction_margin(finger, &contact.force, contact.closed);
            self.slip[i] = self.margins[i] < hand.settings.slip_threshold;
        }
    }
}

#[cfg(test)]
mod tests;
