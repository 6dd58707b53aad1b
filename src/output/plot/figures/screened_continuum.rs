//! The screened continuum beside the first order's exact solution: Γ(q)/q⁴ of both closures
//! against q, and the screening's effect Γ_screened/Γ_first − 1, one curve per (noise, g).

use super::super::{LegendPos, LineChart, Series, Style};
use crate::continuum::screened_table::{ScreenedComparison, ScreenedPoint};
use crate::model::Noise;

fn label(c: &ScreenedComparison) -> String {
    match c.noise {
        Noise::Conserved => format!("g = {}", c.g),
        Noise::White => format!("white, g = {}", c.g),
    }
}

/// Two panels: Γ(q)/q⁴ of both closures for the conserved cases (solid: screened, dashed:
/// first order), and Γ_screened/Γ_first − 1 in per cent for every case.
pub fn screened_continuum_panels(cs: &[ScreenedComparison]) -> Vec<LineChart> {
    let q_lo = cs
        .iter()
        .flat_map(|c| c.points.first().map(|p| p.q))
        .fold(1.0f64, f64::min);
    let mut u = Vec::new();
    let (mut u_lo, mut u_hi) = (f64::INFINITY, 0.0f64);
    for (i, c) in cs
        .iter()
        .filter(|c| c.noise == Noise::Conserved)
        .enumerate()
    {
        let pick = |f: fn(&ScreenedPoint) -> f64| -> Vec<(f64, f64)> {
            c.points.iter().map(|p| (p.q, f(p) / p.q.powi(4))).collect()
        };
        let (s, e) = (pick(|p| p.screened), pick(|p| p.exact));
        for &(_, y) in s.iter().chain(&e) {
            if y.is_finite() && y > 0.0 {
                u_lo = u_lo.min(y);
                u_hi = u_hi.max(y);
            }
        }
        u.push(Series {
            label: format!("{}: screened", label(c)),
            points: s,
            style: Style::Solid,
            color: i % 6,
        });
        u.push(Series {
            label: format!("{}: first order (exact)", label(c)),
            points: e,
            style: Style::Dashed,
            color: i % 6,
        });
    }
    if !(u_lo.is_finite() && u_hi > u_lo) {
        (u_lo, u_hi) = (0.1, 10.0);
    }
    let ratio: Vec<Series> = cs
        .iter()
        .enumerate()
        .map(|(i, c)| Series {
            label: format!("{}, d_c = {}", label(c), c.components),
            points: c
                .points
                .iter()
                .map(|p| (p.q, 100.0 * (p.screened / p.exact - 1.0)))
                .collect(),
            style: Style::Solid,
            color: i % 6,
        })
        .collect();
    let r_lo = ratio
        .iter()
        .flat_map(|s| s.points.iter().map(|p| p.1))
        .filter(|y| y.is_finite())
        .fold(0.0f64, f64::min);
    vec![
        LineChart {
            title: "Γ(q)/q⁴: screened against the first order (conserved noise)".into(),
            x_label: "q/Λ".into(),
            y_label: "Γ(q)/q⁴".into(),
            x_range: (q_lo, 1.0),
            // Headroom above the curves for the legend.
            y_range: (u_lo / 1.2, u_hi * 10.0),
            series: u,
            vlines: vec![],
            error_bars: vec![],
            legend: LegendPos::UpperRight,
            x_log: true,
            y_log: true,
        },
        LineChart {
            title: "What the screening does: Γ_screened/Γ_first − 1".into(),
            x_label: "q/Λ".into(),
            y_label: "%".into(),
            x_range: (q_lo, 1.0),
            y_range: (1.15 * r_lo.min(-1.0), 0.6 * (-r_lo).max(1.0)),
            series: ratio,
            vlines: vec![],
            error_bars: vec![],
            legend: LegendPos::UpperRight,
            x_log: true,
            y_log: false,
        },
    ]
}
