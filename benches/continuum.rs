//! Speed of the continuum solvers: the exact Γ(q) per point (normal range and log-space range),
//! shoot-log to 1e-10, shoot-q to 1e-8. Summarised in docs/benchmarks.md.

use criterion::{criterion_group, criterion_main, BenchmarkId, Criterion};
use fvk_sce::continuum::shooting::{shoot_log, shoot_q, ShootingParams};
use fvk_sce::continuum::{log_grid, ContinuumParams, ExactGamma};
use std::hint::black_box;

fn bench(c: &mut Criterion) {
    let mut group = c.benchmark_group("continuum/exact_point");
    for (name, g, q) in [
        ("g0.1_q0.5", 0.1, 0.5),
        ("g0.1_q0.9999", 0.1, 0.9999),
        ("g0.1_q1e-3", 0.1, 1e-3),
        ("g0.1_q1e-200_log", 0.1, 1e-200),
        ("g1e6_q0.5_log", 1e6, 0.5),
    ] {
        let ex = ExactGamma::new(g, 1.0);
        group.bench_with_input(BenchmarkId::new("gamma", name), &q, |b, &q| {
            b.iter(|| ex.gamma(black_box(q)))
        });
    }
    group.finish();

    let ex = ExactGamma::new(0.1, 1.0);
    let qs = log_grid(1e-6, 1.0, 1000);
    c.bench_function("continuum/exact_1000_points", |b| {
        b.iter(|| qs.iter().map(|&q| ex.gamma(black_box(q))).sum::<f64>())
    });

    let mut group = c.benchmark_group("continuum/shooting");
    group.sample_size(30);
    for g in [0.0, 0.1, 0.9] {
        let p = ContinuumParams::new(g, 1.0).unwrap();
        let grid = log_grid(1e-6, 1.0, 200);
        let top = log_grid(0.3, 1.0, 20);
        group.bench_with_input(BenchmarkId::new("shoot_log_tol1e-10", g), &p, |b, &p| {
            let prm = ShootingParams {
                tol: 1e-10,
                ..Default::default()
            };
            b.iter(|| shoot_log(p, black_box(&grid), prm).unwrap())
        });
        group.bench_with_input(BenchmarkId::new("shoot_q_tol1e-8", g), &p, |b, &p| {
            let prm = ShootingParams {
                tol: 1e-8,
                ..Default::default()
            };
            b.iter(|| shoot_q(p, black_box(&top), prm).unwrap())
        });
    }
    group.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
