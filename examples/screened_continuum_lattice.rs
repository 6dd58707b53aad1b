//! The screened continuum against the disk lattice's screened SCE, of which it is the limit:
//! the largest relative difference of Γ_n and n_max⁴ Γ(|n|/n_max) over the modes with
//! |n|/n_max in [1/8, 3/4], at g = 0 and 0.1, for the half-widths N given (default 64 128 256).
//!
//! Run: `cargo run --release --example screened_continuum_lattice -- 64 128 256`

use fvk_sce::continuum::screened::{ScreenedGamma, ScreenedProblem};
use fvk_sce::lattice::{solve_with, Closure};
use fvk_sce::model::{Model, Noise};
use fvk_sce::modes::{ModeKind, ModeSet};
use fvk_sce::observe::Quiet;

fn main() {
    let ns: Vec<usize> = std::env::args()
        .skip(1)
        .map(|s| s.parse().expect("N"))
        .collect();
    let ns = if ns.is_empty() {
        vec![64, 128, 256]
    } else {
        ns
    };
    println!(
        "{:>5} {:>5} {:>12} {:>10} {:>9}",
        "g", "N", "max rel", "at |n|/N", "lattice s"
    );
    for g in [0.0, 0.1] {
        let cont =
            ScreenedGamma::solve(ScreenedProblem::new(g, Noise::Conserved)).expect("continuum");
        for &n in &ns {
            let model = Model::with_noise(
                g,
                ModeSet::new(ModeKind::Disk, n).unwrap(),
                Noise::Conserved,
            )
            .unwrap();
            let t = std::time::Instant::now();
            let sol = solve_with(
                &model,
                Closure::Screened,
                Default::default(),
                std::time::Instant::now(),
                &Quiet,
            )
            .expect("lattice");
            let secs = t.elapsed().as_secs_f64();
            let nm = model.modes.n_max();
            let (mut worst, mut at) = (0.0f64, 0.0);
            for (x, y) in model.modes.modes() {
                let r = ((x * x + y * y) as f64).sqrt() / nm;
                if !(0.125..=0.75).contains(&r) {
                    continue;
                }
                let lat = sol.gamma[model.modes.index(x, y)];
                let c = nm.powi(4) * cont.gamma(r);
                let e = (lat / c - 1.0).abs();
                if e > worst {
                    worst = e;
                    at = r;
                }
            }
            println!("{g:>5} {n:>5} {worst:>12.3e} {at:>10.4} {secs:>9.1}");
        }
    }
}
