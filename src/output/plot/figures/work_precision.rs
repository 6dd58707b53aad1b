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

/// The simulator's work-precision at one (N, g): per integrator, (CPU seconds per simulated
/// time unit of one run, worst |n|-band error of S_n against the reference in %), one point per
/// step (examples/step_work_precision.rs).
#[derive(Debug, Clone, Default, PartialEq)]
pub struct StepWorkPrecision {
    /// Panel title, e.g. "N = 20, g = 0.1".
    pub title: String,
    /// (integrator name, points) in drawing order.
    pub series: Vec<(String, Vec<(f64, f64)>)>,
    /// The accuracy asked of the paper's protocol, drawn as a dotted line (1 %).
    pub target: f64,
}

/// One log-log panel of [`StepWorkPrecision`].
pub fn step_work_precision(w: &StepWorkPrecision) -> LineChart {
    let pts = w.series.iter().flat_map(|(_, p)| p.iter().copied());
    let (mut x0, mut x1) = (f64::INFINITY, 0.0f64);
    for (x, _) in pts {
        x0 = x0.min(x);
        x1 = x1.max(x);
    }
    if !(x0.is_finite() && x1 > 0.0) {
        (x0, x1) = (1.0, 10.0);
    }
    // The legend takes the right half of the panel: the axis runs far enough right that the
    // data stay in the left 45 % (at least a decade of margin), so no line passes under it.
    let lo = x0 / 1.5;
    let span = (x1 / lo).log10();
    let x_range = (lo, lo * 10f64.powf((span / 0.45).max(span + 1.0)));
    let mut series: Vec<Series> = w
        .series
        .iter()
        .enumerate()
        .map(|(i, (name, p))| Series {
            label: name.clone(),
            points: p.clone(),
            style: Style::LineCircles,
            color: i % 6,
        })
        .collect();
    series.push(Series {
        label: format!("{} % (the protocol's target)", w.target),
        points: vec![(x_range.0, w.target), (x_range.1, w.target)],
        style: Style::Dotted,
        color: 0,
    });
    LineChart {
        title: w.title.clone(),
        x_label: "CPU seconds per time unit of one run".into(),
        y_label: "worst |n| band of S_n against the reference, %".into(),
        x_range,
        y_range: (0.05, 50.0),
        series,
        vlines: vec![],
        error_bars: vec![],
        legend: LegendPos::UpperRight,
        x_log: true,
        y_log: true,
    }
}
