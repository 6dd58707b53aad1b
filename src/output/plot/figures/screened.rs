//! The closures against the simulation: along the rays, S_pred/S_sim of the first
//! order and of the screened closure (THEORY.md §9) with the simulation's relative error; by
//! bands of |n|, S_sim/S_pred − 1 of both, one colour per g. Both read [`SimResult`]s only.

use crate::analysis::sim_vs_sce::SimResult;
use crate::modes::ModeSet;
use crate::output::plot::{LegendPos, LineChart, Series, Style};

/// (|n|, S_pred/S_sim, its error from S_sim's) of every distinct ray point of `r` for the
/// prediction `pick` (`None` where the result has none).
fn ratios(
    r: &SimResult,
    pick: &dyn Fn(&crate::analysis::simulation::SimRay) -> Option<Vec<f64>>,
) -> Vec<(f64, f64, f64)> {
    let mut pts: Vec<(f64, f64, f64)> = Vec::new();
    for ray in &r.angles {
        let Some(pred) = pick(ray) else { continue };
        for (i, &p) in pred.iter().enumerate() {
            let (n, s) = (ray.n[i], ray.s[i]);
            if s <= 0.0 {
                continue;
            }
            let q = p / s;
            // A point on two rays (|n| = 1 is on 0°, 15° and 30°) is drawn once.
            if pts
                .iter()
                .any(|p| (p.0 - n).abs() < 1e-9 && (p.1 - q).abs() < 1e-12)
            {
                continue;
            }
            pts.push((n, q, q * ray.s_err[i] / s));
        }
    }
    pts.sort_by(|a, b| a.0.total_cmp(&b.0));
    pts
}

/// One panel per result: S_pred/S_sim along the four rays for the first order (circles) and the
/// screened closure (crosses), with error bars from S_sim's, and the simulation's 1.
pub fn screened_ray_panels(results: &[SimResult]) -> Vec<LineChart> {
    results
        .iter()
        .map(|r| {
            let nm = ModeSet {
                kind: r.config.modes,
                n: r.config.n,
            }
            .n_max();
            let first = ratios(r, &|ray| Some(ray.s_sce.clone()));
            let screened = ratios(r, &|ray| ray.s_screened.clone());
            let (mut lo, mut hi) = (1.0f64, 1.0f64);
            for p in first.iter().chain(&screened) {
                lo = lo.min(p.1 - p.2);
                hi = hi.max(p.1 + p.2);
            }
            let mut series = vec![
                Series {
                    label: "simulation".into(),
                    points: vec![(0.9, 1.0), (nm * 1.1, 1.0)],
                    style: Style::Solid,
                    color: 0,
                },
                Series {
                    label: "first order".into(),
                    points: first.iter().map(|p| (p.0, p.1)).collect(),
                    style: Style::Circles,
                    color: 1,
                },
            ];
            let mut bars = vec![(1, first.clone())];
            if !screened.is_empty() {
                series.push(Series {
                    label: "screened".into(),
                    points: screened.iter().map(|p| (p.0, p.1)).collect(),
                    style: Style::Crosses,
                    color: 3,
                });
                bars.push((3, screened.clone()));
            }
            LineChart {
                title: format!("S_pred/S_sim on the four rays, g = {}", r.config.g),
                x_label: "|n|".into(),
                y_label: "S_pred / S_sim".into(),
                x_range: (0.9, nm * 1.1),
                y_range: ((lo - 0.03).max(0.0), hi + 0.05),
                series,
                vlines: vec![],
                error_bars: bars,
                legend: LegendPos::LowerRight,
                x_log: true,
                y_log: false,
            }
        })
        .collect()
}

/// S_sim/S_pred − 1 by band of |n| (at the band's middle) for every result: one colour per g,
/// the first order solid through circles, the screened closure dashed, with the bands' errors.
pub fn screened_band_chart(results: &[SimResult]) -> LineChart {
    let mut series = Vec::new();
    let mut bars = Vec::new();
    let (mut lo, mut hi, mut x_hi) = (0.0f64, 0.05f64, 2.0f64);
    for (k, r) in results.iter().enumerate() {
        let color = 1 + k % 5;
        let mid = |b: &crate::analysis::validity::Band| 0.5 * (b.n_lo + b.n_hi);
        let first: Vec<(f64, f64, f64)> = r
            .bands
            .iter()
            .map(|b| (mid(b), b.excess, b.excess_err))
            .collect();
        let screened: Vec<(f64, f64, f64)> = r
            .bands
            .iter()
            .filter_map(|b| {
                b.excess_screened
                    .zip(b.excess_screened_err)
                    .map(|(e, s)| (mid(b), e, s))
            })
            .collect();
        for p in first.iter().chain(&screened) {
            lo = lo.min(p.1 - p.2);
            hi = hi.max(p.1 + p.2);
            x_hi = x_hi.max(p.0);
        }
        series.push(Series {
            label: format!("g = {}: first order", r.config.g),
            points: first.iter().map(|p| (p.0, p.1)).collect(),
            style: Style::LineCircles,
            color,
        });
        series.push(Series {
            label: format!("g = {}: screened", r.config.g),
            points: screened.iter().map(|p| (p.0, p.1)).collect(),
            style: Style::Dashed,
            color,
        });
        bars.push((color, first));
        bars.push((color, screened));
    }
    series.push(Series {
        label: String::new(),
        points: vec![(1.0, 0.0), (x_hi * 1.1, 0.0)],
        style: Style::Dotted,
        color: 0,
    });
    LineChart {
        title: "Simulation against both closures by band of |n|: S_sim/S_pred − 1".into(),
        x_label: "|n| (middle of the band)".into(),
        y_label: "S_sim/S_pred − 1".into(),
        x_range: (1.0, x_hi * 1.1),
        y_range: (lo - 0.02, hi + 0.05),
        series,
        vlines: vec![],
        error_bars: bars,
        legend: LegendPos::UpperRight,
        x_log: true,
        y_log: false,
    }
}
