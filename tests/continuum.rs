//! The continuum solvers against independent routes: 40-digit mpmath values of the closed form,
//! the ODE itself by finite differences, the integral equation by quadrature, the two shooting
//! solvers against the exact solution and each other, self-similarity in Λ, and stress cases.

// Reference values are quoted with all the digits mpmath gave.
#![allow(clippy::excessive_precision)]

use fvk_sce::ab::Branch;
use fvk_sce::continuum::residual::relative_residual;
use fvk_sce::continuum::shooting::{shoot_log, shoot_q, ShootingParams, MIN_TOL};
use fvk_sce::continuum::{log_grid, Comparison, ContinuumParams, ExactGamma, Methods};
use std::f64::consts::PI;

fn rel(x: f64, y: f64) -> f64 {
    ((x - y) / y).abs()
}

#[test]
fn closed_form_matches_40_digit_values() {
    // mpmath at 40 digits: z from ln erfc(z) = ln erfc(4g/√(3π)) + 4 ln q by findroot,
    // u = (√3/4)/(e^{z²} erfc z), Γ′/q³ = √(3π) z (docs/benchmarks.md, "Continuum accuracy").
    let cases = [
        (0.0, 0.5, 1.2222769851618071159, 4.0436253485159150988),
        (0.1, 0.001, 3.9546871762739071555, 15.526083206267437129),
        (0.9, 1e-80, 20.825629256415371108, 83.245985750456548303),
        (1e6, 0.5, 1000000.0000011111191, 4000000.0000032663791),
        (20.0, 1e-300, 45.030131850207382876, 180.09436877819269968),
        (1e3, 0.9, 1000.0004186489902046, 4000.0004964995559085),
        (
            1e-12,
            0.999,
            0.43474364463974929699,
            0.010866528256642820229,
        ),
    ];
    for (g, q, u, d) in cases {
        let ex = ExactGamma::new(g, 1.0);
        assert!(
            rel(ex.u(q), u) < 1e-14,
            "u at g = {g}, q = {q}: {} vs {u}",
            ex.u(q)
        );
        let dq = (3.0 * PI).sqrt() * ex.z(q);
        assert!(rel(dq, d) < 1e-14, "Γ′/q³ at g = {g}, q = {q}: {dq} vs {d}");
        if q > 1e-70 {
            let g_val = ex.gamma(q);
            assert!(rel(g_val, q.powi(4) * u) < 1e-14);
        } else {
            assert!(ex.gamma(q) == 0.0 || ex.gamma(q).is_finite());
            assert!((ex.ln_gamma(q) - (4.0 * q.ln() + u.ln())).abs() < 1e-12);
        }
    }
}

#[test]
fn boundary_conditions_and_limits() {
    for g in [0.0, 1e-12, 0.1, 0.9, 10.0, 1e3, 1e6] {
        let ex = ExactGamma::new(g, 1.0);
        // eq:large q BC: Γ′(Λ) = 4g/Λ.
        assert!(
            (ex.dgamma(1.0) - 4.0 * g).abs() <= 1e-15 * (1.0 + 4.0 * g),
            "g = {g}"
        );
        // eq:small q BC: Γ → 0.
        assert!(ex.gamma(1e-100) == 0.0 || ex.gamma(1e-100) < 1e-300);
        assert!(ex.gamma(1e-20) < 1e-70 * (1.0 + g));
    }
    // THEORY.md §3: Γ(1) = √3/4 at g = 0; Γ → g q⁴ as g → ∞.
    assert!(rel(ExactGamma::new(0.0, 1.0).gamma(1.0), 3f64.sqrt() / 4.0) < 1e-16);
    let big = ExactGamma::new(1e6, 1.0);
    for q in [1.0, 0.5, 1e-3] {
        assert!(rel(big.gamma(q), 1e6 * q.powi(4)) < 1e-5);
    }
}

#[test]
fn closed_form_solves_the_ode() {
    // Γ″ = 3Γ′/q − (3π/2) q⁶/Γ, with Γ″ from central differences of the analytic Γ′.
    for g in [0.0, 0.1, 0.9, 5.0] {
        let ex = ExactGamma::new(g, 1.0);
        // Central differences with one Richardson step: error O(h⁴).
        let diff = |f: &dyn Fn(f64) -> f64, q: f64| {
            let h = 1e-3 * q;
            let d = |h: f64| (f(q + h) - f(q - h)) / (2.0 * h);
            (4.0 * d(h / 2.0) - d(h)) / 3.0
        };
        for q in [0.05, 0.2, 0.5, 0.8, 0.99] {
            let d2 = diff(&|x| ex.dgamma(x), q);
            let rhs = 3.0 * ex.dgamma(q) / q - 1.5 * PI * q.powi(6) / ex.gamma(q);
            assert!(
                (d2 - rhs).abs() < 1e-9 * rhs.abs().max(d2.abs()),
                "g={g} q={q}: {d2} vs {rhs}"
            );
            // Γ′ is the derivative of Γ.
            let d1 = diff(&|x| ex.gamma(x), q);
            assert!(
                rel(d1, ex.dgamma(q)) < 1e-9,
                "g={g} q={q}: {d1} vs {}",
                ex.dgamma(q)
            );
        }
    }
}

#[test]
fn closed_form_solves_the_integral_equation() {
    for g in [0.0, 0.1, 0.9, 10.0] {
        let ex = ExactGamma::new(g, 1.0);
        let u = |k: f64| ex.u(k);
        for q in [1e-6, 1e-3, 0.1, 0.5, 0.9, 1.0] {
            let r = relative_residual(&u, g, q);
            assert!(r.abs() < 1e-12, "g = {g}, q = {q}: residual {r:e}");
        }
    }
}

#[test]
fn the_integral_equation_residual_detects_a_wrong_solution() {
    // The two-point form is not a solution: its residual must be visibly nonzero.
    let branch = Branch::new().unwrap();
    let ab = branch.solve(0.1).unwrap();
    let u = |k: f64| fvk_sce::continuum::two_point_u(ab.a, ab.b, k);
    let r = relative_residual(&u, 0.1, 0.5);
    assert!(r.abs() > 1e-4, "{r}");
}

fn max_err(s: &fvk_sce::continuum::shooting::ShootingSolution, ex: &ExactGamma) -> f64 {
    s.q.iter()
        .zip(&s.u)
        .filter(|(_, u)| u.is_finite())
        .map(|(&q, &u)| rel(u, ex.u(q)))
        .fold(0.0, f64::max)
}

#[test]
fn stable_shooting_reaches_1e_12_and_holds_1e_11_down_to_1e_300() {
    for g in [0.0, 1e-12, 0.1, 0.9, 1e3, 1e6] {
        let p = ContinuumParams::new(g, 1.0).unwrap();
        let ex = ExactGamma::new(g, 1.0);
        for q_min in [1e-6, 1e-300] {
            let qs = log_grid(q_min, 1.0, 60);
            let prm = ShootingParams {
                tol: 1e-12,
                ..Default::default()
            };
            let s = shoot_log(p, &qs, prm).unwrap();
            // Over t = ln q ∈ [−13.8, 0] the error is ~tol; over [−703, 0] rounding accumulated in
            // ~700 steps per shot leaves ~1e-11 (docs/benchmarks.md).
            let bound = if q_min > 1e-10 { 2e-12 } else { 3e-11 };
            let e = max_err(&s, &ex);
            assert!(e < bound, "g = {g}, q_min = {q_min}: max error {e:e}");
            assert!(rel(s.gamma_at_cutoff, ex.gamma_at_cutoff()) < bound);
        }
    }
}

#[test]
fn papers_shooting_finds_gamma_at_the_cutoff() {
    for g in [0.0, 1e-12, 0.1, 0.9, 1e3, 1e6] {
        let p = ContinuumParams::new(g, 1.0).unwrap();
        let ex = ExactGamma::new(g, 1.0);
        let qs = log_grid(0.1, 1.0, 20);
        let prm = ShootingParams {
            tol: 1e-10,
            ..Default::default()
        };
        let s = shoot_q(p, &qs, prm).unwrap();
        let e = rel(s.gamma_at_cutoff, ex.gamma_at_cutoff());
        assert!(e < 1e-8, "g = {g}: Γ(Λ) error {e:e}");
        // Downward from Λ the profile is good while (q/Λ)⁴ is large against the error in γ.
        for (&q, &u) in s.q.iter().zip(&s.u) {
            if q >= 0.3 {
                assert!(rel(u, ex.u(q)) < 1e-6, "g = {g}, q = {q}");
            }
        }
    }
}

#[test]
fn shooting_respects_self_similarity_in_the_cutoff() {
    // Γ_Λ(q) = Γ_1(q/Λ): shoot-q integrates eq:ODE with Λ⁻⁸ and Γ′(Λ) = 4g/Λ as written.
    for lam in [0.25, 3.0] {
        for g in [0.0, 0.5] {
            let p = ContinuumParams::new(g, lam).unwrap();
            let ex1 = ExactGamma::new(g, 1.0);
            let qs: Vec<f64> = log_grid(0.3, 1.0, 10).iter().map(|x| x * lam).collect();
            let prm = ShootingParams {
                tol: 1e-12,
                ..Default::default()
            };
            let s = shoot_q(p, &qs, prm).unwrap();
            assert!(
                rel(s.gamma_at_cutoff, ex1.gamma(1.0)) < 1e-9,
                "Λ = {lam}, g = {g}"
            );
            for (i, &q) in qs.iter().enumerate() {
                assert!(
                    rel(s.gamma(i, lam), ex1.gamma(q / lam)) < 1e-6,
                    "Λ = {lam} q = {q}"
                );
            }
            let l = shoot_log(p, &qs, prm).unwrap();
            for (i, &q) in qs.iter().enumerate() {
                assert!(rel(l.gamma(i, lam), ex1.gamma(q / lam)) < 1e-10);
            }
            // And the exact solution with Λ is the Λ = 1 one rescaled.
            let exl = ExactGamma::new(g, lam);
            assert!(rel(exl.gamma(0.5 * lam), ex1.gamma(0.5)) < 1e-15);
            assert!(rel(exl.dgamma(0.5 * lam), ex1.dgamma(0.5) / lam) < 1e-15);
        }
    }
}

#[test]
fn a_tolerance_below_double_precision_is_refused_with_the_range() {
    let p = ContinuumParams::new(0.1, 1.0).unwrap();
    let qs = log_grid(1e-3, 1.0, 10);
    let prm = ShootingParams {
        tol: MIN_TOL / 100.0,
        ..Default::default()
    };
    for r in [shoot_log(p, &qs, prm), shoot_q(p, &qs, prm)] {
        let e = r.unwrap_err();
        assert_eq!(e.exit_code(), 2);
        assert_eq!(
            e.to_string(),
            "invalid tol = 1e-16: must satisfy 1e-14 <= tol < 1"
        );
    }
    // The smallest accepted tolerance is reached.
    let prm = ShootingParams {
        tol: MIN_TOL,
        ..Default::default()
    };
    assert!(shoot_log(p, &qs, prm).is_ok() && shoot_q(p, &qs, prm).is_ok());
}

#[test]
fn an_impossible_bracket_is_an_error_listing_the_values_tried() {
    // g = 1e300 overflows the starting guess from "A alone": no sign change can be found.
    let p = ContinuumParams::new(1e300, 1.0).unwrap();
    let qs = log_grid(1e-3, 1.0, 10);
    let e = shoot_q(p, &qs, ShootingParams::default()).unwrap_err();
    assert!(e.to_string().contains("tried"), "{e}");
}

#[test]
fn bad_parameters_are_refused() {
    for (g, lam) in [
        (-0.1, 1.0),
        (f64::NAN, 1.0),
        (f64::INFINITY, 1.0),
        (0.1, 0.0),
        (0.1, -1.0),
    ] {
        let e = ContinuumParams::new(g, lam).unwrap_err();
        assert_eq!(e.exit_code(), 2);
    }
    let branch = Branch::new().unwrap();
    let p = ContinuumParams::new(0.1, 1.0).unwrap();
    let m = Methods {
        shoot_q: false,
        shoot_log: false,
    };
    for (q_min, n) in [(0.0, 10), (1.0, 10), (2.0, 10), (-1e-3, 10), (1e-3, 1)] {
        let e =
            Comparison::compute(p, q_min, n, m, ShootingParams::default(), 4, &branch).unwrap_err();
        assert_eq!(e.exit_code(), 2, "q_min = {q_min}, n = {n}");
    }
}

#[test]
fn small_q_form_improves_toward_q_0_and_with_growing_g() {
    // eq:Gamma small q expnsn holds as q → 0 with corrections O(ln ln(1/q)/ln(1/q)).
    let ex = ExactGamma::new(0.1, 1.0);
    let a = fvk_sce::ab::a_alone(0.1);
    let err = |q: f64| rel(fvk_sce::continuum::two_point_u(a, 0.0, q), ex.u(q));
    assert!(err(1e-300) < err(1e-30) && err(1e-30) < err(1e-6));
    // The paper: "as g grows ... eq:Gamma small q expnsn with eq:A alone becomes an increasingly
    // good approximation".
    let branch = Branch::new().unwrap();
    let worst = |g: f64| {
        let p = ContinuumParams::new(g, 1.0).unwrap();
        let m = Methods {
            shoot_q: false,
            shoot_log: false,
        };
        Comparison::compute(p, 1e-6, 100, m, ShootingParams::default(), 4, &branch)
            .unwrap()
            .max_rel_err
            .small_q
    };
    assert!(worst(10.0) < worst(0.9) && worst(0.9) < worst(0.1));
}

#[test]
fn the_exact_solution_survives_a_coupling_whose_square_overflows() {
    // z1 = 4g/sqrt(3 pi) squared overflows above g ~ 1.03e154; there Gamma = g x^4 to rounding.
    for g in [1e160, 1e300] {
        let ex = ExactGamma::new(g, 1.0);
        for q in [1e-6, 1e-3, 0.5, 1.0] {
            let want = g * q * q * q * q;
            assert!(
                rel(ex.gamma(q), want) < 1e-12,
                "g = {g}, q = {q}: {}",
                ex.gamma(q)
            );
        }
    }
}

#[test]
fn a_failing_shooting_solver_is_recorded_and_the_others_compared() {
    use fvk_sce::continuum::OnFailure;
    let branch = Branch::new().unwrap();
    let p = ContinuumParams::new(1e300, 1.0).unwrap();
    let m = Methods {
        shoot_q: true,
        shoot_log: true,
    };
    let c = Comparison::compute_with(
        p,
        1e-6,
        5,
        m,
        ShootingParams::default(),
        4,
        &branch,
        OnFailure::Record,
    )
    .unwrap();
    let names: Vec<&str> = c.failed.iter().map(|f| f.method).collect();
    assert_eq!(names, ["shoot-q", "shoot-log"]);
    assert!(c.failed.iter().all(|f| f.why.contains("no sign change")));
    assert!(c
        .points
        .iter()
        .all(|r| r.exact.is_finite() && r.routes.shoot_q.is_none()));
    assert!(Comparison::compute(p, 1e-6, 5, m, ShootingParams::default(), 4, &branch).is_err());
}
