//! The closures of the thermal sheet against its exact law (the exact check): the
//! first-order SCE and the screened closure (with white noise the lattice SCSA, THEORY.md
//! §9–10) against the exact S_n of `sample` (MALA with the exponential proposal, no step bias),
//! band by band of |n|, at N = 4, 8, 12 (square box) and g = 0.01, 0.1, 1. Each cell samples 6
//! independent runs; every error is the delete-one jackknife between them (5 degrees of
//! freedom, `analysis::jackknife`), of the band mean of S_closure/S_exact − 1.
//!
//! Run: `cargo run --release --example thermal_closures [-- --quick]` (full: about 5 CPU
//! minutes). Writes docs/data/thermal_closures.csv and prints the markdown table of
//! docs/benchmarks.md with the CPU time (getrusage, the machine is shared) of each sample and
//! each screened solve, and each cell's acceptance.
//!
//! Larger sheets: `-- --n 16,32 --out docs/data/thermal_closures_large.csv` (`--g LIST` too; the
//! protocol per N in examples/common/thermal.rs). The default output is only written with the
//! default N and g; any other grid needs `--out`. The CSV is rewritten after every cell.
//!
//! `--dynamic` adds the dynamic closure (THEORY.md §11, its initial rate D_n/(2S_n) as Γ_n) in
//! two more columns, `dynamic_miss,dynamic_err`, and a column of its solve's CPU seconds to
//! the cost table.

use fvk_sce::analysis::thermal::ClosureCheck;
use fvk_sce::langevin::{stats::units, Integrator, LangevinSim, Quiet, SimConfig};
use fvk_sce::lattice::{sce_gamma_with, Closure};
use fvk_sce::model::{Model, Noise};
use fvk_sce::modes::{ModeKind, ModeSet};
use fvk_sce::sysinfo::cpu_seconds;

#[path = "common/thermal.rs"]
mod thermal;
use thermal::sample_protocol;

fn pct(x: f64) -> String {
    format!("{:+.2}", 100.0 * x)
}

/// The dynamic closure's table cell and CSV fields for a miss and its error `d`: empty without
/// `--dynamic`, a dash and two empty fields where the closure failed; in bold for `bold`.
fn dynamic_cells(with_dynamic: bool, d: Option<(f64, f64)>, bold: bool) -> (String, String) {
    let star = if bold { "**" } else { "" };
    match (with_dynamic, d) {
        (false, _) => (String::new(), String::new()),
        (true, None) => (" — |".into(), ",,".into()),
        (true, Some((m, e))) => (
            format!(
                " {star}{} ± {}{star} |",
                pct(m),
                pct(e).trim_start_matches('+')
            ),
            format!(",{m},{e}"),
        ),
    }
}

/// The value after `flag`, parsed as a comma-separated list (exit 2 on a bad one).
fn list<T: std::str::FromStr + Clone>(args: &[String], flag: &str, default: &[T]) -> Vec<T> {
    let Some(i) = args.iter().position(|a| a == flag) else {
        return default.to_vec();
    };
    let parsed: Option<Vec<T>> = args
        .get(i + 1)
        .map(|v| v.split(',').map(|x| x.trim().parse().ok()).collect())
        .unwrap_or(None);
    parsed.unwrap_or_else(|| {
        eprintln!("{flag}: expected a comma-separated list of numbers");
        std::process::exit(2)
    })
}

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let quick = args.iter().any(|a| a == "--quick");
    let with_dynamic = args.iter().any(|a| a == "--dynamic");
    let scale: u64 = if quick { 10 } else { 1 };
    let ns: Vec<usize> = list(&args, "--n", &[4, 8, 12]);
    let gs: Vec<f64> = list(&args, "--g", &[0.01, 0.1, 1.0]);
    if ns.iter().any(|&n| !(2..=64).contains(&n)) || gs.iter().any(|&g| g.is_nan() || g < 0.0) {
        eprintln!("--n: each N in 2..=64; --g: each g >= 0");
        std::process::exit(2);
    }
    let out = args
        .iter()
        .position(|a| a == "--out")
        .and_then(|i| args.get(i + 1).cloned());
    let default_grid = ns == [4, 8, 12] && gs == [0.01, 0.1, 1.0];
    let path = match (out, quick) {
        (Some(p), _) => p,
        (None, true) => "target/thermal_closures_quick.csv".into(),
        (None, false) if default_grid => "docs/data/thermal_closures.csv".into(),
        (None, false) => {
            eprintln!("--out: needed with a grid other than --n 4,8,12 --g 0.01,0.1,1");
            std::process::exit(2)
        }
    };
    let mut csv = String::from(
        "g,n,band_lo,band_hi,orbits,first_miss,first_err,screened_miss,screened_err,dof",
    );
    csv.push_str(if with_dynamic {
        ",dynamic_miss,dynamic_err\n"
    } else {
        "\n"
    });
    let (extra_head, extra_rule) = if with_dynamic {
        (" dynamic S/S_exact − 1 (%) |", "---|")
    } else {
        ("", "")
    };
    println!(
        "| g | N | band | orbits | exact S (band mean) | first order S/S_exact − 1 (%) | screened (SCSA) S/S_exact − 1 (%) |{extra_head}"
    );
    println!("|---|---|---|---|---|---|---|{extra_rule}");
    let mut costs = Vec::new();
    for &g in &gs {
        for &n in &ns {
            let ms = ModeSet::new(ModeKind::Square, n).unwrap();
            let model = Model::with_noise(g, ms.clone(), Noise::White).unwrap();
            let first = sce_gamma_with(&model, Closure::First).unwrap();
            let t0 = cpu_seconds();
            let screened = sce_gamma_with(&model, Closure::Screened).unwrap();
            let cpu_screened = cpu_seconds() - t0;
            let t0 = cpu_seconds();
            // A closure that does not converge leaves its columns empty; the cell goes on.
            let dynamic = with_dynamic
                .then(|| match sce_gamma_with(&model, Closure::Dynamic) {
                    Ok(d) => Some(d),
                    Err(e) => {
                        eprintln!("g = {g}, N = {n}: dynamic closure: {e}");
                        None
                    }
                })
                .flatten();
            let cpu_dynamic = cpu_seconds() - t0;
            let (eps, steps) = sample_protocol(g, n, scale);
            let cfg = SimConfig {
                g,
                n,
                modes: ModeKind::Square,
                dt: eps,
                steps,
                burn_in: steps / 10,
                runs: 6,
                seed: 20,
                integrator: Integrator::MalaExp,
                linear: false,
                first_run: 0,
                sce_start: true,
                corr_lags: None,
                precision: fvk_sce::langevin::Precision::F64,
                noise: Noise::White,
            };
            let t0 = cpu_seconds();
            let (ck, _) = LangevinSim::new(&cfg, Some(first.clone()))
                .unwrap()
                .run(None, steps, &Quiet, &mut |_| Ok(()))
                .unwrap();
            let cpu_sample = cpu_seconds() - t0;
            let (p, a) = ck
                .runs
                .iter()
                .filter_map(|r| r.mh)
                .fold((0u64, 0u64), |(p, a), c| (p + c.proposed, a + c.accepted));
            let acc = a as f64 / p.max(1) as f64;
            eprintln!("g = {g}, N = {n}: eps = {eps}, {steps} proposals x 6 runs, acceptance {acc:.3}, {cpu_sample:.1} CPU s");
            costs.push((g, n, cpu_sample, cpu_screened, cpu_dynamic, eps, steps, acc));
            let u = units(&ck).unwrap();
            let m = fvk_sce::langevin::stats::moments_of(&u);
            let check = ClosureCheck::new(&u, &ms, g, &first, Some(&screened));
            // The dynamic closure's misses: the check's second closure slot, on the same units.
            let dyn_check = dynamic
                .as_ref()
                .map(|d| ClosureCheck::new(&u, &ms, g, &first, Some(d)));
            let edges: Vec<(f64, f64)> = check.bands.iter().map(|b| (b.n_lo, b.n_hi)).collect();
            for b in &check.bands {
                // The exact S's band mean, for scale.
                let inside: Vec<f64> = m
                    .modes
                    .iter()
                    .zip(&m.s)
                    .filter(|((x, y), _)| {
                        let r = ((x * x + y * y) as f64).sqrt();
                        r >= b.n_lo - 1e-9 && (r < b.n_hi || (b.n_hi == edges.last().unwrap().1))
                    })
                    .map(|(_, s)| *s)
                    .collect();
                let s_mean = inside.iter().sum::<f64>() / inside.len().max(1) as f64;
                let (sc, se) = (b.screened.unwrap(), b.screened_err.unwrap());
                let d = dyn_check.as_ref().map(|c| {
                    let db = c.bands.iter().find(|x| x.n_lo == b.n_lo).unwrap();
                    (db.screened.unwrap(), db.screened_err.unwrap())
                });
                let (d_cell, d_csv) = dynamic_cells(with_dynamic, d, false);
                println!(
                    "| {g} | {n} | {:.2}–{:.2} | {} | {:.3e} | {} ± {} | {} ± {} |{d_cell}",
                    b.n_lo,
                    b.n_hi,
                    b.orbits,
                    s_mean,
                    pct(b.first_order),
                    pct(b.first_order_err).trim_start_matches('+'),
                    pct(sc),
                    pct(se).trim_start_matches('+'),
                );
                csv.push_str(&format!(
                    "{g},{n},{},{},{},{},{},{sc},{se},{}{d_csv}\n",
                    b.n_lo, b.n_hi, b.orbits, b.first_order, b.first_order_err, b.dof
                ));
            }
            if let (Some(f), Some(s)) = (check.first_order_all, check.screened_all) {
                let d = dyn_check.as_ref().and_then(|c| c.screened_all);
                let (d_cell, d_csv) = dynamic_cells(with_dynamic, d, true);
                println!(
                    "| {g} | {n} | **all \\|n\\| ≥ 2** | | | **{} ± {}** | **{} ± {}** |{d_cell}",
                    pct(f.0),
                    pct(f.1).trim_start_matches('+'),
                    pct(s.0),
                    pct(s.1).trim_start_matches('+'),
                );
                csv.push_str(&format!(
                    "{g},{n},2,all,,{},{},{},{},{}{d_csv}\n",
                    f.0, f.1, s.0, s.1, check.dof
                ));
            }
            // After every cell, so a stopped run keeps what it finished.
            fvk_sce::output::write_file(std::path::Path::new(&path), &csv).unwrap();
        }
    }
    println!("\n| g | N | ε | proposals per run | acceptance | sample CPU s (6 runs) | screened solve CPU s |{}",
        if with_dynamic { " dynamic solve CPU s |" } else { "" });
    println!("|---|---|---|---|---|---|---|{extra_rule}");
    for (g, n, a, b, d, eps, steps, acc) in &costs {
        let d_cell = if with_dynamic {
            format!(" {d:.1} |")
        } else {
            String::new()
        };
        println!("| {g} | {n} | {eps} | {steps} | {acc:.3} | {a:.1} | {b:.3} |{d_cell}");
    }
    fvk_sce::output::write_file(std::path::Path::new(&path), &csv).unwrap();
    eprintln!("wrote {path}");
}
