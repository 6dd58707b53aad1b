//! The library at its edges: the exact continuum Γ at couplings whose intermediate z₁ = 4g/√(3π)
//! overflows, run streams at huge first-run indices, and long loops that stop when their
//! observer asks (what Ctrl-C in Python goes through), keeping what they finished.

use fvk_sce::continuum::ExactGamma;
use fvk_sce::langevin::{simulate, Checkpoint, Integrator, LangevinSim, Observe, Quiet, SimConfig};
use fvk_sce::modes::ModeKind;
use fvk_sce::Error;
use std::sync::atomic::{AtomicU64, Ordering};

#[test]
fn the_exact_gamma_is_finite_wherever_g_is() {
    // For z ≫ 1, erfcx(z) = 1/(√π z)(1 − 1/(2z²) + …) and z = z₁ − 2 ln x/z₁, so
    // Γ = (√3/4) x⁴/erfcx(z) = g x⁴ (1 + O(z₁⁻²)): the closed form at large g.
    for g in [1e150, 1e299, 1e301, 1e307, 1e308, f64::MAX] {
        let ex = ExactGamma::new(g, 1.0);
        for x in [1.0, 0.5, 1e-3, 1e-100] {
            let gamma = ex.gamma(x);
            let want = g * x.powi(4);
            assert!(gamma.is_finite(), "g = {g:e}, q = {x}: {gamma}");
            if want.is_normal() {
                assert!(
                    (gamma / want - 1.0).abs() < 1e-13,
                    "g = {g:e}, q = {x}: {gamma:e}"
                );
            }
            let ln = ex.ln_gamma(x);
            assert!(
                (ln - (g.ln() + 4.0 * x.ln())).abs() < 1e-12 * ln.abs().max(1.0),
                "g = {g:e}, q = {x}: ln {ln}"
            );
        }
        assert!((ex.gamma_at_cutoff() / g - 1.0).abs() < 1e-13);
        // Γ′(Λ) = 4g/Λ, itself a double only below g = MAX/4.
        if (4.0 * g).is_finite() {
            assert!((ex.dgamma(1.0) / (4.0 * g) - 1.0).abs() < 1e-13);
        }
    }
}

fn cfg(first_run: usize) -> SimConfig {
    SimConfig {
        g: 0.5,
        n: 3,
        modes: ModeKind::Square,
        dt: 1e-3,
        steps: 4_000,
        burn_in: 1_000,
        runs: 2,
        seed: 9,
        integrator: Integrator::Euler,
        linear: false,
        first_run,
        sce_start: false,
        corr_lags: None,
        precision: Default::default(),
        noise: Default::default(),
    }
}

#[test]
fn a_job_far_along_the_streams_starts_at_once_and_merges_exactly() {
    // Runs 2⁴⁰ and 2⁴⁰ + 1 of the seed: as two one-run jobs or one two-run job, the same runs.
    let far = 1usize << 40;
    let (both, _) = simulate(&cfg(far), None, 4_000, &Quiet, &mut |_| Ok(())).unwrap();
    let mut one = cfg(far);
    one.runs = 1;
    let (a, _) = simulate(&one, None, 4_000, &Quiet, &mut |_| Ok(())).unwrap();
    one.first_run = far + 1;
    let (b, _) = simulate(&one, None, 4_000, &Quiet, &mut |_| Ok(())).unwrap();
    let merged = fvk_sce::langevin::merge(vec![b, a]).unwrap();
    assert_eq!(merged, both);
    // The last run index there is, and one past it.
    let mut last = cfg(usize::MAX - 2);
    last.steps = 1_100;
    assert!(simulate(&last, None, 4_000, &Quiet, &mut |_| Ok(())).is_ok());
    last.first_run = usize::MAX - 1;
    let e = simulate(&last, None, 4_000, &Quiet, &mut |_| Ok(())).unwrap_err();
    assert_eq!(e.exit_code(), 2);
    assert!(e.to_string().contains("first_run"), "{e}");
}

/// Asks to stop once it has seen `after` steps.
struct StopAfter {
    after: u64,
    seen: AtomicU64,
}

impl Observe for StopAfter {
    fn advance(&self, steps: u64) {
        self.seen.fetch_add(steps, Ordering::Relaxed);
    }

    fn sweep(&self, _sweep: usize, _residual: f64) {
        self.seen.fetch_add(1, Ordering::Relaxed);
    }

    fn interrupted(&self) -> bool {
        self.seen.load(Ordering::Relaxed) >= self.after
    }
}

#[test]
fn a_run_asked_to_stop_stops_within_its_chunk_and_resumes_to_the_same_result() {
    let c = cfg(0);
    let (whole, _) = simulate(&c, None, 4_000, &Quiet, &mut |_| Ok(())).unwrap();
    let stop = StopAfter {
        after: 3_000,
        seen: AtomicU64::new(0),
    };
    let mut saved: Option<Checkpoint> = None;
    // One chunk of the whole run: the stop comes inside it, after 2 × 1500 steps.
    let e = LangevinSim::new(&c, None)
        .unwrap()
        .run(None, 4_000, &stop, &mut |ck| {
            saved = Some(ck.clone());
            Ok(())
        })
        .unwrap_err();
    assert!(matches!(e, Error::Interrupted), "{e}");
    let saved = saved.expect("the part run is saved before stopping");
    assert!(saved.runs.iter().all(|r| r.step > 0 && r.step < c.steps));
    saved
        .validate(fvk_sce::error::Param::Resume, "saved")
        .unwrap();
    let (resumed, _) = simulate(&c, Some(saved), 4_000, &Quiet, &mut |_| Ok(())).unwrap();
    assert_eq!(resumed, whole);
}

#[test]
fn a_lattice_solve_and_a_validity_set_up_stop_when_asked() {
    let model = fvk_sce::model::Model::of(0.1, ModeKind::Square, 8).unwrap();
    let mut op = fvk_sce::lattice::fft::FftOperator::new(&model);
    let stop = StopAfter {
        after: 2,
        seen: AtomicU64::new(0),
    };
    let r = fvk_sce::lattice::solve::solve_observed(
        &model,
        &mut op,
        Default::default(),
        std::time::Instant::now(),
        &stop,
    );
    assert!(matches!(r, Err(Error::Interrupted)));
    assert_eq!(
        stop.seen.load(Ordering::Relaxed),
        2,
        "stopped at the third sweep"
    );
    let p = fvk_sce::validity::ValidityParams::default();
    let stop = StopAfter {
        after: 0,
        seen: AtomicU64::new(0),
    };
    let r = fvk_sce::validity::Plan::with_noise_observed(&p, Default::default(), &stop);
    assert!(matches!(r, Err(Error::Interrupted)));
}
