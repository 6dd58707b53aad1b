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
/// first order, dotted: the screened two-point approximation), and Γ_screened/Γ_first − 1 in per cent for every case.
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
        let tp: Vec<(f64, f64)> = c
            .points
            .iter()
            .filter_map(|p| p.screened_two_point.map(|y| (p.q, y / p.q.powi(4))))
            .collect();
        if !tp.is_empty() {
            u.push(Series {
                label: format!("{}: screened two-point", label(c)),
                points: tp,
                style: Style::Dotted,
                color: i % 6,
            });
        }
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

/// The two-point approximations of both closures against g: A, B (solid: screened, dashed:
/// first order) and each one's largest error against its own continuum solution.
pub fn screened_ab_panels(
    t: &crate::continuum::screened_two_point::ScreenedAbTable,
) -> Vec<LineChart> {
    let col = |f: &dyn Fn(&crate::continuum::screened_two_point::ScreenedAbRow) -> Option<f64>| {
        t.points
            .iter()
            .filter_map(|r| f(r).map(|y| (r.g, y)))
            .collect::<Vec<_>>()
    };
    let g_hi = t
        .fold
        .g
        .max(t.points.iter().map(|r| r.g).fold(0.0, f64::max));
    // Room above the data for the legend, `top` paddings of 8 % of the data's span.
    let range = |s: &[Series], top: f64| {
        let ys = s.iter().flat_map(|s| s.points.iter().map(|p| p.1));
        let (lo, hi) = ys.fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), y| {
            (a.min(y), b.max(y))
        });
        let pad = 0.08 * (hi - lo).max(1e-3);
        (lo - pad, hi + top * pad)
    };
    // Labelled in the legend's words: the chart draws a label right of its line.
    let fold = vec![super::super::VLine {
        x: t.fold.g,
        label: "fold".into(),
    }];
    let pair = |name: &str, s: Vec<(f64, f64)>, f: Vec<(f64, f64)>| {
        vec![
            Series {
                label: format!(
                    "{name}: screened (β = {:.2}, fold g = {:.3})",
                    t.beta, t.fold.g
                ),
                points: s,
                style: Style::LineCircles,
                color: 1,
            },
            Series {
                label: format!("{name}: first order (eq:A,B 1, eq:A,B 2)"),
                points: f,
                style: Style::Dashed,
                color: 0,
            },
        ]
    };
    let a = pair("A", col(&|r| Some(r.a)), col(&|r| r.a_first));
    let b = pair("B", col(&|r| Some(r.b)), col(&|r| r.b_first));
    let e = vec![
        Series {
            label: "screened two-point vs screened continuum".into(),
            points: col(&|r| Some(100.0 * r.max_rel_err)),
            style: Style::LineCircles,
            color: 1,
        },
        Series {
            label: "paper's two-point vs exact first order".into(),
            points: col(&|r| r.max_rel_err_first.map(|x| 100.0 * x)),
            style: Style::Dashed,
            color: 0,
        },
    ];
    let chart = |title: &str, y_label: &str, series: Vec<Series>, top: f64| LineChart {
        title: title.into(),
        x_label: "g".into(),
        y_label: y_label.into(),
        x_range: (0.0, (1.15 * g_hi).max(1.0)),
        y_range: range(&series, top),
        series,
        vlines: fold.clone(),
        error_bars: vec![],
        legend: LegendPos::UpperLeft,
        x_log: false,
        y_log: false,
    };
    vec![
        chart("A(g) of both two-point forms", "A", a, 3.0),
        // B rises to its largest value near the fold, under the legend's corner.
        chart("B(g)", "B", b, 4.5),
        chart(
            "Largest error over q/Λ ∈ [1e-6, 1] against its own continuum",
            "%",
            e,
            3.0,
        ),
    ]
}
