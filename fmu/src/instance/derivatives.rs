//! Directional derivatives of an instance (FMI 2.0 §2.1.9, FMI 3.0 §2.2.11), in both
//! interfaces: `sensitivity` = J `seed`, J the exact partial derivatives of Real outputs with
//! respect to continuous states and Real inputs at the current state, inputs and time. The
//! pairs a master may ask are the ones the ModelStructure declares (the same list the
//! modelDescription.xml writes); the unit answers each from its own equations
//! ([`crate::unit::Unit::partial_derivative`]).

use super::{CallResult, Instance};
use crate::declaration::{Causality, Kind};
use crate::lifecycle::Lifecycle;
use crate::model_description::output_dependencies;

impl Instance {
    /// Whether the interface this instance was created for provides directional derivatives.
    fn provides_directional_derivatives(&self) -> bool {
        if self.model_exchange {
            self.unit
                .model_exchange()
                .is_some_and(|interface| interface.directional_derivatives)
        } else {
            self.declaration().capabilities.directional_derivatives
        }
    }

    /// fmi2GetDirectionalDerivative (fmi3GetDirectionalDerivative): the unknowns are Real
    /// outputs (state derivatives among them), the knowns continuous states or Real inputs,
    /// each pair among the dependencies the ModelStructure declares. In Initialization Mode
    /// the unknowns would be the initial unknowns, whose derivatives with respect to the
    /// parameters are not provided.
    pub fn get_directional_derivative(
        &mut self,
        unknowns: &[u32],
        knowns: &[u32],
        seed: &[f64],
        sensitivity: &mut [f64],
    ) -> CallResult {
        let declaration = self.declaration();
        if !self.provides_directional_derivatives() {
            let interface = if self.model_exchange {
                "Model Exchange"
            } else {
                "Co-Simulation"
            };
            return Err(format!(
                "not supported: {} provides no directional derivatives in {interface} \
                 (providesDirectionalDerivative is false)",
                declaration.model_identifier
            )
            .into());
        }
        if self.lifecycle == Lifecycle::InitializationMode {
            return Err(
                "not supported in Initialization Mode, where the unknowns are the \
                        initial unknowns: the partial derivatives are provided after \
                        initialization"
                    .into(),
            );
        }
        if !self.state.is_prepared() {
            return Err(
                "the partial derivatives are not available: the unit was not initialized".into(),
            );
        }
        let name = |reference: u32| &declaration.variables[reference as usize].name;
        for &reference in unknowns.iter().chain(knowns) {
            if declaration.variable(reference).is_none() {
                return Err(format!("unknown value reference {reference}").into());
            }
        }
        for (&known, &value) in knowns.iter().zip(seed) {
            if !value.is_finite() {
                return Err(format!("the seed {value} of {} must be finite", name(known)).into());
            }
        }
        let dependencies = output_dependencies(declaration, self.unit.model_exchange());
        for &unknown in unknowns {
            let variable = &declaration.variables[unknown as usize];
            if variable.causality != Causality::Output || variable.kind != Kind::Real {
                return Err(format!(
                    "{} is not a Real output: the unknowns are the Real outputs",
                    variable.name
                )
                .into());
            }
            let declared = dependencies
                .iter()
                .find(|output| output.value_reference == unknown)
                .map_or(&[][..], |output| output.feedthrough.as_slice());
            for &known in knowns {
                if !(declared.contains(&known)
                    && declaration.variables[known as usize].kind == Kind::Real)
                {
                    let listed: Vec<&str> = declared
                        .iter()
                        .filter(|&&reference| {
                            declaration.variables[reference as usize].kind == Kind::Real
                        })
                        .map(|&reference| name(reference).as_str())
                        .collect();
                    return Err(format!(
                        "d {} / d {} is not declared: the ModelStructure lists {} as depending \
                         on the Real knowns [{}]",
                        variable.name,
                        name(known),
                        variable.name,
                        listed.join(", ")
                    )
                    .into());
                }
            }
        }
        let time = self.time - self.start_time;
        for (value, &unknown) in sensitivity.iter_mut().zip(unknowns) {
            let mut sum = 0.0;
            for (&known, &direction) in knowns.iter().zip(seed) {
                let partial = self
                    .state
                    .partial_derivative(&mut self.values, &self.texts, time, unknown, known)
                    .ok_or_else(|| {
                        format!(
                            "d {} / d {} is not provided by the unit",
                            name(unknown),
                            name(known)
                        )
                    })?;
                sum += partial * direction;
            }
            *value = sum;
        }
        Ok(())
    }
}
