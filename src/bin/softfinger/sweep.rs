//! `softfinger sweep`: a parameter study on all cores through the core, with a progress bar, one
//! CSV row per run, a figure of the metrics against the first axis and a markdown table.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

use softfinger::hand_sweep::LaneCount;
use softfinger::metrics::Metrics;
use softfinger::sweep::{RunResult, Sweep, SweepPlan};

use crate::error::{CliError, CliResult};
use crate::hand_sweep;
use crate::heat_map::{self, HeatMap, Scale};
use crate::plots::{self, Figure, Panel, Quantity, Series, Stroke, FINGER_COLORS};
use crate::sweep_output::{axis_value_text, grid_groups, simulate_with_progress, write_atomically};
use crate::table::{significant, Table};

/// `runs.csv` of the sweep (see [`Sweep::runs_csv`]).
fn runs_csv(sweep: &Sweep, results: Option<&[RunResult]>) -> CliResult<Vec<u8>> {
    sweep
        .runs_csv(results)
        .map_err(|cause| CliError::new(format!("cannot format the CSV: {cause}")))
}

/// Expands the sweep in `path` and writes its runs to `out`/plan.csv. Only scenario sweeps:
/// the other engines run the planar closed loop.
pub fn plan(path: &Path, out: &Path, print: &dyn Fn(&str) -> CliResult<()>) -> CliResult<()> {
    let base = SweepPlan::load(path)
        .map_err(|error| CliError::new(error.to_string()))?
        .base;
    if softfinger::hand_sweep::is_hand_file(&base) {
        return Err(CliError::new(format!(
            "{}: --plan-only expands scenario sweeps for the planar engines; the base {} is a \
             hand file",
            path.display(),
            base.display()
        )));
    }
    let sweep = Sweep::load(path).map_err(|error| CliError::new(error.to_string()))?;
    std::fs::create_dir_all(out).map_err(|cause| CliError::file("create", out, cause))?;
    let file = out.join("plan.csv");
    write_atomically(&file, &runs_csv(&sweep, None)?)?;
    print(&format!(
        "{}\n{} runs planned\n",
        file.display(),
        sweep.runs.len()
    ))
}

/// The runs grouped by the values of every axis but the first, each group ordered along the
/// first axis.
fn groups<'a>(sweep: &Sweep, results: &'a [RunResult]) -> BTreeMap<String, Vec<&'a RunResult>> {
    let mut groups: BTreeMap<String, Vec<&RunResult>> = BTreeMap::new();
    for result in results {
        let label = sweep.axes[1..]
            .iter()
            .zip(&result.values[1..])
            .map(|(axis, &value)| format!("{axis} = {}", axis_value_text(axis, value, 6)))
            .collect::<Vec<_>>()
            .join(", ");
        groups.entry(label).or_default().push(result);
    }
    for runs in groups.values_mut() {
        runs.sort_by(|a, b| a.values[0].total_cmp(&b.values[0]));
    }
    groups
}

/// One panel: a metric against the first axis, one line per group.
fn metric_panel(
    sweep: &Sweep,
    groups: &BTreeMap<String, Vec<&RunResult>>,
    caption: &str,
    quantity: Quantity,
    metric: fn(&Metrics) -> f64,
) -> Panel {
    let palette = FINGER_COLORS
        .iter()
        .chain(&[plots::BLACK_LINE, plots::GREY_LINE]);
    Panel {
        caption: caption.to_string(),
        x: Quantity::named(sweep.axes[0].clone(), axis_unit(&sweep.axes[0])),
        y: quantity,
        series: groups
            .iter()
            .zip(palette.cycle())
            .map(|((label, runs), &color)| Series {
                label: if label.is_empty() {
                    "all runs".into()
                } else {
                    label.clone()
                },
                color,
                stroke: if label.contains("gamma_mode = none") {
                    Stroke::Dashed
                } else {
                    Stroke::Solid
                },
                width: 2,
                points: runs
                    .iter()
                    .map(|r| (r.values[0], metric(&r.metrics)))
                    .collect(),
            })
            .collect(),
    }
}

/// The SI unit of a sweep axis, from its vocabulary name.
fn axis_unit(axis: &str) -> &'static str {
    let base = axis.split('[').next().unwrap_or(axis);
    match base {
        "K" => "N/m",
        "B" => "N.s/m",
        "m_o" | "m_f" => "kg",
        "I_m" => "kg.m2",
        "D" => "m/rad",
        "l" | "r_tip" | "d0" | "x_travel" => "m",
        "Kp" => "1/s2",
        "Kv" => "1/s",
        "T_c" | "t_move" | "t_start" => "s",
        _ => "1",
    }
}

fn figure(sweep: &Sweep, results: &[RunResult]) -> Figure {
    let groups = groups(sweep, results);
    Figure {
        title: format!(
            "Sweep {}: metrics against {}",
            sweep.path.display(),
            sweep.axes[0]
        ),
        columns: 2,
        panels: vec![
            metric_panel(
                sweep,
                &groups,
                "Tracking: max |e_o| over the move (log10)",
                Quantity::new("log10(max |e_o| / 1 m)", "1"),
                |m| m.max_tracking_error.log10(),
            ),
            metric_panel(
                sweep,
                &groups,
                "Deformation swing over the last 0.4 s of the move (log10)",
                Quantity::new("log10(swing / 1 m)", "1"),
                |m| m.swing_last.log10(),
            ),
            metric_panel(
                sweep,
                &groups,
                "Growth of the deformation oscillation: swing last / first 0.4 s",
                Quantity::new("growth ratio", "1"),
                |m| m.growth_ratio,
            ),
            metric_panel(
                sweep,
                &groups,
                "Peak joint torque over the move",
                Quantity::new("max |tau|", "N.m"),
                |m| m.peak_torque,
            ),
        ],
    }
}

/// Stability maps: the growth ratio over the first two axes, one map per combination of the
/// other axes, for the groups whose runs cover that grid exactly (grid sweeps).
fn stability_maps(sweep: &Sweep, results: &[RunResult]) -> Vec<HeatMap> {
    grid_groups(
        &sweep.axes,
        results.len(),
        |k| results[k].values.clone(),
        axis_unit,
    )
    .iter()
    .map(|group| {
        group.map(
            format!(
                "Stability map: growth of the deformation oscillation{}",
                group.title_suffix()
            ),
            Scale::GrowthRatio,
            |k| results[k].metrics.growth_ratio,
            None,
        )
    })
    .collect()
}

/// A markdown table: one row per value of the first axis, max |e_o| and the last swing for each
/// group, and where contact was lost.
fn summary(sweep: &Sweep, results: &[RunResult], seconds: f64) -> String {
    let groups = groups(sweep, results);
    let mut header = vec![format!("{} ({})", sweep.axes[0], axis_unit(&sweep.axes[0]))];
    for label in groups.keys() {
        header.push(format!("max abs(e_o) (m), {label}"));
        header.push(format!("swing last 0.4 s (m), {label}"));
    }
    let mut table = Table::new(header);
    let mut first_axis: Vec<f64> = results.iter().map(|r| r.values[0]).collect();
    first_axis.sort_by(f64::total_cmp);
    first_axis.dedup();
    for value in first_axis {
        let mut row = vec![axis_value_text(&sweep.axes[0], value, 6)];
        for runs in groups.values() {
            match runs.iter().find(|r| r.values[0] == value) {
                Some(run) => {
                    let lost = run.metrics.contact_lost_at.map_or(String::new(), |t| {
                        format!(" (contact lost at {} s)", significant(t, 3))
                    });
                    row.push(format!(
                        "{}{lost}",
                        significant(run.metrics.max_tracking_error, 3)
                    ));
                    row.push(significant(run.metrics.swing_last, 3));
                }
                None => row.extend(["".to_string(), "".to_string()]),
            }
        }
        table.push(row);
    }
    format!(
        "# Sweep {}\n\n{} runs of {} s on {} threads in {:.2} s ({:.0} runs/s).\n\n{}",
        sweep.path.display(),
        results.len(),
        sweep.t_stop,
        rayon::current_num_threads(),
        seconds,
        results.len() as f64 / seconds,
        table.to_markdown()
    )
}

/// Runs the sweep in `path` and writes runs.csv, sweep.png and summary.md into `out`; a sweep
/// whose base is a hand file goes to [`hand_sweep::command`] with `lanes` (unset: the sweep's `HandSweep::default_lanes`), which a
/// scenario sweep refuses.
pub fn command(
    path: &Path,
    lanes: Option<LaneCount>,
    out: &Path,
    print: &dyn Fn(&str) -> CliResult<()>,
) -> CliResult<()> {
    let plan = SweepPlan::load(path).map_err(|error| CliError::new(error.to_string()))?;
    if softfinger::hand_sweep::is_hand_file(&plan.base) {
        return hand_sweep::command(plan, lanes, out, print);
    }
    if lanes.is_some() {
        return Err(CliError::new(format!(
            "{}: --lanes runs hand-file sweeps in lanes; the base {} is a scenario",
            path.display(),
            plan.base.display()
        )));
    }
    let sweep = Sweep::load(path).map_err(|error| CliError::new(error.to_string()))?;
    std::fs::create_dir_all(out).map_err(|cause| CliError::file("create", out, cause))?;
    let (results, seconds) =
        simulate_with_progress(sweep.runs.len(), |progress| sweep.simulate_all(progress))?;
    let files: [PathBuf; 3] = [
        out.join("runs.csv"),
        out.join("sweep.png"),
        out.join("summary.md"),
    ];
    write_atomically(&files[0], &runs_csv(&sweep, Some(&results))?)?;
    plots::draw(&figure(&sweep, &results), &files[1])?;
    write_atomically(&files[2], summary(&sweep, &results, seconds).as_bytes())?;
    for file in &files {
        print(&format!("{}\n", file.display()))?;
    }
    for (index, map) in stability_maps(&sweep, &results).iter().enumerate() {
        let file = out.join(format!("stability-map-{}.png", index + 1));
        heat_map::draw(map, &file)?;
        print(&format!("{}\n", file.display()))?;
    }
    print(&format!(
        "{} runs in {:.2} s ({:.0} runs/s)\n",
        results.len(),
        seconds,
        results.len() as f64 / seconds
    ))
}
