//! `softfinger`: the command-line program of the soft-fingertip manipulation core. It runs a
//! scenario file through the closed loop of Fig. 2 (CSV, plot, metrics), reproduces the paper's
//! figures and summary for every case, prints the linear analysis of a scenario or hand file, runs parameter
//! studies, runs any hand file through the general n_f-finger model, and animates runs in 3D.
#![forbid(unsafe_code)]

// The crate root is src/bin/softfinger.rs (Cargo.toml), so its modules live in
// src/bin/softfinger/ by explicit path.

#[path = "softfinger/analyse.rs"]
mod analyse;
#[path = "softfinger/error.rs"]
mod error;
#[path = "softfinger/hand.rs"]
mod hand;
#[path = "softfinger/hand_analyse.rs"]
mod hand_analyse;
#[path = "softfinger/hand_import.rs"]
mod hand_import;
#[path = "softfinger/hand_sweep.rs"]
mod hand_sweep;
#[path = "softfinger/heat_map.rs"]
mod heat_map;
#[path = "softfinger/paper.rs"]
mod paper;
#[path = "softfinger/plots.rs"]
mod plots;
#[path = "softfinger/pole_plot.rs"]
mod pole_plot;
#[path = "softfinger/run.rs"]
mod run;
#[path = "softfinger/sweep.rs"]
mod sweep;
#[path = "softfinger/sweep_output.rs"]
mod sweep_output;
#[path = "softfinger/table.rs"]
mod table;
#[path = "softfinger/view.rs"]
mod view;

use std::io::Write;
use std::path::PathBuf;
use std::process::ExitCode;

use clap::{Args, Parser, Subcommand};
use softfinger::hand_sweep::LaneCount;

use crate::error::{CliError, CliResult};

/// Exit code of every failure, bad command lines included (clap uses 2 as well).
const FAILURE: u8 = 2;

#[derive(Debug, Parser)]
#[command(
    name = "softfinger",
    version,
    about = "Soft-fingertip manipulation (B.-H. Kim): run scenarios, reproduce the paper's figures, analyse the loop",
    long_about = "Soft-fingertip manipulation (B.-H. Kim, \"Motion Analysis of Soft-Fingertip \
        Manipulation Tasks\"): the planar two-finger hand with soft fingertips, the sampled \
        dynamic manipulation controller of eq. (33) and the trapezoidal task planner.\n\n\
        Scenarios are TOML files (see examples/scenarios/). Every quantity is in SI units and \
        named as in the CSV columns: time, x_o, x_d, e_o, x_f[i], d[i], f_c[i], tau[i], \
        gamma[i], tau_gamma[i], ...\n\n\
        Errors are printed as `error: ...` and end the program with exit code 2."
)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Debug, Subcommand)]
enum Command {
    /// Run one scenario and print its metrics; optionally write the samples as CSV and a plot
    #[command(
        long_about = "Run one scenario through the closed loop (unilateral contacts) from \
        t = 0 to t_stop and print the metrics over the move: max and RMS tracking error e_o, the \
        deformation swing in the first and last 0.4 s of the move and its growth ratio, contact \
        loss, and the peak joint torque and fundamental gamma."
    )]
    Run(RunArguments),
    /// Run every case of the paper and write its figures, CSVs and a markdown summary
    #[command(
        long_about = "Run the cases case-a, case-b, case-c, case-c-gamma, case-d and case-e \
        and write into DIR: each case's CSV, the PNG figures that correspond to the paper's Figs. \
        4-11 and 14-16 (fig04-trajectory-k500.png ... fig16-deformation-experiment.png), and \
        summary.md with the tracking, deformation and contact metrics and the sampled-data \
        stability of every case. Prints the path of every file written."
    )]
    Paper(PaperArguments),
    /// Print the linear analysis of a scenario's or hand file's closed loop for every gamma mode
    #[command(
        long_about = "For the scenario's parameters and each gamma mode (none, model, \
        planned, delayed): the continuous closed-loop characteristic polynomial with its roots, \
        and the dominant sampled-data poles at T_c with their modulus and equivalent continuous \
        s = ln(z)/T_c, the spectral radius and the growth rate. The scenario's own mode is \
        marked.\n\n\
        For a hand file (a TOML file with [[fingers]], see examples/hands/): the general \
        closed loop's one-period map (sample, then the plant over T_c), linearised about the \
        initial grasp with the reference held there by central differences of whole periods; \
        per gamma mode the dominant eigenvalues z with their growth rate ln|z|/T_c (1/s), \
        frequency arg z/(2 pi T_c) (Hz) and the coordinates their eigenvectors live in (joint \
        positions and rates, object position, rotation and twist, controller memory), every \
        eigenvalue outside the unit circle, the spectral radius and the verdict. Values nothing \
        reads (a torsion state without torsional stiffness, another mode's memory) are left \
        out as neutral.\n\n\
        --plot FILE draws the eigenvalues of every mode in the z plane (with the unit circle) \
        and as s = ln(z)/T_c into a PNG."
    )]
    Analyse(AnalyseArguments),
    /// Run a parameter study (grid or seeded random samples) on all cores
    #[command(
        long_about = "Run the sweep file's base scenario once per combination of its axes \
        (a [grid]) or per random sample (a [random] section with a seed), on all cores, with a \
        progress bar and an ETA. Writes into DIR: runs.csv (one row per run: the run index, the \
        axis values in SI units, gamma_mode as its code, and the metrics max_tracking_error (m), \
        rms_tracking_error (m), swing_first (m), swing_last (m), growth_ratio (1), contact_lost \
        (0 or 1), contact_lost_at (s, empty if never), peak_torque (N m), peak_gamma (N m)), \
        sweep.png (the metrics against the first axis, one line per combination of the other \
        axes), summary.md and, for grids of two or more axes, stability-map-N.png (the growth \
        ratio over the first two axes, one map per combination of the others). Files are written to a temporary name and renamed, so a failed \
        run leaves nothing half-written. See examples/sweeps/softness.toml.\n\n\
        When the base is a hand file (examples/hands/), the axes are its key paths \
        (fingers[*].fingertip.friction or fingers[i]... for one finger, \
        fingers[*].fingertip.torsional_friction, fingers[*].fingertip.stiffness_scale, \
        fingers[*].fingertip.damping_scale, object.mass, controller.internal_force, \
        controller.grasp_bandwidth, controller.position_gain and controller.velocity_gain \
        (or [k] for one active DOF), controller.gamma_mode, controller.slip_threshold), t_stop \
        overrides the task's duration, and every run is the hand's task through the general \
        closed loop. Writes runs.csv (run, axis values, min_friction_margin (1), \
        slip_risk_samples (samples with a fingertip at slip risk), min_normal_force (N), \
        max_position_error (m), max_rotation_error (rad), max_error_<dof> (m or rad) per active \
        DOF, samples, diverged (0 or 1), diverged_at (s, empty if not)), summary.md and, for \
        grids of two or more axes, grasp-map-N.png (the smallest friction margin over the \
        first two axes, slip-risk and diverged runs marked) and tracking-map-N.png. See \
        examples/sweeps/spatial-grasp.toml."
    )]
    Sweep(SweepArguments),
    /// Run a hand file (any number of fingers) through the general closed loop
    #[command(
        long_about = "Run a hand description file (TOML, see examples/hands/ and \
        docs/general-model.md) through the general closed loop: task planner, the controller of \
        eq. (33) in the file's gamma mode (or --gamma), and the n_f-finger plant with 4-DOF soft \
        contacts, over the file's task duration (or --t-stop). Prints the largest and final \
        tracking error per object DOF and, per fingertip, the smallest normal force and \
        friction margin and the samples at slip risk; says so if the integration diverged. \
        Writes into DIR <name>-<gamma>.csv (one row per control period: time (s); per active \
        object DOF <dof>_d, <dof>, e_<dof> (m or rad); per fingertip f_n[i] (N), \
        friction_margin[i] (1), slip_risk[i] (0 or 1); per joint tau[finger.joint] (N m or N)) \
        and <name>-<gamma>.png (motion, tracking error, normal forces, friction margins, joint \
        forces)."
    )]
    Hand(HandArguments),
    /// Animate one or two runs in 3D: a self-contained HTML page and/or a GIF
    #[command(
        long_about = "Animate one run, or two side by side on a shared clock, in 3D: finger \
        links and joints, the hemispherical fingertips drawn with their deformation times a \
        factor (set on the page, shown on screen), the object, the contact forces as arrows \
        (scale in N on screen), the contact state, the desired object pose as a dashed ghost, \
        and the tracking error as a live plot. A RUN is a scenario or hand file (TOML, run \
        now, as `softfinger run` or `softfinger hand` would) or a recorded run (CSV of \
        `softfinger run --csv`, of `softfinger hand`, or fmpy's result of \
        SoftFingerManipulation or of a <Hand>Hand unit, with the project's variable names) \
        with the geometry it ran on (--scenario or --hand). --out DIR writes DIR/view.html, \
        which needs no network (its renderer is inlined); --gif FILE renders the same scene \
        off-screen into an animated GIF (25 frames per simulated second, played in real \
        time). Examples: `softfinger view examples/scenarios/case-c.toml --gamma none --gamma \
        model --out target/view`; `softfinger view run.csv --scenario case-b.toml --gif b.gif`."
    )]
    View(ViewArguments),
}

#[derive(Debug, Args)]
struct ViewArguments {
    /// One or two runs: scenario or hand files (TOML), or recorded runs (CSV)
    #[arg(required = true, num_args = 1..=2, value_name = "RUN")]
    runs: Vec<PathBuf>,
    /// Directory for view.html (created if missing)
    #[arg(long, value_name = "DIR")]
    out: Option<PathBuf>,
    /// Render the animation into this GIF file
    #[arg(long, value_name = "FILE")]
    gif: Option<PathBuf>,
    /// The scenario file a recorded planar run (CSV) ran on
    #[arg(long, value_name = "FILE", conflicts_with = "hand")]
    scenario: Option<PathBuf>,
    /// The hand file a recorded run (CSV) ran on
    #[arg(long, value_name = "FILE")]
    hand: Option<PathBuf>,
    /// Gamma mode to run the TOML files in (none, model, planned, delayed); given twice with
    /// one RUN, that run in both modes side by side
    #[arg(long, value_name = "MODE", value_parser = gamma_mode)]
    gamma: Vec<softfinger::GammaMode>,
    /// End of the runs made now (s) instead of their own
    #[arg(long, value_name = "SECONDS", value_parser = positive_seconds)]
    t_stop: Option<f64>,
    /// Factor the fingertip deformations are drawn with at the start (the page's slider
    /// changes it; limited so that no tip is drawn flatter than a tenth of its radius)
    #[arg(long, value_name = "FACTOR", default_value_t = 3.0)]
    exaggeration: f64,
}

#[derive(Debug, Args)]
#[command(args_conflicts_with_subcommands = true, subcommand_negates_reqs = true)]
struct HandArguments {
    #[command(subcommand)]
    action: Option<HandAction>,
    /// The hand file (TOML), e.g. examples/hands/planar-three-finger.toml
    #[arg(required = true)]
    hand: Option<PathBuf>,
    /// Directory for the CSV and the plot (created if missing)
    #[arg(long, value_name = "DIR", required = true)]
    out: Option<PathBuf>,
    /// Gamma mode instead of the file's: none, model, planned or delayed
    #[arg(long, value_name = "MODE", value_parser = gamma_mode)]
    gamma: Option<softfinger::GammaMode>,
    /// End of the run (s) instead of the task's duration
    #[arg(long, value_name = "SECONDS", value_parser = positive_seconds)]
    t_stop: Option<f64>,
}

#[derive(Debug, Subcommand)]
enum HandAction {
    /// Import an MJCF (MuJoCo) or URDF model into a hand file
    #[command(
        long_about = "Import an MJCF (MuJoCo) or URDF model into a hand file (docs/import.md): \
        the serial chain from the fixed palm to each --fingertip (hinge/revolute and \
        slide/prismatic joints, explicit inertials or MuJoCo's inertia from primitive geoms, \
        armature as reflected motor inertia), the soft fingertips, the object and the grasp from \
        --settings. Refuses what a hand file cannot represent (tendons, equality constraints, \
        mimic joints, closed loops, free-floating palms, other joint types, a body whose mass \
        would come from a mesh) with the element and its line; ignores actuators, sensors, \
        contact filters and visuals with one summary line."
    )]
    Import(hand_import::ImportArguments),
}

#[derive(Debug, Args)]
struct RunArguments {
    /// The scenario file (TOML), e.g. examples/scenarios/case-b.toml
    scenario: PathBuf,
    /// Write one row per control period to this CSV file: header = the column names
    /// (time, x_o, ..., tau_gamma[2]), values in full precision
    #[arg(long, value_name = "FILE")]
    csv: Option<PathBuf>,
    /// Draw the run into this PNG file: position, tracking error, deformation, contact force,
    /// torque, gamma and tau_gamma over time
    #[arg(long, value_name = "FILE")]
    plot: Option<PathBuf>,
    /// End of the run (s) instead of the scenario's t_stop
    #[arg(long, value_name = "SECONDS", value_parser = positive_seconds)]
    t_stop: Option<f64>,
}

#[derive(Debug, Args)]
struct PaperArguments {
    /// Directory for the figures, CSVs and summary.md (created if missing)
    #[arg(long, value_name = "DIR")]
    out: PathBuf,
    /// Directory holding case-a.toml ... case-e.toml
    #[arg(long, value_name = "DIR", default_value = "examples/scenarios")]
    scenarios: PathBuf,
}

#[derive(Debug, Args)]
struct SweepArguments {
    /// The sweep file (TOML), e.g. examples/sweeps/softness.toml
    sweep: PathBuf,
    /// Directory for runs.csv, sweep.png and summary.md (created if missing)
    #[arg(long, value_name = "DIR")]
    out: PathBuf,
    /// Only expand the sweep: write plan.csv (run index and axis values, one row per run) and
    /// simulate nothing; other engines (the Dask engine in python/) run that plan
    #[arg(long)]
    plan_only: bool,
    /// Runs a hand-file sweep advances together on each thread (1, 2, 4 or 8; default 4 where the CPU has AVX2 and every finger has three joints or more,
    /// else 1): their
    /// plants share one pass of the equations, and a lane whose run ends takes the next run at
    /// once; every run's results are bit for bit those of --lanes 1 (one run at a time)
    #[arg(long, value_name = "N", value_parser = lane_count)]
    lanes: Option<LaneCount>,
}

#[derive(Debug, Args)]
struct AnalyseArguments {
    /// The scenario or hand file (TOML)
    file: PathBuf,
    /// Draw the poles of every gamma mode into this PNG file
    #[arg(long, value_name = "FILE")]
    plot: Option<PathBuf>,
}

/// Parses a duration that must be finite and positive.
fn positive_seconds(text: &str) -> Result<f64, String> {
    let value: f64 = text
        .parse()
        .map_err(|_| format!("`{text}` is not a number of seconds"))?;
    if value.is_finite() && value > 0.0 {
        Ok(value)
    } else {
        Err(format!("{value} s: must be a finite time > 0"))
    }
}

/// Parses a lane count: 1, 2, 4 or 8.
fn lane_count(text: &str) -> Result<LaneCount, String> {
    let count = text
        .parse()
        .map_err(|_| format!("`{text}` is not a lane count: use 1, 2, 4 or 8"))?;
    LaneCount::new(count)
}

/// Parses a gamma mode by its name.
fn gamma_mode(text: &str) -> Result<softfinger::GammaMode, String> {
    softfinger::GammaMode::ALL
        .into_iter()
        .find(|mode| mode.name() == text)
        .ok_or_else(|| format!("`{text}` is not a gamma mode: none, model, planned or delayed"))
}

/// Writes `text` to standard output.
fn print(text: &str) -> CliResult<()> {
    let mut stdout = std::io::stdout().lock();
    stdout
        .write_all(text.as_bytes())
        .and_then(|()| stdout.flush())
        .map_err(|cause| CliError::new(format!("cannot write to standard output: {cause}")))
}

fn execute(command: Command) -> CliResult<()> {
    match command {
        Command::Run(arguments) => print(&run::command(
            &arguments.scenario,
            arguments.t_stop,
            arguments.csv.as_deref(),
            arguments.plot.as_deref(),
        )?),
        Command::Paper(arguments) => paper::command(&arguments.out, &arguments.scenarios, &print),
        Command::Analyse(arguments) => print(&analyse::command(
            &arguments.file,
            arguments.plot.as_deref(),
        )?),
        Command::Sweep(arguments) if arguments.plan_only => {
            sweep::plan(&arguments.sweep, &arguments.out, &print)
        }
        Command::Sweep(arguments) => {
            sweep::command(&arguments.sweep, arguments.lanes, &arguments.out, &print)
        }
        Command::Hand(HandArguments {
            action: Some(HandAction::Import(arguments)),
            ..
        }) => print(&hand_import::command(&arguments)?),
        Command::Hand(HandArguments {
            hand: Some(hand),
            out: Some(out),
            gamma,
            t_stop,
            ..
        }) => print(&hand::command(&hand, &out, gamma, t_stop)?),
        Command::Hand(_) => Err(CliError::new(
            "softfinger hand needs a hand file and --out DIR, or the import subcommand",
        )),
        Command::View(arguments) => print(&view::command(&view::Request {
            runs: arguments.runs,
            geometry: match (arguments.scenario, arguments.hand) {
                (Some(file), _) => Some(view::Geometry::Scenario(file)),
                (None, Some(file)) => Some(view::Geometry::Hand(file)),
                (None, None) => None,
            },
            gamma: arguments.gamma,
            t_stop: arguments.t_stop,
            exaggeration: arguments.exaggeration,
            out: arguments.out,
            gif: arguments.gif,
        })?),
    }
}

fn main() -> ExitCode {
    let cli = Cli::parse();
    match execute(cli.command) {
        Ok(()) => ExitCode::SUCCESS,
        Err(error) => {
            eprintln!("error: {error}");
            ExitCode::from(FAILURE)
        }
    }
}
