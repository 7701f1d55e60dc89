//! What a unit provides to the generic layer: its declaration and a few hooks. The generic
//! layer (`instance`) owns the values, the state machine, the checks and the snapshots.

use serde::{de::DeserializeOwned, Serialize};
use softfinger::ParameterError;

use crate::declaration::{Declaration, Values};

/// One FMU: a declaration of its variables and the hooks that compute with them. Times given to
/// the hooks are measured from the experiment's start time (s).
pub trait Unit: 'static {
    /// What the declaration depends on besides the unit itself: `()` for the paper's units,
    /// the hand for the units generated from a hand description file.
    type Configuration: Send + Sync + 'static;
    /// The handles of the unit's variables, returned by [`Unit::declare`].
    type Variables: Send + Sync + 'static;
    /// The immutable model built from the parameters.
    type Model: Send + 'static;
    /// The mutable state; serialized into FMU state snapshots.
    type Data: Clone + Send + Serialize + DeserializeOwned + 'static;

    /// Declares every variable once and finishes the declaration.
    fn declare(configuration: &Self::Configuration) -> (Declaration, Self::Variables);

    /// Builds the model from the parameter values; the error is the core's validation error.
    fn build(variables: &Self::Variables, values: &Values) -> Result<Self::Model, ParameterError>;

    /// The state at the start time.
    fn initial_data(model: &Self::Model) -> Self::Data;

    /// Writes every output for the current state and inputs at `time`. Calling it twice with
    /// the same inputs gives the same outputs (it never commits anything).
    fn evaluate(
        variables: &Self::Variables,
        model: &Self::Model,
        data: &mut Self::Data,
        values: &mut Values,
        time: f64,
    );

    /// Advances the state from `time` by `step` seconds with the current inputs.
    fn step(
        variables: &Self::Variables,
        model: &Self::Model,
        data: &mut Self::Data,
        values: &Values,
        time: f64,
        step: f64,
    ) -> Result<(), String>;
}
