//! `TrapezoidalTrajectory`: the task planner's desired object motion (Sec. 4.1), a rest-to-rest
//! move with a trapezoidal velocity profile.

use softfinger::trajectory::{Reference, TrapezoidalTrajectory as Planner};
use softfinger::Parameters;

use crate::declaration::{Builder, Declaration, Real, Values};
use crate::unit::{BuildError, DataContext, Environment, ModelContext, StepLimits, Unit};
use crate::units::hand::BASE_PERIOD;
use crate::units::TrajectoryParameters;

/// The desired motion x_d, v_d, a_d, shared with the closed loop's declaration.
#[derive(Debug)]
pub struct TrajectoryOutputs {
    /// x_d, desired object position (m).
    position: Real,
    /// v_d, desired object velocity (m/s).
    velocity: Real,
    /// a_d, desired object acceleration (m/s^2).
    acceleration: Real,
}

impl TrajectoryOutputs {
    /// Declares x_d, v_d and a_d as outputs without direct feedthrough.
    pub fn declare(builder: &mut Builder) -> Self {
        TrajectoryOutputs {
            position: builder
                .real("x_d", "m")
                .describe("Desired object position")
                .output(),
            velocity: builder
                .real("v_d", "m/s")
                .describe("Desired object velocity")
                .output(),
            acceleration: builder
                .real("a_d", "m/s2")
                .describe("Desired object acceleration (right-continuous at the profile's corners)")
                .output(),
        }
    }

    /// Writes a reference.
    pub fn write(&self, reference: &Reference, values: &mut Values) {
        values.set_real(self.position, reference.position);
        values.set_real(self.velocity, reference.velocity);
        values.set_real(self.acceleration, reference.acceleration);
    }
}

/// The planner's variables.
#[derive(Debug)]
pub struct TrajectoryVariables {
    parameters: TrajectoryParameters,
    outputs: TrajectoryOutputs,
}

/// The `TrapezoidalTrajectory` unit. It has no state besides time.
#[derive(Debug)]
pub struct TrapezoidalTrajectory;

impl Unit for TrapezoidalTrajectory {
    type Configuration = ();
    type Variables = TrajectoryVariables;
    type Model = Planner;
    type Data = ();

    fn declare(_: &()) -> (Declaration, TrajectoryVariables) {
        let defaults = Parameters::paper_case_a();
        let mut builder = Builder::default();
        let variables = TrajectoryVariables {
            parameters: TrajectoryParameters::declare(&mut builder, &defaults),
            outputs: TrajectoryOutputs::declare(&mut builder),
        };
        let declaration = builder.finish(
            "TrapezoidalTrajectory",
            "Task planner: desired object motion with a trapezoidal velocity profile",
            "B.-H. Kim, Motion Analysis of Soft-Fingertip Manipulation Tasks: Sec. 4.1, Fig. 2 \
             (task planner)",
        );
        (declaration, variables)
    }

    fn build(
        variables: &TrajectoryVariables,
        values: &Values,
        _environment: &Environment,
    ) -> Result<Planner, BuildError> {
        let mut parameters = Parameters::paper_case_a();
        variables.parameters.apply(values, &mut parameters);
        parameters.trajectory.validate()?;
        Ok(parameters.trajectory)
    }

    fn initial_data(_model: &Planner) {}

    /// A pure function of time: a step costs the same whatever its length. The step rules use
    /// the paper's control period, the period of the system it drives.
    fn step_limits(_model: &Planner) -> Option<StepLimits> {
        Some(StepLimits {
            period: BASE_PERIOD,
            max_periods: None,
        })
    }

    fn evaluate(model: &ModelContext<Self>, data: &mut DataContext<Self>) {
        let reference = model.model.evaluate(data.time);
        model.variables.outputs.write(&reference, &mut data.values);
    }
}
