//! "Work-precision": run time against achieved error of every solver, from measured points.

use crate::output::plot::{LegendPos, LineChart, Series, Style};

/// Measured (seconds, error) points of each solver; errors floored at 1e-17 by the caller.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct WorkPrecision {
    /// Continuum shooting solvers by name ("shoot-q", "shoot-log"), one point per tolerance.
    pub shooting: Vec<(String, Vec<(f64, f64)>)>,
    /// The lattice solver to tol 1e-12, one point per N, the residual as error.
    pub lattice: Vec<(f64, f64)>,
    /// (A, B) after 1…4 Newton steps, time per point.
    pub newton: Vec<(f64, f64)>,
    /// (A, B) Taylor series at orders 4…64.
    pub series: Vec<(f64, f64)>,
}

/// One log-log chart, g = 0.1.
pub fn work_precision(w: &WorkPrecision) -> LineChart {
    let mut series: Vec<Series> = w
        .shooting
        .iter()
        .enumerate()
        .map(|(mi, (name, pts))| Series {
            label: format!("continuum {name}"),
            points: pts.clone(),
            style: Style::LineCircles,
            color: 1 + mi,
        })
        .collect();
    series.push(Series {
        label: "lattice SCE to tol 1e-12, N = 8…64 (residual)".into(),
        points: w.lattice.clone(),
        style: Style::Crosses,
        color: 3,
    });
    series.push(Series {
        label: "(A, B) Newton, 1…4 steps (per point)".into(),
        points: w.newton.clone(),
        style: Style::LineCircles,
        color: 4,
    });
    series.push(Series {
        label: "(A, B) Taylor series, order 4…64, 61 points on |g| ≤ 0.3".into(),
        points: w.series.clone(),
        style: Style::Crosses,
        color: 5,
    });
    LineChart {
        title: "Work-precision: run time against achieved error (g = 0.1)".into(),
        x_label: "seconds".into(),
        y_label: "error against the exact solution (lattice: residual)".into(),
        // Room on the right for the legend, clear of the data.
        x_range: (1e-8, 1e4),
        y_range: (1e-17, 1.0),
        series,
        vlines: vec![],
        error_bars: vec![],
        legend: LegendPos::UpperRight,
        x_log: true,
        y_log: true,
    }
}
