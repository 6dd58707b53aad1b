//! The time correlations C_n(t) (THEORY.md §7): the multiple-tau correlator against its naive
//! all-pairs oracle, the linear model's closed-form decays lag by lag for Euler and exp, the
//! Euler chain's exact identity (S − C(dt))/dt = |n|²/2 + (dt/2)⟨|D|²⟩ mode by mode with the
//! cubic term, and resume, merge and thread count leaving the correlations exact.

use fvk_sce::analysis::dynamics::{
    correlation_time, correlations, half_rate, per_run, Correlations,
};
use fvk_sce::langevin::correlator::{naive_correlation, naive_multi_tau, MultiTau};
use fvk_sce::langevin::rng::Rng;
use fvk_sce::langevin::{merge, simulate, Checkpoint, Integrator, LangevinSim, Quiet, SimConfig};
use fvk_sce::modes::ModeKind;
use rustfft::num_complex::Complex;

type C = Complex<f64>;

#[allow(clippy::too_many_arguments)]
fn cfg(
    g: f64,
    n: usize,
    dt: f64,
    steps: u64,
    burn: u64,
    runs: usize,
    linear: bool,
    integrator: Integrator,
    p: usize,
) -> SimConfig {
    SimConfig {
        g,
        n,
        modes: ModeKind::Square,
        dt,
        steps,
        burn_in: burn,
        runs,
        seed: 3,
        integrator,
        linear,
        first_run: 0,
        sce_start: false,
        corr_lags: Some(p),
        precision: Default::default(),
        noise: Default::default(),
    }
}

/// Two AR(1) complex series with different memories.
fn series(len: usize, seed: u64) -> Vec<Vec<C>> {
    let mut rng = Rng::new(seed);
    [0.9, 0.3]
        .iter()
        .map(|&rho: &f64| {
            let mut x = C::new(0.0, 0.0);
            (0..len)
                .map(|_| {
                    x = x * rho + C::new(rng.normal(), rng.normal());
                    x
                })
                .collect()
        })
        .collect()
}

#[test]
fn the_multiple_tau_correlator_equals_the_all_pairs_correlation_of_its_block_means() {
    let xs = series(5_000, 11);
    for p in [4usize, 8, 16] {
        let mut mt = MultiTau::new(p, xs.len());
        for t in 0..xs[0].len() {
            let sample: Vec<C> = xs.iter().map(|x| x[t]).collect();
            mt.push(&sample, &sample);
        }
        let lags = mt.lags();
        let got = mt.correlation();
        for (m, x) in xs.iter().enumerate() {
            let want = naive_multi_tau(x, x, p);
            assert_eq!(
                lags,
                want.iter().map(|w| w.0).collect::<Vec<_>>(),
                "p = {p}: lag grids differ"
            );
            for (k, &(lag, c)) in want.iter().enumerate() {
                let scale = want[0].1;
                assert!(
                    (got[m][k] - c).abs() <= 1e-12 * scale,
                    "p = {p}, series {m}, lag {lag}: {} vs {c}",
                    got[m][k]
                );
            }
            // Level 0 is the plain correlation at lags 0 … p − 1.
            let plain = naive_correlation(x, p);
            for (k, c) in plain.iter().enumerate() {
                assert!((got[m][k] - c).abs() <= 1e-12 * plain[0]);
            }
        }
        // A cross-correlation (the split-noise integrators' x against y) by the same oracle.
        let mut cross = MultiTau::new(p, 1);
        for (a, b) in xs[0].iter().zip(&xs[1]) {
            cross.push(&[*a], &[*b]);
        }
        let want = naive_multi_tau(&xs[0], &xs[1], p);
        let got_x = cross.correlation();
        let scale = want.iter().map(|w| w.1.abs()).fold(0.0, f64::max);
        for (k, &(lag, c)) in want.iter().enumerate() {
            assert!(
                (got_x[0][k] - c).abs() <= 1e-12 * scale,
                "p = {p}, cross, lag {lag}: {} vs {c}",
                got_x[0][k]
            );
        }
        // The grid runs to the series' length: 5,000 samples reach lags of more than 2,000.
        assert!(*lags.last().unwrap() > 2_000, "p = {p}: {:?}", lags.last());
    }
}

#[test]
fn flushing_the_correlators_block_anywhere_changes_no_bit() {
    // The lag sums are added BLOCK values at a time, each sum still in time order: flushing
    // after every value (the pre-block correlator's order) or at odd places gives the same bits.
    let xs = series(2_000, 9);
    let mut blocked = MultiTau::new(16, xs.len());
    let mut each = MultiTau::new(16, xs.len());
    let mut odd = MultiTau::new(16, xs.len());
    for t in 0..xs[0].len() {
        let s: Vec<C> = xs.iter().map(|x| x[t]).collect();
        blocked.push(&s, &s);
        each.push(&s, &s);
        each.flush();
        odd.push(&s, &s);
        if t % 37 == 5 {
            odd.flush();
        }
    }
    let bits = |m: &MultiTau| -> Vec<Vec<u64>> {
        m.correlation()
            .iter()
            .map(|c| c.iter().map(|v| v.to_bits()).collect())
            .collect()
    };
    assert_eq!(bits(&blocked), bits(&each));
    assert_eq!(bits(&blocked), bits(&odd));
    assert_eq!(blocked.lags(), each.lags());
    blocked.flush();
    odd.flush();
    assert_eq!(blocked, each);
    assert_eq!(odd, each);
}

#[test]
fn a_correlator_resumed_from_json_continues_bit_for_bit() {
    let xs = series(3_001, 5);
    let push = |mt: &mut MultiTau, range: std::ops::Range<usize>| {
        for t in range {
            let s: Vec<C> = xs.iter().map(|x| x[t]).collect();
            mt.push(&s, &s);
        }
    };
    let mut whole = MultiTau::new(8, 2);
    push(&mut whole, 0..3_001);
    let mut first = MultiTau::new(8, 2);
    push(&mut first, 0..1_237);
    let mut back: MultiTau = serde_json::from_str(&serde_json::to_string(&first).unwrap()).unwrap();
    push(&mut back, 1_237..3_001);
    assert_eq!(back, whole);
}

/// The expectation of the multiple-tau estimator for an AR(1) chain with C(k) = S ρ^|k|: at
/// a lag of j blocks of b = 2^l steps, (S/b²) Σ_{u,v<b} ρ^|jb + u − v|.
fn ar1_block(s: f64, rho: f64, lag_steps: u64, p: usize) -> f64 {
    let mut b = 1u64;
    while lag_steps / b >= p as u64 {
        b *= 2;
    }
    let j = (lag_steps / b) as i32;
    if b == 1 {
        return s * rho.powi(j);
    }
    // j ≥ p/2 ≥ 1, so every exponent jb + u − v is positive: the double sum factorises into
    // ρ^{(j−1)b+1} (Σ_{u<b} ρ^u)².
    let b = b as i32;
    let geo = (1.0 - rho.powi(b)) / (1.0 - rho);
    s * rho.powi((j - 1) * b + 1) * geo * geo / (b * b) as f64
}

/// Every ray mode's C at every lag where the decay is resolved (0.02 < ρ^k < 0.98) within 5
/// standard errors of `want(|n|², lag)`, and the pulls' mean square near 1.
fn assert_decays(c: &Correlations, label: &str, want: &dyn Fn(f64, u64) -> f64) {
    let mut chi2 = 0.0;
    let mut count = 0usize;
    for m in &c.modes {
        let n2 = m.abs_n * m.abs_n;
        let err = m.c_err.as_ref().expect("several runs");
        let s = want(n2, 0);
        for (k, &lag) in c.lag_steps.iter().enumerate() {
            let w = want(n2, lag);
            if !(0.02 * s..0.98 * s).contains(&w) {
                continue;
            }
            let pull = (m.c[k] - w) / err[k];
            assert!(
                pull.abs() < 5.0,
                "{label} n = {:?}, lag {lag}: C = {} vs {w} ± {}",
                m.n,
                m.c[k],
                err[k]
            );
            chi2 += pull * pull;
            count += 1;
        }
    }
    assert!(count > 50, "{label}: only {count} lags compared");
    // Neighbouring lags are correlated, so the mean square has few effective degrees of freedom
    // and scatters far more than χ²/dof would: over seeds 1–8 of the linear-model test it ran
    // from 0.57 to 2.93, alike for Euler, exp and exp-lm (the same noise). A wrong decay rate of
    // 1 % already gives pulls of several units at these errors.
    let ms = chi2 / count as f64;
    assert!((0.2..4.0).contains(&ms), "{label}: mean square pull {ms}");
}

#[test]
fn the_linear_model_decays_as_its_closed_forms_lag_by_lag() {
    // λ = g|n|⁴ from 1 to 64 at g = 1: λdt from 0.01 to 0.64.
    let (g, dt) = (1.0, 0.01);
    // exp-lm's samples alone would decay as ρ^{k−1}(1 + ρ)/2 (an offset of up to 28 % here):
    // its correlator pairs them with the state, which decays exactly (Stepper::observed_pair).
    for integ in [Integrator::Euler, Integrator::Exp, Integrator::ExpLm] {
        let c = cfg(g, 2, dt, 100_000, 2_000, 16, true, integ, 16);
        let (ck, _) = simulate(&c, None, 100_000, &Quiet, &mut |_| Ok(())).unwrap();
        let corr = correlations(&ck, &[]).unwrap();
        let want = |n2: f64, lag: u64| {
            let lam = g * n2 * n2;
            let (s, rho) = match integ {
                // S = |n|²/(λ(2 − λdt)), C(k dt) = S(1 − λdt)^k
                Integrator::Euler => (n2 / (lam * (2.0 - lam * dt)), 1.0 - lam * dt),
                // S = |n|²/(2λ), C(k dt) = S e^{−λ k dt}
                _ => (n2 / (2.0 * lam), (-lam * dt).exp()),
            };
            ar1_block(s, rho, lag, 16)
        };
        assert_decays(&corr, integ.name(), &want);
        // exp: one exponential exactly, so the three rates agree with λ.
        if integ != Integrator::Euler {
            for m in &corr.modes {
                let lam = g * m.abs_n.powi(4);
                let half = m.gamma_half.unwrap();
                let e = m.gamma_half_err.unwrap();
                assert!(
                    ((half - lam) / e).abs() < 5.0,
                    "{:?}: {half} vs {lam} ± {e}",
                    m.n
                );
                let (nx, ne) = (m.nonexp.unwrap(), m.nonexp_err.unwrap());
                assert!((nx / ne).abs() < 5.0, "{:?}: nonexp {nx} ± {ne}", m.n);
            }
        }
    }
}

#[test]
fn the_stabilised_chain_decays_as_its_chebyshev_polynomial() {
    // rock in the linear model at λdt up to 3.2 (s = 2 stages): y_{k+1} = R y_k + S Q_k with
    // R = T_2(1 − λdt/4) = 1 − λdt + (λdt)²/8, so the (sample, state) pair decays as R^k
    // exactly, with S_n = |n|²/(2λ); with e^{−λ k dt} (exp-lm's) in its place this fails
    // already at |n| = 1 (λdt = 0.05, a pull of 5.1 at lag 11). At the largest modes R < 0:
    // the chain alternates.
    let (g, dt) = (1.0, 0.05);
    let c = cfg(g, 2, dt, 100_000, 2_000, 16, true, Integrator::Rock, 16);
    let (ck, _) = simulate(&c, None, 100_000, &Quiet, &mut |_| Ok(())).unwrap();
    assert!(ck.runs.iter().all(|r| r.rock.unwrap().stages == 2));
    let corr = correlations(&ck, &[]).unwrap();
    let want = |n2: f64, lag: u64| {
        let p = g * n2 * n2 * dt;
        ar1_block(n2 / (2.0 * g * n2 * n2), 1.0 - p + p * p / 8.0, lag, 16)
    };
    assert_decays(&corr, "rock", &want);
}

#[test]
fn the_euler_chain_satisfies_its_exact_lag_one_identity_mode_by_mode() {
    // (S_n − C_n(dt))/dt = |n|²/2 + (dt/2)⟨|D_n|²⟩ (THEORY.md §7), with the cubic term.
    let (runs, steps, burn, dt) = (16usize, 30_000u64, 4_000u64, 4e-4);
    let c = cfg(0.1, 4, dt, steps, burn, runs, false, Integrator::Euler, 8);
    let sim = LangevinSim::new(&c, None).unwrap();
    let modes = sim.modes();
    let start = sim.start();
    let per_run: Vec<(Vec<f64>, Vec<f64>, Vec<f64>)> = start
        .runs
        .into_iter()
        .map(|mut st| {
            let mut sp = sim.stepper();
            sp.load(&st);
            let mut mt = MultiTau::new(8, modes.len());
            let mut d2 = vec![0.0; modes.len()];
            let mut sample = vec![C::new(0.0, 0.0); modes.len()];
            for k in 1..=steps {
                assert!(sp.step(&mut st.rng), "blow-up at step {k}");
                if k > burn {
                    for (j, x) in sample.iter_mut().enumerate() {
                        *x = sp.observed(j);
                    }
                    mt.push(&sample, &sample);
                    for (a, b) in d2.iter_mut().zip(sp.drift_sq()) {
                        *a += b;
                    }
                }
            }
            let cs = mt.correlation();
            let count = (steps - burn) as f64;
            (
                cs.iter().map(|v| v[0]).collect(),
                cs.iter().map(|v| v[1]).collect(),
                d2.iter().map(|v| v / count).collect(),
            )
        })
        .collect();
    let mut chi2 = 0.0;
    for (j, &(x, y)) in modes.iter().enumerate() {
        let n2 = (x * x + y * y) as f64;
        let d: Vec<f64> = per_run
            .iter()
            .map(|(s, c1, d2)| (s[j] - c1[j]) / dt - n2 / 2.0 - dt / 2.0 * d2[j])
            .collect();
        let mean = d.iter().sum::<f64>() / runs as f64;
        let var = d.iter().map(|v| (v - mean).powi(2)).sum::<f64>() / (runs - 1) as f64;
        let pull = mean / (var / runs as f64).sqrt();
        assert!(
            pull.abs() < 5.0,
            "mode ({x},{y}): residual {mean} (pull {pull})"
        );
        chi2 += pull * pull;
    }
    // Student's t with 15 dof has ⟨t²⟩ = 15/13.
    let per_dof = chi2 / modes.len() as f64;
    assert!((0.4..2.2).contains(&per_dof), "χ²/dof = {per_dof}");
}

#[test]
fn resume_merge_and_thread_count_leave_the_correlations_exact() {
    let c = cfg(0.1, 3, 1e-3, 3_000, 500, 3, false, Integrator::ExpLm, 8);
    let (full, _) = simulate(&c, None, 1_000, &Quiet, &mut |_| Ok(())).unwrap();
    assert!(full.runs.iter().all(|r| r.corr.is_some()));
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
    let text = serde_json::to_string(&first.unwrap()).unwrap();
    let back: Checkpoint = serde_json::from_str(&text).unwrap();
    let (resumed, _) = simulate(&c, Some(back), 700, &Quiet, &mut |_| Ok(())).unwrap();
    assert_eq!(resumed, full, "resumed correlations differ");

    let mut a = c.clone();
    a.runs = 2;
    let mut b = c.clone();
    b.runs = 1;
    b.first_run = 2;
    let (ca, _) = simulate(&a, None, 1_000, &Quiet, &mut |_| Ok(())).unwrap();
    let (cb, _) = simulate(&b, None, 1_000, &Quiet, &mut |_| Ok(())).unwrap();
    assert_eq!(
        merge(vec![cb, ca]).unwrap(),
        full,
        "merged correlations differ"
    );

    let one = rayon::ThreadPoolBuilder::new()
        .num_threads(1)
        .build()
        .unwrap();
    let single = one.install(|| {
        simulate(&c, None, 1_000, &Quiet, &mut |_| Ok(()))
            .unwrap()
            .0
    });
    assert_eq!(single, full, "correlations depend on the thread count");
    assert_eq!(per_run(&single).unwrap(), per_run(&full).unwrap());
}

#[test]
fn resuming_without_the_correlations_the_checkpoint_has_is_refused() {
    let with = cfg(0.1, 2, 1e-3, 400, 10, 1, false, Integrator::Euler, 8);
    let mut without = with.clone();
    without.corr_lags = None;
    let (ck, _) = simulate(&without, None, 200, &Quiet, &mut |_| Ok(())).unwrap();
    let e = simulate(&with, Some(ck), 200, &Quiet, &mut |_| Ok(())).unwrap_err();
    assert_eq!(e.exit_code(), 2);
    assert!(e.to_string().contains("without correlations"), "{e}");
    for bad in [0usize, 2, 7, 512] {
        let mut c = with.clone();
        c.corr_lags = Some(bad);
        assert_eq!(c.validate().unwrap_err().exit_code(), 2, "p = {bad}");
    }
}

#[test]
fn a_run_too_short_for_a_decay_gives_no_rate_and_says_why() {
    // λ = 0.01 at |n| = 1: the slowest mode relaxes over 100 time units, the run lasts 2.
    let mut c = cfg(0.01, 2, 1e-2, 200, 10, 2, true, Integrator::Exp, 8);
    // Equilibrated from the start, so that C/S stays near e^{−0.02}.
    c.sce_start = true;
    let (ck, _) = simulate(&c, None, 200, &Quiet, &mut |_| Ok(())).unwrap();
    let corr = correlations(&ck, &[]).unwrap();
    let slow = corr.modes.iter().find(|m| m.n == [1, 0]).unwrap();
    assert!(slow.gamma_half.is_none() && slow.tau.is_none() && slow.nonexp.is_none());
    assert!(slow
        .gamma_half_reason
        .as_deref()
        .unwrap()
        .contains("too short"));
    let json = serde_json::to_value(slow).unwrap();
    assert!(json["gamma_half"].is_null() && json["gamma_half_reason"].is_string());
}

#[test]
fn the_rate_estimators_are_exact_for_an_exponential() {
    // On a multiple-tau-like grid: 0 … 15, then 16, 18, … and so on.
    let mut t = vec![0.0];
    let mut step = 1.0;
    while t.len() < 80 {
        let last = *t.last().unwrap();
        t.push(last + step);
        if t.len() % 8 == 0 {
            step *= 2.0;
        }
    }
    for rate in [0.003, 0.05, 0.7] {
        let c: Vec<f64> = t.iter().map(|x: &f64| 2.5 * (-rate * x).exp()).collect();
        let h = half_rate(&t, &c).unwrap();
        assert!((h / rate - 1.0).abs() < 1e-12, "half {h} vs {rate}");
        let tau = correlation_time(&t, &c).unwrap();
        assert!(
            (tau * rate - 1.0).abs() < 1e-9,
            "rate {rate}: tau {tau} vs {}",
            1.0 / rate
        );
    }
    // Two exponentials: tau is the weighted mean of the times, so nonexp > 0.
    let c: Vec<f64> = t
        .iter()
        .map(|x| 0.5 * (-0.5 * x).exp() + 0.5 * (-0.05 * x).exp())
        .collect();
    let tau = correlation_time(&t, &c).unwrap();
    let want = 0.5 / 0.5 + 0.5 / 0.05;
    // Piecewise-exponential quadrature is exact for one exponential only: 0.3 % here.
    assert!((tau / want - 1.0).abs() < 5e-3, "tau {tau} vs {want}");
    let initial = 0.5 * 0.5 + 0.5 * 0.05;
    assert!(initial * tau - 1.0 > 1.9, "nonexp {}", initial * tau - 1.0);
}

#[test]
fn the_correlator_keeps_to_the_ray_orbits_and_their_curves_are_those_of_correlating_every_mode() {
    // A checkpoint whose correlators record every mode (as before they kept to the ray orbits)
    // and one that records only the ray orbits, resumed from the same start: each mode's lag
    // sums see only that mode's values, so the ray modes' curves must agree bit for bit, and
    // the restricted correlator must be smaller.
    let c = cfg(0.1, 6, 2e-4, 3_000, 300, 2, false, Integrator::ExpLm, 8);
    let sim = LangevinSim::new(&c, None).unwrap();
    let start = sim.start();
    let all_modes = start.runs[0].xi.len();
    let kept = start.runs[0].corr.as_ref().unwrap().modes();
    assert!(kept < all_modes, "{kept} of {all_modes} modes correlated");
    let mut legacy = start.clone();
    for r in &mut legacy.runs {
        r.corr = Some(MultiTau::new(8, all_modes));
    }
    let (ck_new, _) = simulate(&c, Some(start), 1_000, &Quiet, &mut |_| Ok(())).unwrap();
    let (ck_old, _) = simulate(&c, Some(legacy), 1_000, &Quiet, &mut |_| Ok(())).unwrap();
    assert_eq!(
        ck_new.runs[0].sums, ck_old.runs[0].sums,
        "S sums must not depend on it"
    );
    let sce = fvk_sce::lattice::sce_gamma(&c.model().unwrap()).unwrap();
    let a = correlations(&ck_new, &sce).unwrap();
    let b = correlations(&ck_old, &sce).unwrap();
    assert!(!a.modes.is_empty());
    assert_eq!(a, b);
    // Every ray mode's orbit is recorded (the curves above exist), and nothing else is.
    let (_, raw) = per_run(&ck_new).unwrap();
    let with_curve = raw[0].iter().filter(|c| !c.is_empty()).count();
    assert_eq!(with_curve, kept);
}
