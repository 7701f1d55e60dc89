//! Reference results in the layout of the FMI cross-check repository
//! (`fmus/<version>/<cs|me>/<platform>/softfinger/<version>/<Model>/`), one tree per FMI version
//! and interface ([`TREES`]): for every unit its FMU, the reference result `<Model>_ref.csv`, the
//! experiment `<Model>_ref.opt`, the input `<Model>_in.csv` when the unit has inputs, and a
//! `ReadMe.md`. The Co-Simulation trees hold every model of [`MODELS`]; the Model Exchange trees
//! the models whose unit declares Model Exchange.
//!
//! The cross-check rules (version 4.1, the repository's last) define the layout for FMI 1.0 and
//! 2.0 only, with the platforms `c-code`, `darwin64`, `linux32`, `linux64`, `win32` and `win64`.
//! The 3.0 trees follow the same layout with the FMI 3.0 platform tuple `x86_64-linux`, the
//! directory the FMU's binary is under.
//!
//! The references are computed by the physics core directly, never through the FMI ABI, for
//! the paper's case A over 1.6 s, one row per control period T_c:
//!
//! - `SoftFingerManipulation`: the closed loop's samples ([`ClosedLoop::run`]);
//! - `TrapezoidalTrajectory`: the planner's x_d, v_d, a_d at each sample instant;
//! - `SoftFingerHand`: the plant driven by the closed loop's torques, tau_k held over
//!   [t_k, t_k + T_c) (its accelerations a_f at t_k with tau_k, their direct feedthrough). The
//!   plant propagates exactly between contact events, so its samples are the continuous
//!   trajectory that a Model Exchange importer integrates; only the input file's form differs
//!   (a step at every t_k: each instant twice, the value held up to it, then the new one);
//! - `SoftFingerController`: the controller fed the closed loop's measurements; at t_k its
//!   outputs are those after the inputs of row t_k are set (direct feedthrough).

use std::path::{Path, PathBuf};

use softfinger::controller::{ControllerModel, Measurement};
use softfinger::plant::{PlantData, PlantModel};
use softfinger::trajectory::Reference;
use softfinger::{ClosedLoop, ContactLaw, Parameters, Sample};
use softfinger_fmu::declaration::{Causality, Declaration};
use softfinger_fmu::registry::unit_by_identifier;

mod layout;

pub use layout::{model_directory, Interface, Tree, Version, MODELS, TOOL, TREES, VERSION};

use crate::cargo::target_directory;
use crate::error::PackageError;

/// Start of the reference experiment (s).
pub const START_TIME: f64 = 0.0;
/// End of the reference experiment (s): the paper's 1.6 s move.
pub const STOP_TIME: f64 = 1.6;
/// Relative tolerance written into the Co-Simulation trees' `_ref.opt`. The units propagate
/// exactly (matrix exponentials between contact events), so no solver uses it.
pub const RELATIVE_TOLERANCE: f64 = 1e-6;
/// Relative tolerance written into the Model Exchange trees' `_ref.opt`, for the importer's
/// variable-step solver: the references are exact, so a tight one (the tolerance the
/// repository's Model Exchange tests integrate the hand with).
pub const MODEL_EXCHANGE_RELATIVE_TOLERANCE: f64 = 1e-12;

/// Where the cross-check tree is written: `<target>/cross-check`.
pub fn cross_check_directory() -> PathBuf {
    target_directory().join("cross-check")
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

    /// The same inputs as steps at the sample instants, the form the rules give for a
    /// discontinuous input (their importers interpolate linearly between rows): every t_k
    /// after the first appears twice, first with the values of row k - 1 (held up to t_k), then
    /// with those of row k.
    fn steps(&self) -> Table {
        let mut rows = Vec::with_capacity(2 * self.rows.len());
        for (index, row) in self.rows.iter().enumerate() {
            if let Some(previous) = index.checked_sub(1).map(|previous| &self.rows[previous]) {
                let mut held = previous.clone();
                held[0] = row[0];
                rows.push(held);
            }
            rows.push(row.clone());
        }
        Table {
            header: self.header.clone(),
            rows,
        }
    }

    /// The CSV text as the rules' Appendix B asks: the header of variable names in double
    /// quotes, then one line per row with every value in the shortest form that reads back to
    /// the same f64 (full precision).
    fn to_csv(&self) -> String {
        let quoted: Vec<String> = self
            .header
            .iter()
            .map(|name| format!("\"{name}\""))
            .collect();
        let mut text = quoted.join(",");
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
fn plant_row(plant: &PlantModel, state: &PlantData, time: f64) -> Row {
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
                 torques: at t_k the outputs are the plant's state with tau_k (the inputs of \
                 t_k in `SoftFingerHand_in.csv`), then tau_k is held for one control period. \
                 The plant propagates exactly (matrix exponentials between contact events), so \
                 the rows are samples of its continuous trajectory",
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

/// `<Model>_ref.opt` of a tree, with the rules' four required keys: for Co-Simulation the
/// communication step `step_size`; for Model Exchange step 0 (a variable-step solver, as the
/// rules write it), the solver's tolerance, and the optional `OutputIntervalLength` of the
/// reference rows.
fn options(interface: Interface, step_size: f64) -> String {
    let common = format!("StartTime, {START_TIME:?}\nStopTime, {STOP_TIME:?}\n");
    match interface {
        Interface::CoSimulation => {
            format!("{common}StepSize, {step_size:?}\nRelTol, {RELATIVE_TOLERANCE:e}\n")
        }
        Interface::ModelExchange => format!(
            "{common}StepSize, 0.0\nRelTol, {MODEL_EXCHANGE_RELATIVE_TOLERANCE:e}\n\
             OutputIntervalLength, {step_size:?}\n"
        ),
    }
}

/// What a ReadMe says of `interface` for `model` at `step_size` (s): the interface's name,
/// the experiment, the form of the inputs table and how the reference is reproduced.
fn interface_texts(
    interface: Interface,
    model: &str,
    step_size: f64,
) -> (&'static str, String, String, String) {
    match interface {
        Interface::CoSimulation => (
            "Co-Simulation",
            format!("communication step {step_size} s (the control period)"),
            "one row per communication point. The value of row t_k is held over the step from \
             t_k: an importer sets the inputs of row t_k at the communication point t_k, then \
             reads the outputs, then steps"
                .to_owned(),
            format!(
                "simulating the FMU with the settings of `{model}_ref.opt` reproduces it to \
                 round-off (the repository's tests require 1e-12 on every column)"
            ),
        ),
        Interface::ModelExchange => (
            "Model Exchange",
            format!(
                "integrated by the importer's variable-step solver, output every {step_size} s"
            ),
            format!(
                "as steps: the value given at t_k holds from t_k to t_k + {step_size} s, and \
                 every t_k after the start appears twice, with the value before and the value \
                 after the step, so that an importer that interpolates linearly between rows \
                 (the rules) applies the held inputs and finds an input event at every t_k. \
                 The reference at t_k is after that event"
            ),
            format!(
                "integrating the FMU with the settings of `{model}_ref.opt` (CVode at RelTol \
                 {MODEL_EXCHANGE_RELATIVE_TOLERANCE:e}, absolute tolerance RelTol times each \
                 state's nominal) reproduces it to the solver's accuracy (the repository's tests, \
                 with fmpy's CVode: every column within 1e-5 of its largest magnitude, x_o \
                 within 1e-8 m, contact exactly)"
            ),
        ),
    }
}

/// The ReadMe.md of one model in `tree`.
fn read_me(
    reference: &ModelReference,
    declaration: &Declaration,
    tree: Tree,
    step_size: f64,
) -> String {
    let model = reference.model;
    let (interface, experiment, input_form, reproduction) =
        interface_texts(tree.interface, model, step_size);
    let input = match &reference.inputs {
        Some(table) => format!(
            "`{model}_in.csv` holds the inputs ({names}; a Boolean input as 1 for true, 0 for \
             false), {input_form}.",
            names = table.header[1..].join(", ")
        ),
        None => "The unit has no inputs.".to_owned(),
    };
    format!(
        "# {model}\n\nFMI {version} {interface}. {description}.\n\nPaper: {paper}.\n\n\
         ## The case simulated\n\nThe paper's case A with every parameter at its default \
         (`Parameters::paper_case_a()`: K = 500 N/m, B = 0, gamma_mode = 1 model, Kp = 50, \
         Kv = 0.012, T_c = 2 ms), from {start} s to {stop} s, {experiment}, no start values \
         set.\n\n{input}\n\n\
         ## How the references were made\n\n`{model}_ref.csv` (time and every output, one row \
         per {step_size} s, every value written with the shortest decimal form that reads back \
         to the same double) was computed by {method}. It was written by `fmu-build` \
         (softfinger {tool_version}) without going through the FMI interface; {reproduction}.\n",
        version = tree.version.number(),
        description = declaration.description,
        paper = declaration.paper_reference,
        start = START_TIME,
        stop = STOP_TIME,
        method = reference.method,
        tool_version = VERSION,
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

/// Writes every tree of [`TREES`] into `root`, copying the FMUs from where `fmu-build` wrote
/// them under `output`, and returns the model directories.
pub fn write_cross_check(output: &Path, root: &Path) -> Result<Vec<PathBuf>, PackageError> {
    let step_size = Parameters::paper_case_a().controller.period;
    let references = references()?;
    let mut written = Vec::new();
    for tree in TREES {
        for model in tree.models()? {
            let reference = references
                .iter()
                .find(|reference| reference.model == model)
                .ok_or(PackageError::UnitMissing(model))?;
            written.push(write_model(
                &tree.version.fmu_directory(output),
                root,
                tree,
                reference,
                step_size,
            )?);
        }
    }
    Ok(written)
}

/// Writes one model's directory of `tree` and returns it.
fn write_model(
    fmu_directory: &Path,
    root: &Path,
    tree: Tree,
    reference: &ModelReference,
    step_size: f64,
) -> Result<PathBuf, PackageError> {
    let model = reference.model;
    let declaration = unit_by_identifier(model)
        .ok_or(PackageError::UnitMissing(model))?
        .declaration();
    let directory = model_directory(root, tree, model);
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
        options(tree.interface, step_size).as_bytes(),
    )?;
    let inputs = directory.join(format!("{model}_in.csv"));
    match (&reference.inputs, tree.interface) {
        (Some(table), Interface::CoSimulation) => write_file(&inputs, table.to_csv().as_bytes())?,
        (Some(table), Interface::ModelExchange) => {
            write_file(&inputs, table.steps().to_csv().as_bytes())?
        }
        (None, _) => match std::fs::remove_file(&inputs) {
            Err(error) if error.kind() != std::io::ErrorKind::NotFound => {
                return Err(PackageError::Io(inputs, error))
            }
            _ => {}
        },
    }
    write_file(
        &directory.join("ReadMe.md"),
        read_me(reference, declaration, tree, step_size).as_bytes(),
    )?;
    Ok(directory)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_options_are_the_rules_four_keys() {
        assert_eq!(
            options(Interface::CoSimulation, 0.002),
            "StartTime, 0.0\nStopTime, 1.6\nStepSize, 0.002\nRelTol, 1e-6\n"
        );
        assert_eq!(
            options(Interface::ModelExchange, 0.002),
            "StartTime, 0.0\nStopTime, 1.6\nStepSize, 0.0\nRelTol, 1e-12\n\
             OutputIntervalLength, 0.002\n"
        );
    }

    #[test]
    fn steps_repeat_each_instant_with_the_value_held_up_to_it() {
        let table = Table {
            header: vec!["time".to_owned(), "tau[1]".to_owned()],
            rows: vec![vec![0.0, 1.0], vec![0.5, 2.0], vec![1.0, 3.0]],
        };
        assert_eq!(
            table.steps().to_csv(),
            "\"time\",\"tau[1]\"\n0,1\n0.5,1\n0.5,2\n1,2\n1,3\n"
        );
    }

    #[test]
    fn the_model_exchange_trees_hold_the_hand_only() {
        for tree in TREES {
            let models = tree.models().expect("every model is registered");
            match tree.interface {
                Interface::CoSimulation => assert_eq!(models, MODELS, "{tree:?}"),
                Interface::ModelExchange => assert_eq!(models, ["SoftFingerHand"], "{tree:?}"),
            }
        }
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
