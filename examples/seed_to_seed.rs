//! Seed against seed: at the sizes the findings use, K independent seeds of one
//! configuration; for every band of |n| and every fitted A, B, the quoted error (rms over the
//! seeds) against the observed scatter of the value between the seeds, and the same for the
//! band errors of the older estimator (an inverse-variance mean over the band's orbits, the orbits
//! taken as independent), recomputed here from the same runs.
//!
//! ```sh
//! cargo run --release --example seed_to_seed            # N = 12 validity cell, 6 seeds (~4 min)
//! cargo run --release --example seed_to_seed -- --n20   # the paper's protocol, 4 seeds (~8 min)
//! ```
//!
//! Writes docs/data/seed_to_seed_n12.csv or docs/data/seed_to_seed_n20.csv and prints a Markdown table.

use fvk_sce::analysis::simulation::SimResult;
use fvk_sce::langevin::stats::{moments_of, units};
use fvk_sce::langevin::{orbit, Integrator, LangevinSim, Quiet, SimConfig};
use fvk_sce::model::Model;
use fvk_sce::modes::ModeKind;
use fvk_sce::validity::{plan_cell, ValidityParams};
use std::fmt::Write;

/// The older band excess: inverse-variance mean over the band's orbits.
fn old_bands(r: &SimResult, ck: &fvk_sce::langevin::Checkpoint, sce: &[f64]) -> Vec<(f64, f64)> {
    let u = units(ck).unwrap();
    let m = moments_of(&u);
    let model = ck.config.model().unwrap();
    let ms = &model.modes;
    r.bands
        .iter()
        .map(|b| {
            let (mut sw, mut swx) = (0.0, 0.0);
            for (j, &(x, y)) in m.modes.iter().enumerate() {
                if orbit(x, y)[0] != (x, y) {
                    continue;
                }
                let n2 = (x * x + y * y) as f64;
                let nn = n2.sqrt();
                let last = (b.n_hi - ms.n_max()).abs() < 1e-9;
                if nn < b.n_lo - 1e-9 || (nn >= b.n_hi && !last) {
                    continue;
                }
                let s_sce = model.noise.s_of_gamma(n2, sce[ms.index(x, y)]);
                let (e, s) = (m.s[j] / s_sce - 1.0, m.s_err[j] / s_sce);
                sw += 1.0 / (s * s);
                swx += e / (s * s);
            }
            (swx / sw, sw.sqrt().recip())
        })
        .collect()
}

fn sd(x: &[f64]) -> f64 {
    let k = x.len() as f64;
    let m = x.iter().sum::<f64>() / k;
    (x.iter().map(|v| (v - m).powi(2)).sum::<f64>() / (k - 1.0)).sqrt()
}

fn rms(x: &[f64]) -> f64 {
    (x.iter().map(|v| v * v).sum::<f64>() / x.len() as f64).sqrt()
}

fn main() {
    let n20 = std::env::args().any(|a| a == "--n20");
    let theory = fvk_sce::theory::Theory::new().unwrap();
    let (base, seeds, tag) = if n20 {
        // The paper's protocol with exp-lm (README): 10 runs, 250,000 steps of 4e-6, the default
        // burn-in (20/Γ₁, capped at half the run).
        let model = Model::of(0.1, ModeKind::Square, 20).unwrap();
        let sce = fvk_sce::lattice::sce_gamma(&model).unwrap();
        let burn = fvk_sce::langevin::burn_in_for(sce[model.modes.index(1, 0)], 4e-6, 250_000);
        let c = SimConfig {
            g: 0.1,
            n: 20,
            modes: ModeKind::Square,
            dt: 4e-6,
            steps: 250_000,
            burn_in: burn,
            runs: 10,
            seed: 1,
            integrator: Integrator::ExpLm,
            linear: false,
            first_run: 0,
            sce_start: false,
            corr_lags: None,
            precision: fvk_sce::langevin::config::DEFAULT_PRECISION,
            noise: Default::default(),
        };
        (c, 4u64, "n20")
    } else {
        // The validity map's cell (g = 0.1, N = 12, square) as the sweep plans it.
        let model = Model::of(0.1, ModeKind::Square, 12).unwrap();
        let sce = fvk_sce::lattice::sce_gamma(&model).unwrap();
        let c = plan_cell(0.1, 12, ModeKind::Square, &sce, &ValidityParams::default());
        (c, 6u64, "n12")
    };
    let sce = fvk_sce::lattice::sce_gamma(&base.model().unwrap()).unwrap();
    let mut results = Vec::new();
    let mut old = Vec::new();
    for seed in 1..=seeds {
        let mut c = base.clone();
        c.seed = seed;
        let t = std::time::Instant::now();
        let (ck, rate) = LangevinSim::new(&c, Some(sce.clone()))
            .and_then(|s| s.run(None, u64::MAX, &Quiet, &mut |_| Ok(())))
            .expect("a stable configuration");
        let r = SimResult::from_parts(&ck, rate, &sce, theory.fit_start(c.g)).unwrap();
        eprintln!(
            "seed {seed}: {:.0} s, stationarity z {:?}",
            t.elapsed().as_secs_f64(),
            r.stationarity_z
        );
        old.push(old_bands(&r, &ck, &sce));
        results.push(r);
    }
    let mut csv = String::from(
        "statistic,mean,observed_sd,quoted_err_rms,ratio,old_quoted_err_rms,old_ratio,dof,seeds\n",
    );
    let mut md = String::from(
        "| statistic | mean over seeds | observed sd between seeds | quoted error (rms) | observed / quoted | old estimator: quoted error | old: its sd between seeds / its quoted error |\n|---|---|---|---|---|---|---|\n",
    );
    let dof = results[0].dof;
    let mut row =
        |name: String, v: Vec<f64>, e: Vec<f64>, old: Option<(Vec<f64>, Vec<f64>)>, pct: bool| {
            let k = if pct { 100.0 } else { 1.0 };
            let (m, s, q) = (v.iter().sum::<f64>() / v.len() as f64, sd(&v), rms(&e));
            let (oq, ors) = match &old {
                Some((ov, oe)) => (rms(oe), sd(ov) / rms(oe)),
                None => (f64::NAN, f64::NAN),
            };
            writeln!(csv, "{name},{m},{s},{q},{},{oq},{ors},{dof},{seeds}", s / q).unwrap();
            let unit = if pct { " %" } else { "" };
            let old_cols = if old.is_some() {
                format!("{:.3}{unit} | {:.1}", k * oq, ors)
            } else {
                "– | –".into()
            };
            writeln!(
                md,
                "| {name} | {:+.3}{unit} | {:.3}{unit} | {:.3}{unit} | {:.2} | {old_cols} |",
                k * m,
                k * s,
                k * q,
                s / q
            )
            .unwrap();
        };
    for (b, band) in results[0].bands.iter().enumerate() {
        row(
            format!("band {:.1}-{:.1}", band.n_lo, band.n_hi),
            results.iter().map(|r| r.bands[b].excess).collect(),
            results.iter().map(|r| r.bands[b].excess_err).collect(),
            Some((
                old.iter().map(|o| o[b].0).collect(),
                old.iter().map(|o| o[b].1).collect(),
            )),
            true,
        );
    }
    for (k, ray) in results[0].angles.iter().enumerate() {
        let fits: Vec<_> = results.iter().map(|r| r.angles[k].fit.unwrap()).collect();
        row(
            format!("A {} deg", ray.degrees),
            fits.iter().map(|f| f.a).collect(),
            fits.iter().map(|f| f.a_err.unwrap_or(f64::NAN)).collect(),
            None,
            false,
        );
        row(
            format!("B {} deg", ray.degrees),
            fits.iter().map(|f| f.b).collect(),
            fits.iter().map(|f| f.b_err.unwrap_or(f64::NAN)).collect(),
            None,
            false,
        );
    }
    println!(
        "N = {}, g = {}, {} seeds × {} runs (dof {dof}), dt {:e}, {} steps ({} burn-in)\n",
        base.n, base.g, seeds, base.runs, base.dt, base.steps, base.burn_in
    );
    print!("{md}");
    std::fs::write(format!("docs/data/seed_to_seed_{tag}.csv"), csv).unwrap();
}
