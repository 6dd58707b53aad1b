//! The thermal sheet's regimes: the local roughness exponent ζ of the white first-order SCE
//! along the 0° ray against |n| for several g (lattice points on the white continuum's lines),
//! and every lattice point against g|n| on the universal crossover curve.

use crate::analysis::thermal::ThermalRegimes;
use crate::output::plot::{LegendPos, LineChart, Series, Style, VLine};
use crate::output::table::sig;

/// The regimes' references: ζ = 1/2 (nonlinear, first order) and ζ = 1 (linear), dotted.
fn references(x: (f64, f64)) -> [Series; 2] {
    [
        Series {
            label: "ζ = 1 (linear) and 1/2 (nonlinear, first order)".into(),
            points: vec![(x.0, 1.0), (x.1, 1.0)],
            style: Style::Dotted,
            color: 0,
        },
        Series {
            label: String::new(),
            points: vec![(x.0, 0.5), (x.1, 0.5)],
            style: Style::Dotted,
            color: 0,
        },
    ]
}

/// Two panels: ζ against |n| per g (continuum lines, lattice circles), and ζ against g|n| with
/// the universal crossover curve and its midpoint ζ = 3/4 marked.
pub fn thermal_regimes(r: &ThermalRegimes) -> Vec<LineChart> {
    let mut by_n = Vec::new();
    let mut by_gn = Vec::new();
    let (mut lo, mut hi) = (0.4f64, 1.05f64);
    for (k, c) in r.curves.iter().enumerate() {
        let color = 1 + k % 5;
        for p in c.lattice.iter().chain(&c.continuum) {
            lo = lo.min(p.1);
            hi = hi.max(p.1);
        }
        by_n.push(Series {
            label: format!("g = {} (g n_max = {})", sig(c.g, 3), sig(c.g_nmax, 3)),
            points: c.continuum.clone(),
            style: Style::Solid,
            color,
        });
        by_n.push(Series {
            label: String::new(),
            points: c.lattice.clone(),
            style: Style::Circles,
            color,
        });
        // Away from the cut-off only: the universal curve is the g n_max ≫ 1 limit there.
        by_gn.push(Series {
            label: format!("lattice, g = {}", sig(c.g, 3)),
            points: c
                .lattice
                .iter()
                .zip(&c.lattice_vs_gn)
                .filter(|(p, _)| p.0 <= 0.5 * r.n_max)
                .map(|(_, q)| *q)
                .collect(),
            style: Style::Circles,
            color,
        });
    }
    let x_n = (1.0, r.n_max);
    by_n.extend(references(x_n));
    let gn: Vec<f64> = r
        .curves
        .iter()
        .flat_map(|c| c.lattice_vs_gn.iter().map(|p| p.0))
        .filter(|x| *x > 0.0)
        .chain(r.universal.iter().map(|p| p.0))
        .collect();
    let x_gn = (
        gn.iter().copied().fold(f64::INFINITY, f64::min),
        gn.iter().copied().fold(0.0, f64::max),
    );
    by_gn.push(Series {
        label: "continuum, g n_max ≫ 1 (universal)".into(),
        points: r.universal.clone(),
        style: Style::Solid,
        color: 0,
    });
    let lo_gn = by_gn
        .iter()
        .flat_map(|s| s.points.iter().map(|p| p.1))
        .fold(0.4f64, f64::min);
    by_gn.extend(references(x_gn));
    let y = (lo.max(-0.5) - 0.05, hi + 0.05);
    vec![
        LineChart {
            title: format!(
                "White noise, first order: ζ along 0° ({:?}, N = {})",
                r.modes, r.n
            ),
            x_label: "|n| (log)".into(),
            y_label: "ζ = (z − 2)/2, z = −d ln S/d ln|n|".into(),
            x_range: x_n,
            y_range: y,
            series: by_n,
            vlines: vec![],
            error_bars: vec![],
            legend: LegendPos::LowerRight,
            x_log: true,
            y_log: false,
        },
        LineChart {
            title: "The crossover: ζ against g|n| (|n| ≤ n_max/2)".into(),
            x_label: "g|n| (log)".into(),
            y_label: "ζ".into(),
            x_range: x_gn,
            y_range: (lo_gn - 0.05, y.1),
            series: by_gn,
            vlines: vec![VLine {
                x: r.crossover_gn,
                label: format!("ζ = 3/4 at g|n| = {:.3}", r.crossover_gn),
            }],
            error_bars: vec![],
            legend: LegendPos::LowerRight,
            x_log: true,
            y_log: false,
        },
    ]
}

/// The local exponent η(|n|) = 4 + d ln S/d ln|n| of each lattice solution (first order
/// dashed, screened solid; colour by (g, N)) beside the published η: the continuum SCSA's,
/// Fourier Monte Carlo's and the first order's, dotted.
pub fn thermal_exponent(r: &crate::analysis::thermal::ThermalExponent) -> LineChart {
    use crate::lattice::Closure;
    let mut series = Vec::new();
    let mut keys: Vec<(u64, usize)> = Vec::new();
    let (mut x_hi, mut lo, mut hi) = (2.0f64, 0.6f64, 1.1f64);
    for c in &r.curves {
        let key = (c.g.to_bits(), c.n);
        let k = keys.iter().position(|x| *x == key).unwrap_or_else(|| {
            keys.push(key);
            keys.len() - 1
        });
        for p in &c.eta {
            x_hi = x_hi.max(p.0);
            lo = lo.min(p.1);
            hi = hi.max(p.1);
        }
        series.push(Series {
            label: format!(
                "{}, g = {}, N = {}",
                match c.closure {
                    Closure::First => "first order",
                    Closure::Screened => "screened (SCSA)",
                    Closure::Dynamic => "dynamic",
                },
                sig(c.g, 3),
                c.n
            ),
            points: c.eta.clone(),
            style: match c.closure {
                Closure::First => Style::Dashed,
                Closure::Screened => Style::Solid,
                Closure::Dynamic => Style::Dotted,
            },
            color: 1 + k % 5,
        });
    }
    for (y, label) in [
        (r.eta_first, format!("η = {} (first order)", r.eta_first)),
        (r.eta_scsa, format!("η = {} (continuum SCSA)", r.eta_scsa)),
        (
            r.eta_fmc.0,
            format!("η = {} ± {} (Fourier MC)", r.eta_fmc.0, r.eta_fmc.1),
        ),
    ] {
        series.push(Series {
            label,
            points: vec![(1.0, y), (x_hi, y)],
            style: Style::Dotted,
            color: 0,
        });
    }
    LineChart {
        title: format!("White noise: local η along {}° ({:?})", r.degrees, r.modes),
        x_label: "|n| (log)".into(),
        y_label: "η = 4 + d ln S/d ln|n|".into(),
        x_range: (1.0, x_hi),
        // The last points of a ray, at the cut-off, climb to η ≈ 2.7; the bulk lies in
        // 0.6–1.3, so the axis stops at 1.6 to keep it readable.
        y_range: (lo.max(-1.0) - 0.05, hi.min(1.6) + 0.05),
        series,
        vlines: vec![],
        error_bars: vec![],
        legend: LegendPos::LowerRight,
        x_log: true,
        y_log: false,
    }
}

/// Each closure's miss S_closure/S_exact − 1 (%) by band of |n| (at the band's middle) for each
/// [`crate::analysis::thermal::ClosureCheck`]: first order crosses, screened circles, with their
/// jackknife errors; colour by (g, N).
pub fn thermal_closures(checks: &[crate::analysis::thermal::ClosureCheck]) -> LineChart {
    let mut series = Vec::new();
    let mut bars = Vec::new();
    let (mut lo, mut hi, mut x_hi) = (-5.0f64, 5.0f64, 2.0f64);
    for (k, c) in checks.iter().enumerate() {
        let color = 1 + k % 5;
        let mid = |b: &crate::analysis::thermal::ClosureBand| 0.5 * (b.n_lo + b.n_hi);
        let first: Vec<(f64, f64, f64)> = c
            .bands
            .iter()
            .map(|b| (mid(b), 100.0 * b.first_order, 100.0 * b.first_order_err))
            .collect();
        let scr: Vec<(f64, f64, f64)> = c
            .bands
            .iter()
            .filter_map(|b| Some((mid(b), 100.0 * b.screened?, 100.0 * b.screened_err?)))
            .collect();
        for p in first.iter().chain(&scr) {
            lo = lo.min(p.1 - p.2);
            hi = hi.max(p.1 + p.2);
            x_hi = x_hi.max(p.0);
        }
        bars.push((series.len(), first.clone()));
        series.push(Series {
            label: format!("first order, g = {}, N = {}", sig(c.g, 3), c.n),
            points: first.iter().map(|p| (p.0, p.1)).collect(),
            style: Style::Crosses,
            color,
        });
        if !scr.is_empty() {
            bars.push((series.len(), scr.clone()));
            series.push(Series {
                label: format!("screened (SCSA), g = {}, N = {}", sig(c.g, 3), c.n),
                points: scr.iter().map(|p| (p.0, p.1)).collect(),
                style: Style::Circles,
                color,
            });
        }
    }
    series.push(Series {
        label: String::new(),
        points: vec![(0.0, 0.0), (x_hi * 1.05, 0.0)],
        style: Style::Dotted,
        color: 0,
    });
    LineChart {
        title: "White noise: the closures against the exact S_n (sample)".into(),
        x_label: "|n| (band middle)".into(),
        y_label: "S_closure/S_exact − 1 (%)".into(),
        x_range: (0.0, x_hi * 1.05),
        y_range: (lo - 2.0, hi + 2.0),
        series,
        vlines: vec![],
        error_bars: bars,
        legend: LegendPos::LowerRight,
        x_log: false,
        y_log: false,
    }
}
