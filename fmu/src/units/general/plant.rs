//! `<Hand>Hand`: the general plant of a hand file (serial-chain fingers with motors, 4-DOF soft
//! contacts, the rigid object). The joint torques are inputs held over each step.

use serde::{Deserialize, Serialize};
use softfinger::general::{GeneralPlant, Hand};

use crate::declaration::{Boolean, Builder, Declaration, Real, Values};
use crate::unit::{BuildError, Environment, StepLimits, StepOutcome, Unit};

use super::variables::{
    coordinate_outputs, integrating_step_limits, torque_signals, Direction, HandConfiguration,
    HandParameters, JointSignals, ObjectSignals,
};

/// The plant's variables.
#[derive(Debug)]
pub struct PlantVariables {
    configuration: &'static HandConfiguration,
    parameters: HandParameters,
    /// Generalised force per joint (N m or N).
    torque: Vec<Real>,
    joints: JointSignals,
    object: ObjectSignals,
    /// Active object coordinates (m or rad).
    coordinates: Vec<Real>,
    /// Contact force on the object per finger, contact frame [normal, t1, t2 (N), moment (N m)].
    contact_force: Vec<[Real; 4]>,
    /// Deformation per finger, contact frame (m, m, m, rad).
    deformation: Vec<[Real; 4]>,
    /// Whether each fingertip touches the object.
    contact: Vec<Boolean>,
}

/// The hand, and the plant at its initial state.
#[derive(Debug)]
pub struct PlantModel {
    hand: Hand,
    initial: GeneralPlant,
}

/// The plant and the torque buffer it is stepped with.
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct PlantData {
    plant: GeneralPlant,
    /// The inputs of the current step (N m or N), so that stepping allocates nothing.
    torques: Vec<f64>,
}

/// The plant unit of a hand file.
#[derive(Debug)]
pub struct GeneralHandUnit;

pub(super) const FORCE_UNITS: [&str; 4] = ["N", "N", "N", "N.m"];
const DEFORMATION_UNITS: [&str; 4] = ["m", "m", "m", "rad"];
pub(super) const CONTACT_AXES: [&str; 4] = ["normal", "tangent 1", "tangent 2", "about the normal"];

impl Unit for GeneralHandUnit {
    type Configuration = &'static HandConfiguration;
    type Variables = PlantVariables;
    type Model = PlantModel;
    type Data = PlantData;

    const COUNTERS: &'static [(&'static str, u64)] = &[("contact_events", u64::MAX)];

    fn declare(configuration: &&'static HandConfiguration) -> (Declaration, PlantVariables) {
        let configuration = *configuration;
        let hand = &configuration.hand;
        let mut builder = Builder::default();
        let parameters = HandParameters::declare(&mut builder, configuration, false);
        let torque = torque_signals(&mut builder, hand, Direction::Input, &[]);
        let joints = JointSignals::declare(&mut builder, hand, Direction::Output);
        let object = ObjectSignals::declare(&mut builder, hand, Direction::Output);
        let coordinates = coordinate_outputs(&mut builder, hand, "object", "Object coordinate");
        let per_contact =
            |builder: &mut Builder, name: &str, units: [&'static str; 4], text: &str| {
                (1..=hand.finger_count())
                    .map(|i| {
                        std::array::from_fn(|k| {
                            builder
                                .real(format!("finger[{i}].{name}[{}]", k + 1), units[k])
                                .describe(format!("{text} of fingertip {i}, {}", CONTACT_AXES[k]))
                                .output()
                        })
                    })
                    .collect::<Vec<[Real; 4]>>()
            };
        let contact_force = per_contact(
            &mut builder,
            "contact_force",
            FORCE_UNITS,
            "Contact force on the object (contact frame, eq. 2; 0 when open)",
        );
        let deformation = per_contact(
            &mut builder,
            "deformation",
            DEFORMATION_UNITS,
            "Deformation d_f (contact frame, eq. 3)",
        );
        let contact = (1..=hand.finger_count())
            .map(|i| {
                builder
                    .boolean(format!("finger[{i}].contact"))
                    .describe(format!(
                        "Whether fingertip {i} touches the object (unilateral contact)"
                    ))
                    .output()
            })
            .collect();
        let variables = PlantVariables {
            configuration,
            parameters,
            torque,
            joints,
            object,
            coordinates,
            contact_force,
            deformation,
            contact,
        };
        let declaration = configuration.finish(
            builder,
            "Hand",
            format!(
                "Plant of hand {}: {} fingers with motors, 4-DOF soft fingertips (unilateral \
                 spring-damper contact) and a rigid object",
                hand.name(),
                hand.finger_count()
            ),
        );
        (declaration, variables)
    }

    fn build(
        variables: &PlantVariables,
        values: &Values,
        _environment: &Environment,
    ) -> Result<PlantModel, BuildError> {
        let hand = variables
            .parameters
            .build(variables.configuration, values)?;
        let initial = GeneralPlant::new(&hand);
        Ok(PlantModel { hand, initial })
    }

    fn initial_data(model: &PlantModel) -> PlantData {
        PlantData {
            plant: model.initial.clone(),
            torques: vec![0.0; model.hand.joint_count()],
        }
    }

    fn step_limits(model: &PlantModel) -> Option<StepLimits> {
        Some(integrating_step_limits(&model.hand))
    }

    fn evaluate(
        variables: &PlantVariables,
        model: &PlantModel,
        data: &mut PlantData,
        values: &mut Values,
        _time: f64,
    ) {
        let (hand, plant) = (&model.hand, &data.plant);
        for (j, (&position, &velocity)) in plant
            .joint_positions()
            .iter()
            .zip(plant.joint_velocities())
            .enumerate()
        {
            values.set_real(variables.joints.position[j], position);
            values.set_real(variables.joints.velocity[j], velocity);
        }
        variables
            .object
            .write(values, &plant.object_pose(), &plant.object_twist());
        for (handle, coordinate) in variables
            .coordinates
            .iter()
            .zip(plant.object_coordinates(hand))
        {
            values.set_real(*handle, coordinate);
        }
        for i in 0..hand.finger_count() {
            let (force, deformation) = (plant.contact_forces(i + 1), plant.deformation(i + 1));
            for k in 0..4 {
                values.set_real(variables.contact_force[i][k], force[k]);
                values.set_real(variables.deformation[i][k], deformation[k]);
            }
            values.set_boolean(variables.contact[i], plant.in_contact(i + 1));
        }
    }

    fn step(
        variables: &PlantVariables,
        model: &PlantModel,
        data: &mut PlantData,
        values: &Values,
        _time: f64,
        step: f64,
    ) -> Result<StepOutcome, String> {
        for (torque, handle) in data.torques.iter_mut().zip(&variables.torque) {
            *torque = values.real(*handle);
        }
        data.plant
            .advance(&model.hand, &data.torques, step)
            .map(|()| StepOutcome::Completed)
            .map_err(|error| error.to_string())
    }
}
