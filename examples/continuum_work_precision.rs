//! Work-precision of the continuum shooting solvers: run time against achieved error as the
//! tolerance goes from 1e-4 to 1e-14, for g ∈ {0, 0.1, 0.9}. Errors are against the exact
//! solution: of Γ(Λ) for both solvers, and the maximum over a 50-point log grid on
//! [1e-6, 1]·Λ for shoot-log (shoot-q's profile is unstable below q ≈ 0.3Λ, see docs).
//!
//! Run: `cargo run --release --example continuum_work_precision`
//! → docs/continuum_work_precision.{csv,svg}.

use fvk_sce::continuum::shooting::{shoot_log, shoot_q, ShootingParams};
use fvk_sce::continuum::{log_grid, ContinuumParams, ExactGamma};
use fvk_sce::output::plot::{LegendPos, LineChart, Series, Style};
use fvk_sce::output::table::Table;
use std::time::Instant;

/// Median wall time of `f` over repeated runs (≥ 5, ≥ 50 ms in all).
fn median_seconds(mut f: impl FnMut()) -> f64 {
    let mut v = Vec::new();
    let start = Instant::now();
    while v.len() < 5 || (start.elapsed().as_secs_f64() < 0.05 && v.len() < 200) {
        let t = Instant::now();
        f();
        v.push(t.elapsed().as_secs_f64());
    }
    v.sort_by(|a, b| a.partial_cmp(b).unwrap());
    v[v.len() / 2]
}

fn main() {
    let tols = [
        1e-4, 1e-5, 1e-6, 1e-7, 1e-8, 1e-9, 1e-10, 1e-11, 1e-12, 1e-13, 1e-14,
    ];
    let mut tab = Table::new([
        "method",
        "g",
        "tol",
        "seconds",
        "rel_err_gamma_cutoff",
        "max_rel_err_grid",
        "rhs_evaluations",
    ]);
    let mut series = Vec::new();
    for (gi, &g) in [0.0, 0.1, 0.9].iter().enumerate() {
        let p = ContinuumParams::new(g, 1.0).unwrap();
        let ex = ExactGamma::new(g, 1.0);
        let grid = log_grid(1e-6, 1.0, 50);
        let top = log_grid(0.3, 1.0, 5);
        for (mi, name) in ["shoot-q", "shoot-log"].iter().enumerate() {
            let mut pts = Vec::new();
            for &tol in &tols {
                let prm = ShootingParams {
                    tol,
                    ..Default::default()
                };
                let qs = if mi == 0 { &top } else { &grid };
                let solve = || {
                    if mi == 0 {
                        shoot_q(p, qs, prm)
                    } else {
                        shoot_log(p, qs, prm)
                    }
                };
                let s = solve().unwrap();
                let t = median_seconds(|| {
                    std::hint::black_box(solve().unwrap());
                });
                let e_cut = (s.gamma_at_cutoff / ex.gamma_at_cutoff() - 1.0).abs();
                let e_grid =
                    s.q.iter()
                        .zip(&s.u)
                        .map(|(&q, &u)| (u / ex.u(q) - 1.0).abs())
                        .fold(0.0, f64::max);
                tab.push([
                    name.to_string(),
                    g.to_string(),
                    format!("{tol:e}"),
                    format!("{t:.3e}"),
                    format!("{e_cut:.3e}"),
                    format!("{e_grid:.3e}"),
                    s.rhs_evaluations.to_string(),
                ]);
                pts.push((t, e_cut.max(e_grid).max(1e-17)));
            }
            series.push(Series {
                label: format!(
                    "{name}, g = {g}{}",
                    if mi == 0 {
                        " (Γ on [0.3, 1]Λ)"
                    } else {
                        " (Γ on [1e-6, 1]Λ)"
                    }
                ),
                points: pts,
                style: if mi == 0 {
                    Style::LineCircles
                } else {
                    Style::Crosses
                },
                color: 1 + gi + 3 * mi,
            });
        }
    }
    print!("{}", tab.render());
    std::fs::create_dir_all("docs/data").unwrap();
    std::fs::create_dir_all("docs/figures").unwrap();
    std::fs::write("docs/data/continuum_work_precision.csv", tab.csv()).unwrap();
    let chart = LineChart {
        title: "Continuum shooting: run time against error (tol 1e-4 … 1e-14)".into(),
        x_label: "seconds per solve".into(),
        y_label: "max relative error against the exact Γ".into(),
        x_range: (1e-5, 1e-1),
        y_range: (1e-16, 1e-2),
        series,
        vlines: vec![],
        error_bars: vec![],
        legend: LegendPos::UpperRight,
        x_log: true,
        y_log: true,
    };
    chart
        .write(std::path::Path::new(
            "docs/figures/continuum_work_precision.svg",
        ))
        .unwrap();
    eprintln!("wrote docs/data/continuum_work_precision.csv and .svg");
}
