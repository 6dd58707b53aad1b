//! The sampler of exp(−2E) (src/langevin/mala.rs) against exact answers: the linear model
//! (Gaussian, S = 1/(2g|n|⁴)), the N = 1 disk whose energy reduces to
//! g(r₁ + r₂) + ½ r₁r₂ (r = |ξ|²) so that ⟨r₁⟩ is a one-dimensional quadrature, and the N = 1
//! square (four coupled modes, phases matter) against an independent random-walk Metropolis
//! chain that uses only the energy. Also: resume is bit for bit, merge equals one job, and the
//! configuration refuses conserved noise and correlations.

use fvk_sce::analysis::sampling::SampleResult;
use fvk_sce::langevin::cubic::Cubic;
use fvk_sce::langevin::rng::Rng;
use fvk_sce::langevin::{merge, moments, Checkpoint, Integrator, LangevinSim, Quiet, SimConfig};
use fvk_sce::model::Noise;
use fvk_sce::modes::{ModeKind, ModeSet};
use rustfft::num_complex::Complex;

type C = Complex<f64>;

fn config(g: f64, n: usize, kind: ModeKind, integrator: Integrator, eps: f64) -> SimConfig {
    SimConfig {
        g,
        n,
        modes: kind,
        dt: eps,
        steps: 40_000,
        burn_in: 2_000,
        runs: 8,
        seed: 3,
        integrator,
        linear: false,
        first_run: 0,
        sce_start: true,
        corr_lags: None,
        precision: Default::default(),
        noise: Noise::White,
    }
}

fn run(cfg: &SimConfig) -> Checkpoint {
    let plan = LangevinSim::new(cfg, None)
        .unwrap()
        .with_autocorr(16)
        .unwrap();
    plan.run(None, cfg.steps, &Quiet, &mut |_| Ok(()))
        .unwrap()
        .0
}

fn result(ck: &Checkpoint) -> SampleResult {
    let sce = fvk_sce::lattice::sce_gamma(&ck.config.model().unwrap()).unwrap();
    SampleResult::from_parts(ck, &sce, (0.2, -0.2), 1, 1.0).unwrap()
}

/// Largest |S_mode − exact|/err over the independent modes.
fn worst_pull(ck: &Checkpoint, exact: impl Fn(i64, i64) -> f64) -> f64 {
    let m = moments(ck).unwrap();
    m.modes
        .iter()
        .enumerate()
        .map(|(j, &(x, y))| ((m.s_mode[j] - exact(x, y)) / m.s_mode_err[j]).abs())
        .fold(0.0, f64::max)
}

#[test]
fn the_linear_model_is_sampled_exactly_and_the_exponential_proposal_is_always_accepted() {
    for (integrator, eps) in [(Integrator::MalaExp, 1.0), (Integrator::Mala, 0.02)] {
        let mut c = config(0.5, 3, ModeKind::Square, integrator, eps);
        c.linear = true;
        c.sce_start = false;
        let ck = run(&c);
        let r = result(&ck);
        let acc = r.acceptance.unwrap();
        // The exponential step is the exact OU transition of the Gaussian: its MH ratio is 1
        // up to rounding. The Euler step's bias at ε = 0.02 is small: acceptance near 1.
        if integrator == Integrator::MalaExp {
            assert!(acc > 1.0 - 1e-9, "{acc}");
        } else {
            assert!(acc > 0.98 && acc < 1.0, "{acc}");
        }
        // 24 modes, pulls t-distributed with 7 dof: P(|t| > 6) ≈ 5e-4 per mode.
        let pull = worst_pull(&ck, |x, y| {
            let n2 = (x * x + y * y) as f64;
            1.0 / (2.0 * c.g * n2 * n2)
        });
        assert!(pull < 6.0, "{integrator:?}: worst pull {pull}");
        // At ε = 1 the exponential proposal is an AR(1) with ρ = e^{−1} per mode; |ξ|²'s
        // autocorrelation is ρ²ᵏ, so τ_int = ½ + ρ²/(1 − ρ²) = 0.6565.
        if integrator == Integrator::MalaExp {
            let rho2 = (-2.0f64).exp();
            let want = 0.5 + rho2 / (1.0 - rho2);
            for o in &r.autocorrelation {
                assert!(o.window_ok);
                assert!((o.tau - want).abs() < 4.0 * o.tau_err, "{o:?} vs {want}");
            }
        }
    }
}

/// ⟨|ξ₁|²⟩ on the N = 1 disk: with r = |ξ|² (d²ξ = π dr) and E = g(r₁ + r₂) + ½r₁r₂ the r₂
/// integral is 1/(2g + r₁), so ⟨r₁⟩ = ∫ r e^{−2gr}/(2g + r) dr / ∫ e^{−2gr}/(2g + r) dr,
/// by composite Simpson in u = ln(2g + r) (both integrands smooth there).
fn disk1_exact(g: f64) -> f64 {
    let (a, b) = ((2.0 * g).ln(), (2.0 * g + 60.0 / g).ln());
    let n = 200_000;
    let h = (b - a) / n as f64;
    let (mut z, mut m) = (0.0, 0.0);
    for i in 0..=n {
        let u = a + i as f64 * h;
        let r = u.exp() - 2.0 * g;
        // dr/(2g + r) = du.
        let w = (if i == 0 || i == n {
            1.0
        } else if i % 2 == 1 {
            4.0
        } else {
            2.0
        }) * h
            / 3.0;
        let f = (-2.0 * g * r).exp();
        z += w * f;
        m += w * f * r;
    }
    m / z
}

#[test]
fn the_n1_disk_energy_is_g_r_plus_half_r1_r2() {
    // The reduction the quadrature uses, from the library's own energy.
    let ms = ModeSet::new(ModeKind::Disk, 1).unwrap();
    let mut cubic = Cubic::new(&ms);
    let (x1, x2) = (C::new(0.7, -0.4), C::new(-1.1, 0.3));
    let mut xi = vec![C::new(0.0, 0.0); cubic.spectrum_len()];
    xi[cubic.index(1, 0)] = x1;
    xi[cubic.index(-1, 0)] = x1.conj();
    xi[cubic.index(0, 1)] = x2;
    let mut out = xi.clone();
    let e4 = cubic.eval_with_energy(&xi, &mut out);
    let want = 0.5 * x1.norm_sqr() * x2.norm_sqr();
    assert!((e4 / want - 1.0).abs() < 1e-13, "{e4} vs {want}");
}

#[test]
fn the_n1_disk_matches_quadrature_for_both_proposals() {
    for g in [0.05, 0.5] {
        let exact = disk1_exact(g);
        for (integrator, eps) in [(Integrator::MalaExp, 0.5), (Integrator::Mala, 0.3)] {
            let c = config(g, 1, ModeKind::Disk, integrator, eps);
            let ck = run(&c);
            let m = moments(&ck).unwrap();
            // Both modes are one orbit: S is their common value.
            let (s, e) = (m.s[0], m.s_err[0]);
            assert!(
                (s - exact).abs() < 5.0 * e,
                "g {g} {integrator:?}: {s} ± {e} vs {exact}"
            );
            // Not the uncoupled value: the quartic term matters at these g.
            assert!((s - 1.0 / (2.0 * g)).abs() > 10.0 * e);
        }
    }
}

/// A random-walk Metropolis reference for exp(−2E) on the N = 1 square that uses only the
/// energy (no gradient, no preconditioner): returns ⟨|ξ_n|²⟩ per independent mode and the
/// standard error from 20 batches.
fn rwm_square1(g: f64, steps: usize, seed: u64) -> (Vec<(i64, i64)>, Vec<f64>, Vec<f64>) {
    let ms = ModeSet::new(ModeKind::Square, 1).unwrap();
    let mut cubic = Cubic::new(&ms);
    let half: Vec<(usize, i64, i64)> = cubic.half_modes().to_vec();
    let mirror: Vec<Option<usize>> = half
        .iter()
        .map(|&(_, x, y)| (y == 0).then(|| cubic.index(-x, 0)))
        .collect();
    let energy = |cubic: &mut Cubic, f: &[C], out: &mut Vec<C>| -> f64 {
        let e2: f64 = half
            .iter()
            .map(|&(i, x, y)| g * ((x * x + y * y) as f64).powi(2) * f[i].norm_sqr())
            .sum();
        e2 + cubic.eval_with_energy(f, out)
    };
    let mut rng = Rng::new(seed);
    let mut xi = vec![C::new(0.0, 0.0); cubic.spectrum_len()];
    let mut out = xi.clone();
    let mut e = energy(&mut cubic, &xi, &mut out);
    let k = half.len();
    let batches = 20;
    let per = steps / batches;
    let mut sums = vec![vec![0.0; k]; batches];
    let burn = steps / 10;
    // Step 0.6/√(g|n|⁴ + 1) per component: an acceptance near 0.3 at these g.
    let sd: Vec<f64> = half
        .iter()
        .map(|&(_, x, y)| 0.6 / (g * ((x * x + y * y) as f64).powi(2) + 1.0).sqrt())
        .collect();
    let mut prop = xi.clone();
    for s in 0..burn + steps {
        prop.copy_from_slice(&xi);
        for (j, &(i, _, _)) in half.iter().enumerate() {
            prop[i] += C::new(rng.normal(), rng.normal()) * sd[j];
            if let Some(p) = mirror[j] {
                prop[p] = prop[i].conj();
            }
        }
        let e1 = energy(&mut cubic, &prop, &mut out);
        if rng.uniform().ln() < -2.0 * (e1 - e) {
            std::mem::swap(&mut xi, &mut prop);
            e = e1;
        }
        if s >= burn {
            let b = ((s - burn) / per).min(batches - 1);
            for (j, &(i, _, _)) in half.iter().enumerate() {
                sums[b][j] += xi[i].norm_sqr();
            }
        }
    }
    let means: Vec<Vec<f64>> = sums
        .iter()
        .map(|b| b.iter().map(|x| x / per as f64).collect())
        .collect();
    let mut mean = vec![0.0; k];
    let mut err = vec![0.0; k];
    for j in 0..k {
        let m = means.iter().map(|b| b[j]).sum::<f64>() / batches as f64;
        let v = means.iter().map(|b| (b[j] - m).powi(2)).sum::<f64>() / (batches - 1) as f64;
        mean[j] = m;
        err[j] = (v / batches as f64).sqrt();
    }
    (half.iter().map(|&(_, x, y)| (x, y)).collect(), mean, err)
}

#[test]
fn the_n1_square_matches_an_independent_random_walk_metropolis() {
    let g = 0.1;
    let (modes, s_ref, e_ref) = rwm_square1(g, 2_000_000, 17);
    for (integrator, eps) in [(Integrator::MalaExp, 0.4), (Integrator::Mala, 0.3)] {
        let mut c = config(g, 1, ModeKind::Square, integrator, eps);
        c.steps = 100_000;
        let ck = run(&c);
        let m = moments(&ck).unwrap();
        for (j, mode) in modes.iter().enumerate() {
            let i = m.modes.iter().position(|x| x == mode).unwrap();
            let (s, e) = (m.s_mode[i], m.s_mode_err[i]);
            let z = (s - s_ref[j]) / (e * e + e_ref[j] * e_ref[j]).sqrt();
            assert!(
                z.abs() < 5.0,
                "{integrator:?} {mode:?}: {s} ± {e} vs RWM {} ± {}",
                s_ref[j],
                e_ref[j]
            );
        }
    }
}

#[test]
fn a_sample_resumes_bit_for_bit_and_merges_into_one_job() {
    let mut c = config(0.1, 2, ModeKind::Square, Integrator::MalaExp, 0.3);
    c.steps = 3_000;
    c.burn_in = 500;
    c.runs = 3;
    let plan = LangevinSim::new(&c, None)
        .unwrap()
        .with_autocorr(8)
        .unwrap();
    let (whole, _) = plan.run(None, 3_000, &Quiet, &mut |_| Ok(())).unwrap();
    // Interrupted after the first chunk (1,000 proposals), resumed from that checkpoint.
    let mut first = None;
    let _ = plan.run(None, 1_000, &Quiet, &mut |ck| {
        if first.is_none() {
            first = Some(ck.clone());
        }
        Ok(())
    });
    let (resumed, _) = plan.run(first, 1_000, &Quiet, &mut |_| Ok(())).unwrap();
    assert_eq!(resumed, whole);
    // Runs 0–1 and run 2 as separate jobs merge into the three-run job, state for state.
    let mut a = c.clone();
    a.runs = 2;
    let mut b = c.clone();
    b.runs = 1;
    b.first_run = 2;
    let job = |cfg: &SimConfig| {
        let p = LangevinSim::new(cfg, None)
            .unwrap()
            .with_autocorr(8)
            .unwrap();
        p.run(None, 3_000, &Quiet, &mut |_| Ok(())).unwrap().0
    };
    let merged = merge(vec![job(&b), job(&a)]).unwrap();
    assert_eq!(merged, whole);
    assert_eq!(result(&merged).acceptance, result(&whole).acceptance);
}

#[test]
fn the_sampler_refuses_conserved_noise_and_correlations() {
    let mut c = config(0.1, 2, ModeKind::Square, Integrator::Mala, 0.3);
    c.noise = Noise::Conserved;
    let e = c.validate().unwrap_err().to_string();
    assert!(e.contains("noise") && e.contains("white"), "{e}");
    let mut c = config(0.1, 2, ModeKind::Square, Integrator::Mala, 0.3);
    c.corr_lags = Some(16);
    assert!(c.validate().is_err());
    let mut c = config(0.1, 2, ModeKind::Square, Integrator::Mala, 2.5);
    c.dt = 2.5;
    assert!(c.validate().is_err(), "Euler MALA needs ε < 2");
    let mut c = config(0.1, 2, ModeKind::Square, Integrator::MalaExp, 2.5);
    c.dt = 2.5;
    assert!(c.validate().is_ok(), "the exponential proposal takes any ε");
}
