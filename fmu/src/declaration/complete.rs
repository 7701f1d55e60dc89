//! A unit's complete, immutable declaration ([`Declaration`]): the variables in value-reference
//! order, the GUID over them, the capabilities, the resources and the DefaultExperiment.

use super::variable::{Causality, Variable};

/// Start, stop and step of the DefaultExperiment (s): the paper's 1.6 s move at T_c.
pub const DEFAULT_EXPERIMENT: (f64, f64, f64) = (0.0, 1.6, 0.002);

/// A unit's complete, immutable declaration.
#[derive(Clone, Debug, PartialEq)]
pub struct Declaration {
    /// modelIdentifier and modelName, e.g. `SoftFingerHand`.
    pub model_identifier: &'static str,
    /// One-sentence description of the unit.
    pub description: &'static str,
    /// Where the unit is in the paper (sections, equations, figures).
    pub paper_reference: &'static str,
    /// Every variable; the position is the value reference.
    pub variables: Vec<Variable>,
    /// `{…}` GUID: UUID version 5 of the declaration, so it changes whenever the interface does.
    pub guid: String,
    /// What the generic layer and the modelDescription.xml promise for this unit.
    pub capabilities: Capabilities,
    /// Files the FMU carries in resources/: (file name, contents).
    pub resources: Vec<(&'static str, &'static str)>,
    /// DefaultExperiment (start time, stop time, step size) (s).
    pub default_experiment: (f64, f64, f64),
}

/// The Co-Simulation capability flags that differ between units.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Capabilities {
    /// `canHandleVariableCommunicationStepSize`.
    pub variable_step_size: bool,
    /// `canBeInstantiatedOnlyOncePerProcess`: the generic layer refuses a second live instance.
    pub once_per_process: bool,
    /// `canGetAndSetFMUstate` and `canSerializeFMUstate`: without them the FMU state functions
    /// answer fmi2Error.
    pub fmu_state: bool,
    /// `providesDirectionalDerivative(s)` of the Co-Simulation interface: the unit's
    /// [`crate::unit::Unit::partial_derivative`] answers every output / known pair the
    /// ModelStructure declares at a communication point.
    pub directional_derivatives: bool,
}

impl Capabilities {
    /// A pure simulation unit: any step size, any number of instances, FMU states.
    pub const SIMULATION: Capabilities = Capabilities {
        variable_step_size: true,
        once_per_process: false,
        fmu_state: true,
        directional_derivatives: false,
    };
}

impl Declaration {
    /// The variable with value reference `value_reference`.
    pub fn variable(&self, value_reference: u32) -> Option<&Variable> {
        self.variables.get(value_reference as usize)
    }

    /// Value references of the parameters.
    pub fn parameters(&self) -> impl Iterator<Item = usize> + '_ {
        self.variables
            .iter()
            .enumerate()
            .filter(|(_, v)| v.causality == Causality::Parameter)
            .map(|(index, _)| index)
    }

    /// Start values of every variable, NaN for the calculated outputs and the String variables.
    pub fn start_values(&self) -> Vec<f64> {
        self.variables
            .iter()
            .map(|v| v.start.unwrap_or(f64::NAN))
            .collect()
    }

    /// Start texts of every variable, empty for all but the String variables.
    pub fn start_texts(&self) -> Vec<String> {
        self.variables
            .iter()
            .map(|v| v.text_start.clone().unwrap_or_default())
            .collect()
    }

    /// With the file `name` in the FMU's resources/ directory.
    pub fn with_resource(mut self, name: &'static str, contents: &'static str) -> Declaration {
        self.resources.push((name, contents));
        self
    }

    /// With this DefaultExperiment (start time, stop time, step size) (s) instead of the
    /// paper's case.
    pub fn with_default_experiment(mut self, experiment: (f64, f64, f64)) -> Declaration {
        self.default_experiment = experiment;
        self
    }

    /// With these capabilities instead of [`Capabilities::SIMULATION`].
    pub fn with_capabilities(mut self, capabilities: Capabilities) -> Declaration {
        self.capabilities = capabilities;
        self
    }
}
