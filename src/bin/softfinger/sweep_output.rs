//! What both sweep commands (`softfinger sweep` of a scenario and of a hand file) write with:
//! atomic file writes, axis values as text, the runs grouped into maps over the first two axes,
//! and the progress bar over the runs.

use std::collections::BTreeMap;
use std::path::Path;
use std::time::Instant;

use indicatif::{ProgressBar, ProgressStyle};
use softfinger::sweep::is_gamma_mode_axis;
use softfinger::GammaMode;

use crate::error::{CliError, CliResult};
use crate::heat_map::{HeatMap, Scale};
use crate::table::significant;

/// Writes `contents` to `path` through a temporary file in the same directory and a rename,
/// so that an interrupted or failed run leaves no half-written file.
pub(crate) fn write_atomically(path: &Path, contents: &[u8]) -> CliResult<()> {
    let temporary = path.with_extension("partial");
    std::fs::write(&temporary, contents)
        .and_then(|()| std::fs::rename(&temporary, path))
        .map_err(|cause| CliError::file("write", path, cause))
}

/// An axis value as the user wrote it, to `digits` significant digits: gamma modes by name.
pub(crate) fn axis_value_text(axis: &str, value: f64, digits: usize) -> String {
    match GammaMode::from_code(value as i32) {
        Ok(mode) if is_gamma_mode_axis(axis) => mode.name().to_string(),
        _ => significant(value, digits),
    }
}

/// The distinct values of axis `index` over `values`, in increasing order.
fn distinct(values: &[&[f64]], index: usize) -> Vec<f64> {
    let mut distinct: Vec<f64> = values.iter().map(|v| v[index]).collect();
    distinct.sort_by(f64::total_cmp);
    distinct.dedup();
    distinct
}

/// One map's worth of runs: the runs that share the values of every axis after the first two,
/// on a full grid of the first two.
pub(crate) struct GridGroup {
    /// "axis = value, ..." of the other axes (empty with two axes).
    pub label: String,
    /// The first axis's values (the map's x axis) and the second's (y), as text.
    pub columns: Vec<String>,
    pub rows: Vec<String>,
    /// `cells[row][column]`: the index of the run in the results.
    pub cells: Vec<Vec<usize>>,
    /// "axis (unit)" of the first two axes.
    pub x_description: String,
    pub y_description: String,
}

/// The results grouped by the values of every axis but the first two, each group whose runs
/// cover a full grid of the first two (grid sweeps; none for random ones or a single axis).
/// `values(k)` are the axis values of result k; `unit` names an axis's unit.
pub(crate) fn grid_groups(
    axes: &[String],
    count: usize,
    values: impl Fn(usize) -> Vec<f64>,
    unit: fn(&str) -> &'static str,
) -> Vec<GridGroup> {
    if axes.len() < 2 {
        return Vec::new();
    }
    let mut groups: BTreeMap<String, Vec<(usize, Vec<f64>)>> = BTreeMap::new();
    for k in 0..count {
        let values = values(k);
        let label = axes[2..]
            .iter()
            .zip(&values[2..])
            .map(|(axis, &value)| format!("{axis} = {}", axis_value_text(axis, value, 6)))
            .collect::<Vec<_>>()
            .join(", ");
        groups.entry(label).or_default().push((k, values));
    }
    let described = |index: usize| format!("{} ({})", axes[index], unit(&axes[index]));
    groups
        .into_iter()
        .filter_map(|(label, runs)| {
            let all: Vec<&[f64]> = runs.iter().map(|(_, v)| v.as_slice()).collect();
            let (columns, rows) = (distinct(&all, 0), distinct(&all, 1));
            if columns.len() * rows.len() != runs.len() {
                return None;
            }
            let position = |values: &[f64], value: f64| values.iter().position(|&v| v == value);
            let mut cells = vec![vec![usize::MAX; columns.len()]; rows.len()];
            for (k, values) in &runs {
                let (column, row) = (position(&columns, values[0])?, position(&rows, values[1])?);
                cells[row][column] = *k;
            }
            let text = |index: usize, values: &[f64]| {
                values
                    .iter()
                    .map(|&v| axis_value_text(&axes[index], v, 3))
                    .collect()
            };
            Some(GridGroup {
                label,
                columns: text(0, &columns),
                rows: text(1, &rows),
                cells,
                x_description: described(0),
                y_description: described(1),
            })
        })
        .collect()
}

/// Text written in a map's cells: `mark(k)` for the cell of result k, and what it means.
pub(crate) struct CellMarks<'a> {
    pub mark: &'a dyn Fn(usize) -> String,
    pub legend: Vec<String>,
}

impl GridGroup {
    /// ", label" for a title, empty without other axes.
    pub fn title_suffix(&self) -> String {
        if self.label.is_empty() {
            String::new()
        } else {
            format!(", {}", self.label)
        }
    }

    /// A map of `value(k)` of every cell's run k, with its marks written in.
    pub fn map(
        &self,
        title: String,
        scale: Scale,
        value: impl Fn(usize) -> f64,
        marks: Option<CellMarks>,
    ) -> HeatMap {
        let over_cells = |f: &dyn Fn(usize) -> String| -> Vec<Vec<String>> {
            self.cells
                .iter()
                .map(|row| row.iter().map(|&k| f(k)).collect())
                .collect()
        };
        let (marks, marks_legend) = match marks {
            Some(CellMarks { mark, legend }) => (over_cells(mark), legend),
            None => (Vec::new(), Vec::new()),
        };
        HeatMap {
            title,
            x_description: self.x_description.clone(),
            columns: self.columns.clone(),
            y_description: self.y_description.clone(),
            rows: self.rows.clone(),
            values: self
                .cells
                .iter()
                .map(|row| row.iter().map(|&k| value(k)).collect())
                .collect(),
            scale,
            marks,
            marks_legend,
        }
    }
}

/// Runs `simulate_all` (of `runs` runs, given the per-run progress callback) under a progress
/// bar with the rate and an ETA; returns its results and the wall-clock seconds it took.
pub(crate) fn simulate_with_progress<Outcome, Error: std::fmt::Display>(
    runs: usize,
    simulate_all: impl FnOnce(&(dyn Fn() + Sync)) -> Result<Vec<Outcome>, Error>,
) -> CliResult<(Vec<Outcome>, f64)> {
    let bar = ProgressBar::new(runs as u64);
    bar.set_style(
        ProgressStyle::with_template("{bar:40} {pos}/{len} runs, {per_sec}, ETA {eta}")
            .map_err(|cause| CliError::new(format!("progress bar: {cause}")))?,
    );
    let start = Instant::now();
    let results = simulate_all(&|| bar.inc(1)).map_err(|error| CliError::new(error.to_string()))?;
    let seconds = start.elapsed().as_secs_f64();
    bar.finish_and_clear();
    Ok((results, seconds))
}
