//! Speed of the lattice SCE: one operator application (FFT and direct), full solves at N = 20
//! and 128 with the operator planned outside the timing, and the planning on its own; for the
//! screened closure the bubble Π by both routes, one screened sweep, and screened solves from
//! the first order's solution. The N-scaling up to 512 is in examples/lattice_scaling.rs and
//! examples/screened_scaling.rs (too slow for criterion's repetitions). Summarised in
//! docs/benchmarks.md.

use criterion::{criterion_group, criterion_main, BenchmarkId, Criterion};
use fvk_sce::lattice::bubble::{self, Bubble, Route};
use fvk_sce::lattice::fft::FftOperator;
use fvk_sce::lattice::naive::NaiveOperator;
use fvk_sce::lattice::screened::ScreenedOperator;
use fvk_sce::lattice::solve::{solve, solve_from, LatticeParams};
use fvk_sce::lattice::{sce_gamma, LatticeProblem, Operator};
use fvk_sce::modes::{ModeKind, ModeSet};
use fvk_sce::observe::Quiet;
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

fn bench_screened(c: &mut Criterion) {
    // Π by each route at the first-order Γ: the measured crossover (bubble::CROSSOVER_N) lies
    // between 96 and 112.
    let mut group = c.benchmark_group("lattice/bubble");
    group.sample_size(10);
    for n in [20usize, 64, 128] {
        let p = LatticeProblem::new(0.1, ModeSet::new(ModeKind::Square, n).unwrap()).unwrap();
        let gamma = sce_gamma(&p).unwrap();
        let mut pi = vec![0.0; bubble::side(n).pow(2)];
        for route in [Route::Pairs, Route::Fft] {
            let mut b = Bubble::new(&p.modes, route, bubble::DEFAULT_RTOL);
            let name = format!("{route:?}").to_lowercase();
            group.bench_with_input(BenchmarkId::new(name, n), &n, |bch, _| {
                bch.iter(|| b.compute(&p, black_box(&gamma), &mut pi))
            });
        }
    }
    group.finish();

    // One screened sweep (Π by the route Route::for_n picks, six transforms).
    let mut group = c.benchmark_group("lattice/screened_sweep");
    group.sample_size(10);
    for n in [20usize, 64] {
        let p = LatticeProblem::new(0.1, ModeSet::new(ModeKind::Square, n).unwrap()).unwrap();
        let gamma = sce_gamma(&p).unwrap();
        let mut out = vec![0.0; gamma.len()];
        let mut op = ScreenedOperator::new(&p);
        let route = format!("{:?}", Route::for_n(n)).to_lowercase();
        group.bench_with_input(BenchmarkId::new(route, n), &n, |b, _| {
            b.iter(|| op.apply(black_box(&gamma), &mut out))
        });
    }
    group.finish();

    // The screened solve from the first-order solution (what `lattice --closure screened` adds
    // to the first order's solve), operator planned outside the timing.
    let mut group = c.benchmark_group("lattice/screened_solve_tol1e-12");
    group.sample_size(10);
    for (n, kind) in [
        (20usize, ModeKind::Square),
        (20, ModeKind::Disk),
        (64, ModeKind::Square),
    ] {
        let p = LatticeProblem::new(0.1, ModeSet::new(kind, n).unwrap()).unwrap();
        let first = sce_gamma(&p).unwrap();
        let mut op = ScreenedOperator::new(&p);
        group.bench_with_input(BenchmarkId::new(format!("{kind:?}"), n), &n, |b, _| {
            b.iter(|| {
                solve_from(
                    &p,
                    &mut op,
                    LatticeParams::default(),
                    &first,
                    Instant::now(),
                    &Quiet,
                )
                .unwrap()
            })
        });
    }
    group.finish();
}

criterion_group!(benches, bench, bench_screened);
criterion_main!(benches);
