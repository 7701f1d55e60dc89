//! The controller of eq. (33) for any hand, sampled: tau = alpha (u_o_ddot^d + K_v e_dot +
//! K_p e) + beta + tau_phic, plus the gamma compensation of the chosen mode (as in the planar core,
//! generalised to the active object DOFs), the optional regulation of the internal grasp
//! forces of the generalised eq. (34), and the friction margin of every soft-finger contact.

use nalgebra::{Vector3, Vector4};

use super::error::{ensure_length, GeneralError};
use super::hand::HandModel;
use super::kinematics::{FingerAngles, UNSET_ANGLES};
use super::object::ObjectPose;
use super::terms::{Configuration, HandTerms, Twist};

mod law;
mod measurement;

use law::Law;
pub use measurement::{GeneralMeasurement, GeneralReference};

/// The general controller's data: its own terms, for a sample of a measured state, and the
/// law's memory. Its model is the [`HandModel`].
#[derive(Clone, Debug, serde::Serialize, serde::Deserialize)]
pub struct HandControllerData {
    /// The terms at a measured state ([`HandControllerData::compute`]; a closed loop's sample
    /// reads the plant's instead).
    terms: HandTerms,
    /// Where the measured joint angles' sines come from (see `scalar::AngleBase`).
    angles: Vec<FingerAngles>,
    law: Law,
}

impl HandControllerData {
    /// A fresh controller for a hand.
    pub fn new(hand: &HandModel) -> HandControllerData {
        HandControllerData {
            terms: HandTerms::new(hand),
            angles: vec![UNSET_ANGLES; hand.finger_count()],
            law: Law::new(hand),
        }
    }

    /// Forgets the memory (the next sample starts afresh).
    pub fn reset(&mut self, hand: &HandModel) {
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

    /// Eq. (33) at one sample of a measured state; the torques are then
    /// [`HandControllerData::torques`].
    pub fn compute(
        &mut self,
        hand: &HandModel,
        measurement: &GeneralMeasurement,
        reference: &GeneralReference,
    ) -> Result<(), GeneralError> {
        check_measurement(hand, measurement)?;
        check_reference(hand, reference)?;
        let pose = &measurement.object_pose;
        let rotation = pose.rotation();
        let twist = Twist::from_column_slice(&measurement.object_twist);
        self.configure(
            hand,
            measurement,
            &rotation.to_rotation_matrix().into_inner(),
            &twist,
        );
        self.law
            .sample(hand, &self.terms, (pose, &rotation), &twist, reference)
    }

    /// Eq. (33) at a sample of a plant's own state, from the terms its forward pass computed
    /// there (`terms`, with the generalised inverses) and its pose and twist: the closed
    /// loop's sample.
    pub(crate) fn compute_at(
        &mut self,
        hand: &HandModel,
        terms: &HandTerms,
        (pose, twist): (&ObjectPose, &[f64; 6]),
        reference: &GeneralReference,
    ) -> Result<(), GeneralError> {
        check_reference(hand, reference)?;
        let twist = Twist::from_column_slice(twist);
        self.law
            .sample(hand, terms, (pose, &pose.rotation()), &twist, reference)
    }

    /// The controller's own terms at the measured state: the kinematics with the generalised
    /// inverses, and the measured contact forces or, without them, the kinematic ones.
    fn configure(
        &mut self,
        hand: &HandModel,
        measurement: &GeneralMeasurement,
        rotation: &nalgebra::Matrix3<f64>,
        twist: &Twist,
    ) {
        let at = Configuration {
            joint_positions: measurement.joint_positions,
            joint_velocities: measurement.joint_velocities,
            object_position: &Vector3::from(measurement.object_pose.position),
            object_rotation: rotation,
            twist,
            torsion: &self.law.torsion,
        };
        self.terms.configure(hand, &at, &mut self.angles);
        match measurement.contact_forces {
            Some(forces) => {
                for (i, force) in forces.chunks_exact(4).enumerate() {
                    let force = Vector4::from_column_slice(force);
                    self.terms.contacts[i].force = force;
                    self.terms.contacts[i].closed = force != Vector4::zeros();
                    self.terms.update_world_force(i);
                }
            }
            None => self.terms.set_forces(hand, None),
        }
    }
}

/// Every measured value has the hand's count and is finite.
fn check_measurement(
    hand: &HandModel,
    measurement: &GeneralMeasurement,
) -> Result<(), GeneralError> {
    let n = hand.joint_count();
    ensure_length("joint positions", measurement.joint_positions, n)?;
    ensure_length("joint velocities", measurement.joint_velocities, n)?;
    let pose = &measurement.object_pose;
    ensure_length("object position", &pose.position, 3)?;
    ensure_length("object orientation", &pose.orientation, 4)?;
    ensure_length("object twist", &measurement.object_twist, 6)?;
    if let Some(forces) = measurement.contact_forces {
        ensure_length("contact forces", forces, 4 * hand.finger_count())?;
    }
    Ok(())
}

/// The reference has one finite value per active object DOF.
fn check_reference(hand: &HandModel, reference: &GeneralReference) -> Result<(), GeneralError> {
    let m = hand.object_degrees_of_freedom().len();
    ensure_length("desired position", reference.position, m)?;
    ensure_length("desired velocity", reference.velocity, m)?;
    ensure_length("desired acceleration", reference.acceleration, m)?;
    Ok(())
}

#[cfg(test)]
mod tests;
