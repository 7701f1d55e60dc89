//! The one declaration of a unit's variables. Everything else is derived from it: the
//! value storage and the get/set checks of the generic layer, the modelDescription.xml, the
//! GUID and the documentation page.
//!
//! Value references are the 0-based positions in `ModelVariables`, unique across types, and
//! every value is stored as an `f64` (Integer and Boolean values are exact in it).

use uuid::Uuid;

/// Number of fingers of the planar hand the units are declared for (finger 1 left, 2 right).
pub const FINGERS: usize = 2;

/// FMI 2.0 base type of a variable.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Kind {
    /// `Real` (`f64`).
    Real,
    /// `Integer` (`i32`).
    Integer,
    /// `Boolean` (`fmi2Boolean`).
    Boolean,
}

impl Kind {
    /// The element name in modelDescription.xml and in log lines.
    pub fn name(self) -> &'static str {
        match self {
            Kind::Real => "Real",
            Kind::Integer => "Integer",
            Kind::Boolean => "Boolean",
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
    /// Start value: required for parameters and inputs, absent for calculated outputs.
    pub start: Option<f64>,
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

    /// The start value as written in modelDescription.xml (`true`, `1`, `0.0025`), if any.
    pub fn start_text(&self) -> Option<String> {
        self.start.map(|start| match self.kind {
            Kind::Boolean => (start != 0.0).to_string(),
            Kind::Integer => (start as i32).to_string(),
            Kind::Real => start.to_string(),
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

    /// Start values of every variable, NaN for the calculated outputs.
    pub fn start_values(&self) -> Vec<f64> {
        self.variables
            .iter()
            .map(|v| v.start.unwrap_or(f64::NAN))
            .collect()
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
        }
        text
    }
}

/// Reads and writes a unit's values by handle; the storage is the instance's value vector.
#[derive(Debug)]
pub struct Values<'a>(pub &'a mut [f64]);

impl Values<'_> {
    /// Value of a Real variable.
    pub fn real(&self, handle: Real) -> f64 {
        self.0[handle.0 as usize]
    }

    /// Value of an Integer variable.
    pub fn integer(&self, handle: Integer) -> i32 {
        self.0[handle.0 as usize] as i32
    }

    /// Value of a Boolean variable.
    pub fn boolean(&self, handle: Boolean) -> bool {
        self.0[handle.0 as usize] != 0.0
    }

    /// Writes a Real output.
    pub fn set_real(&mut self, handle: Real, value: f64) {
        self.0[handle.0 as usize] = value;
    }

    /// Writes a Boolean output.
    pub fn set_boolean(&mut self, handle: Boolean, value: bool) {
        self.0[handle.0 as usize] = if value { 1.0 } else { 0.0 };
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
