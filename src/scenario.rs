//! Scenario files: TOML with the project vocabulary as keys (see `examples/scenarios/`).
//! Unknown keys, wrong types and missing fields are errors that name the key and the line.

use std::path::{Path, PathBuf};

use nalgebra::Isometry3;
use serde::Deserialize;

use crate::parameters::{
    ContactPoint, ContactSide, ControllerParameters, Finger, Fingertip, GammaMode, Object,
    ParameterError, Parameters,
};
use crate::trajectory::TrapezoidalTrajectory;

/// The paper's simulation cases and its experiment, as the file stems of their scenarios in
/// `examples/scenarios/` (the one list: the CLI's `paper` command, the Python extension's
/// `softfinger.PAPER_CASES` and the FMU comparison of `scripts/paper` read it).
pub const PAPER_CASES: [&str; 6] = [
    "case-a",
    "case-b",
    "case-c",
    "case-c-gamma",
    "case-d",
    "case-e",
];

/// A TOML file (scenario, sweep) that cannot be read or does not have the expected keys and
/// types; the parse error names the key and the line.
#[derive(Debug, thiserror::Error)]
pub enum TomlFileError {
    /// The file cannot be read.
    #[error("cannot read {kind} {path}: {source}")]
    Read {
        /// What kind of file ("scenario", "sweep").
        kind: &'static str,
        /// The file.
        path: PathBuf,
        /// The underlying error.
        source: std::io::Error,
    },
    /// The file is not TOML of the expected keys and types.
    #[error("{path}: {source}")]
    Syntax {
        /// The file.
        path: PathBuf,
        /// The underlying error.
        source: Box<toml::de::Error>,
    },
}

/// Reads the `kind` file (e.g. "scenario") at `path`.
pub(crate) fn read_file(kind: &'static str, path: &Path) -> Result<String, TomlFileError> {
    std::fs::read_to_string(path).map_err(|source| TomlFileError::Read {
        kind,
        path: path.to_owned(),
        source,
    })
}

/// Parses TOML text read from `path` (used in the messages).
pub(crate) fn parse_toml<T: serde::de::DeserializeOwned>(
    text: &str,
    path: &Path,
) -> Result<T, TomlFileError> {
    toml::from_str(text).map_err(|source| TomlFileError::Syntax {
        path: path.to_owned(),
        source: Box::new(source),
    })
}

/// A scenario that cannot be used.
#[derive(Debug, thiserror::Error)]
pub enum ScenarioError {
    /// The file cannot be read or parsed.
    #[error(transparent)]
    File(#[from] TomlFileError),
    /// The scenario is not valid as a whole.
    #[error("{path}: {what}")]
    Invalid {
        /// The file.
        path: PathBuf,
        /// What is wrong.
        what: String,
    },
    /// A parameter is not physical.
    #[error("{path}: {source}")]
    Parameter {
        /// The file.
        path: PathBuf,
        /// The underlying error.
        source: ParameterError,
    },
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct ScenarioFile {
    name: String,
    description: String,
    /// Free text: assumptions the scenario makes beyond the paper.
    #[serde(default)]
    notes: Option<String>,
    /// End of the run (s).
    t_stop: f64,
    hand: HandSection,
    fingertips: FingertipSection,
    object: ObjectSection,
    controller: ControllerSection,
    trajectory: TrajectorySection,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
#[allow(non_snake_case)]
struct HandSection {
    m_f: Vec<f64>,
    I_m: Vec<f64>,
    D: Vec<f64>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
#[allow(non_snake_case)]
struct FingertipSection {
    r_tip: f64,
    K: Vec<f64>,
    B: Vec<f64>,
    #[serde(default)]
    d0: Option<Vec<f64>>,
    #[serde(default)]
    grasp_force: Option<Vec<f64>>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct ObjectSection {
    m_o: f64,
    x_o: f64,
    l: Vec<f64>,
    side: Vec<ContactSide>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
#[allow(non_snake_case)]
struct ControllerSection {
    Kp: f64,
    Kv: f64,
    gamma_mode: GammaMode,
    T_c: f64,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct TrajectorySection {
    x_travel: f64,
    t_move: f64,
    accel_fraction: f64,
    t_start: f64,
}

/// A validated scenario.
#[derive(Clone, Debug, PartialEq)]
pub struct Scenario {
    /// Short name, e.g. `case-a`.
    pub name: String,
    /// What the scenario reproduces.
    pub description: String,
    /// Assumptions beyond the paper, if any.
    pub notes: Option<String>,
    /// End of the run (s).
    pub t_stop: f64,
    /// The closed loop's parameters.
    pub parameters: Parameters,
}

impl Scenario {
    /// Reads and validates a scenario file.
    pub fn load(path: &Path) -> Result<Scenario, ScenarioError> {
        let text = read_file("scenario", path)?;
        Scenario::parse(&text, path)
    }

    /// Parses and validates scenario text; `path` is used in the messages.
    pub fn parse(text: &str, path: &Path) -> Result<Scenario, ScenarioError> {
        let file: ScenarioFile = parse_toml(text, path)?;
        let invalid = |what: String| ScenarioError::Invalid {
            path: path.to_owned(),
            what,
        };
        let parameter = |source: ParameterError| ScenarioError::Parameter {
            path: path.to_owned(),
            source,
        };
        let count = file.hand.m_f.len();
        let lists: [(&str, usize); 7] = [
            ("hand.I_m", file.hand.I_m.len()),
            ("hand.D", file.hand.D.len()),
            ("fingertips.K", file.fingertips.K.len()),
            ("fingertips.B", file.fingertips.B.len()),
            ("object.l", file.object.l.len()),
            ("object.side", file.object.side.len()),
            (
                "fingertips.d0 / fingertips.grasp_force",
                file.fingertips
                    .d0
                    .as_ref()
                    .or(file.fingertips.grasp_force.as_ref())
                    .map_or(count, Vec::len),
            ),
        ];
        for (key, length) in lists {
            if length != count {
                return Err(invalid(format!(
                    "{key} has {length} entries but hand.m_f has {count}: one per finger"
                )));
            }
        }
        let initial_deformation =
            match (&file.fingertips.d0, &file.fingertips.grasp_force) {
                (Some(d0), None) => d0.clone(),
                (None, Some(_)) => vec![0.0; count],
                _ => return Err(invalid(
                    "give exactly one of fingertips.d0 (m) and fingertips.grasp_force (N, eq. 34)"
                        .into(),
                )),
            };
        let fingers = (0..count)
            .map(|i| Finger {
                mass: file.hand.m_f[i],
                motor_inertia: file.hand.I_m[i],
                transmission: file.hand.D[i],
            })
            .collect();
        let fingertips = (0..count)
            .map(|i| {
                Fingertip::planar(
                    file.fingertips.r_tip,
                    file.fingertips.K[i],
                    file.fingertips.B[i],
                    initial_deformation[i],
                )
            })
            .collect();
        let contacts = (0..count)
            .map(|i| ContactPoint {
                side: file.object.side[i],
                half_width: file.object.l[i],
            })
            .collect();
        let mut parameters = Parameters {
            fingers,
            fingertips,
            object: Object {
                mass: file.object.m_o,
                initial_pose: Isometry3::translation(file.object.x_o, 0.0, 0.0),
                contacts,
            },
            controller: ControllerParameters {
                position_gain: file.controller.Kp,
                velocity_gain: file.controller.Kv,
                gamma_mode: file.controller.gamma_mode,
                period: file.controller.T_c,
            },
            trajectory: TrapezoidalTrajectory {
                x_start: file.object.x_o,
                x_travel: file.trajectory.x_travel,
                t_move: file.trajectory.t_move,
                accel_fraction: file.trajectory.accel_fraction,
                t_start: file.trajectory.t_start,
            },
        };
        if let Some(forces) = &file.fingertips.grasp_force {
            parameters
                .set_initial_deformations_from_grasp_forces(forces)
                .map_err(parameter)?;
        }
        parameters.validate().map_err(parameter)?;
        if !(file.t_stop.is_finite() && file.t_stop > 0.0) {
            return Err(parameter(ParameterError::OutOfRange {
                name: "t_stop".into(),
                value: file.t_stop,
                bound: "must be > 0 s".into(),
            }));
        }
        Ok(Scenario {
            name: file.name,
            description: file.description,
            notes: file.notes,
            t_stop: file.t_stop,
            parameters,
        })
    }
}
