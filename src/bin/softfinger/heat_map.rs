//! Stability maps: the growth ratio of the deformation oscillation over a grid of two sweep
//! axes, one coloured cell per run, blue where the oscillation dies out, red where it grows.

use std::path::Path;

use plotters::prelude::*;

use crate::error::{CliError, CliResult};

/// Size of the map (px).
const SIZE: (u32, u32) = (1000, 760);
const FONT: &str = "sans-serif";
/// Growth ratios are coloured by log2, saturating at 1/4 and 4.
const SATURATION: f64 = 2.0;
/// Width of the colour bar and its labels (px).
const COLOUR_BAR_WIDTH: u32 = 150;

/// One map: `values[row][column]` over `columns` (x) and `rows` (y) axis values.
pub struct HeatMap {
    pub title: String,
    /// x axis: its description and the grid values, left to right.
    pub x_description: String,
    pub columns: Vec<String>,
    /// y axis: its description and the grid values, bottom to top.
    pub y_description: String,
    pub rows: Vec<String>,
    /// Growth ratio of each cell (NaN when the run gave none).
    pub values: Vec<Vec<f64>>,
}

/// White at ratio 1, towards blue below and red above, grey when undefined.
fn colour(ratio: f64) -> RGBColor {
    if !ratio.is_finite() || ratio <= 0.0 {
        return RGBColor(170, 170, 170);
    }
    let share = (ratio.log2() / SATURATION).clamp(-1.0, 1.0);
    let fade = |full: u8| (255.0 - share.abs() * (255.0 - f64::from(full))) as u8;
    if share >= 0.0 {
        RGBColor(fade(200), fade(30), fade(30))
    } else {
        RGBColor(fade(30), fade(90), fade(200))
    }
}

/// Draws `map` into a PNG at `path`.
pub fn draw(map: &HeatMap, path: &Path) -> CliResult<()> {
    let failure = |cause: &dyn std::fmt::Display| CliError::file("write", path, cause);
    std::fs::File::create(path).map_err(|cause| failure(&cause))?;
    let root = BitMapBackend::new(path, SIZE).into_drawing_area();
    root.fill(&WHITE).map_err(|e| failure(&e))?;
    let (chart_area, bar_area) = root.split_horizontally(SIZE.0 - COLOUR_BAR_WIDTH);
    let (columns, rows) = (map.columns.len(), map.rows.len());
    let mut chart = ChartBuilder::on(&chart_area)
        .caption(&map.title, (FONT, 22))
        .margin(14)
        .x_label_area_size(60)
        .y_label_area_size(90)
        .build_cartesian_2d(0.0..columns as f64, 0.0..rows as f64)
        .map_err(|e| failure(&e))?;
    let label = |names: &[String], value: f64| {
        let index = value.floor() as usize;
        // Labels sit at cell centres (x.5); other ticks stay blank.
        if (value - index as f64 - 0.5).abs() < 1e-9 && index < names.len() {
            names[index].clone()
        } else {
            String::new()
        }
    };
    let x_label = |value: &f64| label(&map.columns, *value);
    let y_label = |value: &f64| label(&map.rows, *value);
    chart
        .configure_mesh()
        .disable_mesh()
        .x_labels(2 * columns + 1)
        .y_labels(2 * rows + 1)
        .x_label_formatter(&x_label)
        .y_label_formatter(&y_label)
        .x_desc(map.x_description.as_str())
        .y_desc(map.y_description.as_str())
        .label_style((FONT, 14))
        .axis_desc_style((FONT, 18))
        .draw()
        .map_err(|e| failure(&e))?;
    let cells = map.values.iter().enumerate().flat_map(|(row, values)| {
        values.iter().enumerate().map(move |(column, &ratio)| {
            let (x, y) = (column as f64, row as f64);
            Rectangle::new([(x, y), (x + 1.0, y + 1.0)], colour(ratio).filled())
        })
    });
    chart.draw_series(cells).map_err(|e| failure(&e))?;
    draw_colour_bar(&bar_area).map_err(|e| failure(&e))?;
    root.present().map_err(|e| failure(&e))
}

/// The key: growth ratios from 1/4 to 4 with their colours.
fn draw_colour_bar<Backend: DrawingBackend>(
    area: &DrawingArea<Backend, plotters::coord::Shift>,
) -> Result<(), DrawingAreaErrorKind<Backend::ErrorType>> {
    let (top, height, left, width) = (80, 520, 20, 30);
    let steps = 64;
    for step in 0..steps {
        let share = 1.0 - step as f64 / (steps - 1) as f64;
        let ratio = (SATURATION * (2.0 * share - 1.0)).exp2();
        let y = top + step * height / steps;
        area.draw(&Rectangle::new(
            [(left, y), (left + width, y + height / steps + 1)],
            colour(ratio).filled(),
        ))?;
    }
    area.draw(&Text::new(
        "growth ratio",
        (left - 10, top - 40),
        (FONT, 16),
    ))?;
    area.draw(&Text::new(
        "swing last/first",
        (left - 10, top - 22),
        (FONT, 13),
    ))?;
    for (text, share) in [
        ("4", 0.0),
        ("2", 0.25),
        ("1", 0.5),
        ("0.5", 0.75),
        ("0.25", 1.0),
    ] {
        let y = top + (share * f64::from(height)) as i32;
        area.draw(&Text::new(text, (left + width + 8, y - 7), (FONT, 14)))?;
    }
    Ok(())
}
