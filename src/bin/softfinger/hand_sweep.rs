//! `softfinger sweep` of a hand file: every run is the hand's task through the general closed
//! loop, on all cores with a progress bar; one CSV row per run, grasp robustness maps (the
//! smallest friction margin over the first two axes, slip-risk and diverged runs marked),
//! tracking-error maps and a markdown table.

use std::path::{Path, PathBuf};

use softfinger::hand_sweep::{axis_unit, GraspMetrics, HandRunResult, HandSweep, LaneCount};
use softfinger::sweep::SweepPlan;

use crate::error::{CliError, CliResult};
use crate::heat_map::{self, HeatMap, Scale};
use crate::sweep_output::{
    axis_value_text, grid_groups, simulate_with_progress, write_atomically, CellMarks,
};
use crate::table::{significant, Table};

/// The mark of a robustness-map cell: `D t` where the run diverged at t, `S n` where n
/// samples were at slip risk, empty otherwise.
fn robustness_mark(metrics: &GraspMetrics) -> String {
    match metrics.diverged_at {
        Some(time) => format!("D {}", significant(time, 3)),
        None if metrics.slip_risk_samples > 0 => format!("S {}", metrics.slip_risk_samples),
        None => String::new(),
    }
}

/// The tracking error a map shows: the position error when the hand moves the object in
/// translation, else the rotation error; with its name and unit.
fn tracking_error(sweep: &HandSweep) -> (fn(&GraspMetrics) -> f64, &'static str, &'static str) {
    let translates = sweep
        .base
        .object
        .degrees_of_freedom
        .iter()
        .any(|dof| !dof.is_rotation());
    if translates {
        (|m| m.max_position_error, "max position error", "m")
    } else {
        (|m| m.max_rotation_error, "max rotation error", "rad")
    }
}

/// Per group of the other axes: the grasp robustness map, then the tracking-error map.
fn maps(sweep: &HandSweep, results: &[HandRunResult]) -> Vec<(String, HeatMap)> {
    let metrics = |k: usize| &results[k].metrics;
    let (error, error_name, error_unit) = tracking_error(sweep);
    let decades: Vec<f64> = results
        .iter()
        .map(|r| error(&r.metrics))
        .filter(|e| e.is_finite() && *e > 0.0)
        .map(f64::log10)
        .collect();
    let low = decades
        .iter()
        .copied()
        .fold(f64::INFINITY, f64::min)
        .floor();
    let high = decades
        .iter()
        .copied()
        .fold(f64::NEG_INFINITY, f64::max)
        .ceil();
    let (low, high) = if low < high {
        (low, high)
    } else {
        (low - 1.0, low + 1.0)
    };
    let legend = vec![
        "S n: n samples at".to_string(),
        "  slip risk".to_string(),
        "D t: diverged at t (s)".to_string(),
    ];
    let mark = |k: usize| robustness_mark(metrics(k));
    let mut maps = Vec::new();
    let groups = grid_groups(
        &sweep.plan.axes,
        results.len(),
        |k| results[k].values.clone(),
        axis_unit,
    );
    for (index, group) in groups.iter().enumerate() {
        maps.push((
            format!("grasp-map-{}.png", index + 1),
            group.map(
                format!(
                    "Grasp robustness: smallest friction margin{}",
                    group.title_suffix()
                ),
                Scale::FrictionMargin,
                |k| metrics(k).min_friction_margin,
                Some(CellMarks {
                    mark: &mark,
                    legend: legend.clone(),
                }),
            ),
        ));
        maps.push((
            format!("tracking-map-{}.png", index + 1),
            group.map(
                format!("Tracking: {error_name}{}", group.title_suffix()),
                Scale::Decades {
                    heading: error_name.to_string(),
                    unit: error_unit.to_string(),
                    low,
                    high,
                },
                |k| error(metrics(k)),
                Some(CellMarks {
                    mark: &mark,
                    legend: legend.clone(),
                }),
            ),
        ));
    }
    maps
}

/// summary.md: one row per run with its values and the grasp metrics.
fn summary(sweep: &HandSweep, results: &[HandRunResult], seconds: f64) -> String {
    let (error, error_name, error_unit) = tracking_error(sweep);
    let mut header: Vec<String> = sweep
        .plan
        .axes
        .iter()
        .map(|axis| format!("{axis} ({})", axis_unit(axis)))
        .collect();
    header.extend([
        "min friction margin".to_string(),
        "samples at slip risk".to_string(),
        "min f_n (N)".to_string(),
        format!("{error_name} ({error_unit})"),
        "diverged at (s)".to_string(),
    ]);
    let mut table = Table::new(header);
    for result in results {
        let metrics = &result.metrics;
        let mut row: Vec<String> = sweep
            .plan
            .axes
            .iter()
            .zip(&result.values)
            .map(|(axis, &value)| axis_value_text(axis, value, 6))
            .collect();
        row.extend([
            significant(metrics.min_friction_margin, 4),
            metrics.slip_risk_samples.to_string(),
            significant(metrics.min_normal_force, 4),
            significant(error(metrics), 3),
            metrics
                .diverged_at
                .map_or(String::new(), |time| significant(time, 4)),
        ]);
        table.push(row);
    }
    format!(
        "# Hand sweep {}\n\nBase hand `{}`: {} runs of {} s on {} threads in {:.2} s ({:.1} runs/s).\n\n{}",
        sweep.plan.path.display(),
        sweep.base.name,
        results.len(),
        sweep.t_stop,
        rayon::current_num_threads(),
        seconds,
        results.len() as f64 / seconds,
        table.to_markdown()
    )
}

/// Runs a hand-file sweep, `lanes` runs at a time on each thread, and writes runs.csv,
/// summary.md and, for grids of two or more axes, grasp-map-N.png and tracking-map-N.png into
/// `out`.
pub fn command(
    plan: SweepPlan,
    lanes: Option<LaneCount>,
    out: &Path,
    print: &dyn Fn(&str) -> CliResult<()>,
) -> CliResult<()> {
    let sweep = HandSweep::from_plan(plan).map_err(|error| CliError::new(error.to_string()))?;
    let lanes = lanes.unwrap_or_else(|| sweep.default_lanes());
    std::fs::create_dir_all(out).map_err(|cause| CliError::file("create", out, cause))?;
    let (results, seconds) = simulate_with_progress(sweep.plan.runs.len(), |progress| {
        sweep.simulate_all(lanes, progress)
    })?;
    let files: [PathBuf; 2] = [out.join("runs.csv"), out.join("summary.md")];
    let csv = sweep
        .runs_csv(&results)
        .map_err(|cause| CliError::new(format!("cannot format the CSV: {cause}")))?;
    write_atomically(&files[0], &csv)?;
    write_atomically(&files[1], summary(&sweep, &results, seconds).as_bytes())?;
    for file in &files {
        print(&format!("{}\n", file.display()))?;
    }
    for (name, map) in maps(&sweep, &results) {
        let file = out.join(name);
        heat_map::draw(&map, &file)?;
        print(&format!("{}\n", file.display()))?;
    }
    let diverged = results
        .iter()
        .filter(|r| r.metrics.diverged_at.is_some())
        .count();
    print(&format!(
        "{} runs of {} s in {:.2} s ({:.1} runs/s on {} threads, {} lanes each), {diverged} \
         diverged\n",
        results.len(),
        sweep.t_stop,
        seconds,
        results.len() as f64 / seconds,
        rayon::current_num_threads(),
        lanes.count()
    ))
}
