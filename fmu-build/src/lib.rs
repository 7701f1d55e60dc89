//! Packaging of the softfinger units: one `.fmu` per unit (modelDescription.xml, the shared
//! library as `binaries/linux64/<Id>.so`, documentation/index.html; FMI 3.0 units in [`fmi3`])
//! and the SSP 1.0 packages
//! `SoftFingerSystem.ssp` (planner, controller and hand coupled as in Fig. 2) and
//! `SoftFingerSystemHIL.ssp` (the same with the real hand through its board).

use std::fmt;
use std::fs::File;
use std::io::Write;
use std::path::{Path, PathBuf};
use std::process::Command;

use quick_xml::escape::escape;
use quick_xml::events::{BytesDecl, Event};
use quick_xml::Writer;
use softfinger_fmu::declaration::{Declaration, Kind, FINGERS};
use softfinger_fmu::model_description::{generate, used_units};
use softfinger_fmu::registry::{unit_by_identifier, units};
use softfinger_fmu::units::general::{declare_hand_units, HAND_FILE};
use zip::write::SimpleFileOptions;
use zip::ZipWriter;

pub mod cross_check;
pub mod fmi3;

/// Why packaging failed.
#[derive(Debug)]
pub enum BuildError {
    /// cargo could not be started.
    CargoNotFound(String, std::io::Error),
    /// cargo ran and failed.
    CargoFailed(std::process::ExitStatus),
    /// The shared library is not where cargo puts it.
    LibraryMissing(PathBuf),
    /// Reading or writing a file failed.
    Io(PathBuf, std::io::Error),
    /// Writing an archive entry failed.
    Archive(PathBuf, zip::result::ZipError),
    /// A unit the SSP needs is not registered.
    UnitMissing(&'static str),
    /// A cross-check reference has no value for a declared variable: (model, variable).
    MissingReference(&'static str, String),
    /// The case the cross-check references simulate is rejected by the physics core.
    InvalidCase(String),
    /// A hand file cannot be made into units (the message names the file and the key).
    Hand(String),
}

impl fmt::Display for BuildError {
    fn fmt(&self, f: &mut fmt::Formatter) -> fmt::Result {
        match self {
            BuildError::CargoNotFound(cargo, error) => {
                write!(
                    f,
                    "cannot run {cargo:?} ({error}); is cargo installed and on PATH?"
                )
            }
            BuildError::CargoFailed(status) => {
                write!(
                    f,
                    "cargo build --release -p softfinger-fmu failed ({status})"
                )
            }
            BuildError::LibraryMissing(path) => write!(
                f,
                "the shared library {} is missing after the build",
                path.display()
            ),
            BuildError::Io(path, error) => write!(f, "{}: {error}", path.display()),
            BuildError::Archive(path, error) => write!(f, "{}: {error}", path.display()),
            BuildError::UnitMissing(name) => write!(f, "unit {name} is not in the library"),
            BuildError::MissingReference(model, variable) => write!(
                f,
                "the cross-check reference of {model} has no value for its variable {variable}"
            ),
            BuildError::InvalidCase(reason) => {
                write!(f, "the cross-check case cannot be simulated: {reason}")
            }
            BuildError::Hand(message) => f.write_str(message),
        }
    }
}

impl std::error::Error for BuildError {}

/// The workspace's root directory.
pub fn workspace_root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .parent()
        .map(Path::to_path_buf)
        .unwrap_or_else(|| PathBuf::from("."))
}

/// Cargo's target directory: `CARGO_TARGET_DIR` when set, `<workspace>/target` otherwise.
pub fn target_directory() -> PathBuf {
    match std::env::var_os("CARGO_TARGET_DIR") {
        Some(directory) => {
            let directory = PathBuf::from(directory);
            if directory.is_absolute() {
                directory
            } else {
                std::env::current_dir()
                    .map(|current| current.join(&directory))
                    .unwrap_or(directory)
            }
        }
        None => workspace_root().join("target"),
    }
}

/// Where the packages are written: `<target>/fmu`.
pub fn output_directory() -> PathBuf {
    target_directory().join("fmu")
}

/// Builds the shared library in release mode with the cargo that runs this program (`CARGO`),
/// or the one on PATH, and returns its path.
pub fn build_library() -> Result<PathBuf, BuildError> {
    build_library_with(&std::env::var("CARGO").unwrap_or_else(|_| "cargo".to_owned()))
}

/// Builds the shared library in release mode with the program `cargo`.
pub fn build_library_with(cargo: &str) -> Result<PathBuf, BuildError> {
    let status = Command::new(cargo)
        .args([
            "build",
            "--release",
            "-p",
            "softfinger-fmu",
            "--manifest-path",
        ])
        .arg(workspace_root().join("Cargo.toml"))
        .env("CARGO_TARGET_DIR", target_directory())
        .status()
        .map_err(|error| BuildError::CargoNotFound(cargo.to_owned(), error))?;
    if !status.success() {
        return Err(BuildError::CargoFailed(status));
    }
    let library = target_directory()
        .join("release")
        .join("libsoftfinger_fmu.so");
    if library.is_file() {
        Ok(library)
    } else {
        Err(BuildError::LibraryMissing(library))
    }
}

fn html(text: &str) -> String {
    escape(text).into_owned()
}

/// documentation/index.html of a unit: what it is, its variables with units, the paper.
pub fn documentation(declaration: &Declaration) -> String {
    let mut rows = String::new();
    for (index, variable) in declaration.variables.iter().enumerate() {
        let start = variable.start_text().unwrap_or_default();
        rows.push_str(&format!(
            "<tr><td>{}</td><td><code>{}</code></td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td></tr>\n",
            index,
            html(&variable.name),
            variable.causality.name(),
            variable.kind.name(),
            html(variable.unit.unwrap_or("")),
            html(&start),
            html(&variable.description)
        ));
    }
    let units: Vec<&str> = used_units(declaration).iter().map(|u| u.name).collect();
    format!(
        "<!DOCTYPE html>\n<html lang=\"en\">\n<head><meta charset=\"utf-8\"><title>{id}</title>\n\
         <style>body{{font-family:sans-serif;max-width:70em;margin:2em auto}}table{{border-collapse:collapse}}\
         td,th{{border:1px solid #ccc;padding:0.2em 0.5em;text-align:left}}</style></head>\n<body>\n\
         <h1>{id}</h1>\n<p>{description}</p>\n\
         <p>FMI 2.0 Co-Simulation FMU for Linux x86-64, generated by softfinger-fmu {version}. \
         GUID <code>{guid}</code>. {origin}; every value is in SI units ({units}).</p>\n\
         <h2>Paper</h2>\n<p>{reference}</p>\n\
         <h2>Variables</h2>\n<table>\n<tr><th>value reference</th><th>name</th><th>causality</th>\
         <th>type</th><th>unit</th><th>start</th><th>description</th></tr>\n{rows}</table>\n\
         <h2>Capabilities</h2>\n<p>{capabilities}; no directional derivatives. Errors are logged \
         with the function name.</p>\n\
         </body>\n</html>\n",
        id = html(declaration.model_identifier),
        description = html(declaration.description),
        version = env!("CARGO_PKG_VERSION"),
        guid = html(&declaration.guid),
        units = html(&units.join(", ")),
        origin = html(&parameter_origin(declaration)),
        reference = html(declaration.paper_reference),
        capabilities = capability_text(declaration),
    )
}

/// Where a unit's parameter defaults come from and how its variables are indexed.
fn parameter_origin(declaration: &Declaration) -> String {
    if declaration
        .resources
        .iter()
        .any(|(name, _)| *name == HAND_FILE)
    {
        format!(
            "Generated from the hand file in resources/{HAND_FILE}, whose values are the \
             parameter defaults; fingers and joints are numbered from 1 as in the file"
        )
    } else {
        format!(
            "Parameters default to the paper's case A. Finger 1 is on the left of the object, \
             finger 2 on the right; indices are 1-based ({FINGERS} fingers)"
        )
    }
}

/// The capability flags of a unit in words.
fn capability_text(declaration: &Declaration) -> String {
    let capabilities = declaration.capabilities;
    let mut parts = vec![if capabilities.variable_step_size {
        "Variable communication step size"
    } else {
        "Fixed communication step size (DefaultExperiment stepSize)"
    }];
    parts.push(if capabilities.fmu_state {
        "FMU state get, set and serialize"
    } else {
        "no FMU states"
    });
    if capabilities.once_per_process {
        parts.push("one instance per process");
    }
    parts.join("; ")
}

/// The variable table of a unit for docs/fmi.md (Markdown).
pub fn variable_table(declaration: &Declaration) -> String {
    let mut table = format!(
        "#### {}\n\n| name | causality | type | unit | start | description |\n|---|---|---|---|---|---|\n",
        declaration.model_identifier
    );
    for variable in &declaration.variables {
        table.push_str(&format!(
            "| `{}` | {} | {} | {} | {} | {} |\n",
            variable.name,
            variable.causality.name(),
            variable.kind.name(),
            variable.unit.unwrap_or(""),
            variable.start_text().unwrap_or_default(),
            variable.description.replace('|', "\\|")
        ));
    }
    table
}

/// Where an archive is written before it is renamed to `path`: unique per process, so that
/// builds running at the same time (parallel test processes) never expose a half-written file.
fn temporary(path: &Path) -> PathBuf {
    path.with_extension(format!("{}.partial", std::process::id()))
}

fn create(path: &Path) -> Result<ZipWriter<File>, BuildError> {
    let temporary = temporary(path);
    let file = File::create(&temporary).map_err(|error| BuildError::Io(temporary, error))?;
    Ok(ZipWriter::new(file))
}

fn add(
    archive: &mut ZipWriter<File>,
    archive_path: &Path,
    name: &str,
    contents: &[u8],
) -> Result<(), BuildError> {
    let options = SimpleFileOptions::default().compression_method(zip::CompressionMethod::Deflated);
    archive
        .start_file(name, options)
        .map_err(|error| BuildError::Archive(archive_path.to_path_buf(), error))?;
    archive
        .write_all(contents)
        .map_err(|error| BuildError::Io(archive_path.to_path_buf(), error))
}

fn finish(archive: ZipWriter<File>, archive_path: &Path) -> Result<(), BuildError> {
    archive
        .finish()
        .map(drop)
        .map_err(|error| BuildError::Archive(archive_path.to_path_buf(), error))?;
    std::fs::rename(temporary(archive_path), archive_path)
        .map_err(|error| BuildError::Io(archive_path.to_path_buf(), error))
}

/// Writes `<output>/<Id>.fmu` for one unit and returns its path.
pub fn write_fmu(
    declaration: &Declaration,
    library: &[u8],
    output: &Path,
) -> Result<PathBuf, BuildError> {
    let identifier = declaration.model_identifier;
    let path = output.join(format!("{identifier}.fmu"));
    let binary = format!("binaries/linux64/{identifier}.so");
    let pages = [generate(declaration), documentation(declaration)];
    write_archive(declaration, &pages, &binary, library, path)
}

/// Writes the FMU at `path`: its modelDescription.xml and documentation page (`pages`), the
/// library at `binary` and the unit's resources.
pub(crate) fn write_archive(
    declaration: &Declaration,
    [model_description, documentation]: &[String; 2],
    binary: &str,
    library: &[u8],
    path: PathBuf,
) -> Result<PathBuf, BuildError> {
    let mut archive = create(&path)?;
    add(
        &mut archive,
        &path,
        "modelDescription.xml",
        model_description.as_bytes(),
    )?;
    add(&mut archive, &path, binary, library)?;
    add(
        &mut archive,
        &path,
        "documentation/index.html",
        documentation.as_bytes(),
    )?;
    for (name, contents) in &declaration.resources {
        add(
            &mut archive,
            &path,
            &format!("resources/{name}"),
            contents.as_bytes(),
        )?;
    }
    finish(archive, &path)?;
    Ok(path)
}

/// An SSP system of Fig. 2: planner, controller and a hand.
#[derive(Clone, Copy, Debug)]
pub struct System {
    /// The system's name and the file's stem.
    pub name: &'static str,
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
pub fn system_connections() -> Vec<(&'static str, String, &'static str, String)> {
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
pub fn system_structure(system: &System) -> Result<String, BuildError> {
    let mut writer = Writer::new_with_indent(Vec::new(), b' ', 2);
    let mut components = Vec::new();
    for (element, identifier) in system.components {
        let unit = unit_by_identifier(identifier).ok_or(BuildError::UnitMissing(identifier))?;
        components.push((element, unit.declaration()));
    }
    let connections = system_connections();
    let in_memory =
        |error: std::io::Error| BuildError::Io(PathBuf::from("SystemStructure.ssd"), error);
    writer
        .write_event(Event::Decl(BytesDecl::new("1.0", Some("UTF-8"), None)))
        .map_err(in_memory)?;
    writer
        .create_element("ssd:SystemStructureDescription")
        .with_attributes([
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
        ])
        .write_inner_content(|w| {
            w.create_element("ssd:System")
                .with_attributes([("name", system.name), ("description", system.description)])
                .write_inner_content(|w| {
                    w.create_element("ssd:Elements").write_inner_content(|w| {
                        for (element, declaration) in &components {
                            let source = format!("resources/{}.fmu", declaration.model_identifier);
                            w.create_element("ssd:Component")
                                .with_attributes([
                                    ("name", *element),
                                    ("type", "application/x-fmu-sharedlibrary"),
                                    ("source", source.as_str()),
                                ])
                                .write_inner_content(|w| {
                                    write_component(w, element, declaration, &connections, system)
                                })?;
                        }
                        Ok(())
                    })?;
                    w.create_element("ssd:Connections")
                        .write_inner_content(|w| {
                            for (start, start_connector, end, end_connector) in &connections {
                                w.create_element("ssd:Connection")
                                    .with_attributes([
                                        ("startElement", *start),
                                        ("startConnector", start_connector.as_str()),
                                        ("endElement", *end),
                                        ("endConnector", end_connector.as_str()),
                                    ])
                                    .write_empty()?;
                            }
                            Ok(())
                        })?;
                    Ok(())
                })?;
            let (start, stop, _) = softfinger_fmu::model_description::DEFAULT_EXPERIMENT;
            w.create_element("ssd:DefaultExperiment")
                .with_attributes([
                    ("startTime", start.to_string().as_str()),
                    ("stopTime", stop.to_string().as_str()),
                ])
                .write_empty()?;
            Ok(())
        })
        .map_err(in_memory)?;
    let mut text = String::from_utf8_lossy(&writer.into_inner()).into_owned();
    text.push('\n');
    Ok(text)
}

/// The connectors (the connected inputs and outputs) and the parameters of one element.
fn write_component(
    w: &mut Writer<Vec<u8>>,
    element: &str,
    declaration: &Declaration,
    connections: &[(&'static str, String, &'static str, String)],
    system: &System,
) -> std::io::Result<()> {
    use softfinger_fmu::declaration::Causality;
    let connected = |name: &str| {
        connections
            .iter()
            .any(|(start, start_connector, end, end_connector)| {
                (*start == element && start_connector == name)
                    || (*end == element && end_connector == name)
            })
    };
    w.create_element("ssd:Connectors")
        .write_inner_content(|w| {
            for variable in &declaration.variables {
                if variable.causality == Causality::Parameter || !connected(&variable.name) {
                    continue;
                }
                w.create_element("ssd:Connector")
                    .with_attributes([
                        ("name", variable.name.as_str()),
                        ("kind", variable.causality.name()),
                    ])
                    .write_inner_content(|w| {
                        w.create_element(typed("ssc", variable.kind))
                            .write_empty()?;
                        Ok(())
                    })?;
            }
            Ok(())
        })?;
    w.create_element("ssd:ParameterBindings")
        .write_inner_content(|w| {
            w.create_element("ssd:ParameterBinding")
                .write_inner_content(|w| {
                    w.create_element("ssd:ParameterValues")
                        .write_inner_content(|w| {
                            w.create_element("ssv:ParameterSet")
                                .with_attributes([("version", "1.0"), ("name", "caseA")])
                                .write_inner_content(|w| {
                                    w.create_element("ssv:Parameters").write_inner_content(
                                        |w| {
                                            for variable in &declaration.variables {
                                                if variable.causality != Causality::Parameter {
                                                    continue;
                                                }
                                                let text = system
                                                    .overrides
                                                    .iter()
                                                    .find(|(on, name, _)| {
                                                        *on == element && *name == variable.name
                                                    })
                                                    .map(|(_, _, value)| (*value).to_owned())
                                                    .or_else(|| variable.start_text())
                                                    .unwrap_or_default();
                                                w.create_element("ssv:Parameter")
                                                    .with_attribute((
                                                        "name",
                                                        variable.name.as_str(),
                                                    ))
                                                    .write_inner_content(|w| {
                                                        w.create_element(typed(
                                                            "ssv",
                                                            variable.kind,
                                                        ))
                                                        .with_attribute(("value", text.as_str()))
                                                        .write_empty()?;
                                                        Ok(())
                                                    })?;
                                            }
                                            Ok(())
                                        },
                                    )?;
                                    Ok(())
                                })?;
                            Ok(())
                        })?;
                    Ok(())
                })?;
            Ok(())
        })?;
    Ok(())
}

/// Writes `<output>/<system>.ssp` from the unit FMUs already in `output`.
pub fn write_ssp(output: &Path, system: &System) -> Result<PathBuf, BuildError> {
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
        let contents = std::fs::read(&fmu).map_err(|error| BuildError::Io(fmu.clone(), error))?;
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

/// Builds the library, writes every FMU and the SSP into [`output_directory`] and the
/// cross-check references into [`cross_check::cross_check_directory`].
pub fn build_all() -> Result<Vec<PathBuf>, BuildError> {
    let library_path = build_library()?;
    let library = std::fs::read(&library_path)
        .map_err(|error| BuildError::Io(library_path.clone(), error))?;
    let output = output_directory();
    std::fs::create_dir_all(&output).map_err(|error| BuildError::Io(output.clone(), error))?;
    let mut written = Vec::new();
    for unit in units() {
        written.push(write_fmu(unit.declaration(), &library, &output)?);
        written.push(fmi3::write_fmu(unit.declaration(), &library, &output)?);
    }
    for system in [SYSTEM, HIL_SYSTEM] {
        written.push(write_ssp(&output, &system)?);
    }
    written.extend(cross_check::write_cross_check(
        &output,
        &cross_check::cross_check_directory(),
    )?);
    Ok(written)
}

/// The declarations of the units generated from the hand file at `path`.
pub fn hand_declarations(path: &Path) -> Result<Vec<Declaration>, BuildError> {
    let text =
        std::fs::read_to_string(path).map_err(|error| BuildError::Io(path.to_path_buf(), error))?;
    let units = declare_hand_units(&text, &path.display().to_string()).map_err(BuildError::Hand)?;
    Ok(units
        .iter()
        .map(|unit| unit.declaration().clone())
        .collect())
}

/// Builds the library and writes the FMUs of every hand file in `hand_files` into
/// [`output_directory`]: `<Hand>Hand`, `<Hand>Controller`, `<Hand>Task` and
/// `<Hand>Manipulation`.
pub fn build_hands(hand_files: &[PathBuf]) -> Result<Vec<PathBuf>, BuildError> {
    // Every file is checked before the (slow) library build.
    let declarations = hand_files
        .iter()
        .map(|path| hand_declarations(path))
        .collect::<Result<Vec<_>, _>>()?;
    let library_path = build_library()?;
    let library = std::fs::read(&library_path)
        .map_err(|error| BuildError::Io(library_path.clone(), error))?;
    let output = output_directory();
    std::fs::create_dir_all(&output).map_err(|error| BuildError::Io(output.clone(), error))?;
    declarations
        .iter()
        .flatten()
        .flat_map(|declaration| {
            [write_fmu, fmi3::write_fmu].map(|write| write(declaration, &library, &output))
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_missing_cargo_is_a_clear_error() {
        let error = build_library_with("/nonexistent/cargo").unwrap_err();
        assert!(matches!(error, BuildError::CargoNotFound(..)));
        assert!(error
            .to_string()
            .contains("is cargo installed and on PATH?"));
    }

    #[test]
    fn a_missing_fmu_is_a_clear_error() {
        let directory = std::env::temp_dir().join(format!("fmu-build-test-{}", std::process::id()));
        std::fs::create_dir_all(&directory).expect("temporary directory");
        let error = write_ssp(&directory, &SYSTEM).unwrap_err();
        let _ = std::fs::remove_dir_all(&directory);
        assert!(
            error.to_string().contains("TrapezoidalTrajectory.fmu"),
            "{error}"
        );
    }

    #[test]
    fn every_unit_is_documented_with_its_variables_and_the_paper() {
        for unit in units() {
            let declaration = unit.declaration();
            let page = documentation(declaration);
            assert!(page.contains(declaration.paper_reference));
            for variable in &declaration.variables {
                assert!(page.contains(&format!("<code>{}</code>", variable.name)));
            }
        }
    }
}
