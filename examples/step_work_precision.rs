//! Work-precision of every integrator: S_n by band of |n| against a small-step
//! reference, and the decay rates Γ_half of the ray modes, against CPU seconds, at N = 12 and
//! 20, g = 0.1 and 1.
//!
//! Each point is R runs × T time units from the SCE Gaussian (a fifth of it burn-in, seed 7,
//! correlations on, f32 cubic term), with the step given as a multiple of 1/max Γ_n (the SCE's
//! largest rate, which sets the stiffness). The reference is exp-lm at dt·max Γ_n = 0.17 (dt =
//! 1e-6 at N = 20, g = 0.1) with twice the runs. Band errors are S/S_ref − 1 of the band means
//! (`analysis::validity::bands` against the SCE, errors jackknifed over runs, the reference's
//! added in quadrature); "worst" is the largest |error| over the bands whose combined error is
//! below a third of the 1 % target (the others are listed, not judged). Γ_half: the rms and
//! largest relative difference from the reference's over the ray modes where both resolve it.
//! CPU time is user + system of this process around each ensemble (getrusage: both threads).
//!
//! Run: `cargo run --release --example step_work_precision` (all four (N, g), tens of CPU
//! minutes), or `-- --n 12 --g 0.1` for one; `--runs R --time T` override the defaults (N = 12:
//! 4 × 1.5; N = 20: 4 × 0.15). Writes docs/data/step_work_precision.csv and
//! docs/figures/step_work_precision.svg (with every (N, g) that the CSV holds); `-- --figure-only` redraws
//! the figure from the CSV without running anything. `-- --advised` instead runs exp-lm at the
//! validity sweep's step (`langevin::advice::sweep_dt`) and twice it against a quarter of it, at
//! N = 12 (g = 0, 0.1, 1, 3, 10) and N = 20 (g = 0.1, 1, 3), into docs/data/step_advice.csv.

use fvk_sce::analysis::dynamics::correlations;
use fvk_sce::analysis::validity::{bands, Band, Prediction};
use fvk_sce::langevin::stats::units;
use fvk_sce::langevin::{Checkpoint, Integrator, LangevinSim, Quiet, SimConfig};
use fvk_sce::modes::{ModeKind, ModeSet};
use fvk_sce::output::plot::{step_work_precision, LineChart, StepWorkPrecision};

const CSV: &str = "docs/data/step_work_precision.csv";
const SVG: &str = "docs/figures/step_work_precision.svg";
/// The protocol's accuracy target, %.
const TARGET: f64 = 1.0;

fn arg(name: &str) -> Option<String> {
    let a: Vec<String> = std::env::args().collect();
    a.iter()
        .position(|x| x == name)
        .and_then(|i| a.get(i + 1).cloned())
}

/// User + system CPU seconds of this process so far.
fn cpu_seconds() -> f64 {
    let mut ru: libc::rusage = unsafe { std::mem::zeroed() };
    // SAFETY: getrusage writes the struct it is given; RUSAGE_SELF is always valid.
    unsafe { libc::getrusage(libc::RUSAGE_SELF, &mut ru) };
    let t = |v: libc::timeval| v.tv_sec as f64 + v.tv_usec as f64 * 1e-6;
    t(ru.ru_utime) + t(ru.ru_stime)
}

/// The steps to measure, as dt·max Γ_n, per integrator: up to and past each one's step limit.
fn ladder(integ: Integrator) -> &'static [f64] {
    match integ {
        Integrator::Euler => &[0.085, 0.17, 0.34],
        Integrator::Exp => &[0.17, 0.34, 0.68],
        Integrator::Lm => &[0.17, 0.34, 0.51],
        Integrator::ExpLm => &[0.34, 0.51, 0.68, 0.8],
        Integrator::Rock => &[0.68, 1.36, 2.7],
        Integrator::ExpRock => &[0.68, 1.36, 2.7, 5.4],
        // Samplers of the white-noise Boltzmann law, not time integrators: not in INTEGRATORS.
        Integrator::Mala | Integrator::MalaExp => &[],
    }
}

const INTEGRATORS: [Integrator; 6] = [
    Integrator::Euler,
    Integrator::Exp,
    Integrator::Lm,
    Integrator::ExpLm,
    Integrator::Rock,
    Integrator::ExpRock,
];

/// One measured ensemble.
struct Point {
    dt: f64,
    cpu: f64,
    time_units: f64,
    ck: Option<Checkpoint>,
    bands: Vec<Band>,
}

#[allow(clippy::too_many_arguments)]
fn run(
    n: usize,
    g: f64,
    integ: Integrator,
    ratio: f64,
    gmax: f64,
    runs: usize,
    t: f64,
    sce: &[f64],
) -> Point {
    let dt = ratio / gmax;
    let steps = (t / dt).round() as u64;
    let cfg = SimConfig {
        g,
        n,
        modes: ModeKind::Square,
        dt,
        steps,
        burn_in: steps / 5,
        runs,
        seed: 7,
        integrator: integ,
        linear: false,
        first_run: 0,
        sce_start: true,
        corr_lags: Some(16),
        precision: fvk_sce::langevin::config::DEFAULT_PRECISION,
        noise: Default::default(),
    };
    let sim = LangevinSim::new(&cfg, Some(sce.to_vec())).expect("plan");
    let c0 = cpu_seconds();
    let out = sim.run(None, steps, &Quiet, &mut |_| Ok(()));
    let cpu = cpu_seconds() - c0;
    let (ck, bands) = match out {
        Ok((ck, _)) => {
            let model = cfg.model().unwrap();
            let u = units(&ck).unwrap();
            let pred = Prediction::from_gamma(&model, &u.modes, sce);
            let (b, _) = bands(&u, &pred, &model.modes);
            (Some(ck), b)
        }
        Err(_) => (None, Vec::new()),
    };
    Point {
        dt,
        cpu,
        time_units: runs as f64 * t,
        ck,
        bands,
    }
}

/// Band by band S/S_ref − 1 and its error, in %.
fn against(p: &Point, r: &Point) -> Vec<(f64, f64, f64, f64)> {
    p.bands
        .iter()
        .zip(&r.bands)
        .map(|(b, rb)| {
            let x = (1.0 + b.excess) / (1.0 + rb.excess) - 1.0;
            let e = (b.excess_err.powi(2) + rb.excess_err.powi(2)).sqrt() / (1.0 + rb.excess);
            (b.n_lo, b.n_hi, 100.0 * x, 100.0 * e)
        })
        .collect()
}

/// The largest |error| over the bands whose error is below a third of the target (NaN if
/// none is), its error, and every band as `lo-hi:err+-σ`.
fn judge(rows: &[(f64, f64, f64, f64)]) -> (f64, f64, String) {
    let judged: Vec<_> = rows.iter().filter(|r| r.3 < TARGET / 3.0).collect();
    let w = if judged.is_empty() {
        (f64::NAN, f64::NAN)
    } else {
        judged.iter().fold((0.0f64, 0.0), |m, r| {
            if r.2.abs() > m.0 {
                (r.2.abs(), r.3)
            } else {
                m
            }
        })
    };
    let list = rows
        .iter()
        .map(|r| format!("{:.1}-{:.1}:{:+.2}+-{:.2}", r.0, r.1, r.2, r.3))
        .collect::<Vec<_>>()
        .join(" ");
    (w.0, w.1, list)
}

/// exp-lm at the validity sweep's step (`langevin::advice::sweep_dt`) and at twice it (what
/// `langevin::advice::advised_dt` takes where the linear part dominates), against exp-lm at a quarter of it with twice the runs: the reference is the
/// advised step's own, since the small-step reference of the ladder (0.17/max Γ_n) would take
/// 7–700× the steps where g|n|⁴ dominates max Γ_n. Writes docs/data/step_advice.csv.
fn advised() {
    const ADVICE_CSV: &str = "docs/data/step_advice.csv";
    let pairs: Vec<(usize, f64)> = match (arg("--n"), arg("--g")) {
        (Some(n), Some(g)) => vec![(n.parse().expect("--n"), g.parse().expect("--g"))],
        _ => vec![
            (12, 0.0),
            (12, 0.1),
            (12, 1.0),
            (12, 3.0),
            (12, 10.0),
            (20, 0.1),
            (20, 1.0),
            (20, 3.0),
        ],
    };
    let header = "n,g,multiple_of_sweep_dt,dt,dt_gamma_max,dt_gamma_nl_max,cpu_s_per_time_unit,\
                  worst_band_pct,worst_band_err_pct,bands,gamma_half_rms_pct,blew_up\n";
    let mut rows = Vec::new();
    for &(n, g) in &pairs {
        let (runs, t) = if n >= 20 { (4, 0.15) } else { (4, 1.5) };
        let ms = ModeSet::new(ModeKind::Square, n).unwrap();
        let model = fvk_sce::model::Model::new(g, ms.clone()).unwrap();
        let sce = fvk_sce::lattice::sce_gamma(&model).expect("lattice SCE");
        let gmax = sce.iter().copied().fold(0.0, f64::max);
        let nl = ms
            .modes()
            .into_iter()
            .map(|(x, y)| sce[ms.index(x, y)] - g * ((x * x + y * y) as f64).powi(2))
            .fold(0.0, f64::max);
        let adv = fvk_sce::langevin::advice::sweep_dt(g, &ms, &sce);
        eprintln!(
            "N = {n}, g = {g}: sweep dt = {adv:.3e} = {:.3}/max Γ_n = {:.3}/max(Γ_n − g|n|⁴)",
            adv * gmax,
            adv * nl
        );
        let reference = run(
            n,
            g,
            Integrator::ExpLm,
            adv * gmax / 4.0,
            gmax,
            2 * runs,
            t,
            &sce,
        );
        for k in [1.0, 2.0] {
            let p = run(n, g, Integrator::ExpLm, k * adv * gmax, gmax, runs, t, &sce);
            let blew = p.ck.is_none();
            let (w, we, list) = if blew {
                (f64::NAN, f64::NAN, String::new())
            } else {
                judge(&against(&p, &reference))
            };
            let (hr, _, _) = rates(&p, &reference, &sce).unwrap_or((f64::NAN, f64::NAN, 0));
            eprintln!(
                "  {k}× sweep dt: worst band {w:.2} ± {we:.2} %, Γ_half rms {hr:.2} %{}",
                if blew { " BLEW UP" } else { "" }
            );
            rows.push(format!(
                "{n},{g},{k},{:e},{:.4},{:.4},{:.4},{w:.3},{we:.3},{list},{hr:.3},{blew}",
                p.dt,
                p.dt * gmax,
                p.dt * nl,
                p.cpu / p.time_units
            ));
            std::fs::write(ADVICE_CSV, format!("{header}{}\n", rows.join("\n")))
                .expect("write CSV");
        }
    }
    eprintln!("wrote {ADVICE_CSV}");
}

/// (rms, largest) relative difference of Γ_half from the reference's over the ray modes both
/// resolve, %, and how many.
fn rates(p: &Point, r: &Point, sce: &[f64]) -> Option<(f64, f64, usize)> {
    let (a, b) = (p.ck.as_ref()?, r.ck.as_ref()?);
    let (ca, cb) = (correlations(a, sce).ok()?, correlations(b, sce).ok()?);
    let mut d = Vec::new();
    for (ma, mb) in ca.modes.iter().zip(&cb.modes) {
        if let (Some(x), Some(y)) = (ma.gamma_half, mb.gamma_half) {
            d.push(100.0 * (x / y - 1.0));
        }
    }
    if d.is_empty() {
        return None;
    }
    let rms = (d.iter().map(|v| v * v).sum::<f64>() / d.len() as f64).sqrt();
    let worst = d.iter().fold(0.0f64, |m, v| m.max(v.abs()));
    Some((rms, worst, d.len()))
}

fn main() {
    if std::env::args().any(|a| a == "--advised") {
        return advised();
    }
    let figure_only = std::env::args().any(|a| a == "--figure-only");
    let pairs: Vec<(usize, f64)> = match (arg("--n"), arg("--g")) {
        _ if figure_only => vec![],
        (Some(n), Some(g)) => vec![(n.parse().expect("--n"), g.parse().expect("--g"))],
        _ => vec![(12, 0.1), (12, 1.0), (20, 0.1), (20, 1.0)],
    };
    // Rows already measured for other (N, g) stay in the CSV.
    let header = "n,g,integrator,dt,dt_gamma_max,stages_end,cpu_s,cpu_s_per_time_unit,\
                  worst_band_pct,worst_band_err_pct,bands,gamma_half_rms_pct,gamma_half_worst_pct,\
                  gamma_half_modes,blew_up\n";
    let mut keep: Vec<String> = std::fs::read_to_string(CSV)
        .unwrap_or_default()
        .lines()
        .skip(1)
        .filter(|l| {
            let f: Vec<&str> = l.split(',').collect();
            !pairs.iter().any(|&(n, g)| {
                f.len() > 2 && f[0] == n.to_string() && f[1].parse::<f64>().ok() == Some(g)
            })
        })
        .map(String::from)
        .collect();
    for &(n, g) in &pairs {
        let (runs, t) = if n >= 20 { (4, 0.15) } else { (4, 1.5) };
        let runs: usize = arg("--runs").map_or(runs, |v| v.parse().expect("--runs"));
        let t: f64 = arg("--time").map_or(t, |v| v.parse().expect("--time"));
        let ms = ModeSet::new(ModeKind::Square, n).unwrap();
        let model = fvk_sce::model::Model::new(g, ms.clone()).unwrap();
        let sce = fvk_sce::lattice::sce_gamma(&model).expect("lattice SCE");
        let gmax = sce.iter().copied().fold(0.0, f64::max);
        eprintln!("N = {n}, g = {g}: max Γ_n = {gmax:.4e}; {runs} runs × {t} time units");
        let reference = run(n, g, Integrator::ExpLm, 0.17, gmax, 2 * runs, t, &sce);
        eprintln!(
            "  reference exp-lm dt = {:.3e}: {:.1} CPU s",
            reference.dt, reference.cpu
        );
        for integ in INTEGRATORS {
            for &ratio in ladder(integ) {
                let p = run(n, g, integ, ratio, gmax, runs, t, &sce);
                let blew = p.ck.is_none();
                let per_unit = p.cpu / p.time_units;
                let stages = p.ck.as_ref().map_or(String::new(), |ck| {
                    let s: Vec<u32> = ck
                        .runs
                        .iter()
                        .map(|r| r.rock.map_or(1, |x| x.stages))
                        .collect();
                    format!(
                        "{:.2}",
                        s.iter().sum::<u32>() as f64 / s.len().max(1) as f64
                    )
                });
                let (worst, worst_err, list) = if blew {
                    (f64::NAN, f64::NAN, String::new())
                } else {
                    judge(&against(&p, &reference))
                };
                let (hr, hw, hm) = rates(&p, &reference, &sce).unwrap_or((f64::NAN, f64::NAN, 0));
                eprintln!(
                    "  {:>8} dt·Γmax = {ratio:<5} dt = {:.3e}: {:7.1} CPU s ({per_unit:7.2}/time unit), stages {stages:>4}, worst band {worst:6.2} ± {worst_err:.2} %, Γ_half rms {hr:.2} % ({hm} modes){}",
                    integ.name(),
                    p.dt,
                    p.cpu,
                    if blew { " BLEW UP" } else { "" }
                );
                keep.push(format!(
                    "{n},{g},{},{:e},{ratio},{stages},{:.3},{per_unit:.4},{worst:.3},{worst_err:.3},{list},{hr:.3},{hw:.3},{hm},{blew}",
                    integ.name(),
                    p.dt,
                    p.cpu
                ));
                std::fs::write(CSV, format!("{header}{}\n", keep.join("\n"))).expect("write CSV");
            }
        }
    }
    // The figure from every (N, g) in the CSV.
    let text = std::fs::read_to_string(CSV).expect("read CSV");
    let mut keys: Vec<(usize, String)> = Vec::new();
    let rows: Vec<Vec<String>> = text
        .lines()
        .skip(1)
        .map(|l| l.split(',').map(String::from).collect())
        .collect();
    for r in &rows {
        let k = (r[0].parse().unwrap(), r[1].clone());
        if !keys.contains(&k) {
            keys.push(k);
        }
    }
    keys.sort_by(|a, b| (a.0, &a.1).cmp(&(b.0, &b.1)));
    let panels: Vec<LineChart> = keys
        .iter()
        .map(|(n, g)| {
            let series = INTEGRATORS
                .iter()
                .map(|i| {
                    let pts = rows
                        .iter()
                        .filter(|r| r[0] == n.to_string() && &r[1] == g && r[2] == i.name())
                        .filter_map(|r| {
                            let (x, y): (f64, f64) = (r[7].parse().ok()?, r[8].parse().ok()?);
                            // Below the resolution, drawn at the floor.
                            (y.is_finite()).then_some((x, y.max(0.05)))
                        })
                        .collect();
                    (i.name().to_string(), pts)
                })
                .collect();
            step_work_precision(&StepWorkPrecision {
                title: format!("N = {n}, g = {g}"),
                series,
                target: TARGET,
            })
        })
        .collect();
    let svg = LineChart::render_panels(&panels, 2).expect("render");
    std::fs::write(SVG, svg).expect("write SVG");
    eprintln!("wrote {CSV} and {SVG}");
}
