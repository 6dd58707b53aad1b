//! The report: every figure and table fvk-sce can make, written into one directory. For now it
//! holds the (A, B) scene: the table `ab_table.csv` and the figure `ab.svg`.

use crate::ab::{AbFigure, AbTable, Branch};
use crate::error::Result;
use crate::output::{plot, table::Table, write_file};
use serde::Serialize;
use std::path::{Path, PathBuf};

/// What the report wrote and the numbers that matter.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ReportSummary {
    /// Output directory.
    pub out: String,
    /// Files written.
    pub files: Vec<String>,
    /// g at the upper fold.
    pub g_fold: f64,
    /// g at the lower fold.
    pub g_end_negative: f64,
    /// Radius of convergence of the (A, B) series, estimated at order 60.
    pub series_radius: Option<f64>,
}

/// The `ab` table as CSV columns g, A, B, A_series, B_series, A_alone, every double round-trip
/// exact.
pub fn ab_csv(t: &AbTable) -> String {
    use crate::output::table::exact;
    let mut tab = Table::new(["g", "A", "B", "A_series", "B_series", "A_alone"]);
    for r in &t.points {
        tab.push([r.g, r.a, r.b, r.a_series, r.b_series, r.a_alone].map(exact));
    }
    tab.csv()
}

/// The continuum comparison as CSV: q and Γ from every route (empty where a route does not
/// apply), round-trip exact.
pub fn continuum_csv(c: &crate::continuum::Comparison) -> String {
    use crate::output::table::exact;
    let o = |x: Option<f64>| x.map(exact).unwrap_or_default();
    let mut tab = Table::new([
        "q",
        "exact",
        "shoot_q",
        "shoot_log",
        "two_point",
        "two_point_series",
        "small_q",
    ]);
    for r in &c.points {
        tab.push([
            exact(r.q),
            exact(r.exact),
            o(r.shoot_q),
            o(r.shoot_log),
            o(r.two_point),
            exact(r.two_point_series),
            exact(r.small_q),
        ]);
    }
    tab.csv()
}

/// The g grid from `from` to `to` in steps of `step`, each point computed as from + i·step (no
/// accumulated rounding); `to` is included when it lies on the grid to within 1e-9 steps.
pub fn grid(from: f64, to: f64, step: f64) -> Vec<f64> {
    let n = ((to - from) / step + 1e-9).floor() as usize;
    (0..=n).map(|i| from + i as f64 * step).collect()
}

/// Write the report into `out`.
///
/// # Errors
/// Any solver or I/O error.
pub fn write_report(out: &Path) -> Result<ReportSummary> {
    let branch = Branch::new()?;
    let table = AbTable::compute(&branch, &grid(0.0, 0.91, 0.01), 4)?;
    let fig = AbFigure::compute(&branch, 400, 4, 60)?;
    let files: Vec<PathBuf> = vec![out.join("ab_table.csv"), out.join("ab.svg")];
    write_file(&files[0], &ab_csv(&table))?;
    plot::ab_figure(&fig).write(&files[1])?;
    Ok(ReportSummary {
        out: out.display().to_string(),
        files: files.iter().map(|p| p.display().to_string()).collect(),
        g_fold: branch.upper_fold().g,
        g_end_negative: branch.lower_fold().g,
        series_radius: fig.radius,
    })
}
