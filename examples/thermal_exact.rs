//! The thermal sheet's exact check (issue 20): the Boltzmann weight exp(−2E) sampled by
//! `sample` (MALA, no step bias) is the reference for
//! (A) the white-noise Langevin simulator, exp-lm and Euler at several dt in units of 1/max Γ_n
//!     (exp-lm's recommended step is 0.4/max Γ_n, langevin::advice), orbit by orbit at N = 3, 4
//!     and g = 0.01, 0.1, 1: the step bias as dt grows;
//! (B) the cost: effective samples of S_1 per CPU second, sample against Langevin on the same
//!     problem, measured in one process with the methods alternating (each round runs every
//!     method once, CPU time from getrusage around each), at N = 3, 4 and beside them N = 8;
//! (C) the first-order SCE against the exact S_n band by band at N = 4, 8, 12 (the screened
//!     closure against the same law, with jackknife errors, is examples/thermal_closures.rs).
//!
//! Run: `cargo run --release --example thermal_exact [-- --quick]` (full: about 15 CPU
//! minutes; the machine is shared, so CPU time, not wall time, is what the tables compare).
//! Prints markdown tables for docs/benchmarks.md.

use fvk_sce::analysis::sampling::SampleResult;
use fvk_sce::analysis::thermal::ClosureCheck;
use fvk_sce::langevin::{merge, moments, Checkpoint, Integrator, LangevinSim, Quiet, SimConfig};
use fvk_sce::model::Noise;
use fvk_sce::modes::{ModeKind, ModeSet};
use fvk_sce::sysinfo::cpu_seconds;

#[path = "common/thermal.rs"]
mod thermal;
use thermal::sample_protocol;

/// One method on one problem: its configuration (dt as given: ε for the sampler, time for
/// Langevin) and a label.
#[derive(Clone)]
struct Method {
    label: String,
    integrator: Integrator,
    dt: f64,
    steps: u64,
}

/// A method's merged result over the rounds, its CPU time and steps.
struct Outcome {
    label: String,
    ck: Option<Checkpoint>,
    cpu: f64,
    steps: u64,
    failure: Option<String>,
}

fn config(g: f64, n: usize, m: &Method, runs: usize, round: usize) -> SimConfig {
    SimConfig {
        g,
        n,
        modes: ModeKind::Square,
        dt: m.dt,
        steps: m.steps,
        burn_in: m.steps / 10,
        runs,
        seed: 20,
        integrator: m.integrator,
        linear: false,
        first_run: round * runs,
        sce_start: true,
        corr_lags: None,
        precision: fvk_sce::langevin::Precision::F64,
        noise: Noise::White,
    }
}

/// Every method for `rounds` rounds of `runs` runs each, alternating within a round; merged.
fn alternate(
    g: f64,
    n: usize,
    methods: &[Method],
    runs: usize,
    rounds: usize,
    sce: &[f64],
) -> Vec<Outcome> {
    let mut parts: Vec<Vec<Checkpoint>> = vec![Vec::new(); methods.len()];
    let mut cpu = vec![0.0; methods.len()];
    let mut failure: Vec<Option<String>> = vec![None; methods.len()];
    for round in 0..rounds {
        for (k, m) in methods.iter().enumerate() {
            if failure[k].is_some() {
                continue;
            }
            let cfg = config(g, n, m, runs, round);
            let plan = LangevinSim::new(&cfg, Some(sce.to_vec()))
                .and_then(|p| p.with_autocorr(16))
                .expect("valid configuration");
            let t0 = cpu_seconds();
            match plan.run(None, cfg.steps, &Quiet, &mut |_| Ok(())) {
                Ok((ck, _)) => parts[k].push(ck),
                Err(e) => failure[k] = Some(format!("{e}")),
            }
            cpu[k] += cpu_seconds() - t0;
        }
    }
    methods
        .iter()
        .zip(parts)
        .enumerate()
        .map(|(k, (m, p))| Outcome {
            label: m.label.clone(),
            steps: m.steps * (runs * p.len()) as u64,
            ck: (failure[k].is_none()).then(|| merge(p).expect("disjoint rounds")),
            cpu: cpu[k],
            failure: failure[k].clone(),
        })
        .collect()
}

fn sample_result(o: &Outcome, sce: &[f64]) -> SampleResult {
    SampleResult::from_parts(o.ck.as_ref().unwrap(), sce, (0.2, -0.2), o.steps, o.cpu)
        .expect("statistics")
}

/// Orbit-by-orbit comparison of `a` with the reference `r`: (S_1 deviation, its error, the
/// inverse-variance mean deviation over orbits with its error, χ²/dof, max |pull|).
fn compare(a: &Checkpoint, r: &Checkpoint) -> (f64, f64, f64, f64, f64, f64) {
    let (ma, mr) = (moments(a).unwrap(), moments(r).unwrap());
    let (mut chi2, mut k, mut worst) = (0.0, 0usize, 0.0f64);
    let (mut sw, mut swx) = (0.0, 0.0);
    let mut s1 = (f64::NAN, f64::NAN);
    for (j, &(x, y)) in ma.modes.iter().enumerate() {
        if fvk_sce::langevin::orbit(x, y)[0] != (x, y) {
            continue;
        }
        let (sa, ea, sr, er) = (ma.s[j], ma.s_err[j], mr.s[j], mr.s_err[j]);
        let z = (sa - sr) / (ea * ea + er * er).sqrt();
        chi2 += z * z;
        k += 1;
        worst = worst.max(z.abs());
        let d = sa / sr - 1.0;
        let e = (sa / sr) * ((ea / sa).powi(2) + (er / sr).powi(2)).sqrt();
        sw += 1.0 / (e * e);
        swx += d / (e * e);
        if fvk_sce::langevin::orbit(x, y).contains(&(1, 0)) {
            s1 = (d, e);
        }
    }
    (
        s1.0,
        s1.1,
        swx / sw,
        sw.sqrt().recip(),
        chi2 / k as f64,
        worst,
    )
}

fn pct(x: f64) -> String {
    format!("{:+.2}", 100.0 * x)
}

fn main() {
    let quick = std::env::args().any(|a| a == "--quick");
    let scale: u64 = if quick { 10 } else { 1 };
    let (runs, rounds) = (2usize, 3usize);
    println!("## (A), (B): white-noise Langevin against sample, N = 3, 4 (square)\n");
    println!(
        "| N | g | method | dt·max Γ | steps | S_1 − exact (%) | mean over orbits (%) | χ²/dof | max pull | τ_int(S_1) | S_1 ESS per CPU s |"
    );
    println!("|---|---|---|---|---|---|---|---|---|---|---|");
    let mut gains = Vec::new();
    for n in [3usize, 4] {
        for g in [0.01, 0.1, 1.0] {
            let ms = ModeSet::new(ModeKind::Square, n).unwrap();
            let model = fvk_sce::model::Model::with_noise(g, ms, Noise::White).unwrap();
            let sce = fvk_sce::lattice::sce_gamma(&model).unwrap();
            let gmax = sce.iter().copied().fold(0.0, f64::max);
            let steps = 400_000 / scale;
            let eps = if g >= 1.0 { 1.0 } else { 0.25 };
            let mut methods = vec![Method {
                label: format!("sample (mala-exp, ε = {eps})"),
                integrator: Integrator::MalaExp,
                dt: eps,
                steps,
            }];
            for f in [0.2, 0.4, 0.8] {
                methods.push(Method {
                    label: "exp-lm".into(),
                    integrator: Integrator::ExpLm,
                    dt: f / gmax,
                    steps,
                });
            }
            for f in [0.1, 0.2, 0.4] {
                methods.push(Method {
                    label: "euler".into(),
                    integrator: Integrator::Euler,
                    dt: f / gmax,
                    steps,
                });
            }
            let out = alternate(g, n, &methods, runs, rounds, &sce);
            let reference = out[0].ck.clone().expect("the sampler does not blow up");
            let ref_result = sample_result(&out[0], &sce);
            for (m, o) in methods.iter().zip(&out) {
                let dtg = if m.integrator.sampler() {
                    "—".to_string()
                } else {
                    format!("{:.1}", m.dt * gmax)
                };
                let Some(ck) = &o.ck else {
                    println!(
                        "| {n} | {g} | {} | {dtg} | {} | blew up: {} | | | | | |",
                        o.label,
                        o.steps,
                        o.failure
                            .as_deref()
                            .unwrap_or("")
                            .lines()
                            .next()
                            .unwrap_or("")
                    );
                    continue;
                };
                let r = sample_result(o, &sce);
                let tau =
                    r.s1.as_ref()
                        .map(|t| format!("{:.1} ± {:.1}", t.tau, t.tau_err))
                        .unwrap_or_default();
                let ess = r
                    .s1_ess_per_cpu_second
                    .map(|e| format!("{e:.0}"))
                    .unwrap_or_else(|| "—".into());
                let acc = r
                    .acceptance
                    .map(|a| format!(" (acceptance {a:.3})"))
                    .unwrap_or_default();
                if m.integrator.sampler() {
                    println!(
                        "| {n} | {g} | {}{acc} | {dtg} | {} | reference | | | | {tau} | {ess} |",
                        o.label, o.steps
                    );
                } else {
                    let (d1, e1, dm, em, chi, worst) = compare(ck, &reference);
                    println!(
                        "| {n} | {g} | {} | {dtg} | {} | {} ± {} | {} ± {} | {chi:.2} | {worst:.1} | {tau} | {ess} |",
                        o.label,
                        o.steps,
                        pct(d1),
                        pct(e1).trim_start_matches('+'),
                        pct(dm),
                        pct(em).trim_start_matches('+'),
                    );
                }
                if m.integrator == Integrator::ExpLm && (m.dt * gmax - 0.4).abs() < 1e-9 {
                    if let (Some(a), Some(b)) =
                        (ref_result.s1_ess_per_cpu_second, r.s1_ess_per_cpu_second)
                    {
                        gains.push((n, g, a, b));
                    }
                }
            }
        }
    }
    // (B) at N = 8 as well, where the stiffness ratio max Γ/Γ_1 is larger.
    for g in [0.01, 0.1, 1.0] {
        let n = 8;
        let ms = ModeSet::new(ModeKind::Square, n).unwrap();
        let model = fvk_sce::model::Model::with_noise(g, ms, Noise::White).unwrap();
        let sce = fvk_sce::lattice::sce_gamma(&model).unwrap();
        let gmax = sce.iter().copied().fold(0.0, f64::max);
        let steps = 100_000 / scale;
        let eps = if g >= 1.0 { 0.6 } else { 0.15 };
        let methods = [
            Method {
                label: "sample".into(),
                integrator: Integrator::MalaExp,
                dt: eps,
                steps,
            },
            Method {
                label: "exp-lm".into(),
                integrator: Integrator::ExpLm,
                dt: 0.4 / gmax,
                steps: 4 * steps,
            },
        ];
        let out = alternate(g, n, &methods, runs, rounds, &sce);
        let (a, b) = (sample_result(&out[0], &sce), sample_result(&out[1], &sce));
        if let (Some(x), Some(y)) = (a.s1_ess_per_cpu_second, b.s1_ess_per_cpu_second) {
            gains.push((n, g, x, y));
        }
    }
    println!("\n## (B): effective samples of S_1 per CPU second, sample / exp-lm at 0.4/max Γ\n");
    println!("| N | g | sample | exp-lm | ratio |");
    println!("|---|---|---|---|---|");
    for (n, g, a, b) in &gains {
        println!("| {n} | {g} | {a:.0} | {b:.0} | {:.1} |", a / b);
    }
    println!("\n## (C): the first-order SCE against the exact S_n (sample), by bands of |n|\n");
    println!("| N | g | band | orbits | first order S_SCE/S_exact − 1 (%) | screened (SCSA) |");
    println!("|---|---|---|---|---|---|");
    for n in [4usize, 8, 12] {
        for g in [0.01, 0.1, 1.0] {
            let ms = ModeSet::new(ModeKind::Square, n).unwrap();
            let model = fvk_sce::model::Model::with_noise(g, ms.clone(), Noise::White).unwrap();
            let sce = fvk_sce::lattice::sce_gamma(&model).unwrap();
            let (eps, steps) = sample_protocol(g, n, scale);
            let m = Method {
                label: "sample".into(),
                integrator: Integrator::MalaExp,
                dt: eps,
                steps,
            };
            let out = alternate(g, n, &[m], runs, rounds, &sce);
            let ck = out[0].ck.as_ref().unwrap();
            let acc = sample_result(&out[0], &sce).acceptance.unwrap_or(f64::NAN);
            let check = ClosureCheck::new(
                &fvk_sce::langevin::stats::units(ck).unwrap(),
                &ms,
                g,
                &sce,
                None,
            );
            for b in &check.bands {
                println!(
                    "| {n} | {g} | {:.2}–{:.2} | {} | {} ± {} | (pending) |",
                    b.n_lo,
                    b.n_hi,
                    b.orbits,
                    pct(b.first_order),
                    pct(b.first_order_err).trim_start_matches('+')
                );
            }
            if let Some((x, e)) = check.first_order_all {
                println!(
                    "| {n} | {g} | all \\|n\\| ≥ 2 | | {} ± {} (acceptance {acc:.2}, ε = {eps}, {:.0} CPU s) | (pending) |",
                    pct(x),
                    pct(e).trim_start_matches('+'),
                    out[0].cpu
                );
            }
        }
    }
}
