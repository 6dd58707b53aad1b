//! The paper's simulation figures: "Numerical results for the structure factor" and
//! "Comparisons between the theoretical values of A(g) and B(g) and the fitted values", from
//! [`SimResult`]s and the curves [`crate::analysis::sim_vs_sce`] computes for them.

use crate::analysis::lattice_vs_continuum::AbScan;
use crate::analysis::sim_vs_sce::{g_max, RayFits, SimResult};
use crate::modes::ModeSet;
use crate::output::plot::{LegendPos, LineChart, Series, Style};
use crate::theory::PAPER_ANGLES;

/// Marker styles of the four rays.
const SIM_STYLES: [Style; 4] = [
    Style::Crosses,
    Style::Circles,
    Style::Crosses,
    Style::Circles,
];

/// The paper's figure "Numerical results for the structure factor" (`fig:S_n Experimental`):
/// one log-log panel per simulation, S_n on the four rays with error bars, the fit of `eq:S_n`
/// on each ray (dashed, `fits[result][ray]`) and an n⁻² guide (dotted).
///
/// ~80 lines: series, error bars, guide and legend key of each panel in drawing order.
pub fn sim_structure_panels(results: &[SimResult], fits: &[RayFits]) -> Vec<LineChart> {
    results
        .iter()
        .zip(fits)
        .map(|(r, fits)| {
            let ms = ModeSet {
                kind: r.config.modes,
                n: r.config.n,
            };
            let nm = ms.n_max();
            let mut series = Vec::new();
            let mut bars = Vec::new();
            let (mut lo, mut hi) = (f64::INFINITY, 0.0f64);
            for (k, ray) in r.angles.iter().enumerate() {
                series.push(Series {
                    label: format!("{}°", ray.degrees),
                    points: ray.n.iter().copied().zip(ray.s.iter().copied()).collect(),
                    style: SIM_STYLES[k % 4],
                    color: 1 + k,
                });
                bars.push((
                    1 + k,
                    (0..ray.n.len())
                        .map(|i| (ray.n[i], ray.s[i], ray.s_err[i]))
                        .collect(),
                ));
                if let Some(fit) = fits.get(k).and_then(Option::as_ref) {
                    series.push(Series {
                        label: String::new(),
                        points: fit.clone(),
                        style: Style::Dashed,
                        color: 1 + k,
                    });
                }
                for &v in ray.s.iter().filter(|v| **v > 0.0) {
                    lo = lo.min(v);
                    hi = hi.max(v);
                }
            }
            let s1 = r
                .angles
                .first()
                .and_then(|a| a.s.first().copied())
                .unwrap_or(1.0);
            // The guide runs through the data's first point; the y range must hold its far end
            // too, or the two-point line is dropped.
            lo = lo.min(s1 / (nm * nm));
            series.push(Series {
                label: "∝ n⁻²".into(),
                points: vec![(1.0, s1), (nm, s1 / (nm * nm))],
                style: Style::Dotted,
                color: 0,
            });
            series.push(Series {
                label: "fits of eq:S_n (dashed)".into(),
                points: vec![],
                style: Style::Dashed,
                color: 0,
            });
            LineChart {
                title: format!(
                    "S_n from simulation, g = {} ({:?} N = {})",
                    r.config.g, r.config.modes, r.config.n
                ),
                x_label: "|n|".into(),
                y_label: "S_n".into(),
                x_range: (0.9, nm * 1.1),
                y_range: (lo * 0.5, hi * 2.0),
                series,
                vlines: vec![],
                error_bars: bars,
                legend: LegendPos::UpperRight,
                x_log: true,
                y_log: true,
            }
        })
        .collect()
}

/// "Comparisons between the theoretical values of A(g) and B(g) and the fitted values"
/// (`fig:A B comparisons`): A and B fitted per ray on the simulations (markers), the branch's
/// A(g), B(g) (solid, `theory` as (g, A, B)) and the square-box SCE's own fits per ray (dotted),
/// against g.
///
/// ~80 lines: the per-ray markers, the SCE fits, the theory line and the legend key of two
/// panels in drawing order, which fixes the SVG.
pub fn sim_ab_panels(
    results: &[SimResult],
    sce: Option<&AbScan>,
    theory: &[(f64, f64, f64)],
) -> Vec<LineChart> {
    let g_max = g_max(results);
    (0..2)
        .map(|which| {
            let name = if which == 0 { "A" } else { "B" };
            let mut series = Vec::new();
            let mut vals = Vec::new();
            for (k, deg) in PAPER_ANGLES.iter().enumerate() {
                let pts: Vec<(f64, f64)> = results
                    .iter()
                    .filter_map(|r| {
                        let f = r.angles.get(k)?.fit?;
                        Some((r.config.g, if which == 0 { f.a } else { f.b }))
                    })
                    .collect();
                vals.extend(pts.iter().map(|p| p.1));
                series.push(Series {
                    label: format!("simulation fit, {deg}°"),
                    points: pts,
                    style: SIM_STYLES[k % 4],
                    color: 1 + k,
                });
                if let Some(s) = sce {
                    let data = if which == 0 { &s.a[k] } else { &s.b[k] };
                    let pts: Vec<(f64, f64)> =
                        s.g.iter().copied().zip(data.iter().copied()).collect();
                    vals.extend(pts.iter().map(|p| p.1));
                    series.push(Series {
                        label: String::new(),
                        points: pts,
                        style: Style::Dotted,
                        color: 1 + k,
                    });
                }
            }
            let pts: Vec<(f64, f64)> = theory
                .iter()
                .map(|&(g, a, b)| (g, if which == 0 { a } else { b }))
                .collect();
            vals.extend(pts.iter().map(|p| p.1));
            series.push(Series {
                label: format!("{name}(g), branch roots"),
                points: pts,
                style: Style::Solid,
                color: 0,
            });
            if sce.is_some() {
                series.push(Series {
                    label: "square-box SCE, fitted per ray (dotted)".into(),
                    points: vec![],
                    style: Style::Dotted,
                    color: 0,
                });
            }
            let (mut lo, mut hi) = vals
                .iter()
                .filter(|v| v.is_finite())
                .fold((f64::INFINITY, f64::NEG_INFINITY), |(l, h), &v| {
                    (l.min(v), h.max(v))
                });
            if !lo.is_finite() {
                (lo, hi) = (-1.0, 1.0);
            }
            let pad = 0.1 * (hi - lo).max(1e-3);
            LineChart {
                title: format!("{name}(g): simulation fits and theory"),
                x_label: "g".into(),
                y_label: name.into(),
                x_range: (0.0, g_max * 1.05),
                y_range: (lo - pad, hi + pad),
                series,
                vlines: vec![],
                error_bars: vec![],
                legend: LegendPos::UpperLeft,
                x_log: false,
                y_log: false,
            }
        })
        .collect()
}
