//! `softfinger hand import`: an MJCF or URDF hand model into a hand file (TOML), through
//! `softfinger::general::import` (docs/import.md).

use std::path::{Path, PathBuf};

use clap::Args;
use softfinger::general::import::{import_file, FingertipChoice, ImportSettings};

use crate::error::{CliError, CliResult};

/// The arguments of `softfinger hand import`.
#[derive(Debug, Args)]
pub struct ImportArguments {
    /// The model: MJCF (root <mujoco>) or URDF (root <robot>)
    pub model: PathBuf,
    /// A fingertip, once per finger in order: a body's origin, a site or a sphere geom (MJCF),
    /// a link's origin or a named sphere collision (URDF); NAME@X,Y,Z adds an offset in the
    /// body's frame (m)
    #[arg(long = "fingertip", value_name = "NAME[@X,Y,Z]", required = true)]
    pub fingertips: Vec<FingertipChoice>,
    /// The settings the model does not carry (TOML): integrator_tolerance; [fingertip] radius,
    /// stiffness, damping, friction; [object] shape, radius or half_size, mass, position;
    /// [initial_joint_positions] by joint name; [controller]; [task] (docs/import.md)
    #[arg(long, value_name = "FILE")]
    pub settings: Option<PathBuf>,
    /// The hand file to write
    #[arg(long, value_name = "HAND.toml")]
    pub out: PathBuf,
}

fn read_settings(path: Option<&Path>) -> CliResult<ImportSettings> {
    let Some(path) = path else {
        return Ok(ImportSettings::default());
    };
    let text =
        std::fs::read_to_string(path).map_err(|cause| CliError::file("read", path, cause))?;
    ImportSettings::parse(&text)
        .map_err(|message| CliError::new(format!("{}: {message}", path.display())))
}

/// Imports the model, writes the hand file and returns what to print.
pub fn command(arguments: &ImportArguments) -> CliResult<String> {
    let settings = read_settings(arguments.settings.as_deref())?;
    let imported = import_file(&arguments.model, &arguments.fingertips, &settings)
        .map_err(|error| CliError::new(error.to_string()))?;
    std::fs::write(&arguments.out, &imported.text)
        .map_err(|cause| CliError::file("write", &arguments.out, cause))?;
    let description = &imported.description;
    let joints: usize = description.fingers.iter().map(|f| f.joints.len()).sum();
    let mut report = format!(
        "wrote {}: hand `{}`, {} fingers, {joints} joints\n",
        arguments.out.display(),
        description.name,
        description.fingers.len()
    );
    for note in &imported.notes {
        report.push_str(&format!("  {note}\n"));
    }
    Ok(report)
}
