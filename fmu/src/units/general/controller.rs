//! `<Hand>Controller`: eq. (33) for a hand file, with its gamma mode, the generalised eq. (34)
//! grasp forces and the friction check. It samples its inputs at the start of every
//! communication step, which must be the control period, and holds the torques over it.

use serde::{Deserialize, Serialize};
use softfinger::general::{GeneralMeasurement, GeneralReference, HandControllerData, HandModel};

use crate::declaration::{Builder, Capabilities, Declaration, Real, Values};
use crate::unit::{
    BuildError, DataContext, Environment, ModelContext, StepLimits, StepOutcome, Unit,
};

use super::variables::{
    contact_vectors, joint_name, torque_signals, Direction, FrictionOutputs, HandConfiguration,
    HandParameters, JointSignals, ObjectSignals, ReferenceSignals, FORCE_UNITS,
};

/// Relative tolerance on the communication step against the control period.
const STEP_TOLERANCE: f64 = 1e-9;

/// The controller's variables.
#[derive(Debug)]
pub struct ControllerVariables {
    configuration: &'static HandConfiguration,
    parameters: HandParameters,
    joints: JointSignals,
    object: ObjectSignals,
    /// Measured contact force on the object per finger, contact frame (N, N, N, N m).
    contact_force: Vec<[Real; 4]>,
    reference: ReferenceSignals,
    /// Generalised force per joint (N m or N), eq. (33).
    torque: Vec<Real>,
    /// The gamma compensation in it, per joint (N m or N).
    gamma_torque: Vec<Real>,
    /// e_o per active object coordinate (m or rad).
    tracking_error: Vec<Real>,
    friction: FrictionOutputs,
}

/// The controller's memory and the measurement buffers it is called with.
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct ControllerData {
    /// The memory after the latest committed sample.
    controller: HandControllerData,
    /// A copy that answers output requests before a sample is committed.
    trial: HandControllerData,
    joint_positions: Vec<f64>,
    joint_velocities: Vec<f64>,
    contact_forces: Vec<f64>,
    desired: Vec<f64>,
    desired_velocity: Vec<f64>,
    desired_acceleration: Vec<f64>,
}

/// The controller unit of a hand file.
#[derive(Debug)]
pub struct GeneralControllerUnit;

impl ControllerData {
    /// Copies the inputs into the buffers.
    fn read(&mut self, variables: &ControllerVariables, values: &Values) {
        let copy = |buffer: &mut [f64], handles: &[Real]| {
            for (value, handle) in buffer.iter_mut().zip(handles) {
                *value = values.real(*handle);
            }
        };
        copy(&mut self.joint_positions, &variables.joints.position);
        copy(&mut self.joint_velocities, &variables.joints.velocity);
        copy(&mut self.desired, &variables.reference.position);
        copy(&mut self.desired_velocity, &variables.reference.velocity);
        copy(
            &mut self.desired_acceleration,
            &variables.reference.acceleration,
        );
        for (forces, handles) in self
            .contact_forces
            .chunks_mut(4)
            .zip(&variables.contact_force)
        {
            copy(forces, handles);
        }
    }

    /// Eq. (33) for the buffered inputs, on the committed memory or on the trial copy.
    fn compute(
        &mut self,
        hand: &HandModel,
        variables: &ControllerVariables,
        values: &Values,
        commit: bool,
    ) -> Result<(), String> {
        let (object_pose, object_twist) = variables.object.read(values);
        let measurement = GeneralMeasurement {
            joint_positions: &self.joint_positions,
            joint_velocities: &self.joint_velocities,
            object_pose,
            object_twist,
            contact_forces: Some(&self.contact_forces),
        };
        let reference = GeneralReference {
            position: &self.desired,
            velocity: &self.desired_velocity,
            acceleration: &self.desired_acceleration,
        };
        let controller = if commit {
            &mut self.controller
        } else {
            self.trial.clone_from(&self.controller);
            &mut self.trial
        };
        controller
            .compute(hand, &measurement, &reference)
            .map_err(|error| error.to_string())
    }
}

impl ControllerVariables {
    /// Declares the parameters and the measured and desired inputs, then the outputs, which
    /// depend on every input.
    fn declare(builder: &mut Builder, configuration: &'static HandConfiguration) -> Self {
        let hand = &configuration.hand;
        let parameters = HandParameters::declare(builder, configuration, true);
        let joints = JointSignals::declare(builder, hand, Direction::Input);
        let object = ObjectSignals::declare(builder, hand, Direction::Input);
        let contact_force = contact_vectors(
            builder,
            hand,
            Direction::Input,
            ("contact_force", FORCE_UNITS),
            &|i, axis| format!("Measured contact force on the object of fingertip {i}, {axis}"),
        );
        let reference = ReferenceSignals::declare(builder, hand, Direction::Input);
        let inputs = builder.inputs();
        ControllerVariables {
            configuration,
            parameters,
            joints,
            object,
            contact_force,
            reference,
            torque: torque_signals(builder, hand, Direction::Output, &inputs),
            gamma_torque: declare_gamma_torques(builder, hand, &inputs),
            tracking_error: declare_tracking_errors(builder, hand, &inputs),
            friction: FrictionOutputs::declare(builder, hand, &inputs),
        }
    }
}

/// The gamma compensation in each joint's force, depending on `inputs`.
fn declare_gamma_torques(builder: &mut Builder, hand: &HandModel, inputs: &[u32]) -> Vec<Real> {
    (0..hand.joint_count())
        .map(|j| {
            builder
                .real(
                    format!("{}.tau_gamma", joint_name(hand, j)),
                    hand.joints()[j].torque_unit(),
                )
                .describe(format!(
                    "Gamma compensation in the force of {}",
                    joint_name(hand, j)
                ))
                .depends_on(inputs)
                .output()
        })
        .collect()
}

/// The tracking error of each active object coordinate, depending on `inputs`.
fn declare_tracking_errors(builder: &mut Builder, hand: &HandModel, inputs: &[u32]) -> Vec<Real> {
    hand.object_degrees_of_freedom()
        .iter()
        .map(|dof| {
            builder
                .real(format!("tracking_error.{}", dof.name()), dof.unit())
                .describe(format!(
                    "e_o = u_o^d - u_o of object coordinate {}",
                    dof.name()
                ))
                .depends_on(inputs)
                .output()
        })
        .collect()
}

impl Unit for GeneralControllerUnit {
    type Configuration = &'static HandConfiguration;
    type Variables = ControllerVariables;
    type Model = HandModel;
    type Data = ControllerData;

    fn declare(configuration: &&'static HandConfiguration) -> (Declaration, ControllerVariables) {
        let configuration = *configuration;
        let hand = &configuration.hand;
        let mut builder = Builder::default();
        let variables = ControllerVariables::declare(&mut builder, configuration);
        let declaration = configuration
            .finish(
                builder,
                "Controller",
                format!(
                    "Dynamic manipulation controller (eq. 33) of hand {}, sampled every {} s: \
                     one sample per communication step",
                    hand.name(),
                    hand.control_period()
                ),
            )
            .with_capabilities(Capabilities {
                variable_step_size: false,
                ..Capabilities::SIMULATION
            });
        (declaration, variables)
    }

    fn build(
        variables: &ControllerVariables,
        values: &Values,
        _environment: &Environment,
    ) -> Result<HandModel, BuildError> {
        variables.parameters.build(variables.configuration, values)
    }

    fn initial_data(hand: &HandModel) -> ControllerData {
        let controller = HandControllerData::new(hand);
        let (joints, coordinates) = (hand.joint_count(), hand.object_degrees_of_freedom().len());
        ControllerData {
            trial: controller.clone(),
            controller,
            joint_positions: vec![0.0; joints],
            joint_velocities: vec![0.0; joints],
            contact_forces: vec![0.0; 4 * hand.finger_count()],
            desired: vec![0.0; coordinates],
            desired_velocity: vec![0.0; coordinates],
            desired_acceleration: vec![0.0; coordinates],
        }
    }

    /// One sample per step, and every step one period.
    fn step_limits(hand: &HandModel) -> Option<StepLimits> {
        Some(StepLimits {
            period: hand.control_period(),
            max_periods: Some(1),
        })
    }

    fn evaluate(model: &ModelContext<Self>, data: &mut DataContext<Self>) {
        let (variables, hand) = (model.variables, model.model);
        let DataContext { data, values, .. } = data;
        data.read(variables, values);
        // A non-finite input is refused by the generic layer; what remains is reported by
        // the step that commits the sample.
        if data.compute(hand, variables, values, false).is_err() {
            return;
        }
        let trial = &data.trial;
        for (j, (&torque, &gamma)) in trial
            .torques()
            .iter()
            .zip(trial.gamma_torques())
            .enumerate()
        {
            values.set_real(variables.torque[j], torque);
            values.set_real(variables.gamma_torque[j], gamma);
        }
        for (handle, &error) in variables.tracking_error.iter().zip(trial.tracking_error()) {
            values.set_real(*handle, error);
        }
        variables
            .friction
            .write(values, trial.friction_margins(), trial.slip_risk());
    }

    fn step(
        model: &ModelContext<Self>,
        data: &mut DataContext<Self>,
        step: f64,
    ) -> Result<StepOutcome, String> {
        let (variables, hand) = (model.variables, model.model);
        let DataContext { data, values, .. } = data;
        let period = hand.control_period();
        if (step - period).abs() > STEP_TOLERANCE * period {
            return Err(format!(
                "communication step {step} s differs from the control period {period} s: the \
                 controller takes one sample per step"
            ));
        }
        data.read(variables, values);
        data.compute(hand, variables, values, true)?;
        Ok(StepOutcome::Completed)
    }
}
