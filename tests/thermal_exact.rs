//! The exact check of the white-noise Langevin simulator: at N = 3 the sampler of
//! exp(−2E) (no step bias) against exp-lm at its recommended step 0.4/max Γ_n and against Euler
//! at the same step, whose bias must show; the full table at N = 3, 4 with more steps is
//! examples/thermal_exact.rs (docs/benchmarks.md). Also the first-order SCE's band table against
//! the same exact S_n, with the screened closure's place empty.

use fvk_sce::analysis::thermal::ClosureCheck;
use fvk_sce::langevin::SimConfig;
use fvk_sce::langevin::{moments, orbit, Checkpoint, Integrator, LangevinSim, Moments, Quiet};
use fvk_sce::model::{Model, Noise};
use fvk_sce::modes::{ModeKind, ModeSet};

fn cfg(g: f64, integrator: Integrator, dt: f64, steps: u64) -> SimConfig {
    SimConfig {
        g,
        n: 3,
        modes: ModeKind::Square,
        dt,
        steps,
        burn_in: steps / 10,
        runs: 16,
        seed: 4,
        integrator,
        linear: false,
        first_run: 0,
        sce_start: true,
        corr_lags: None,
        precision: fvk_sce::langevin::Precision::F64,
        noise: Noise::White,
    }
}

fn run(c: &SimConfig, sce: &[f64]) -> Checkpoint {
    let plan = LangevinSim::new(c, Some(sce.to_vec())).unwrap();
    plan.run(None, c.steps, &Quiet, &mut |_| Ok(())).unwrap().0
}

/// Per orbit (S_a/S_r − 1, its error, the pull), one entry per orbit.
fn orbits(a: &Moments, r: &Moments) -> Vec<(f64, f64, f64)> {
    a.modes
        .iter()
        .enumerate()
        .filter(|(_, &(x, y))| orbit(x, y)[0] == (x, y))
        .map(|(j, _)| {
            let (sa, ea, sr, er) = (a.s[j], a.s_err[j], r.s[j], r.s_err[j]);
            let d = sa / sr - 1.0;
            let e = sa / sr * ((ea / sa).powi(2) + (er / sr).powi(2)).sqrt();
            (d, e, (sa - sr) / (ea * ea + er * er).sqrt())
        })
        .collect()
}

/// Inverse-variance mean of the deviations and its error.
fn pooled(o: &[(f64, f64, f64)]) -> (f64, f64) {
    let sw: f64 = o.iter().map(|p| 1.0 / (p.1 * p.1)).sum();
    let swx: f64 = o.iter().map(|p| p.0 / (p.1 * p.1)).sum();
    (swx / sw, sw.sqrt().recip())
}

#[test]
fn white_langevin_matches_the_exact_sampler_and_eulers_step_bias_shows() {
    for g in [0.01, 0.1, 1.0] {
        let model =
            Model::with_noise(g, ModeSet::new(ModeKind::Square, 3).unwrap(), Noise::White).unwrap();
        let sce = fvk_sce::lattice::sce_gamma(&model).unwrap();
        let gmax = sce.iter().copied().fold(0.0, f64::max);
        let eps = if g >= 1.0 { 1.0 } else { 0.25 };
        let exact = moments(&run(&cfg(g, Integrator::MalaExp, eps, 20_000), &sce)).unwrap();
        let dt = 0.4 / gmax;
        let lm = moments(&run(&cfg(g, Integrator::ExpLm, dt, 25_000), &sce)).unwrap();
        let eu = moments(&run(&cfg(g, Integrator::Euler, dt, 25_000), &sce)).unwrap();
        let (o_lm, o_eu) = (orbits(&lm, &exact), orbits(&eu, &exact));
        let (d_lm, e_lm) = pooled(&o_lm);

        // exp-lm at its recommended step: no bias within the errors (measured with 10× the
        // statistics: |bias| ≤ 0.3 % at N = 3, docs/benchmarks.md).
        assert!(
            d_lm.abs() < 4.0 * e_lm && d_lm.abs() < 0.015,
            "g {g}: exp-lm {d_lm} ± {e_lm}"
        );
        // Euler at the same step is biased by several per cent in some orbit, far outside the
        // errors (not necessarily in the pooled mean: at g = 0.01 the small-|n| orbits come out
        // high and the outer ones low, +16 % to −14 %, which cancel there).
        let (worst, at) = o_eu
            .iter()
            .map(|p| (p.2.abs(), p.0.abs()))
            .fold((0.0, 0.0), |a, b| if b.0 > a.0 { b } else { a });
        assert!(
            worst > 8.0 && at > 0.02,
            "g {g}: Euler's worst orbit {at} at {worst} σ"
        );
        // Mode by mode (16 runs: pulls t-distributed with 15 dof), where the law has no heavy
        // tail: at g = 0.01 the developable directions (all modes parallel, E₄ = 0) give |ξ_1|²
        // rare long excursions that make run means far from Gaussian.
        if g >= 0.1 {
            let worst = o_lm.iter().map(|p| p.2.abs()).fold(0.0, f64::max);
            assert!(worst < 5.0, "g {g}: exp-lm worst pull {worst}");
        }
    }
}

#[test]
fn the_first_order_sce_misses_the_exact_s_by_bands_and_the_screened_one_much_less() {
    let g = 0.1;
    let ms = ModeSet::new(ModeKind::Square, 3).unwrap();
    let model = Model::with_noise(g, ms.clone(), Noise::White).unwrap();
    let sce = fvk_sce::lattice::sce_gamma(&model).unwrap();
    let exact =
        fvk_sce::langevin::stats::units(&run(&cfg(g, Integrator::MalaExp, 0.25, 20_000), &sce))
            .unwrap();
    let check = ClosureCheck::new(&exact, &ms, g, &sce, None);
    assert!(!check.bands.is_empty());
    // The first order underestimates S at g = 0.1 (−13 % over |n| ≥ 2 at N = 4, the example),
    // most at small |n|; the screened column stays empty until a screened Γ is handed in.
    let (all, err) = check.first_order_all.unwrap();
    assert!(all < -0.05 && all.abs() > 10.0 * err, "{all} ± {err}");
    assert!(check.bands[0].first_order < check.bands.last().unwrap().first_order);
    assert!(check.bands.iter().all(|b| b.screened.is_none()));
    // Handing in a Γ fills it (here the first order itself: the same misses).
    let twice = ClosureCheck::new(&exact, &ms, g, &sce, Some(&sce));
    for b in &twice.bands {
        assert_eq!(b.screened, Some(b.first_order));
    }
    // The screened closure (the lattice SCSA) against the same exact S: much closer, in every
    // band (examples/thermal_closures.rs: −1.5 % against −12.8 % over |n| ≥ 2 at N = 4).
    let scr =
        fvk_sce::lattice::sce_gamma_with(&model, fvk_sce::lattice::Closure::Screened).unwrap();
    let both = ClosureCheck::new(&exact, &ms, g, &sce, Some(&scr));
    let (s_all, s_err) = both.screened_all.unwrap();
    assert!(
        s_all.abs() < 0.3 * all.abs(),
        "screened {s_all} ± {s_err}, first {all}"
    );
    for b in &both.bands {
        let s = b.screened.unwrap();
        assert!(s.abs() < b.first_order.abs(), "{b:?}");
        assert_eq!(b.dof, both.dof);
    }
}
