//! `softfinger run`: one scenario through the closed loop, its CSV, its plot and its metrics.

use std::path::Path;

use softfinger::metrics::Metrics;
use softfinger::simulation;
use softfinger::{ClosedLoop, ContactLaw, Sample, Scenario};

use crate::error::{CliError, CliResult};
use crate::plots::{self, Figure, Panel, Quantity, Series, Stroke, TIME};
use crate::table::{significant, Table};

/// The error for a run of `t_stop` (s) at `period` (s) that would hold more than
/// [`softfinger::simulation::MAX_SAMPLES`] samples.
pub fn check_sample_count(path: &Path, t_stop: f64, period: f64) -> CliResult<()> {
    simulation::check_sample_count(t_stop, period)
        .map_err(|what| CliError::new(format!("{}: {what}", path.display())))
}

/// Writes a CSV of numbers: the header, then one row per item, every value in the shortest
/// form that reads back to the same f64.
pub fn write_values_csv<Row: AsRef<[f64]>>(
    path: &Path,
    header: impl IntoIterator<Item = impl AsRef<[u8]>>,
    rows: impl IntoIterator<Item = Row>,
) -> CliResult<()> {
    let failure = |cause: csv::Error| CliError::file("write", path, cause);
    let mut writer = csv::Writer::from_path(path).map_err(failure)?;
    writer.write_record(header).map_err(failure)?;
    for row in rows {
        writer
            .write_record(row.as_ref().iter().map(|value| format!("{value:?}")))
            .map_err(failure)?;
    }
    writer
        .flush()
        .map_err(|cause| CliError::file("write", path, cause))
}

/// A scenario and the closed-loop run it produced.
pub struct CaseRun {
    pub scenario: Scenario,
    pub samples: Vec<Sample>,
    pub metrics: Metrics,
}

impl CaseRun {
    /// Loads the scenario at `path` and runs it to `t_stop` (s), or to its own `t_stop`.
    pub fn load(path: &Path, t_stop: Option<f64>) -> CliResult<CaseRun> {
        CaseRun::simulate(Scenario::load(path)?, path, t_stop)
    }

    /// Runs `scenario` (read from `path`, which error messages name) to `t_stop` (s), or to
    /// its own `t_stop`.
    pub fn simulate(scenario: Scenario, path: &Path, t_stop: Option<f64>) -> CliResult<CaseRun> {
        let t_stop = t_stop.unwrap_or(scenario.t_stop);
        let parameters = &scenario.parameters;
        check_sample_count(path, t_stop, parameters.controller.period)?;
        let closed_loop = ClosedLoop::new(parameters, ContactLaw::Unilateral)
            .map_err(|error| CliError::new(format!("{}: {error}", path.display())))?;
        let samples = closed_loop.run(t_stop);
        let metrics = Metrics::of(&samples, closed_loop.trajectory());
        Ok(CaseRun {
            scenario,
            samples,
            metrics,
        })
    }

    /// Number of fingers.
    pub fn finger_count(&self) -> usize {
        self.scenario.parameters.finger_count()
    }

    /// Writes one row per sample, header `Sample::column_names`, every value in the shortest
    /// form that reads back to the same f64.
    pub fn write_csv(&self, path: &Path) -> CliResult<()> {
        write_values_csv(
            path,
            Sample::column_names(self.finger_count()),
            self.samples.iter().map(Sample::values),
        )
    }

    /// Every output of the run, one panel per quantity.
    pub fn figure(&self) -> Figure {
        let samples = &self.samples;
        let panel = |caption: &str, symbol, unit, series: Vec<Series>| Panel {
            caption: caption.to_string(),
            x: TIME,
            y: Quantity::new(symbol, unit),
            series,
        };
        let per_finger = |symbol, stroke, value| Series::per_finger(symbol, stroke, samples, value);
        let trajectory = vec![
            Series::over_time("x_d", plots::BLACK_LINE, Stroke::Dashed, samples, |s| s.x_d),
            Series::over_time("x_o", plots::BLUE_LINE, Stroke::Solid, samples, |s| s.x_o),
        ];
        let error = vec![Series::over_time(
            "e_o = x_d - x_o",
            plots::BLUE_LINE,
            Stroke::Solid,
            samples,
            |s| s.e_o,
        )];
        let mut effect = per_finger("gamma", Stroke::Solid, |s, i| s.gamma[i]);
        effect.extend(per_finger("tau_gamma", Stroke::Dashed, |s, i| {
            s.tau_gamma[i]
        }));
        Figure {
            title: format!("{}: {}", self.scenario.name, self.scenario.description),
            columns: 2,
            panels: vec![
                panel("Object: desired and actual position", "x", "m", trajectory),
                panel("Tracking error", "e_o", "m", error),
                panel(
                    "Fingertip deformation",
                    "d",
                    "m",
                    per_finger("d", Stroke::Solid, |s, i| s.d[i]),
                ),
                panel(
                    "Contact force on the object",
                    "f_c",
                    "N",
                    per_finger("f_c", Stroke::Solid, |s, i| s.f_c[i]),
                ),
                panel(
                    "Joint torque",
                    "tau",
                    "N m",
                    per_finger("tau", Stroke::Solid, |s, i| s.tau[i]),
                ),
                panel(
                    "Deformation effect: fundamental and compensated",
                    "gamma, tau_gamma",
                    "N m",
                    effect,
                ),
            ],
        }
    }
}

/// Column headers of [`metric_cells`].
pub const METRIC_HEADERS: [&str; 8] = [
    "max |e_o| (m)",
    "RMS e_o (m)",
    "swing, first 0.4 s (m)",
    "swing, last 0.4 s (m)",
    "growth ratio",
    "contact lost",
    "peak |tau| (N m)",
    "peak |gamma| (N m)",
];

/// The metrics as table cells, in the order of [`METRIC_HEADERS`].
pub fn metric_cells(metrics: &Metrics) -> [String; 8] {
    [
        format!("{:.3e}", metrics.max_tracking_error),
        format!("{:.3e}", metrics.rms_tracking_error),
        format!("{:.3e}", metrics.swing_first),
        format!("{:.3e}", metrics.swing_last),
        significant(metrics.growth_ratio, 4),
        metrics
            .contact_lost_at
            .map_or("no".to_string(), |time| format!("at {time:.3} s")),
        format!("{:.3e}", metrics.peak_torque),
        format!("{:.3e}", metrics.peak_gamma),
    ]
}

/// The `run` command: returns the text for standard output.
pub fn command(
    scenario: &Path,
    t_stop: Option<f64>,
    csv: Option<&Path>,
    plot: Option<&Path>,
) -> CliResult<String> {
    let run = CaseRun::load(scenario, t_stop)?;
    let mut report = String::new();
    if let Some(path) = csv {
        run.write_csv(path)?;
        report += &format!("wrote {}\n", path.display());
    }
    if let Some(path) = plot {
        plots::draw(&run.figure(), path)?;
        report += &format!("wrote {}\n", path.display());
    }
    let (first, last) = (
        run.samples.first().map_or(0.0, |s| s.time),
        run.samples.last().map_or(0.0, |s| s.time),
    );
    let trajectory = &run.scenario.parameters.trajectory;
    let mut table = Table::new(["metric over the move", "value"]);
    for (header, cell) in METRIC_HEADERS.iter().zip(metric_cells(&run.metrics)) {
        table.push([header.to_string(), cell]);
    }
    Ok(format!(
        "{}: {}\n{} samples from {first} s to {last} s; the move runs from {} s to {} s\n\n{}{report}",
        run.scenario.name,
        run.scenario.description,
        run.samples.len(),
        trajectory.t_start,
        trajectory.t_start + trajectory.t_move,
        table.to_text("  "),
    ))
}
