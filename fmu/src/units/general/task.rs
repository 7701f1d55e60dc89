//! `<Hand>Task`: the desired object motion of a hand file's task section (trapezoidal moves per
//! object coordinate, the planar planner's profile).

use softfinger::general::HandModel;

use crate::declaration::{Builder, Declaration, Values};
use crate::unit::{BuildError, DataContext, Environment, ModelContext, StepLimits, Unit};

use super::variables::{Direction, HandConfiguration, ReferenceSignals};

/// The task's variables.
#[derive(Debug)]
pub struct TaskVariables {
    configuration: &'static HandConfiguration,
    reference: ReferenceSignals,
}

/// The task unit of a hand file.
#[derive(Debug)]
pub struct GeneralTaskUnit;

impl Unit for GeneralTaskUnit {
    type Configuration = &'static HandConfiguration;
    type Variables = TaskVariables;
    type Model = &'static HandModel;
    type Data = ();

    fn declare(configuration: &&'static HandConfiguration) -> (Declaration, TaskVariables) {
        let configuration = *configuration;
        let hand = &configuration.hand;
        let mut builder = Builder::default();
        let reference = ReferenceSignals::declare(&mut builder, hand, Direction::Output);
        let declaration = configuration.finish(
            builder,
            "Task",
            format!(
                "Task planner of hand {}: the desired motion of the object coordinates {}",
                hand.name(),
                coordinate_list(hand)
            ),
        );
        (
            declaration,
            TaskVariables {
                configuration,
                reference,
            },
        )
    }

    fn build(
        variables: &TaskVariables,
        _values: &Values,
        _environment: &Environment,
    ) -> Result<&'static HandModel, BuildError> {
        Ok(&variables.configuration.hand)
    }

    fn initial_data(_model: &&'static HandModel) {}

    /// A pure function of time: a step costs the same whatever its length.
    fn step_limits(hand: &&'static HandModel) -> Option<StepLimits> {
        Some(StepLimits {
            period: hand.control_period(),
            max_periods: None,
        })
    }

    fn evaluate(model: &ModelContext<Self>, data: &mut DataContext<Self>) {
        let (variables, hand) = (model.variables, model.model);
        let DataContext { values, time, .. } = data;
        let reference = &variables.reference;
        for r in 0..hand.object_degrees_of_freedom().len() {
            let desired = hand.trajectory(r).evaluate(*time);
            values.set_real(reference.position[r], desired.position);
            values.set_real(reference.velocity[r], desired.velocity);
            values.set_real(reference.acceleration[r], desired.acceleration);
        }
    }
}

/// "x, y, rz".
pub(super) fn coordinate_list(hand: &HandModel) -> String {
    hand.object_degrees_of_freedom()
        .iter()
        .map(|dof| dof.name())
        .collect::<Vec<_>>()
        .join(", ")
}
