//! Work-precision of the screened continuum solver: grid points per e-fold (and the
//! iteration's tolerance) against the largest relative change of Γ on [1e-6, 1] from the
//! finest grid (40 per e-fold, tol 1e-12), conserved noise at g = 0.1 and white at gΛ = 0.1.
//!
//! Run: `cargo run --release --example screened_continuum_precision`

use fvk_sce::continuum::log_grid;
use fvk_sce::continuum::screened::{ScreenedGamma, ScreenedProblem};
use fvk_sce::model::Noise;

fn solve(noise: Noise, per_efold: usize, tol: f64) -> (ScreenedGamma, f64) {
    let mut p = ScreenedProblem::new(0.1, noise);
    p.per_efold = per_efold;
    p.tol = tol;
    let t = std::time::Instant::now();
    let s = ScreenedGamma::solve(p).expect("solve");
    (s, t.elapsed().as_secs_f64())
}

fn main() {
    println!(
        "{:>9} {:>9} {:>8} {:>7} {:>9} {:>11}",
        "noise", "per e-fold", "tol", "sweeps", "seconds", "max rel"
    );
    for noise in [Noise::Conserved, Noise::White] {
        let (best, _) = solve(noise, 40, 1e-12);
        for (pe, tol) in [
            (8, 1e-10),
            (12, 1e-10),
            (16, 1e-6),
            (16, 1e-8),
            (16, 1e-10),
            (24, 1e-10),
            (32, 1e-10),
        ] {
            let (s, secs) = solve(noise, pe, tol);
            let worst = log_grid(1e-6, 1.0, 200)
                .into_iter()
                .map(|q| (s.gamma(q) / best.gamma(q) - 1.0).abs())
                .fold(0.0, f64::max);
            println!(
                "{:>9} {pe:>9} {tol:>8.0e} {:>7} {secs:>9.2} {worst:>11.2e}",
                noise.name(),
                s.sweeps
            );
        }
    }
}
