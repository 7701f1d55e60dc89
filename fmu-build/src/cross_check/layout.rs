//! The cross-check layout's trees: FMI version, interface, platform directory and the models
//! each tree holds (`fmus/<version>/<cs|me>/<platform>/softfinger/<version>/<Model>/`).

use std::path::{Path, PathBuf};

use softfinger_fmu::registry::unit_by_identifier;

use crate::error::PackageError;
use crate::fmi3;

/// The exporting tool's name in the layout.
pub const TOOL: &str = "softfinger";
/// The exporting tool's version in the layout: the workspace's crate version.
pub const VERSION: &str = env!("CARGO_PKG_VERSION");
/// The units whose references are written, in this order.
pub const MODELS: [&str; 4] = [
    "SoftFingerManipulation",
    "SoftFingerHand",
    "SoftFingerController",
    "TrapezoidalTrajectory",
];

/// The FMI version of a cross-check tree.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Version {
    /// FMI 2.0.
    Fmi2,
    /// FMI 3.0.
    Fmi3,
}

impl Version {
    /// The layout's `{FMI_Version}`.
    pub fn number(self) -> &'static str {
        match self {
            Version::Fmi2 => "2.0",
            Version::Fmi3 => "3.0",
        }
    }

    /// The layout's `{Platform}`: the rules' `linux64` for 2.0, the FMI 3.0 platform tuple for
    /// 3.0 (which the rules do not cover).
    pub fn platform(self) -> &'static str {
        match self {
            Version::Fmi2 => "linux64",
            Version::Fmi3 => "x86_64-linux",
        }
    }

    /// Where `fmu-build` writes the FMUs of this version, under its FMI 2.0 `output`.
    pub(super) fn fmu_directory(self, output: &Path) -> PathBuf {
        match self {
            Version::Fmi2 => output.to_path_buf(),
            Version::Fmi3 => fmi3::directory(output),
        }
    }
}

/// The FMI interface of a cross-check tree.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Interface {
    /// Co-Simulation: the unit steps itself.
    CoSimulation,
    /// Model Exchange: the importer's solver integrates the unit.
    ModelExchange,
}

impl Interface {
    /// The layout's `{FMI_Type}`.
    pub fn name(self) -> &'static str {
        match self {
            Interface::CoSimulation => "cs",
            Interface::ModelExchange => "me",
        }
    }
}

/// One tree of the layout: an FMI version and an interface.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Tree {
    /// The FMI version.
    pub version: Version,
    /// The interface.
    pub interface: Interface,
}

/// Every tree written: FMI 2.0 and 3.0, Co-Simulation and Model Exchange.
pub const TREES: [Tree; 4] = [
    Tree {
        version: Version::Fmi2,
        interface: Interface::CoSimulation,
    },
    Tree {
        version: Version::Fmi3,
        interface: Interface::CoSimulation,
    },
    Tree {
        version: Version::Fmi2,
        interface: Interface::ModelExchange,
    },
    Tree {
        version: Version::Fmi3,
        interface: Interface::ModelExchange,
    },
];

impl Tree {
    /// The models of this tree: every model of [`MODELS`] for Co-Simulation, those whose unit
    /// declares Model Exchange for Model Exchange (a unit missing from the library is an
    /// error).
    pub fn models(self) -> Result<Vec<&'static str>, PackageError> {
        let mut models = Vec::new();
        for model in MODELS {
            let unit = unit_by_identifier(model).ok_or(PackageError::UnitMissing(model))?;
            if self.interface == Interface::CoSimulation || unit.model_exchange().is_some() {
                models.push(model);
            }
        }
        Ok(models)
    }
}

/// The directory of one model in the cross-check tree `tree` rooted at `root`.
pub fn model_directory(root: &Path, tree: Tree, model: &str) -> PathBuf {
    root.join("fmus")
        .join(tree.version.number())
        .join(tree.interface.name())
        .join(tree.version.platform())
        .join(TOOL)
        .join(VERSION)
        .join(model)
}
