//! modelDescription.xml generated from a unit's declaration, with quick-xml's writer (the
//! output is checked against the official FMI 2.0 XSD in the tests).

use quick_xml::events::{BytesDecl, Event};
use quick_xml::Writer;

pub use crate::declaration::DEFAULT_EXPERIMENT;
use crate::declaration::{Causality, Declaration};
use crate::log_categories::LOG_CATEGORIES;
use crate::unit::ModelExchange;

/// The generationTool attribute.
pub(crate) const GENERATOR: &str = concat!("softfinger-fmu ", env!("CARGO_PKG_VERSION"));

/// A capability flag as written in modelDescription.xml.
pub(crate) fn flag(value: bool) -> &'static str {
    if value {
        "true"
    } else {
        "false"
    }
}

/// An SI unit and its exponents of the base units (kg, m, s, rad).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct UnitDefinition {
    /// Name as used in the variables' `unit` attribute.
    pub name: &'static str,
    /// Exponent of kg.
    pub kilogram: i32,
    /// Exponent of m.
    pub metre: i32,
    /// Exponent of s.
    pub second: i32,
    /// Exponent of rad.
    pub radian: i32,
}

const fn unit(
    name: &'static str,
    kilogram: i32,
    metre: i32,
    second: i32,
    radian: i32,
) -> UnitDefinition {
    UnitDefinition {
        name,
        kilogram,
        metre,
        second,
        radian,
    }
}

/// Every unit a variable may use.
pub const UNIT_DEFINITIONS: [UnitDefinition; 17] = [
    unit("1", 0, 0, 0, 0),
    unit("m", 0, 1, 0, 0),
    unit("m/s", 0, 1, -1, 0),
    unit("m/s2", 0, 1, -2, 0),
    unit("rad", 0, 0, 0, 1),
    unit("rad/s", 0, 0, -1, 1),
    unit("rad/s2", 0, 0, -2, 1),
    unit("N", 1, 1, -2, 0),
    unit("N/m", 1, 0, -2, 0),
    unit("N.s/m", 1, 0, -1, 0),
    unit("N.m", 1, 2, -2, 0),
    unit("kg", 1, 0, 0, 0),
    unit("kg.m2", 1, 2, 0, 0),
    unit("m/rad", 0, 1, 0, -1),
    unit("s", 0, 0, 1, 0),
    unit("1/s", 0, 0, -1, 0),
    unit("1/s2", 0, 0, -2, 0),
];

/// The definitions of the units `declaration` uses, in table order.
pub fn used_units(declaration: &Declaration) -> Vec<UnitDefinition> {
    UNIT_DEFINITIONS
        .iter()
        .filter(|definition| {
            declaration
                .variables
                .iter()
                .any(|v| v.unit == Some(definition.name))
        })
        .copied()
        .collect()
}

pub(crate) fn number(value: f64) -> String {
    format!("{value}")
}

/// `value_references` plus `offset`, ascending, without repeats, separated by spaces: FMI 2.0
/// lists 1-based ModelVariables positions (offset 1), FMI 3.0 value references (offset 0).
pub(crate) fn listed(value_references: &[u32], offset: u32) -> String {
    let mut sorted = value_references.to_vec();
    sorted.sort_unstable();
    sorted.dedup();
    sorted
        .iter()
        .map(|vr| (vr + offset).to_string())
        .collect::<Vec<_>>()
        .join(" ")
}

/// 1-based ModelVariables positions of `value_references`, ascending.
fn indices(value_references: &[u32]) -> String {
    listed(value_references, 1)
}

/// An output and what it depends on, for ModelStructure.
pub(crate) struct OutputDependencies {
    /// The output's value reference.
    pub value_reference: u32,
    /// The inputs it depends on directly at a communication point.
    pub feedthrough: Vec<u32>,
    /// What its initial value depends on: the parameters and the direct feedthrough.
    pub initial: Vec<u32>,
}

/// Every output of `declaration` in declaration order with its dependencies. With Model
/// Exchange the continuous states are knowns too: every output may depend on any of them (a
/// superset of the exact dependencies), besides its direct feedthrough of inputs.
pub(crate) fn output_dependencies(
    declaration: &Declaration,
    model_exchange: Option<&ModelExchange>,
) -> Vec<OutputDependencies> {
    let parameters: Vec<u32> = declaration.parameters().map(|index| index as u32).collect();
    let states = state_references(model_exchange);
    declaration
        .variables
        .iter()
        .enumerate()
        .filter(|(_, v)| v.causality == Causality::Output)
        .map(|(index, variable)| OutputDependencies {
            value_reference: index as u32,
            feedthrough: [states.as_slice(), &variable.depends_on].concat(),
            initial: [parameters.as_slice(), &variable.depends_on].concat(),
        })
        .collect()
}

/// Value references of the continuous states (none without Model Exchange).
pub(crate) fn state_references(model_exchange: Option<&ModelExchange>) -> Vec<u32> {
    model_exchange.map_or_else(Vec::new, |interface| {
        interface.states.iter().map(|&(state, _)| state).collect()
    })
}

/// The state whose derivative the variable `value_reference` is, if any.
pub(crate) fn state_of_derivative(
    model_exchange: Option<&ModelExchange>,
    value_reference: u32,
) -> Option<u32> {
    model_exchange?
        .states
        .iter()
        .find(|&&(_, derivative)| derivative == value_reference)
        .map(|&(state, _)| state)
}

/// `<UnitDefinitions>` with `definitions` (the same element in FMI 2.0 and FMI 3.0).
pub(crate) fn write_unit_definitions(
    w: &mut Writer<Vec<u8>>,
    definitions: &[UnitDefinition],
) -> std::io::Result<()> {
    w.create_element("UnitDefinitions")
        .write_inner_content(|w| {
            for definition in definitions {
                let element = w
                    .create_element("Unit")
                    .with_attribute(("name", definition.name));
                let exponents = [
                    ("kg", definition.kilogram),
                    ("m", definition.metre),
                    ("s", definition.second),
                    ("rad", definition.radian),
                ];
                let used: Vec<(&str, String)> = exponents
                    .iter()
                    .filter(|(_, exponent)| *exponent != 0)
                    .map(|(name, exponent)| (*name, exponent.to_string()))
                    .collect();
                if used.is_empty() {
                    element.write_empty()?;
                } else {
                    element.write_inner_content(|w| {
                        w.create_element("BaseUnit")
                            .with_attributes(
                                used.iter().map(|(name, value)| (*name, value.as_str())),
                            )
                            .write_empty()?;
                        Ok(())
                    })?;
                }
            }
            Ok(())
        })?;
    Ok(())
}

/// `<LogCategories>` and `<DefaultExperiment>`, the same in FMI 2.0 and FMI 3.0 but for the
/// status names in the descriptions (`prefix`: `fmi2` or `fmi3`).
pub(crate) fn write_log_categories_and_experiment(
    w: &mut Writer<Vec<u8>>,
    declaration: &Declaration,
    prefix: &str,
) -> std::io::Result<()> {
    w.create_element("LogCategories").write_inner_content(|w| {
        for (name, description) in LOG_CATEGORIES {
            let description = description.replace("fmi2", prefix);
            w.create_element("Category")
                .with_attributes([("name", name), ("description", description.as_str())])
                .write_empty()?;
        }
        Ok(())
    })?;
    let (start, stop, step) = declaration.default_experiment;
    w.create_element("DefaultExperiment")
        .with_attributes([
            ("startTime", number(start).as_str()),
            ("stopTime", number(stop).as_str()),
            ("stepSize", number(step).as_str()),
        ])
        .write_empty()?;
    Ok(())
}

/// An FMI 2.0 `<Unknown>` of the output `value_reference` with its `dependencies`.
fn write_unknown(
    w: &mut Writer<Vec<u8>>,
    value_reference: u32,
    dependencies: &[u32],
) -> std::io::Result<()> {
    let index = (value_reference + 1).to_string();
    w.create_element("Unknown")
        .with_attributes([
            ("index", index.as_str()),
            ("dependencies", indices(dependencies).as_str()),
        ])
        .write_empty()?;
    Ok(())
}

/// `<ModelExchange>`: the unit integrated by the importer's solver (FMI 2.0 §3.3).
fn write_model_exchange(
    w: &mut Writer<Vec<u8>>,
    declaration: &Declaration,
    interface: &ModelExchange,
) -> std::io::Result<()> {
    let capabilities = declaration.capabilities;
    w.create_element("ModelExchange")
        .with_attributes([
            ("modelIdentifier", declaration.model_identifier),
            ("needsExecutionTool", "false"),
            ("completedIntegratorStepNotNeeded", "true"),
            (
                "canBeInstantiatedOnlyOncePerProcess",
                flag(capabilities.once_per_process),
            ),
            ("canNotUseMemoryManagementFunctions", "true"),
            ("canGetAndSetFMUstate", flag(capabilities.fmu_state)),
            ("canSerializeFMUstate", flag(capabilities.fmu_state)),
            (
                "providesDirectionalDerivative",
                flag(interface.directional_derivatives),
            ),
        ])
        .write_empty()?;
    Ok(())
}

fn write(
    declaration: &Declaration,
    model_exchange: Option<&ModelExchange>,
    writer: &mut Writer<Vec<u8>>,
) -> std::io::Result<()> {
    let identifier = declaration.model_identifier;
    let capabilities = declaration.capabilities;
    let event_indicators = model_exchange.map_or(0, |interface| interface.event_indicators.len());
    writer
        .create_element("fmiModelDescription")
        .with_attributes([
            ("fmiVersion", "2.0"),
            ("modelName", identifier),
            ("guid", declaration.guid.as_str()),
            ("description", declaration.description),
            ("version", env!("CARGO_PKG_VERSION")),
            ("generationTool", GENERATOR),
            ("variableNamingConvention", "structured"),
            ("numberOfEventIndicators", &event_indicators.to_string()),
        ])
        .write_inner_content(|w| {
            if let Some(interface) = model_exchange {
                write_model_exchange(w, declaration, interface)?;
            }
            w.create_element("CoSimulation")
                .with_attributes([
                    ("modelIdentifier", identifier),
                    ("needsExecutionTool", "false"),
                    (
                        "canHandleVariableCommunicationStepSize",
                        flag(capabilities.variable_step_size),
                    ),
                    ("canInterpolateInputs", "false"),
                    ("maxOutputDerivativeOrder", "0"),
                    ("canRunAsynchronuously", "false"),
                    (
                        "canBeInstantiatedOnlyOncePerProcess",
                        flag(capabilities.once_per_process),
                    ),
                    ("canNotUseMemoryManagementFunctions", "true"),
                    ("canGetAndSetFMUstate", flag(capabilities.fmu_state)),
                    ("canSerializeFMUstate", flag(capabilities.fmu_state)),
                    (
                        "providesDirectionalDerivative",
                        flag(capabilities.directional_derivatives),
                    ),
                ])
                .write_empty()?;
            write_unit_definitions(w, &used_units(declaration))?;
            write_log_categories_and_experiment(w, declaration, "fmi2")?;
            w.create_element("ModelVariables")
                .write_inner_content(|w| {
                    for (index, variable) in declaration.variables.iter().enumerate() {
                        w.write_event(Event::Comment(quick_xml::events::BytesText::new(
                            &format!(" index {} ", index + 1),
                        )))?;
                        let value_reference = index.to_string();
                        let mut attributes = vec![
                            ("name", variable.name.clone()),
                            ("valueReference", value_reference),
                            ("description", variable.description.clone()),
                            ("causality", variable.causality.name().to_owned()),
                            ("variability", variable.variability().to_owned()),
                        ];
                        if let Some(initial) = variable.initial() {
                            attributes.push(("initial", initial.to_owned()));
                        }
                        w.create_element("ScalarVariable")
                            .with_attributes(attributes.iter().map(|(k, v)| (*k, v.as_str())))
                            .write_inner_content(|w| {
                                let mut type_attributes: Vec<(&str, String)> = Vec::new();
                                if let Some(unit) = variable.unit {
                                    type_attributes.push(("unit", unit.to_owned()));
                                }
                                if let Some(start) = variable.start_text() {
                                    type_attributes.push(("start", start));
                                }
                                if let Some(min) = variable.min {
                                    type_attributes.push(("min", number(min)));
                                }
                                if let Some(max) = variable.max {
                                    type_attributes.push(("max", number(max)));
                                }
                                if let Some(state) =
                                    state_of_derivative(model_exchange, index as u32)
                                {
                                    type_attributes.push(("derivative", (state + 1).to_string()));
                                }
                                w.create_element(variable.kind.name())
                                    .with_attributes(
                                        type_attributes.iter().map(|(k, v)| (*k, v.as_str())),
                                    )
                                    .write_empty()?;
                                Ok(())
                            })?;
                    }
                    Ok(())
                })?;
            w.create_element("ModelStructure")
                .write_inner_content(|w| {
                    let outputs = output_dependencies(declaration, model_exchange);
                    w.create_element("Outputs").write_inner_content(|w| {
                        for output in &outputs {
                            write_unknown(w, output.value_reference, &output.feedthrough)?;
                        }
                        Ok(())
                    })?;
                    if let Some(interface) = model_exchange {
                        let states = state_references(model_exchange);
                        w.create_element("Derivatives").write_inner_content(|w| {
                            for &(_, derivative) in &interface.states {
                                let inputs = &declaration.variables[derivative as usize].depends_on;
                                write_unknown(
                                    w,
                                    derivative,
                                    &[states.as_slice(), inputs].concat(),
                                )?;
                            }
                            Ok(())
                        })?;
                    }
                    w.create_element("InitialUnknowns")
                        .write_inner_content(|w| {
                            for output in &outputs {
                                write_unknown(w, output.value_reference, &output.initial)?;
                            }
                            Ok(())
                        })?;
                    Ok(())
                })?;
            Ok(())
        })?;
    Ok(())
}

/// The modelDescription.xml of a unit: Co-Simulation, and Model Exchange as well when the unit
/// has that interface (one FMU holding both).
pub fn generate(declaration: &Declaration, model_exchange: Option<&ModelExchange>) -> String {
    render(|writer| write(declaration, model_exchange, writer))
}

/// The document `write` makes, indented by two spaces, with a final newline.
pub(crate) fn render(write: impl FnOnce(&mut Writer<Vec<u8>>) -> std::io::Result<()>) -> String {
    let mut writer = Writer::new_with_indent(Vec::new(), b' ', 2);
    // Writing into a Vec cannot fail.
    writer
        .write_event(Event::Decl(BytesDecl::new("1.0", Some("UTF-8"), None)))
        .and_then(|()| write(&mut writer))
        .expect("writing XML into memory");
    let mut text = String::from_utf8(writer.into_inner()).expect("quick-xml writes UTF-8");
    text.push('\n');
    text
}
