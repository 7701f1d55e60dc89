//! The one line-chart helper behind every PNG the program writes: a [`Figure`] is a titled grid
//! of [`Panel`]s, a panel a set of [`Series`] against two labelled axes. Each axis shows its
//! quantity in the SI prefix that keeps the tick labels between 1 and 1000 (a deformation of
//! 0.0025 m is drawn as 2.5 mm), with as many decimals as the ticks need and no more.

use std::borrow::Cow;
use std::ops::Range;
use std::path::Path;

use plotters::coord::types::RangedCoordf64;
use plotters::coord::Shift;
use plotters::element::DashedPathElement;
use plotters::prelude::*;
use softfinger::Sample;

use crate::error::{CliError, CliResult};

/// Width of one panel column (px).
const PANEL_WIDTH: u32 = 900;
/// Height of one panel row (px).
const PANEL_HEIGHT: u32 = 430;
/// Height reserved for the figure title (px).
const TITLE_HEIGHT: u32 = 50;
/// Most tick labels on an axis.
const TICK_COUNT: usize = 8;
/// Space around each panel (px).
const PANEL_MARGIN: u32 = 14;
/// Space for the tick labels and the description below the x axis (px).
const X_LABEL_AREA: u32 = 52;
/// Space for the tick labels and the description left of the y axis (px).
const Y_LABEL_AREA: u32 = 84;
/// Height of the panel caption (px).
const CAPTION_HEIGHT: u32 = 34;
const FONT: &str = "sans-serif";
const FIGURE_TITLE_SIZE: u32 = 28;
const CAPTION_SIZE: u32 = 22;
const AXIS_DESCRIPTION_SIZE: u32 = 19;
const TICK_LABEL_SIZE: u32 = 16;
const LEGEND_SIZE: u32 = 16;
/// Rough width of one legend character at [`LEGEND_SIZE`] (px), to place the legend.
const LEGEND_CHARACTER_WIDTH: u32 = 9;
/// Width of a line (px).
const LINE_WIDTH: u32 = 2;
/// Width of the line of finger 1 (px), see [`Series::per_finger`].
const WIDE_LINE_WIDTH: u32 = 4;
/// Dash and gap of a dashed line (px).
const DASH_LENGTH: u32 = 10;
const GAP_LENGTH: u32 = 6;
/// Length of the line sample in the legend (px).
const LEGEND_LINE_LENGTH: i32 = 30;
/// Height of one legend entry (px).
const LEGEND_ENTRY_HEIGHT: u32 = 22;

/// Line colours, in the order figures use them.
pub const BLACK_LINE: RGBColor = RGBColor(0, 0, 0);
pub const BLUE_LINE: RGBColor = RGBColor(31, 119, 180);
pub const RED_LINE: RGBColor = RGBColor(214, 39, 40);
pub const GREEN_LINE: RGBColor = RGBColor(44, 160, 44);
pub const ORANGE_LINE: RGBColor = RGBColor(255, 127, 14);
pub const GREY_LINE: RGBColor = RGBColor(120, 120, 120);
/// One colour per finger, finger 1 first.
pub const FINGER_COLORS: [RGBColor; 4] = [BLUE_LINE, RED_LINE, GREEN_LINE, ORANGE_LINE];

/// How a line is drawn.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Stroke {
    Solid,
    Dashed,
}

/// One line of a panel.
#[derive(Clone, Debug)]
pub struct Series {
    /// Text in the legend.
    pub label: String,
    pub color: RGBColor,
    pub stroke: Stroke,
    /// Line width (px).
    pub width: u32,
    /// (x, y) in the axes' SI base units; non-finite points are left out.
    pub points: Vec<(f64, f64)>,
}

/// A quantity on an axis: its symbol and its SI base unit, e.g. `d` in `m`.
#[derive(Clone, Debug)]
pub struct Quantity {
    pub symbol: Cow<'static, str>,
    pub unit: &'static str,
}

impl Quantity {
    pub const fn new(symbol: &'static str, unit: &'static str) -> Quantity {
        Quantity {
            symbol: Cow::Borrowed(symbol),
            unit,
        }
    }

    /// A quantity whose symbol is only known at run time (a sweep axis).
    pub fn named(symbol: String, unit: &'static str) -> Quantity {
        Quantity {
            symbol: Cow::Owned(symbol),
            unit,
        }
    }
}

/// Time, the x axis of every chart.
pub const TIME: Quantity = Quantity::new("t", "s");

/// One chart.
#[derive(Clone, Debug)]
pub struct Panel {
    pub caption: String,
    pub x: Quantity,
    pub y: Quantity,
    pub series: Vec<Series>,
}

/// A titled grid of panels, filled row by row.
#[derive(Clone, Debug)]
pub struct Figure {
    pub title: String,
    pub columns: usize,
    pub panels: Vec<Panel>,
}

impl Series {
    /// A line of the normal width through `points` (SI base units).
    pub fn line(
        label: impl Into<String>,
        color: RGBColor,
        stroke: Stroke,
        points: Vec<(f64, f64)>,
    ) -> Series {
        Series {
            label: label.into(),
            color,
            stroke,
            width: LINE_WIDTH,
            points,
        }
    }

    /// A series of one output of the planar loop over time.
    pub fn over_time(
        label: impl Into<String>,
        color: RGBColor,
        stroke: Stroke,
        samples: &[Sample],
        value: impl Fn(&Sample) -> f64,
    ) -> Series {
        let points = samples.iter().map(|s| (s.time, value(s))).collect();
        Series::line(label, color, stroke, points)
    }

    /// One series per finger over time, labelled `symbol[i]` (1-based), in [`FINGER_COLORS`];
    /// finger 1 is drawn wider, so that fingers whose curves coincide all stay visible.
    pub fn per_finger(
        symbol: &str,
        stroke: Stroke,
        samples: &[Sample],
        value: fn(&Sample, usize) -> f64,
    ) -> Vec<Series> {
        let fingers = samples.first().map_or(0, |s| s.d.len());
        (0..fingers)
            .map(|i| {
                let series = Series::over_time(
                    format!("{symbol}[{}]", i + 1),
                    FINGER_COLORS[i % FINGER_COLORS.len()],
                    stroke,
                    samples,
                    move |s| value(s, i),
                );
                if i == 0 {
                    Series {
                        width: WIDE_LINE_WIDTH,
                        ..series
                    }
                } else {
                    series
                }
            })
            .collect()
    }
}

/// An axis as drawn: the range in display units and the factor from SI base units to them.
struct ScaledAxis {
    range: Range<f64>,
    scale: f64,
    description: String,
}

impl ScaledAxis {
    /// Fits the axis to `values` (SI base units); `padding` is the share of the span added on
    /// each side.
    fn fit(quantity: &Quantity, values: impl Iterator<Item = f64>, padding: f64) -> ScaledAxis {
        let (low, high) = values
            .filter(|v| v.is_finite())
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(low, high), v| {
                (low.min(v), high.max(v))
            });
        let (low, high) = if low > high { (0.0, 0.0) } else { (low, high) };
        // A dimensionless quantity ("1") keeps its plain numbers: "m1" would read as a unit.
        let (scale, prefix) = if quantity.unit == "1" {
            (1.0, String::new())
        } else {
            si_prefix(low.abs().max(high.abs()))
        };
        let (low, high) = (low * scale, high * scale);
        let span = high - low;
        let range = if span > 1e-9 * low.abs().max(high.abs()) {
            low - padding * span..high + padding * span
        } else if low == 0.0 {
            -1.0..1.0
        } else {
            low - 0.1 * low.abs()..high + 0.1 * low.abs()
        };
        ScaledAxis {
            range,
            scale,
            description: format!("{} ({prefix}{})", quantity.symbol, quantity.unit),
        }
    }

    /// The fewest decimals that write every tick of the axis exactly.
    fn decimals(&self) -> usize {
        RangedCoordf64::from(self.range.clone())
            .key_points(TICK_COUNT)
            .into_iter()
            .map(decimals_needed)
            .max()
            .unwrap_or(0)
    }

    fn tick_label(value: f64, decimals: usize) -> String {
        let text = format!("{value:.decimals$}");
        match text.strip_prefix('-') {
            Some(magnitude) if magnitude.bytes().all(|b| b == b'0' || b == b'.') => {
                magnitude.to_string()
            }
            _ => text,
        }
    }

    /// Where `value` (display units) lies along the axis, 0 at the start and 1 at the end.
    fn fraction(&self, value: f64) -> f64 {
        (value - self.range.start) / (self.range.end - self.range.start)
    }

    /// Widens the range at one end so that the data, which spans the current range, leaves
    /// the share `free` of the axis empty at that end.
    fn clear_end(&mut self, upper: bool, free: f64) {
        let span = (self.range.end - self.range.start) / (1.0 - free.min(0.6));
        if upper {
            self.range.end = self.range.start + span;
        } else {
            self.range.start = self.range.end - span;
        }
    }
}

/// The factor and prefix that bring `magnitude` (SI base units) into [1, 1000): an SI prefix
/// from nano to exa, beyond them a power of ten such as `1e21 `.
fn si_prefix(magnitude: f64) -> (f64, String) {
    const PREFIXES: [(i32, &str); 10] = [
        (-9, "n"),
        (-6, "µ"),
        (-3, "m"),
        (0, ""),
        (3, "k"),
        (6, "M"),
        (9, "G"),
        (12, "T"),
        (15, "P"),
        (18, "E"),
    ];
    if !(magnitude.is_finite() && magnitude > 0.0) {
        return (1.0, String::new());
    }
    let exponent = (3 * (magnitude.log10() / 3.0).floor() as i32).max(-9);
    let prefix = match PREFIXES.iter().find(|&&(power, _)| power == exponent) {
        Some(&(_, prefix)) => prefix.to_string(),
        None => format!("1e{exponent} "),
    };
    (10f64.powi(-exponent), prefix)
}

/// The fewest decimals that write a tick value exactly (key points are multiples of 1, 2 or 5
/// times a power of ten).
fn decimals_needed(value: f64) -> usize {
    (0..=9)
        .find(|&decimals| {
            let shifted = value * 10f64.powi(decimals as i32);
            (shifted - shifted.round()).abs() < 1e-6
        })
        .unwrap_or(9)
}

/// Draws `figure` into a PNG at `path`.
pub fn draw(figure: &Figure, path: &Path) -> CliResult<()> {
    let columns = figure.columns.max(1);
    let rows = figure.panels.len().div_ceil(columns);
    let size = (
        columns as u32 * PANEL_WIDTH,
        rows as u32 * PANEL_HEIGHT + TITLE_HEIGHT,
    );
    let failure = |cause: &dyn std::fmt::Display| CliError::file("write", path, cause);
    // The backend reports a missing directory only as a nested image error; creating the
    // file first gives the plain io error.
    std::fs::File::create(path).map_err(|cause| failure(&cause))?;
    let root = BitMapBackend::new(path, size).into_drawing_area();
    root.fill(&WHITE).map_err(|e| failure(&e))?;
    let title_font = title_font(&root, &figure.title).map_err(|e| failure(&e))?;
    let body = root
        .titled(&figure.title, title_font)
        .map_err(|e| failure(&e))?;
    for (panel, area) in figure.panels.iter().zip(body.split_evenly((rows, columns))) {
        draw_panel(panel, &area).map_err(|e| failure(&e))?;
    }
    root.present().map_err(|e| failure(&e))
}

/// The title font at [`FIGURE_TITLE_SIZE`], or smaller if the title would not fit the width.
fn title_font<'a, Backend: DrawingBackend>(
    root: &DrawingArea<Backend, Shift>,
    title: &str,
) -> Result<TextStyle<'a>, DrawingAreaErrorKind<Backend::ErrorType>> {
    let width = root.dim_in_pixel().0.saturating_sub(2 * PANEL_MARGIN);
    let mut size = FIGURE_TITLE_SIZE;
    loop {
        let font = TextStyle::from((FONT, size).into_font().style(FontStyle::Bold));
        if size <= TICK_LABEL_SIZE || root.estimate_text_size(title, &font)?.0 <= width {
            return Ok(font);
        }
        size -= 1;
    }
}

/// The line chart: axes fitted to the data, mesh, every series, legend in a corner clear of
/// the data.
fn draw_panel<Backend: DrawingBackend>(
    panel: &Panel,
    area: &DrawingArea<Backend, Shift>,
) -> Result<(), DrawingAreaErrorKind<Backend::ErrorType>> {
    let all_points = || panel.series.iter().flat_map(|s| s.points.iter().copied());
    let x_axis = ScaledAxis::fit(&panel.x, all_points().map(|p| p.0), 0.0);
    let mut y_axis = ScaledAxis::fit(&panel.y, all_points().map(|p| p.1), 0.05);
    let display_points = |series: &Series| -> Vec<(f64, f64)> {
        series
            .points
            .iter()
            .filter(|(x, y)| x.is_finite() && y.is_finite())
            .map(|&(x, y)| (x * x_axis.scale, y * y_axis.scale))
            .collect()
    };
    let displayed: Vec<Vec<(f64, f64)>> = panel.series.iter().map(display_points).collect();
    let legend = Legend::place(panel, area.dim_in_pixel(), &x_axis, &y_axis, &displayed);
    if legend.covered_points > 0 && legend.row != LegendRow::Middle {
        y_axis.clear_end(legend.row == LegendRow::Upper, legend.height);
    }
    let mut chart = ChartBuilder::on(area)
        .caption(&panel.caption, (FONT, CAPTION_SIZE))
        .margin(PANEL_MARGIN)
        .x_label_area_size(X_LABEL_AREA)
        .y_label_area_size(Y_LABEL_AREA)
        .build_cartesian_2d(x_axis.range.clone(), y_axis.range.clone())?;
    let (x_decimals, y_decimals) = (x_axis.decimals(), y_axis.decimals());
    let x_label = |value: &f64| ScaledAxis::tick_label(*value, x_decimals);
    let y_label = |value: &f64| ScaledAxis::tick_label(*value, y_decimals);
    chart
        .configure_mesh()
        .x_labels(TICK_COUNT)
        .y_labels(TICK_COUNT)
        .x_label_formatter(&x_label)
        .y_label_formatter(&y_label)
        .x_desc(x_axis.description.as_str())
        .y_desc(y_axis.description.as_str())
        .label_style((FONT, TICK_LABEL_SIZE))
        .axis_desc_style((FONT, AXIS_DESCRIPTION_SIZE))
        .light_line_style(RGBColor(238, 238, 238))
        .bold_line_style(RGBColor(205, 205, 205))
        .draw()?;
    for (series, points) in panel.series.iter().zip(displayed) {
        let style = series.color.stroke_width(series.width);
        let stroke = series.stroke;
        let pieces = line_pieces(&points, stroke, |point| chart.backend_coord(point));
        let annotation = chart.draw_series(
            pieces
                .into_iter()
                .map(|piece| PathElement::new(piece.to_vec(), style)),
        )?;
        annotation
            .label(series.label.as_str())
            .legend(move |(x, y)| {
                let sample = vec![(x, y), (x + LEGEND_LINE_LENGTH, y)];
                match stroke {
                    Stroke::Solid => PathElement::new(sample, style).into_dyn(),
                    Stroke::Dashed => {
                        DashedPathElement::new(sample, DASH_LENGTH, GAP_LENGTH, style).into_dyn()
                    }
                }
            });
    }
    chart
        .configure_series_labels()
        .position(legend.position)
        .legend_area_size(LEGEND_LINE_LENGTH + 10)
        .background_style(WHITE.mix(0.9))
        .border_style(GREY_LINE)
        .label_font((FONT, LEGEND_SIZE))
        .draw()
}

/// The straight pieces that draw the polyline `points`: every segment on its own, because
/// plotters mitres the joins of a wide polyline and a sharp reversal (a one-sample torque spike)
/// then shoots a spike far out of the plot. A dashed stroke keeps only the parts of the
/// segments that fall on a dash, measured along the line in pixels (`pixel` maps a point).
fn line_pieces(
    points: &[(f64, f64)],
    stroke: Stroke,
    pixel: impl Fn(&(f64, f64)) -> (i32, i32),
) -> Vec<[(f64, f64); 2]> {
    let segments = points.windows(2).map(|pair| [pair[0], pair[1]]);
    if stroke == Stroke::Solid {
        return segments.collect();
    }
    let period = f64::from(DASH_LENGTH + GAP_LENGTH);
    let dash = f64::from(DASH_LENGTH);
    let along = |[start, end]: [(f64, f64); 2], share: f64| {
        (
            start.0 + share * (end.0 - start.0),
            start.1 + share * (end.1 - start.1),
        )
    };
    let mut pieces = Vec::new();
    // Distance along the line from the start of the current dash period (px).
    let mut phase = 0.0;
    for segment in segments {
        let (from, to) = (pixel(&segment[0]), pixel(&segment[1]));
        let length = f64::from(to.0 - from.0).hypot(f64::from(to.1 - from.1));
        let mut covered = 0.0;
        while covered < length {
            let boundary = if phase < dash { dash } else { period };
            let step = (boundary - phase).min(length - covered);
            if phase < dash {
                pieces.push([
                    along(segment, covered / length),
                    along(segment, (covered + step) / length),
                ]);
            }
            covered += step;
            phase = (phase + step) % period;
        }
    }
    pieces
}

/// Where a panel's legend goes: the place along the plot's edge whose legend-sized box covers
/// the fewest data points.
struct Legend {
    position: SeriesLabelPosition,
    row: LegendRow,
    /// Height of the legend box as a share of the plot height.
    height: f64,
    /// Data points under the box; when some are at the top or bottom, the y range is widened
    /// to clear the box.
    covered_points: usize,
}

/// The band of the plot a legend sits in.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum LegendRow {
    Upper,
    Middle,
    Lower,
}

impl Legend {
    fn place(
        panel: &Panel,
        (area_width, area_height): (u32, u32),
        x_axis: &ScaledAxis,
        y_axis: &ScaledAxis,
        displayed: &[Vec<(f64, f64)>],
    ) -> Legend {
        let plot_width = area_width
            .saturating_sub(Y_LABEL_AREA + 2 * PANEL_MARGIN)
            .max(1);
        let plot_height = area_height
            .saturating_sub(X_LABEL_AREA + CAPTION_HEIGHT + 2 * PANEL_MARGIN)
            .max(1);
        let longest_label = panel
            .series
            .iter()
            .map(|s| s.label.chars().count() as u32)
            .max()
            .unwrap_or(0);
        let width =
            f64::from(LEGEND_LINE_LENGTH as u32 + 30 + LEGEND_CHARACTER_WIDTH * longest_label)
                / f64::from(plot_width);
        let height = f64::from(20 + LEGEND_ENTRY_HEIGHT * panel.series.len() as u32)
            / f64::from(plot_height);
        let fractions: Vec<(f64, f64)> = displayed
            .iter()
            .flatten()
            .map(|&(x, y)| (x_axis.fraction(x), y_axis.fraction(y)))
            .collect();
        let covered = |right: bool, row: LegendRow| {
            let (bottom, top) = match row {
                LegendRow::Upper => (1.0 - height, 1.0),
                LegendRow::Middle => (0.5 - height / 2.0, 0.5 + height / 2.0),
                LegendRow::Lower => (0.0, height),
            };
            fractions
                .iter()
                .filter(|&&(x, y)| {
                    let inside_x = if right { x >= 1.0 - width } else { x <= width };
                    inside_x && (bottom..=top).contains(&y)
                })
                .count()
        };
        [
            (SeriesLabelPosition::UpperLeft, false, LegendRow::Upper),
            (SeriesLabelPosition::UpperRight, true, LegendRow::Upper),
            (SeriesLabelPosition::LowerRight, true, LegendRow::Lower),
            (SeriesLabelPosition::LowerLeft, false, LegendRow::Lower),
            (SeriesLabelPosition::MiddleLeft, false, LegendRow::Middle),
            (SeriesLabelPosition::MiddleRight, true, LegendRow::Middle),
        ]
        .into_iter()
        .map(|(position, right, row)| Legend {
            position,
            row,
            height,
            covered_points: covered(right, row),
        })
        .min_by_key(|legend| legend.covered_points)
        .expect("six places")
    }
}
