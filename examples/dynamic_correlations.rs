//! The dynamic closure's time correlations against simulated ones: disk N = 4, 8, 12 at g = 0 and
//! 0.1, conserved and white noise, 8 runs each with `--correlations` (exp-lm at half the validity
//! map's step, so the step's bias stays well below the comparison; each run 100/min Γ long after
//! a burn-in of 10/min Γ from the SCE's Gaussian, capped at 4e6 steps). Per ray mode: the
//! simulated 1/τ, half-decay rate and non-exponentiality D_nτ_n/(2S_n) − 1 (THEORY.md §7, errors
//! between runs) beside the dynamic closure's and the screened closure's Γ_n; and S_n against
//! the three closures by band. The quasi-linear claim (C_n(t) one exponential) is read off the
//! simulated non-exponentiality, and the dynamic closure's prediction of it is extended to
//! N = 24 and 48 without simulation.
//!
//! Run: `cargo run --release --example dynamic_correlations` (about 30 CPU minutes the first
//! time; the runs are cached in target/dynamic-correlations/, so a rerun reads them)
//! → docs/data/dynamic_correlations.csv (per ray mode), docs/data/dynamic_correlation_bands.csv
//! (per band), docs/data/quasi_linear.csv (the predicted non-exponentiality to N = 48),
//! docs/figures/dynamic_correlations.svg.

use fvk_sce::analysis::dynamic_closure::ClosureComparison;
use fvk_sce::analysis::simulation::SimResult;
use fvk_sce::langevin::config::{Integrator, DEFAULT_PRECISION};
use fvk_sce::langevin::SimConfig;
use fvk_sce::lattice::dynamic::{self, DynamicParams};
use fvk_sce::lattice::Closure;
use fvk_sce::model::{Model, Noise};
use fvk_sce::modes::{ModeKind, ModeSet};
use fvk_sce::observe::Quiet;
use fvk_sce::output::plot::{LegendPos, LineChart, Series, Style};
use fvk_sce::output::table::Table;
use std::path::Path;

fn config(noise: Noise, g: f64, n: usize) -> SimConfig {
    let model = Model::with_noise(g, ModeSet::new(ModeKind::Disk, n).unwrap(), noise).unwrap();
    let sce = fvk_sce::lattice::sce_gamma(&model).unwrap();
    let dt = 0.5 * fvk_sce::langevin::advice::sweep_dt(g, &model.modes, &sce);
    let gmin = model
        .modes
        .modes()
        .iter()
        .map(|&(x, y)| sce[model.modes.index(x, y)])
        .fold(f64::INFINITY, f64::min);
    let burn_in = ((10.0 / gmin) / dt).ceil() as u64;
    let steps = (burn_in + ((100.0 / gmin) / dt).ceil() as u64).min(4_000_000);
    SimConfig {
        g,
        n,
        modes: ModeKind::Disk,
        dt,
        steps,
        burn_in: burn_in.min(steps / 5),
        runs: 8,
        seed: 11,
        integrator: Integrator::ExpLm,
        linear: false,
        first_run: 0,
        sce_start: true,
        corr_lags: Some(16),
        precision: DEFAULT_PRECISION,
        noise,
    }
}

fn opt(x: Option<(f64, f64)>) -> [String; 2] {
    x.map_or([String::new(), String::new()], |(v, e)| {
        [format!("{v:.6e}"), format!("{e:.3e}")]
    })
}

fn main() {
    let cache = Path::new("target/dynamic-correlations");
    let mut modes_tab = Table::new([
        "noise",
        "g",
        "n",
        "nx",
        "ny",
        "abs_n",
        "q",
        "inv_tau_sim",
        "inv_tau_err",
        "inv_tau_dynamic",
        "half_sim",
        "half_err",
        "half_dynamic",
        "nonexp_sim",
        "nonexp_err",
        "nonexp_dynamic",
        "gamma_screened",
        "gamma_initial_dynamic",
    ]);
    let mut band_tab = Table::new([
        "noise",
        "g",
        "n",
        "n_lo",
        "n_hi",
        "first",
        "first_err",
        "screened",
        "screened_err",
        "dynamic",
        "dynamic_err",
    ]);
    let mut tau_series = Vec::new();
    let mut shape_series = Vec::new();
    let mut bars_shape = Vec::new();
    let mut bars_tau = Vec::new();
    let mut color = 1;
    for noise in [Noise::Conserved, Noise::White] {
        for g in [0.0, 0.1] {
            for n in [4usize, 8, 12] {
                let cfg = config(noise, g, n);
                eprintln!(
                    "{} g = {g} N = {n}: dt = {:.3e}, {} steps ({} burn-in) x {} runs",
                    noise.name(),
                    cfg.dt,
                    cfg.steps,
                    cfg.burn_in,
                    cfg.runs
                );
                let (ck, _) = fvk_sce::sim_cache::simulation(cache, &cfg, &Quiet).unwrap();
                let sim = SimResult::from_checkpoint(&ck, f64::NAN).unwrap();
                let c = ClosureComparison::of(&ck, &sim).unwrap();
                let nmax = n as f64;
                let (mut tau_pts, mut shape_pts) = (Vec::new(), Vec::new());
                let mut seen = Vec::new();
                for d in &c.decay {
                    if seen.contains(&d.n) {
                        continue;
                    }
                    seen.push(d.n);
                    let [ts, te] = opt(d.inv_tau_sim);
                    let [hs, he] = opt(d.half_sim);
                    let [ns, ne] = opt(d.nonexp_sim);
                    modes_tab.push([
                        noise.name().to_string(),
                        g.to_string(),
                        n.to_string(),
                        d.n[0].to_string(),
                        d.n[1].to_string(),
                        format!("{:.6}", d.abs_n),
                        format!("{:.6}", d.abs_n / nmax),
                        ts,
                        te,
                        format!("{:.6e}", d.inv_tau_pred),
                        hs,
                        he,
                        format!("{:.6e}", d.half_pred),
                        ns,
                        ne,
                        format!("{:.6e}", d.nonexp_pred),
                        d.gamma_screened
                            .map_or(String::new(), |x| format!("{x:.6e}")),
                        // initial rate = (1/τ)(1 + non-exponentiality)
                        format!("{:.6e}", d.inv_tau_pred * (1.0 + d.nonexp_pred)),
                    ]);
                    if let Some((x, e)) = d.inv_tau_sim {
                        let r = d.inv_tau_pred / x - 1.0;
                        tau_pts.push((d.abs_n / nmax, r, e * d.inv_tau_pred / (x * x)));
                    }
                    if let Some((x, e)) = d.nonexp_sim {
                        shape_pts.push((d.nonexp_pred, x, e));
                    }
                }
                for b in &c.bands {
                    let [s, se] = opt(b.screened);
                    let [dy, de] = opt(b.dynamic);
                    band_tab.push([
                        noise.name().to_string(),
                        g.to_string(),
                        n.to_string(),
                        format!("{:.4}", b.n_lo),
                        format!("{:.4}", b.n_hi),
                        format!("{:.6e}", b.first.0),
                        format!("{:.3e}", b.first.1),
                        s,
                        se,
                        dy,
                        de,
                    ]);
                }
                tau_pts.sort_by(|a, b| a.0.total_cmp(&b.0));
                let label = format!("{} g = {g} N = {n}", noise.name());
                tau_series.push(Series {
                    label: label.clone(),
                    points: tau_pts.iter().map(|p| (p.0, p.1)).collect(),
                    style: if noise.is_conserved() {
                        Style::LineCircles
                    } else {
                        Style::Dashed
                    },
                    color,
                });
                bars_tau.push((color, tau_pts));
                shape_series.push(Series {
                    label,
                    points: shape_pts.iter().map(|p| (p.0, p.1)).collect(),
                    style: if noise.is_conserved() {
                        Style::Circles
                    } else {
                        Style::Crosses
                    },
                    color,
                });
                bars_shape.push((color, shape_pts));
                color = color % 6 + 1;
                let m = |cl| {
                    c.miss_over_bands(cl).map_or("-".into(), |(a, b)| {
                        format!("max {:.2} % rms {:.2} %", 100.0 * a, 100.0 * b)
                    })
                };
                eprintln!(
                    "  bands |n| >= 2: first {}, screened {}, dynamic {}",
                    m(Closure::First),
                    m(Closure::Screened),
                    m(Closure::Dynamic)
                );
            }
        }
    }
    // The predicted non-exponentiality at larger N, where no simulation was run.
    let mut ql = Table::new([
        "noise",
        "g",
        "n",
        "nx",
        "ny",
        "abs_n",
        "q",
        "nonexp_dynamic",
    ]);
    for noise in [Noise::Conserved, Noise::White] {
        for g in [0.0, 0.1, 1.0] {
            for n in [4usize, 8, 12, 24, 48] {
                let model =
                    Model::with_noise(g, ModeSet::new(ModeKind::Disk, n).unwrap(), noise).unwrap();
                let Ok(d) = dynamic::solve(&model, 1.0, &DynamicParams::default(), &Quiet) else {
                    eprintln!(
                        "{} g = {g} N = {n}: the dynamic closure did not solve",
                        noise.name()
                    );
                    continue;
                };
                for x in 1..=n as i64 {
                    let Some(i) = d.modes.iter().position(|&m| m == (x, 0)) else {
                        continue;
                    };
                    ql.push([
                        noise.name().to_string(),
                        g.to_string(),
                        n.to_string(),
                        x.to_string(),
                        "0".into(),
                        x.to_string(),
                        format!("{:.6}", x as f64 / n as f64),
                        format!("{:.6e}", d.non_exponentiality(i)),
                    ]);
                }
            }
        }
    }
    std::fs::create_dir_all("docs/data").unwrap();
    std::fs::create_dir_all("docs/figures").unwrap();
    std::fs::write("docs/data/dynamic_correlations.csv", modes_tab.csv()).unwrap();
    std::fs::write("docs/data/dynamic_correlation_bands.csv", band_tab.csv()).unwrap();
    std::fs::write("docs/data/quasi_linear.csv", ql.csv()).unwrap();
    let tau = LineChart {
        title: "(1/τ)_dynamic/(1/τ)_sim − 1, per ray mode".into(),
        x_label: "|n|/n_max".into(),
        y_label: "(1/τ)_dynamic / (1/τ)_sim − 1".into(),
        // Room on the right for the legend, clear of the data (|n|/n_max ≤ 1).
        x_range: (0.0, 2.3),
        y_range: (-0.1, 0.25),
        series: tau_series,
        vlines: vec![],
        error_bars: bars_tau,
        legend: LegendPos::UpperRight,
        x_log: false,
        y_log: false,
    };
    shape_series.push(Series {
        label: "equal".into(),
        points: vec![(-0.1, -0.1), (0.4, 0.4)],
        style: Style::Dotted,
        color: 0,
    });
    let shape = LineChart {
        title: "non-exponentiality D_nτ_n/(2S_n) − 1".into(),
        x_label: "dynamic closure".into(),
        y_label: "simulated".into(),
        x_range: (-0.1, 0.9),
        y_range: (-0.1, 0.6),
        series: shape_series,
        vlines: vec![],
        error_bars: bars_shape,
        legend: LegendPos::UpperRight,
        x_log: false,
        y_log: false,
    };
    std::fs::write(
        "docs/figures/dynamic_correlations.svg",
        LineChart::render_panels(&[tau, shape], 2).unwrap(),
    )
    .unwrap();
    eprintln!("wrote docs/data/dynamic_correlations.csv, dynamic_correlation_bands.csv, quasi_linear.csv and docs/figures/dynamic_correlations.svg");
}
