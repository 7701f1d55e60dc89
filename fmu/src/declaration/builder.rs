//! Declares a unit's variables in order: the fluent [`Builder`] (`builder.real("x_o",
//! "m").describe("Object position").output()`), which returns each variable's typed handle, and
//! the GUID over what was declared.

use std::marker::PhantomData;

use uuid::Uuid;

use super::complete::{Capabilities, Declaration, DEFAULT_EXPERIMENT};
use super::variable::{Boolean, Causality, Integer, Kind, PerFinger, Real, Text, Variable};

/// Namespace of the unit GUIDs (UUID v5 of the URL of the FMI standard's GUID attribute text).
const GUID_NAMESPACE: Uuid = Uuid::NAMESPACE_URL;

/// A finger of the paper's hand in a per-finger declaration: its 0-based `index` into the
/// arrays, shown one-based (`tau[1]`) as the FMI names want.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Finger {
    /// The 0-based index.
    pub index: usize,
}

impl std::fmt::Display for Finger {
    fn fmt(&self, formatter: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(formatter, "{}", self.index + 1)
    }
}

/// Collects the variables of a unit in declaration order.
#[derive(Debug, Default)]
pub struct Builder {
    variables: Vec<Variable>,
}

/// A typed handle: what a declared variable of base type [`Handle::KIND`] is referred to by.
pub trait Handle: Copy {
    /// The FMI 2.0 base type of the variables of this handle.
    const KIND: Kind;
    /// The handle of the variable with value reference `value_reference`.
    fn from_value_reference(value_reference: u32) -> Self;
}

/// `impl Handle` for each handle type and its base type.
macro_rules! handles {
    ($($handle:ident: $kind:expr),*) => {$(
        impl Handle for $handle {
            const KIND: Kind = $kind;
            fn from_value_reference(value_reference: u32) -> Self {
                $handle(value_reference)
            }
        }
    )*};
}

handles!(Real: Kind::Real, Integer: Kind::Integer, Boolean: Kind::Boolean, Text: Kind::String);

/// One variable being declared: [`Builder::real`] and its siblings start it, [`describe`]
/// (and for some types `range` or `depends_on`) add to it, and its causality (`parameter`,
/// `input` or `output`) declares it and returns its handle.
///
/// [`describe`]: VariableBuilder::describe
#[derive(Debug)]
#[must_use = "a variable is only declared by its causality: parameter, input or output"]
pub struct VariableBuilder<'a, H> {
    builder: &'a mut Builder,
    variable: Variable,
    handle: PhantomData<H>,
}

impl<H: Handle> VariableBuilder<'_, H> {
    /// What the variable is, with the paper's equation where it has one.
    pub fn describe(mut self, description: impl Into<String>) -> Self {
        self.variable.description = description.into();
        self
    }

    /// Declares the variable with `causality` and the start value `start`.
    fn declare(mut self, causality: Causality, start: Option<f64>) -> H {
        self.variable.causality = causality;
        self.variable.start = start;
        H::from_value_reference(self.builder.push(self.variable))
    }
}

impl VariableBuilder<'_, Real> {
    /// For an output: the inputs it depends on directly at a communication point (value
    /// references); none by default.
    pub fn depends_on(mut self, inputs: &[u32]) -> Self {
        self.variable.depends_on = inputs.to_vec();
        self
    }

    /// A fixed parameter with this start value (in the variable's unit).
    pub fn parameter(self, start: f64) -> Real {
        self.declare(Causality::Parameter, Some(start))
    }

    /// An input with the start value used until the master sets it (in the variable's unit).
    pub fn input(self, start: f64) -> Real {
        self.declare(Causality::Input, Some(start))
    }

    /// A calculated output.
    pub fn output(self) -> Real {
        self.declare(Causality::Output, None)
    }
}

impl VariableBuilder<'_, Integer> {
    /// The legal values, `min..=max`.
    pub fn range(mut self, min: i32, max: i32) -> Self {
        self.variable.min = Some(min.into());
        self.variable.max = Some(max.into());
        self
    }

    /// A fixed parameter with this start value.
    pub fn parameter(self, start: i32) -> Integer {
        self.declare(Causality::Parameter, Some(start.into()))
    }

    /// A calculated output.
    pub fn output(self) -> Integer {
        self.declare(Causality::Output, None)
    }
}

/// A Boolean as the number it is stored as.
fn stored(value: bool) -> f64 {
    if value {
        1.0
    } else {
        0.0
    }
}

impl VariableBuilder<'_, Boolean> {
    /// A fixed parameter with this start value.
    pub fn parameter(self, start: bool) -> Boolean {
        self.declare(Causality::Parameter, Some(stored(start)))
    }

    /// An input with the start value used until the master sets it.
    pub fn input(self, start: bool) -> Boolean {
        self.declare(Causality::Input, Some(stored(start)))
    }

    /// A calculated output.
    pub fn output(self) -> Boolean {
        self.declare(Causality::Output, None)
    }
}

impl VariableBuilder<'_, Text> {
    /// A fixed parameter with this start text.
    pub fn parameter(mut self, start: impl Into<String>) -> Text {
        self.variable.text_start = Some(start.into());
        self.declare(Causality::Parameter, None)
    }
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

    /// Starts a variable of base type `H` named `name`, without a description yet.
    fn start<H: Handle>(
        &mut self,
        name: String,
        unit: Option<&'static str>,
    ) -> VariableBuilder<'_, H> {
        VariableBuilder {
            builder: self,
            variable: Variable {
                name,
                kind: H::KIND,
                causality: Causality::Parameter,
                unit,
                description: String::new(),
                start: None,
                text_start: None,
                min: None,
                max: None,
                depends_on: Vec::new(),
            },
            handle: PhantomData,
        }
    }

    /// Starts a Real variable in the SI unit `unit` (as declared in `UnitDefinitions`).
    pub fn real(
        &mut self,
        name: impl Into<String>,
        unit: &'static str,
    ) -> VariableBuilder<'_, Real> {
        self.start(name.into(), Some(unit))
    }

    /// Starts an Integer variable.
    pub fn integer(&mut self, name: impl Into<String>) -> VariableBuilder<'_, Integer> {
        self.start(name.into(), None)
    }

    /// Starts a Boolean variable.
    pub fn boolean(&mut self, name: impl Into<String>) -> VariableBuilder<'_, Boolean> {
        self.start(name.into(), None)
    }

    /// Starts a String variable (parameters only).
    pub fn text(&mut self, name: impl Into<String>) -> VariableBuilder<'_, Text> {
        self.start(name.into(), None)
    }

    /// Declares one variable per finger: `declare(builder, finger)` gets the finger.
    pub fn per_finger<T>(
        &mut self,
        mut declare: impl FnMut(&mut Builder, Finger) -> T,
    ) -> PerFinger<T> {
        std::array::from_fn(|index| declare(self, Finger { index }))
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

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn value_references_are_positions_and_guid_follows_the_declaration() {
        let mut builder = Builder::default();
        let stiffness = builder.per_finger(|b, i| {
            b.real(format!("K[{i}]"), "N/m")
                .describe("K")
                .parameter(1.0)
        });
        let torque = builder.real("tau[1]", "N.m").describe("tau").input(0.0);
        let output = builder
            .real("x_o", "m")
            .describe("x")
            .depends_on(&[torque.0])
            .output();
        assert_eq!(stiffness, [Real(0), Real(1)]);
        assert_eq!((torque, output), (Real(2), Real(3)));
        let declaration = builder.finish("Test", "test", "none");
        assert_eq!(declaration.variable(3).unwrap().depends_on, vec![2]);
        assert!(declaration.start_values()[3].is_nan());

        let mut other = Builder::default();
        other.real("K[1]", "N/m").describe("K").parameter(2.0);
        let changed = other.finish("Test", "test", "none");
        assert_ne!(declaration.guid, changed.guid);
        assert_eq!(declaration.guid.len(), 38);
    }
}
