//! The white-noise continuum (src/continuum/white.rs, docs/theory.md): the angular integral it
//! rests on, the scale-free exact solution, the boundary condition, the integral equation
//! itself by quadrature (an independent route: nothing of the ODE or the tables is used), the
//! two regimes, and the white lattice along rays.

use fvk_sce::continuum::white::{
    angular_integral, growth_constant, universal_exponent, WhiteGamma, G_STAR, Q3_AMPLITUDE,
};
use fvk_sce::lattice::{fft::FftOperator, solve, LatticeProblem};
use fvk_sce::model::{Model, Noise};
use fvk_sce::modes::{ModeKind, ModeSet};
use std::f64::consts::PI;

/// Gauss–Legendre nodes and weights on [−1, 1] (Newton on P_n from the Chebyshev guesses).
fn gauss_legendre(n: usize) -> Vec<(f64, f64)> {
    (0..n)
        .map(|i| {
            let mut x = (PI * (i as f64 + 0.75) / (n as f64 + 0.5)).cos();
            let mut dp = 0.0;
            for _ in 0..100 {
                let (mut p0, mut p1) = (1.0, x);
                for k in 2..=n {
                    let p2 = ((2 * k - 1) as f64 * x * p1 - (k - 1) as f64 * p0) / k as f64;
                    p0 = p1;
                    p1 = p2;
                }
                dp = n as f64 * (x * p1 - p0) / (x * x - 1.0);
                let dx = p1 / dp;
                x -= dx;
                if dx.abs() < 1e-16 {
                    break;
                }
            }
            (x, 2.0 / ((1.0 - x * x) * dp * dp))
        })
        .collect()
}

/// ∫_a^b f by composite Gauss–Legendre (`panels` × 16 points).
fn integrate(f: &dyn Fn(f64) -> f64, a: f64, b: f64, panels: usize) -> f64 {
    let gl = gauss_legendre(16);
    let h = (b - a) / panels as f64;
    (0..panels)
        .map(|p| {
            let mid = a + (p as f64 + 0.5) * h;
            gl.iter()
                .map(|&(x, w)| w * f(mid + 0.5 * h * x))
                .sum::<f64>()
                * 0.5
                * h
        })
        .sum()
}

/// The right-hand side of the white integral equation, g q⁴ + (3π/8)[∫₀^q k⁵/Γ + q⁴∫_q^Λ k/Γ],
/// by quadrature in u = ln k (both integrands are smooth there; the first decays like e^{3u}).
fn rhs(w: &WhiteGamma, q: f64) -> f64 {
    let lq = q.ln();
    let inner = integrate(
        &|u: f64| (6.0 * u).exp() / w.gamma(u.exp()),
        lq - 16.0,
        lq,
        64,
    );
    let outer = if q < w.cutoff {
        integrate(
            &|u: f64| (2.0 * u).exp() / w.gamma(u.exp()),
            lq,
            w.cutoff.ln(),
            64,
        )
    } else {
        0.0
    };
    w.g * q.powi(4) + 3.0 * PI / 8.0 * (inner + q.powi(4) * outer)
}

#[test]
fn the_angular_integral_is_three_pi_over_four_min_to_the_fourth() {
    for (q, k) in [(0.3, 0.7), (2.0, 1.1), (1.0, 1.0), (5.0, 0.2), (0.9, 1.0)] {
        let exact = 0.75 * PI * f64::min(q, k).powi(4);
        let num = angular_integral(q, k, 20_000);
        assert!(
            (num / exact - 1.0).abs() < 1e-12,
            "({q}, {k}): {num} vs {exact}"
        );
    }
}

#[test]
fn at_g_lambda_equal_g_star_the_solution_is_the_scale_free_a_q_cubed() {
    // Γ = A q³ solves the integral equation when gΛ = 3π/(8A) = (3/4)√(π/2) (docs/theory.md).
    assert!((G_STAR - 3.0 * PI / (8.0 * Q3_AMPLITUDE)).abs() < 1e-15);
    assert!((Q3_AMPLITUDE * Q3_AMPLITUDE - PI / 2.0).abs() < 1e-15);
    for cutoff in [1.0, 8.0, 100.0] {
        let w = WhiteGamma::new(G_STAR / cutoff, cutoff);
        for x in [1e-3, 0.1, 0.5, 1.0] {
            let q = x * cutoff;
            assert!((w.gamma(q) / (Q3_AMPLITUDE * q.powi(3)) - 1.0).abs() < 1e-14);
        }
        // And the quadrature of the integral equation agrees (the route the test below uses).
        let q = 0.3 * cutoff;
        assert!((rhs(&w, q) / w.gamma(q) - 1.0).abs() < 1e-12);
    }
}

#[test]
fn the_boundary_condition_holds_for_every_coupling() {
    for cutoff in [8.0, 64.0] {
        for g in [0.0, 1e-4, 1e-3, 0.01, 0.05, 0.2, 1.0, 10.0, 1e3, 1e8] {
            let w = WhiteGamma::new(g, cutoff);
            let want = 4.0 * g * cutoff.powi(3);
            let scale = 3.0 * Q3_AMPLITUDE * cutoff * cutoff;
            let got = w.dgamma(cutoff);
            assert!(
                (got - want).abs() <= 1e-12 * want.max(scale),
                "g {g}, Λ {cutoff}: Γ′(Λ) = {got}, want {want}"
            );
        }
    }
}

#[test]
fn the_solution_satisfies_the_integral_equation_by_quadrature() {
    let cutoff = 10.0;
    for big_g in [0.0, 0.1, 0.5, G_STAR * 1.01, 2.0, 30.0, 1e4] {
        let w = WhiteGamma::new(big_g / cutoff, cutoff);
        for x in [1e-3, 0.01, 0.1, 0.5, 0.9, 1.0] {
            let q = x * cutoff;
            let (lhs, r) = (w.gamma(q), rhs(&w, q));
            assert!(
                (r / lhs - 1.0).abs() < 1e-9,
                "gΛ {big_g}, q/Λ {x}: Γ {lhs}, rhs {r}"
            );
        }
    }
}

#[test]
fn the_regimes_nonlinear_q_cubed_at_small_q_linear_g_q4_at_large_g_q() {
    // Every solution starts as A q³ (z = 3, ζ = 1/2 at first order).
    for g in [0.0, 0.01, 1.0, 100.0] {
        let w = WhiteGamma::new(g, 50.0);
        let q = 1e-7;
        assert!((w.w_of(q) - 1.0).abs() < 1e-6, "g {g}: W = {}", w.w_of(q));
        assert!((w.exponent(q) - 3.0).abs() < 1e-6);
    }
    // Deep in the linear regime Γ → g q⁴ with the correction A q³ ... of relative size 1/(gq).
    let w = WhiteGamma::new(1e3, 50.0);
    for q in [1.0, 10.0, 50.0] {
        let rel = w.gamma(q) / (1e3 * q.powi(4)) - 1.0;
        assert!(
            rel > 0.0 && rel < 2.0 * Q3_AMPLITUDE / (1e3 * q),
            "q {q}: {rel}"
        );
    }
    // The universal crossover: z depends on g q alone once gΛ ≫ G*, from 3 to 4.
    assert!((universal_exponent(1e-4) - 3.0).abs() < 1e-4);
    assert!((universal_exponent(1e4) - 4.0).abs() < 1e-3);
    let (g, cutoff) = (1e3, 1e4);
    let w = WhiteGamma::new(g, cutoff);
    for gq in [0.1, 1.0, 10.0] {
        let z = w.exponent(gq / g);
        assert!((z - universal_exponent(gq)).abs() < 1e-6, "g q {gq}: {z}");
    }
    // Below G* the curve bends down near the cut-off (z < 3 there), above it bends up.
    assert!(WhiteGamma::new(0.0, 10.0).exponent(10.0) < 3.0);
    assert!(WhiteGamma::new(1.0, 10.0).exponent(10.0) > 3.0);
    assert!(growth_constant() > 1.0 && growth_constant() < 2.0);
}

/// Γ_n/Γ_continuum − 1 along the 0° ray of the white disk of half-width `n`, at |n| = 1 … N.
fn ray_miss(g: f64, n: usize) -> Vec<f64> {
    let model =
        Model::with_noise(g, ModeSet::new(ModeKind::Disk, n).unwrap(), Noise::White).unwrap();
    let mut op = FftOperator::new(&model);
    let sol = solve::solve(
        &model,
        &mut op,
        solve::LatticeParams::default(),
        std::time::Instant::now(),
    )
    .unwrap();
    let cont = LatticeProblem::continuum_gamma(&model);
    (1..=n)
        .map(|k| {
            let i = model.modes.index(k as i64, 0);
            sol.gamma[i] / cont[i] - 1.0
        })
        .collect()
}

#[test]
fn the_white_lattice_follows_the_white_continuum_along_the_ray() {
    // Measured (N = 16, 64, 256; g = 0.001, 0.1): the bulk agrees to 1e-4, |n| = 2–4 to
    // 0.3 %, and |n| = 1 sits 15 % low whatever N: the sum over the lattice differs from the
    // integral where the kernel varies on the lattice's own scale, and that does not shrink
    // with N at fixed |n|. Near the cut-off the miss shrinks with N.
    for g in [0.01, 0.1, 1.0] {
        let (small, large) = (ray_miss(g, 16), ray_miss(g, 64));
        for m in [&small, &large] {
            let bulk = m[7..m.len() / 2].iter().fold(0.0f64, |a, x| a.max(x.abs()));
            assert!(bulk < 1e-3, "g {g}, N {}: bulk {bulk}", m.len());
            assert!(
                m[1].abs() < 5e-3 && m[2].abs() < 5e-3,
                "g {g}: {:?}",
                &m[..3]
            );
        }
        assert!(
            small[0] < -0.1 && small[0] > -0.2,
            "g {g}: |n| = 1 {}",
            small[0]
        );
        assert!(
            (small[0] - large[0]).abs() < 5e-3,
            "g {g}: |n| = 1 moved with N"
        );
        let edge = |m: &[f64]| m[m.len() - 1].abs();
        assert!(
            edge(&large) <= edge(&small) + 1e-4,
            "g {g}: edge grew with N"
        );
    }
}
