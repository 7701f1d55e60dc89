//! Tables for the terminal and for markdown, and the number formats they use.

/// A table of text cells with a header row.
#[derive(Clone, Debug, Default)]
pub struct Table {
    header: Vec<String>,
    rows: Vec<Vec<String>>,
}

impl Table {
    /// An empty table with these column headers.
    pub fn new<S: Into<String>>(header: impl IntoIterator<Item = S>) -> Table {
        Table {
            header: header.into_iter().map(Into::into).collect(),
            rows: Vec::new(),
        }
    }

    /// Appends a row (one cell per column).
    pub fn push<S: Into<String>>(&mut self, row: impl IntoIterator<Item = S>) {
        self.rows.push(row.into_iter().map(Into::into).collect());
    }

    fn widths(&self) -> Vec<usize> {
        let mut widths: Vec<usize> = self.header.iter().map(|h| h.chars().count()).collect();
        for row in &self.rows {
            for (width, cell) in widths.iter_mut().zip(row) {
                *width = (*width).max(cell.chars().count());
            }
        }
        widths
    }

    /// Columns aligned with spaces, the header underlined, each line indented by `indent`.
    pub fn to_text(&self, indent: &str) -> String {
        self.render(indent, "  ", "")
    }

    /// A GitHub-flavoured markdown table; `|` inside a cell is escaped.
    pub fn to_markdown(&self) -> String {
        let escape = |cells: &[String]| -> Vec<String> {
            cells.iter().map(|cell| cell.replace('|', "\\|")).collect()
        };
        Table {
            header: escape(&self.header),
            rows: self.rows.iter().map(|row| escape(row)).collect(),
        }
        .render("| ", " | ", " |")
    }

    /// Every row between `start` and `end`, cells padded to the column width and joined by
    /// `separator`, with a rule of dashes under the header.
    fn render(&self, start: &str, separator: &str, end: &str) -> String {
        let widths = self.widths();
        let line = |cells: &[String]| {
            let padded: Vec<String> = cells
                .iter()
                .zip(&widths)
                .map(|(cell, &width)| format!("{cell:<width$}"))
                .collect();
            format!("{start}{}{end}", padded.join(separator))
                .trim_end()
                .to_string()
                + "\n"
        };
        let rule: Vec<String> = widths.iter().map(|&width| "-".repeat(width)).collect();
        let mut text = line(&self.header) + &line(&rule);
        for row in &self.rows {
            text += &line(row);
        }
        text
    }
}

/// `value` with at most `digits` significant digits: plain decimals without trailing zeros
/// between 1e-3 and 1e6, otherwise scientific notation (`1.234e-5`).
pub fn significant(value: f64, digits: usize) -> String {
    let digits = digits.max(1);
    if value == 0.0 || !value.is_finite() {
        return format!("{value}");
    }
    let exponent = value.abs().log10().floor() as i32;
    if (-3..6).contains(&exponent) {
        let decimals = (digits as i32 - 1 - exponent).max(0) as usize;
        let text = format!("{value:.decimals$}");
        if text.contains('.') {
            text.trim_end_matches('0').trim_end_matches('.').to_string()
        } else {
            text
        }
    } else {
        format!("{value:.*e}", digits - 1)
    }
}
