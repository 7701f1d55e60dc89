//! The SSP 1.0 packages of Fig. 2: SystemStructure.ssd (the three units, their connected inputs
//! and outputs, their parameters bound inline, the connections) and the `.ssp` archive that holds
//! it with the unit FMUs.

use std::path::{Path, PathBuf};

use quick_xml::events::{BytesDecl, BytesEnd, BytesStart, Event};
use quick_xml::Writer;
use softfinger_fmu::declaration::{Causality, Declaration, Kind, DEFAULT_EXPERIMENT, FINGERS};
use softfinger_fmu::registry::unit_by_identifier;

use crate::archive::{add, create, finish};
use crate::error::PackageError;

/// An SSP system of Fig. 2: planner, controller and a hand.
#[derive(Clone, Copy, Debug)]
pub struct System {
    /// The system's name and the file's stem.
    pub name: &'static str,
    /// What the system is, for the SSD's `description`.
    pub description: &'static str,
    /// (element name, model identifier).
    pub components: [(&'static str, &'static str); 3],
    /// Parameters bound to other values than their units' defaults: (element, name, value).
    pub overrides: &'static [(&'static str, &'static str, &'static str)],
}

/// The simulated system, case A.
pub const SYSTEM: System = System {
    name: "SoftFingerSystem",
    description: "Fig. 2 of Kim, Motion Analysis of Soft-Fingertip Manipulation Tasks: task \
                  planner, dynamic manipulation controller and hand, case A",
    components: [
        ("trajectory", "TrapezoidalTrajectory"),
        ("controller", "SoftFingerController"),
        ("hand", "SoftFingerHand"),
    ],
    overrides: &[],
};

/// The same system with the real hand through its board (SoftFingerHandHIL, `device` and the
/// other String parameters bound to their defaults). Its fixed step is the board period, and at
/// h = T_c a Jacobi master's one-step delay makes the `model` compensation unstable (README),
/// so the controller runs without gamma compensation (case B's controller on case A's hand).
pub const HIL_SYSTEM: System = System {
    name: "SoftFingerSystemHIL",
    description: "Fig. 2 of Kim with the real hand through its I/O board (SoftFingerHandHIL, \
                  Sec. 4.2): task planner, dynamic manipulation controller without gamma \
                  compensation, hand; communication step = T_c",
    components: [
        ("trajectory", "TrapezoidalTrajectory"),
        ("controller", "SoftFingerController"),
        ("hand", "SoftFingerHandHIL"),
    ],
    overrides: &[("controller", "gamma_mode", "0")],
};

/// The connections of Fig. 2: (start element, start connector, end element, end connector).
pub fn system_connections() -> Vec<Connection> {
    let mut connections = Vec::new();
    for name in ["x_d", "v_d", "a_d"] {
        connections.push(("trajectory", name.to_owned(), "controller", name.to_owned()));
    }
    for i in 1..=FINGERS {
        connections.push((
            "controller",
            format!("tau[{i}]"),
            "hand",
            format!("tau[{i}]"),
        ));
    }
    let mut measured = vec!["x_o".to_owned(), "v_o".to_owned()];
    for name in ["phi_dot", "f_c", "contact"] {
        measured.extend((1..=FINGERS).map(|i| format!("{name}[{i}]")));
    }
    for name in measured {
        connections.push(("hand", name.clone(), "controller", name));
    }
    connections
}

/// The element of a value type in an SSP namespace, e.g. `ssc:Real`.
fn typed(namespace: &str, kind: Kind) -> String {
    format!("{namespace}:{}", kind.name())
}

/// SystemStructure.ssd of `system`: the three units, their inputs and outputs, their parameters
/// bound inline (defaults: case A, and the system's overrides), and the connections of Fig. 2.
pub fn system_structure(system: &System) -> Result<String, PackageError> {
    let mut components = Vec::new();
    for (element, identifier) in system.components {
        let unit = unit_by_identifier(identifier).ok_or(PackageError::UnitMissing(identifier))?;
        components.push((element, unit.declaration()));
    }
    let mut writer = Writer::new_with_indent(Vec::new(), b' ', 2);
    write_system(&mut writer, system, &components)
        .map_err(|error| PackageError::Io(PathBuf::from("SystemStructure.ssd"), error))?;
    let mut text = String::from_utf8_lossy(&writer.into_inner()).into_owned();
    text.push('\n');
    Ok(text)
}

/// A connection of Fig. 2: (start element, start connector, end element, end connector).
type Connection = (&'static str, String, &'static str, String);

/// An XML writer into memory.
type XmlWriter = Writer<Vec<u8>>;

/// Writes the start tag `<name attributes...>`.
fn start(w: &mut XmlWriter, name: &str, attributes: &[(&str, &str)]) -> std::io::Result<()> {
    let tag = BytesStart::new(name).with_attributes(attributes.iter().copied());
    w.write_event(Event::Start(tag))
}

/// Writes the end tag `</name>`.
fn end(w: &mut XmlWriter, name: &str) -> std::io::Result<()> {
    w.write_event(Event::End(BytesEnd::new(name)))
}

/// Writes the empty element `<name attributes.../>`.
fn empty(w: &mut XmlWriter, name: &str, attributes: &[(&str, &str)]) -> std::io::Result<()> {
    let tag = BytesStart::new(name).with_attributes(attributes.iter().copied());
    w.write_event(Event::Empty(tag))
}

/// The whole SystemStructureDescription document.
fn write_system(
    w: &mut XmlWriter,
    system: &System,
    components: &[(&str, &Declaration)],
) -> std::io::Result<()> {
    let connections = system_connections();
    w.write_event(Event::Decl(BytesDecl::new("1.0", Some("UTF-8"), None)))?;
    start(
        w,
        "ssd:SystemStructureDescription",
        &[
            (
                "xmlns:ssc",
                "http://ssp-standard.org/SSP1/SystemStructureCommon",
            ),
            (
                "xmlns:ssd",
                "http://ssp-standard.org/SSP1/SystemStructureDescription",
            ),
            (
                "xmlns:ssv",
                "http://ssp-standard.org/SSP1/SystemStructureParameterValues",
            ),
            ("version", "1.0"),
            ("name", system.name),
        ],
    )?;
    start(
        w,
        "ssd:System",
        &[("name", system.name), ("description", system.description)],
    )?;
    write_elements(w, system, components, &connections)?;
    write_connections(w, &connections)?;
    end(w, "ssd:System")?;
    let (start_time, stop_time, _) = DEFAULT_EXPERIMENT;
    empty(
        w,
        "ssd:DefaultExperiment",
        &[
            ("startTime", &start_time.to_string()),
            ("stopTime", &stop_time.to_string()),
        ],
    )?;
    end(w, "ssd:SystemStructureDescription")
}

/// `<ssd:Elements>`: one component per FMU, with its connectors and parameter bindings.
fn write_elements(
    w: &mut XmlWriter,
    system: &System,
    components: &[(&str, &Declaration)],
    connections: &[Connection],
) -> std::io::Result<()> {
    start(w, "ssd:Elements", &[])?;
    for (element, declaration) in components {
        let source = format!("resources/{}.fmu", declaration.model_identifier);
        start(
            w,
            "ssd:Component",
            &[
                ("name", element),
                ("type", "application/x-fmu-sharedlibrary"),
                ("source", &source),
            ],
        )?;
        write_connectors(w, element, declaration, connections)?;
        write_parameter_bindings(w, element, declaration, system)?;
        end(w, "ssd:Component")?;
    }
    end(w, "ssd:Elements")?;
    Ok(())
}

/// `<ssd:Connections>`: one connection per wire between the components.
fn write_connections(w: &mut XmlWriter, connections: &[Connection]) -> std::io::Result<()> {
    start(w, "ssd:Connections", &[])?;
    for (start_element, start_connector, end_element, end_connector) in connections {
        empty(
            w,
            "ssd:Connection",
            &[
                ("startElement", start_element),
                ("startConnector", start_connector),
                ("endElement", end_element),
                ("endConnector", end_connector),
            ],
        )?;
    }
    end(w, "ssd:Connections")?;
    Ok(())
}

/// The connectors of one element: its inputs and outputs that a connection uses.
fn write_connectors(
    w: &mut XmlWriter,
    element: &str,
    declaration: &Declaration,
    connections: &[Connection],
) -> std::io::Result<()> {
    let connected = |name: &str| {
        connections
            .iter()
            .any(|(start, start_connector, end, end_connector)| {
                (*start == element && start_connector == name)
                    || (*end == element && end_connector == name)
            })
    };
    start(w, "ssd:Connectors", &[])?;
    for variable in &declaration.variables {
        if variable.causality == Causality::Parameter || !connected(&variable.name) {
            continue;
        }
        start(
            w,
            "ssd:Connector",
            &[
                ("name", &variable.name),
                ("kind", variable.causality.name()),
            ],
        )?;
        empty(w, &typed("ssc", variable.kind), &[])?;
        end(w, "ssd:Connector")?;
    }
    end(w, "ssd:Connectors")
}

/// The parameters of one element bound inline: its defaults, or the system's overrides.
fn write_parameter_bindings(
    w: &mut XmlWriter,
    element: &str,
    declaration: &Declaration,
    system: &System,
) -> std::io::Result<()> {
    start(w, "ssd:ParameterBindings", &[])?;
    start(w, "ssd:ParameterBinding", &[])?;
    start(w, "ssd:ParameterValues", &[])?;
    start(
        w,
        "ssv:ParameterSet",
        &[("version", "1.0"), ("name", "caseA")],
    )?;
    start(w, "ssv:Parameters", &[])?;
    for variable in &declaration.variables {
        if variable.causality != Causality::Parameter {
            continue;
        }
        let value = system
            .overrides
            .iter()
            .find(|(on, name, _)| *on == element && *name == variable.name)
            .map(|(_, _, value)| (*value).to_owned())
            .or_else(|| variable.start_text())
            .unwrap_or_default();
        start(w, "ssv:Parameter", &[("name", &variable.name)])?;
        empty(w, &typed("ssv", variable.kind), &[("value", &value)])?;
        end(w, "ssv:Parameter")?;
    }
    end(w, "ssv:Parameters")?;
    end(w, "ssv:ParameterSet")?;
    end(w, "ssd:ParameterValues")?;
    end(w, "ssd:ParameterBinding")?;
    end(w, "ssd:ParameterBindings")
}

/// Writes `<output>/<system>.ssp` from the unit FMUs already in `output`.
pub fn write_ssp(output: &Path, system: &System) -> Result<PathBuf, PackageError> {
    let path = output.join(format!("{}.ssp", system.name));
    let structure = system_structure(system)?;
    let mut archive = create(&path)?;
    add(
        &mut archive,
        &path,
        "SystemStructure.ssd",
        structure.as_bytes(),
    )?;
    for (_, identifier) in system.components {
        let fmu = output.join(format!("{identifier}.fmu"));
        let contents = std::fs::read(&fmu).map_err(|error| PackageError::Io(fmu.clone(), error))?;
        add(
            &mut archive,
            &path,
            &format!("resources/{identifier}.fmu"),
            &contents,
        )?;
    }
    finish(archive, &path)?;
    Ok(path)
}
