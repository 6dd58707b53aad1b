//! Speed of the lattice SCE: one operator application (FFT and direct), full solves at N = 20
//! and 128 with the operator planned outside the timing, and the planning on its own. The
//! N-scaling up to 512 is in examples/lattice_scaling.rs (too slow for criterion's
//! repetitions). Summarised in docs/benchmarks.md.

use criterion::{criterion_group, criterion_main, BenchmarkId, Criterion};
use fvk_sce::lattice::fft::FftOperator;
use fvk_sce::lattice::naive::NaiveOperator;
use fvk_sce::lattice::solve::{solve, LatticeParams};
use fvk_sce::lattice::{LatticeProblem, Operator};
use fvk_sce::modes::{ModeKind, ModeSet};
use std::hint::black_box;
use std::time::Instant;

fn bench(c: &mut Criterion) {
    let mut group = c.benchmark_group("lattice/sweep");
    for n in [8usize, 20, 64] {
        let p = LatticeProblem::new(0.1, ModeSet::new(ModeKind::Square, n).unwrap()).unwrap();
        let gamma = p.continuum_gamma();
        let mut out = vec![0.0; gamma.len()];
        let mut op = FftOperator::new(&p);
        group.bench_with_input(BenchmarkId::new("fft", n), &n, |b, _| {
            b.iter(|| op.apply(black_box(&gamma), &mut out))
        });
        if n <= 20 {
            let mut nv = NaiveOperator::new(&p);
            group.bench_with_input(BenchmarkId::new("naive", n), &n, |b, _| {
                b.iter(|| nv.apply(black_box(&gamma), &mut out))
            });
        }
    }
    group.finish();

    let mut group = c.benchmark_group("lattice/solve_tol1e-12");
    group.sample_size(10);
    for (n, kind) in [
        (20usize, ModeKind::Square),
        (20, ModeKind::Disk),
        (128, ModeKind::Square),
    ] {
        let p = LatticeProblem::new(0.1, ModeSet::new(kind, n).unwrap()).unwrap();
        // Plan once outside the timing (habit 2): the solve reuses the operator's plans and
        // kernel spectra; `solve` overwrites all of its scratch, so repeats are independent.
        let mut op = FftOperator::new(&p);
        group.bench_with_input(BenchmarkId::new(format!("{kind:?}"), n), &n, |b, _| {
            b.iter(|| solve(&p, &mut op, LatticeParams::default(), Instant::now()).unwrap())
        });
    }
    group.finish();

    // The planning itself, timed on its own.
    let mut group = c.benchmark_group("lattice/fft_operator_new");
    for n in [20usize, 128] {
        let p = LatticeProblem::new(0.1, ModeSet::new(ModeKind::Square, n).unwrap()).unwrap();
        group.bench_with_input(BenchmarkId::new("square", n), &n, |b, _| {
            b.iter(|| FftOperator::new(black_box(&p)))
        });
    }
    group.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
