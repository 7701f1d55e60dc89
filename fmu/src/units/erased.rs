//! A unit behind a type-erased interface: its declaration and variable handles
//! ([`RegisteredUnit`]), the per-instance model and data that the generic layer keeps
//! ([`UnitState`]), and the unit's run-time hooks on them bound to the instance's values
//! ([`Hooks`]). A leaf below `units/`: the registry and the hand-file units both register
//! through it.

use crate::declaration::{Declaration, Values};
use crate::snapshot::conform;
use crate::unit::{
    BuildError, DataContext, Environment, ModelContext, ModelExchange, SafeStateReason, Seed,
    StepLimits, StepOutcome, Unit, LATEST_TIME_IN_PERIODS,
};

/// A unit's declaration and variable handles, behind a type-erased interface.
pub trait RegisteredUnit: Send + Sync {
    /// The unit's declaration.
    fn declaration(&self) -> &Declaration;
    /// A fresh model state for a new instance.
    fn new_state(&'static self) -> Box<dyn UnitState>;
    /// The unit's Model Exchange interface; none for a Co-Simulation-only unit.
    fn model_exchange(&self) -> Option<&ModelExchange>;
}

/// The part of an instance that depends on the unit: model, state and the hooks on them.
pub trait UnitState: Send {
    /// Builds the model when there is none or the parameters in `values` and `texts` changed
    /// since, and then starts a fresh state; keeps both otherwise.
    fn prepare(
        &mut self,
        values: &mut [f64],
        texts: &[String],
        environment: &Environment,
    ) -> Result<(), BuildError>;
    /// Whether a state exists (after a successful [`UnitState::prepare`]).
    fn is_prepared(&self) -> bool;
    /// Runs `body` on the unit's run-time hooks on the model and data, bound to the
    /// instance's values and `time` (s since the start time); false without a state. A
    /// callback, so that binding allocates nothing (real-time steps must not).
    fn with_hooks(
        &mut self,
        values: &mut [f64],
        texts: &[String],
        time: f64,
        body: &mut dyn FnMut(&mut dyn Hooks),
    ) -> bool;
    /// The time scale of the step rules, when there is a model and the unit has one.
    fn step_limits(&self) -> Option<StepLimits>;
    /// Runs the unit's safe-state hook when there is a model.
    fn safe_state(&self, reason: SafeStateReason);
    /// Drops model and state.
    fn clear(&mut self);
    /// The state in the snapshot encoding, when there is one.
    fn save(&self) -> Result<Option<Vec<u8>>, String>;
    /// Checks a state written by [`UnitState::save`] against the model for the parameters in
    /// `values` (built for the check when it is not the current one) at `time` (s since the
    /// start time), without restoring it.
    fn check(
        &self,
        values: &mut [f64],
        texts: &[String],
        environment: &Environment,
        state: &[u8],
        time: f64,
    ) -> Result<(), String>;
    /// Restores a state written by [`UnitState::save`] for the parameters in `values`, after
    /// the checks of [`UnitState::check`].
    fn restore(
        &mut self,
        values: &mut [f64],
        texts: &[String],
        environment: &Environment,
        state: Option<&[u8]>,
        time: f64,
    ) -> Result<(), String>;
}

/// A unit's run-time hooks on one instance's model and data: each is [`Unit`]'s hook of the
/// same name, declared and documented there, with the model and data contexts bound.
pub trait Hooks {
    /// [`Unit::evaluate`].
    fn evaluate(&mut self);
    /// [`Unit::step`] by `step` (s).
    fn step(&mut self, step: f64) -> Result<StepOutcome, String>;
    /// [`Unit::partial_derivative`].
    fn partial_derivative(&self, unknown: u32, known: u32) -> Option<f64>;
    /// [`Unit::directional_derivative`].
    fn directional_derivative(&self, seed: Seed, sensitivity: &mut [f64]) -> Option<()>;
    /// [`Unit::continuous_states`].
    fn continuous_states(&self, states: &mut [f64]);
    /// [`Unit::set_continuous_states`].
    fn set_continuous_states(&mut self, states: &[f64]) -> Result<(), String>;
    /// [`Unit::derivatives`].
    fn derivatives(&mut self, derivatives: &mut [f64]);
    /// [`Unit::event_indicators`].
    fn event_indicators(&mut self, indicators: &mut [f64]);
    /// [`Unit::nominals`].
    fn nominals(&self, nominals: &mut [f64]);
    /// [`Unit::update_discrete_states`].
    fn update_discrete_states(&mut self);
}

/// Unit `U`'s model and data contexts, bound for one call of the generic layer.
struct Bound<'a, U: Unit> {
    model: ModelContext<'a, U>,
    data: DataContext<'a, U>,
}

impl<U: Unit> Hooks for Bound<'_, U> {
    fn evaluate(&mut self) {
        U::evaluate(&self.model, &mut self.data);
    }

    fn step(&mut self, step: f64) -> Result<StepOutcome, String> {
        U::step(&self.model, &mut self.data, step)
    }

    fn partial_derivative(&self, unknown: u32, known: u32) -> Option<f64> {
        U::partial_derivative(&self.model, &self.data, unknown, known)
    }

    fn directional_derivative(&self, seed: Seed, sensitivity: &mut [f64]) -> Option<()> {
        U::directional_derivative(&self.model, &self.data, seed, sensitivity)
    }

    fn continuous_states(&self, states: &mut [f64]) {
        U::continuous_states(&self.model, &self.data, states);
    }

    fn set_continuous_states(&mut self, states: &[f64]) -> Result<(), String> {
        U::set_continuous_states(&self.model, &mut self.data, states)
    }

    fn derivatives(&mut self, derivatives: &mut [f64]) {
        U::derivatives(&self.model, &mut self.data, derivatives);
    }

    fn event_indicators(&mut self, indicators: &mut [f64]) {
        U::event_indicators(&self.model, &mut self.data, indicators);
    }

    fn nominals(&self, nominals: &mut [f64]) {
        U::nominals(&self.model, nominals);
    }

    fn update_discrete_states(&mut self) {
        U::update_discrete_states(&self.model, &mut self.data);
    }
}

struct Registered<U: Unit> {
    declaration: Declaration,
    variables: U::Variables,
    model_exchange: Option<ModelExchange>,
}

struct Prepared<U: Unit> {
    model: U::Model,
    data: U::Data,
    /// Parameter values the model was built from (compared bit for bit, texts as they are).
    parameters: ParameterValues,
}

/// The parameter values of an instance: numbers as bits, and texts.
type ParameterValues = (Vec<u64>, Vec<String>);

struct State<U: Unit> {
    unit: &'static Registered<U>,
    prepared: Option<Prepared<U>>,
}

impl<U: Unit> Registered<U> {
    fn parameter_values(&self, values: &[f64], texts: &[String]) -> ParameterValues {
        self.declaration
            .parameters()
            .map(|index| (values[index].to_bits(), texts[index].clone()))
            .unzip()
    }
}

impl<U: Unit> RegisteredUnit for Registered<U> {
    fn declaration(&self) -> &Declaration {
        &self.declaration
    }

    fn new_state(&'static self) -> Box<dyn UnitState> {
        Box::new(State::<U> {
            unit: self,
            prepared: None,
        })
    }

    fn model_exchange(&self) -> Option<&ModelExchange> {
        self.model_exchange.as_ref()
    }
}

impl<U: Unit> State<U> {
    fn build(
        &self,
        values: &mut [f64],
        texts: &[String],
        environment: &Environment,
    ) -> Result<U::Model, BuildError> {
        U::build(
            &self.unit.variables,
            &Values::new(values, texts),
            environment,
        )
    }
}

/// Decodes a unit state and checks it against `model` at `time` (s since the start time).
fn decode_checked<U: Unit>(model: &U::Model, bytes: &[u8], time: f64) -> Result<U::Data, String> {
    if let Some(limits) = U::step_limits(model) {
        if time > LATEST_TIME_IN_PERIODS * limits.period {
            return Err(format!(
                "its time {time:e} s since the start is beyond 2^52 control periods"
            ));
        }
    }
    let data: U::Data =
        postcard::from_bytes(bytes).map_err(|e| format!("corrupt unit state: {e}"))?;
    conform(&U::reference_data(model), &data, U::COUNTERS)
        .and_then(|()| U::check_data(model, &data, time))
        .map_err(|problem| format!("the unit state does not fit the unit: {problem}"))?;
    Ok(data)
}

impl<U: Unit> UnitState for State<U> {
    fn prepare(
        &mut self,
        values: &mut [f64],
        texts: &[String],
        environment: &Environment,
    ) -> Result<(), BuildError> {
        let parameters = self.unit.parameter_values(values, texts);
        if self
            .prepared
            .as_ref()
            .is_some_and(|prepared| prepared.parameters == parameters)
        {
            return Ok(());
        }
        // The old model goes first: it may hold a device the new one opens again.
        self.prepared = None;
        let model = self.build(values, texts, environment)?;
        let data = U::initial_data(&model);
        self.prepared = Some(Prepared {
            model,
            data,
            parameters,
        });
        Ok(())
    }

    fn is_prepared(&self) -> bool {
        self.prepared.is_some()
    }

    fn with_hooks(
        &mut self,
        values: &mut [f64],
        texts: &[String],
        time: f64,
        body: &mut dyn FnMut(&mut dyn Hooks),
    ) -> bool {
        let variables = &self.unit.variables;
        let Some(prepared) = self.prepared.as_mut() else {
            return false;
        };
        body(&mut Bound::<U> {
            model: ModelContext {
                variables,
                model: &prepared.model,
            },
            data: DataContext {
                data: &mut prepared.data,
                values: Values::new(values, texts),
                time,
            },
        });
        true
    }

    fn step_limits(&self) -> Option<StepLimits> {
        self.prepared
            .as_ref()
            .and_then(|prepared| U::step_limits(&prepared.model))
    }

    fn safe_state(&self, reason: SafeStateReason) {
        if let Some(prepared) = &self.prepared {
            let model = ModelContext {
                variables: &self.unit.variables,
                model: &prepared.model,
            };
            U::safe_state(&model, reason);
        }
    }

    fn clear(&mut self) {
        self.prepared = None;
    }

    fn save(&self) -> Result<Option<Vec<u8>>, String> {
        self.prepared
            .as_ref()
            .map(|prepared| postcard::to_stdvec(&prepared.data).map_err(|e| e.to_string()))
            .transpose()
    }

    fn check(
        &self,
        values: &mut [f64],
        texts: &[String],
        environment: &Environment,
        state: &[u8],
        time: f64,
    ) -> Result<(), String> {
        let parameters = self.unit.parameter_values(values, texts);
        match &self.prepared {
            Some(prepared) if prepared.parameters == parameters => {
                decode_checked::<U>(&prepared.model, state, time).map(drop)
            }
            _ => {
                let model = self
                    .build(values, texts, environment)
                    .map_err(|e| e.to_string())?;
                decode_checked::<U>(&model, state, time).map(drop)
            }
        }
    }

    fn restore(
        &mut self,
        values: &mut [f64],
        texts: &[String],
        environment: &Environment,
        state: Option<&[u8]>,
        time: f64,
    ) -> Result<(), String> {
        let Some(bytes) = state else {
            self.prepared = None;
            return Ok(());
        };
        let parameters = self.unit.parameter_values(values, texts);
        match &mut self.prepared {
            Some(prepared) if prepared.parameters == parameters => {
                prepared.data = decode_checked::<U>(&prepared.model, bytes, time)?;
            }
            _ => {
                self.prepared = None;
                let model = self
                    .build(values, texts, environment)
                    .map_err(|e| e.to_string())?;
                let data = decode_checked::<U>(&model, bytes, time)?;
                self.prepared = Some(Prepared {
                    model,
                    data,
                    parameters,
                });
            }
        }
        Ok(())
    }
}

/// Declares unit `U` for `configuration`.
pub(crate) fn register<U: Unit>(configuration: &U::Configuration) -> Box<dyn RegisteredUnit> {
    let (declaration, variables) = U::declare(configuration);
    let model_exchange = U::model_exchange(&variables);
    Box::new(Registered::<U> {
        declaration,
        variables,
        model_exchange,
    })
}
