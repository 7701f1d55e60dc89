//! Directional derivatives of an instance (FMI 2.0 §2.1.9, FMI 3.0 §2.2.11), in both
//! interfaces: `sensitivity` = J `seed`, J the exact partial derivatives of Real outputs with
//! respect to continuous states and Real inputs at the current state, inputs and time. The
//! ModelStructure (the same lists the modelDescription.xml writes) says which knowns there are
//! and which pairs are not identically zero; the unit answers J `seed` in one forward-mode
//! evaluation ([`crate::unit::Unit::directional_derivative`]) or those pairs from its own
//! equations ([`crate::unit::Unit::partial_derivative`]).

use super::{CallResult, Instance};
use crate::declaration::{Causality, Kind};
use crate::lifecycle::Lifecycle;
use crate::model_description::{output_dependencies, OutputDependencies};
use crate::unit::Seed;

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
    /// outputs (state derivatives among them), the knowns the continuous states and Real inputs
    /// that the ModelStructure lists among the outputs' dependencies; the unit answers the pairs
    /// it declares, and a pair it does not is identically zero. In Initialization Mode
    /// the unknowns would be the initial unknowns, whose derivatives with respect to the
    /// parameters are not provided.
    pub fn get_directional_derivative(
        &mut self,
        unknowns: &[u32],
        knowns: &[u32],
        seed: &[f64],
        sensitivity: &mut [f64],
    ) -> CallResult {
        self.check_derivatives_provided()?;
        let dependencies = output_dependencies(self.declaration(), self.unit.model_exchange());
        self.check_references(unknowns, knowns, seed)?;
        self.check_unknowns(unknowns)?;
        self.check_knowns(&dependencies, knowns)?;
        let declaration = self.declaration();
        let declared = |unknown: u32| {
            dependencies
                .iter()
                .find(|output| output.value_reference == unknown)
                .map_or(&[][..], |output| output.feedthrough.as_slice())
        };
        let name = |reference: u32| &declaration.variables[reference as usize].name;
        self.with_hooks("the partial derivatives", self.time, |hooks| {
            let request = Seed {
                unknowns,
                knowns,
                direction: seed,
            };
            if hooks.directional_derivative(request, sensitivity).is_some() {
                return Ok(());
            }
            for (value, &unknown) in sensitivity.iter_mut().zip(unknowns) {
                let mut sum = 0.0;
                for (&known, &direction) in knowns.iter().zip(seed) {
                    // A known the unknown's dependencies do not list: identically zero, as the
                    // ModelStructure declares (FMI 2.0 §2.2.8, FMI 3.0 `dependencies`).
                    if !declared(unknown).contains(&known) {
                        continue;
                    }
                    let partial = hooks.partial_derivative(unknown, known).ok_or_else(|| {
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
        })?
    }

    /// The interface provides directional derivatives, and not in Initialization Mode.
    fn check_derivatives_provided(&self) -> CallResult {
        if !self.provides_directional_derivatives() {
            let interface = if self.model_exchange {
                "Model Exchange"
            } else {
                "Co-Simulation"
            };
            return Err(format!(
                "not supported: {} provides no directional derivatives in {interface} \
                 (providesDirectionalDerivative is false)",
                self.declaration().model_identifier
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
        Ok(())
    }

    /// Every value reference exists and every seed is finite.
    fn check_references(&self, unknowns: &[u32], knowns: &[u32], seed: &[f64]) -> CallResult {
        let declaration = self.declaration();
        for &reference in unknowns.iter().chain(knowns) {
            if declaration.variable(reference).is_none() {
                return Err(format!("unknown value reference {reference}").into());
            }
        }
        for (&known, &value) in knowns.iter().zip(seed) {
            if !value.is_finite() {
                let name = &declaration.variables[known as usize].name;
                return Err(format!("the seed {value} of {name} must be finite").into());
            }
        }
        Ok(())
    }

    /// Every unknown is a Real output.
    fn check_unknowns(&self, unknowns: &[u32]) -> CallResult {
        for &unknown in unknowns {
            let variable = &self.declaration().variables[unknown as usize];
            if variable.causality != Causality::Output || variable.kind != Kind::Real {
                return Err(format!(
                    "{} is not a Real output: the unknowns are the Real outputs",
                    variable.name
                )
                .into());
            }
        }
        Ok(())
    }

    /// Every known is a Real variable some output's dependencies list (the states and the Real
    /// inputs with direct feedthrough).
    fn check_knowns(&self, dependencies: &[OutputDependencies], knowns: &[u32]) -> CallResult {
        let declaration = self.declaration();
        let name = |reference: u32| declaration.variables[reference as usize].name.as_str();
        let mut all_knowns: Vec<u32> = dependencies
            .iter()
            .flat_map(|output| output.feedthrough.iter().copied())
            .filter(|&reference| declaration.variables[reference as usize].kind == Kind::Real)
            .collect();
        all_knowns.sort_unstable();
        all_knowns.dedup();
        match knowns.iter().find(|known| !all_knowns.contains(known)) {
            Some(&known) => {
                let listed: Vec<&str> = all_knowns
                    .iter()
                    .map(|&reference| name(reference))
                    .collect();
                Err(format!(
                    "{} is not a known: the knowns are the Real variables the ModelStructure \
                     lists among the outputs' dependencies ([{}])",
                    name(known),
                    listed.join(", ")
                )
                .into())
            }
            None => Ok(()),
        }
    }
}
