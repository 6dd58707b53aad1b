//! Speed of the Langevin simulator's kernels per N ∈ {8, 12, 20, 32}, each on a
//! stationary-looking field (the SCE Gaussian start): (a) the eight pruned transforms of the
//! cubic term alone, the floor; (b) the whole cubic term; (c) one whole step per integrator;
//! (d) the noise of one step (two normals per independent mode); and one correlator push. (a),
//! (b) and (c) in f64 and in f32. Plans and fields are built outside `b.iter`. Summarised in
//! docs/benchmarks.md, where step / transforms is the ratio the simulator's speed work drives
//! down.

use criterion::{criterion_group, criterion_main, BenchmarkId, Criterion};
use fvk_sce::langevin::correlator::MultiTau;
use fvk_sce::langevin::cubic::Cubic;
use fvk_sce::langevin::rng::Rng;
use fvk_sce::langevin::{Integrator, LangevinSim, Precision, SimConfig};
use fvk_sce::modes::{ModeKind, ModeSet};
use rustfft::num_complex::Complex;
use std::hint::black_box;

#[path = "../examples/common/step.rs"]
mod step;

type C = Complex<f64>;

/// The timed configuration at size `n` (examples/common/step.rs, which step_profile shares).
fn config(n: usize, integrator: Integrator, precision: Precision) -> SimConfig {
    step::step_config(n, integrator, precision, 1_000)
}

fn bench(c: &mut Criterion) {
    let mut group = c.benchmark_group("langevin");
    for n in [8usize, 12, 20, 32] {
        // The SCE is solved once per size and shared by every integrator's plan.
        let ms = ModeSet::new(ModeKind::Square, n).unwrap();
        let sce =
            fvk_sce::lattice::sce_gamma(&fvk_sce::model::Model::new(0.1, ms.clone()).unwrap())
                .unwrap();
        let sim = LangevinSim::new(
            &config(n, Integrator::ExpLm, Precision::F64),
            Some(sce.clone()),
        )
        .unwrap();
        let start = sim.start();
        let mut sp = sim.stepper();
        sp.load(&start.runs[0]);

        // The cubic term on the start field's half spectrum, and its transforms alone.
        let mut cubic = Cubic::new(&ms);
        let mut cubic32 = Cubic::<f32>::with_precision(&ms);
        let mut xi = vec![C::new(0.0, 0.0); cubic.spectrum_len()];
        for (j, &(x, y)) in sim.modes().iter().enumerate() {
            xi[cubic.index(x, y)] = sp.state(j);
            if y == 0 {
                xi[cubic.index(-x, 0)] = sp.state(j).conj();
            }
        }
        let mut out = vec![C::new(0.0, 0.0); xi.len()];
        cubic.eval(&xi, &mut out);
        cubic32.eval(&xi, &mut out);
        group.bench_with_input(BenchmarkId::new("transforms/f64", n), &n, |b, _| {
            b.iter(|| cubic.transforms_only())
        });
        group.bench_with_input(BenchmarkId::new("transforms/f32", n), &n, |b, _| {
            b.iter(|| cubic32.transforms_only())
        });
        group.bench_with_input(BenchmarkId::new("cubic/f64", n), &n, |b, _| {
            b.iter(|| cubic.eval(black_box(&xi), &mut out))
        });
        group.bench_with_input(BenchmarkId::new("cubic/f32", n), &n, |b, _| {
            b.iter(|| cubic32.eval(black_box(&xi), &mut out))
        });

        let normals = 2 * sim.modes().len();
        let mut rng = Rng::new(3);
        group.bench_with_input(BenchmarkId::new("noise", n), &n, |b, _| {
            b.iter(|| {
                let mut s = 0.0;
                for _ in 0..normals {
                    s += rng.normal();
                }
                black_box(s)
            })
        });

        for (integ, precision) in [
            (Integrator::Euler, Precision::F64),
            (Integrator::Exp, Precision::F64),
            (Integrator::Lm, Precision::F64),
            (Integrator::ExpLm, Precision::F64),
            (Integrator::Euler, Precision::F32),
            (Integrator::ExpLm, Precision::F32),
        ] {
            let sim = LangevinSim::new(&config(n, integ, precision), Some(sce.clone())).unwrap();
            let mut sp = sim.stepper();
            sp.load(&start.runs[0]);
            let mut rng = Rng::new(3);
            group.bench_with_input(
                BenchmarkId::new(format!("step/{}/{}", integ.name(), precision.name()), n),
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
