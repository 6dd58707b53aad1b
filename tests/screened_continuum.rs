//! The screened continuum (docs/theory.md, "The screened continuum") against independent
//! routes: with the screening off, the first order's exact solutions (THEORY.md §3, §10); the
//! disk lattice's screened SCE, of which it is the limit (conserved noise: Γ_n ≈ n_max⁴ Γ(|n|/n_max);
//! white noise: Γ_n ≈ n_max³ Γ(|n|/n_max) at coupling g·n_max, the self-similarity's failure);
//! the small-q law derived in docs/theory.md; the SCSA's closed-form exponent
//! η(d_c) = 4/(d_c + √(16 − 2d_c + d_c²)) (Le Doussal & Radzihovsky, PRL 69, 1209 (1992)).
//! Heavy checks (N = 256) are `#[ignore]`d: `cargo test --release --test screened_continuum --
//! --ignored`.

use fvk_sce::continuum::screened::{ScreenedGamma, ScreenedProblem};
use fvk_sce::continuum::{log_grid, ExactGamma, WhiteGamma};
use fvk_sce::lattice::{solve_with_components, Closure};
use fvk_sce::model::{Model, Noise};
use fvk_sce::modes::{ModeKind, ModeSet};
use fvk_sce::observe::Quiet;
use std::f64::consts::PI;

fn solve(g: f64, noise: Noise, dc: f64) -> ScreenedGamma {
    let mut p = ScreenedProblem::new(g, noise);
    p.components = dc;
    ScreenedGamma::solve(p).unwrap()
}

fn closed_form_eta(dc: f64) -> f64 {
    4.0 / (dc + (16.0 - 2.0 * dc + dc * dc).sqrt())
}

#[test]
fn with_the_screening_off_it_is_the_exact_first_order() {
    for g in [0.0, 0.3] {
        let mut p = ScreenedProblem::new(g, Noise::Conserved);
        p.screening = 0.0;
        let s = ScreenedGamma::solve(p).unwrap();
        let ex = ExactGamma::new(g, 1.0);
        let worst = log_grid(1e-6, 1.0, 60)
            .into_iter()
            .map(|q| (s.u(q) / ex.u(q) - 1.0).abs())
            .fold(0.0, f64::max);
        // The grid's interpolation and quadrature error (h⁶, 16 points per e-fold).
        assert!(worst < 5e-5, "g = {g}: {worst:e}");
    }
    let mut p = ScreenedProblem::new(1.0, Noise::White);
    p.screening = 0.0;
    let s = ScreenedGamma::solve(p).unwrap();
    let w = WhiteGamma::new(1.0, 1.0);
    for q in log_grid(1e-6, 1.0, 60) {
        let e = (s.gamma(q) / w.gamma(q) - 1.0).abs();
        assert!(e < 5e-5, "white, q = {q}: {e:e}");
    }
}

/// max |Γ_n / (scale · Γ(|n|/n_max)) − 1| over the disk modes with |n|/n_max in [1/8, 3/4].
fn lattice_gap(cont: &ScreenedGamma, g: f64, n: usize, noise: Noise) -> f64 {
    let model = Model::with_noise(g, ModeSet::new(ModeKind::Disk, n).unwrap(), noise).unwrap();
    let sol = solve_with_components(
        &model,
        Closure::Screened,
        Default::default(),
        cont.problem.components,
        std::time::Instant::now(),
        &Quiet,
    )
    .unwrap();
    let nm = model.modes.n_max();
    let scale = match noise {
        Noise::Conserved => nm.powi(4),
        Noise::White => nm.powi(3),
    };
    let mut worst: f64 = 0.0;
    for (x, y) in model.modes.modes() {
        let r = ((x * x + y * y) as f64).sqrt() / nm;
        if (0.125..=0.75).contains(&r) {
            let lat = sol.gamma[model.modes.index(x, y)];
            worst = worst.max((lat / (scale * cont.gamma(r)) - 1.0).abs());
        }
    }
    worst
}

#[test]
fn the_disk_lattice_converges_to_the_conserved_continuum() {
    for g in [0.0, 0.1] {
        let cont = solve(g, Noise::Conserved, 1.0);
        let (e16, e32) = (
            lattice_gap(&cont, g, 16, Noise::Conserved),
            lattice_gap(&cont, g, 32, Noise::Conserved),
        );
        // The lattice's discretisation error falls with N (faster than 1/N) toward the
        // continuum; at N = 32 it is already below 1 %.
        assert!(e32 < 0.6 * e16, "g = {g}: {e16:e} -> {e32:e}");
        assert!(e32 < 1e-2, "g = {g}: {e32:e}");
    }
}

#[test]
fn the_lattice_with_two_components_converges_to_the_continuum_with_two() {
    // The lattice's d_c scales its pair-summed Π; the continuum's its integral: two routes.
    let cont = solve(0.1, Noise::Conserved, 2.0);
    let (e16, e32) = (
        lattice_gap(&cont, 0.1, 16, Noise::Conserved),
        lattice_gap(&cont, 0.1, 32, Noise::Conserved),
    );
    assert!(e32 < 0.6 * e16 && e32 < 1e-2, "{e16:e} -> {e32:e}");
    // And d_c moves Γ by more than that gap: the check sees the factor.
    let one = solve(0.1, Noise::Conserved, 1.0);
    assert!((cont.gamma(0.25) / one.gamma(0.25) - 1.0).abs() > 10.0 * e32);
}

#[test]
fn the_white_lattice_converges_at_fixed_g_times_n_max() {
    // Only gΛ enters: the lattice at N with g = G/N is the continuum at coupling G.
    let big_g = 2.0;
    let cont = solve(big_g, Noise::White, 1.0);
    let e = |n: usize| lattice_gap(&cont, big_g / n as f64, n, Noise::White);
    let (e12, e24) = (e(12), e(24));
    assert!(e24 < 0.6 * e12, "{e12:e} -> {e24:e}");
    assert!(e24 < 2e-2, "{e24:e}");
}

#[test]
#[ignore = "N = 256 screened lattices, minutes"]
fn the_target_at_n_256_is_met() {
    for g in [0.0, 0.1] {
        let cont = solve(g, Noise::Conserved, 1.0);
        let e = lattice_gap(&cont, g, 256, Noise::Conserved);
        assert!(e < 5e-3, "g = {g}: {e:e}");
    }
}

#[test]
fn white_noise_gives_the_scsa_exponent_for_every_component_count() {
    // g = 0, d_c = 1: the published η = 0.821; d_c ≤ 6 at g = 0 (beyond it the amplitude
    // collapses) and every d_c ≤ 9 at gΛ = 0.1.
    let cases: Vec<(f64, f64)> = [1.0, 3.0, 6.0]
        .iter()
        .map(|&d| (0.0, d))
        .chain((1..=9).map(|d| (0.1, d as f64)))
        .collect();
    for (g, dc) in cases {
        let s = solve(g, Noise::White, dc);
        let eta = 4.0 - s.exponent(1e-5);
        assert!(
            (eta - closed_form_eta(dc)).abs() < 0.005,
            "g = {g}, d_c = {dc}: η = {eta}, closed form {}",
            closed_form_eta(dc)
        );
        if (dc - 1.0).abs() < 0.5 {
            assert!((eta - 0.821).abs() < 0.005, "{eta}");
        }
    }
}

/// d P/d L at m (L = ln 1/m), by a centred difference of the interpolated table.
fn dp_dl(s: &ScreenedGamma, m: f64) -> f64 {
    let d: f64 = 0.05;
    (s.screening(m * (-d).exp()) - s.screening(m * d.exp())) / (2.0 * d)
}

#[test]
fn the_small_q_law_holds_in_the_numerics() {
    // Small q reduces the equations to u′ = (3π/8)/(u(1 + P)), P′ = (3π/16) d_c/u² in
    // L = ln(1/q) (docs/theory.md), up to terms O(1/L) from the region m ~ q.
    for dc in [1.0, 2.0] {
        let s = solve(0.0, Noise::Conserved, dc);
        for q in [1e-6, 1e-5, 1e-4] {
            let (u, p) = (s.u(q), s.screening(q));
            let du = u * (4.0 - s.exponent(q));
            let big_l = (1.0 / q).ln();
            let r1 = du * u * (1.0 + p) / (3.0 * PI / 8.0);
            let r2 = dp_dl(&s, q) * u * u / (3.0 * PI * dc / 16.0);
            // Measured: 1.0–1.5 % (r1) and 0.3–0.7 % (r2), falling with L.
            assert!(
                (r1 - 1.0).abs() < 0.5 / big_l,
                "d_c {dc}, q {q:e}: u-law {r1}"
            );
            assert!(
                (r2 - 1.0).abs() < 0.5 / big_l,
                "d_c {dc}, q {q:e}: P-law {r2}"
            );
        }
        // The reduced system from the numerics' (u, P) at q = 1e-6 out to L = 1e20 (RK4 in
        // ln L): its local exponent d ln u/d ln L tends to 2/(4 + d_c), approached like 1/P.
        let (mut u, mut p) = (s.u(1e-6), s.screening(1e-6));
        let f = |tau: f64, u: f64, p: f64| {
            let l = tau.exp();
            (
                l * 3.0 * PI / 8.0 / (u * (1.0 + p)),
                l * 3.0 * PI * dc / 16.0 / (u * u),
            )
        };
        let (mut tau, end, h) = ((1e6f64).ln().ln(), (1e20f64).ln(), 1e-3);
        while tau < end {
            let k1 = f(tau, u, p);
            let k2 = f(tau + h / 2.0, u + h / 2.0 * k1.0, p + h / 2.0 * k1.1);
            let k3 = f(tau + h / 2.0, u + h / 2.0 * k2.0, p + h / 2.0 * k2.1);
            let k4 = f(tau + h, u + h * k3.0, p + h * k3.1);
            u += h / 6.0 * (k1.0 + 2.0 * k2.0 + 2.0 * k3.0 + k4.0);
            p += h / 6.0 * (k1.1 + 2.0 * k2.1 + 2.0 * k3.1 + k4.1);
            tau += h;
        }
        let slope = f(tau, u, p).0 / u;
        let beta = 2.0 / (4.0 + dc);
        println!("d_c {dc}: slope {slope} beta {beta} P {p}");
        assert!(
            (slope - beta).abs() < 1e-3,
            "d_c {dc}: {slope} against {beta}"
        );
    }
}
