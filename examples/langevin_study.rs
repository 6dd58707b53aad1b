//! Langevin work-precision and the square-versus-disk question, at N = 8 (g = 0.1), where runs
//! are cheap enough for error bars:
//! (1) for Euler and exp at several dt, the mean over modes of S_n(dt)/S_ref − 1 with its
//!     standard error, and the time per unit of simulated time (docs/data/langevin_work_precision.csv);
//! (2) square box against disk: B fitted on each ray of the ensemble, jackknife errors over runs
//!     (docs/data/langevin_square_vs_disk.csv).
//! (3) `-- --bands`: at the paper's size (N = 20, g = 0.1), S_n(dt) of every integrator against a
//!     Richardson reference 2S(Euler, 2.5e-7) − S(Euler, 5e-7), averaged over bands of |n|;
//!     every run starts from the SCE Gaussian (4 runs × 0.1 time units, burn-in 0.02), which
//!     equilibrates the modes with |n| ≳ 6 but not the slow ones below
//!     (docs/data/langevin_bands.csv, about 13 minutes; `-- --bands --g 0` at g = 0).
//! Run: `cargo run --release --example langevin_study` for (1) and (2) (about 15 minutes on 2
//! cores); `-- --square-vs-disk` for part (2) alone (about 4 minutes); `-- --bands` for (3).

use fvk_sce::analysis::simulation::SimResult;
use fvk_sce::langevin::sim::{moments, simulate, Checkpoint, Integrator, Quiet, SimConfig};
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
        corr_lags: None,
        precision: Default::default(),
        noise: Default::default(),
    }
}

/// Run k of a finished ensemble as an ensemble of its own (its statistics alone).
fn single_run(c: &SimConfig, ck: &Checkpoint, k: usize) -> Checkpoint {
    Checkpoint {
        version: fvk_sce::langevin::checkpoint::CHECKPOINT_VERSION,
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
    if std::env::args().any(|a| a == "--bands") {
        bands();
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
    std::fs::create_dir_all("docs/data").unwrap();
    std::fs::create_dir_all("docs/figures").unwrap();
    std::fs::write("docs/data/langevin_work_precision.csv", wp.csv()).unwrap();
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
        let lattice = fvk_sce::analysis::lattice_report::run(
            &fvk_sce::model::Model::of(0.1, modes, 8).unwrap(),
            Default::default(),
        )
        .unwrap();
        // The ensemble's fit per ray with its jackknife errors over the runs.
        let r = SimResult::from_checkpoint(&ck, f64::NAN).unwrap();
        for (j, deg) in fvk_sce::lattice::PAPER_ANGLES.iter().enumerate() {
            let f = r.angles[j].fit.expect("N = 8 has enough points per ray");
            let (bm, be) = (f.b, f.b_err.unwrap_or(f64::NAN));
            let (am, ae) = (f.a, f.a_err.unwrap_or(f64::NAN));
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
    std::fs::write("docs/data/langevin_square_vs_disk.csv", sd.csv()).unwrap();
}

/// Part (3): the step-size bias of S_n at N = 20 by bands of |n|.
fn bands() {
    // `--g G` repeats the study at another coupling (docs/langevin_bands_gG.csv).
    let args: Vec<String> = std::env::args().collect();
    let g: f64 = args
        .iter()
        .position(|a| a == "--g")
        .and_then(|i| args.get(i + 1))
        .map(|v| v.parse().expect("--g must be a number >= 0"))
        .unwrap_or(0.1);
    let run = |integ: Integrator, dt: f64| {
        let c = SimConfig {
            g,
            n: 20,
            modes: ModeKind::Square,
            dt,
            steps: (0.1 / dt).round() as u64,
            burn_in: (0.02 / dt).round() as u64,
            runs: 4,
            seed: 7,
            integrator: integ,
            linear: false,
            first_run: 0,
            sce_start: true,
            corr_lags: None,
            precision: Default::default(),
            noise: Default::default(),
        };
        let t = Instant::now();
        let out = simulate(&c, None, u64::MAX, &Quiet, &mut |_| Ok(()))
            .map(|(ck, _)| moments(&ck).unwrap());
        eprintln!("{integ:?} dt={dt:e}: {:.0} s", t.elapsed().as_secs_f64());
        out
    };
    let fine = run(Integrator::Euler, 2.5e-7).unwrap();
    let half = run(Integrator::Euler, 5e-7).unwrap();
    // Euler's bias is linear in dt: 2S(h) − S(2h) removes it.
    let s0: Vec<f64> = fine
        .s
        .iter()
        .zip(&half.s)
        .map(|(a, b)| 2.0 * a - b)
        .collect();
    let e0: Vec<f64> = fine
        .s_err
        .iter()
        .zip(&half.s_err)
        .map(|(a, b)| (4.0 * a * a + b * b).sqrt())
        .collect();
    let edges = [6.0, 10.0, 15.0, 20.0, 25.0, 29.0];
    let mut header = vec!["integrator".to_string(), "dt".to_string()];
    for w in edges.windows(2) {
        header.push(format!("bias_n{}-{}", w[0], w[1]));
        header.push(format!("err_n{}-{}", w[0], w[1]));
    }
    let mut t = Table::new(header);
    let cases = [
        (Integrator::Euler, 2.5e-7),
        (Integrator::Euler, 5e-7),
        (Integrator::Euler, 1e-6),
        (Integrator::Euler, 2e-6),
        (Integrator::Euler, 3e-6),
        (Integrator::Exp, 5e-7),
        (Integrator::Exp, 1e-6),
        (Integrator::Exp, 2e-6),
        (Integrator::Exp, 2.5e-6),
        (Integrator::Exp, 3e-6),
        (Integrator::Exp, 4e-6),
        (Integrator::Lm, 1e-6),
        (Integrator::Lm, 2e-6),
        (Integrator::Lm, 2.5e-6),
        (Integrator::Lm, 3e-6),
        (Integrator::ExpLm, 2e-6),
        (Integrator::ExpLm, 3e-6),
        (Integrator::ExpLm, 4e-6),
        (Integrator::ExpLm, 4.5e-6),
    ];
    let mut exp_runs = Vec::new();
    let mut rows: Vec<(String, String, fvk_sce::langevin::sim::Moments)> = Vec::new();
    for (integ, dt) in cases {
        let reused = [(2.5e-7, &fine), (5e-7, &half)]
            .into_iter()
            .find(|(d, _)| integ == Integrator::Euler && *d == dt);
        let m = match reused {
            Some((_, m)) => m.clone(),
            None => match run(integ, dt) {
                Ok(m) => m,
                Err(e) => {
                    eprintln!("{integ:?} dt={dt:e}: {e}");
                    continue;
                }
            },
        };
        if integ == Integrator::Exp && (dt == 5e-7 || dt == 1e-6) {
            exp_runs.push(m.clone());
        }
        rows.push((format!("{integ:?}"), format!("{dt:e}"), m));
    }
    // A second route to the dt → 0 limit, from exp alone: how far it is from Euler's measures
    // the reference's own uncertainty.
    if let [a, b] = exp_runs.as_slice() {
        let mut m = a.clone();
        for j in 0..m.s.len() {
            m.s[j] = 2.0 * a.s[j] - b.s[j];
            m.s_err[j] = (4.0 * a.s_err[j].powi(2) + b.s_err[j].powi(2)).sqrt();
        }
        rows.push(("Exp-Richardson".into(), "2S(5e-7)-S(1e-6)".into(), m));
    }
    for (name, dt, m) in rows {
        let mut row = vec![name, dt];
        for w in edges.windows(2) {
            // Inverse-variance weighted mean of S/S0 − 1 over the orbits of the band: S is
            // orbit-averaged, so each orbit enters once (through its canonical member).
            let (mut sw, mut swx) = (0.0, 0.0);
            for (j, &(x, y)) in m.modes.iter().enumerate() {
                let k = ((x * x + y * y) as f64).sqrt();
                let canonical = fvk_sce::langevin::sim::orbit(x, y)[0] == (x, y);
                if canonical && k > w[0] && k <= w[1] {
                    let rel = m.s[j] / s0[j] - 1.0;
                    let e2 = (m.s_err[j] / s0[j]).powi(2) + (e0[j] / s0[j]).powi(2);
                    sw += 1.0 / e2;
                    swx += rel / e2;
                }
            }
            row.push(format!("{:+.4}", swx / sw));
            row.push(format!("{:.4}", sw.sqrt().recip()));
        }
        t.push(row);
    }
    print!("{}", t.render());
    std::fs::create_dir_all("docs/data").unwrap();
    std::fs::create_dir_all("docs/figures").unwrap();
    let file = if g == 0.1 {
        "docs/data/langevin_bands.csv".to_string()
    } else {
        format!("docs/data/langevin_bands_g{g}.csv")
    };
    std::fs::write(&file, t.csv()).unwrap();
    eprintln!("wrote {file}");
}
