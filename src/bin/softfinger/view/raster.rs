//! The GIF of a scene, rendered off-screen: the page's picture (view.js) drawn by the same
//! rules in Rust, one frame per 40 ms of simulated time played in real time, the runs side by
//! side with their labels, time, exaggeration factor and tracking-error plot.

use std::path::Path;

use nalgebra::{Matrix3, Vector3};
use plotters::coord::Shift;
use plotters::prelude::*;

use super::scene::{frame_at, DrawnTip, Frame, Pose, Scene, SceneRun};
use crate::error::{CliError, CliResult};

/// Size of one run's panel (pixels): the 3D view on top, the error plot below.
const PANEL: (u32, u32) = (480, 420);
const PLOT_HEIGHT: u32 = 90;
/// Simulated time per GIF frame (s), played in real time.
const FRAME_TIME: f64 = 0.04;
const FIELD_OF_VIEW: f64 = 35.0 * std::f64::consts::PI / 180.0;

const BACKGROUND: RGBColor = RGBColor(244, 246, 248);
const LINK: [f64; 3] = [112.0, 128.0, 150.0];
const JOINT: [f64; 3] = [52.0, 63.0, 78.0];
const TIP_CLOSED: [f64; 3] = [70.0, 170.0, 95.0];
const TIP_OPEN: [f64; 3] = [165.0, 170.0, 176.0];
const OBJECT_LIGHT: [f64; 3] = [240.0, 205.0, 140.0];
const OBJECT_DARK: [f64; 3] = [206.0, 150.0, 62.0];
const GHOST: RGBColor = RGBColor(40, 90, 200);
const FORCE: RGBColor = RGBColor(215, 40, 40);
const RAIL: RGBColor = RGBColor(130, 138, 150);
const GRID: RGBColor = RGBColor(214, 218, 223);
const TEXT: RGBColor = RGBColor(29, 39, 48);

type Vector = Vector3<f64>;

/// The orbit camera of the scene's starting view, projecting onto a panel.
struct Camera {
    eye: Vector,
    forward: Vector,
    right: Vector,
    up: Vector,
    light: Vector,
    focal: f64,
    center: (f64, f64),
}

impl Camera {
    fn new(scene: &Scene, width: f64, height: f64) -> Camera {
        let camera = &scene.camera;
        let (elevation, azimuth) = (camera.elevation, camera.azimuth);
        let target = Vector::from(camera.target);
        let direction = Vector::new(
            elevation.cos() * azimuth.cos(),
            elevation.cos() * azimuth.sin(),
            elevation.sin(),
        );
        let eye = target + direction * camera.distance;
        let forward = (target - eye).normalize();
        let right = forward.cross(&Vector::z()).normalize();
        let up = right.cross(&forward);
        Camera {
            eye,
            forward,
            right,
            up,
            light: (-forward + up * 0.7 - right * 0.4).normalize(),
            focal: height / (2.0 * (FIELD_OF_VIEW / 2.0).tan()),
            center: (width / 2.0, height / 2.0),
        }
    }

    /// Pixel coordinates and depth (m) of a world point.
    fn project(&self, point: &Vector) -> (f64, f64, f64) {
        let relative = point - self.eye;
        let depth = relative.dot(&self.forward).max(1e-6);
        (
            self.center.0 + self.focal * relative.dot(&self.right) / depth,
            self.center.1 - self.focal * relative.dot(&self.up) / depth,
            depth,
        )
    }
}

/// A shape to paint: a filled triangle or a line, at its mean depth.
enum Shape {
    Triangle([(i32, i32); 3], RGBColor),
    Line([(i32, i32); 2], RGBColor, u32),
}

/// Collects shapes, then paints them back to front; arrows go on top.
struct Painter<'a> {
    camera: &'a Camera,
    shapes: Vec<(f64, Shape)>,
    arrows: Vec<((f64, f64), (f64, f64))>,
}

fn pixel((x, y, _): (f64, f64, f64)) -> (i32, i32) {
    (x.round() as i32, y.round() as i32)
}

impl Painter<'_> {
    fn triangle(&mut self, a: Vector, b: Vector, c: Vector, color: [f64; 3]) {
        let perpendicular = (b - a).cross(&(c - a));
        // The poles' fans have triangles of no area.
        if perpendicular.norm() < 1e-14 {
            return;
        }
        let shade = 0.35 + 0.65 * perpendicular.normalize().dot(&self.camera.light).abs();
        let points = [a, b, c].map(|p| self.camera.project(&p));
        let depth = points.iter().map(|p| p.2).sum::<f64>() / 3.0;
        let [r, g, b] = color.map(|channel| (channel * shade).clamp(0.0, 255.0) as u8);
        self.shapes
            .push((depth, Shape::Triangle(points.map(pixel), RGBColor(r, g, b))));
    }

    fn quad(&mut self, a: Vector, b: Vector, c: Vector, d: Vector, color: [f64; 3]) {
        self.triangle(a, b, c, color);
        self.triangle(a, c, d, color);
    }

    /// The cell (i, j) of a surface whose grid points are `at(i, j)`.
    fn cell(&mut self, at: &impl Fn(usize, usize) -> Vector, i: usize, j: usize, color: [f64; 3]) {
        self.quad(
            at(i, j),
            at(i + 1, j),
            at(i + 1, j + 1),
            at(i, j + 1),
            color,
        );
    }

    fn line(&mut self, a: Vector, b: Vector, color: RGBColor, width: u32) {
        let points = [a, b].map(|p| self.camera.project(&p));
        let depth = (points[0].2 + points[1].2) / 2.0 - 1e-9;
        self.shapes
            .push((depth, Shape::Line(points.map(pixel), color, width)));
    }

    fn arrow(&mut self, from: Vector, to: Vector) {
        let (a, b) = (self.camera.project(&from), self.camera.project(&to));
        self.arrows.push(((a.0, a.1), (b.0, b.1)));
    }

    fn paint(mut self, area: &DrawingArea<BitMapBackend, Shift>) -> CliResult<()> {
        self.shapes.sort_by(|p, q| q.0.total_cmp(&p.0));
        for (_, shape) in &self.shapes {
            match shape {
                Shape::Triangle(points, color) => {
                    area.draw(&Polygon::new(points.to_vec(), color.filled()))
                }
                Shape::Line(points, color, width) => area.draw(&PathElement::new(
                    points.to_vec(),
                    color.stroke_width(*width),
                )),
            }
            .map_err(drawing_error)?;
        }
        for ((x0, y0), (x1, y1)) in self.arrows {
            let length = (x1 - x0).hypot(y1 - y0);
            if length < 1.0 {
                continue;
            }
            let (ux, uy) = ((x1 - x0) / length, (y1 - y0) / length);
            let head = (0.4 * length).min(10.0);
            let at = |x: f64, y: f64| (x.round() as i32, y.round() as i32);
            area.draw(&PathElement::new(
                vec![at(x0, y0), at(x1 - ux * head, y1 - uy * head)],
                FORCE.stroke_width(3),
            ))
            .map_err(drawing_error)?;
            area.draw(&Polygon::new(
                vec![
                    at(x1, y1),
                    at(
                        x1 - ux * head - uy * head * 0.5,
                        y1 - uy * head + ux * head * 0.5,
                    ),
                    at(
                        x1 - ux * head + uy * head * 0.5,
                        y1 - uy * head - ux * head * 0.5,
                    ),
                ],
                FORCE.filled(),
            ))
            .map_err(drawing_error)?;
        }
        Ok(())
    }
}

fn drawing_error(cause: impl std::fmt::Display) -> CliError {
    CliError::new(format!("cannot draw the GIF: {cause}"))
}

fn rotation(pose: &Pose) -> Matrix3<f64> {
    Matrix3::from_row_slice(&pose.rotation)
}

/// Two unit vectors perpendicular to `axis` and to each other.
fn perpendiculars(axis: &Vector) -> (Vector, Vector) {
    let u = axis.normalize();
    let helper = if u.x.abs() < 0.9 {
        Vector::x()
    } else {
        Vector::y()
    };
    let e1 = u.cross(&helper).normalize();
    (e1, u.cross(&e1))
}

fn cylinder(
    painter: &mut Painter,
    from: Vector,
    to: Vector,
    radius: f64,
    sides: usize,
    color: [f64; 3],
) {
    let (e1, e2) = perpendiculars(&(to - from));
    let ring = |center: Vector| -> Vec<Vector> {
        (0..sides)
            .map(|k| {
                let angle = 2.0 * std::f64::consts::PI * (k as f64 + 0.5) / sides as f64;
                center + e1 * (radius * angle.cos()) + e2 * (radius * angle.sin())
            })
            .collect()
    };
    let (a, b) = (ring(from), ring(to));
    for k in 0..sides {
        let next = (k + 1) % sides;
        painter.quad(a[k], a[next], b[next], b[k], color);
        painter.triangle(from, a[next], a[k], color);
        painter.triangle(to, b[k], b[next], color);
    }
}

fn sphere(painter: &mut Painter, pose: &Pose, radius: f64) {
    let (stacks, slices) = (12, 18);
    let (center, turn) = (Vector::from(pose.position), rotation(pose));
    let local = |theta: f64, phi: f64| {
        Vector::new(
            theta.sin() * phi.cos(),
            theta.sin() * phi.sin(),
            theta.cos(),
        )
    };
    let angles = |i: f64, j: f64| {
        (
            std::f64::consts::PI * i / stacks as f64,
            2.0 * std::f64::consts::PI * j / slices as f64,
        )
    };
    let at = |i: usize, j: usize| {
        let (theta, phi) = angles(i as f64, j as f64);
        center + turn * local(theta, phi) * radius
    };
    for i in 0..stacks {
        for j in 0..slices {
            let (theta, phi) = angles(i as f64 + 0.5, j as f64 + 0.5);
            let middle = local(theta, phi);
            let color = if middle.x * middle.y * middle.z >= 0.0 {
                OBJECT_LIGHT
            } else {
                OBJECT_DARK
            };
            painter.cell(&at, i, j, color);
        }
    }
}

fn hemisphere(painter: &mut Painter, drawn: &DrawnTip, color: [f64; 3]) {
    let (stacks, slices) = (6, 16);
    let at = |i: usize, j: usize| {
        let theta = std::f64::consts::FRAC_PI_2 * i as f64 / stacks as f64;
        let phi = 2.0 * std::f64::consts::PI * j as f64 / slices as f64;
        drawn.base
            + drawn.pole * theta.cos()
            + drawn.radius_1 * (theta.sin() * phi.cos())
            + drawn.radius_2 * (theta.sin() * phi.sin())
    };
    for j in 0..slices {
        for i in 0..stacks {
            painter.cell(&at, i, j, color);
        }
        painter.triangle(drawn.base, at(stacks, j), at(stacks, j + 1), color);
    }
}

fn ghost(painter: &mut Painter, pose: &Pose, radius: f64) {
    let (center, turn) = (Vector::from(pose.position), rotation(pose));
    let segments = 32;
    for (first, second) in [(0, 1), (1, 2), (2, 0)] {
        let point = |k: usize| {
            let angle = 2.0 * std::f64::consts::PI * k as f64 / segments as f64;
            let mut local = Vector::zeros();
            local[first] = angle.cos() * radius;
            local[second] = angle.sin() * radius;
            center + turn * local
        };
        // Every other segment: a dashed circle.
        for k in (0..segments).step_by(2) {
            painter.line(point(k), point(k + 1), GHOST, 2);
        }
    }
    painter.line(
        center,
        center + turn * Vector::x() * (1.4 * radius),
        GHOST,
        2,
    );
}

fn grid(painter: &mut Painter, scene: &Scene, run: &SceneRun) {
    let target = Vector::from(scene.camera.target);
    let z = target.z - 1.3 * run.object_radius;
    let extent = scene.camera.distance * 0.3;
    let step = 10f64.powf((extent / 4.0).log10().floor());
    let count = (extent / step).floor();
    let (cx, cy) = (
        (target.x / step).round() * step,
        (target.y / step).round() * step,
    );
    let mut k = -count;
    while k <= count {
        let (along, across) = (k * step, count * step);
        painter.line(
            Vector::new(cx + along, cy - across, z),
            Vector::new(cx + along, cy + across, z),
            GRID,
            1,
        );
        painter.line(
            Vector::new(cx - across, cy + along, z),
            Vector::new(cx + across, cy + along, z),
            GRID,
            1,
        );
        k += 1.0;
    }
}

fn draw_scene(painter: &mut Painter, scene: &Scene, run: &SceneRun, frame: &Frame) {
    grid(painter, scene, run);
    let radius = run.object_radius;
    sphere(painter, &frame.object, radius);
    if let Some(pose) = &frame.ghost {
        ghost(painter, pose, 1.02 * radius);
    }
    for (finger, shape) in frame.fingers.iter().zip(&run.fingers) {
        let link = shape.link_radius;
        for [a, b] in &finger.links {
            cylinder(painter, Vector::from(*a), Vector::from(*b), link, 8, LINK);
        }
        for [a, b] in &finger.rails {
            painter.line(Vector::from(*a), Vector::from(*b), RAIL, 2);
        }
        for joint in &finger.joints {
            let revolute = joint.kind == softfinger::general::JointKind::Revolute;
            let half = Vector::from(joint.axis) * (if revolute { 1.3 } else { 1.6 } * link);
            let position = Vector::from(joint.position);
            let sides = if revolute { 12 } else { 4 };
            cylinder(
                painter,
                position - half,
                position + half,
                1.5 * link,
                sides,
                JOINT,
            );
        }
        let drawn = DrawnTip::new(&finger.tip, shape.tip_radius, scene.exaggeration);
        let center = Vector::from(finger.tip_center);
        if (drawn.base - center).norm() > 1e-6 {
            cylinder(painter, center, drawn.base, link, 8, LINK);
        }
        let color = if finger.tip.contact {
            TIP_CLOSED
        } else {
            TIP_OPEN
        };
        hemisphere(painter, &drawn, color);
        let contact_point = Vector::from(finger.tip.undeformed)
            + Vector::from(finger.tip.normal) * shape.tip_radius;
        painter.arrow(
            contact_point,
            contact_point + Vector::from(finger.force) * scene.force_scale,
        );
    }
}

/// Reads one tracking error of a frame.
type ErrorOf = fn(&Frame) -> Option<f64>;

/// The tracking-error plot of a run up to sample `index`: translation (blue) and rotation
/// (orange) error norms, each on its own scale.
fn draw_plot(
    area: &DrawingArea<BitMapBackend, Shift>,
    scene: &Scene,
    run: &SceneRun,
    index: usize,
) -> CliResult<()> {
    let (width, height) = area.dim_in_pixel();
    let (width, height) = (f64::from(width), f64::from(height));
    let duration = scene.duration();
    let x = |t: f64| (40.0 + (width - 50.0) * t / duration) as i32;
    let style = ("sans-serif", 12).into_font().color(&TEXT);
    let series: [(ErrorOf, &str, &str, RGBColor); 2] = [
        (
            |frame| frame.translation_error,
            "|e| translation",
            "m",
            RGBColor(30, 90, 200),
        ),
        (
            |frame| frame.rotation_error,
            "|e| rotation",
            "rad",
            RGBColor(200, 100, 20),
        ),
    ];
    let mut written = 0;
    for (value, name, unit, color) in series {
        if value(&run.frames[0]).is_none() {
            continue;
        }
        let largest = run.frames.iter().filter_map(value).fold(0.0, f64::max);
        let largest = if largest > 0.0 { largest } else { 1.0 };
        let y = |v: f64| (height - 12.0 - (height - 30.0) * v / largest) as i32;
        let points: Vec<(i32, i32)> = run.frames[..=index]
            .iter()
            .zip(&run.time)
            .map(|(frame, &t)| (x(t), y(value(frame).unwrap_or(0.0))))
            .collect();
        area.draw(&PathElement::new(points, color.stroke_width(2)))
            .map_err(drawing_error)?;
        area.draw_text(
            &format!("{name} (max {largest:.2e} {unit})"),
            &style.color(&color),
            (42 + 220 * written, 2),
        )
        .map_err(drawing_error)?;
        written += 1;
    }
    if written == 0 {
        area.draw_text("no desired motion recorded", &style, (42, 30))
            .map_err(drawing_error)?;
    }
    let cursor = x(run.time[index]);
    area.draw(&PathElement::new(
        vec![(cursor, 14), (cursor, height as i32 - 12)],
        RGBColor(136, 149, 162).stroke_width(1),
    ))
    .map_err(drawing_error)?;
    Ok(())
}

/// Draws the frame at time `t` (s) of every run into its panel.
fn draw_frame(root: &DrawingArea<BitMapBackend, Shift>, scene: &Scene, t: f64) -> CliResult<()> {
    root.fill(&BACKGROUND).map_err(drawing_error)?;
    let panels = root.split_evenly((1, scene.runs.len()));
    let (width, height) = (f64::from(PANEL.0), f64::from(PANEL.1 - PLOT_HEIGHT));
    let camera = Camera::new(scene, width, height);
    for (panel, run) in panels.iter().zip(&scene.runs) {
        let (view, plot) = panel.split_vertically(PANEL.1 - PLOT_HEIGHT);
        let index = frame_at(&run.time, t);
        let mut painter = Painter {
            camera: &camera,
            shapes: Vec::new(),
            arrows: Vec::new(),
        };
        draw_scene(&mut painter, scene, run, &run.frames[index]);
        painter.paint(&view)?;
        let style = ("sans-serif", 14).into_font().color(&TEXT);
        let title = run.label.split(':').next().unwrap_or_default();
        view.draw_text(title, &style, (8, 6))
            .map_err(drawing_error)?;
        let contacts: Vec<&str> = run.frames[index]
            .fingers
            .iter()
            .map(|finger| {
                if finger.tip.contact {
                    "contact"
                } else {
                    "OPEN"
                }
            })
            .collect();
        let lines = [
            format!("t = {:.3} s", run.time[index]),
            format!(
                "deformation drawn x{:.1}; 1 N = {:.0} mm",
                scene.exaggeration,
                scene.force_scale * 1000.0
            ),
            format!("tips: {}", contacts.join(", ")),
        ];
        for (k, line) in lines.iter().enumerate() {
            view.draw_text(
                line,
                &("sans-serif", 12).into_font().color(&TEXT),
                (8, 26 + 16 * k as i32),
            )
            .map_err(drawing_error)?;
        }
        draw_plot(&plot, scene, run, index)?;
    }
    Ok(())
}

/// Renders the scene into an animated GIF at `path`; returns the number of frames.
pub fn write_gif(scene: &Scene, path: &Path) -> CliResult<usize> {
    let size = (PANEL.0 * scene.runs.len() as u32, PANEL.1);
    let backend = BitMapBackend::gif(path, size, (FRAME_TIME * 1000.0) as u32)
        .map_err(|cause| CliError::file("write", path, cause))?;
    let root = backend.into_drawing_area();
    let count = (scene.duration() / FRAME_TIME).floor() as usize + 1;
    for k in 0..count {
        draw_frame(&root, scene, k as f64 * FRAME_TIME)?;
        root.present()
            .map_err(|cause| CliError::file("write", path, cause))?;
    }
    Ok(count)
}
