//! The paper's figure "The first order approximation for the structure factor": `eq:S_n` for
//! several g against an n⁻² guide, from curves the theory computes.

use crate::output::plot::{LegendPos, LineChart, Series, Style};

/// One log-log chart of `curves` as (g, points (n, S)) with n from 1 to `n_max`.
pub fn structure_theory(curves: &[(f64, Vec<(f64, f64)>)], n_max: f64) -> LineChart {
    let styles = [Style::Solid, Style::Dashed, Style::Solid, Style::Dashed];
    let mut series: Vec<Series> = curves
        .iter()
        .enumerate()
        .map(|(k, (g, pts))| Series {
            label: format!("eq:S_n, g = {g}"),
            points: pts.clone(),
            style: styles[k % styles.len()],
            color: 1 + k,
        })
        .collect();
    series.push(Series {
        label: "∝ n⁻²".into(),
        points: vec![(1.0, 0.3), (n_max, 0.3 / (n_max * n_max))],
        style: Style::Dotted,
        color: 0,
    });
    LineChart {
        title: format!("The first-order structure factor (eq:S_n), n_max = {n_max}"),
        x_label: "n".into(),
        y_label: "S_n".into(),
        x_range: (1.0, n_max),
        y_range: (1e-5, 1.0),
        series,
        vlines: vec![],
        error_bars: vec![],
        legend: LegendPos::UpperRight,
        x_log: true,
        y_log: true,
    }
}
