//! Maps over a grid of two sweep axes, one coloured cell per run: stability maps (the growth
//! ratio of the deformation oscillation, blue where it dies out, red where it grows) and the
//! hand sweeps' grasp robustness maps (the smallest friction margin, tracking errors), with an
//! optional mark written in a cell (slip risk, divergence).

use std::path::Path;

use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};

use crate::error::{CliError, CliResult};

/// Size of the map (px).
const SIZE: (u32, u32) = (1000, 760);
const FONT: &str = "sans-serif";
/// Growth ratios are coloured by log2, saturating at 1/4 and 4.
const SATURATION: f64 = 2.0;
/// Friction margins are coloured from this value (red) through 0 (white) to 1 (blue).
const MARGIN_FLOOR: f64 = -0.5;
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
    /// The value of each cell in the scale's quantity (NaN when the run gave none: grey).
    pub values: Vec<Vec<f64>>,
    /// How values are coloured and the key says so.
    pub scale: Scale,
    /// Text written in each cell (`marks[row][column]`, empty for none), or no marks at all.
    pub marks: Vec<Vec<String>>,
    /// What the marks mean, under the key (empty without marks).
    pub marks_legend: Vec<String>,
}

/// How a map colours its values.
pub enum Scale {
    /// Growth ratio (1): white at 1, blue below, red above, by log2, saturating at 1/4 and 4.
    GrowthRatio,
    /// Friction margin (1): red at MARGIN_FLOOR and below, white at 0, blue at 1.
    FrictionMargin,
    /// log10 of a positive quantity (`heading` names it, in units of 1 `unit`), light at
    /// `low` decades and dark at `high` (low < high).
    Decades {
        heading: String,
        unit: String,
        low: f64,
        high: f64,
    },
}

const UNDEFINED: RGBColor = RGBColor(170, 170, 170);

/// Blends white towards `full` by `share` in [0, 1].
fn towards(full: (u8, u8, u8), share: f64) -> RGBColor {
    let fade = |channel: u8| (255.0 - share.clamp(0.0, 1.0) * (255.0 - f64::from(channel))) as u8;
    RGBColor(fade(full.0), fade(full.1), fade(full.2))
}

const RED: (u8, u8, u8) = (200, 30, 30);
const BLUE: (u8, u8, u8) = (30, 90, 200);
const PURPLE: (u8, u8, u8) = (70, 20, 110);

impl Scale {
    /// The colour of `value`.
    fn colour(&self, value: f64) -> RGBColor {
        if !value.is_finite() {
            return UNDEFINED;
        }
        match self {
            Scale::GrowthRatio => colour(value),
            Scale::FrictionMargin if value < 0.0 => towards(RED, value / MARGIN_FLOOR),
            Scale::FrictionMargin => towards(BLUE, value),
            Scale::Decades { low, high, .. } if value > 0.0 => {
                towards(PURPLE, 0.1 + 0.9 * (value.log10() - low) / (high - low))
            }
            Scale::Decades { .. } => UNDEFINED,
        }
    }

    /// The value at height `share` of the key (0 bottom, 1 top).
    fn value_at(&self, share: f64) -> f64 {
        match self {
            Scale::GrowthRatio => (SATURATION * (2.0 * share - 1.0)).exp2(),
            Scale::FrictionMargin => MARGIN_FLOOR + share * (1.0 - MARGIN_FLOOR),
            Scale::Decades { low, high, .. } => 10f64.powf(low + share * (high - low)),
        }
    }

    /// Two heading lines of the key.
    fn heading(&self) -> [String; 2] {
        match self {
            Scale::GrowthRatio => ["growth ratio".into(), "swing last/first".into()],
            Scale::FrictionMargin => ["friction margin".into(), "min over the run".into()],
            Scale::Decades { heading, unit, .. } => [heading.clone(), format!("log10 ({unit})")],
        }
    }

    /// The key's tick labels and their heights (0 bottom, 1 top).
    fn ticks(&self) -> Vec<(String, f64)> {
        match self {
            Scale::GrowthRatio => ["0.25", "0.5", "1", "2", "4"]
                .into_iter()
                .enumerate()
                .map(|(k, text)| (text.to_string(), k as f64 / 4.0))
                .collect(),
            Scale::FrictionMargin => [-0.5, 0.0, 0.5, 1.0]
                .into_iter()
                .map(|margin| {
                    let share = (margin - MARGIN_FLOOR) / (1.0 - MARGIN_FLOOR);
                    (format!("{margin}"), share)
                })
                .collect(),
            Scale::Decades { low, high, .. } => {
                let (first, last) = (low.ceil() as i32, high.floor() as i32);
                (first..=last)
                    .map(|decade| {
                        let share = (f64::from(decade) - low) / (high - low);
                        (format!("{decade}"), share)
                    })
                    .collect()
            }
        }
    }
}

/// White at ratio 1, towards blue below and red above, grey when undefined.
fn colour(ratio: f64) -> RGBColor {
    if !ratio.is_finite() || ratio <= 0.0 {
        return UNDEFINED;
    }
    let share = (ratio.log2() / SATURATION).clamp(-1.0, 1.0);
    if share >= 0.0 {
        towards(RED, share)
    } else {
        towards(BLUE, -share)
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
        values.iter().enumerate().map(move |(column, &value)| {
            let (x, y) = (column as f64, row as f64);
            Rectangle::new(
                [(x, y), (x + 1.0, y + 1.0)],
                map.scale.colour(value).filled(),
            )
        })
    });
    chart.draw_series(cells).map_err(|e| failure(&e))?;
    let centred = TextStyle::from((FONT, 17).into_font())
        .pos(Pos::new(HPos::Center, VPos::Center))
        .color(&BLACK);
    let marks = map.marks.iter().enumerate().flat_map(|(row, marks)| {
        let style = centred.clone();
        marks
            .iter()
            .enumerate()
            .filter(|(_, mark)| !mark.is_empty())
            .map(move |(column, mark)| {
                Text::new(
                    mark.clone(),
                    (column as f64 + 0.5, row as f64 + 0.5),
                    style.clone(),
                )
            })
    });
    chart.draw_series(marks).map_err(|e| failure(&e))?;
    draw_colour_bar(&bar_area, map).map_err(|e| failure(&e))?;
    root.present().map_err(|e| failure(&e))
}

/// The key: the scale's values with their colours, then what the marks mean.
fn draw_colour_bar<Backend: DrawingBackend>(
    area: &DrawingArea<Backend, plotters::coord::Shift>,
    map: &HeatMap,
) -> Result<(), DrawingAreaErrorKind<Backend::ErrorType>> {
    let (top, height, left, width) = (80, 520, 20, 30);
    let steps = 64;
    for step in 0..steps {
        let share = 1.0 - f64::from(step) / f64::from(steps - 1);
        let y = top + step * height / steps;
        area.draw(&Rectangle::new(
            [(left, y), (left + width, y + height / steps + 1)],
            map.scale.colour(map.scale.value_at(share)).filled(),
        ))?;
    }
    let [heading, subheading] = map.scale.heading();
    area.draw(&Text::new(heading, (left - 10, top - 40), (FONT, 16)))?;
    area.draw(&Text::new(subheading, (left - 10, top - 22), (FONT, 13)))?;
    for (text, share) in map.scale.ticks() {
        let y = top + ((1.0 - share) * f64::from(height)) as i32;
        area.draw(&Text::new(text, (left + width + 8, y - 7), (FONT, 14)))?;
    }
    for (line, text) in map.marks_legend.iter().enumerate() {
        let y = top + height + 20 + 18 * line as i32;
        area.draw(&Text::new(text.as_str(), (left - 10, y), (FONT, 13)))?;
    }
    Ok(())
}
