//! The dynamics figures: C_n(t)/S_n against Γ_n t beside the SCE's e^{−Γ_n t}, and the measured
//! decay rates over Γ_n against |n|, from the panels [`crate::analysis::dynamics`] computes.

use crate::analysis::dynamics_figures::{DecayPanel, RatePanel};
use crate::output::plot::{LegendPos, LineChart, Series, Style};

/// One log-y panel per run: C_n(t)/S_n against Γ_n t for each mode, with e^{−x} (the
/// first-order SCE) solid black.
pub fn decay_panels(panels: &[DecayPanel], n: usize) -> Vec<LineChart> {
    panels
        .iter()
        .map(|p| {
            let x_max = p
                .curves
                .iter()
                .flat_map(|c| c.1.iter().map(|q| q.0))
                .fold(1.0f64, f64::max)
                .min(6.0);
            let mut series = vec![Series {
                label: "SCE: e^(−Γ_n t)".into(),
                points: (0..=60)
                    .map(|k| {
                        let x = x_max * k as f64 / 60.0;
                        (x, (-x).exp())
                    })
                    .collect(),
                style: Style::Solid,
                color: 0,
            }];
            let styles = [Style::Circles, Style::Crosses, Style::Dashed, Style::Dotted];
            for (k, (abs_n, pts)) in p.curves.iter().enumerate() {
                series.push(Series {
                    label: format!("|n| = {abs_n}"),
                    points: pts.clone(),
                    style: styles[k % 4],
                    color: 1 + k % 5,
                });
            }
            LineChart {
                title: format!("C_n(t)/S_n on the 0° ray, g = {} (square N = {n})", p.g),
                x_label: "Γ_n t (Γ_n of the first-order SCE)".into(),
                y_label: "C_n(t)/S_n".into(),
                x_range: (0.0, x_max),
                y_range: ((-x_max).exp().max(1e-3) * 0.5, 1.2),
                series,
                vlines: vec![],
                error_bars: vec![],
                legend: LegendPos::UpperRight,
                x_log: false,
                y_log: true,
            }
        })
        .collect()
}

/// One panel per run: gamma_half/Γ_n, gamma_initial/Γ_n and 1/(tau Γ_n) against |n| with error
/// bars, gamma_half over the screened closure's Γ_n where the run has it, and the SCE's 1.
pub fn rate_panels(panels: &[RatePanel], n_max: f64) -> Vec<LineChart> {
    panels
        .iter()
        .map(|p| {
            let sets = [
                ("Γ_half/Γ_n (ln 2 / t½)", &p.half, Style::Circles),
                ("Γ_initial/Γ_n (|n|²/2S_n)", &p.initial, Style::Crosses),
                ("1/(τ Γ_n) (τ = ∫C dt/S)", &p.inv_tau, Style::Dotted),
                ("Γ_half / screened Γ_n", &p.half_screened, Style::Circles),
            ];
            let mut series = vec![Series {
                label: "first-order SCE".into(),
                points: vec![(0.9, 1.0), (n_max * 1.1, 1.0)],
                style: Style::Solid,
                color: 0,
            }];
            let mut bars = Vec::new();
            let (mut lo, mut hi) = (1.0f64, 1.0f64);
            for (k, (label, pts, style)) in sets.iter().enumerate() {
                // A run without the screened Γ (linear model, failed solve) has no such series.
                if pts.is_empty() && k == 3 {
                    continue;
                }
                series.push(Series {
                    label: (*label).into(),
                    points: pts.iter().map(|q| (q.0, q.1)).collect(),
                    style: *style,
                    color: 1 + k,
                });
                bars.push((1 + k, pts.to_vec()));
                for q in pts.iter() {
                    lo = lo.min(q.1 - q.2);
                    hi = hi.max(q.1 + q.2);
                }
            }
            LineChart {
                title: format!("Measured decay rates over the SCE's Γ_n, g = {}", p.g),
                x_label: "|n|".into(),
                y_label: "rate / Γ_n".into(),
                x_range: (0.9, n_max * 1.1),
                y_range: ((lo - 0.05).max(0.0), hi + 0.05),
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
