//! The paper's figure "Comparison between numerical solutions of (ODE) and the theory"
//! (`fig:ODE Sol`), from an [`OdeFigure`].

use crate::analysis::ode_figure::OdeFigure;
use crate::output::plot::{LegendPos, LineChart, Series, Style};

/// The paper's figure "Comparison between numerical solutions of equation (ODE) and the theory"
/// (`fig:ODE Sol`): Γ(q) from the paper's downward shooting (lines) and `eq:ODE sol` with (A, B)
/// from the order-4 series (markers), for several g.
pub fn ode_figure(fig: &OdeFigure) -> LineChart {
    let mut series = Vec::new();
    let styles = [Style::Solid, Style::Dashed, Style::Solid, Style::Dashed];
    for (k, c) in fig.curves.iter().enumerate() {
        series.push(Series {
            label: format!("ODE (shooting), g = {}", c.g),
            points: c
                .q
                .iter()
                .copied()
                .zip(c.numerical.iter().copied())
                .collect(),
            style: styles[k % styles.len()],
            color: 1 + k,
        });
        series.push(Series {
            label: String::new(),
            points: c
                .q
                .iter()
                .copied()
                .zip(c.theory.iter().copied())
                .step_by(fig.marker_stride.max(1))
                .collect(),
            style: if k % 2 == 0 {
                Style::Circles
            } else {
                Style::Crosses
            },
            color: 1 + k,
        });
    }
    series.push(Series {
        label: format!("eq:ODE sol, series order {} (markers)", fig.series_order),
        points: vec![],
        style: Style::Circles,
        color: 0,
    });
    let y_max = fig
        .curves
        .iter()
        .flat_map(|c| c.numerical.iter().chain(&c.theory))
        .copied()
        .filter(|v| v.is_finite())
        .fold(0.0, f64::max);
    LineChart {
        title: "Numerical solutions of eq. (ODE) and the theory".into(),
        x_label: "q / Λ".into(),
        y_label: "Γ(q)".into(),
        x_range: (0.0, 1.0),
        y_range: (0.0, 1.05 * y_max),
        series,
        vlines: vec![],
        error_bars: vec![],
        legend: LegendPos::UpperLeft,
        x_log: false,
        y_log: false,
    }
}
