//! The lattice figures: S_n along the paper's rays, the heat map of Γ_n against the continuum
//! (from a [`LatticeFigure`]), and the per-ray fitted A(θ), B(θ) against g (from an [`AbScan`]).

use crate::analysis::lattice_vs_continuum::{AbScan, LatticeFigure};
use crate::error::Result;
use crate::output::plot::heatmap::Heatmap;
use crate::output::plot::{LegendPos, LineChart, Series, Style};
use crate::theory::PAPER_F_THETA;

/// Marker styles of the four rays.
const RAY_STYLES: [Style; 4] = [
    Style::Circles,
    Style::Crosses,
    Style::Circles,
    Style::Crosses,
];

/// Heat map of Γ_n / (continuum) over the mode set, on a log colour scale centred at 1.
///
/// # Errors
/// [`crate::Error::Plot`].
pub fn lattice_heatmap(r: &LatticeFigure) -> Result<String> {
    Heatmap {
        title: format!("Γ_n / continuum, {:?} N = {}, g = {}", r.modes, r.n, r.g),
        n: r.n,
        cells: r
            .cells
            .iter()
            .map(|c| (c.nx, c.ny, c.gamma / c.gamma_continuum))
            .collect(),
    }
    .render()
}

/// S_n along the paper's rays (markers), the continuum's S (line) and each ray's fit (dashed),
/// log-log.
pub fn lattice_rays(r: &LatticeFigure) -> LineChart {
    let mut series = Vec::new();
    let mut lo = f64::INFINITY;
    let mut hi: f64 = 0.0;
    for (k, ray) in r.rays.iter().enumerate() {
        series.push(Series {
            label: format!("lattice SCE, {}°", ray.degrees),
            points: ray.n.iter().copied().zip(ray.s.iter().copied()).collect(),
            style: RAY_STYLES[k % 4],
            color: 1 + k,
        });
        if let Some(fit) = &ray.fit {
            series.push(Series {
                label: String::new(),
                points: fit.clone(),
                style: Style::Dashed,
                color: 1 + k,
            });
        }
        for &s in &ray.s {
            lo = lo.min(s);
            hi = hi.max(s);
        }
    }
    series.push(Series {
        label: "continuum (exact), S = n²/(2 n_max⁴ Γ(n/n_max))".into(),
        points: r.continuum_s.clone(),
        style: Style::Solid,
        color: 0,
    });
    series.push(Series {
        label: "fits of eq:S_n per ray (dashed)".into(),
        points: vec![],
        style: Style::Dashed,
        color: 0,
    });
    LineChart {
        title: format!("S_n along rays, {:?} N = {}, g = {}", r.modes, r.n, r.g),
        x_label: "|n|".into(),
        y_label: "S_n".into(),
        x_range: (0.9, r.n_max * 1.1),
        y_range: (lo * 0.5, hi * 2.0),
        series,
        vlines: vec![],
        error_bars: vec![],
        legend: LegendPos::UpperRight,
        x_log: true,
        y_log: true,
    }
}

/// "A(θ), B(θ) against g": the fitted constants of each ray against g, with the branch's A(g),
/// B(g) and, for B, the paper's f(θ)·B(g) with its footnote's f.
pub fn lattice_ab_panels(s: &AbScan) -> Vec<LineChart> {
    let mut panels = Vec::new();
    for (which, name) in [(0, "A"), (1, "B")] {
        let mut series = Vec::new();
        let data = if which == 0 { &s.a } else { &s.b };
        for (k, d) in s.degrees.iter().enumerate() {
            series.push(Series {
                label: format!("lattice fit, {d}°"),
                points: s.g.iter().copied().zip(data[k].iter().copied()).collect(),
                style: RAY_STYLES[k % 4],
                color: 1 + k,
            });
            if which == 1 {
                series.push(Series {
                    label: String::new(),
                    points: s
                        .g
                        .iter()
                        .zip(&s.b_theory)
                        .map(|(&g, &b)| (g, PAPER_F_THETA[k] * b))
                        .collect(),
                    style: Style::Dotted,
                    color: 1 + k,
                });
            }
        }
        let th = if which == 0 { &s.a_theory } else { &s.b_theory };
        series.push(Series {
            label: format!("{name}(g), branch roots"),
            points: s.g.iter().copied().zip(th.iter().copied()).collect(),
            style: Style::Solid,
            color: 0,
        });
        if which == 1 {
            series.push(Series {
                label: "paper's f(θ)·B(g) (dotted)".into(),
                points: vec![],
                style: Style::Dotted,
                color: 0,
            });
        }
        let vals: Vec<f64> = data
            .iter()
            .flatten()
            .chain(th.iter())
            .copied()
            .filter(|v| v.is_finite())
            .collect();
        let (mut lo, mut hi) = vals
            .iter()
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(l, h), &v| {
                (l.min(v), h.max(v))
            });
        let pad = 0.1 * (hi - lo).max(1e-3);
        lo -= pad;
        hi += pad;
        panels.push(LineChart {
            title: format!(
                "{name}(θ) fitted on the lattice SCE, {:?} N = {}",
                s.modes, s.n
            ),
            x_label: "g".into(),
            y_label: name.into(),
            x_range: (0.0, s.g.iter().copied().fold(0.0, f64::max) * 1.05),
            y_range: (lo, hi),
            series,
            vlines: vec![],
            error_bars: vec![],
            legend: LegendPos::UpperLeft,
            x_log: false,
            y_log: false,
        });
    }
    panels
}
