//! Plain-text tables for people, markdown tables for the report and CSV for programs, from rows
//! of already formatted cells.

/// A table: a header and rows of cells.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Table {
    /// Column names.
    pub header: Vec<String>,
    /// Rows; each as long as the header.
    pub rows: Vec<Vec<String>>,
}

impl Table {
    /// A table with these column names and no rows.
    pub fn new<S: Into<String>>(header: impl IntoIterator<Item = S>) -> Self {
        Table {
            header: header.into_iter().map(Into::into).collect(),
            rows: Vec::new(),
        }
    }

    /// Append a row.
    pub fn push<S: Into<String>>(&mut self, row: impl IntoIterator<Item = S>) {
        self.rows.push(row.into_iter().map(Into::into).collect());
    }

    /// Right-aligned columns separated by two spaces, header underlined.
    pub fn render(&self) -> String {
        let ncol = self.header.len();
        let mut width = vec![0usize; ncol];
        for row in std::iter::once(&self.header).chain(&self.rows) {
            for (w, cell) in width.iter_mut().zip(row) {
                *w = (*w).max(cell.chars().count());
            }
        }
        let line = |row: &[String]| {
            row.iter()
                .zip(&width)
                .map(|(c, &w)| format!("{c:>w$}"))
                .collect::<Vec<_>>()
                .join("  ")
        };
        let mut out = line(&self.header);
        out.push('\n');
        out.push_str(
            &width
                .iter()
                .map(|&w| "-".repeat(w))
                .collect::<Vec<_>>()
                .join("  "),
        );
        out.push('\n');
        for row in &self.rows {
            out.push_str(&line(row));
            out.push('\n');
        }
        out
    }

    /// A GitHub-flavoured markdown table: columns of numbers right-aligned, the others (labels,
    /// words) left-aligned; `|` in a cell is escaped so it cannot end the cell.
    pub fn markdown(&self) -> String {
        let cell = |c: &String| c.replace('|', "\\|");
        let row = |r: &[String]| {
            format!(
                "| {} |\n",
                r.iter().map(cell).collect::<Vec<_>>().join(" | ")
            )
        };
        let mut out = row(&self.header);
        let rule: Vec<&str> = (0..self.header.len())
            .map(|k| {
                let numbers = self
                    .rows
                    .iter()
                    .all(|r| r.get(k).is_none_or(|c| numeric(c)));
                if numbers && !self.rows.is_empty() {
                    "---:"
                } else {
                    "---"
                }
            })
            .collect();
        out.push_str(&format!("|{}|\n", rule.join("|")));
        for r in &self.rows {
            out.push_str(&row(r));
        }
        out
    }

    /// Comma-separated values with a header line (cells are numbers or simple words: no quoting).
    pub fn csv(&self) -> String {
        let mut out = self.header.join(",");
        out.push('\n');
        for row in &self.rows {
            out.push_str(&row.join(","));
            out.push('\n');
        }
        out
    }
}

/// Whether a cell holds a number (or nothing: empty, "–"), so its column aligns right.
fn numeric(c: &str) -> bool {
    let c = c.trim();
    c.is_empty() || c == "–" || c.trim_start_matches('+').parse::<f64>().is_ok()
}

/// A float in the shortest form that reads back to the same double (Rust's `{:?}` for f64 is
/// round-trip exact), for CSV and JSON-like columns.
pub fn exact(x: f64) -> String {
    format!("{x:?}")
}

/// A float with `digits` significant digits for people.
pub fn sig(x: f64, digits: usize) -> String {
    if !x.is_finite() {
        return format!("{x}");
    }
    if x == 0.0 {
        return "0".into();
    }
    let mag = x.abs().log10().floor() as i32;
    if (-4..6).contains(&mag) {
        let dec = (digits as i32 - 1 - mag).max(0) as usize;
        format!("{x:.dec$}")
    } else {
        format!("{x:.prec$e}", prec = digits.saturating_sub(1))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn markdown_table_aligns_numbers_and_escapes_bars() {
        let mut t = Table::new(["band", "excess (%)", "note"]);
        t.push(["|n| ≥ 2", "+24.3", "retried"]);
        t.push(["|n| ≥ 3", "–", ""]);
        assert_eq!(
            t.markdown(),
            "| band | excess (%) | note |\n|---|---:|---|\n| \\|n\\| ≥ 2 | +24.3 | retried |\n\
             | \\|n\\| ≥ 3 | – |  |\n"
        );
    }
}
