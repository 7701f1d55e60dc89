//! The pole plot of `softfinger analyse --plot`: per gamma mode, the sampled loop's eigenvalues
//! in the z plane with the unit circle, and the same eigenvalues as s = ln(z) / T_c (growth
//! rate against frequency), where the ones that grow stand right of the dashed zero line.

use std::path::Path;

use nalgebra::Complex;
use plotters::prelude::*;
use softfinger::GammaMode;

use crate::error::{CliError, CliResult};
use crate::plots::{BLACK_LINE, FINGER_COLORS, GREY_LINE};

/// Size of one panel (px).
const PANEL: u32 = 560;
/// Height reserved for the figure title (px).
const TITLE_HEIGHT: u32 = 50;
const FONT: &str = "sans-serif";
/// Radius of a pole's marker (px).
const MARKER: i32 = 5;
/// Smallest |z| drawn in the s plane.
const PERSISTENT: f64 = 0.5;
/// Points on the drawn unit circle.
const CIRCLE_POINTS: usize = 361;

/// The eigenvalues of one gamma mode's one-period map.
pub struct ModePoles {
    pub mode: GammaMode,
    /// Every eigenvalue z (both members of conjugate pairs).
    pub poles: Vec<Complex<f64>>,
    /// T_c (s).
    pub period: f64,
}

/// Draws the pole plot of `modes` into a PNG at `path`.
pub fn draw(title: &str, modes: &[ModePoles], path: &Path) -> CliResult<()> {
    let failure = |cause: &dyn std::fmt::Display| CliError::file("write", path, cause);
    // The backend reports a missing directory only as a nested image error; creating the
    // file first gives the plain io error.
    std::fs::File::create(path).map_err(|cause| failure(&cause))?;
    let size = (2 * PANEL, modes.len() as u32 * PANEL + TITLE_HEIGHT);
    let root = BitMapBackend::new(path, size).into_drawing_area();
    root.fill(&WHITE).map_err(|e| failure(&e))?;
    let body = root
        .titled(title, (FONT, 24).into_font().style(FontStyle::Bold))
        .map_err(|e| failure(&e))?;
    let areas = body.split_evenly((modes.len(), 2));
    for (index, mode) in modes.iter().enumerate() {
        let color = FINGER_COLORS[index % FINGER_COLORS.len()];
        z_plane(mode, color, &areas[2 * index]).map_err(|e| failure(&e))?;
        s_plane(mode, color, &areas[2 * index + 1]).map_err(|e| failure(&e))?;
    }
    root.present().map_err(|e| failure(&e))
}

type Area<'a> = DrawingArea<BitMapBackend<'a>, plotters::coord::Shift>;
type Failure<'a> = DrawingAreaErrorKind<<BitMapBackend<'a> as DrawingBackend>::ErrorType>;

/// The z plane: the unit circle and the poles, on square axes that hold both.
fn z_plane<'a>(mode: &ModePoles, color: RGBColor, area: &Area<'a>) -> Result<(), Failure<'a>> {
    let reach = mode
        .poles
        .iter()
        .map(|z| z.re.abs().max(z.im.abs()))
        .fold(1.0, f64::max)
        * 1.1;
    let mut chart = ChartBuilder::on(area)
        .caption(format!("gamma = {}: z plane", mode.mode.name()), (FONT, 20))
        .margin(12)
        .x_label_area_size(40)
        .y_label_area_size(56)
        .build_cartesian_2d(-reach..reach, -reach..reach)?;
    chart
        .configure_mesh()
        .x_desc("Re z")
        .y_desc("Im z")
        .label_style((FONT, 14))
        .draw()?;
    let circle = (0..CIRCLE_POINTS).map(|k| {
        let angle = std::f64::consts::TAU * k as f64 / (CIRCLE_POINTS - 1) as f64;
        (angle.cos(), angle.sin())
    });
    chart.draw_series(LineSeries::new(circle, GREY_LINE.stroke_width(1)))?;
    chart.draw_series(
        mode.poles
            .iter()
            .map(|z| Cross::new((z.re, z.im), MARKER, color.stroke_width(2))),
    )?;
    Ok(())
}

/// The s plane: ln(z) / T_c, growth rate (1/s) against frequency (Hz), for the poles with
/// |z| >= [`PERSISTENT`] (the modes that last beyond a period; the fast ones would squeeze the
/// slow modes near z = 1 into the zero line).
fn s_plane<'a>(mode: &ModePoles, color: RGBColor, area: &Area<'a>) -> Result<(), Failure<'a>> {
    let shown: Vec<(f64, f64)> = mode
        .poles
        .iter()
        .filter(|z| z.norm() >= PERSISTENT)
        .map(|z| {
            let s = z.ln() / mode.period;
            (s.re, s.im / std::f64::consts::TAU)
        })
        .collect();
    let reach = shown.iter().map(|p| p.0.abs()).fold(1.0, f64::max) * 1.1;
    let frequency = shown.iter().map(|p| p.1.abs()).fold(1.0, f64::max) * 1.1;
    let mut chart = ChartBuilder::on(area)
        .caption(
            format!(
                "gamma = {}: s = ln(z)/T_c, the {} of {} with |z| >= {PERSISTENT}",
                mode.mode.name(),
                shown.len(),
                mode.poles.len()
            ),
            (FONT, 20),
        )
        .margin(12)
        .x_label_area_size(40)
        .y_label_area_size(56)
        .build_cartesian_2d(-reach..reach, -frequency..frequency)?;
    chart
        .configure_mesh()
        .x_desc("growth rate Re s (1/s)")
        .y_desc("frequency Im s / 2 pi (Hz)")
        .label_style((FONT, 14))
        .draw()?;
    chart.draw_series(DashedLineSeries::new(
        [(0.0, -frequency), (0.0, frequency)],
        8,
        5,
        BLACK_LINE.stroke_width(1),
    ))?;
    chart.draw_series(
        shown
            .iter()
            .map(|&(re, im)| Cross::new((re, im), MARKER, color.stroke_width(2))),
    )?;
    Ok(())
}
