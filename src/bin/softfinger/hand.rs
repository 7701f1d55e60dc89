//! `softfinger hand`: one hand file (`examples/hands/`) through the general closed loop of
//! Fig. 2: the object's desired and actual motion per active DOF, the tracking error, the
//! normal contact forces, the friction margins and the joint torques, as CSV, a plot and a
//! summary table.

use std::path::{Path, PathBuf};

use plotters::style::RGBColor;
use softfinger::general::{
    GeneralClosedLoop, GeneralError, Hand, HandDescription, JointInfo, JointKind,
    ObjectDegreeOfFreedom, ObjectPose,
};
use softfinger::GammaMode;

use crate::error::{CliError, CliResult};
use crate::plots::{self, Figure, Panel, Quantity, Series, Stroke, TIME};
use crate::run::{check_sample_count, write_values_csv};
use crate::table::Table;

/// One colour per object DOF in the order x, y, z (and rx, ry, rz).
const AXIS_COLORS: [RGBColor; 3] = [plots::BLUE_LINE, plots::RED_LINE, plots::GREEN_LINE];

/// The loop's outputs at one sample instant.
struct Row {
    /// Sample time (s).
    time: f64,
    /// Desired coordinates of the active DOFs (m or rad).
    desired: Vec<f64>,
    /// Actual coordinates of the active DOFs (m or rad; rotations as the rotation vector
    /// relative to the initial orientation).
    actual: Vec<f64>,
    /// Normal contact force per fingertip on the object (N).
    normal_force: Vec<f64>,
    /// Friction margin per fingertip (1): 1 - the larger of the tangential and torsional
    /// friction ratios.
    friction_margin: Vec<f64>,
    /// Whether the margin is below the hand's slip threshold.
    slip_risk: Vec<bool>,
    /// Joint generalised forces held from this sample (N m or N).
    torques: Vec<f64>,
    /// Joint positions phi (rad or m).
    joint_positions: Vec<f64>,
    /// Object pose: centre of mass (m) and orientation quaternion [w, x, y, z].
    object_pose: ObjectPose,
    /// Per fingertip, the deformation in its contact frame (m, m, m, rad), eq. (3).
    deformation: Vec<[f64; 4]>,
    /// Per fingertip, the contact force on the object in its contact frame (N, N, N, N m).
    contact_force: Vec<[f64; 4]>,
    /// Per fingertip, whether it touches the object.
    contact: Vec<bool>,
}

/// A hand file and the closed-loop run it produced.
pub struct HandRun {
    description: HandDescription,
    degrees_of_freedom: Vec<ObjectDegreeOfFreedom>,
    joints: Vec<JointInfo>,
    rows: Vec<Row>,
    /// When the integration diverged (s), if it did; the rows stop there.
    diverged_at: Option<f64>,
}

impl HandRun {
    /// Loads the hand file at `path`, overrides its gamma mode if asked, and runs its closed
    /// loop to `t_stop` (s), or over its task's duration.
    pub fn load(path: &Path, gamma: Option<GammaMode>, t_stop: Option<f64>) -> CliResult<HandRun> {
        let mut description =
            HandDescription::load(path).map_err(|error| CliError::new(error.to_string()))?;
        if let Some(mode) = gamma {
            description.controller.gamma_mode = mode;
        }
        let hand = Hand::new(&description).map_err(|error| CliError::new(error.to_string()))?;
        let t_stop = t_stop.unwrap_or(hand.task_duration());
        check_sample_count(path, t_stop, hand.control_period())?;
        let periods = (t_stop / hand.control_period()).round();
        let failure = |error: GeneralError| CliError::new(format!("{}: {error}", path.display()));
        let mut closed_loop = GeneralClosedLoop::new(&hand).map_err(failure)?;
        let mut rows = vec![row(&closed_loop)];
        let mut diverged_at = None;
        for _ in 0..periods as u64 {
            match closed_loop.step() {
                Ok(()) => rows.push(row(&closed_loop)),
                Err(GeneralError::Diverged { time }) => {
                    diverged_at = Some(time);
                    break;
                }
                Err(error) => return Err(failure(error)),
            }
        }
        Ok(HandRun {
            degrees_of_freedom: hand.object_degrees_of_freedom().to_vec(),
            joints: hand.joints().to_vec(),
            description,
            rows,
            diverged_at,
        })
    }

    fn finger_count(&self) -> usize {
        self.description.fingers.len()
    }

    /// The file name stem of the outputs: the hand's name and the gamma mode.
    pub fn stem(&self) -> String {
        format!(
            "{}-{}",
            self.description.name,
            self.description.controller.gamma_mode.name()
        )
    }

    /// The CSV header: `time`, per active DOF `<dof>_d`, `<dof>`, `e_<dof>`, per fingertip
    /// `f_n[i]`, `friction_margin[i]`, `slip_risk[i]`, per joint `tau[finger.joint]`; then the
    /// plant's state under the names of the hand's FMU variables (what `softfinger view`
    /// draws): per joint `finger[i].joint[j].phi`, `object.position[1..3]`,
    /// `object.orientation[1..4]`, per fingertip `finger[i].deformation[1..4]`,
    /// `finger[i].contact_force[1..4]` and `finger[i].contact`.
    pub fn column_names(&self) -> Vec<String> {
        let mut names = vec!["time".to_string()];
        for dof in &self.degrees_of_freedom {
            let name = dof.name();
            names.extend([format!("{name}_d"), name.to_string(), format!("e_{name}")]);
        }
        for i in 1..=self.finger_count() {
            names.extend([
                format!("f_n[{i}]"),
                format!("friction_margin[{i}]"),
                format!("slip_risk[{i}]"),
            ]);
        }
        names.extend(self.joints.iter().map(torque_label));
        names.extend(
            self.joints
                .iter()
                .map(|joint| format!("finger[{}].joint[{}].phi", joint.finger, joint.index)),
        );
        names.extend((1..=3).map(|k| format!("object.position[{k}]")));
        names.extend((1..=4).map(|k| format!("object.orientation[{k}]")));
        for i in 1..=self.finger_count() {
            names.extend((1..=4).map(|k| format!("finger[{i}].deformation[{k}]")));
            names.extend((1..=4).map(|k| format!("finger[{i}].contact_force[{k}]")));
            names.push(format!("finger[{i}].contact"));
        }
        names
    }

    /// The hand file the run came from, with the gamma mode it ran in.
    pub fn description(&self) -> &HandDescription {
        &self.description
    }

    /// When the integration diverged (s), if it did.
    pub fn diverged_at(&self) -> Option<f64> {
        self.diverged_at
    }

    /// One row of values per sample, in the order of [`HandRun::column_names`].
    pub fn values(&self) -> impl Iterator<Item = Vec<f64>> + '_ {
        self.rows.iter().map(|row| {
            let mut values = vec![row.time];
            for (desired, actual) in row.desired.iter().zip(&row.actual) {
                values.extend([*desired, *actual, desired - actual]);
            }
            for i in 0..self.finger_count() {
                values.extend([
                    row.normal_force[i],
                    row.friction_margin[i],
                    f64::from(u8::from(row.slip_risk[i])),
                ]);
            }
            values.extend(&row.torques);
            values.extend(&row.joint_positions);
            values.extend(row.object_pose.position);
            values.extend(row.object_pose.orientation);
            for i in 0..self.finger_count() {
                values.extend(row.deformation[i]);
                values.extend(row.contact_force[i]);
                values.push(f64::from(u8::from(row.contact[i])));
            }
            values
        })
    }

    /// Writes one row per sample in the shortest form that reads back to the same f64.
    pub fn write_csv(&self, path: &Path) -> CliResult<()> {
        write_values_csv(path, self.column_names(), self.values())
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
        value: impl Fn(&Row) -> f64,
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
    fn per_finger(&self, symbol: &str, value: fn(&Row, usize) -> f64) -> Vec<Series> {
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
    pub fn figure(&self) -> Figure {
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
    pub fn summary(&self) -> String {
        let mut errors = Table::new(["object DOF", "max |e|", "final |e|"]);
        for (index, dof) in self.degrees_of_freedom.iter().enumerate() {
            let error = |row: &Row| (row.desired[index] - row.actual[index]).abs();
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
            let smallest = |value: fn(&Row, usize) -> f64| {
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

/// `tau[finger.joint]`, both 1-based.
fn torque_label(joint: &JointInfo) -> String {
    format!("tau[{}.{}]", joint.finger, joint.index)
}

/// The loop's outputs at its latest sample.
fn row(closed_loop: &GeneralClosedLoop) -> Row {
    let hand = closed_loop.hand();
    let plant = closed_loop.plant();
    Row {
        time: closed_loop.time(),
        desired: closed_loop.desired().to_vec(),
        actual: plant.object_coordinates(hand).collect(),
        normal_force: (1..=hand.finger_count())
            .map(|finger| plant.contact_forces(finger)[0])
            .collect(),
        friction_margin: closed_loop.friction_margins().to_vec(),
        slip_risk: closed_loop.slip_risk().to_vec(),
        torques: closed_loop.torques().to_vec(),
        joint_positions: plant.joint_positions().to_vec(),
        object_pose: plant.object_pose(),
        deformation: (1..=hand.finger_count())
            .map(|finger| plant.deformation(finger))
            .collect(),
        contact_force: (1..=hand.finger_count())
            .map(|finger| plant.contact_forces(finger))
            .collect(),
        contact: (1..=hand.finger_count())
            .map(|finger| plant.in_contact(finger))
            .collect(),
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
    let run = HandRun::load(hand_file, gamma, t_stop)?;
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
