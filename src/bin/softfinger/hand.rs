//! `softfinger hand`: one hand file (`examples/hands/`) through the general closed loop of
//! Fig. 2: the object's desired and actual motion per active DOF, the tracking error, the
//! normal contact forces, the friction margins and the joint torques, as CSV, a plot and a
//! summary table.

use std::path::{Path, PathBuf};

use plotters::style::RGBColor;
use softfinger::general::{JointKind, ObjectDegreeOfFreedom};
use softfinger::hand_run::{torque_label, HandRow, HandRun};
use softfinger::GammaMode;

use crate::error::{CliError, CliResult};
use crate::plots::{self, Figure, Panel, Quantity, Series, Stroke, TIME};
use crate::run::write_values_csv;
use crate::table::Table;

/// One colour per object DOF in the order x, y, z (and rx, ry, rz).
const AXIS_COLORS: [RGBColor; 3] = [plots::BLUE_LINE, plots::RED_LINE, plots::GREEN_LINE];

/// Drawing and summarising a [`HandRun`] (which it dereferences to).
struct HandReport<'a>(&'a HandRun);

impl std::ops::Deref for HandReport<'_> {
    type Target = HandRun;

    fn deref(&self) -> &HandRun {
        self.0
    }
}

impl HandReport<'_> {
    /// Writes one row per sample in the shortest form that reads back to the same f64.
    fn write_csv(&self, path: &Path) -> CliResult<()> {
        write_values_csv(path, self.column_names(), self.row_values())
    }

    /// The active DOFs that are rotations (`true`) or translations (`false`), with their
    /// index among the active DOFs.
    fn degrees_of_freedom_where(&self, rotation: bool) -> Vec<(usize, ObjectDegreeOfFreedom)> {
        self.degrees_of_freedom
            .iter()
            .copied()
            .enumerate()
            .filter(|(_, dof)| dof.is_rotation() == rotation)
            .collect()
    }

    fn series(
        &self,
        label: String,
        color: RGBColor,
        stroke: Stroke,
        value: impl Fn(&HandRow) -> f64,
    ) -> Series {
        Series::line(
            label,
            color,
            stroke,
            self.rows.iter().map(|row| (row.time, value(row))).collect(),
        )
    }

    /// Motion and tracking-error panels, one pair for translations and one for rotations.
    fn motion_panels(&self) -> Vec<Panel> {
        let mut panels = Vec::new();
        for (rotation, kind, unit) in [(false, "translation", "m"), (true, "rotation", "rad")] {
            let selected = self.degrees_of_freedom_where(rotation);
            if selected.is_empty() {
                continue;
            }
            let mut motion = Vec::new();
            let mut error = Vec::new();
            for (k, (index, dof)) in selected.iter().enumerate() {
                let (index, name, color) = (*index, dof.name(), AXIS_COLORS[k % AXIS_COLORS.len()]);
                motion.push(
                    self.series(format!("{name}_d"), color, Stroke::Dashed, |row| {
                        row.desired[index]
                    }),
                );
                motion.push(self.series(name.to_string(), color, Stroke::Solid, |row| {
                    row.actual[index]
                }));
                error.push(
                    self.series(format!("e_{name}"), color, Stroke::Solid, |row| {
                        row.desired[index] - row.actual[index]
                    }),
                );
            }
            panels.push(Panel {
                caption: format!("Object {kind}: desired (dashed) and actual"),
                x: TIME,
                y: Quantity::new(if rotation { "angle" } else { "position" }, unit),
                series: motion,
            });
            panels.push(Panel {
                caption: format!("Tracking error, {kind}"),
                x: TIME,
                y: Quantity::new("e", unit),
                series: error,
            });
        }
        panels
    }

    /// One series per fingertip, labelled `symbol[i]`, in the finger colours.
    fn per_finger(&self, symbol: &str, value: fn(&HandRow, usize) -> f64) -> Vec<Series> {
        (0..self.finger_count())
            .map(|i| {
                let color = plots::FINGER_COLORS[i % plots::FINGER_COLORS.len()];
                self.series(
                    format!("{symbol}[{}]", i + 1),
                    color,
                    Stroke::Solid,
                    |row| value(row, i),
                )
            })
            .collect()
    }

    /// Every output of the run.
    fn figure(&self) -> Figure {
        let mut panels = self.motion_panels();
        panels.push(Panel {
            caption: "Normal contact force on the object".into(),
            x: TIME,
            y: Quantity::new("f_n", "N"),
            series: self.per_finger("f_n", |row, i| row.normal_force[i]),
        });
        let mut margins = self.per_finger("margin", |row, i| row.friction_margin[i]);
        let threshold = self.description.controller.slip_threshold;
        margins.push(self.series(
            "slip threshold".into(),
            plots::GREY_LINE,
            Stroke::Dashed,
            |_| threshold,
        ));
        panels.push(Panel {
            caption: "Friction margin (slip risk below the threshold)".into(),
            x: TIME,
            y: Quantity::new("margin", "1"),
            series: margins,
        });
        for (kind, name, unit) in [
            (JointKind::Revolute, "revolute", "N m"),
            (JointKind::Prismatic, "prismatic", "N"),
        ] {
            let series: Vec<Series> = self
                .joints
                .iter()
                .enumerate()
                .filter(|(_, joint)| joint.kind == kind)
                .map(|(j, joint)| {
                    let color =
                        plots::FINGER_COLORS[(joint.finger - 1) % plots::FINGER_COLORS.len()];
                    let stroke = if joint.index == 1 {
                        Stroke::Solid
                    } else {
                        Stroke::Dashed
                    };
                    self.series(torque_label(joint), color, stroke, move |row| {
                        row.torques[j]
                    })
                })
                .collect();
            if !series.is_empty() {
                panels.push(Panel {
                    caption: format!("Joint forces, {name} joints (joint 1 solid, others dashed)"),
                    x: TIME,
                    y: Quantity::new("tau", unit),
                    series,
                });
            }
        }
        Figure {
            title: format!(
                "{} (gamma {}): {}",
                self.description.name,
                self.description.controller.gamma_mode.name(),
                self.description.description
            ),
            columns: 2,
            panels,
        }
    }

    /// The summary: the largest tracking error per DOF, and per fingertip the smallest
    /// normal force and friction margin and the samples at slip risk.
    fn summary(&self) -> String {
        let mut errors = Table::new(["object DOF", "max |e|", "final |e|"]);
        for (index, dof) in self.degrees_of_freedom.iter().enumerate() {
            let error = |row: &HandRow| (row.desired[index] - row.actual[index]).abs();
            let largest = self.rows.iter().map(error).fold(0.0, f64::max);
            let last = self.rows.last().map_or(0.0, error);
            let unit = dof.unit();
            errors.push([
                dof.name().to_string(),
                format!("{largest:.3e} {unit}"),
                format!("{last:.3e} {unit}"),
            ]);
        }
        let mut contacts = Table::new([
            "fingertip",
            "min f_n (N)",
            "min friction margin",
            "samples at slip risk",
        ]);
        for i in 0..self.finger_count() {
            let smallest = |value: fn(&HandRow, usize) -> f64| {
                self.rows
                    .iter()
                    .map(|row| value(row, i))
                    .fold(f64::INFINITY, f64::min)
            };
            contacts.push([
                (i + 1).to_string(),
                format!("{:.4}", smallest(|row, i| row.normal_force[i])),
                format!("{:.4}", smallest(|row, i| row.friction_margin[i])),
                self.rows
                    .iter()
                    .filter(|row| row.slip_risk[i])
                    .count()
                    .to_string(),
            ]);
        }
        let last = self.rows.last().map_or(0.0, |row| row.time);
        let ending = match self.diverged_at {
            Some(time) => {
                format!("the integration DIVERGED at t = {time:.4} s; the rows stop there\n")
            }
            None => String::new(),
        };
        format!(
            "{} (gamma {}): {}\n{} samples from 0 s to {last} s\n{ending}\n{}\n{}",
            self.description.name,
            self.description.controller.gamma_mode.name(),
            self.description.description,
            self.rows.len(),
            errors.to_text("  "),
            contacts.to_text("  "),
        )
    }
}

/// The `hand` command: runs the file, writes `<name>-<gamma>.csv` and `.png` into `out`, and
/// returns the summary and the paths written.
pub fn command(
    hand_file: &Path,
    out: &Path,
    gamma: Option<GammaMode>,
    t_stop: Option<f64>,
) -> CliResult<String> {
    let run = HandRun::load(hand_file, gamma, t_stop)
        .map_err(|error| CliError::new(error.to_string()))?;
    let run = HandReport(&run);
    std::fs::create_dir_all(out).map_err(|cause| CliError::file("create", out, cause))?;
    let path = |extension: &str| -> PathBuf { out.join(format!("{}.{extension}", run.stem())) };
    let (csv, png) = (path("csv"), path("png"));
    run.write_csv(&csv)?;
    plots::draw(&run.figure(), &png)?;
    Ok(format!(
        "{}\nwrote {}\nwrote {}\n",
        run.summary(),
        csv.display(),
        png.display()
    ))
}
