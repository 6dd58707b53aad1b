//! Work-precision of the (A, B) solvers: run time against achieved error for
//! (1) Newton on the branch after k = 0…5 steps from the tabulated predictor, over the whole branch;
//! (2) the Taylor series at order K, coefficients plus evaluation, on |g| ≤ 0.3 and on [0, 0.5].
//! The reference is `Branch::solve` (checked against 50-digit mpmath values in tests/ab.rs).
//!
//! Run: `cargo run --release --example ab_work_precision` → docs/ab_work_precision.{csv,svg}.

use fvk_sce::ab::{AbSeries, Branch, SeriesParams};
use fvk_sce::output::plot::{LegendPos, LineChart, Series, Style};
use fvk_sce::output::table::Table;
use std::hint::black_box;
use std::time::Instant;

/// Median seconds per call of `f` over a few batches.
fn time_per_call(mut f: impl FnMut()) -> f64 {
    let mut batch = 1usize;
    loop {
        let t = Instant::now();
        for _ in 0..batch {
            f();
        }
        if t.elapsed().as_secs_f64() > 0.02 {
            break;
        }
        batch *= 2;
    }
    let mut v: Vec<f64> = (0..7)
        .map(|_| {
            let t = Instant::now();
            for _ in 0..batch {
                f();
            }
            t.elapsed().as_secs_f64() / batch as f64
        })
        .collect();
    v.sort_by(|a, b| a.partial_cmp(b).unwrap());
    v[3]
}

fn rel(x: f64, y: f64) -> f64 {
    ((x - y) / y).abs()
}

fn main() {
    let branch = Branch::new().unwrap();
    let (lo, up) = (branch.lower_fold().g, branch.upper_fold().g);
    let gs: Vec<f64> = (0..1000)
        .map(|i| lo + (up - lo) * (i as f64 + 0.5) / 1000.0)
        .collect();
    let exact: Vec<_> = gs.iter().map(|&g| branch.solve(g).unwrap()).collect();

    let mut tab = Table::new(["method", "parameter", "seconds_per_point", "max_rel_error"]);
    let mut newton = Vec::new();
    for k in 0..=5 {
        let err = gs
            .iter()
            .zip(&exact)
            .map(|(&g, e)| {
                let p = branch.newton_steps(g, k).unwrap();
                rel(p.a, e.a).max(rel(p.b, e.b))
            })
            .fold(0.0, f64::max);
        let t = time_per_call(|| {
            for &g in &gs {
                black_box(branch.newton_steps(black_box(g), k));
            }
        }) / gs.len() as f64;
        tab.push([
            "newton".into(),
            k.to_string(),
            format!("{t:.3e}"),
            format!("{err:.3e}"),
        ]);
        newton.push((t, err.max(1e-17)));
    }
    let t_solve = time_per_call(|| {
        for &g in &gs {
            black_box(branch.solve(black_box(g)).unwrap());
        }
    }) / gs.len() as f64;
    tab.push([
        "solve".into(),
        "converged".into(),
        format!("{t_solve:.3e}"),
        "reference".into(),
    ]);

    let p0 = branch.solve(0.0).unwrap();
    let mut curves = Vec::new();
    for (name, a, b) in [("|g| <= 0.3", -0.3, 0.3), ("0 <= g <= 0.5", 0.0, 0.5)] {
        let grid: Vec<f64> = (0..=200).map(|i| a + (b - a) * i as f64 / 200.0).collect();
        let refs: Vec<_> = grid.iter().map(|&g| branch.solve(g).unwrap()).collect();
        let mut pts = Vec::new();
        for order in [1usize, 2, 4, 6, 8, 12, 16, 20, 30, 40, 60, 80, 100] {
            let s = AbSeries::compute(SeriesParams { order }, p0.a, p0.b).unwrap();
            let err = grid
                .iter()
                .zip(&refs)
                .map(|(&g, e)| {
                    let (x, y) = s.eval(g);
                    rel(x, e.a).max(rel(y, e.b))
                })
                .fold(0.0, f64::max);
            // Cost of a 1,000-point table: coefficients once, then Horner per point.
            let t = time_per_call(|| {
                let s = AbSeries::compute(SeriesParams { order }, p0.a, p0.b).unwrap();
                for &g in &gs[..1000] {
                    black_box(s.eval(black_box(g)));
                }
            }) / 1000.0;
            tab.push([
                format!("series {name}"),
                order.to_string(),
                format!("{t:.3e}"),
                format!("{err:.3e}"),
            ]);
            pts.push((t, err.max(1e-17)));
        }
        curves.push((name, pts));
    }
    print!("{}", tab.render());
    std::fs::create_dir_all("docs/data").unwrap();
    std::fs::create_dir_all("docs/figures").unwrap();
    std::fs::write("docs/data/ab_work_precision.csv", tab.csv()).unwrap();

    let mut series = vec![Series {
        label: "Newton, k = 0..5 steps (whole branch)".into(),
        points: newton,
        style: Style::LineCircles,
        color: 1,
    }];
    for (i, (name, pts)) in curves.into_iter().enumerate() {
        series.push(Series {
            label: format!("Taylor series, K = 1..100, {name}"),
            points: pts,
            style: if i == 0 {
                Style::Crosses
            } else {
                Style::LineCircles
            },
            color: 2 + i,
        });
    }
    let chart = LineChart {
        title: "(A, B) solvers: time per point against error".into(),
        x_label: "seconds per point (1,000-point table)".into(),
        y_label: "max relative error of A and B".into(),
        x_range: (1e-9, 1e-5),
        y_range: (1e-17, 1.0),
        series,
        vlines: vec![],
        error_bars: vec![],
        legend: LegendPos::UpperRight,
        x_log: true,
        y_log: true,
    };
    chart
        .write(std::path::Path::new("docs/figures/ab_work_precision.svg"))
        .unwrap();
    eprintln!("wrote docs/data/ab_work_precision.csv and docs/figures/ab_work_precision.svg");
}
