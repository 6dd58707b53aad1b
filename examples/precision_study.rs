//! Should the cubic term run in f32? S_n band by band and the decay rates of C_n(t), f32 against
//! f64, at the paper's size: N = 20, g = 0.1, square box, exp-lm at dt = 4e-6 (the integrator
//! and step of docs/benchmarks.md's work-precision bands), every run from the SCE Gaussian.
//!
//! Four ensembles of 8 runs × 1 time unit after a 0.1 burn-in, with correlations: f64 and f32 on
//! the same seed (paired: the difference is what rounding does to one trajectory family), f32 on
//! an independent seed, and f64 on that independent seed as the control (how far two f64
//! ensembles lie apart by chance). For each band of |n| the excess S/S_SCE − 1 (inverse-variance
//! mean over the band's orbits) of each ensemble, and each comparison's difference in units of
//! its combined standard error; for C_n(t), Γ_half of the ray modes likewise.
//!
//! Run: `cargo run --release --example precision_study` (about 7 minutes on 2 cores); writes
//! docs/data/langevin_precision.csv and prints the table.

use fvk_sce::analysis::dynamics::correlations;
use fvk_sce::analysis::validity::{bands, Prediction};
use fvk_sce::langevin::stats::units;
use fvk_sce::langevin::{Integrator, LangevinSim, Precision, Quiet, SimConfig};
use fvk_sce::modes::{ModeKind, ModeSet};
use fvk_sce::output::table::Table;
use std::time::Instant;

const DT: f64 = 4e-6;

fn config(seed: u64, precision: Precision) -> SimConfig {
    SimConfig {
        g: 0.1,
        n: 20,
        modes: ModeKind::Square,
        dt: DT,
        steps: (1.1 / DT).round() as u64,
        burn_in: (0.1 / DT).round() as u64,
        runs: 8,
        seed,
        integrator: Integrator::ExpLm,
        linear: false,
        first_run: 0,
        sce_start: true,
        corr_lags: Some(16),
        precision,
        noise: Default::default(),
    }
}

/// One ensemble's band excesses (value, error) and Γ_half of the ray modes ((kx, ky), value,
/// error).
struct Ensemble {
    bands: Vec<(f64, f64, f64, f64)>,
    rates: Vec<([i64; 2], f64, f64)>,
    seconds: f64,
}

fn run(c: &SimConfig, ms: &ModeSet, sce: &[f64]) -> Ensemble {
    let t = Instant::now();
    let (ck, _) = LangevinSim::new(c, Some(sce.to_vec()))
        .and_then(|sim| sim.run(None, u64::MAX, &Quiet, &mut |_| Ok(())))
        .expect("the configuration is stable (exp-lm is stable below ~5e-6 at N = 20)");
    let seconds = t.elapsed().as_secs_f64();
    let u = units(&ck).expect("finished runs");
    let model = c.model().expect("a valid model");
    let (b, _) = bands(&u, &Prediction::from_gamma(&model, &u.modes, sce), ms);
    let corr = correlations(&ck, sce).expect("the runs measured correlations");
    let rates = corr
        .modes
        .iter()
        .filter_map(|r| Some((r.n, r.gamma_half?, r.gamma_half_err?)))
        .collect();
    eprintln!("seed {} {}: {:.0} s", c.seed, c.precision.name(), seconds);
    Ensemble {
        bands: b
            .iter()
            .map(|b| (b.n_lo, b.n_hi, b.excess, b.excess_err))
            .collect(),
        rates,
        seconds,
    }
}

/// (a − b)/√(σa² + σb²).
fn z(a: (f64, f64), b: (f64, f64)) -> f64 {
    (a.0 - b.0) / (a.1 * a.1 + b.1 * b.1).sqrt()
}

fn main() {
    let ms = ModeSet::new(ModeKind::Square, 20).expect("N = 20 is valid");
    let sce = fvk_sce::lattice::sce_gamma(&fvk_sce::model::Model::new(0.1, ms.clone()).unwrap())
        .expect("the lattice SCE converges at g = 0.1");
    let f64a = run(&config(7, Precision::F64), &ms, &sce);
    let f32a = run(&config(7, Precision::F32), &ms, &sce);
    let f32b = run(&config(8, Precision::F32), &ms, &sce);
    let f64b = run(&config(8, Precision::F64), &ms, &sce);

    let mut t = Table::new([
        "what",
        "f64 (seed 7)",
        "f32 (seed 7)",
        "f32 (seed 8)",
        "f64 (seed 8)",
        "z f32-f64 same seed",
        "z f32(8)-f64(7)",
        "z f64(8)-f64(7) control",
    ]);
    let pct = |v: (f64, f64)| format!("{:+.2} ± {:.2} %", 100.0 * v.0, 100.0 * v.1);
    let mut worst = [0.0f64; 3];
    for k in 0..f64a.bands.len() {
        let get = |e: &Ensemble| (e.bands[k].2, e.bands[k].3);
        let (a, b, c, d) = (get(&f64a), get(&f32a), get(&f32b), get(&f64b));
        let zs = [z(b, a), z(c, a), z(d, a)];
        for (w, x) in worst.iter_mut().zip(zs) {
            *w = w.max(x.abs());
        }
        t.push(vec![
            format!(
                "S/S_SCE - 1, |n| {:.1}-{:.1}",
                f64a.bands[k].0,
                f64a.bands[k].1.min(28.3)
            ),
            pct(a),
            pct(b),
            pct(c),
            pct(d),
            format!("{:+.2}", zs[0]),
            format!("{:+.2}", zs[1]),
            format!("{:+.2}", zs[2]),
        ]);
    }
    let mut worst_rate = [0.0f64; 3];
    for (j, &(n, g, e)) in f64a.rates.iter().enumerate() {
        let find = |x: &Ensemble| x.rates.iter().find(|r| r.0 == n).map(|r| (r.1, r.2));
        let (Some(b), Some(c), Some(d)) = (find(&f32a), find(&f32b), find(&f64b)) else {
            continue;
        };
        let a = (g, e);
        let zs = [z(b, a), z(c, a), z(d, a)];
        for (w, x) in worst_rate.iter_mut().zip(zs) {
            *w = w.max(x.abs());
        }
        // Every fourth ray mode in the table; all of them in the worst-z line.
        if j % 4 == 0 {
            let r = |v: (f64, f64)| format!("{:.4e} ± {:.1e}", v.0, v.1);
            t.push(vec![
                format!("Gamma_half ({}, {})", n[0], n[1]),
                r(a),
                r(b),
                r(c),
                r(d),
                format!("{:+.2}", zs[0]),
                format!("{:+.2}", zs[1]),
                format!("{:+.2}", zs[2]),
            ]);
        }
    }
    let w = |v: [f64; 3]| v.map(|x| format!("{x:.2}"));
    let [b0, b1, b2] = w(worst);
    t.push(vec![
        "worst |z| over bands".into(),
        String::new(),
        String::new(),
        String::new(),
        String::new(),
        b0,
        b1,
        b2,
    ]);
    let [r0, r1, r2] = w(worst_rate);
    t.push(vec![
        format!("worst |z| over {} ray modes' Gamma_half", f64a.rates.len()),
        String::new(),
        String::new(),
        String::new(),
        String::new(),
        r0,
        r1,
        r2,
    ]);
    t.push(vec![
        "wall time, 8 runs on 2 cores".into(),
        format!("{:.0} s", f64a.seconds),
        format!("{:.0} s", f32a.seconds),
        format!("{:.0} s", f32b.seconds),
        format!("{:.0} s", f64b.seconds),
        String::new(),
        String::new(),
        String::new(),
    ]);
    std::fs::write("docs/data/langevin_precision.csv", t.csv()).expect("docs/ is writable");
    println!("{}", t.render());
}
