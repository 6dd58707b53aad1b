//! Work-precision of the dynamic closure's multi-scale route: CPU time of a solve against the
//! largest relative error of S_n over the modes, as the log grids' density goes from 6 to 40
//! points per decade.
//!
//! - Against the dense route (uniform grid, every pair summed; Richardson's h² extrapolation of
//!   steps 0.04 and 0.02 in units of 1/max Γ): square N = 2 at g = 0.1, and with `--full` also
//!   square N = 3 at g = 0.1 and the disk N = 4 at g = 0 (about 10 CPU minutes more).
//! - Against the same route at 40 points per decade, for the sheets the simulations reach:
//!   disk N = 8, 12, 16, 24 at g = 0.1 (conserved noise, as every case here).
//!
//! Run: `cargo run --release --example dynamic_work_precision [-- --full]`
//! → docs/data/dynamic_work_precision.csv, docs/figures/dynamic_work_precision.svg.

use fvk_sce::lattice::dynamic::{self, DynamicParams};
use fvk_sce::model::{Model, Noise};
use fvk_sce::modes::{ModeKind, ModeSet};
use fvk_sce::observe::Quiet;
use fvk_sce::output::plot::{LegendPos, LineChart, Series, Style};
use fvk_sce::output::table::Table;

/// CPU seconds of this thread (the solves are single-threaded), so the figure does not depend
/// on what else the machine runs.
fn cpu_seconds() -> f64 {
    let mut ts = libc::timespec {
        tv_sec: 0,
        tv_nsec: 0,
    };
    // SAFETY: clock_gettime writes one timespec into the pointer it is given.
    unsafe { libc::clock_gettime(libc::CLOCK_THREAD_CPUTIME_ID, &mut ts) };
    ts.tv_sec as f64 + 1e-9 * ts.tv_nsec as f64
}

fn max_rel(a: &[f64], b: &[f64]) -> f64 {
    a.iter()
        .zip(b)
        .map(|(x, y)| (x / y - 1.0).abs())
        .fold(0.0, f64::max)
}

fn params(per_decade: f64) -> DynamicParams {
    let mut p = DynamicParams {
        tol: 1e-11,
        ..Default::default()
    };
    p.span.per_decade = per_decade;
    p
}

fn main() {
    let full = std::env::args().any(|a| a == "--full");
    let mut tab = Table::new([
        "case",
        "kind",
        "n",
        "g",
        "per_decade",
        "nt",
        "nw",
        "sweeps",
        "cpu_seconds",
        "max_rel_err_s",
        "reference",
    ]);
    let mut series = Vec::new();
    let mut dense_cases = vec![(ModeKind::Square, 2usize, 0.1)];
    if full {
        dense_cases.extend([(ModeKind::Square, 3, 0.1), (ModeKind::Disk, 4, 0.0)]);
    }
    let mut color = 1;
    for &(kind, n, g) in &dense_cases {
        let m = Model::with_noise(g, ModeSet::new(kind, n).unwrap(), Noise::Conserved).unwrap();
        let t0 = cpu_seconds();
        let a = dynamic::solve_dense(&m, 1.0, 0.04, &params(15.0))
            .unwrap()
            .s;
        let b = dynamic::solve_dense(&m, 1.0, 0.02, &params(15.0))
            .unwrap()
            .s;
        let dense_cpu = cpu_seconds() - t0;
        let reference: Vec<f64> = a.iter().zip(&b).map(|(a, b)| b + (b - a) / 3.0).collect();
        eprintln!(
            "{kind:?} N = {n}, g = {g}: dense reference in {dense_cpu:.1} CPU s (h = 0.04, 0.02: they differ by {:.1e})",
            max_rel(&a, &b)
        );
        let mut pts = Vec::new();
        for pd in [6.0, 8.0, 10.0, 12.0, 15.0, 20.0, 25.0, 30.0, 40.0] {
            let t0 = cpu_seconds();
            let sol = dynamic::solve(&m, 1.0, &params(pd), &Quiet).unwrap();
            let cpu = cpu_seconds() - t0;
            let err = max_rel(&sol.s, &reference);
            tab.push([
                "against the dense route".to_string(),
                format!("{kind:?}").to_lowercase(),
                n.to_string(),
                g.to_string(),
                pd.to_string(),
                sol.nt.to_string(),
                sol.nw.to_string(),
                sol.sweeps.to_string(),
                format!("{cpu:.4}"),
                format!("{err:.3e}"),
                "dense, Richardson h = 0.04, 0.02".into(),
            ]);
            pts.push((cpu, err.max(1e-12)));
        }
        series.push(Series {
            label: format!("{kind:?} N = {n}, g = {g}: against the dense route"),
            points: pts,
            style: Style::LineCircles,
            color,
        });
        color += 1;
    }
    for n in [8usize, 12, 16, 24] {
        let m = Model::with_noise(
            0.1,
            ModeSet::new(ModeKind::Disk, n).unwrap(),
            Noise::Conserved,
        )
        .unwrap();
        let reference = dynamic::solve(&m, 1.0, &params(40.0), &Quiet).unwrap().s;
        let mut pts = Vec::new();
        for pd in [8.0, 10.0, 12.0, 15.0, 20.0, 30.0] {
            let t0 = cpu_seconds();
            let sol = dynamic::solve(&m, 1.0, &params(pd), &Quiet).unwrap();
            let cpu = cpu_seconds() - t0;
            let err = max_rel(&sol.s, &reference);
            eprintln!("disk N = {n}: {pd} per decade, {cpu:.2} CPU s, {err:.2e}");
            tab.push([
                "grid refinement".to_string(),
                "disk".into(),
                n.to_string(),
                "0.1".into(),
                pd.to_string(),
                sol.nt.to_string(),
                sol.nw.to_string(),
                sol.sweeps.to_string(),
                format!("{cpu:.4}"),
                format!("{err:.3e}"),
                "40 per decade".into(),
            ]);
            pts.push((cpu, err.max(1e-12)));
        }
        series.push(Series {
            label: format!("disk N = {n}, g = 0.1: against 40 per decade"),
            points: pts,
            style: Style::Dashed,
            color,
        });
        color += 1;
    }
    print!("{}", tab.render());
    std::fs::create_dir_all("docs/data").unwrap();
    std::fs::create_dir_all("docs/figures").unwrap();
    std::fs::write("docs/data/dynamic_work_precision.csv", tab.csv()).unwrap();
    let (xlo, xhi) = series
        .iter()
        .flat_map(|s| s.points.iter().map(|p| p.0))
        .fold((f64::INFINITY, 0.0f64), |(a, b), x| (a.min(x), b.max(x)));
    let chart = LineChart {
        title: "Dynamic closure: CPU time against the error of S_n (6 … 40 points per decade)"
            .into(),
        x_label: "CPU seconds per solve (one core)".into(),
        y_label: "max relative error of S_n".into(),
        x_range: (xlo / 2.0, xhi * 30.0),
        y_range: (1e-9, 1e-1),
        series,
        vlines: vec![],
        error_bars: vec![],
        legend: LegendPos::UpperRight,
        x_log: true,
        y_log: true,
    };
    chart
        .write(std::path::Path::new(
            "docs/figures/dynamic_work_precision.svg",
        ))
        .unwrap();
    eprintln!(
        "wrote docs/data/dynamic_work_precision.csv and docs/figures/dynamic_work_precision.svg"
    );
}
