//! Runs in lanes (issue 27): every run of a laned sweep is its scalar run, bit for bit, also
//! when runs of the queue diverge or end early and their lanes take the next runs. The CLI's
//! runs.csv of `--lanes 1` and `--lanes 2/4/8` are byte-identical, the closed loops that
//! `run_in_lanes` carries end where `run_alone` puts them, and other lane counts are refused.

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

use softfinger::general::{
    dispatch::INSTRUCTION_SET_VARIABLE, run_alone, run_in_lanes, GeneralClosedLoop, GeneralError,
    HandDescription, HandModel, LanedRun,
};
use softfinger::GammaMode;

/// Bounds of the acceptance (issue 27) on the object pose: m and rad.
const POSITION_BOUND: f64 = 1e-9;
const ROTATION_BOUND: f64 = 1e-8;

fn spatial_hand_file() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("examples/hands/spatial-three-finger.toml")
}

/// A fresh directory for one test.
fn scratch(test: &str) -> PathBuf {
    let directory = std::env::temp_dir().join(format!("softfinger-{test}-{}", std::process::id()));
    std::fs::create_dir_all(&directory).unwrap();
    directory
}

/// A sweep file `name`.toml in `directory` of the base file `base` with `body` after it.
fn sweep_of(directory: &Path, name: &str, base: &Path, body: &str) -> PathBuf {
    let sweep = directory.join(format!("{name}.toml"));
    let text = format!("base = {:?}\n{body}", base.to_str().unwrap());
    std::fs::write(&sweep, text).unwrap();
    sweep
}

/// 12 runs of 0.25 s: friction x gamma mode x internal force, so that the delayed mode's runs
/// (3-5 and 9-11, unstable: docs/model.md) diverge in the middle of the queue, at 0.15-0.19 s.
fn sweep_file(directory: &Path) -> PathBuf {
    let grid = "t_stop = 0.25\n[grid]\n\
                \"fingers[*].fingertip.friction\" = [0.3, 0.8]\n\
                \"controller.gamma_mode\" = [\"model\", \"delayed\"]\n\
                \"controller.internal_force\" = [2.0, 4.0, 6.0]\n";
    sweep_of(directory, "lanes", &spatial_hand_file(), grid)
}

/// `softfinger sweep SWEEP --lanes LANES --out OUT`, with `SOFTFINGER_LANES_ISA` set to
/// `instruction_set` when there is one.
fn sweep_in_lanes(sweep: &Path, lanes: &str, out: &Path, instruction_set: Option<&str>) -> Output {
    let mut command = Command::new(env!("CARGO_BIN_EXE_softfinger"));
    command
        .args(["sweep", sweep.to_str().unwrap(), "--lanes", lanes, "--out"])
        .arg(out);
    if let Some(set) = instruction_set {
        command.env(INSTRUCTION_SET_VARIABLE, set);
    }
    command.output().expect("the softfinger binary runs")
}

/// runs.csv of `softfinger sweep --lanes LANES` (on `instruction_set`, if given).
fn runs_csv(sweep: &Path, out: &Path, (lanes, instruction_set): (&str, Option<&str>)) -> String {
    let output = sweep_in_lanes(sweep, lanes, out, instruction_set);
    assert!(
        output.status.success(),
        "--lanes {lanes}: {}",
        String::from_utf8_lossy(&output.stderr)
    );
    let stdout = String::from_utf8_lossy(&output.stdout);
    assert!(
        stdout.contains(&format!("{lanes} lanes each), 6 diverged")),
        "{stdout}"
    );
    std::fs::read_to_string(out.join("runs.csv")).unwrap()
}

#[test]
fn laned_sweeps_write_the_scalar_sweeps_runs_csv_byte_for_byte() {
    let directory = scratch("lanes");
    let sweep = sweep_file(&directory);
    let scalar = runs_csv(&sweep, &directory.join("lanes-1"), ("1", None));
    let mut reader = csv::Reader::from_reader(scalar.as_bytes());
    let header: Vec<String> = reader.headers().unwrap().iter().map(String::from).collect();
    let rows: Vec<Vec<String>> = reader
        .records()
        .map(|record| record.unwrap().iter().map(String::from).collect())
        .collect();
    let column = |name: &str| header.iter().position(|h| h == name).unwrap();
    let diverged: Vec<usize> = rows
        .iter()
        .filter(|row| row[column("diverged")] == "1")
        .map(|row| row[0].parse().unwrap())
        .collect();
    assert_eq!(diverged, [3, 4, 5, 9, 10, 11]);
    // The widest instruction set of this CPU at every lane count, and the baseline at 4.
    for (lanes, set) in [
        ("2", None),
        ("4", None),
        ("8", None),
        ("4", Some("baseline")),
    ] {
        let out = directory.join(format!("lanes-{lanes}-{}", set.unwrap_or("widest")));
        let laned = runs_csv(&sweep, &out, (lanes, set));
        assert_eq!(laned, scalar, "--lanes {lanes} on {set:?}");
        // What the byte identity implies, at the acceptance's bounds: the largest error of
        // every object DOF and the divergence time per run.
        let mut reader = csv::Reader::from_reader(laned.as_bytes());
        for (record, scalar_row) in reader.records().zip(&rows) {
            let record = record.unwrap();
            for (index, name) in header.iter().enumerate() {
                let bound = match name.as_str() {
                    "max_error_x" | "max_error_y" | "max_error_z" | "max_position_error" => {
                        POSITION_BOUND
                    }
                    "max_error_rx" | "max_error_ry" | "max_error_rz" | "max_rotation_error" => {
                        ROTATION_BOUND
                    }
                    "diverged_at" if !record[index].is_empty() => 1e-6,
                    _ => continue,
                };
                let value: f64 = record[index].parse().unwrap();
                let reference: f64 = scalar_row[index].parse().unwrap();
                assert!(
                    (value - reference).abs() <= bound,
                    "--lanes {lanes}, run {}: {name} {value} against {reference}",
                    &record[0]
                );
            }
        }
    }
    std::fs::remove_dir_all(&directory).unwrap();
}

/// A run that records its object pose and contact events after every period.
struct RecordedRun {
    closed_loop: GeneralClosedLoop,
    periods: usize,
    poses: Vec<([f64; 3], [f64; 4], u64)>,
    diverged_at: Option<f64>,
}

impl RecordedRun {
    fn new(description: &HandDescription, periods: usize) -> RecordedRun {
        let hand = HandModel::new(description).unwrap();
        RecordedRun {
            closed_loop: GeneralClosedLoop::new(&hand).unwrap(),
            periods,
            poses: Vec::new(),
            diverged_at: None,
        }
    }
}

impl LanedRun for RecordedRun {
    fn period_ended(&mut self, outcome: Result<(), GeneralError>) {
        if let Err(error) = outcome {
            let GeneralError::Diverged { time } = error else {
                panic!("a period failed: {error}");
            };
            self.diverged_at = Some(time);
            return;
        }
        let plant = self.closed_loop.plant();
        let pose = plant.object_pose();
        self.poses
            .push((pose.position, pose.orientation, plant.contact_events()));
    }

    fn is_running(&self) -> bool {
        self.diverged_at.is_none() && self.poses.len() < self.periods
    }

    fn closed_loop(&mut self) -> &mut GeneralClosedLoop {
        &mut self.closed_loop
    }
}

/// Seven runs: frictions, one that diverges (delayed gamma), one of no period, one that ends
/// early, and one with another control period (its lane waits for the others' turns).
fn runs() -> Vec<RecordedRun> {
    let base = HandDescription::load(&spatial_hand_file()).unwrap();
    let with = |change: &dyn Fn(&mut HandDescription), periods: usize| {
        let mut description = base.clone();
        change(&mut description);
        RecordedRun::new(&description, periods)
    };
    vec![
        with(&|d| d.fingers[0].fingertip.friction = 0.3, 60),
        with(&|d| d.controller.gamma_mode = GammaMode::Delayed, 120),
        with(&|_| {}, 0),
        with(&|d| d.controller.internal_force = 5.0, 15),
        with(&|d| d.control_period = 0.001, 50),
        with(&|d| d.object.mass *= 1.5, 60),
        with(&|d| d.controller.internal_force = 2.0, 40),
    ]
}

#[test]
fn closed_loops_in_lanes_end_where_each_alone_ends() {
    let mut alone = runs();
    alone.iter_mut().for_each(run_alone);
    assert!(
        alone[1].diverged_at.is_some(),
        "the delayed run must diverge"
    );
    assert!(alone[1].poses.len() < 120, "it must diverge before its end");
    let identity = |run: &RecordedRun| {
        let diverged = run.diverged_at;
        (run.poses.clone(), diverged, run.closed_loop.time())
    };
    for lanes in [2, 4, 8] {
        let mut finished: Vec<(usize, RecordedRun)> = Vec::new();
        let queue = runs().into_iter().enumerate();
        let numbered = queue.map(|(index, run)| Numbered { index, run });
        let mut finish = |numbered: Numbered| finished.push((numbered.index, numbered.run));
        match lanes {
            2 => run_in_lanes::<2, _>(numbered, &mut finish),
            4 => run_in_lanes::<4, _>(numbered, &mut finish),
            _ => run_in_lanes::<8, _>(numbered, &mut finish),
        }
        finished.sort_by_key(|(index, _)| *index);
        assert_eq!(finished.len(), alone.len(), "{lanes} lanes");
        for ((index, laned), scalar) in finished.iter().zip(&alone) {
            assert_eq!(
                identity(laned),
                identity(scalar),
                "{lanes} lanes, run {index}"
            );
            let (last, reference) = (laned.poses.last(), scalar.poses.last());
            if let (Some(last), Some(reference)) = (last, reference) {
                for axis in 0..3 {
                    assert!((last.0[axis] - reference.0[axis]).abs() <= POSITION_BOUND);
                }
                for component in 0..4 {
                    assert!((last.1[component] - reference.1[component]).abs() <= ROTATION_BOUND);
                }
            }
        }
    }
}

/// A run with its index in the queue (the lanes finish runs out of order).
struct Numbered {
    index: usize,
    run: RecordedRun,
}

impl LanedRun for Numbered {
    fn closed_loop(&mut self) -> &mut GeneralClosedLoop {
        self.run.closed_loop()
    }

    fn is_running(&self) -> bool {
        self.run.is_running()
    }

    fn period_ended(&mut self, outcome: Result<(), GeneralError>) {
        self.run.period_ended(outcome);
    }
}

#[test]
fn lane_counts_other_than_1_2_4_8_and_lanes_for_a_scenario_sweep_are_refused() {
    let directory = scratch("lanes-refused");
    let case_b = Path::new(env!("CARGO_MANIFEST_DIR")).join("examples/scenarios/case-b.toml");
    let scenario_sweep = sweep_of(&directory, "scenario", &case_b, "[grid]\nK = [500.0]\n");
    for (sweep, lanes, expected) in [
        (sweep_file(&directory), "3", "3 lanes: use 1, 2, 4 or 8"),
        (sweep_file(&directory), "four", "`four` is not a lane count"),
        (
            scenario_sweep,
            "4",
            "--lanes runs hand-file sweeps in lanes",
        ),
    ] {
        let output = sweep_in_lanes(&sweep, lanes, &directory.join("out"), None);
        let stderr = String::from_utf8_lossy(&output.stderr);
        assert_eq!(output.status.code(), Some(2), "--lanes {lanes}: {stderr}");
        assert!(stderr.contains(expected), "--lanes {lanes}: {stderr}");
        assert!(!directory.join("out").join("runs.csv").exists());
    }
    std::fs::remove_dir_all(&directory).unwrap();
}

#[test]
fn an_unusable_lanes_instruction_set_fails_the_laned_sweep_with_its_name_and_no_panic() {
    let directory = scratch("lanes-instruction-set");
    let out = directory.join("out");
    let output = sweep_in_lanes(&sweep_file(&directory), "4", &out, Some("sse9"));
    let stderr = String::from_utf8_lossy(&output.stderr);
    assert!(!output.status.success(), "{stderr}");
    assert!(
        stderr
            .contains("lanes instruction set `sse9` cannot be used: use baseline, avx2 or avx512"),
        "{stderr}"
    );
    assert!(!stderr.contains("panicked"), "{stderr}");
    assert!(!out.join("runs.csv").exists());
    std::fs::remove_dir_all(&directory).unwrap();
}
