//! Langevin work-precision and the square-versus-disk question, at N = 8 (g = 0.1), where runs
//! are cheap enough for error bars:
//! (1) for Euler and exp at several dt, the mean over modes of S_n(dt)/S_ref − 1 with its
//!     standard error, and the time per unit of simulated time (docs/langevin_work_precision.csv);
//! (2) square box against disk: B fitted on each ray per run, mean ± standard error over runs
//!     (docs/langevin_square_vs_disk.csv).
//! Run: `cargo run --release --example langevin_study` (about 15 minutes on 2 cores);
//! `-- --square-vs-disk` for part (2) alone (about 4 minutes).

use fvk_sce::langevin::sim::{
    moments, simulate, Checkpoint, Integrator, Quiet, SimConfig, SimResult,
};
use fvk_sce::modes::ModeKind;
use fvk_sce::output::table::Table;
use std::time::Instant;

fn config(modes: ModeKind, dt: f64, t_total: f64, runs: usize, integ: Integrator) -> SimConfig {
    let steps = (t_total / dt).round() as u64;
    SimConfig {
        g: 0.1,
        n: 8,
        modes,
        dt,
        steps,
        burn_in: (2.0 / dt).round() as u64,
        runs,
        seed: 20261212,
        integrator: integ,
        linear: false,
        first_run: 0,
        sce_start: false,
    }
}

/// Run k of a finished ensemble as an ensemble of its own (its statistics alone).
fn single_run(c: &SimConfig, ck: &Checkpoint, k: usize) -> Checkpoint {
    Checkpoint {
        version: 1,
        config: SimConfig {
            runs: 1,
            ..c.clone()
        },
        runs: vec![ck.runs[k].clone()],
    }
}

fn main() {
    if std::env::args().any(|a| a == "--square-vs-disk") {
        square_vs_disk();
        return;
    }
    // Reference: exp with a small step.
    let t_total = 40.0;
    let runs = 8;
    let t0 = Instant::now();
    let (ref_ck, _) = simulate(
        &config(ModeKind::Square, 2e-5, t_total, runs, Integrator::Exp),
        None,
        u64::MAX,
        &Quiet,
        &mut |_| Ok(()),
    )
    .unwrap();
    let reference = moments(&ref_ck).unwrap();
    eprintln!("reference done in {:.0} s", t0.elapsed().as_secs_f64());
    let mut wp = Table::new([
        "integrator",
        "dt",
        "mean_rel_bias",
        "std_err",
        "seconds_per_time_unit",
        "status",
    ]);
    for integ in [Integrator::Euler, Integrator::Exp] {
        for dt in [4e-5, 8e-5, 1.6e-4, 3.2e-4, 6.4e-4, 1.28e-3] {
            let c = config(ModeKind::Square, dt, t_total, runs, integ);
            let t = Instant::now();
            match simulate(&c, None, u64::MAX, &Quiet, &mut |_| Ok(())) {
                Ok((ck, _)) => {
                    let secs = t.elapsed().as_secs_f64();
                    // Bias per run of the mode-averaged ratio, then mean ± standard error over runs.
                    let per_run: Vec<f64> = (0..runs)
                        .map(|k| {
                            let one = single_run(&c, &ck, k);
                            let m = moments(&one).unwrap();
                            m.s.iter()
                                .zip(&reference.s)
                                .map(|(a, b)| a / b - 1.0)
                                .sum::<f64>()
                                / m.s.len() as f64
                        })
                        .collect();
                    let mean = per_run.iter().sum::<f64>() / runs as f64;
                    let var = per_run.iter().map(|x| (x - mean).powi(2)).sum::<f64>()
                        / (runs as f64 - 1.0);
                    wp.push([
                        format!("{integ:?}"),
                        format!("{dt:e}"),
                        format!("{mean:.4e}"),
                        format!("{:.1e}", (var / runs as f64).sqrt()),
                        format!("{:.3e}", secs / t_total * 2.0 / runs as f64),
                        "ok".into(),
                    ]);
                }
                Err(e) => wp.push([
                    format!("{integ:?}"),
                    format!("{dt:e}"),
                    "-".into(),
                    "-".into(),
                    "-".into(),
                    format!("{e}").chars().take(60).collect(),
                ]),
            }
            eprintln!("{integ:?} dt={dt:e} done");
        }
    }
    print!("{}", wp.render());
    std::fs::create_dir_all("docs").unwrap();
    std::fs::write("docs/langevin_work_precision.csv", wp.csv()).unwrap();
    square_vs_disk();
}

fn square_vs_disk() {
    let mut sd = Table::new([
        "modes",
        "degrees",
        "B_mean",
        "B_stderr",
        "A_mean",
        "A_stderr",
        "B_sce_lattice",
    ]);
    for modes in [ModeKind::Square, ModeKind::Disk] {
        // Euler at 4e-5: stable at N = 8 and within ~0.1 % of the dt → 0 limit (part 1).
        let c = config(modes, 4e-5, 20.0, 10, Integrator::Euler);
        let (ck, _) = simulate(&c, None, u64::MAX, &Quiet, &mut |_| Ok(())).unwrap();
        let lattice = fvk_sce::lattice::run(0.1, modes, 8, Default::default()).unwrap();
        let fits: Vec<SimResult> = (0..c.runs)
            .map(|k| {
                let one = single_run(&c, &ck, k);
                SimResult::from_checkpoint(&one, f64::NAN).unwrap()
            })
            .collect();
        for (j, deg) in fvk_sce::lattice::PAPER_ANGLES.iter().enumerate() {
            let bs: Vec<f64> = fits
                .iter()
                .filter_map(|r| r.angles[j].fit.map(|f| f.b))
                .collect();
            let as_: Vec<f64> = fits
                .iter()
                .filter_map(|r| r.angles[j].fit.map(|f| f.a))
                .collect();
            let stat = |v: &[f64]| {
                let m = v.iter().sum::<f64>() / v.len() as f64;
                let var = v.iter().map(|x| (x - m).powi(2)).sum::<f64>() / (v.len() as f64 - 1.0);
                (m, (var / v.len() as f64).sqrt())
            };
            let (bm, be) = stat(&bs);
            let (am, ae) = stat(&as_);
            let bl = lattice.angles[j].fit.map_or(f64::NAN, |f| f.b);
            sd.push([
                format!("{modes:?}"),
                format!("{deg}"),
                format!("{bm:.4}"),
                format!("{be:.4}"),
                format!("{am:.4}"),
                format!("{ae:.4}"),
                format!("{bl:.4}"),
            ]);
        }
        eprintln!("{modes:?} done");
    }
    print!("{}", sd.render());
    std::fs::write("docs/langevin_square_vs_disk.csv", sd.csv()).unwrap();
}
