//! Scaling and work-precision of the lattice solver.
//! (1) time, sweeps and time per sweep against N = 8 … 512 (square box, g = 0.1, tol 1e-12,
//!     Anderson and baseline), with the O(N⁴) direct sum timed for one sweep at N ≤ 24;
//! (2) sweeps and time against tolerance 1e-4 … 1e-14 at N = 64.
//! Run: `cargo run --release --example lattice_scaling` → docs/lattice_scaling.{csv,svg},
//! docs/data/lattice_work_precision.csv.

use fvk_sce::lattice::fft::FftOperator;
use fvk_sce::lattice::naive::NaiveOperator;
use fvk_sce::lattice::solve::{solve, Iteration, LatticeParams};
use fvk_sce::lattice::{LatticeProblem, Operator};
use fvk_sce::modes::{ModeKind, ModeSet};
use fvk_sce::output::plot::{LegendPos, LineChart, Series, Style};
use fvk_sce::output::table::Table;
use std::time::Instant;

fn main() {
    let mut tab = Table::new([
        "iteration",
        "N",
        "L",
        "sweeps",
        "seconds",
        "seconds_per_sweep",
        "residual",
    ]);
    let mut curves: Vec<(String, Vec<(f64, f64)>)> = Vec::new();
    for it in [Iteration::Anderson, Iteration::Baseline] {
        let mut pts = Vec::new();
        for n in [8usize, 16, 32, 64, 128, 256, 512] {
            if it == Iteration::Baseline && n > 256 {
                continue;
            }
            let p = LatticeProblem::new(0.1, ModeSet::new(ModeKind::Square, n).unwrap()).unwrap();
            let t0 = Instant::now();
            let mut op = FftOperator::new(&p);
            let prm = LatticeParams {
                iteration: it,
                ..Default::default()
            };
            let s = solve(&p, &mut op, prm, t0).unwrap();
            let per = s.seconds / s.sweeps as f64;
            eprintln!("{it:?} N={n}: {} sweeps, {:.3} s", s.sweeps, s.seconds);
            tab.push([
                format!("{it:?}"),
                n.to_string(),
                op.len().to_string(),
                s.sweeps.to_string(),
                format!("{:.4e}", s.seconds),
                format!("{per:.4e}"),
                format!("{:.2e}", s.residual),
            ]);
            pts.push((n as f64, s.seconds));
        }
        curves.push((format!("FFT operator, {it:?}, solve to 1e-12"), pts));
    }
    let mut naive = Vec::new();
    for n in [4usize, 8, 12, 16, 24] {
        let p = LatticeProblem::new(0.1, ModeSet::new(ModeKind::Square, n).unwrap()).unwrap();
        let gamma = p.continuum_gamma();
        let mut out = vec![0.0; gamma.len()];
        let mut op = NaiveOperator::new(&p);
        let t0 = Instant::now();
        op.apply(&gamma, &mut out);
        let t = t0.elapsed().as_secs_f64();
        tab.push([
            "naive (1 sweep)".into(),
            n.to_string(),
            "-".into(),
            "1".into(),
            format!("{t:.4e}"),
            format!("{t:.4e}"),
            "-".into(),
        ]);
        naive.push((n as f64, t));
    }
    print!("{}", tab.render());
    std::fs::create_dir_all("docs/data").unwrap();
    std::fs::create_dir_all("docs/figures").unwrap();
    std::fs::write("docs/data/lattice_scaling.csv", tab.csv()).unwrap();

    // N² log N reference through the Anderson point at N = 128.
    let anchor = curves[0].1.iter().find(|p| p.0 == 128.0).copied().unwrap();
    let f = |n: f64| n * n * n.ln();
    let reference: Vec<(f64, f64)> = [8.0, 512.0]
        .iter()
        .map(|&n| (n, anchor.1 * f(n) / f(128.0)))
        .collect();
    let a4 = naive.last().copied().unwrap();
    let ref4: Vec<(f64, f64)> = [4.0, 64.0]
        .iter()
        .map(|&n: &f64| (n, a4.1 * (n / a4.0).powi(4)))
        .collect();
    let mut series: Vec<Series> = curves
        .into_iter()
        .enumerate()
        .map(|(i, (label, points))| Series {
            label,
            points,
            style: Style::LineCircles,
            color: 1 + i,
        })
        .collect();
    series.push(Series {
        label: "direct O(N⁴) sum, one sweep".into(),
        points: naive,
        style: Style::Crosses,
        color: 3,
    });
    series.push(Series {
        label: "∝ N² ln N".into(),
        points: reference,
        style: Style::Dashed,
        color: 0,
    });
    series.push(Series {
        label: "∝ N⁴".into(),
        points: ref4,
        style: Style::Dotted,
        color: 0,
    });
    let chart = LineChart {
        title: "Lattice SCE: time against N (square box, g = 0.1)".into(),
        x_label: "N (modes [-N, N]²)".into(),
        y_label: "seconds".into(),
        x_range: (4.0, 1024.0),
        y_range: (1e-5, 1e2),
        series,
        vlines: vec![],
        error_bars: vec![],
        legend: LegendPos::UpperLeft,
        x_log: true,
        y_log: true,
    };
    chart
        .write(std::path::Path::new("docs/figures/lattice_scaling.svg"))
        .unwrap();

    let mut wp = Table::new(["iteration", "tol", "sweeps", "seconds", "residual"]);
    for it in [Iteration::Anderson, Iteration::Baseline] {
        for tol in [1e-4, 1e-6, 1e-8, 1e-10, 1e-12, 1e-13, 1e-14] {
            let p = LatticeProblem::new(0.1, ModeSet::new(ModeKind::Square, 64).unwrap()).unwrap();
            let t0 = Instant::now();
            let mut op = FftOperator::new(&p);
            let prm = LatticeParams {
                tol,
                iteration: it,
                ..Default::default()
            };
            match solve(&p, &mut op, prm, t0) {
                Ok(s) => wp.push([
                    format!("{it:?}"),
                    format!("{tol:e}"),
                    s.sweeps.to_string(),
                    format!("{:.4e}", s.seconds),
                    format!("{:.2e}", s.residual),
                ]),
                Err(e) => wp.push([
                    format!("{it:?}"),
                    format!("{tol:e}"),
                    "-".into(),
                    "-".into(),
                    format!("error: {e}"),
                ]),
            }
        }
    }
    print!("{}", wp.render());
    std::fs::write("docs/data/lattice_work_precision.csv", wp.csv()).unwrap();
}
