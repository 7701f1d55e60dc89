//! One scalar variable of a unit: its FMI 2.0 type and causality, its attributes as the
//! modelDescription.xml writes them, and the typed handles (value references) units keep.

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
