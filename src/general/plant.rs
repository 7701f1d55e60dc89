//! The general plant's data: joint-space dynamics of every finger with motors (eq. 15), the
//! rigid object's Newton-Euler equations in its active DOFs under the contact wrenches A^T T_fc
//! and gravity, and the 4-DOF unilateral soft contacts (eq. 2). This file holds the data, its
//! forward pass and its accessors; `plant/equations.rs` the equations of motion,
//! `plant/stepping.rs` their integration, `plant/energy.rs` the conserved quantities.

use nalgebra::DVector;

use super::error::{ensure_length, GeneralError};
use super::hand::HandModel;
use super::kinematics::UNSET_ANGLES;
use super::object::ObjectPose;
use super::terms::HandTerms;

mod continuous;
mod data;
mod energy;
mod equations;
pub(super) mod outputs;
mod stages;
mod stepping;

pub use data::HandData;
pub(crate) use data::Layout;
pub(crate) use data::Stages;
use data::{ContactSet, Stepper};
pub(crate) use stages::error_norm;
pub(crate) use stepping::Progress;

pub(crate) use equations::configure;
pub(crate) use equations::object_coordinates_full;
use equations::{normalise, pose};

impl HandData {
    /// The plant at the description's initial state: fingers placed at the initial
    /// deformations, everything at rest, zero torque.
    pub fn new(hand: &HandModel) -> HandData {
        let layout = Layout::of(hand);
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
        let mut plant = HandData {
            layout,
            stepper: Stepper::new(hand),
            state,
            torques: vec![0.0; layout.joints],
            closed: vec![false; layout.fingers],
            time: 0.0,
            contact_events: 0,
            terms: HandTerms::new(hand),
            angles: vec![UNSET_ANGLES; layout.fingers],
        };
        plant.forward(hand, ContactSet::Implied);
        plant
    }

    /// The terms at the state, the contact forces with the set `set` (taken as the plant's):
    /// after every change of the state or the set from outside the integrator.
    fn forward(&mut self, hand: &HandModel, set: ContactSet) {
        configure(
            (&mut self.terms, &mut self.angles),
            hand,
            self.layout,
            self.state.as_slice(),
        );
        match set {
            ContactSet::Implied => self.terms.set_forces(hand, None),
            ContactSet::Frozen => self.terms.set_forces(hand, Some(&self.closed)),
        }
        for (closed, contact) in self.closed.iter_mut().zip(&self.terms.contacts) {
            *closed = contact.closed;
        }
        self.stepper.forget_first_stage();
    }

    /// The terms at the state completed for a controller sampling it: every finger's
    /// generalised inverse factored in. The closed loop's one forward pass per sample.
    pub(crate) fn forward_control(&mut self, hand: &HandModel) -> &HandTerms {
        self.terms.factor_inverses(hand);
        &self.terms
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

    /// The held joint torques (N m or N).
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

    /// Active object coordinates, in the order of [`HandModel::object_degrees_of_freedom`]:
    /// positions of the centre of mass (m) and, for rotations, the components of the rotation
    /// vector of R_o R_o(0)^T (world frame, rad; exact angles for rotations about one axis).
    pub fn object_coordinates<'a>(&self, hand: &'a HandModel) -> impl Iterator<Item = f64> + 'a {
        let full = object_coordinates_full(hand, &self.object_pose());
        hand.object_degrees_of_freedom()
            .iter()
            .map(move |dof| full[dof.twist_index()])
    }

    /// Contact force of fingertip `finger` (0-based) ON the object in its contact frame
    /// [normal, tangent 1, tangent 2 (N), moment about the normal (N m)]; zero when open.
    pub fn contact_forces(&self, finger: usize) -> [f64; 4] {
        self.terms.contacts[finger].force.into()
    }

    /// Whether fingertip `finger` (0-based) touches the object.
    pub fn in_contact(&self, finger: usize) -> bool {
        self.closed[finger]
    }

    /// Deformation of fingertip `finger` (0-based) in its contact frame (m, m, m, rad), eq. (3).
    pub fn deformation(&self, finger: usize) -> [f64; 4] {
        self.terms.contacts[finger].deformation.into()
    }

    /// All contact forces, 4 per finger, contact frame (N, N, N, N m; for a controller).
    pub fn contact_force_vector(&self, out: &mut [f64]) {
        for (slot, contact) in out.chunks_exact_mut(4).zip(&self.terms.contacts) {
            slot.copy_from_slice(contact.force.as_slice());
        }
    }

    /// Where each part of [`HandData::state_values`] starts.
    pub(crate) fn layout(&self) -> Layout {
        self.layout
    }

    /// The raw state vector (for tests and snapshots): [phi, phi_dot, p_o, q_o, nu, psi].
    pub fn state_values(&self) -> &[f64] {
        self.state.as_slice()
    }

    /// Restores a state written by [`HandData::state_values`], with the contact set it
    /// implies.
    pub fn set_state_values(
        &mut self,
        hand: &HandModel,
        values: &[f64],
    ) -> Result<(), GeneralError> {
        ensure_length("plant state", values, self.layout.dimension())?;
        self.state.copy_from_slice(values);
        normalise(self.state.as_mut_slice(), self.layout);
        self.forward(hand, ContactSet::Implied);
        Ok(())
    }
}
