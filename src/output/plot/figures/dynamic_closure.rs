//! The three closures against the simulation: S_pred/S_sim − 1 by band of |n| (one panel per
//! run), and the ray modes' C_n(t)/S_n simulated (with error bars) beside the dynamic closure's
//! and the screened closure's one exponential. Both read [`ClosureComparison`]s only.

use crate::analysis::dynamic_closure::ClosureComparison;
use crate::output::plot::{LegendPos, LineChart, Series, Style};

/// One panel per comparison: S_pred/S_sim − 1 at each band's middle for the first order, the
/// screened and the dynamic closure, with the bands' errors.
pub fn closure_band_panels(cs: &[ClosureComparison]) -> Vec<LineChart> {
    cs.iter()
        .map(|c| {
            let mid = |lo: f64, hi: f64| 0.5 * (lo + hi);
            let pick =
                |f: &dyn Fn(&crate::analysis::dynamic_closure::BandMiss) -> Option<(f64, f64)>| {
                    c.bands
                        .iter()
                        .filter_map(|b| f(b).map(|(v, e)| (mid(b.n_lo, b.n_hi), v, e)))
                        .collect::<Vec<(f64, f64, f64)>>()
                };
            let first = pick(&|b| Some(b.first));
            let screened = pick(&|b| b.screened);
            let dynamic = pick(&|b| b.dynamic);
            let (mut lo, mut hi, mut x_hi) = (-0.05f64, 0.02f64, 2.0f64);
            for p in first.iter().chain(&screened).chain(&dynamic) {
                lo = lo.min(p.1 - p.2);
                hi = hi.max(p.1 + p.2);
                x_hi = x_hi.max(p.0);
            }
            let mut series = vec![Series {
                label: "simulation".into(),
                points: vec![(1.0, 0.0), (x_hi * 1.15, 0.0)],
                style: Style::Dotted,
                color: 0,
            }];
            let mut bars = Vec::new();
            for (label, pts, style, color) in [
                ("first order", &first, Style::LineCircles, 1),
                ("screened", &screened, Style::Dashed, 3),
                ("dynamic", &dynamic, Style::LineCircles, 2),
            ] {
                if pts.is_empty() {
                    continue;
                }
                series.push(Series {
                    label: label.into(),
                    points: pts.iter().map(|p| (p.0, p.1)).collect(),
                    style,
                    color,
                });
                bars.push((color, pts.clone()));
            }
            LineChart {
                title: format!(
                    "g = {}, {} N = {}{}",
                    c.g,
                    format!("{:?}", c.modes).to_lowercase(),
                    c.n,
                    if c.noise.is_conserved() {
                        ""
                    } else {
                        ", white noise"
                    }
                ),
                x_label: "|n| (middle of the band)".into(),
                y_label: "S_pred/S_sim − 1".into(),
                x_range: (1.0, x_hi * 1.15),
                y_range: (lo - 0.02, hi + 0.02),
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

/// One panel per comparison with correlations: C_n(t)/S_n of the 0° ray's modes |n| = 1, the
/// middle one and the last, simulated (circles with errors) against the dynamic closure (solid)
/// and the screened closure's e^{−Γt} (dashed), on a log time axis.
pub fn closure_decay_panels(cs: &[ClosureComparison]) -> Vec<LineChart> {
    cs.iter()
        .filter(|c| !c.decay.is_empty())
        .map(|c| {
            let ray: Vec<_> = c.decay.iter().filter(|d| d.angle == 0.0).collect();
            let picks: Vec<_> = [0, ray.len() / 2, ray.len().saturating_sub(1)]
                .into_iter()
                .filter(|&i| i < ray.len())
                .collect::<std::collections::BTreeSet<_>>()
                .into_iter()
                .map(|i| ray[i])
                .collect();
            let mut series = Vec::new();
            let mut bars = Vec::new();
            let (mut t_lo, mut t_hi) = (f64::INFINITY, 0.0f64);
            for (k, d) in picks.iter().enumerate() {
                let color = 1 + k % 5;
                // The simulated curve down to C/S = 0.02 (below, the errors dominate).
                let sim: Vec<(f64, f64, f64)> = d
                    .lags
                    .iter()
                    .zip(&d.c_sim)
                    .enumerate()
                    .filter(|(_, (t, c))| **t > 0.0 && **c > 0.02)
                    .map(|(j, (&t, &c))| (t, c, d.c_sim_err.as_ref().map_or(0.0, |e| e[j])))
                    .collect();
                let Some(&(_, _, _)) = sim.last() else {
                    continue;
                };
                let t_end = sim.last().map_or(1.0, |p| p.0);
                t_lo = t_lo.min(sim[0].0);
                t_hi = t_hi.max(t_end);
                let pred: Vec<(f64, f64)> = d
                    .t_pred
                    .iter()
                    .zip(&d.c_pred)
                    .filter(|(t, _)| **t >= sim[0].0 && **t <= t_end)
                    .map(|(&t, &c)| (t, c))
                    .collect();
                // One legend entry per mode (its simulation), one per line style.
                series.push(Series {
                    label: format!(
                        "|n| = {}: simulation",
                        crate::output::table::sig(d.abs_n, 3)
                    ),
                    points: sim.iter().map(|p| (p.0, p.1)).collect(),
                    style: Style::Circles,
                    color,
                });
                series.push(Series {
                    label: if k == 0 {
                        "dynamic closure".into()
                    } else {
                        String::new()
                    },
                    points: pred,
                    style: Style::Solid,
                    color,
                });
                if let Some(g) = d.gamma_screened {
                    let pts: Vec<(f64, f64)> =
                        sim.iter().map(|p| (p.0, (-g * p.0).exp())).collect();
                    series.push(Series {
                        label: if k == 0 {
                            "screened e^(−Γt)".into()
                        } else {
                            String::new()
                        },
                        points: pts,
                        style: Style::Dashed,
                        color,
                    });
                }
                bars.push((color, sim));
            }
            LineChart {
                title: format!(
                    "C_n(t)/S_n on the 0° ray, g = {}, {} N = {}",
                    c.g,
                    format!("{:?}", c.modes).to_lowercase(),
                    c.n
                ),
                x_label: "t (log)".into(),
                y_label: "C_n(t)/S_n".into(),
                // Room on the right for the legend, clear of the slowest mode's decay.
                x_range: (t_lo * 0.8, t_hi * 3000.0),
                y_range: (0.0, 1.05),
                series,
                vlines: vec![],
                error_bars: bars,
                legend: LegendPos::MiddleRight,
                x_log: true,
                y_log: false,
            }
        })
        .collect()
}
