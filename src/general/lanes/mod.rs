//! A lane scalar: `N` independent `f64` values (one per run of a sweep) that every arithmetic
//! operation treats element by element, so that one pass through the equations evaluates `N`
//! runs. Each lane's value is what the same operations in `f64` give, bit for bit: the
//! operations are the IEEE ones, lane by lane, in the same order. The loops over `[f64; N]`
//! are left to LLVM's vectoriser (4 x f64 per AVX2 instruction, 2 per SSE2 one); no crate is
//! needed for that, and the lane type stays a plain array that serde and tests can read.

use nalgebra::Matrix4;

use super::error::{ensure_count, GeneralError};
use super::hand::{Finger, HandModel};
use super::kinematics::{FingerAngles, FingerTerms, UNSET_ANGLES};
use super::scalar::Masked;

mod advance;
mod values;
pub use advance::{advance_in_lanes, lane_stage_counts, LaneRun};
pub use values::{LaneMask, Lanes};
#[cfg(test)]
mod tests;

/// One finger's configuration terms (frames, fingertip Jacobian G, joint-space inertia I*
/// with its Cholesky factor, gravity forces; eqs. 1, 13, 15) at `L` joint configurations at
/// once, one per lane: the first piece of the plant evaluated in lanes. Every lane's terms
/// equal the scalar plant's at that configuration bit for bit (the sines come from each
/// lane's own angle bases, the rest is the same arithmetic lane by lane).
#[derive(Clone, Debug)]
pub struct FingerLanes<const L: usize> {
    finger: usize,
    terms: FingerTerms<Lanes<L>>,
    angles: [FingerAngles; L],
}

impl<const L: usize> FingerLanes<L> {
    /// The terms of finger `finger` (0-based) of `hand`, not configured yet.
    pub fn new(hand: &HandModel, finger: usize) -> Result<FingerLanes<L>, GeneralError> {
        let count = hand.finger_count();
        let model = hand
            .fingers
            .get(finger)
            .ok_or(GeneralError::FingerIndex { finger, count })?;
        Ok(FingerLanes {
            finger,
            terms: FingerTerms::new(model),
            angles: [UNSET_ANGLES; L],
        })
    }

    /// Configures every lane at its joint positions (rad for revolute, m for prismatic
    /// joints): `joint_positions[j]` holds joint j's position in every lane.
    #[inline(always)]
    pub fn configure(
        &mut self,
        hand: &HandModel,
        joint_positions: &[Lanes<L>],
    ) -> Result<(), GeneralError> {
        let finger = self.finger_of(hand, "finger joint positions", joint_positions.len())?;
        let kinds = finger.joints.iter().map(|joint| joint.kind);
        let sines = Lanes::joint_sines(kinds, joint_positions, &mut self.angles);
        self.terms
            .configure_with_sines(finger, joint_positions, &sines, &hand.gravity);
        Ok(())
    }

    /// The finger in `hand`, once `what` has its `count` values, one per joint.
    #[inline(always)]
    fn finger_of<'a>(
        &self,
        hand: &'a HandModel,
        what: &'static str,
        count: usize,
    ) -> Result<&'a Finger, GeneralError> {
        let finger = &hand.fingers[self.finger];
        ensure_count(what, count, finger.joint_count())?;
        Ok(finger)
    }

    /// G (4 x n in the leading columns) of lane `lane`.
    pub fn jacobian(&self, lane: usize) -> Matrix4<f64> {
        self.terms.jacobian.map(|value| value.0[lane])
    }

    /// I* (n x n in the leading block) of lane `lane`.
    pub fn mass_matrix(&self, lane: usize) -> Matrix4<f64> {
        self.terms.mass.map(|value| value.0[lane])
    }

    /// Whether I* is positive definite in every lane (its factor exists).
    pub fn mass_factored(&self) -> bool {
        self.terms.mass_ok
    }

    /// The velocity pass at the configured positions and joint velocities
    /// `joint_velocities` (rad/s or m/s, one per joint, every lane's): the fingertip's G
    /// phi_dot, written into `tip_velocity`, and phi_dot^T P* phi_dot (N m or N) into
    /// `coriolis`, one entry per joint.
    #[inline(always)]
    pub fn velocity_pass(
        &self,
        hand: &HandModel,
        joint_velocities: &[Lanes<L>],
        (tip_velocity, coriolis): (&mut [Lanes<L>; 4], &mut [Lanes<L>]),
    ) -> Result<(), GeneralError> {
        let finger = self.finger_of(hand, "finger joint velocities", joint_velocities.len())?;
        ensure_count("Coriolis forces", coriolis.len(), finger.joint_count())?;
        let terms = self.terms.velocity_pass(finger, joint_velocities, coriolis);
        tip_velocity.copy_from_slice(terms.tip_velocity.as_slice());
        Ok(())
    }
}
