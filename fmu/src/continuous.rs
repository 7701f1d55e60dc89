//! A unit's continuous-time view behind a type-erased interface, for Model Exchange: the model
//! and state of one instance lent to the generic layer ([`ContinuousModel`]), calling the unit's
//! Model Exchange hooks ([`crate::unit::Unit::model_exchange`] and the ones after it).

use crate::declaration::Values;
use crate::unit::Unit;

/// The continuous states, derivatives and event indicators of one instance's model.
pub trait ContinuousModel {
    /// Writes the continuous states.
    fn states(&self, states: &mut [f64]);
    /// Overwrites the continuous states (finite, checked by the caller); an error names a
    /// state the unit cannot take.
    fn set_states(&mut self, states: &[f64]) -> Result<(), String>;
    /// Writes the derivatives for the inputs in `values` and `texts`.
    fn derivatives(&mut self, values: &mut [f64], texts: &[String], derivatives: &mut [f64]);
    /// Writes the event indicators.
    fn event_indicators(&mut self, indicators: &mut [f64]);
    /// Writes the nominal magnitudes of the continuous states.
    fn nominals(&self, nominals: &mut [f64]);
    /// At an event: takes the discrete state the continuous state implies.
    fn update_discrete_states(&mut self);
}

/// The continuous view of unit `U`'s model and state.
pub(crate) struct Continuous<'a, U: Unit> {
    pub(crate) variables: &'a U::Variables,
    pub(crate) model: &'a U::Model,
    pub(crate) data: &'a mut U::Data,
}

impl<U: Unit> ContinuousModel for Continuous<'_, U> {
    fn states(&self, states: &mut [f64]) {
        U::continuous_states(self.model, self.data, states);
    }

    fn set_states(&mut self, states: &[f64]) -> Result<(), String> {
        U::set_continuous_states(self.model, self.data, states)
    }

    fn derivatives(&mut self, values: &mut [f64], texts: &[String], derivatives: &mut [f64]) {
        U::derivatives(
            self.variables,
            self.model,
            self.data,
            &Values::new(values, texts),
            derivatives,
        );
    }

    fn event_indicators(&mut self, indicators: &mut [f64]) {
        U::event_indicators(self.model, self.data, indicators);
    }

    fn nominals(&self, nominals: &mut [f64]) {
        U::nominals(self.model, nominals);
    }

    fn update_discrete_states(&mut self) {
        U::update_discrete_states(self.model, self.data);
    }
}
