//! `<Hand>Manipulation`: the closed loop of a hand file (task, controller and plant in one unit,
//! Fig. 2), advanced in whole control periods.

use softfinger::general::{GeneralClosedLoop, HandModel};

use crate::declaration::{Builder, Declaration, Real, Values};
use crate::unit::{
    BuildError, DataContext, Environment, ModelContext, StepLimits, StepOutcome, Unit,
    SHORTEST_STEP,
};

use super::task::coordinate_list;
use super::variables::{
    coordinate_outputs, integrating_step_limits, torque_signals, Direction, FrictionOutputs,
    HandConfiguration, HandParameters,
};

/// How close a communication step must be to a whole number of control periods (relative).
const PERIOD_TOLERANCE: f64 = 1e-9;

/// The closed loop's variables.
#[derive(Debug)]
pub struct ManipulationVariables {
    configuration: &'static HandConfiguration,
    parameters: HandParameters,
    /// Active object coordinates (m or rad).
    coordinates: Vec<Real>,
    /// Their desired values (m or rad).
    desired: Vec<Real>,
    /// Generalised force per joint (N m or N).
    torque: Vec<Real>,
    /// Normal contact force of each fingertip (N).
    normal_force: Vec<Real>,
    friction: FrictionOutputs,
}

/// The closed loop at t = 0 for the parameter values.
#[derive(Debug)]
pub struct ManipulationModel {
    initial: GeneralClosedLoop,
}

/// The closed-loop unit of a hand file.
#[derive(Debug)]
pub struct GeneralManipulationUnit;

impl Unit for GeneralManipulationUnit {
    type Configuration = &'static HandConfiguration;
    type Variables = ManipulationVariables;
    type Model = ManipulationModel;
    type Data = GeneralClosedLoop;

    const COUNTERS: &'static [(&'static str, u64)] =
        &[("contact_events", u64::MAX), ("sample_index", u64::MAX)];

    fn declare(configuration: &&'static HandConfiguration) -> (Declaration, ManipulationVariables) {
        let configuration = *configuration;
        let hand = &configuration.hand;
        let mut builder = Builder::default();
        let parameters = HandParameters::declare(&mut builder, configuration, true);
        let coordinates = coordinate_outputs(&mut builder, hand, "object", "Object coordinate");
        let desired =
            coordinate_outputs(&mut builder, hand, "desired", "Desired object coordinate");
        let torque = torque_signals(&mut builder, hand, Direction::Output, &[]);
        let normal_force = (1..=hand.finger_count())
            .map(|i| {
                builder
                    .real(format!("finger[{i}].normal_force"), "N")
                    .describe(format!(
                        "Normal contact force of fingertip {i} on the object; 0 when open"
                    ))
                    .output()
            })
            .collect();
        let friction = FrictionOutputs::declare(&mut builder, hand, &[]);
        let variables = ManipulationVariables {
            configuration,
            parameters,
            coordinates,
            desired,
            torque,
            normal_force,
            friction,
        };
        let declaration = configuration.finish(
            builder,
            "Manipulation",
            format!(
                "Closed loop of hand {} (task planner, eq. 33 controller, plant) moving the \
                 object coordinates {}; communication steps are whole control periods of {} s",
                hand.name(),
                coordinate_list(hand),
                hand.control_period()
            ),
        );
        (declaration, variables)
    }

    fn build(
        variables: &ManipulationVariables,
        values: &Values,
        _environment: &Environment,
    ) -> Result<ManipulationModel, BuildError> {
        let hand: HandModel = variables
            .parameters
            .build(variables.configuration, values)?;
        let initial =
            GeneralClosedLoop::new(&hand).map_err(|error| BuildError::Unit(error.to_string()))?;
        Ok(ManipulationModel { initial })
    }

    fn initial_data(model: &ManipulationModel) -> GeneralClosedLoop {
        model.initial.clone()
    }

    fn step_limits(model: &ManipulationModel) -> Option<StepLimits> {
        Some(integrating_step_limits(model.initial.hand()))
    }

    /// The loop carries its hand, which must be the model's to the bit, and its latest sample
    /// is at `time` (steps are whole periods), within the shortest step.
    fn check_data(
        model: &ManipulationModel,
        closed_loop: &GeneralClosedLoop,
        time: f64,
    ) -> Result<(), String> {
        let encode =
            |hand: &HandModel| postcard::to_stdvec(hand).map_err(|error| error.to_string());
        if encode(closed_loop.hand())? != encode(model.initial.hand())? {
            return Err("its hand is not the unit's".into());
        }
        let period = closed_loop.hand().control_period();
        if (closed_loop.time() - time).abs() > SHORTEST_STEP * period {
            return Err(format!(
                "its latest sample at {} s is not at the time {time} s",
                closed_loop.time()
            ));
        }
        Ok(())
    }

    fn evaluate(model: &ModelContext<Self>, data: &mut DataContext<Self>) {
        let variables = model.variables;
        let DataContext {
            data: closed_loop,
            values,
            ..
        } = data;
        let plant = closed_loop.plant();
        let hand = closed_loop.hand();
        for (handle, coordinate) in variables
            .coordinates
            .iter()
            .zip(plant.object_coordinates(hand))
        {
            values.set_real(*handle, coordinate);
        }
        for (handle, &desired) in variables.desired.iter().zip(closed_loop.desired()) {
            values.set_real(*handle, desired);
        }
        for (handle, &torque) in variables.torque.iter().zip(closed_loop.torques()) {
            values.set_real(*handle, torque);
        }
        for (i, handle) in variables.normal_force.iter().enumerate() {
            values.set_real(*handle, plant.contact_forces(i)[0]);
        }
        variables.friction.write(
            values,
            closed_loop.friction_margins(),
            closed_loop.slip_risk(),
        );
    }

    fn step(
        _model: &ModelContext<Self>,
        data: &mut DataContext<Self>,
        step: f64,
    ) -> Result<StepOutcome, String> {
        let closed_loop = &mut *data.data;
        let period = closed_loop.hand().control_period();
        let periods = (step / period).round();
        if periods < 1.0 || (periods * period - step).abs() > PERIOD_TOLERANCE * period {
            return Err(format!(
                "communication step {step} s is not a whole number of control periods of \
                 {period} s"
            ));
        }
        for _ in 0..periods as u64 {
            closed_loop.step().map_err(|error| error.to_string())?;
        }
        Ok(StepOutcome::Completed)
    }
}
