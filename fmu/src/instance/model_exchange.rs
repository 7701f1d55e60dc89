//! Model Exchange calls of an instance (FMI 2.0 §3, FMI 3.0 §3): time, continuous states,
//! derivatives, event indicators and nominals through the unit's continuous-time view, and the
//! moves between Event Mode and Continuous-Time Mode. The master's integrator owns the
//! continuous state between events; the unit takes its discrete state (a contact set) only in
//! Event Mode.

use super::{CallResult, Failure, Function, Instance};
use crate::ffi::fmi2Status;
use crate::lifecycle::Lifecycle;
use crate::registry::Hooks;
use crate::unit::ModelExchange;

impl Instance {
    /// Runs a Model Exchange call: refused, naming why, on an instance created for
    /// Co-Simulation; otherwise checked against the state table like every call.
    pub fn call_model_exchange(
        &mut self,
        function: Function,
        call: impl FnOnce(&mut Instance) -> CallResult,
    ) -> fmi2Status {
        if !self.model_exchange {
            let declaration = self.declaration();
            let reason = if self.unit.model_exchange().is_some() {
                format!(
                    "this instance of {} was created for Co-Simulation; instantiate it for Model \
                     Exchange to call it",
                    declaration.model_identifier
                )
            } else {
                format!(
                    "{} provides no Model Exchange (Co-Simulation only)",
                    declaration.model_identifier
                )
            };
            return self.fail(function, &Failure(format!("not supported: {reason}")));
        }
        self.call(function, call)
    }

    /// The unit's Model Exchange interface (an instance is created for it only when it has one).
    fn interface(&self) -> CallResult<&'static ModelExchange> {
        self.unit
            .model_exchange()
            .ok_or_else(|| "the unit provides no Model Exchange".into())
    }

    /// The numbers of continuous states and of event indicators.
    pub fn model_exchange_counts(&self) -> CallResult<(usize, usize)> {
        let interface = self.interface()?;
        Ok((interface.states.len(), interface.event_indicators.len()))
    }

    /// Checks that an array of `count` elements matches the unit's `expected` count of `what`.
    fn check_count(count: usize, expected: usize, what: &str) -> CallResult {
        if count == expected {
            Ok(())
        } else {
            Err(format!("{count} {what} given, the unit has {expected}").into())
        }
    }

    /// Runs a Model Exchange call's `body` on the unit's hooks.
    fn continuous<T>(&mut self, body: impl FnOnce(&mut dyn Hooks) -> T) -> CallResult<T> {
        self.with_hooks("the continuous states", self.time, body)
    }

    /// fmi2SetTime: the independent variable (s), finite.
    pub fn set_time(&mut self, time: f64) -> CallResult {
        if !time.is_finite() {
            return Err(format!("time {time} must be finite").into());
        }
        self.time = time;
        self.outputs_current = false;
        Ok(())
    }

    /// fmi2SetContinuousStates: every state finite (a NaN or infinite one is refused naming
    /// its variable), the contact set left as it is until the next event.
    pub fn set_continuous_states(&mut self, states: &[f64]) -> CallResult {
        let interface = self.interface()?;
        Self::check_count(states.len(), interface.states.len(), "continuous states")?;
        for (&value, &(state, _)) in states.iter().zip(&interface.states) {
            if !value.is_finite() {
                let name = &self.declaration().variables[state as usize].name;
                return Err(format!("continuous state {name} = {value} must be finite").into());
            }
        }
        self.continuous(|hooks| hooks.set_continuous_states(states))??;
        self.outputs_current = false;
        Ok(())
    }

    /// fmi2GetContinuousStates.
    pub fn get_continuous_states(&mut self, states: &mut [f64]) -> CallResult {
        let interface = self.interface()?;
        Self::check_count(states.len(), interface.states.len(), "continuous states")?;
        self.continuous(|hooks| hooks.continuous_states(states))
    }

    /// fmi2GetDerivatives: the derivatives for the current states and inputs; one that is not
    /// finite is an error naming its variable.
    pub fn get_derivatives(&mut self, derivatives: &mut [f64]) -> CallResult {
        let interface = self.interface()?;
        Self::check_count(derivatives.len(), interface.states.len(), "derivatives")?;
        self.continuous(|hooks| hooks.derivatives(derivatives))?;
        for (&value, &(_, derivative)) in derivatives.iter().zip(&interface.states) {
            if !value.is_finite() {
                let name = &self.declaration().variables[derivative as usize].name;
                return Err(format!("{name} is {value}: the unit cannot compute it").into());
            }
        }
        Ok(())
    }

    /// fmi2GetEventIndicators.
    pub fn get_event_indicators(&mut self, indicators: &mut [f64]) -> CallResult {
        let interface = self.interface()?;
        Self::check_count(
            indicators.len(),
            interface.event_indicators.len(),
            "event indicators",
        )?;
        self.continuous(|hooks| hooks.event_indicators(indicators))
    }

    /// fmi2GetNominalsOfContinuousStates.
    pub fn get_nominals(&mut self, nominals: &mut [f64]) -> CallResult {
        let interface = self.interface()?;
        Self::check_count(nominals.len(), interface.states.len(), "nominals")?;
        self.continuous(|hooks| hooks.nominals(nominals))
    }

    /// fmi2EnterEventMode.
    pub fn enter_event_mode(&mut self) -> CallResult {
        self.lifecycle = Lifecycle::EventMode;
        Ok(())
    }

    /// fmi2NewDiscreteStates: takes the discrete state the continuous state implies. The
    /// discrete state is a function of the continuous one, so it settles in this one update and
    /// the continuous states never jump: the master needs no further update.
    pub fn new_discrete_states(&mut self) -> CallResult {
        self.continuous(|hooks| hooks.update_discrete_states())?;
        self.outputs_current = false;
        Ok(())
    }

    /// fmi2EnterContinuousTimeMode.
    pub fn enter_continuous_time_mode(&mut self) -> CallResult {
        self.lifecycle = Lifecycle::ContinuousTimeMode;
        Ok(())
    }
}
