//! Reference results in the layout of the FMI cross-check repository
//! (`fmus/2.0/cs/linux64/softfinger/<version>/<Model>/`): for every unit its FMU, the reference
//! result `<Model>_ref.csv`, the experiment `<Model>_ref.opt`, the input `<Model>_in.csv` when
//! the unit has inputs, and a `ReadMe.md`.
//!
//! The references are computed by the physics core directly, never through the FMI ABI, for
//! the paper's case A over 1.6 s, one row per control period T_c:
//!
//! - `SoftFingerManipulation`: the closed loop's samples ([`ClosedLoop::run`]);
//! - `TrapezoidalTrajectory`: the planner's x_d, v_d, a_d at each sample instant;
//! - `SoftFingerHand`: the plant driven by the closed loop's torques, tau_k held over
//!   [t_k, t_k + T_c) (its accelerations a_f at t_k with tau_k, their direct feedthrough);
//! - `SoftFingerController`: the controller fed the closed loop's measurements; at t_k its
//!   outputs are those after the inputs of row t_k are set (direct feedthrough).

use std::path::{Path, PathBuf};

use softfinger::controller::{ControllerModel, Measurement};
use softfinger::plant::{PlantModel, PlantState};
use softfinger::trajectory::Reference;
use softfinger::{ClosedLoop, ContactLaw, Parameters, Sample};
use softfinger_fmu::declaration::{Causality, Declaration};
use softfinger_fmu::registry::unit_by_identifier;

use crate::cargo::target_directory;
use crate::error::PackageError;

/// The exporting tool's name in the layout.
pub const TOOL: &str = "softfinger";
/// The exporting tool's version in the layout: the workspace's crate version.
pub const VERSION: &str = env!("CARGO_PKG_VERSION");
/// Start of the reference experiment (s).
pub const START_TIME: f64 = 0.0;
/// End of the reference experiment (s): the paper's 1.6 s move.
pub const STOP_TIME: f64 = 1.6;
/// Relative tolerance written into `_ref.opt`. The units propagate exactly (matrix
/// exponentials between contact events), so no solver uses it.
pub const RELATIVE_TOLERANCE: f64 = 1e-6;
/// The units whose references are written, in this order.
pub const MODELS: [&str; 4] = [
    "SoftFingerManipulation",
    "SoftFingerHand",
    "SoftFingerController",
    "TrapezoidalTrajectory",
];

/// Where the cross-check tree is written: `<target>/cross-check`.
pub fn cross_check_directory() -> PathBuf {
    target_directory().join("cross-check")
}

/// The directory of one model in a cross-check tree rooted at `root`.
pub fn model_directory(root: &Path, model: &str) -> PathBuf {
    root.join("fmus")
        .join("2.0")
        .join("cs")
        .join("linux64")
        .join(TOOL)
        .join(VERSION)
        .join(model)
}

/// Values by variable name at one sample instant; `time` among them.
type Row = Vec<(String, f64)>;

/// The value of the variable `name` in `row`; none is an error that names the model and the
/// variable.
fn value(model: &'static str, row: &Row, name: &str) -> Result<f64, PackageError> {
    row.iter()
        .find(|(column, _)| column == name)
        .map(|(_, value)| *value)
        .ok_or_else(|| PackageError::MissingReference(model, name.to_owned()))
}

/// A CSV table: the header (time first) and the rows.
struct Table {
    header: Vec<String>,
    rows: Vec<Vec<f64>>,
}

impl Table {
    /// The columns `time` and `names` of `rows`; a name without a value is an error that names
    /// the model and the variable.
    fn select(model: &'static str, names: &[String], rows: &[Row]) -> Result<Table, PackageError> {
        let mut header = vec!["time".to_owned()];
        header.extend(names.iter().cloned());
        let rows = rows
            .iter()
            .map(|row| {
                header
                    .iter()
                    .map(|name| value(model, row, name))
                    .collect::<Result<Vec<f64>, PackageError>>()
            })
            .collect::<Result<Vec<Vec<f64>>, PackageError>>()?;
        Ok(Table { header, rows })
    }

    /// The CSV text: header of variable names, then one line per row with every value in the
    /// shortest form that reads back to the same f64 (full precision).
    fn to_csv(&self) -> String {
        let mut text = self.header.join(",");
        text.push('\n');
        for row in &self.rows {
            let line: Vec<String> = row.iter().map(|value| value.to_string()).collect();
            text.push_str(&line.join(","));
            text.push('\n');
        }
        text
    }
}

/// The names of a unit's variables of one causality, in declaration order.
fn names(declaration: &Declaration, causality: Causality) -> Vec<String> {
    declaration
        .variables
        .iter()
        .filter(|variable| variable.causality == causality)
        .map(|variable| variable.name.clone())
        .collect()
}

fn boolean(value: bool) -> f64 {
    if value {
        1.0
    } else {
        0.0
    }
}

/// The closed loop's sample as a row (contact as 0 or 1).
fn sample_row(sample: &Sample) -> Row {
    Sample::column_names(sample.tau.len())
        .into_iter()
        .zip(sample.values())
        .collect()
}

/// What the hand shows of the plant in `state` (its torques held) at `time`, computed by the
/// plant model.
fn plant_row(plant: &PlantModel, state: &PlantState, time: f64) -> Row {
    let (object_position, object_velocity) = plant.object_motion(state);
    let layout = plant.layout();
    let mut rate = vec![0.0; plant.continuous_state_count()];
    plant.continuous_rate(state, &mut rate);
    let mut indicators = vec![0.0; plant.contact_indicator_count()];
    plant.contact_indicators(state, &mut indicators);
    let mut row = vec![
        ("time".to_owned(), time),
        ("x_o".to_owned(), object_position),
        ("v_o".to_owned(), object_velocity),
        ("a_o".to_owned(), plant.object_acceleration(state)),
    ];
    for i in 0..plant.finger_count() {
        let finger = i + 1;
        let (position, velocity) = plant.finger_motion(state, i);
        let transmission = plant.transmission(i);
        row.extend([
            (format!("x_f[{finger}]"), position),
            (format!("phi[{finger}]"), position / transmission),
            (format!("phi_dot[{finger}]"), velocity / transmission),
            (format!("d[{finger}]"), plant.deformation_of(state, i).0),
            (format!("f_c[{finger}]"), plant.contact_force(state, i)),
            (
                format!("contact[{finger}]"),
                boolean(plant.in_contact(state, i)),
            ),
            (format!("v_f[{finger}]"), velocity),
            (format!("a_f[{finger}]"), rate[layout.finger_velocity(i)]),
            (format!("compression[{finger}]"), indicators[2 * i]),
            (
                format!("compressive_force[{finger}]"),
                indicators[2 * i + 1],
            ),
        ]);
    }
    row
}

/// The plant driven by the torques of `samples`: tau_k set at t_k and held over one control
/// period, as the hand FMU holds its inputs over a communication step of T_c.
fn hand_rows(parameters: &Parameters, samples: &[Sample]) -> Result<Vec<Row>, PackageError> {
    let plant = PlantModel::new(
        parameters,
        ContactLaw::Unilateral,
        parameters.controller.period,
    )
    .map_err(|error| PackageError::InvalidCase(error.to_string()))?;
    let mut state = plant.initial_state(parameters);
    let mut rows = Vec::with_capacity(samples.len());
    for sample in samples {
        // Set first: a_f at t_k feeds tau_k through, as the FMU's after the inputs of t_k.
        for (i, &torque) in sample.tau.iter().enumerate() {
            plant.set_torque(&mut state, i, torque);
        }
        rows.push(plant_row(&plant, &state, sample.time));
        plant
            .advance(&mut state, parameters.controller.period)
            .map_err(|error| PackageError::InvalidCase(error.to_string()))?;
    }
    Ok(rows)
}

/// The controller fed the inputs of `inputs` row by row: at t_k its outputs for the inputs of
/// row k, from the memory the rows before left (what the FMU shows at t_k once the inputs of
/// t_k are set; the step from t_k commits that sample). The fingertip velocity is D phi_dot,
/// as the FMU turns its input phi_dot into it.
fn controller_rows(parameters: &Parameters, inputs: &[Row]) -> Result<Vec<Row>, PackageError> {
    const MODEL: &str = "SoftFingerController";
    let controller = ControllerModel::new(parameters);
    let mut memory = controller.initial_state();
    let fingers = parameters.finger_count();
    let per_finger = |input: &Row, name: &str| -> Result<Vec<f64>, PackageError> {
        (1..=fingers)
            .map(|finger| value(MODEL, input, &format!("{name}[{finger}]")))
            .collect()
    };
    let mut torque = vec![0.0; fingers];
    let mut tau_gamma = vec![0.0; fingers];
    let mut rows = Vec::with_capacity(inputs.len());
    for input in inputs {
        let finger_velocity: Vec<f64> = per_finger(input, "phi_dot")?
            .iter()
            .zip(&parameters.fingers)
            .map(|(angular_velocity, finger)| finger.transmission * angular_velocity)
            .collect();
        let contact_force = per_finger(input, "f_c")?;
        let in_contact: Vec<bool> = per_finger(input, "contact")?
            .iter()
            .map(|&contact| contact != 0.0)
            .collect();
        let measurement = Measurement {
            object_position: value(MODEL, input, "x_o")?,
            object_velocity: value(MODEL, input, "v_o")?,
            finger_velocity: &finger_velocity,
            contact_force: &contact_force,
            in_contact: &in_contact,
        };
        let reference = Reference {
            position: value(MODEL, input, "x_d")?,
            velocity: value(MODEL, input, "v_d")?,
            acceleration: value(MODEL, input, "a_d")?,
        };
        let output = controller.compute(
            &mut memory,
            &measurement,
            &reference,
            &mut torque,
            &mut tau_gamma,
        );
        let mut row = vec![
            ("time".to_owned(), value(MODEL, input, "time")?),
            ("e_o".to_owned(), output.tracking_error),
        ];
        for i in 0..fingers {
            row.push((format!("tau[{}]", i + 1), torque[i]));
            row.push((format!("tau_gamma[{}]", i + 1), tau_gamma[i]));
        }
        rows.push(row);
    }
    Ok(rows)
}

/// The planner's desired motion at the sample instants.
fn trajectory_rows(parameters: &Parameters, samples: &[Sample]) -> Vec<Row> {
    samples
        .iter()
        .map(|sample| {
            let desired = parameters.trajectory.evaluate(sample.time);
            vec![
                ("time".to_owned(), sample.time),
                ("x_d".to_owned(), desired.position),
                ("v_d".to_owned(), desired.velocity),
                ("a_d".to_owned(), desired.acceleration),
            ]
        })
        .collect()
}

/// One model's reference: its input (when it has inputs), its output and what the ReadMe says
/// about how they were made.
struct ModelReference {
    model: &'static str,
    inputs: Option<Table>,
    outputs: Table,
    method: &'static str,
}

/// The references of every model in [`MODELS`] for case A.
fn references() -> Result<Vec<ModelReference>, PackageError> {
    let parameters = Parameters::paper_case_a();
    let closed_loop = ClosedLoop::new(&parameters, ContactLaw::Unilateral)
        .map_err(|error| PackageError::InvalidCase(error.to_string()))?;
    let samples = closed_loop.run(STOP_TIME - START_TIME);
    let sample_rows: Vec<Row> = samples.iter().map(sample_row).collect();
    let mut references = Vec::new();
    for model in MODELS {
        let declaration = unit_by_identifier(model)
            .ok_or(PackageError::UnitMissing(model))?
            .declaration();
        let input_names = names(declaration, Causality::Input);
        let output_names = names(declaration, Causality::Output);
        let (output_rows, method) = match model {
            "SoftFingerManipulation" => (
                sample_rows.clone(),
                "the closed loop of the physics core (`ClosedLoop::run`), one sample per \
                 control period; every output at t_k is the loop's sample k, with the torque \
                 tau_k that the controller computed at t_k",
            ),
            "SoftFingerHand" => (
                hand_rows(&parameters, &samples)?,
                "the plant model of the physics core (`PlantModel`) driven by the closed loop's \
                 torques: at t_k the outputs are the plant's state, then tau_k (row t_k of \
                 `SoftFingerHand_in.csv`) is held for one control period. An importer sets \
                 tau[i] of row t_k at the communication point t_k and steps by 2 ms",
            ),
            "SoftFingerController" => (
                controller_rows(&parameters, &sample_rows)?,
                "the controller model of the physics core (`ControllerModel::compute`) fed the \
                 closed loop's measurements and desired motion of each sample instant (row t_k \
                 of `SoftFingerController_in.csv`). The outputs have direct feedthrough: the \
                 reference at t_k is what the FMU shows after the inputs of row t_k are set at \
                 the communication point t_k, before the step from t_k (which commits that \
                 sample). A master that reads the outputs at t_k before it sets that row's \
                 inputs sees the outputs for the previous row's inputs instead",
            ),
            "TrapezoidalTrajectory" => (
                trajectory_rows(&parameters, &samples),
                "the task planner of the physics core (`TrapezoidalTrajectory::evaluate`) at \
                 each sample instant",
            ),
            other => return Err(PackageError::UnitMissing(other)),
        };
        let inputs = if input_names.is_empty() {
            None
        } else {
            Some(Table::select(model, &input_names, &sample_rows)?)
        };
        references.push(ModelReference {
            model,
            inputs,
            outputs: Table::select(model, &output_names, &output_rows)?,
            method,
        });
    }
    Ok(references)
}

/// `<Model>_ref.opt` as the cross-check rules define it.
fn options(step_size: f64) -> String {
    format!(
        "StartTime, {START_TIME:?}\nStopTime, {STOP_TIME:?}\nStepSize, {step_size:?}\nRelTol, \
         {RELATIVE_TOLERANCE:e}\n"
    )
}

/// The ReadMe.md of one model.
fn read_me(reference: &ModelReference, declaration: &Declaration, step_size: f64) -> String {
    let input = match &reference.inputs {
        Some(table) => format!(
            "`{model}_in.csv` holds the inputs ({names}), one row per communication point; \
             Boolean inputs are 1 (true) or 0 (false). The value of row t_k is held over the \
             step from t_k.",
            model = reference.model,
            names = table.header[1..].join(", ")
        ),
        None => "The unit has no inputs.".to_owned(),
    };
    format!(
        "# {model}\n\n{description}.\n\nPaper: {paper}.\n\n\
         ## The case simulated\n\nThe paper's case A with every parameter at its default \
         (`Parameters::paper_case_a()`: K = 500 N/m, B = 0, gamma_mode = 1 model, Kp = 50, \
         Kv = 0.012, T_c = 2 ms), from {start} s to {stop} s, communication step {step} s \
         (the control period), no start values set.\n\n{input}\n\n\
         ## How the references were made\n\n`{model}_ref.csv` (time and every output, one row \
         per {step} s, every value written with the shortest decimal form that reads back to \
         the same double) was computed by {method}. It was written by `fmu-build` \
         (softfinger {version}) without going through the FMI interface; simulating the FMU \
         with the settings of `{model}_ref.opt` reproduces it to round-off (the repository's \
         tests require 1e-12 on every column).\n",
        model = reference.model,
        description = declaration.description,
        paper = declaration.paper_reference,
        start = START_TIME,
        stop = STOP_TIME,
        step = step_size,
        method = reference.method,
        version = VERSION,
    )
}

/// Writes `contents` to `path` through a per-process temporary file and a rename.
fn write_file(path: &Path, contents: &[u8]) -> Result<(), PackageError> {
    let temporary = path.with_extension(format!(
        "{}.{}.partial",
        path.extension()
            .and_then(|extension| extension.to_str())
            .unwrap_or(""),
        std::process::id()
    ));
    std::fs::write(&temporary, contents)
        .map_err(|error| PackageError::Io(temporary.clone(), error))?;
    std::fs::rename(&temporary, path).map_err(|error| PackageError::Io(path.to_path_buf(), error))
}

/// Writes the cross-check tree of every model into `root`, copying the FMUs from
/// `fmu_directory`, and returns the model directories.
pub fn write_cross_check(fmu_directory: &Path, root: &Path) -> Result<Vec<PathBuf>, PackageError> {
    let step_size = Parameters::paper_case_a().controller.period;
    let mut written = Vec::new();
    for reference in references()? {
        let model = reference.model;
        let declaration = unit_by_identifier(model)
            .ok_or(PackageError::UnitMissing(model))?
            .declaration();
        let directory = model_directory(root, model);
        std::fs::create_dir_all(&directory)
            .map_err(|error| PackageError::Io(directory.clone(), error))?;
        let fmu = fmu_directory.join(format!("{model}.fmu"));
        let contents = std::fs::read(&fmu).map_err(|error| PackageError::Io(fmu.clone(), error))?;
        write_file(&directory.join(format!("{model}.fmu")), &contents)?;
        write_file(
            &directory.join(format!("{model}_ref.csv")),
            reference.outputs.to_csv().as_bytes(),
        )?;
        write_file(
            &directory.join(format!("{model}_ref.opt")),
            options(step_size).as_bytes(),
        )?;
        let inputs = directory.join(format!("{model}_in.csv"));
        match &reference.inputs {
            Some(table) => write_file(&inputs, table.to_csv().as_bytes())?,
            None => match std::fs::remove_file(&inputs) {
                Err(error) if error.kind() != std::io::ErrorKind::NotFound => {
                    return Err(PackageError::Io(inputs, error))
                }
                _ => {}
            },
        }
        write_file(
            &directory.join("ReadMe.md"),
            read_me(&reference, declaration, step_size).as_bytes(),
        )?;
        written.push(directory);
    }
    Ok(written)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_options_are_the_rules_four_keys() {
        assert_eq!(
            options(0.002),
            "StartTime, 0.0\nStopTime, 1.6\nStepSize, 0.002\nRelTol, 1e-6\n"
        );
    }

    #[test]
    fn a_missing_fmu_is_a_clear_error() {
        let directory =
            std::env::temp_dir().join(format!("fmu-build-cross-check-{}", std::process::id()));
        let error = write_cross_check(&directory.join("no-fmus"), &directory).unwrap_err();
        let _ = std::fs::remove_dir_all(&directory);
        assert!(
            error.to_string().contains("SoftFingerManipulation.fmu"),
            "{error}"
        );
    }
}
