//! The plant's outputs at its state in one record, and their exact directional derivatives:
//! the same equations the plant steps, evaluated in dual numbers (forward-mode automatic
//! differentiation), so an FMU can answer its directional derivatives without finite
//! differences.

use nalgebra::Vector4;
use num_dual::Dual64;

use super::data::{HandData, Layout};
use super::equations::{configure, coordinates_at, dynamics, normalise, pose, write_rate};
use crate::general::error::{ensure_length, GeneralError};
use crate::general::hand::HandModel;
use crate::general::kinematics::UNSET_ANGLES;
use crate::general::terms::HandTerms;

/// The plant's continuous outputs at one state, or their directional derivatives.
#[derive(Clone, Debug, Default, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct PlantOutputs {
    /// The state vector [phi, phi_dot, p_o, q_o, nu, psi] (see
    /// [`HandData::state_values`]).
    pub state: Vec<f64>,
    /// Its time derivative with the held torques and the contact set frozen.
    pub rate: Vec<f64>,
    /// Per fingertip, the deformation in its contact frame (m, m, m, rad).
    pub deformation: Vec<[f64; 4]>,
    /// Per fingertip, the deformation rate in its contact frame (m/s, m/s, m/s, rad/s).
    pub deformation_rate: Vec<[f64; 4]>,
    /// Per fingertip, the contact force on the object in its contact frame (N, N, N, N m).
    pub contact_force: Vec<[f64; 4]>,
    /// Per fingertip, its two contact indicators: the normal compression (m) and the normal
    /// spring-damper force (N) (see [`HandData::contact_indicators`]).
    pub indicators: Vec<[f64; 2]>,
    /// The active object coordinates (m or rad, see [`HandData::object_coordinates`]).
    pub coordinates: Vec<f64>,
}

impl PlantOutputs {
    /// Zeros, sized for `hand`.
    pub fn new(hand: &HandModel) -> PlantOutputs {
        let layout = Layout::of(hand);
        let per_finger = vec![[0.0; 4]; layout.fingers];
        PlantOutputs {
            state: vec![0.0; layout.dimension()],
            rate: vec![0.0; layout.dimension()],
            deformation: per_finger.clone(),
            deformation_rate: per_finger.clone(),
            contact_force: per_finger,
            indicators: vec![[0.0; 2]; layout.fingers],
            coordinates: vec![0.0; hand.object_degrees_of_freedom().len()],
        }
    }
}

impl HandData {
    /// Writes the outputs at the current state with the joint forces `torques` (N m or N)
    /// held and the contact set frozen into `out` ([`PlantOutputs::new`] of the hand; nothing
    /// allocates).
    pub fn outputs(
        &mut self,
        hand: &HandModel,
        torques: &[f64],
        out: &mut PlantOutputs,
    ) -> Result<(), GeneralError> {
        ensure_length("output state", &out.state, self.layout.dimension())?;
        self.continuous_rate(hand, torques, &mut out.rate)?;
        self.contact_indicators(hand, out.indicators.as_flattened_mut())?;
        out.state.copy_from_slice(self.state.as_slice());
        for i in 0..self.layout.fingers {
            out.deformation[i] = self.deformation(i);
            out.deformation_rate[i] = self.deformation_rate(i);
            out.contact_force[i] = self.contact_forces(i);
        }
        for (slot, coordinate) in out
            .coordinates
            .iter_mut()
            .zip(self.object_coordinates(hand))
        {
            *slot = coordinate;
        }
        Ok(())
    }

    /// The derivatives of [`HandData::outputs`] at the current state along a change
    /// `state_direction` of the state vector and `torque_direction` of the torques (per unit
    /// of each): exact, by dual numbers through the plant's own equations, with the contact
    /// set frozen and the orientation quaternion normalised as a set state is. The torques
    /// `torques` are held. Allocates.
    pub fn output_derivatives(
        &self,
        hand: &HandModel,
        torques: &[f64],
        state_direction: &[f64],
        torque_direction: &[f64],
        out: &mut PlantOutputs,
    ) -> Result<(), GeneralError> {
        let layout = self.layout;
        ensure_length("state direction", state_direction, layout.dimension())?;
        ensure_length("joint torques", torques, layout.joints)?;
        ensure_length("torque direction", torque_direction, layout.joints)?;
        let dual = |values: &[f64], directions: &[f64]| -> Vec<Dual64> {
            values
                .iter()
                .zip(directions)
                .map(|(&value, &direction)| Dual64::new(value, direction))
                .collect()
        };
        let mut state = dual(self.state.as_slice(), state_direction);
        normalise(&mut state, layout);
        let torques = dual(torques, torque_direction);
        let mut terms = HandTerms::<Dual64>::new(hand);
        let mut angles = vec![UNSET_ANGLES; layout.fingers];
        configure((&mut terms, &mut angles), hand, layout, &state);
        terms.set_forces(hand, Some(&self.closed));
        let zero = Dual64::from(0.0);
        let mut accelerations = vec![zero; layout.joints];
        let mut object = vec![zero; hand.object_degrees_of_freedom().len()];
        dynamics(hand, &terms, &torques, &mut accelerations, &mut object);
        let mut rate = vec![zero; layout.dimension()];
        write_rate(layout, &terms, &state, &accelerations, &object, &mut rate);
        write_derivatives(out, hand, layout, (&terms, &state, &rate));
        Ok(())
    }
}

/// The directional derivatives (the dual parts) of the outputs at the dual `state`, its
/// `terms` (forces set) and its `rate` into `out`.
fn write_derivatives(
    out: &mut PlantOutputs,
    hand: &HandModel,
    layout: Layout,
    (terms, state, rate): (&HandTerms<Dual64>, &[Dual64], &[Dual64]),
) {
    let (position, rotation) = pose(state, layout);
    let coordinates = coordinates_at(hand, &position, &rotation);
    let derivative = |value: Dual64| value.eps;
    let derivatives = |values: &Vector4<Dual64>| values.map(derivative).into();
    out.state = state.iter().copied().map(derivative).collect();
    out.rate = rate.iter().copied().map(derivative).collect();
    out.deformation = terms
        .contacts
        .iter()
        .map(|c| derivatives(&c.deformation))
        .collect();
    out.deformation_rate = terms
        .contacts
        .iter()
        .map(|c| derivatives(&c.rate))
        .collect();
    out.contact_force = terms
        .contacts
        .iter()
        .map(|c| derivatives(&c.force))
        .collect();
    out.indicators = (0..layout.fingers)
        .map(|i| {
            [
                terms.contacts[i].deformation[0].eps,
                terms.normal_force(i).eps,
            ]
        })
        .collect();
    out.coordinates = hand
        .object_degrees_of_freedom()
        .iter()
        .map(|dof| coordinates[dof.twist_index()].eps)
        .collect();
}

#[cfg(test)]
mod tests {
    use super::PlantOutputs;
    use crate::general::hand::HandModel;
    use crate::general::plant::continuous::tests::{perturbed, shipped_plants};
    use crate::general::plant::HandData;

    /// Every output component, flattened in a fixed order.
    fn flat(outputs: &PlantOutputs) -> Vec<f64> {
        let mut values = outputs.state.clone();
        values.extend(&outputs.rate);
        for per_finger in [
            &outputs.deformation,
            &outputs.deformation_rate,
            &outputs.contact_force,
        ] {
            values.extend(per_finger.iter().flatten());
        }
        values.extend(outputs.indicators.iter().flatten());
        values.extend(&outputs.coordinates);
        values
    }

    /// The outputs at `state` (set as a continuous state) with `torques`.
    fn outputs_at(
        hand: &HandModel,
        plant: &mut HandData,
        state: &[f64],
        torques: &[f64],
    ) -> Vec<f64> {
        let mut outputs = PlantOutputs::new(hand);
        plant.set_continuous_state(hand, state).unwrap();
        plant.outputs(hand, torques, &mut outputs).unwrap();
        flat(&outputs)
    }

    /// A state at which some fingertip is open, its set taken: the second contact set.
    fn open_a_contact(hand: &HandModel, plant: &mut HandData) {
        for seed in 0.. {
            let values = perturbed(hand, plant, seed, 0.05 * (1 + seed % 8) as f64);
            plant.set_continuous_state(hand, &values).unwrap();
            plant.update_contact_set(hand);
            if (0..hand.finger_count()).any(|i| !plant.in_contact(i)) {
                return;
            }
        }
    }

    #[test]
    fn the_derivatives_are_the_central_differences_in_both_contact_sets() {
        for (hand, grasped) in shipped_plants() {
            let grasp = grasped.state_values().to_vec();
            let mut nominals = vec![0.0; grasp.len()];
            grasped.continuous_nominals(&hand, &mut nominals).unwrap();
            let joints = hand.joint_count();
            for set in 0..2 {
                let mut plant = grasped.clone();
                if set == 1 {
                    open_a_contact(&hand, &mut plant);
                }
                let closed: Vec<bool> = (0..hand.finger_count())
                    .map(|i| plant.in_contact(i))
                    .collect();
                assert_eq!(closed.iter().any(|c| !c), set == 1, "{}", hand.name());
                for seed in 0..10 {
                    plant.set_continuous_state(&hand, &grasp).unwrap();
                    let state = perturbed(&hand, &plant, seed, 0.1);
                    let torques: Vec<f64> = (0..joints)
                        .map(|j| 0.02 * (((seed + 3 * j) % 7) as f64 - 3.0))
                        .collect();
                    plant.set_continuous_state(&hand, &state).unwrap();
                    let state = plant.state_values().to_vec();
                    // Columns: every state, then every torque.
                    let mut columns = Vec::new();
                    let mut differences = Vec::new();
                    for column in 0..state.len() + joints {
                        let mut state_direction = vec![0.0; state.len()];
                        let mut torque_direction = vec![0.0; joints];
                        let step;
                        if column < state.len() {
                            state_direction[column] = 1.0;
                            step = 1e-6 * nominals[column];
                        } else {
                            torque_direction[column - state.len()] = 1.0;
                            step = 1e-6;
                        }
                        let mut derivatives = PlantOutputs::default();
                        plant.set_continuous_state(&hand, &state).unwrap();
                        plant
                            .output_derivatives(
                                &hand,
                                &torques,
                                &state_direction,
                                &torque_direction,
                                &mut derivatives,
                            )
                            .unwrap();
                        columns.push(flat(&derivatives));
                        let shifted = |sign: f64, plant: &mut HandData| {
                            let state: Vec<f64> = state
                                .iter()
                                .zip(&state_direction)
                                .map(|(x, d)| x + sign * step * d)
                                .collect();
                            let torques: Vec<f64> = torques
                                .iter()
                                .zip(&torque_direction)
                                .map(|(x, d)| x + sign * step * d)
                                .collect();
                            outputs_at(&hand, plant, &state, &torques)
                        };
                        let (up, down) = (shifted(1.0, &mut plant), shifted(-1.0, &mut plant));
                        differences.push(
                            up.iter()
                                .zip(&down)
                                .map(|(u, d)| (u - d) / (2.0 * step))
                                .collect::<Vec<f64>>(),
                        );
                    }
                    let outputs = columns[0].len();
                    for row in 0..outputs {
                        let largest = columns.iter().map(|c| c[row].abs()).fold(0.0, f64::max);
                        for (c, (exact, difference)) in columns.iter().zip(&differences).enumerate()
                        {
                            let error = (exact[row] - difference[row]).abs();
                            assert!(
                                error <= 1e-6 * largest + 1e-9,
                                "{} set {set} seed {seed}: output {row} column {c}: {} vs {} (largest {largest:e})",
                                hand.name(), exact[row], difference[row]
                            );
                        }
                    }
                }
            }
        }
    }
}
