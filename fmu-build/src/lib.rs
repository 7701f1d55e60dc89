//! Packaging of the softfinger units: one `.fmu` per unit (modelDescription.xml, the shared
//! library as `binaries/linux64/<Id>.so`, documentation/index.html; FMI 3.0 units in [`fmi3`])
//! and the SSP 1.0 packages
//! `SoftFingerSystem.ssp` (planner, controller and hand coupled as in Fig. 2) and
//! `SoftFingerSystemHIL.ssp` (the same with the real hand through its board), and
//! `fmi3/SoftFingerSystem.ssp` (the system of Fig. 2 from the FMI 3.0 units). One module per
//! job: [`cargo`] builds the library, [`documentation`] writes the pages, [`archive`] the zip
//! files and the FMU, [`ssp`] the system; this file runs them for every unit.

use std::path::{Path, PathBuf};

use softfinger_fmu::registry::units;
use softfinger_fmu::registry::RegisteredUnit;
use softfinger_fmu::units::general::declare_hand_units;

mod archive;
mod cargo;
pub mod cross_check;
mod documentation;
mod error;
pub mod fmi3;
mod ssp;

pub use archive::write_fmu;
pub use cargo::{
    build_library, build_library_with, output_directory, target_directory, workspace_root,
};
pub use documentation::{documentation, variable_table};
pub use error::PackageError;
pub use ssp::{system_connections, system_structure, write_ssp, System, HIL_SYSTEM, SYSTEM};

/// Builds the library, writes every FMU and the SSP packages into [`output_directory`] (the
/// FMI 3.0 FMUs and their `SoftFingerSystem.ssp` into [`fmi3::directory`]) and the
/// cross-check references into [`cross_check::cross_check_directory`].
pub fn build_all() -> Result<Vec<PathBuf>, PackageError> {
    let library_path = build_library()?;
    let library = std::fs::read(&library_path)
        .map_err(|error| PackageError::Io(library_path.clone(), error))?;
    let output = output_directory();
    std::fs::create_dir_all(&output).map_err(|error| PackageError::Io(output.clone(), error))?;
    let mut written = Vec::new();
    for unit in units() {
        written.push(write_fmu(
            unit.declaration(),
            unit.model_exchange(),
            &library,
            &output,
        )?);
        written.push(fmi3::write_fmu(
            unit.declaration(),
            unit.model_exchange(),
            &library,
            &output,
        )?);
    }
    for system in [SYSTEM, HIL_SYSTEM] {
        written.push(write_ssp(&output, &system)?);
    }
    // The system of Fig. 2 from the FMI 3.0 units, next to them.
    written.push(write_ssp(&fmi3::directory(&output), &SYSTEM)?);
    written.extend(cross_check::write_cross_check(
        &output,
        &cross_check::cross_check_directory(),
    )?);
    Ok(written)
}

/// The units generated from the hand file at `path`, declared (their declarations and Model
/// Exchange interfaces).
pub fn hand_units(path: &Path) -> Result<Vec<Box<dyn RegisteredUnit>>, PackageError> {
    let text = std::fs::read_to_string(path)
        .map_err(|error| PackageError::Io(path.to_path_buf(), error))?;
    declare_hand_units(&text, &path.display().to_string()).map_err(PackageError::Hand)
}

/// Builds the library and writes the FMUs of every hand file in `hand_files` into
/// [`output_directory`]: `<Hand>Hand` (Co-Simulation and Model Exchange), `<Hand>Controller`,
/// `<Hand>Task` and `<Hand>Manipulation`.
pub fn build_hands(hand_files: &[PathBuf]) -> Result<Vec<PathBuf>, PackageError> {
    // Every file is checked before the (slow) library build.
    let units = hand_files
        .iter()
        .map(|path| hand_units(path))
        .collect::<Result<Vec<_>, _>>()?;
    let library_path = build_library()?;
    let library = std::fs::read(&library_path)
        .map_err(|error| PackageError::Io(library_path.clone(), error))?;
    let output = output_directory();
    std::fs::create_dir_all(&output).map_err(|error| PackageError::Io(output.clone(), error))?;
    units
        .iter()
        .flatten()
        .flat_map(|unit| {
            let (declaration, model_exchange) = (unit.declaration(), unit.model_exchange());
            [
                write_fmu(declaration, model_exchange, &library, &output),
                fmi3::write_fmu(declaration, model_exchange, &library, &output),
            ]
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_missing_cargo_is_a_clear_error() {
        let error = build_library_with("/nonexistent/cargo").unwrap_err();
        assert!(matches!(error, PackageError::CargoNotFound(..)));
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
