//! `<Hand>Hand`: the general plant of a hand file (serial-chain fingers with motors, 4-DOF soft
//! contacts, the rigid object). The joint torques are inputs held over each step.
//! Co-Simulation and Model Exchange: the continuous states are the plant's state vector
//! [phi, phi_dot, p_o, q_o, v_o, omega_o, psi], their derivatives the plant's own rate with the
//! contact set frozen, and two indicators per fingertip locate its contact changes. Exact
//! directional derivatives of every Real output with respect to the states and torques, in
//! both interfaces, by dual numbers through the plant's equations
//! (`HandData::output_derivatives`).

use serde::{Deserialize, Serialize};
use softfinger::general::{HandData, HandModel, PlantOutputs};

use crate::declaration::{Builder, Capabilities, Declaration, Values};
use crate::unit::{
    BuildError, DataContext, Environment, ModelContext, ModelExchange, Seed, StepLimits,
    StepOutcome, Unit,
};

use super::plant_variables::PlantVariables;
use super::variables::{integrating_step_limits, HandConfiguration};

/// The hand, and the plant at its initial state.
#[derive(Debug)]
pub struct HandPlantModel {
    hand: HandModel,
    initial: HandData,
    /// Index of the orientation quaternion's first component among the continuous states.
    orientation_state: usize,
}

/// The plant and the buffers it is stepped and evaluated with.
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct HandPlantData {
    plant: HandData,
    /// The inputs of the current step (N m or N), so that stepping allocates nothing.
    torques: Vec<f64>,
    /// The continuous outputs (sized for the hand), written to the variables by
    /// `PlantVariables::write_outputs`.
    outputs: PlantOutputs,
}

impl HandPlantData {
    /// Takes the torque inputs from `values`.
    fn hold_torques(&mut self, variables: &PlantVariables, values: &Values) {
        for (torque, handle) in self.torques.iter_mut().zip(&variables.torque) {
            *torque = values.real(*handle);
        }
    }
}

/// The plant unit of a hand file.
#[derive(Debug)]
pub struct GeneralHandUnit;

impl Unit for GeneralHandUnit {
    type Configuration = &'static HandConfiguration;
    type Variables = PlantVariables;
    type Model = HandPlantModel;
    type Data = HandPlantData;

    const COUNTERS: &'static [(&'static str, u64)] = &[("contact_events", u64::MAX)];

    fn declare(configuration: &&'static HandConfiguration) -> (Declaration, PlantVariables) {
        let configuration = *configuration;
        let hand = &configuration.hand;
        let mut builder = Builder::default();
        let variables = PlantVariables::declare(&mut builder, configuration);
        let declaration = configuration
            .finish(
                builder,
                "Hand",
                format!(
                    "Plant of hand {}: {} fingers with motors, 4-DOF soft fingertips \
                     (unilateral spring-damper contact) and a rigid object",
                    hand.name(),
                    hand.finger_count()
                ),
            )
            .with_capabilities(Capabilities {
                directional_derivatives: true,
                ..Capabilities::SIMULATION
            });
        (declaration, variables)
    }

    fn build(
        variables: &PlantVariables,
        values: &Values,
        _environment: &Environment,
    ) -> Result<HandPlantModel, BuildError> {
        let hand = variables
            .parameters
            .build(variables.configuration, values)?;
        let initial = HandData::new(&hand);
        let orientation = variables.object.orientation[0];
        let orientation_state = variables
            .states
            .iter()
            .position(|&(state, _)| state == orientation)
            .expect("the orientation is a continuous state");
        Ok(HandPlantModel {
            hand,
            initial,
            orientation_state,
        })
    }

    fn initial_data(model: &HandPlantModel) -> HandPlantData {
        HandPlantData {
            plant: model.initial.clone(),
            torques: vec![0.0; model.hand.joint_count()],
            outputs: PlantOutputs::new(&model.hand),
        }
    }

    fn step_limits(model: &HandPlantModel) -> Option<StepLimits> {
        Some(integrating_step_limits(&model.hand))
    }

    fn evaluate(model: &ModelContext<Self>, data: &mut DataContext<Self>) {
        let ModelContext { variables, model } = *model;
        let DataContext { data, values, .. } = data;
        data.hold_torques(variables, values);
        if data
            .plant
            .outputs(&model.hand, &data.torques, &mut data.outputs)
            .is_err()
        {
            // The buffers are the hand's sizes: unreachable, but never a stale value.
            data.outputs.rate.fill(f64::NAN);
        }
        variables.write_outputs(&data.outputs, values);
        variables.write_contacts(values, |i| data.plant.in_contact(i));
    }

    /// J `seed` in one evaluation of the plant's equations in dual numbers seeded along the
    /// knowns (continuous states and torque inputs). A torque reaches only its own finger's
    /// accelerations, so the pairs the ModelStructure omits are exactly zero.
    fn directional_derivative(
        model: &ModelContext<Self>,
        data: &DataContext<Self>,
        seed: Seed,
        sensitivity: &mut [f64],
    ) -> Option<()> {
        let ModelContext { variables, model } = *model;
        let (hand, plant) = (&model.hand, &data.data.plant);
        let mut state_direction = vec![0.0; plant.continuous_state_count()];
        let mut torque_direction = vec![0.0; hand.joint_count()];
        for (&known, &direction) in seed.knowns.iter().zip(seed.direction) {
            variables.seed(
                known,
                direction,
                (&mut state_direction, &mut torque_direction),
            )?;
        }
        let torques: Vec<f64> = variables
            .torque
            .iter()
            .map(|&handle| data.values.real(handle))
            .collect();
        let mut derivatives = PlantOutputs::new(hand);
        plant
            .output_derivatives(
                hand,
                &torques,
                &state_direction,
                &torque_direction,
                &mut derivatives,
            )
            .ok()?;
        for (slot, &unknown) in sensitivity.iter_mut().zip(seed.unknowns) {
            *slot = variables.output(unknown, &derivatives)?;
        }
        Some(())
    }

    fn step(
        model: &ModelContext<Self>,
        data: &mut DataContext<Self>,
        step: f64,
    ) -> Result<StepOutcome, String> {
        let ModelContext { variables, model } = *model;
        let DataContext { data, values, .. } = data;
        data.hold_torques(variables, values);
        data.plant
            .advance(&model.hand, &data.torques, step)
            .map(|()| StepOutcome::Completed)
            .map_err(|error| error.to_string())
    }

    /// The plant's state vector in its own order, each value with its derivative variable, and
    /// two contact indicators per fingertip, and directional derivatives.
    fn model_exchange(variables: &PlantVariables) -> Option<ModelExchange> {
        Some(ModelExchange {
            states: variables
                .states
                .iter()
                .map(|(state, derivative)| (state.0, derivative.0))
                .collect(),
            event_indicators: variables
                .contact_indicators
                .iter()
                .flatten()
                .map(|handle| handle.0)
                .collect(),
            directional_derivatives: true,
        })
    }

    fn continuous_states(
        _model: &ModelContext<Self>,
        data: &DataContext<Self>,
        states: &mut [f64],
    ) {
        states.copy_from_slice(data.data.plant.state_values());
    }

    fn set_continuous_states(
        model: &ModelContext<Self>,
        data: &mut DataContext<Self>,
        states: &[f64],
    ) -> Result<(), String> {
        let model = model.model;
        let quaternion = &states[model.orientation_state..model.orientation_state + 4];
        if quaternion.iter().all(|&component| component == 0.0) {
            return Err(
                "the orientation quaternion object.orientation[1..4] is zero: it must be a \
                 rotation (any non-zero length; it is normalised)"
                    .into(),
            );
        }
        data.data
            .plant
            .set_continuous_state(&model.hand, states)
            .map_err(|error| error.to_string())
    }

    fn derivatives(
        model: &ModelContext<Self>,
        data: &mut DataContext<Self>,
        derivatives: &mut [f64],
    ) {
        let ModelContext { variables, model } = *model;
        let DataContext { data, values, .. } = data;
        data.hold_torques(variables, values);
        if data
            .plant
            .continuous_rate(&model.hand, &data.torques, derivatives)
            .is_err()
        {
            // The instance checked the length: unreachable, and then refused as not finite.
            derivatives.fill(f64::NAN);
        }
    }

    fn event_indicators(
        model: &ModelContext<Self>,
        data: &mut DataContext<Self>,
        indicators: &mut [f64],
    ) {
        if data
            .data
            .plant
            .contact_indicators(&model.model.hand, indicators)
            .is_err()
        {
            indicators.fill(f64::NAN);
        }
    }

    fn nominals(model: &ModelContext<Self>, nominals: &mut [f64]) {
        let model = model.model;
        if model
            .initial
            .continuous_nominals(&model.hand, nominals)
            .is_err()
        {
            nominals.fill(1.0);
        }
    }

    fn update_discrete_states(model: &ModelContext<Self>, data: &mut DataContext<Self>) {
        data.data.plant.update_contact_set(&model.model.hand);
    }
}
