//! Speed of the Langevin simulator's kernels: one pseudo-spectral cubic-term evaluation, one
//! whole step per integrator, and one correlator push, per N ∈ {8, 12, 20}, each on a
//! stationary-looking field (the SCE Gaussian start). Plans and fields are built outside
//! `b.iter`. Summarised in docs/benchmarks.md.

use criterion::{criterion_group, criterion_main, BenchmarkId, Criterion};
use fvk_sce::langevin::correlator::MultiTau;
use fvk_sce::langevin::cubic::Cubic;
use fvk_sce::langevin::rng::Rng;
use fvk_sce::langevin::stepper::Stepper;
use fvk_sce::langevin::{Integrator, LangevinSim, SimConfig};
use fvk_sce::modes::{ModeKind, ModeSet};
use rustfft::num_complex::Complex;
use std::hint::black_box;

type C = Complex<f64>;

/// The report's configuration at size `n` (exp-lm, SCE start).
fn config(n: usize, integrator: Integrator) -> SimConfig {
    SimConfig {
        g: 0.1,
        n,
        modes: ModeKind::Square,
        dt: 1e-6,
        steps: 1_000,
        burn_in: 0,
        runs: 1,
        seed: 1,
        integrator,
        linear: false,
        first_run: 0,
        sce_start: true,
        corr_lags: None,
    }
}

fn bench(c: &mut Criterion) {
    let mut group = c.benchmark_group("langevin");
    for n in [8usize, 12, 20] {
        // The SCE is solved once per size and shared by every integrator's plan.
        let ms = ModeSet::new(ModeKind::Square, n).unwrap();
        let sce = fvk_sce::lattice::sce_gamma(0.1, &ms).unwrap();
        let sim = LangevinSim::new(&config(n, Integrator::ExpLm), Some(sce.clone())).unwrap();
        let start = sim.start();
        let mut sp = Stepper::new(&sim);
        sp.load(&start.runs[0]);

        // The cubic term on the start field's half spectrum.
        let mut cubic = Cubic::new(&ms);
        let mut xi = vec![C::new(0.0, 0.0); cubic.spectrum_len()];
        for (j, &(x, y)) in sim.modes().iter().enumerate() {
            xi[cubic.index(x, y)] = sp.state(j);
            if y == 0 {
                xi[cubic.index(-x, 0)] = sp.state(j).conj();
            }
        }
        let mut out = vec![C::new(0.0, 0.0); xi.len()];
        group.bench_with_input(BenchmarkId::new("cubic", n), &n, |b, _| {
            b.iter(|| cubic.eval(black_box(&xi), &mut out))
        });

        for integ in [
            Integrator::Euler,
            Integrator::Exp,
            Integrator::Lm,
            Integrator::ExpLm,
        ] {
            let sim = LangevinSim::new(&config(n, integ), Some(sce.clone())).unwrap();
            let mut sp = Stepper::new(&sim);
            sp.load(&start.runs[0]);
            let mut rng = Rng::new(3);
            group.bench_with_input(
                BenchmarkId::new(format!("step/{}", integ.name()), n),
                &n,
                |b, _| b.iter(|| black_box(sp.step(&mut rng))),
            );
        }

        let modes = sim.modes().len();
        let mut mt = MultiTau::new(16, modes);
        let sample: Vec<C> = (0..modes).map(|j| sp.state(j)).collect();
        group.bench_with_input(BenchmarkId::new("correlator_push", n), &n, |b, _| {
            b.iter(|| mt.push(black_box(&sample), black_box(&sample)))
        });
    }
    group.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
