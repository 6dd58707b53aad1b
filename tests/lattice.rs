//! The lattice solver against independent routes: the O(N⁴) direct sum, the lattice symmetries
//! (which the solver does not impose), the continuum on the disk, the linear limit, and the fit
//! on synthetic data with known (A, B).

use fvk_sce::fit::fit_s_form;
use fvk_sce::lattice::fft::FftOperator;
use fvk_sce::lattice::naive::NaiveOperator;
use fvk_sce::lattice::solve::{solve, Iteration, LatticeParams};
use fvk_sce::lattice::{LatticeProblem, Operator};

/// The lattice command's report for (g, mode set, N): the model validated, then solved.
fn run(
    g: f64,
    kind: ModeKind,
    n: usize,
    p: LatticeParams,
) -> fvk_sce::Result<fvk_sce::analysis::lattice_report::LatticeReport> {
    fvk_sce::analysis::lattice_report::run(&fvk_sce::model::Model::of(g, kind, n)?, p)
}
use fvk_sce::modes::{ModeKind, ModeSet};
use fvk_sce::Error;
use std::time::Instant;

/// A fixed-seed LCG: reproducible pseudo-random numbers in [0, 1).
struct Lcg(u64);
impl Lcg {
    fn next(&mut self) -> f64 {
        self.0 = self
            .0
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        (self.0 >> 11) as f64 / (1u64 << 53) as f64
    }
}

#[test]
fn fft_operator_equals_the_direct_sum() {
    let mut rng = Lcg(20261212);
    for kind in [ModeKind::Square, ModeKind::Disk] {
        for n in 1..=7 {
            let p = LatticeProblem::new(0.37, ModeSet::new(kind, n).unwrap()).unwrap();
            let ms = &p.modes;
            let mut gamma = vec![0.0; ms.side() * ms.side()];
            for (x, y) in ms.modes() {
                gamma[ms.index(x, y)] = 0.1 + 10.0 * rng.next();
            }
            let (mut a, mut b) = (vec![0.0; gamma.len()], vec![0.0; gamma.len()]);
            NaiveOperator::new(&p).apply(&gamma, &mut a);
            FftOperator::new(&p).apply(&gamma, &mut b);
            for (x, y) in ms.modes() {
                let i = ms.index(x, y);
                assert!(
                    ((a[i] - b[i]) / a[i]).abs() < 1e-13,
                    "{kind:?} N={n} ({x},{y}): {} vs {}",
                    a[i],
                    b[i]
                );
            }
        }
    }
}

fn solved(g: f64, kind: ModeKind, n: usize, iteration: Iteration) -> (LatticeProblem, Vec<f64>) {
    let p = LatticeProblem::new(g, ModeSet::new(kind, n).unwrap()).unwrap();
    let mut op = FftOperator::new(&p);
    let prm = LatticeParams {
        iteration,
        ..Default::default()
    };
    let s = solve(&p, &mut op, prm, Instant::now()).unwrap();
    assert!(s.residual <= 1e-12);
    (p, s.gamma)
}

#[test]
fn solution_satisfies_the_equation_by_the_direct_sum() {
    for kind in [ModeKind::Square, ModeKind::Disk] {
        let (p, gamma) = solved(0.1, kind, 6, Iteration::Anderson);
        let mut t = vec![0.0; gamma.len()];
        NaiveOperator::new(&p).apply(&gamma, &mut t);
        for (x, y) in p.modes.modes() {
            let i = p.modes.index(x, y);
            assert!((t[i] / gamma[i] - 1.0).abs() < 1e-11, "{kind:?} ({x},{y})");
        }
    }
}

#[test]
fn solution_has_the_lattice_symmetries() {
    // Inversion n → −n, the 90° rotation and the reflection y → −y of both mode sets.
    for kind in [ModeKind::Square, ModeKind::Disk] {
        let (p, gamma) = solved(0.1, kind, 12, Iteration::Anderson);
        let ms = &p.modes;
        let at = |x: i64, y: i64| gamma[ms.index(x, y)];
        for (x, y) in ms.modes() {
            let g0 = at(x, y);
            for (u, v) in [(-x, -y), (-y, x), (x, -y), (y, x)] {
                assert!(
                    (at(u, v) / g0 - 1.0).abs() < 1e-12,
                    "{kind:?} ({x},{y}) vs ({u},{v})"
                );
            }
        }
    }
}

#[test]
fn baseline_and_anderson_agree() {
    let (_, a) = solved(0.3, ModeKind::Square, 10, Iteration::Anderson);
    let (_, b) = solved(0.3, ModeKind::Square, 10, Iteration::Baseline);
    for (x, y) in a.iter().zip(&b) {
        if *x > 0.0 {
            assert!((x / y - 1.0).abs() < 1e-11);
        }
    }
}

#[test]
fn the_disk_lattice_approaches_the_continuum_as_n_grows() {
    // THEORY.md §6: Γ_n ≈ n_max⁴ Γ(|n|/n_max) on the disk, the continuum limit's own mode set.
    let dev = |n: usize| {
        run(0.1, ModeKind::Disk, n, LatticeParams::default())
            .unwrap()
            .max_rel_dev_all_modes
    };
    let (d10, d20, d40) = (dev(10), dev(20), dev(40));
    assert!(d40 < d20 && d20 < d10, "{d10} {d20} {d40}");
    assert!(d40 < 0.03, "{d40}");
}

#[test]
fn large_g_is_the_linear_limit_and_g_0_converges() {
    let (p, gamma) = solved(1e6, ModeKind::Square, 5, Iteration::Anderson);
    for (x, y) in p.modes.modes() {
        let n4 = ((x * x + y * y) as f64).powi(2);
        assert!((gamma[p.modes.index(x, y)] / (1e6 * n4) - 1.0).abs() < 1e-4);
    }
    let (p, gamma) = solved(0.0, ModeKind::Square, 5, Iteration::Anderson);
    assert!(p
        .modes
        .modes()
        .iter()
        .all(|&(x, y)| gamma[p.modes.index(x, y)] > 0.0));
    // N = 1, square: 8 modes; the solve must work and keep the symmetry.
    let (p, gamma) = solved(0.1, ModeKind::Square, 1, Iteration::Anderson);
    let a = gamma[p.modes.index(1, 0)];
    assert!((gamma[p.modes.index(0, -1)] / a - 1.0).abs() < 1e-13);
}

#[test]
fn a_tolerance_below_rounding_reports_the_residual_reached() {
    let p = LatticeProblem::new(0.1, ModeSet::new(ModeKind::Square, 8).unwrap()).unwrap();
    let mut op = FftOperator::new(&p);
    let prm = LatticeParams {
        tol: 1e-19,
        to_rounding: false,
        ..Default::default()
    };
    let e = solve(&p, &mut op, prm, Instant::now()).unwrap_err();
    assert!(matches!(e, Error::NotConverged { .. }));
    assert!(e.to_string().contains("residual"), "{e}");
    assert_eq!(e.exit_code(), 1);
}

#[test]
fn too_large_an_n_is_refused_before_allocating() {
    let e = run(0.1, ModeKind::Square, 16000, LatticeParams::default()).unwrap_err();
    assert_eq!(e.exit_code(), 2);
    assert!(e.to_string().contains("GiB"));
    assert!(run(0.1, ModeKind::Square, 0, LatticeParams::default()).is_err());
    assert!(run(-0.1, ModeKind::Square, 4, LatticeParams::default()).is_err());
}

#[test]
fn rays_follow_theory_section_6() {
    let ms = ModeSet::new(ModeKind::Square, 5).unwrap();
    assert_eq!(ms.ray(0.0), (1..=5).map(|k| (k, 0)).collect::<Vec<_>>());
    assert_eq!(ms.ray(45.0), (1..=5).map(|k| (k, k)).collect::<Vec<_>>());
    let r15 = ms.ray(15.0);
    assert_eq!(r15[0], (1, 0));
    assert!(r15.contains(&(4, 1)));
    let disk = ModeSet::new(ModeKind::Disk, 5).unwrap();
    assert!(disk.ray(45.0).iter().all(|&(x, y)| x * x + y * y <= 25));
}

#[test]
fn the_fit_recovers_known_a_and_b() {
    let (a, b, nm) = (0.21, -0.31, 30.0);
    let n: Vec<f64> = (1..=25).map(|k| k as f64).collect();
    let s: Vec<f64> = n
        .iter()
        .map(|&m| {
            let x = m / nm;
            1.0 / (m * m * (3.0 * std::f64::consts::PI * (a - f64::ln(x))).sqrt() * (1.0 + b * x))
        })
        .collect();
    let f = fit_s_form(&n, &s, nm, 0.1, -0.2).unwrap();
    assert!((f.a - a).abs() < 1e-7 && (f.b - b).abs() < 1e-7, "{f:?}");
    assert!(f.rms < 1e-8);
}

#[test]
fn a_coupling_beyond_the_representable_range_is_refused_with_the_range() {
    let ms = ModeSet::new(ModeKind::Square, 10).unwrap();
    let e = LatticeProblem::new(1e300, ms.clone()).unwrap_err();
    assert_eq!(e.exit_code(), 2);
    assert!(e.to_string().contains("1e150"), "{e}");
    // The largest accepted g solves.
    let r = run(
        fvk_sce::lattice::G_MAX,
        ModeKind::Square,
        10,
        LatticeParams::default(),
    )
    .unwrap();
    assert!(r.residual <= 1e-12);
}

/// Largest |a/b − 1| over the modes of `p`.
fn worst(p: &LatticeProblem, a: &[f64], b: &[f64]) -> f64 {
    p.modes
        .modes()
        .iter()
        .map(|&(x, y)| {
            let i = p.modes.index(x, y);
            (a[i] / b[i] - 1.0).abs()
        })
        .fold(0.0, f64::max)
}

#[test]
fn the_operators_rounding_estimate_bounds_their_error_against_the_direct_sums() {
    use fvk_sce::lattice::screened::ScreenedOperator;
    use fvk_sce::lattice::screened_naive::NaiveScreenedOperator;
    use fvk_sce::lattice::{solve_with, Closure};
    use fvk_sce::model::{Model, Noise};
    // White noise at g = 0 is the hard case (Γ ~ |n|³ against the |n|⁴ of each harmonic term);
    // conserved noise the easy one. The estimate must cover the error and not exceed it by
    // more than a modest factor, or the floor it sets would be meaningless.
    for (noise, n) in [
        (Noise::White, 16),
        (Noise::White, 24),
        (Noise::Conserved, 24),
    ] {
        let m = Model::with_noise(0.0, ModeSet::new(ModeKind::Square, n).unwrap(), noise).unwrap();
        for closure in [Closure::First, Closure::Screened] {
            let prm = LatticeParams {
                tol: 1e-10,
                ..Default::default()
            };
            let gamma = solve_with(&m, closure, prm, Instant::now(), &fvk_sce::observe::Quiet)
                .unwrap()
                .gamma;
            let (mut fast, mut direct) = (vec![0.0; gamma.len()], vec![0.0; gamma.len()]);
            let estimate = match closure {
                Closure::First => {
                    let mut op = FftOperator::new(&m);
                    op.apply(&gamma, &mut fast);
                    NaiveOperator::new(&m).apply(&gamma, &mut direct);
                    op.rounding()
                }
                Closure::Screened => {
                    let mut op = ScreenedOperator::new(&m);
                    op.apply(&gamma, &mut fast);
                    NaiveScreenedOperator::new(&m).apply(&gamma, &mut direct);
                    op.rounding()
                }
                Closure::Dynamic => unreachable!("only the operator closures are looped over"),
            };
            let err = worst(&m, &fast, &direct);
            assert!(
                err <= estimate && estimate <= 30.0 * err.max(1e-15),
                "{noise:?} N = {n} {closure:?}: error {err:.2e}, estimate {estimate:.2e}"
            );
        }
    }
}

#[test]
fn a_default_solve_stops_at_the_rounding_where_it_exceeds_the_tolerance() {
    use fvk_sce::lattice::screened::ScreenedOperator;
    use fvk_sce::lattice::screened_naive::NaiveScreenedOperator;
    use fvk_sce::lattice::{solve_with, Closure};
    use fvk_sce::model::{Model, Noise};
    let m = Model::with_noise(
        0.0,
        ModeSet::new(ModeKind::Square, 32).unwrap(),
        Noise::White,
    )
    .unwrap();
    let sol = solve_with(
        &m,
        Closure::Screened,
        LatticeParams::default(),
        Instant::now(),
        &fvk_sce::observe::Quiet,
    )
    .unwrap();
    // Here the rounding (~3e-12) is above the default 1e-12: the solve stopped within it...
    assert!(sol.target > 1e-12 && sol.residual <= sol.target, "{sol:?}");
    // ...and the solution is a fixed point of the direct sum to the same level: what it left
    // is rounding, not an unfinished iteration.
    let (mut fast, mut direct) = (vec![0.0; sol.gamma.len()], vec![0.0; sol.gamma.len()]);
    ScreenedOperator::new(&m).apply(&sol.gamma, &mut fast);
    NaiveScreenedOperator::new(&m).apply(&sol.gamma, &mut direct);
    assert!(worst(&m, &direct, &sol.gamma) <= 2.0 * sol.target);
    // Asked for 1e-13 exactly, the same solve says what it reached instead.
    let strict = LatticeParams {
        tol: 1e-13,
        to_rounding: false,
        ..Default::default()
    };
    let e = solve_with(
        &m,
        Closure::Screened,
        strict,
        Instant::now(),
        &fvk_sce::observe::Quiet,
    )
    .unwrap_err();
    assert_eq!(e.exit_code(), 1);
}

/// The defaults succeed where the transforms' rounding is largest (several CPU minutes:
/// `cargo test --release --test lattice -- --ignored`).
#[test]
#[ignore]
fn white_screened_defaults_succeed_at_n_128_and_256() {
    for n in ["128", "256"] {
        let out = assert_cmd::Command::cargo_bin("fvk-sce")
            .unwrap()
            .args([
                "lattice",
                "--g",
                "0",
                "--n",
                n,
                "--closure",
                "screened",
                "--noise",
                "white",
            ])
            .output()
            .unwrap();
        assert!(
            out.status.success(),
            "N = {n}: {}",
            String::from_utf8_lossy(&out.stderr)
        );
    }
}

/// The lattice SCSA's exponent against Le Doussal & Radzihovsky's closed form
/// η(d_c) = 4/(d_c + √(16 − 2d_c + d_c²)) for d_c = 1 … 9: white noise, the screened closure on
/// the disk at N = 512 and g·n_max = 0.1, the local slope η = 4 + d ln S/d ln|n| between
/// |n| = 12 and 13 on the axis (|n|/n_max ≈ 0.024: far from the cut-off, whose bend reaches
/// 0.8231 at |n| = 32 for d_c = 1, and from the smallest |n|, where the lattice's own
/// discreteness moves it by 3e-3). At g = 0 the amplitude collapses for large d_c, as in the
/// continuum, so gΛ > 0. 20 minutes on the loaded 2-core machine:
/// `cargo test --release --test lattice -- --ignored`.
#[test]
#[ignore]
fn the_lattice_scsa_exponent_is_the_closed_form_for_every_component_count() {
    use fvk_sce::analysis::thermal::local_eta;
    use fvk_sce::lattice::{solve_with_components, Closure};
    use fvk_sce::model::{Model, Noise};
    let n = 512;
    let ms = ModeSet::new(ModeKind::Disk, n).unwrap();
    let model: LatticeProblem =
        Model::with_noise(0.1 / n as f64, ms.clone(), Noise::White).unwrap();
    let params = LatticeParams {
        tol: 1e-10,
        ..LatticeParams::default()
    };
    for d in 1..=9 {
        let d = d as f64;
        let s = solve_with_components(
            &model,
            Closure::Screened,
            params,
            d,
            Instant::now(),
            &fvk_sce::observe::Quiet,
        )
        .unwrap();
        let eta = local_eta(&ms, &s.gamma, 0.0);
        let (_, at) = *eta
            .iter()
            .min_by(|a, b| (a.0 - 12.49).abs().total_cmp(&(b.0 - 12.49).abs()))
            .unwrap();
        let closed = 4.0 / (d + (16.0 - 2.0 * d + d * d).sqrt());
        assert!(
            (at - closed).abs() < 0.005,
            "d_c = {d}: η = {at} against {closed}"
        );
    }
}

/// White noise at g = 0 with six components: the SCSA amplitude collapses (as in the
/// continuum, docs/theory.md), the transforms' rounding relative to Γ grows past any meaningful
/// tolerance, and a default solve must fail saying so rather than return the collapsed Γ. With
/// g·n_max = 0.1 the same solve succeeds at the default tolerance.
#[test]
fn a_collapsed_white_screened_solve_fails_instead_of_meeting_its_rounding() {
    use fvk_sce::lattice::{solve_with_components, Closure};
    use fvk_sce::model::{Model, Noise};
    let ms = ModeSet::new(ModeKind::Disk, 16).unwrap();
    let run = |g: f64| {
        let model: LatticeProblem = Model::with_noise(g, ms.clone(), Noise::White).unwrap();
        solve_with_components(
            &model,
            Closure::Screened,
            LatticeParams::default(),
            6.0,
            Instant::now(),
            &fvk_sce::observe::Quiet,
        )
    };
    let e = run(0.0).unwrap_err();
    assert_eq!(e.exit_code(), 1);
    assert!(e.to_string().contains("collapsed"), "{e}");
    let ok = run(0.1 / 16.0).unwrap();
    assert!(ok.target <= 1e-8 && ok.gamma.iter().all(|g| g.is_finite()));
}

#[test]
fn an_asked_tolerance_above_the_rounding_limit_is_met_not_refused() {
    // The collapse check reads the rounding floor, never the user's own tolerance: a loose
    // tol = 1e-6 (or 1e-4) on a healthy conserved solve stops at it, within it of the tight one.
    let model = LatticeProblem::new(0.1, ModeSet::new(ModeKind::Square, 6).unwrap()).unwrap();
    let run = |p: LatticeParams| solve(&model, &mut FftOperator::new(&model), p, Instant::now());
    let tight = run(LatticeParams::default()).unwrap();
    for tol in [1e-4, 1e-6] {
        let p = LatticeParams {
            tol,
            to_rounding: false,
            ..LatticeParams::default()
        };
        let loose = run(p).unwrap();
        assert!(
            loose.residual <= tol && loose.sweeps < tight.sweeps,
            "tol {tol}"
        );
        let dev = loose
            .gamma
            .iter()
            .zip(&tight.gamma)
            .filter(|(_, b)| **b > 0.0)
            .fold(0.0f64, |m, (a, b)| m.max((a / b - 1.0).abs()));
        assert!(dev < 10.0 * tol, "tol {tol}: {dev}");
    }
}
