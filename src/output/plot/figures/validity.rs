//! The validity map's figures: the excess S/S_SCE − 1 against g per (N, mode set), and the
//! collapse of every band of every cell onto the nonlinear fraction φ beside the 0-D curves.

use crate::analysis::validity_map::ValidityResult;
use crate::output::plot::{LegendPos, LineChart, Series, Style};

/// Where g = 0 is drawn on the log axis: a decade below the smallest positive g.
fn g_zero_at(r: &ValidityResult) -> f64 {
    r.cells
        .iter()
        .map(|c| c.g)
        .filter(|g| *g > 0.0)
        .fold(f64::INFINITY, f64::min)
        .min(1.0)
        / 10.0
}

/// Excess over all orbits with |n| ≥ 2 against g (log axis; g = 0 drawn a decade left of the
/// smallest g and marked), one line per (N, mode set), with error bars.
pub fn excess_vs_g(r: &ValidityResult) -> LineChart {
    let g0 = g_zero_at(r);
    let mut keys: Vec<(usize, String)> = Vec::new();
    for c in &r.cells {
        let k = (c.n, format!("{:?}", c.modes));
        if !keys.contains(&k) {
            keys.push(k);
        }
    }
    let mut series = Vec::new();
    let mut bars = Vec::new();
    let (mut lo, mut hi) = (0.0f64, 0.0f64);
    // Colour by N, line style by mode set, so every (N, mode set) pair is distinct.
    let mut ns: Vec<usize> = keys.iter().map(|k| k.0).collect();
    ns.sort_unstable();
    ns.dedup();
    for (n, modes) in keys.iter() {
        let color = 1 + ns.iter().position(|m| m == n).unwrap_or(0) % 5;
        let style = if modes == "Square" {
            Style::LineCircles
        } else {
            Style::Dashed
        };
        let mut pts: Vec<(f64, f64, f64)> = r
            .cells
            .iter()
            .filter(|c| c.n == *n && format!("{:?}", c.modes) == *modes)
            .filter_map(|c| {
                let x = if c.g > 0.0 { c.g } else { g0 };
                c.excess_all.zip(c.excess_all_err).map(|(e, s)| (x, e, s))
            })
            .collect();
        pts.sort_by(|a, b| a.0.total_cmp(&b.0));
        for p in &pts {
            lo = lo.min(p.1 - p.2);
            hi = hi.max(p.1 + p.2);
        }
        series.push(Series {
            label: format!("{modes} N = {n}"),
            points: pts.iter().map(|p| (p.0, p.1)).collect(),
            style,
            color,
        });
        bars.push((color, pts));
    }
    let g_max = r.cells.iter().map(|c| c.g).fold(1.0, f64::max);
    series.push(Series {
        label: "SCE exact".into(),
        points: vec![(g0 * 0.8, 0.0), (g_max * 1.25, 0.0)],
        style: Style::Dotted,
        color: 0,
    });
    LineChart {
        title: "Simulation against the first-order SCE: S/S_SCE − 1 over |n| ≥ 2".into(),
        x_label: format!("g (log; the leftmost points are g = 0, drawn at {g0:.0e})"),
        y_label: "S/S_SCE − 1".into(),
        x_range: (g0 * 0.8, g_max * 1.25),
        y_range: (lo - 0.02, hi + 0.05),
        series,
        vlines: vec![crate::output::plot::VLine {
            x: g0,
            label: "g = 0".into(),
        }],
        error_bars: bars,
        legend: LegendPos::UpperRight,
        x_log: true,
        y_log: false,
    }
}

/// Every band of every cell as a point at (φ, excess) with its error bar, |n| < 3 bands
/// hollow (their statistics are what the budget gave), the same bands against the screened
/// closure (S/S_screened − 1 at the same first-order φ, a second marker series), and the real
/// and complex 0-D curves.
pub fn collapse(r: &ValidityResult) -> LineChart {
    let mut low = Vec::new();
    let mut high = Vec::new();
    let mut screened = Vec::new();
    for c in &r.cells {
        for b in &c.bands {
            if let (Some(e), Some(s)) = (b.excess_screened, b.excess_screened_err) {
                screened.push((b.phi, e, s));
            }
            let p = (b.phi, b.excess, b.excess_err);
            if b.n_lo < 3.0 - 1e-9 {
                low.push(p);
            } else {
                high.push(p);
            }
        }
    }
    let (mut lo, mut hi) = (0.0f64, 0.2f64);
    for p in high.iter().chain(&screened) {
        lo = lo.min(p.1 - p.2);
        hi = hi.max(p.1 + p.2);
    }
    LineChart {
        title: "The collapse: every band at its nonlinear fraction φ = 1 − g|n|⁴/Γ_n".into(),
        x_label: "φ (0: linear, 1: purely nonlinear)".into(),
        y_label: "S/S_pred − 1 (first order; screened)".into(),
        x_range: (0.0, 1.0),
        y_range: (lo - 0.02, (hi + 0.05).min(1.0)),
        series: vec![
            Series {
                label: "bands with |n| ≥ 3".into(),
                points: high.iter().map(|p| (p.0, p.1)).collect(),
                style: Style::Circles,
                color: 1,
            },
            Series {
                label: "bands with |n| < 3 (budget-limited)".into(),
                points: low.iter().map(|p| (p.0, p.1)).collect(),
                style: Style::Crosses,
                color: 5,
            },
            Series {
                label: "every band against the screened SCE".into(),
                points: screened.iter().map(|p| (p.0, p.1)).collect(),
                style: Style::Crosses,
                color: 3,
            },
            Series {
                label: "0-D, real x³".into(),
                points: r.zero_d.real.iter().map(|p| (p.phi, p.excess)).collect(),
                style: Style::Solid,
                color: 0,
            },
            Series {
                label: "0-D, complex |ξ|²ξ".into(),
                points: r.zero_d.complex.iter().map(|p| (p.phi, p.excess)).collect(),
                style: Style::Dashed,
                color: 0,
            },
        ],
        vlines: vec![],
        error_bars: vec![(1, high), (5, low), (3, screened)],
        legend: LegendPos::UpperLeft,
        x_log: false,
        y_log: false,
    }
}
