//! `softfinger paper`: every case of the paper, its CSV, the figures that correspond to the
//! paper's Figs. 4-11 and 14-16, and a markdown summary.

use std::path::Path;
use std::time::{Duration, Instant};

use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};
use plotters::style::RGBColor;
use softfinger::analysis::{self, SampledAnalysis};
use softfinger::scenario::PAPER_CASES;

use crate::error::{CliError, CliResult};
use crate::plots::{self, Figure, Panel, Quantity, Series, Stroke, TIME};
use crate::run::{metric_cells, CaseRun, METRIC_HEADERS};
use crate::table::{significant, Table};

/// The progress bar appears once the batch has taken this long (and stderr is a terminal).
const PROGRESS_DELAY: Duration = Duration::from_secs(1);

/// What a figure shows of the runs it compares.
#[derive(Clone, Copy, Debug)]
enum View {
    /// x_d of the first run and x_o of each, over the tracking error e_o of each.
    Trajectory,
    /// One panel per finger: d(0) of the first run and d[i] of each.
    Deformation,
    /// The fundamental gamma[i] of every finger.
    Gamma,
    /// The fingertip joint positions x_f[i].
    Fingers,
}

/// One of the paper's figures: the runs it compares, each with its legend text.
struct PaperFigure {
    file: &'static str,
    title: &'static str,
    view: View,
    runs: &'static [(&'static str, &'static str)],
}

const WITH_GAMMA_500: (&str, &str) = ("case-a", "gamma considered (case A)");
const WITHOUT_GAMMA_500: (&str, &str) = ("case-b", "gamma not considered (case B)");
const WITH_GAMMA_425: (&str, &str) = ("case-c-gamma", "gamma considered (case C-gamma)");
const WITHOUT_GAMMA_425: (&str, &str) = ("case-c", "gamma not considered (case C)");
const WITH_DAMPING: (&str, &str) = ("case-d", "damping B = 10 N s/m (case D)");
const WITHOUT_DAMPING: (&str, &str) = ("case-c", "no damping (case C)");
const EXPERIMENT: (&str, &str) = ("case-e", "experiment set-up (case E)");

const FIGURES: [PaperFigure; 11] = [
    PaperFigure {
        file: "fig04-trajectory-k500.png",
        title: "Fig. 4: trajectory of the object, K = 500 N/m",
        view: View::Trajectory,
        runs: &[WITH_GAMMA_500, WITHOUT_GAMMA_500],
    },
    PaperFigure {
        file: "fig05-deformation-k500.png",
        title: "Fig. 5: deformation of the soft fingertips, K = 500 N/m",
        view: View::Deformation,
        runs: &[WITH_GAMMA_500, WITHOUT_GAMMA_500],
    },
    PaperFigure {
        file: "fig06-gamma-k500.png",
        title: "Fig. 6: deformation effect (fundamental gamma), K = 500 N/m, case B",
        view: View::Gamma,
        runs: &[WITHOUT_GAMMA_500],
    },
    PaperFigure {
        file: "fig07-gamma-k425.png",
        title: "Fig. 7: deformation effect (fundamental gamma), K = 425 N/m, case C",
        view: View::Gamma,
        runs: &[WITHOUT_GAMMA_425],
    },
    PaperFigure {
        file: "fig08-trajectory-k425.png",
        title: "Fig. 8: trajectory of the object, K = 425 N/m",
        view: View::Trajectory,
        runs: &[WITH_GAMMA_425, WITHOUT_GAMMA_425],
    },
    PaperFigure {
        file: "fig09-deformation-k425.png",
        title: "Fig. 9: deformation of the soft fingertips, K = 425 N/m",
        view: View::Deformation,
        runs: &[WITH_GAMMA_425, WITHOUT_GAMMA_425],
    },
    PaperFigure {
        file: "fig10-trajectory-damping.png",
        title: "Fig. 10: trajectory of the object with and without damping, K = 425 N/m",
        view: View::Trajectory,
        runs: &[WITH_DAMPING, WITHOUT_DAMPING],
    },
    PaperFigure {
        file: "fig11-deformation-damping.png",
        title: "Fig. 11: deformation of the soft fingertips with and without damping, K = 425 N/m",
        view: View::Deformation,
        runs: &[WITH_DAMPING, WITHOUT_DAMPING],
    },
    PaperFigure {
        file: "fig14-trajectory-experiment.png",
        title: "Fig. 14: trajectory of the object, experiment set-up (simulated)",
        view: View::Trajectory,
        runs: &[EXPERIMENT],
    },
    PaperFigure {
        file: "fig15-fingers-experiment.png",
        title: "Fig. 15: trajectory of the two fingers, experiment set-up (simulated)",
        view: View::Fingers,
        runs: &[EXPERIMENT],
    },
    PaperFigure {
        file: "fig16-deformation-experiment.png",
        title: "Fig. 16: deformation of the soft fingertips, experiment set-up (simulated)",
        view: View::Deformation,
        runs: &[EXPERIMENT],
    },
];

/// Colours of the compared runs, in the order a figure lists them.
const RUN_COLORS: [RGBColor; 2] = [plots::BLUE_LINE, plots::RED_LINE];

/// A case's run and the sampled-data analysis of its own gamma mode.
struct Case {
    /// The entry of [`PAPER_CASES`] it was loaded from.
    file_stem: &'static str,
    run: CaseRun,
    sampled: SampledAnalysis,
}

struct Cases(Vec<Case>);

impl Cases {
    /// The run loaded from `file_stem`, one of [`PAPER_CASES`].
    fn get(&self, file_stem: &str) -> &CaseRun {
        &self
            .0
            .iter()
            .find(|case| case.file_stem == file_stem)
            .unwrap_or_else(|| panic!("{file_stem} is one of PAPER_CASES"))
            .run
    }
}

/// The `paper` command: prints each file written, as it is written.
pub fn command(
    out: &Path,
    scenarios: &Path,
    print: &dyn Fn(&str) -> CliResult<()>,
) -> CliResult<()> {
    std::fs::create_dir_all(out).map_err(|cause| CliError::file("create", out, cause))?;
    let progress = Progress::new((PAPER_CASES.len() + FIGURES.len() + 1) as u64);
    let report = |path: &Path| {
        progress
            .bar
            .suspend(|| print(&format!("{}\n", path.display())))
    };
    let mut cases = Vec::with_capacity(PAPER_CASES.len());
    for name in PAPER_CASES {
        progress.start(name);
        let path = scenarios.join(format!("{name}.toml"));
        let run = CaseRun::load(&path, None)?;
        let parameters = &run.scenario.parameters;
        let sampled = analysis::sampled(parameters, parameters.controller.gamma_mode)
            .map_err(|error| CliError::new(format!("{}: {error}", path.display())))?;
        let csv = out.join(format!("{name}.csv"));
        run.write_csv(&csv)?;
        report(&csv)?;
        cases.push(Case {
            file_stem: name,
            run,
            sampled,
        });
        progress.finish_step();
    }
    let cases = Cases(cases);
    for figure in &FIGURES {
        progress.start(figure.file);
        let path = out.join(figure.file);
        plots::draw(&paper_figure(figure, &cases), &path)?;
        report(&path)?;
        progress.finish_step();
    }
    progress.start("summary.md");
    let path = out.join("summary.md");
    std::fs::write(&path, summary(&cases))
        .map_err(|cause| CliError::file("write", &path, cause))?;
    report(&path)?;
    progress.finish_step();
    progress.bar.finish_and_clear();
    Ok(())
}

/// A progress bar on stderr that shows itself only when the batch runs longer than
/// [`PROGRESS_DELAY`] and stderr is a terminal.
struct Progress {
    bar: ProgressBar,
    started: Instant,
}

impl Progress {
    fn new(steps: u64) -> Progress {
        let bar = ProgressBar::with_draw_target(Some(steps), ProgressDrawTarget::hidden());
        bar.set_style(
            ProgressStyle::with_template("{bar:40} {pos}/{len} {msg}")
                .expect("the template is valid"),
        );
        Progress {
            bar,
            started: Instant::now(),
        }
    }

    fn start(&self, what: &'static str) {
        self.bar.set_message(what);
    }

    fn finish_step(&self) {
        self.bar.inc(1);
        if self.bar.is_hidden() && self.started.elapsed() > PROGRESS_DELAY {
            self.bar.set_draw_target(ProgressDrawTarget::stderr());
        }
    }
}

/// The figure for one of the paper's, from the runs it compares.
fn paper_figure(figure: &PaperFigure, cases: &Cases) -> Figure {
    let runs: Vec<(&CaseRun, &str, RGBColor)> = figure
        .runs
        .iter()
        .zip(RUN_COLORS.iter().cycle())
        .map(|(&(name, label), &color)| (cases.get(name), label, color))
        .collect();
    let (reference, _, _) = runs[0];
    let fingers = reference.finger_count();
    let panel = |caption: String, y: Quantity, series: Vec<Series>| Panel {
        caption,
        x: TIME,
        y,
        series,
    };
    let panels = match figure.view {
        View::Trajectory => {
            let mut positions = vec![Series::over_time(
                "desired",
                plots::BLACK_LINE,
                Stroke::Dashed,
                &reference.samples,
                |s| s.x_d,
            )];
            positions.extend(runs.iter().map(|&(run, label, color)| {
                Series::over_time(
                    format!("actual, {label}"),
                    color,
                    Stroke::Solid,
                    &run.samples,
                    |s| s.x_o,
                )
            }));
            let errors = runs
                .iter()
                .map(|&(run, label, color)| {
                    Series::over_time(label, color, Stroke::Solid, &run.samples, |s| s.e_o)
                })
                .collect();
            vec![
                panel(
                    "Object position: desired x_d and actual x_o".into(),
                    Quantity::new("x", "m"),
                    positions,
                ),
                panel(
                    "Tracking error e_o = x_d - x_o".into(),
                    Quantity::new("e_o", "m"),
                    errors,
                ),
            ]
        }
        View::Deformation => (0..fingers)
            .map(|i| {
                let initial = reference.scenario.parameters.fingertips[i]
                    .initial_deformation
                    .x;
                let mut series = vec![Series::over_time(
                    "initial state d(0)",
                    plots::BLACK_LINE,
                    Stroke::Dashed,
                    &reference.samples,
                    move |_| initial,
                )];
                series.extend(runs.iter().map(|&(run, label, color)| {
                    Series::over_time(label, color, Stroke::Solid, &run.samples, move |s| s.d[i])
                }));
                panel(
                    format!("Fingertip {}: deformation d[{}]", i + 1, i + 1),
                    Quantity::new("d", "m"),
                    series,
                )
            })
            .collect(),
        View::Gamma => vec![panel(
            "Fundamental gamma = (I*/D) d''".into(),
            Quantity::new("gamma", "N m"),
            Series::per_finger("gamma", Stroke::Solid, &reference.samples, |s, i| {
                s.gamma[i]
            }),
        )],
        View::Fingers => vec![panel(
            "Fingertip joint positions".into(),
            Quantity::new("x_f", "m"),
            Series::per_finger("x_f", Stroke::Solid, &reference.samples, |s, i| s.x_f[i]),
        )],
    };
    Figure {
        title: figure.title.to_string(),
        columns: 1,
        panels,
    }
}

/// summary.md: the metrics of every case and the sampled-data stability of its gamma mode.
fn summary(cases: &Cases) -> String {
    let mut metrics = Table::new(["case"].into_iter().chain(METRIC_HEADERS));
    let mut stability = Table::new([
        "case",
        "gamma_mode",
        "spectral radius",
        "growth rate (1/s)",
        "sampled loop",
    ]);
    let mut descriptions = String::new();
    for Case { run, sampled, .. } in &cases.0 {
        let scenario = &run.scenario;
        metrics.push(
            [scenario.name.clone()]
                .into_iter()
                .chain(metric_cells(&run.metrics)),
        );
        stability.push([
            scenario.name.clone(),
            scenario.parameters.controller.gamma_mode.name().to_string(),
            format!("{:.7}", sampled.spectral_radius),
            significant(sampled.growth_rate, 4),
            if sampled.spectral_radius > 1.0 {
                "grows"
            } else {
                "decays"
            }
            .to_string(),
        ]);
        descriptions += &format!("- **{}**: {}", scenario.name, scenario.description);
        if let Some(notes) = &scenario.notes {
            descriptions += &format!(" *{notes}*");
        }
        descriptions += "\n";
    }
    format!(
        "# Paper cases: summary\n\n\
         Written by `softfinger paper`. Each case runs its scenario file with unilateral \
         contacts, one sample per control period T_c.\n\n{descriptions}\n\
         ## Tracking and deformation over the move\n\n\
         Over the move t_start to t_start + t_move. The deformation swing is the largest \
         max(d) - min(d) of any fingertip in the first and in the last 0.4 s of the move; the \
         growth ratio is last / first (above 1 the oscillation grows). Contact lost: the first \
         sample at which a fingertip had left the object.\n\n{}\n\
         ## Sampled-data stability\n\n\
         Poles of the one-period map of the sampled closed loop at T_c (exact zero-order-hold \
         plant, bilateral contacts), for the case's own gamma mode: growth rate = \
         ln(spectral radius) / T_c.\n\n{}",
        metrics.to_markdown(),
        stability.to_markdown()
    )
}
