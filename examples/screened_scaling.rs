//! Speed of the screened closure against N, in CPU time of this process
//! (`getrusage`: the machine is shared with other sessions, so wall time would count their work
//! too; everything here is single-threaded):
//! (1) one evaluation of the bubble Π by each route at the first-order Γ (square box, g = 0.1),
//!     the FFT route at the accuracy a default solve asks of it (rtol = tol = 1e-12), the two
//!     routes alternating, three repeats (one from N = 384), fastest kept;
//! (2) whole solves to 1e-12, the first order and the screened closure (its route as
//!     `Route::for_n` picks it), N = 8 … 512.
//!
//! Run: `cargo run --release --example screened_scaling` → docs/screened_scaling.{csv,svg}.
//! `-- --max-n 128` stops earlier; `-- --plot-only` redraws the figure from the CSV.

use fvk_sce::lattice::bubble::{self, Bubble, Route};
use fvk_sce::lattice::{sce_gamma, solve_with, Closure, LatticeProblem};
use fvk_sce::modes::{ModeKind, ModeSet};
use fvk_sce::observe::Quiet;
use fvk_sce::output::plot::{LegendPos, LineChart, Series, Style, VLine};
use fvk_sce::output::table::Table;
use std::time::Instant;

/// User + system CPU seconds of this process so far.
fn cpu_seconds() -> f64 {
    // SAFETY: getrusage only writes the struct it is given.
    let mut u: libc::rusage = unsafe { std::mem::zeroed() };
    unsafe { libc::getrusage(libc::RUSAGE_SELF, &mut u) };
    let t = |v: libc::timeval| v.tv_sec as f64 + v.tv_usec as f64 * 1e-6;
    t(u.ru_utime) + t(u.ru_stime)
}

fn main() {
    let args: Vec<String> = std::env::args().collect();
    if args.iter().any(|a| a == "--plot-only") {
        plot(
            &std::fs::read_to_string("docs/data/screened_scaling.csv").expect("run it once first"),
        );
        return;
    }
    let max_n: usize = args
        .iter()
        .position(|a| a == "--max-n")
        .and_then(|i| args.get(i + 1))
        .map_or(512, |v| v.parse().expect("--max-n N"));
    let sizes: Vec<usize> = [
        8usize, 16, 32, 64, 96, 112, 128, 144, 160, 192, 256, 384, 512,
    ]
    .into_iter()
    .filter(|&n| n <= max_n)
    .collect();
    let mut tab = Table::new([
        "what",
        "N",
        "route",
        "sweeps",
        "start_sweeps",
        "cpu_seconds",
        "cpu_seconds_per_sweep",
        "residual",
        "exponentials",
    ]);
    let mut pi_pairs = Vec::new();
    let mut pi_fft = Vec::new();
    for &n in &sizes {
        let p = LatticeProblem::new(0.1, ModeSet::new(ModeKind::Square, n).unwrap()).unwrap();
        let gamma = sce_gamma(&p).unwrap();
        let mut pi = vec![0.0; bubble::side(n).pow(2)];
        let rtol = fvk_sce::lattice::solve::LatticeParams::default().tol;
        let mut routes = [
            Bubble::new(&p.modes, Route::Pairs, rtol),
            Bubble::new(&p.modes, Route::Fft, rtol),
        ];
        let mut best = [f64::INFINITY; 2];
        let reps = if n >= 384 { 1 } else { 3 };
        for _ in 0..reps {
            for (k, r) in routes.iter_mut().enumerate() {
                let t0 = cpu_seconds();
                r.compute(&p, &gamma, &mut pi);
                best[k] = best[k].min(cpu_seconds() - t0);
            }
        }
        let q = match &routes[1] {
            Bubble::Fft(f) => f.last.as_ref().map_or(0, |s| s.exponentials),
            Bubble::Pairs(_) => 0,
        };
        for (k, name) in ["pairs", "fft"].into_iter().enumerate() {
            tab.push([
                "pi".into(),
                n.to_string(),
                name.into(),
                "1".into(),
                "-".into(),
                format!("{:.4e}", best[k]),
                format!("{:.4e}", best[k]),
                "-".into(),
                if k == 1 { q.to_string() } else { "-".into() },
            ]);
        }
        eprintln!(
            "N = {n}: Pi by pairs {:.3e} s, by FFT {:.3e} s (CPU)",
            best[0], best[1]
        );
        pi_pairs.push((n as f64, best[0]));
        pi_fft.push((n as f64, best[1]));
    }
    let crossover = pi_pairs
        .iter()
        .zip(&pi_fft)
        .find(|(a, b)| b.1 < a.1)
        .map(|(a, _)| a.0);
    eprintln!("first N with the FFT route faster: {crossover:?}");

    for &n in &sizes {
        let p = LatticeProblem::new(0.1, ModeSet::new(ModeKind::Square, n).unwrap()).unwrap();
        for closure in [Closure::First, Closure::Screened] {
            let t0 = cpu_seconds();
            let s = solve_with(&p, closure, Default::default(), Instant::now(), &Quiet).unwrap();
            let t = cpu_seconds() - t0;
            let route = match closure {
                Closure::First | Closure::Dynamic => "-".to_string(),
                Closure::Screened => format!("{:?}", Route::for_n(n)).to_lowercase(),
            };
            eprintln!(
                "N = {n}: {} {} + {} sweeps, {t:.3} s (CPU)",
                closure.name(),
                s.start_sweeps,
                s.sweeps
            );
            tab.push([
                format!("solve_{}", closure.name()),
                n.to_string(),
                route,
                s.sweeps.to_string(),
                s.start_sweeps.to_string(),
                format!("{t:.4e}"),
                format!("{:.4e}", t / (s.sweeps + s.start_sweeps) as f64),
                format!("{:.2e}", s.residual),
                "-".into(),
            ]);
        }
    }
    print!("{}", tab.render());
    std::fs::create_dir_all("docs/data").unwrap();
    std::fs::create_dir_all("docs/figures").unwrap();
    std::fs::write("docs/data/screened_scaling.csv", tab.csv()).unwrap();
    plot(&tab.csv());
}

/// The figure from the CSV's rows: (what, N, route, …, cpu_seconds).
fn plot(csv: &str) {
    let mut lines = csv.lines();
    let head: Vec<&str> = lines.next().unwrap().split(',').collect();
    let col = |name: &str| head.iter().position(|h| *h == name).unwrap();
    let (cw, cn, cr, ct) = (col("what"), col("N"), col("route"), col("cpu_seconds"));
    let (mut pi_pairs, mut pi_fft, mut first, mut screened) =
        (Vec::new(), Vec::new(), Vec::new(), Vec::new());
    for l in lines {
        let f: Vec<&str> = l.split(',').collect();
        let pt = (f[cn].parse::<f64>().unwrap(), f[ct].parse::<f64>().unwrap());
        match (f[cw], f[cr]) {
            ("pi", "pairs") => pi_pairs.push(pt),
            ("pi", _) => pi_fft.push(pt),
            ("solve_first", _) => first.push(pt),
            _ => screened.push(pt),
        }
    }
    let crossover = pi_pairs
        .iter()
        .zip(&pi_fft)
        .find(|(a, b)| b.1 < a.1)
        .map(|(a, _)| a.0);
    let solves = [first, screened];
    let last = |v: &Vec<(f64, f64)>| *v.last().unwrap();
    let (n4, t4) = last(&pi_pairs);
    let (n2, t2) = last(&pi_fft);
    let f = |n: f64| n * n * n.ln();
    let refs = [
        (
            "∝ N⁴".to_string(),
            [16.0, n4].map(|n: f64| (n, t4 * (n / n4).powi(4))).to_vec(),
            Style::Dotted,
        ),
        (
            "∝ N² ln N".to_string(),
            [8.0, n2].map(|n: f64| (n, t2 * f(n) / f(n2))).to_vec(),
            Style::Dashed,
        ),
    ];
    let mut series = vec![
        Series {
            label: "Π by the pair sum (one evaluation)".into(),
            points: pi_pairs,
            style: Style::Crosses,
            color: 3,
        },
        Series {
            label: "Π by the exponential-sum FFT route (one evaluation)".into(),
            points: pi_fft,
            style: Style::Crosses,
            color: 4,
        },
        Series {
            label: "first-order solve to 1e-12".into(),
            points: solves[0].clone(),
            style: Style::LineCircles,
            color: 1,
        },
        Series {
            label: "screened solve to 1e-12 (from the first order)".into(),
            points: solves[1].clone(),
            style: Style::LineCircles,
            color: 2,
        },
    ];
    for (label, points, style) in refs {
        series.push(Series {
            label,
            points,
            style,
            color: 0,
        });
    }
    let chart = LineChart {
        title: "Screened SCE: CPU time against N (square box, g = 0.1)".into(),
        x_label: "N (modes [-N, N]²)".into(),
        y_label: "CPU seconds".into(),
        x_range: (6.0, 700.0),
        y_range: (1e-5, 1e3),
        series,
        vlines: crossover
            .into_iter()
            .map(|x| VLine {
                x,
                label: "first N with the FFT route faster".into(),
            })
            .collect(),
        error_bars: vec![],
        legend: LegendPos::UpperLeft,
        x_log: true,
        y_log: true,
    };
    chart
        .write(std::path::Path::new("docs/figures/screened_scaling.svg"))
        .unwrap();
}
