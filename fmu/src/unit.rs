//! What a unit provides to the generic layer: its declaration and a few hooks. The generic
//! layer (`instance`) owns the values, the state machine, the checks and the snapshots.

use std::path::Path;

use serde::{de::DeserializeOwned, Serialize};
use softfinger::ParameterError;

use crate::declaration::{Declaration, Values};

/// Why a model could not be built; logged by fmi2ExitInitializationMode.
#[derive(Debug, Clone, PartialEq)]
pub enum BuildError {
    /// The core rejected the parameter values.
    Parameters(ParameterError),
    /// Anything else the unit needs at initialisation failed (a file, a device), with the
    /// complete message.
    Unit(String),
}

impl From<ParameterError> for BuildError {
    fn from(error: ParameterError) -> Self {
        BuildError::Parameters(error)
    }
}

impl std::fmt::Display for BuildError {
    fn fmt(&self, formatter: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            BuildError::Parameters(error) => write!(formatter, "invalid parameters: {error}"),
            BuildError::Unit(message) => formatter.write_str(message),
        }
    }
}

/// How a step ended when it did not fail.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum StepOutcome {
    /// The state advanced by the whole step.
    Completed,
    /// The unit cannot go on and asks the master to end the simulation: the step returns
    /// fmi2Discard, fmi2GetBooleanStatus(fmi2Terminated) answers true, and the time stays at the
    /// step's start. The text says why (logged as a warning).
    Terminate(String),
}

/// Why the generic layer asks a unit to put what it drives into a safe state.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum SafeStateReason {
    /// A call is about to return fmi2Error or fmi2Fatal (masters such as fmpy then call
    /// nothing else).
    Error,
    /// The unit asked to end the simulation (a step returned fmi2Discard, terminated).
    Terminated,
    /// fmi2Terminate.
    Terminate,
    /// fmi2Reset.
    Reset,
    /// fmi2FreeInstance.
    Free,
}

/// The time scale of a unit's step rules (see docs/fmi.md, "Steps").
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StepLimits {
    /// The control period (s): the continuity tolerance and the shortest step are fractions of
    /// it ([`CONTINUITY_TOLERANCE`], [`SHORTEST_STEP`]).
    pub period: f64,
    /// The most control periods one fmi2DoStep may span, when the work of a step grows with
    /// its length; none for units whose step costs the same whatever its length.
    pub max_periods: Option<u64>,
}

/// A communication point within this share of the control period (plus two units in the last
/// place of the time) of the end of the last step continues it.
pub const CONTINUITY_TOLERANCE: f64 = 1e-9;
/// Steps shorter than this share of the control period are refused: they cannot be told
/// apart from the instant they start at.
pub const SHORTEST_STEP: f64 = 1e-6;

/// The latest time since the start time, in control periods: beyond 2^52 periods the sample
/// instants are no longer apart in floating point (2^52 T_c is 285,000 years at 2 ms).
pub const LATEST_TIME_IN_PERIODS: f64 = (1u64 << 52) as f64;

/// What a unit's Model Exchange interface declares (FMI 2.0 §3, FMI 3.0 §3).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct ModelExchange {
    /// The continuous states in state-vector order: (value reference of the state, value
    /// reference of its derivative). Both are Real outputs of the declaration.
    pub states: Vec<(u32, u32)>,
    /// The event indicators, in the order [`Unit::event_indicators`] writes them: value
    /// references of Real outputs that carry their values (FMI 3.0 names them in
    /// `<EventIndicator>`).
    pub event_indicators: Vec<u32>,
    /// Whether [`Unit::partial_derivative`] answers every declared pair in Model Exchange
    /// (`providesDirectionalDerivative` of the Model Exchange interface).
    pub directional_derivatives: bool,
}

/// What the instance offers a unit while it builds its model.
pub struct Environment<'a> {
    /// The FMU's resources/ directory, when fmuResourceLocation named a local one.
    pub resource_directory: Option<&'a Path>,
    /// Logs a warning (category logStatusWarning, always logged).
    pub warn: &'a dyn Fn(&str),
    /// Logs a note (category logCalls, logged with debug logging on).
    pub note: &'a dyn Fn(&str),
}

/// What a directional derivative is asked for: J `direction` for the Real outputs `unknowns`
/// (value references) over the knowns `knowns`, `direction` holding one seed value per known
/// (in the knowns' units).
#[derive(Clone, Copy, Debug)]
pub struct Seed<'a> {
    /// The unknowns, Real outputs.
    pub unknowns: &'a [u32],
    /// The knowns, continuous states and Real inputs.
    pub knowns: &'a [u32],
    /// The seed value of each known.
    pub direction: &'a [f64],
}

/// What a run-time hook reads and never changes, as MuJoCo's `mjModel`: the unit's variable
/// handles and the model built from the parameters.
pub struct ModelContext<'a, U: Unit + ?Sized> {
    /// The handles of the unit's variables.
    pub variables: &'a U::Variables,
    /// The model built from the parameter values.
    pub model: &'a U::Model,
}

impl<U: Unit + ?Sized> Clone for ModelContext<'_, U> {
    fn clone(&self) -> Self {
        *self
    }
}

impl<U: Unit + ?Sized> Copy for ModelContext<'_, U> {}

/// What a run-time hook works on, as MuJoCo's `mjData`: the unit's data, the instance's values
/// (inputs to read, outputs to write) and the time.
pub struct DataContext<'a, U: Unit + ?Sized> {
    /// The unit's data: its state, serialized into FMU state snapshots.
    pub data: &'a mut U::Data,
    /// The instance's values.
    pub values: Values<'a>,
    /// The time since the experiment's start time (s).
    pub time: f64,
}

/// One FMU: a declaration of its variables and the hooks that compute with them. The run-time
/// hooks take the model context and the data context, `f(&model, &mut data)`; times are
/// measured from the experiment's start time (s). Each hook is declared here once: the generic
/// layer calls it through `units/erased.rs`'s `Hooks`, which binds both contexts.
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

    /// Builds the model from the parameter values.
    fn build(
        variables: &Self::Variables,
        values: &Values,
        environment: &Environment,
    ) -> Result<Self::Model, BuildError>;

    /// The state at the start time.
    fn initial_data(model: &Self::Model) -> Self::Data;

    /// Writes every output for the current state and inputs at the data's time. Calling it
    /// twice with the same inputs gives the same outputs (it never commits anything).
    fn evaluate(model: &ModelContext<Self>, data: &mut DataContext<Self>);

    /// Advances the state from the data's time by `step` seconds with the current inputs. The
    /// default is the step of a stateless unit (its outputs a function of time and
    /// parameters): there is nothing to advance. A unit whose data is not zero-sized must define
    /// its own, and does not compile without it.
    fn step(
        _model: &ModelContext<Self>,
        _data: &mut DataContext<Self>,
        _step: f64,
    ) -> Result<StepOutcome, String> {
        const {
            assert!(
                std::mem::size_of::<Self::Data>() == 0,
                "a unit with state must define Unit::step"
            )
        };
        Ok(StepOutcome::Completed)
    }

    /// The time scale of the step rules for this model; none for a unit that checks every
    /// step itself (SoftFingerHandHIL takes exactly one board period), whose continuity
    /// tolerance is then a share of the step.
    fn step_limits(_model: &Self::Model) -> Option<StepLimits> {
        None
    }

    /// Integer fields of the state that change as it runs, by field name, with the exclusive
    /// bound of their value. Every other integer of a restored state (dimensions, layouts)
    /// must equal the one in [`Unit::reference_data`].
    const COUNTERS: &'static [(&'static str, u64)] = &[];

    /// A state of the model with every optional part present, against which a restored state
    /// is checked field by field (see `crate::snapshot`).
    fn reference_data(model: &Self::Model) -> Self::Data {
        Self::initial_data(model)
    }

    /// Checks a restored state against the model beyond its fields' shape: that its clocks
    /// and counters agree with `time` (s since the start time, the instance's clock).
    fn check_data(_model: &Self::Model, _data: &Self::Data, _time: f64) -> Result<(), String> {
        Ok(())
    }

    /// The unit's Model Exchange interface; none for a Co-Simulation-only unit, whose other
    /// Model Exchange hooks are then never called.
    fn model_exchange(_variables: &Self::Variables) -> Option<ModelExchange> {
        None
    }

    /// Writes the continuous states, in the order of [`ModelExchange::states`].
    fn continuous_states(
        _model: &ModelContext<Self>,
        _data: &DataContext<Self>,
        _states: &mut [f64],
    ) {
    }

    /// Overwrites the continuous states (finite, checked by the caller); between events the
    /// discrete state (a contact set) stays as it is. A state the unit cannot take (a zero
    /// orientation quaternion) is an error naming its variable.
    fn set_continuous_states(
        _model: &ModelContext<Self>,
        _data: &mut DataContext<Self>,
        _states: &[f64],
    ) -> Result<(), String> {
        Ok(())
    }

    /// Writes the derivatives of the continuous states for the current inputs.
    fn derivatives(
        _model: &ModelContext<Self>,
        _data: &mut DataContext<Self>,
        _derivatives: &mut [f64],
    ) {
    }

    /// Writes the event indicators: an event happens where one changes sign.
    fn event_indicators(
        _model: &ModelContext<Self>,
        _data: &mut DataContext<Self>,
        _indicators: &mut [f64],
    ) {
    }

    /// Writes the nominal magnitudes of the continuous states (their units).
    fn nominals(_model: &ModelContext<Self>, _nominals: &mut [f64]) {}

    /// The exact partial derivative d `unknown` / d `known` at the data's state, inputs and
    /// time: `unknown` a Real output (state derivatives are outputs here), `known` a
    /// continuous state or a Real input that the ModelStructure lists among its dependencies
    /// (value references; the generic layer checks both). None for a pair the unit does not
    /// differentiate. Used by both interfaces, as the flags
    /// [`ModelExchange::directional_derivatives`] and
    /// [`crate::declaration::Capabilities::directional_derivatives`] declare.
    fn partial_derivative(
        _model: &ModelContext<Self>,
        _data: &DataContext<Self>,
        _unknown: u32,
        _known: u32,
    ) -> Option<f64> {
        None
    }

    /// `sensitivity` = J `seed.direction` for the Real outputs `seed.unknowns` over the knowns
    /// `seed.knowns` (the generic layer has checked them as for [`Unit::partial_derivative`])
    /// in one evaluation,
    /// for a unit that evaluates its equations along the seed (forward-mode automatic
    /// differentiation). Nothing masks the pairs the ModelStructure omits, so they must be
    /// identically zero in the unit's equations. None: the generic layer sums the declared
    /// pairs of [`Unit::partial_derivative`].
    fn directional_derivative(
        _model: &ModelContext<Self>,
        _data: &DataContext<Self>,
        _seed: Seed,
        _sensitivity: &mut [f64],
    ) -> Option<()> {
        None
    }

    /// At an event: takes the discrete state that the continuous state implies.
    fn update_discrete_states(_model: &ModelContext<Self>, _data: &mut DataContext<Self>) {}

    /// Puts whatever the unit drives outside the process into a safe state. Called first on
    /// every path that ends or suspends stepping (see [`SafeStateReason`]); must not block for
    /// long and may be called more than once. Simulation units have nothing to do.
    fn safe_state(_model: &ModelContext<Self>, _reason: SafeStateReason) {}
}
