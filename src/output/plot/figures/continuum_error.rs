//! Relative error of the paper's approximations against the exact Γ(q), one log-log panel per
//! g, from [`ErrorCurves`].

use crate::analysis::continuum_errors::ErrorCurves;
use crate::output::plot::{LegendPos, LineChart, Series, Style};

/// One panel per g: two-point with the roots (solid, where the roots exist), with the series
/// (dashed), the small-q form (dotted) and shoot-log (every 8th point, crosses).
pub fn continuum_error_panels(cs: &[ErrorCurves]) -> Vec<LineChart> {
    cs.iter()
        .map(|c| {
            let mut series = vec![];
            if !c.two_point.is_empty() {
                series.push(Series {
                    label: "two-point, (A, B) roots".into(),
                    points: c.two_point.clone(),
                    style: Style::Solid,
                    color: 1,
                });
            }
            series.push(Series {
                label: format!("two-point, (A, B) series order {}", c.series_order),
                points: c.two_point_series.clone(),
                style: Style::Dashed,
                color: 2,
            });
            series.push(Series {
                label: "small-q form, A alone".into(),
                points: c.small_q.clone(),
                style: Style::Dotted,
                color: 3,
            });
            if let Some(sl) = &c.shoot_log {
                series.push(Series {
                    label: "shoot-log (numerical)".into(),
                    points: sl.iter().copied().step_by(8).collect(),
                    style: Style::Crosses,
                    color: 0,
                });
            }
            LineChart {
                title: format!("error against the exact Γ(q), g = {}", c.g),
                x_label: "q / Λ".into(),
                y_label: "relative error".into(),
                x_range: (c.q_min, c.cutoff),
                y_range: (1e-16, 1.0),
                series,
                vlines: vec![],
                error_bars: vec![],
                legend: LegendPos::MiddleRight,
                x_log: true,
                y_log: true,
            }
        })
        .collect()
}
