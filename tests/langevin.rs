//! The simulator against the physics it must hold (THEORY.md §1, §5): the pseudo-spectral cubic
//! term equals the direct triple sum, the field stays real with ξ₀ conserved, the linear limit
//! gives S_n = 1/(2g|n|²) within its own error bars (axis modes checked separately), the
//! deterministic part lowers the stretching energy, and resuming reproduces a run bit for bit.

mod common;

use fvk_sce::langevin::cubic::{triple_sum, Cubic, SpectralFloat};
use fvk_sce::langevin::rng::Rng;
use fvk_sce::langevin::sim::{
    moments, simulate, Checkpoint, Integrator, Moments, Quiet, SimConfig,
};
use fvk_sce::modes::{ModeKind, ModeSet};
use rustfft::num_complex::Complex;

type C = Complex<f64>;

/// Every mode's S within 5 standard errors of `expect(kx, ky)`: its own mean (`own`), so that one
/// wrong mode cannot hide in an orbit, or the orbit mean.
fn assert_each_mode(m: &Moments, own: bool, label: &str, expect: impl Fn(i64, i64) -> f64) {
    for (j, &(x, y)) in m.modes.iter().enumerate() {
        let (s, e) = if own {
            (m.s_mode[j], m.s_mode_err[j])
        } else {
            (m.s[j], m.s_err[j])
        };
        let want = expect(x, y);
        assert!(
            ((s - want) / e).abs() < 5.0,
            "{label} ({x},{y}): {s} vs {want} ± {e}"
        );
    }
}

/// The linear model's exact S_n = 1/(2g|n|²).
fn ou(g: f64) -> impl Fn(i64, i64) -> f64 {
    move |x, y| 1.0 / (2.0 * g * (x * x + y * y) as f64)
}

/// A random real field on the mode set: independent half, conjugate other half.
fn random_field(ms: &ModeSet, seed: u64) -> impl Fn(i64, i64) -> C {
    let mut rng = Rng::new(seed);
    let mut map = std::collections::HashMap::new();
    for (x, y) in ms.modes() {
        if y > 0 || (y == 0 && x > 0) {
            let v = C::new(rng.normal(), rng.normal());
            map.insert((x, y), v);
            map.insert((-x, -y), v.conj());
        }
    }
    move |x, y| map.get(&(x, y)).copied().unwrap_or(C::new(0.0, 0.0))
}

/// One mode's cubic term: (mode, pseudo-spectral, triple sum).
type CubicPair = ((i64, i64), C, C);

/// The cubic term in precision `T` against the direct triple sum on a random real field of the
/// mode set: per mode of the upper half (ky >= 0), a [`CubicPair`], and the largest
/// |triple sum| as the scale of the errors.
fn cubic_against_triple_sum<T: SpectralFloat>(
    kind: ModeKind,
    n: usize,
    seed: u64,
) -> (Vec<CubicPair>, f64) {
    let ms = ModeSet::new(kind, n).unwrap();
    let f = random_field(&ms, seed);
    let mut cubic = Cubic::<T>::with_precision(&ms);
    let mut xi = vec![C::new(0.0, 0.0); cubic.spectrum_len()];
    for (x, y) in ms.modes() {
        if y >= 0 {
            xi[cubic.index(x, y)] = f(x, y);
        }
    }
    let mut out = vec![C::new(0.0, 0.0); xi.len()];
    cubic.eval(&xi, &mut out);
    let reference = triple_sum(&ms, &f);
    let scale = reference.iter().map(|(_, v)| v.norm()).fold(0.0, f64::max);
    let pairs = reference
        .into_iter()
        .filter(|&((_, y), _)| y >= 0)
        .map(|((x, y), v)| ((x, y), out[cubic.index(x, y)], v))
        .collect();
    (pairs, scale)
}

#[test]
fn pseudo_spectral_cubic_term_equals_the_triple_sum() {
    for kind in [ModeKind::Square, ModeKind::Disk] {
        for n in [1usize, 2, 3, 4] {
            let (pairs, scale) = cubic_against_triple_sum::<f64>(kind, n, 7 + n as u64);
            for ((x, y), got, v) in pairs {
                assert!(
                    (got - v).norm() <= 1e-12 * scale,
                    "{kind:?} N={n} ({x},{y}): {got} vs {v}"
                );
            }
        }
    }
}

/// The error `fvk-sce simulate` prints for `c`, from its stderr: the library's errors carry
/// numbers only, the command line adds the flags to try (`--dt …`).
fn cli_error(c: &SimConfig) -> String {
    let mut args: Vec<String> = vec![
        "simulate".into(),
        "--g".into(),
        c.g.to_string(),
        "--n".into(),
        c.n.to_string(),
        "--dt".into(),
        c.dt.to_string(),
        "--steps".into(),
        c.steps.to_string(),
        "--burn-in".into(),
        c.burn_in.to_string(),
        "--runs".into(),
        c.runs.to_string(),
        "--seed".into(),
        c.seed.to_string(),
        "--integrator".into(),
        c.integrator.name().into(),
    ];
    if c.linear {
        args.push("--linear".into());
    }
    let out = common::fvk().args(&args).output().unwrap();
    assert_eq!(out.status.code(), Some(1), "{args:?}");
    String::from_utf8_lossy(&out.stderr).into_owned()
}

#[allow(clippy::too_many_arguments)]
fn cfg(
    g: f64,
    n: usize,
    dt: f64,
    steps: u64,
    burn: u64,
    runs: usize,
    linear: bool,
    integ: Integrator,
) -> SimConfig {
    SimConfig {
        g,
        n,
        modes: ModeKind::Square,
        dt,
        steps,
        burn_in: burn,
        runs,
        seed: 1,
        integrator: integ,
        linear,
        first_run: 0,
        sce_start: false,
        corr_lags: None,
        precision: Default::default(),
        noise: Default::default(),
    }
}

#[test]
fn linear_limit_gives_one_over_2_g_n_squared_within_error_bars() {
    // Exact OU update: any dt is exact, so a modest run gives tight statistics.
    // 16 runs, so each pull is t-distributed with 15 degrees of freedom: 4 runs (3 dof) gave a
    // 5σ pull somewhere among 24 modes in about a third of the seeds.
    let c = cfg(0.5, 3, 0.05, 10_000, 500, 16, true, Integrator::Exp);
    let (ck, _) = simulate(&c, None, 10_000, &Quiet, &mut |_| Ok(())).unwrap();
    let m = moments(&ck).unwrap();
    let mut worst: f64 = 0.0;
    let mut axis_seen = 0;
    for (j, &(x, y)) in m.modes.iter().enumerate() {
        let expect = 1.0 / (2.0 * c.g * (x * x + y * y) as f64);
        // Each mode on its own (not orbit-averaged), so that one wrong mode cannot hide.
        let z = (m.s_mode[j] - expect) / m.s_mode_err[j];
        worst = worst.max(z.abs());
        if y == 0 {
            axis_seen += 1;
            // The k_y = 0 modes come from the conjugate-copy path: a halved variance would show.
            assert!(
                (m.s_mode[j] / expect - 1.0).abs() < 0.1,
                "axis mode ({x},{y}): {} vs {expect}",
                m.s_mode[j]
            );
        }
    }
    assert!(axis_seen >= 3);
    // 24 modes: P(|t₁₅| > 5) = 1.6e-4 each, 0.4 % for the worst of them.
    assert!(worst < 5.0, "largest deviation {worst:.2} standard errors");
}

#[test]
fn orbit_averaging_keeps_the_mean_and_shrinks_the_error_by_the_orbit_size() {
    // Linear limit: modes are independent OU processes, so the orbit mean of 4 independent
    // modes has half the standard error of one, and the exact S = 1/(2g|n|²) is symmetric.
    let c = cfg(0.5, 4, 0.05, 20_000, 1_000, 6, true, Integrator::Exp);
    let (ck, _) = simulate(&c, None, 20_000, &Quiet, &mut |_| Ok(())).unwrap();
    let m = moments(&ck).unwrap();
    assert_each_mode(&m, false, "orbit mean", ou(c.g));
    let mut ratios = Vec::new();
    for (j, &(x, y)) in m.modes.iter().enumerate() {
        let members = fvk_sce::langevin::sim::orbit(x, y);
        assert_eq!(members.len(), m.orbit_size[j]);
        // One entry per orbit of 4 (its first member), so no orbit is counted more than once.
        if m.orbit_size[j] == 4 && members[0] == (x, y) {
            ratios.push(m.s_err[j] / m.s_mode_err[j]);
        }
    }
    // Orbits of the square: (1,0) has 2 independent members, (1,1) 2, (2,1) 4.
    assert_eq!(fvk_sce::langevin::sim::orbit(1, 0).len(), 2);
    assert_eq!(fvk_sce::langevin::sim::orbit(1, 1).len(), 2);
    assert_eq!(fvk_sce::langevin::sim::orbit(2, 1).len(), 4);
    ratios.sort_by(|a, b| a.partial_cmp(b).unwrap());
    let median = ratios[ratios.len() / 2];
    // With 6 runs an error bar is itself uncertain by ~30 %; the median over the orbits is
    // tighter around 1/2, and 0.33–0.72 keeps a false alarm near 1 % while the ratio without
    // the averaging would be ~1.
    assert!(
        (0.33..0.72).contains(&median),
        "median error ratio {median:.3} over {} orbits of 4",
        ratios.len()
    );
}

#[test]
fn the_split_noise_integrators_are_exact_in_the_linear_limit_at_large_steps() {
    // Leimkuhler–Matthews: x_{k+1} = (1 − λdt)x_k + (σ√dt/2)(ζ_k + ζ_{k+1}) has the exact
    // stationary variance σ²/(2λ) for every stable λdt (Euler's is 1/(1 − λdt/2) times that: +47 %
    // at the corner mode here, λdt = 0.64); with the OU part exact (exp-lm) for any dt (λdt = 6.4).
    for (integ, dt) in [(Integrator::Lm, 0.02), (Integrator::ExpLm, 0.2)] {
        // 16 runs: with 4 the error bars themselves are too uncertain (3 degrees of freedom)
        // for a 5σ criterion over 24 mode–integrator pairs.
        let c = cfg(0.5, 2, dt, 100_000, 1_000, 16, true, integ);
        let (ck, _) = simulate(&c, None, 100_000, &Quiet, &mut |_| Ok(())).unwrap();
        assert_each_mode(&moments(&ck).unwrap(), true, &format!("{integ:?}"), ou(c.g));
    }
}

#[test]
fn the_stabilised_integrators_are_exact_in_the_linear_limit_far_beyond_eulers_step() {
    // rock: s undamped Chebyshev stages with the sample y + Q/(2s) keep σ²/(2λ) exactly for
    // every hλ < 2s² (src/langevin/rock.rs); here hλ reaches 3.2 (s = 2) and 8 (s = 3), where
    // lm blows up (hλ > 2), plain SK-ROCK's state would be 1 − hλ/(2s²) = 0.60 and 0.56 of
    // it at the corner, and damped SK-ROCK (η = 0.05) 0.49–0.89. exp-rock is exp-lm there.
    for (integ, dt, stages) in [
        (Integrator::Rock, 0.1, 2),
        (Integrator::Rock, 0.25, 3),
        (Integrator::ExpRock, 0.25, 1),
    ] {
        let c = cfg(0.5, 2, dt, 60_000, 1_000, 16, true, integ);
        let (ck, _) = simulate(&c, None, 60_000, &Quiet, &mut |_| Ok(())).unwrap();
        for r in &ck.runs {
            let st = r.rock.expect("the stage count travels in the checkpoint");
            assert_eq!(st.stages, stages, "{integ:?} at dt = {dt}");
        }
        assert_each_mode(
            &moments(&ck).unwrap(),
            true,
            &format!("{integ:?} dt = {dt}"),
            ou(c.g),
        );
    }
}

#[test]
fn the_spectral_radius_estimate_brackets_the_jacobians_largest_eigenvalue() {
    // Power iteration from below: 12 iterations reach ≥ 0.8 of λ_max(−hJ) and never exceed it.
    // J by central differences of the drift on the real coordinates, at a stationary-ish
    // field of N = 3, g = 0.1 (an exp-lm run from the SCE Gaussian).
    let mut c = cfg(0.1, 3, 2e-3, 3_000, 0, 1, false, Integrator::ExpLm);
    c.sce_start = true;
    let (ck, _) = simulate(&c, None, 3_000, &Quiet, &mut |_| Ok(())).unwrap();
    let ms = ModeSet::new(ModeKind::Square, 3).unwrap();
    let mut cubic = Cubic::new(&ms);
    let modes = cubic.half_modes().to_vec();
    let k = modes.len();
    let field = |x: &[f64], cubic: &Cubic| {
        let mut spec = vec![C::new(0.0, 0.0); cubic.spectrum_len()];
        for (j, &(i, kx, ky)) in modes.iter().enumerate() {
            spec[i] = C::new(x[j], x[k + j]);
            if ky == 0 {
                spec[cubic.index(-kx, 0)] = spec[i].conj();
            }
        }
        spec
    };
    let x0: Vec<f64> = (0..2 * k)
        .map(|c| {
            let (re, im) = ck.runs[0].xi[c % k];
            f64::from_bits(if c < k { re } else { im })
        })
        .collect();
    let mut drift = |x: &[f64]| -> Vec<f64> {
        let spec = field(x, &cubic);
        let mut out = vec![C::new(0.0, 0.0); spec.len()];
        cubic.eval(&spec, &mut out);
        let mut f = vec![0.0; 2 * k];
        for (j, &(i, kx, ky)) in modes.iter().enumerate() {
            let n4 = ((kx * kx + ky * ky) as f64).powi(2);
            let v = -spec[i] * (c.g * n4) - out[i];
            f[j] = v.re;
            f[k + j] = v.im;
        }
        f
    };
    let eps = 1e-6;
    let mut jac = nalgebra::DMatrix::<f64>::zeros(2 * k, 2 * k);
    for col in 0..2 * k {
        let mut xp = x0.clone();
        xp[col] += eps;
        let mut xm = x0.clone();
        xm[col] -= eps;
        let (fp, fm) = (drift(&xp), drift(&xm));
        for row in 0..2 * k {
            jac[(row, col)] = -(fp[row] - fm[row]) / (2.0 * eps);
        }
    }
    let sym = (&jac + jac.transpose()) * 0.5;
    let lmax = sym.symmetric_eigenvalues().max();
    let mut rc = c.clone();
    rc.integrator = Integrator::Rock;
    rc.dt = 1.0 / lmax;
    let sim = fvk_sce::langevin::LangevinSim::new(&rc, None).unwrap();
    let mut sp = sim.stepper();
    let mut st = ck.runs[0].clone();
    st.step = 0;
    sp.load(&st);
    let mut rng = Rng::new(1);
    assert!(sp.step(&mut rng));
    let (stages, rho) = sp.stages().unwrap();
    assert!(
        (0.8..=1.0 + 1e-3).contains(&rho),
        "estimate {rho} of λ_max dt = 1 (λ_max = {lmax})"
    );
    assert_eq!(stages, 1, "2s² ≥ 1.25 ρ");
}

#[test]
fn the_split_noise_integrators_agree_with_euler_with_the_cubic_term() {
    // With the cubic term on (the linear tests skip it), at steps where Euler's bias is small:
    // the orbit-averaged S of lm and exp-lm at dt must match Euler's at dt/4 within 5 combined
    // standard errors mode by mode. A drift evaluated at the wrong point, or a k_y = 0 column
    // left out of the evaluation point, shifts S by far more.
    let reference = {
        // max Γ_n = 342 here: Euler's bias at dt·Γ = 0.009 is ~0.4 % at the corner.
        let c = cfg(0.1, 4, 2.5e-5, 100_000, 10_000, 8, false, Integrator::Euler);
        moments(
            &simulate(&c, None, 100_000, &Quiet, &mut |_| Ok(()))
                .unwrap()
                .0,
        )
        .unwrap()
    };
    for integ in [Integrator::Lm, Integrator::ExpLm] {
        let c = cfg(0.1, 4, 1e-4, 25_000, 2_500, 8, false, integ);
        let m = moments(
            &simulate(&c, None, 25_000, &Quiet, &mut |_| Ok(()))
                .unwrap()
                .0,
        )
        .unwrap();
        for (j, &(x, y)) in m.modes.iter().enumerate() {
            let z = (m.s[j] - reference.s[j]) / m.s_err[j].hypot(reference.s_err[j]);
            assert!(
                z.abs() < 5.0,
                "{integ:?} ({x},{y}): {} vs Euler {} ({z:.1} standard errors)",
                m.s[j],
                reference.s[j]
            );
        }
    }
}

#[test]
fn euler_in_the_linear_limit_agrees_too() {
    let c = cfg(0.5, 2, 0.002, 100_000, 5_000, 4, true, Integrator::Euler);
    let (ck, _) = simulate(&c, None, 50_000, &Quiet, &mut |_| Ok(())).unwrap();
    // Euler's stationary variance is |n|²/(2λ − λ²dt) with λ = g|n|⁴: O(dt) above 1/(2g|n|²).
    assert_each_mode(&moments(&ck).unwrap(), false, "Euler", |x, y| {
        let n2 = (x * x + y * y) as f64;
        let lam = c.g * n2 * n2;
        n2 / (2.0 * lam - lam * lam * c.dt)
    });
}

#[test]
fn resuming_a_checkpoint_reproduces_the_uninterrupted_run_exactly() {
    // The split-noise integrators keep y_k = x_k − noise_k/2 as their state: it must resume too.
    for integ in [Integrator::Euler, Integrator::Lm, Integrator::ExpLm] {
        resume_matches(cfg(0.1, 3, 1e-3, 3_000, 500, 3, false, integ));
    }
    // The stabilised steps at a step long enough for several stages, whose count (chosen at
    // steps 0, 1, 2, 4, …, 128 and every 128 steps) must travel in the checkpoint: 1,000 and
    // 700 are not multiples of 128.
    for (integ, dt) in [(Integrator::Rock, 0.008), (Integrator::ExpRock, 0.015)] {
        let mut c = cfg(0.1, 3, dt, 3_000, 500, 3, false, integ);
        c.sce_start = true;
        resume_matches(c.clone());
        let (ck, _) = simulate(&c, None, 3_000, &Quiet, &mut |_| Ok(())).unwrap();
        assert!(
            ck.runs.iter().all(|r| r.rock.unwrap().stages >= 2),
            "{integ:?}: {:?}",
            ck.runs.iter().map(|r| r.rock).collect::<Vec<_>>()
        );
    }
}

fn resume_matches(c: SimConfig) {
    let (full, _) = simulate(&c, None, 1_000, &Quiet, &mut |_| Ok(())).unwrap();
    // "Kill" after the first checkpoint: keep only what was saved then.
    let mut first: Option<Checkpoint> = None;
    let _ = simulate(&c, None, 1_000, &Quiet, &mut |ck| {
        if first.is_none() {
            first = Some(ck.clone());
            return Err(fvk_sce::Error::Io {
                path: "(test)".into(),
                source: std::io::Error::other("simulated kill"),
            });
        }
        Ok(())
    });
    let saved = first.unwrap();
    assert!(saved.runs.iter().all(|r| r.step == 1_000));
    // Through JSON, as the file would go.
    let text = serde_json::to_string(&saved).unwrap();
    let back: Checkpoint = serde_json::from_str(&text).unwrap();
    let (resumed, _) = simulate(&c, Some(back), 700, &Quiet, &mut |_| Ok(())).unwrap();
    assert_eq!(
        resumed, full,
        "resumed run differs from the uninterrupted one"
    );
}

#[test]
fn results_do_not_depend_on_the_thread_count() {
    for (integ, dt) in [(Integrator::Euler, 1e-3), (Integrator::ExpRock, 0.03)] {
        threads_agree(cfg(0.1, 2, dt, 2_000, 200, 3, false, integ));
    }
}

fn threads_agree(c: SimConfig) {
    let one = rayon::ThreadPoolBuilder::new()
        .num_threads(1)
        .build()
        .unwrap();
    let a = one.install(|| simulate(&c, None, 500, &Quiet, &mut |_| Ok(())).unwrap().0);
    let two = rayon::ThreadPoolBuilder::new()
        .num_threads(2)
        .build()
        .unwrap();
    let b = two.install(|| simulate(&c, None, 500, &Quiet, &mut |_| Ok(())).unwrap().0);
    assert_eq!(a, b);
}

#[test]
fn a_resume_file_from_another_configuration_is_refused() {
    let c = cfg(0.1, 2, 1e-3, 200, 10, 1, false, Integrator::Euler);
    let (ck, _) = simulate(&c, None, 100, &Quiet, &mut |_| Ok(())).unwrap();
    let mut other = c.clone();
    other.dt = 2e-3;
    let e = simulate(&other, Some(ck), 100, &Quiet, &mut |_| Ok(())).unwrap_err();
    assert_eq!(e.exit_code(), 2);
}

#[test]
fn blow_up_is_detected_and_reported_with_a_step() {
    let c = cfg(1.0, 4, 0.5, 1_000, 10, 1, false, Integrator::Euler);
    let e = simulate(&c, None, 1_000, &Quiet, &mut |_| Ok(())).unwrap_err();
    assert_eq!(e.exit_code(), 1);
    let m = cli_error(&c);
    assert!(
        m.contains("blow-up") && m.contains("step") && m.contains("--dt"),
        "{m}"
    );
}

#[test]
fn bad_configurations_are_refused() {
    let ok = cfg(0.1, 2, 1e-3, 100, 10, 1, false, Integrator::Euler);
    let mut bad = vec![];
    let mut c = ok.clone();
    c.n = 0;
    bad.push(c);
    let mut c = ok.clone();
    c.dt = 0.0;
    bad.push(c);
    let mut c = ok.clone();
    c.dt = -1.0;
    bad.push(c);
    let mut c = ok.clone();
    c.steps = 0;
    bad.push(c);
    let mut c = ok.clone();
    c.burn_in = 100;
    bad.push(c);
    let mut c = ok.clone();
    c.g = -0.1;
    bad.push(c);
    let mut c = ok.clone();
    c.g = 0.0;
    c.linear = true;
    bad.push(c);
    for c in bad {
        assert_eq!(c.validate().unwrap_err().exit_code(), 2, "{c:?}");
    }
}

/// Stretching energy Σ_{m≠0} |P_m|²/|m|⁴ with P_m = Σ_{l2+l3=m} |l2×l3|² ξ_l2 ξ_l3, directly.
fn stretching_energy(ms: &ModeSet, xi: &dyn Fn(i64, i64) -> C) -> f64 {
    let all = ms.modes();
    let mut p = std::collections::HashMap::new();
    for &a in &all {
        for &b in &all {
            let m = (a.0 + b.0, a.1 + b.1);
            let c = (a.0 * b.1 - a.1 * b.0) as f64;
            *p.entry(m).or_insert(C::new(0.0, 0.0)) += xi(a.0, a.1) * xi(b.0, b.1) * (c * c);
        }
    }
    p.iter()
        .filter(|(m, _)| **m != (0, 0))
        .map(|(m, v)| v.norm_sqr() / ((m.0 * m.0 + m.1 * m.1) as f64).powi(2))
        .sum()
}

#[test]
fn the_deterministic_cubic_flow_lowers_the_stretching_energy() {
    let ms = ModeSet::new(ModeKind::Square, 3).unwrap();
    let f = random_field(&ms, 99);
    let mut cubic = Cubic::new(&ms);
    let mut xi = vec![C::new(0.0, 0.0); cubic.spectrum_len()];
    for (x, y) in ms.modes() {
        if y >= 0 {
            xi[cubic.index(x, y)] = f(x, y) * 0.3;
        }
    }
    let field = |xi: &[C], cubic: &Cubic| {
        let v = xi.to_vec();
        let idx: Vec<((i64, i64), usize)> = ms
            .modes()
            .into_iter()
            .filter(|&(_, y)| y >= 0)
            .map(|(x, y)| ((x, y), cubic.index(x, y)))
            .collect();
        move |x: i64, y: i64| {
            let (k, conj) = if y >= 0 {
                ((x, y), false)
            } else {
                ((-x, -y), true)
            };
            let i = idx.iter().find(|(m, _)| *m == k).map(|e| e.1);
            i.map_or(C::new(0.0, 0.0), |i| if conj { v[i].conj() } else { v[i] })
        }
    };
    let mut e_prev = stretching_energy(&ms, &field(&xi, &cubic));
    let mut out = vec![C::new(0.0, 0.0); xi.len()];
    for _ in 0..40 {
        cubic.eval(&xi, &mut out);
        // N is Hermitian on the k_y = 0 column and zero at k = 0: the flow keeps ξ real and ξ₀.
        assert!(out[0].norm() == 0.0);
        for x in 1..=3 {
            let (a, b) = (out[cubic.index(x, 0)], out[cubic.index(-x, 0)]);
            assert!((a - b.conj()).norm() <= 1e-12 * (1.0 + a.norm()));
        }
        for i in 0..xi.len() {
            xi[i] -= out[i] * 1e-3;
        }
        let e = stretching_energy(&ms, &field(&xi, &cubic));
        assert!(e < e_prev, "energy rose: {e_prev} -> {e}");
        e_prev = e;
    }
}

#[test]
fn merging_separate_jobs_equals_one_job_over_all_runs() {
    use fvk_sce::langevin::sim::merge;
    let all = cfg(0.2, 2, 1e-3, 1_500, 300, 3, false, Integrator::Euler);
    let (whole, _) = simulate(&all, None, 1_000, &Quiet, &mut |_| Ok(())).unwrap();
    let mut a = all.clone();
    a.runs = 2;
    let mut b = all.clone();
    b.runs = 1;
    b.first_run = 2;
    let (ca, _) = simulate(&a, None, 1_000, &Quiet, &mut |_| Ok(())).unwrap();
    let (cb, _) = simulate(&b, None, 1_000, &Quiet, &mut |_| Ok(())).unwrap();
    let merged = merge(vec![cb.clone(), ca.clone()]).unwrap();
    assert_eq!(merged, whole);
    assert_eq!(moments(&merged).unwrap(), moments(&whole).unwrap());
    // Overlap and mismatch are refused.
    assert!(merge(vec![ca.clone(), ca.clone()]).is_err());
    let mut c = b.clone();
    c.dt = 2e-3;
    let (cc, _) = simulate(&c, None, 1_000, &Quiet, &mut |_| Ok(())).unwrap();
    assert!(merge(vec![ca, cc]).is_err());
}

#[test]
fn starting_from_the_stationary_gaussian_needs_no_burn_in() {
    // Linear limit, exact OU stepping, ξ drawn from 1/(2g|n|²) at t = 0, burn-in 1 step: the very
    // first samples are already stationary.
    let mut c = cfg(0.5, 3, 0.05, 400, 1, 200, true, Integrator::Exp);
    c.sce_start = true;
    let (ck, _) = simulate(&c, None, 400, &Quiet, &mut |_| Ok(())).unwrap();
    assert_each_mode(&moments(&ck).unwrap(), false, "sce start", ou(c.g));
}

/// Every `--dt X` a blow-up message suggests, in order.
fn suggested_dts(msg: &str) -> Vec<f64> {
    msg.split("--dt ")
        .skip(1)
        .map(|rest| {
            let num = rest
                .split(|c: char| c == ',' || c.is_whitespace())
                .next()
                .unwrap();
            num.parse()
                .unwrap_or_else(|_| panic!("unparsable {num:?} in {msg}"))
        })
        .collect()
}

/// After a blow-up, both steps the message suggests run 20,000 steps from ξ = 0 without one.
fn suggestions_hold(n: usize, integrators: &[Integrator]) {
    for &integ in integrators {
        let mut c = cfg(0.1, n, 1e-2, 20_000, 10, 1, false, integ);
        assert!(simulate(&c, None, 20_000, &Quiet, &mut |_| Ok(())).is_err());
        let msg = cli_error(&c);
        // Euler's (and lm's) message suggests a step for it, then one for exp-lm; exp's (and
        // exp-lm's) one for itself.
        let tried = suggested_dts(&msg);
        let from_euler = matches!(integ, Integrator::Euler | Integrator::Lm);
        assert_eq!(tried.len(), if from_euler { 2 } else { 1 }, "{msg}");
        for (k, dt) in tried.into_iter().enumerate() {
            c.dt = dt;
            c.integrator = if k == 0 { integ } else { Integrator::ExpLm };
            let r = simulate(&c, None, 20_000, &Quiet, &mut |_| Ok(()));
            assert!(
                r.is_ok(),
                "N = {n}, {:?} at the suggested dt = {dt:e}: {:?}",
                c.integrator,
                r.err()
            );
        }
    }
}

#[test]
fn the_step_suggested_after_a_blow_up_is_stable_at_n_8() {
    suggestions_hold(
        8,
        &[
            Integrator::Euler,
            Integrator::Exp,
            Integrator::Lm,
            Integrator::ExpLm,
        ],
    );
}

#[test]
fn the_step_suggested_after_a_blow_up_is_stable_at_n_20() {
    suggestions_hold(20, &[Integrator::Euler, Integrator::Exp]);
}

#[test]
fn the_cubic_term_in_f32_is_the_triple_sum_to_single_precision() {
    for kind in [ModeKind::Square, ModeKind::Disk] {
        for n in [2usize, 4, 6] {
            let (pairs, scale) = cubic_against_triple_sum::<f32>(kind, n, 31 + n as u64);
            let worst = pairs
                .iter()
                .map(|(_, got, v)| (got - v).norm() / scale)
                .fold(0.0f64, f64::max);
            // Single precision: far above f64 rounding (so it is f32), within a few hundred
            // ulps of f32 (ε = 6e-8) relative to the largest mode.
            assert!(worst < 3e-5, "{kind:?} N={n}: relative error {worst}");
            assert!(
                worst > 1e-10,
                "{kind:?} N={n}: {worst} is f64 rounding, not f32"
            );
        }
    }
}
