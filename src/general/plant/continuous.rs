//! The general plant's continuous-time view, for Model Exchange: an outside integrator owns the
//! state vector between events and sets it; the plant evaluates its own right-hand side there
//! with the contact set frozen, and takes the set the state implies only when asked (at an
//! event). Rate, contact indicators and nominal magnitudes go into the caller's slices, and
//! nothing here allocates.

use super::data::{ContactSet, HandData};
use super::equations::normalise;
use crate::general::error::{ensure_count, ensure_length, GeneralError};
use crate::general::hand::HandModel;
use crate::general::joint::JointKind;

/// Contact indicators per fingertip: its normal compression (m) and its normal spring-damper
/// force (N), in this order.
const CONTACT_INDICATORS_PER_FINGER: usize = 2;

/// Nominal magnitudes of the state components (SI): lengths at the centimetre scale of the
/// hands' fingertip offsets and object motion, angles at a tenth of a radian, the orientation
/// quaternion's components at one.
const NOMINAL_LENGTH: f64 = 0.01;
const NOMINAL_ANGLE: f64 = 0.1;
const NOMINAL_QUATERNION: f64 = 1.0;

impl HandData {
    /// Length of the state vector, the continuous states: [phi (n), phi_dot (n), p_o (3),
    /// q_o (4: w, x, y, z), nu = [v_o, omega_o] (6), psi (n_f)] (see
    /// [`HandData::state_values`]).
    pub fn continuous_state_count(&self) -> usize {
        self.layout.dimension()
    }

    /// Overwrites the state vector with `values` (every value finite; the quaternion is
    /// normalised, as the plant's integrator normalises every stage) and evaluates the
    /// kinematics and contact forces there with the contact set left as it is.
    pub fn set_continuous_state(
        &mut self,
        hand: &HandModel,
        values: &[f64],
    ) -> Result<(), GeneralError> {
        ensure_length("plant state", values, self.layout.dimension())?;
        self.state.copy_from_slice(values);
        normalise(self.state.as_mut_slice(), self.layout);
        self.forward(hand, ContactSet::Frozen);
        Ok(())
    }

    /// Writes to `rate` the time derivative of the state with the joint forces `torques`
    /// (N m or N) held from now on and the contact set frozen: the equations of motion the
    /// plant's own integrator steps.
    pub fn continuous_rate(
        &mut self,
        hand: &HandModel,
        torques: &[f64],
        rate: &mut [f64],
    ) -> Result<(), GeneralError> {
        ensure_length("joint torques", torques, self.layout.joints)?;
        ensure_count("state derivative", rate.len(), self.layout.dimension())?;
        self.torques.copy_from_slice(torques);
        // k_0 = f(state) with these torques: a step from here may start from it.
        let first_stage = self.stepper.rate_at_state(
            hand,
            (self.layout, self.state.as_slice()),
            &self.terms,
            &self.torques,
        );
        rate.copy_from_slice(first_stage);
        Ok(())
    }

    /// Writes the contact indicators at the state, `CONTACT_INDICATORS_PER_FINGER` per
    /// fingertip: the normal deformation d_n (m) and the normal spring-damper force
    /// K_n d + B_n d_dot (N, the first rows of the fingertip's K and B; also while open). The
    /// plant closes a contact exactly while d_n > 0 and that force >= 0 (no adhesion), so its
    /// contact set can change only where an indicator changes sign.
    pub fn contact_indicators(
        &self,
        _hand: &HandModel,
        indicators: &mut [f64],
    ) -> Result<(), GeneralError> {
        let expected = CONTACT_INDICATORS_PER_FINGER * self.layout.fingers;
        ensure_count("contact indicators", indicators.len(), expected)?;
        let pairs = indicators.chunks_exact_mut(CONTACT_INDICATORS_PER_FINGER);
        for (i, pair) in pairs.enumerate() {
            pair[0] = self.terms.contacts[i].deformation[0];
            pair[1] = self.terms.normal_force(i);
        }
        Ok(())
    }

    /// At an event: takes the contact set the state implies and its forces, as the plant's
    /// integrator does where it located a change. Returns whether the set changed (counted in
    /// [`HandData::contact_events`]).
    pub fn update_contact_set(&mut self, hand: &HandModel) -> bool {
        let changed =
            (0..self.layout.fingers).any(|i| self.terms.implied_closed(i) != self.closed[i]);
        self.forward(hand, ContactSet::Implied);
        if changed {
            self.contact_events += 1;
        }
        changed
    }

    /// Deformation rate of fingertip `finger` (0-based) in its contact frame (m/s, m/s, m/s,
    /// rad/s); its last component is the rate of the torsion state psi.
    pub fn deformation_rate(&self, finger: usize) -> [f64; 4] {
        let rate = self.terms.contacts[finger].rate;
        [rate[0], rate[1], rate[2], rate[3]]
    }

    /// Writes the nominal magnitude of each state component (its SI unit's scale, see
    /// `NOMINAL_LENGTH`): an integrator scales its absolute tolerances by them.
    pub fn continuous_nominals(
        &self,
        hand: &HandModel,
        nominals: &mut [f64],
    ) -> Result<(), GeneralError> {
        let layout = self.layout;
        ensure_count("nominals", nominals.len(), layout.dimension())?;
        for (j, info) in hand.joints().iter().enumerate() {
            let nominal = match info.kind {
                JointKind::Prismatic => NOMINAL_LENGTH,
                JointKind::Revolute => NOMINAL_ANGLE,
            };
            nominals[j] = nominal;
            nominals[layout.velocity() + j] = nominal;
        }
        nominals[layout.position()..layout.orientation()].fill(NOMINAL_LENGTH);
        nominals[layout.orientation()..layout.twist()].fill(NOMINAL_QUATERNION);
        nominals[layout.twist()..layout.twist() + 3].fill(NOMINAL_LENGTH);
        nominals[layout.twist() + 3..layout.torsion()].fill(NOMINAL_ANGLE);
        nominals[layout.torsion()..].fill(NOMINAL_ANGLE);
        Ok(())
    }
}

#[cfg(test)]
pub(super) mod tests {
    use crate::general::closed_loop::GeneralClosedLoop;
    use crate::general::description::HandDescription;
    use crate::general::hand::HandModel;
    use crate::general::plant::HandData;

    use super::CONTACT_INDICATORS_PER_FINGER;

    /// Every shipped hand with its plant after 20 periods of its closed loop (moving, grasped).
    pub(in crate::general::plant) fn shipped_plants() -> Vec<(HandModel, HandData)> {
        [
            "kim-two-finger.toml",
            "planar-three-finger.toml",
            "spatial-three-finger.toml",
        ]
        .into_iter()
        .map(|file| {
            let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
                .join("examples/hands")
                .join(file);
            let hand = HandModel::new(&HandDescription::load(&path).unwrap()).unwrap();
            let mut closed_loop = GeneralClosedLoop::new(&hand).unwrap();
            for _ in 0..20 {
                closed_loop.step().unwrap();
            }
            let plant = closed_loop.plant().clone();
            (hand, plant)
        })
        .collect()
    }

    /// A deterministic perturbation of every state component, `scale` times its nominal.
    pub(in crate::general::plant) fn perturbed(
        hand: &HandModel,
        plant: &HandData,
        seed: usize,
        scale: f64,
    ) -> Vec<f64> {
        let mut nominals = vec![0.0; plant.continuous_state_count()];
        plant.continuous_nominals(hand, &mut nominals).unwrap();
        plant
            .state_values()
            .iter()
            .zip(&nominals)
            .enumerate()
            .map(|(k, (value, nominal))| {
                let phase = ((seed * 31 + k * 17) % 23) as f64 / 11.0 - 1.0;
                value + scale * nominal * phase
            })
            .collect()
    }

    #[test]
    fn the_rate_is_the_equations_of_motion_with_the_set_frozen() {
        for (hand, mut plant) in shipped_plants() {
            let closed: Vec<bool> = (0..hand.finger_count())
                .map(|i| plant.in_contact(i))
                .collect();
            let torques: Vec<f64> = (0..hand.joint_count())
                .map(|j| 0.01 * (j as f64 + 1.0))
                .collect();
            for seed in 0..5 {
                let values = perturbed(&hand, &plant, seed, 0.1);
                plant.set_continuous_state(&hand, &values).unwrap();
                let normalised = plant.state_values().to_vec();
                let mut rate = vec![0.0; values.len()];
                plant.continuous_rate(&hand, &torques, &mut rate).unwrap();
                let mut expected = vec![0.0; values.len()];
                plant
                    .state_derivative(&hand, &normalised, &torques, &closed, &mut expected)
                    .unwrap();
                assert_eq!(rate, expected, "{}", hand.name());
                // The set stays frozen between events whatever the state implies.
                let frozen: Vec<bool> = (0..hand.finger_count())
                    .map(|i| plant.in_contact(i))
                    .collect();
                assert_eq!(frozen, closed, "{}", hand.name());
            }
        }
    }

    #[test]
    fn the_indicators_change_sign_exactly_where_the_contact_rule_switches() {
        let mut opened = 0;
        for (hand, mut plant) in shipped_plants() {
            let initial = plant.state_values().to_vec();
            for seed in 0..40 {
                // Up to a few millimetres off the grasp: some fingertips lift off.
                let scale = 0.05 * (seed % 8) as f64;
                let values = perturbed(&hand, &plant, seed, scale);
                plant.set_continuous_state(&hand, &values).unwrap();
                let mut indicators = vec![0.0; CONTACT_INDICATORS_PER_FINGER * hand.finger_count()];
                plant.contact_indicators(&hand, &mut indicators).unwrap();
                plant.update_contact_set(&hand);
                for (i, pair) in indicators.chunks(2).enumerate() {
                    let implied = pair[0] > 0.0 && pair[1] >= 0.0;
                    assert_eq!(plant.in_contact(i), implied, "{} {seed}", hand.name());
                    opened += usize::from(!implied);
                }
                // The update leaves nothing more to do: the set now matches the state.
                assert!(!plant.update_contact_set(&hand), "{}", hand.name());
            }
            plant.set_continuous_state(&hand, &initial).unwrap();
            plant.update_contact_set(&hand);
        }
        assert!(opened > 0, "some perturbations open a contact");
    }

    #[test]
    fn wrong_lengths_are_refused_naming_the_slice() {
        let (hand, mut plant) = shipped_plants().remove(0);
        let error = plant.set_continuous_state(&hand, &[0.0; 3]).unwrap_err();
        assert!(error.to_string().contains("plant state"), "{error}");
        let mut rate = vec![0.0; 2];
        let torques = vec![0.0; hand.joint_count()];
        let error = plant
            .continuous_rate(&hand, &torques, &mut rate)
            .unwrap_err();
        assert!(error.to_string().contains("state derivative"), "{error}");
        let mut indicators = vec![0.0; 1];
        let error = plant
            .contact_indicators(&hand, &mut indicators)
            .unwrap_err();
        assert!(error.to_string().contains("contact indicators"), "{error}");
        let error = plant
            .set_continuous_state(&hand, &vec![f64::NAN; plant.continuous_state_count()])
            .unwrap_err();
        assert!(error.to_string().contains("not finite"), "{error}");
    }
}
