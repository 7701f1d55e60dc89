//! The one declaration of a unit's variables. Everything else is derived from it: the
//! value storage and the get/set checks of the generic layer, the modelDescription.xml, the
//! GUID and the documentation page.
//!
//! Value references are the 0-based positions in `ModelVariables`, unique across types. Real,
//! Integer and Boolean values are stored as `f64` (Integer and Boolean values are exact in it);
//! String values (parameters only) are stored beside them, one text per value reference.

use uuid::Uuid;

/// Number of fingers of the planar hand the units are declared for (finger 1 left, 2 right).
pub const FINGERS: usize = 2;

/// Start, stop and step of the DefaultExperiment (s): the paper's 1.6 s move at T_c.
pub const DEFAULT_EXPERIMENT: (f64, f64, f64) = (0.0, 1.6, 0.002);

/// FMI 2.0 base type of a variable.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Kind {
    /// `Real` (`f64`).
    Real,
    /// `Integer` (`i32`).
    Integer,
    /// `Boolean` (`fmi2Boolean`).
    Boolean,
    /// `String` (`fmi2String`); only fixed parameters have this type here.
    String,
}

impl Kind {
    /// The element name in modelDescription.xml and in log lines.
    pub fn name(self) -> &'static str {
        match self {
            Kind::Real => "Real",
            Kind::Integer => "Integer",
            Kind::Boolean => "Boolean",
            Kind::String => "String",
        }
    }
}

/// FMI 2.0 causality; only the ones these units use.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Causality {
    /// A fixed parameter, set before or during initialization, with `initial="exact"`.
    Parameter,
    /// An input, set at communication points.
    Input,
    /// An output, computed by the unit, with `initial="calculated"`.
    Output,
}

impl Causality {
    /// The attribute value in modelDescription.xml.
    pub fn name(self) -> &'static str {
        match self {
            Causality::Parameter => "parameter",
            Causality::Input => "input",
            Causality::Output => "output",
        }
    }
}

/// One scalar variable.
#[derive(Clone, Debug, PartialEq)]
pub struct Variable {
    /// Structured name, e.g. `K[1]` (1-based finger index).
    pub name: String,
    /// Base type.
    pub kind: Kind,
    /// Causality; variability and initial follow from it and the kind (see
    /// [`Variable::variability`], [`Variable::initial`]).
    pub causality: Causality,
    /// SI unit as declared in `UnitDefinitions` (Real only).
    pub unit: Option<&'static str>,
    /// What the variable is, with the paper's equation where it has one.
    pub description: String,
    /// Start value: required for parameters and inputs, absent for calculated outputs (for a
    /// String variable see [`Variable::text_start`]).
    pub start: Option<f64>,
    /// Start value of a String variable.
    pub text_start: Option<String>,
    /// Smallest legal value (Integer only here).
    pub min: Option<f64>,
    /// Largest legal value (Integer only here).
    pub max: Option<f64>,
    /// For outputs: value references of the inputs it depends on directly at a communication
    /// point (direct feedthrough); empty when none.
    pub depends_on: Vec<u32>,
}

impl Variable {
    /// `fixed` for parameters, `continuous` for Real signals, `discrete` for the others.
    pub fn variability(&self) -> &'static str {
        match (self.causality, self.kind) {
            (Causality::Parameter, _) => "fixed",
            (_, Kind::Real) => "continuous",
            _ => "discrete",
        }
    }

    /// The start value as written in modelDescription.xml (`true`, `1`, `0.0025`, a text), if
    /// any.
    pub fn start_text(&self) -> Option<String> {
        if self.kind == Kind::String {
            return self.text_start.clone();
        }
        self.start.map(|start| match self.kind {
            Kind::Boolean => (start != 0.0).to_string(),
            Kind::Integer => (start as i32).to_string(),
            Kind::Real | Kind::String => start.to_string(),
        })
    }

    /// `exact` for parameters, `calculated` for outputs, none for inputs.
    pub fn initial(&self) -> Option<&'static str> {
        match self.causality {
            Causality::Parameter => Some("exact"),
            Causality::Input => None,
            Causality::Output => Some("calculated"),
        }
    }
}

/// Handle of a Real variable: its value reference.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Real(pub u32);
/// Handle of an Integer variable: its value reference.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Integer(pub u32);
/// Handle of a Boolean variable: its value reference.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Boolean(pub u32);
/// Handle of a String variable: its value reference.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Text(pub u32);

/// Handles of one variable per finger, in finger order.
pub type PerFinger<T> = [T; FINGERS];

/// Collects the variables of a unit in declaration order.
#[derive(Debug, Default)]
pub struct Builder {
    variables: Vec<Variable>,
}

impl Builder {
    fn push(&mut self, variable: Variable) -> u32 {
        debug_assert!(
            self.variables.iter().all(|v| v.name != variable.name),
            "duplicate variable {}",
            variable.name
        );
        self.variables.push(variable);
        (self.variables.len() - 1) as u32
    }

    fn real(
        &mut self,
        causality: Causality,
        name: String,
        unit: &'static str,
        description: String,
        start: Option<f64>,
        depends_on: Vec<u32>,
    ) -> Real {
        Real(self.push(Variable {
            name,
            kind: Kind::Real,
            causality,
            unit: Some(unit),
            description,
            start,
            text_start: None,
            min: None,
            max: None,
            depends_on,
        }))
    }

    /// A fixed Real parameter (SI unit, start value).
    pub fn parameter(
        &mut self,
        name: impl Into<String>,
        unit: &'static str,
        description: impl Into<String>,
        start: f64,
    ) -> Real {
        let (name, description) = (name.into(), description.into());
        self.real(
            Causality::Parameter,
            name,
            unit,
            description,
            Some(start),
            Vec::new(),
        )
    }

    /// A fixed Integer parameter with its legal range.
    pub fn integer_parameter(
        &mut self,
        name: impl Into<String>,
        description: impl Into<String>,
        start: i32,
        range: (i32, i32),
    ) -> Integer {
        Integer(self.push(Variable {
            name: name.into(),
            kind: Kind::Integer,
            causality: Causality::Parameter,
            unit: None,
            description: description.into(),
            start: Some(start.into()),
            text_start: None,
            min: Some(range.0.into()),
            max: Some(range.1.into()),
            depends_on: Vec::new(),
        }))
    }

    /// A Real input (SI unit, start value used until the master sets it).
    pub fn input(
        &mut self,
        name: impl Into<String>,
        unit: &'static str,
        description: impl Into<String>,
        start: f64,
    ) -> Real {
        let (name, description) = (name.into(), description.into());
        self.real(
            Causality::Input,
            name,
            unit,
            description,
            Some(start),
            Vec::new(),
        )
    }

    /// A Boolean input.
    pub fn boolean_input(
        &mut self,
        name: impl Into<String>,
        description: impl Into<String>,
        start: bool,
    ) -> Boolean {
        Boolean(self.push(Variable {
            name: name.into(),
            kind: Kind::Boolean,
            causality: Causality::Input,
            unit: None,
            description: description.into(),
            start: Some(if start { 1.0 } else { 0.0 }),
            text_start: None,
            min: None,
            max: None,
            depends_on: Vec::new(),
        }))
    }

    /// A Real output that depends directly on the inputs `depends_on` (value references).
    pub fn output(
        &mut self,
        name: impl Into<String>,
        unit: &'static str,
        description: impl Into<String>,
        depends_on: &[u32],
    ) -> Real {
        let (name, description) = (name.into(), description.into());
        self.real(
            Causality::Output,
            name,
            unit,
            description,
            None,
            depends_on.to_vec(),
        )
    }

    /// A Boolean output without direct feedthrough.
    pub fn boolean_output(
        &mut self,
        name: impl Into<String>,
        description: impl Into<String>,
    ) -> Boolean {
        Boolean(self.push(Variable {
            name: name.into(),
            kind: Kind::Boolean,
            causality: Causality::Output,
            unit: None,
            description: description.into(),
            start: None,
            text_start: None,
            min: None,
            max: None,
            depends_on: Vec::new(),
        }))
    }

    /// An Integer output without direct feedthrough.
    pub fn integer_output(
        &mut self,
        name: impl Into<String>,
        description: impl Into<String>,
    ) -> Integer {
        Integer(self.push(Variable {
            name: name.into(),
            kind: Kind::Integer,
            causality: Causality::Output,
            unit: None,
            description: description.into(),
            start: None,
            text_start: None,
            min: None,
            max: None,
            depends_on: Vec::new(),
        }))
    }

    /// A fixed Boolean parameter.
    pub fn boolean_parameter(
        &mut self,
        name: impl Into<String>,
        description: impl Into<String>,
        start: bool,
    ) -> Boolean {
        Boolean(self.push(Variable {
            name: name.into(),
            kind: Kind::Boolean,
            causality: Causality::Parameter,
            unit: None,
            description: description.into(),
            start: Some(if start { 1.0 } else { 0.0 }),
            text_start: None,
            min: None,
            max: None,
            depends_on: Vec::new(),
        }))
    }

    /// A fixed String parameter.
    pub fn string_parameter(
        &mut self,
        name: impl Into<String>,
        description: impl Into<String>,
        start: impl Into<String>,
    ) -> Text {
        Text(self.push(Variable {
            name: name.into(),
            kind: Kind::String,
            causality: Causality::Parameter,
            unit: None,
            description: description.into(),
            start: None,
            text_start: Some(start.into()),
            min: None,
            max: None,
            depends_on: Vec::new(),
        }))
    }

    /// Declares one variable per finger: `declare(builder, i)` gets the 1-based finger index.
    pub fn per_finger<T>(
        &mut self,
        mut declare: impl FnMut(&mut Builder, usize) -> T,
    ) -> PerFinger<T> {
        std::array::from_fn(|index| declare(self, index + 1))
    }

    /// Value references of every input declared so far.
    pub fn inputs(&self) -> Vec<u32> {
        self.variables
            .iter()
            .enumerate()
            .filter(|(_, v)| v.causality == Causality::Input)
            .map(|(index, _)| index as u32)
            .collect()
    }

    /// Finishes the declaration of unit `model_identifier`.
    pub fn finish(
        self,
        model_identifier: &'static str,
        description: &'static str,
        paper_reference: &'static str,
    ) -> Declaration {
        self.finish_with_content(model_identifier, description, paper_reference, "")
    }

    /// Finishes the declaration of a unit whose behaviour also depends on `content` that is not
    /// a variable (a hand description file), so that the GUID changes with it too.
    pub fn finish_with_content(
        self,
        model_identifier: &'static str,
        description: &'static str,
        paper_reference: &'static str,
        content: &str,
    ) -> Declaration {
        let mut guid_text = self.variables_text(model_identifier);
        if !content.is_empty() {
            guid_text.push_str("\ncontent|");
            guid_text.push_str(content);
        }
        let guid = format!(
            "{{{}}}",
            Uuid::new_v5(&GUID_NAMESPACE, guid_text.as_bytes()).hyphenated()
        );
        Declaration {
            model_identifier,
            description,
            paper_reference,
            variables: self.variables,
            guid,
            capabilities: Capabilities::SIMULATION,
            resources: Vec::new(),
            default_experiment: DEFAULT_EXPERIMENT,
        }
    }
}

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
}

impl Capabilities {
    /// A pure simulation unit: any step size, any number of instances, FMU states.
    pub const SIMULATION: Capabilities = Capabilities {
        variable_step_size: true,
        once_per_process: false,
        fmu_state: true,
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

/// Namespace of the unit GUIDs (UUID v5 of the URL of the FMI standard's GUID attribute text).
const GUID_NAMESPACE: Uuid = Uuid::NAMESPACE_URL;

impl Builder {
    /// Every attribute of every variable, one line each: what the GUID is a hash of.
    fn variables_text(&self, model_identifier: &str) -> String {
        let mut text = format!("urn:softfinger-fmu:{model_identifier}");
        for v in &self.variables {
            text.push_str(&format!(
                "\n{}|{}|{}|{:?}|{:?}|{:?}|{:?}|{:?}|{:?}|{}",
                v.name,
                v.kind.name(),
                v.causality.name(),
                v.unit,
                v.start.map(f64::to_bits),
                v.min,
                v.max,
                v.depends_on,
                v.initial(),
                v.description
            ));
            // Only String variables have a start text: the other units' GUIDs are unchanged.
            if let Some(start) = &v.text_start {
                text.push_str(&format!("|{start:?}"));
            }
        }
        text
    }
}

/// Reads and writes a unit's values by handle; the storage is the instance's value vector and
/// its texts (String values, by value reference).
#[derive(Debug)]
pub struct Values<'a> {
    numbers: &'a mut [f64],
    texts: &'a [String],
}

impl<'a> Values<'a> {
    /// Values over the instance's storage.
    pub fn new(numbers: &'a mut [f64], texts: &'a [String]) -> Values<'a> {
        Values { numbers, texts }
    }

    /// Value of a String variable.
    pub fn text(&self, handle: Text) -> &str {
        &self.texts[handle.0 as usize]
    }

    /// Value of a Real variable.
    pub fn real(&self, handle: Real) -> f64 {
        self.numbers[handle.0 as usize]
    }

    /// Value of an Integer variable.
    pub fn integer(&self, handle: Integer) -> i32 {
        self.numbers[handle.0 as usize] as i32
    }

    /// Value of a Boolean variable.
    pub fn boolean(&self, handle: Boolean) -> bool {
        self.numbers[handle.0 as usize] != 0.0
    }

    /// Writes a Real output.
    pub fn set_real(&mut self, handle: Real, value: f64) {
        self.numbers[handle.0 as usize] = value;
    }

    /// Writes an Integer output.
    pub fn set_integer(&mut self, handle: Integer, value: i32) {
        self.numbers[handle.0 as usize] = value.into();
    }

    /// Writes a Boolean output.
    pub fn set_boolean(&mut self, handle: Boolean, value: bool) {
        self.numbers[handle.0 as usize] = if value { 1.0 } else { 0.0 };
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn value_references_are_positions_and_guid_follows_the_declaration() {
        let mut builder = Builder::default();
        let stiffness = builder.per_finger(|b, i| b.parameter(format!("K[{i}]"), "N/m", "K", 1.0));
        let torque = builder.input("tau[1]", "N.m", "tau", 0.0);
        let output = builder.output("x_o", "m", "x", &[torque.0]);
        assert_eq!(stiffness, [Real(0), Real(1)]);
        assert_eq!((torque, output), (Real(2), Real(3)));
        let declaration = builder.finish("Test", "test", "none");
        assert_eq!(declaration.variable(3).unwrap().depends_on, vec![2]);
        assert!(declaration.start_values()[3].is_nan());

        let mut other = Builder::default();
        other.parameter("K[1]", "N/m", "K", 2.0);
        let changed = other.finish("Test", "test", "none");
        assert_ne!(declaration.guid, changed.guid);
        assert_eq!(declaration.guid.len(), 38);
    }
}
