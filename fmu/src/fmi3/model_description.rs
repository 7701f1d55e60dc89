//! The FMI 3.0 modelDescription.xml of a unit, from the same declaration as the FMI 2.0 one
//! (checked against the FMI 3.0 XSD in the tests). The differences from FMI 2.0: the
//! instantiationToken is the unit's GUID, variables are typed elements (`<Float64>`, `<Int32>`,
//! `<Boolean>`, `<String>` with a `<Start>` child; a Float64's unit is that of its declared
//! type, one `<Float64Type>` per unit), the independent variable `time` is declared
//! (value reference [`time_reference`]), and ModelStructure names value references. Per-finger
//! quantities stay scalars named `K[1]`, `K[2]` as in FMI 2.0, so that the two standards share
//! names and value references. A unit with Model Exchange also gets `<ModelExchange>`, the
//! `derivative` value references, `<ContinuousStateDerivative>` and `<EventIndicator>`.

use quick_xml::Writer;

use super::time_reference;
use crate::declaration::{Declaration, Kind, Variable};
use crate::model_description::{
    flag, listed, number, output_dependencies, render, state_of_derivative, state_references,
    write_log_categories_and_experiment, write_unit_definitions, GENERATOR, UNIT_DEFINITIONS,
};
use crate::unit::ModelExchange;

/// The element name of a variable's type.
fn element_name(kind: Kind) -> &'static str {
    match kind {
        Kind::Real => "Float64",
        Kind::Integer => "Int32",
        Kind::Boolean => "Boolean",
        Kind::String => "String",
    }
}

fn write_variable(
    w: &mut Writer<Vec<u8>>,
    value_reference: usize,
    variable: &Variable,
    model_exchange: Option<&ModelExchange>,
) -> std::io::Result<()> {
    let mut attributes = vec![
        ("name", variable.name.clone()),
        ("valueReference", value_reference.to_string()),
        ("description", variable.description.clone()),
        ("causality", variable.causality.name().to_owned()),
        ("variability", variable.variability().to_owned()),
    ];
    if let Some(initial) = variable.initial() {
        attributes.push(("initial", initial.to_owned()));
    }
    if let Some(unit) = variable.unit {
        attributes.push(("declaredType", unit.to_owned()));
    }
    if let Some(min) = variable.min {
        attributes.push(("min", number(min)));
    }
    if let Some(max) = variable.max {
        attributes.push(("max", number(max)));
    }
    if let Some(state) = state_of_derivative(model_exchange, value_reference as u32) {
        attributes.push(("derivative", state.to_string()));
    }
    let start = variable.start_text();
    // A String's start value is a child element; the others' an attribute.
    if variable.kind != Kind::String {
        if let Some(start) = &start {
            attributes.push(("start", start.clone()));
        }
    }
    let element = w
        .create_element(element_name(variable.kind))
        .with_attributes(attributes.iter().map(|(k, v)| (*k, v.as_str())));
    match (variable.kind, start) {
        (Kind::String, Some(start)) => {
            element.write_inner_content(|w| {
                w.create_element("Start")
                    .with_attribute(("value", start.as_str()))
                    .write_empty()?;
                Ok(())
            })?;
        }
        _ => {
            element.write_empty()?;
        }
    }
    Ok(())
}

/// A ModelStructure element `name` of the variable `value_reference` with its `dependencies`
/// (value references).
fn write_unknown(
    w: &mut Writer<Vec<u8>>,
    name: &str,
    value_reference: u32,
    dependencies: &[u32],
) -> std::io::Result<()> {
    w.create_element(name)
        .with_attributes([
            ("valueReference", value_reference.to_string().as_str()),
            ("dependencies", listed(dependencies, 0).as_str()),
        ])
        .write_empty()?;
    Ok(())
}

/// `<ModelExchange>` (FMI 3.0 §3.3): the unit integrated by the importer's solver.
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
            (
                "canBeInstantiatedOnlyOncePerProcess",
                flag(capabilities.once_per_process),
            ),
            ("canGetAndSetFMUState", flag(capabilities.fmu_state)),
            ("canSerializeFMUState", flag(capabilities.fmu_state)),
            (
                "providesDirectionalDerivatives",
                flag(interface.directional_derivatives),
            ),
            ("providesAdjointDerivatives", "false"),
            ("providesPerElementDependencies", "false"),
            ("needsCompletedIntegratorStep", "false"),
            ("providesEvaluateDiscreteStates", "false"),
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
    let time = time_reference(declaration).to_string();
    // The units the variables use, and s for time.
    let units: Vec<_> = UNIT_DEFINITIONS
        .iter()
        .filter(|definition| {
            definition.name == "s"
                || declaration
                    .variables
                    .iter()
                    .any(|v| v.unit == Some(definition.name))
        })
        .copied()
        .collect();
    writer
        .create_element("fmiModelDescription")
        .with_attributes([
            ("fmiVersion", "3.0"),
            ("modelName", identifier),
            ("instantiationToken", declaration.guid.as_str()),
            ("description", declaration.description),
            ("version", env!("CARGO_PKG_VERSION")),
            ("generationTool", GENERATOR),
            ("variableNamingConvention", "structured"),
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
                        "canBeInstantiatedOnlyOncePerProcess",
                        flag(capabilities.once_per_process),
                    ),
                    ("canGetAndSetFMUState", flag(capabilities.fmu_state)),
                    ("canSerializeFMUState", flag(capabilities.fmu_state)),
                    (
                        "providesDirectionalDerivatives",
                        flag(capabilities.directional_derivatives),
                    ),
                    ("providesAdjointDerivatives", "false"),
                    ("providesPerElementDependencies", "false"),
                    (
                        "canHandleVariableCommunicationStepSize",
                        flag(capabilities.variable_step_size),
                    ),
                    ("maxOutputDerivativeOrder", "0"),
                    ("providesIntermediateUpdate", "false"),
                    ("mightReturnEarlyFromDoStep", "false"),
                    ("canReturnEarlyAfterIntermediateUpdate", "false"),
                    ("hasEventMode", "false"),
                    ("providesEvaluateDiscreteStates", "false"),
                ])
                .write_empty()?;
            write_unit_definitions(w, &units)?;
            // One Float64 type per unit, named after it: importers such as the fmi crate read
            // a Float64's unit from its declared type only.
            w.create_element("TypeDefinitions")
                .write_inner_content(|w| {
                    for definition in &units {
                        w.create_element("Float64Type")
                            .with_attributes([("name", definition.name), ("unit", definition.name)])
                            .write_empty()?;
                    }
                    Ok(())
                })?;
            write_log_categories_and_experiment(w, declaration, "fmi3")?;
            w.create_element("ModelVariables")
                .write_inner_content(|w| {
                    w.create_element("Float64")
                        .with_attributes([
                            ("name", "time"),
                            ("valueReference", time.as_str()),
                            ("description", "Simulation time"),
                            ("causality", "independent"),
                            ("variability", "continuous"),
                            ("declaredType", "s"),
                        ])
                        .write_empty()?;
                    for (value_reference, variable) in declaration.variables.iter().enumerate() {
                        write_variable(w, value_reference, variable, model_exchange)?;
                    }
                    Ok(())
                })?;
            w.create_element("ModelStructure")
                .write_inner_content(|w| {
                    let outputs = output_dependencies(declaration, model_exchange);
                    for output in &outputs {
                        write_unknown(w, "Output", output.value_reference, &output.feedthrough)?;
                    }
                    let states = state_references(model_exchange);
                    for &(_, derivative) in model_exchange.iter().flat_map(|me| &me.states) {
                        let inputs = &declaration.variables[derivative as usize].depends_on;
                        write_unknown(
                            w,
                            "ContinuousStateDerivative",
                            derivative,
                            &[states.as_slice(), inputs].concat(),
                        )?;
                    }
                    for output in &outputs {
                        write_unknown(
                            w,
                            "InitialUnknown",
                            output.value_reference,
                            &output.initial,
                        )?;
                    }
                    for &indicator in model_exchange.iter().flat_map(|me| &me.event_indicators) {
                        write_unknown(w, "EventIndicator", indicator, &states)?;
                    }
                    Ok(())
                })?;
            Ok(())
        })?;
    Ok(())
}

/// The FMI 3.0 modelDescription.xml of a unit: Co-Simulation, and Model Exchange as well when
/// the unit has that interface (one FMU holding both).
pub fn generate(declaration: &Declaration, model_exchange: Option<&ModelExchange>) -> String {
    render(|writer| write(declaration, model_exchange, writer))
}
