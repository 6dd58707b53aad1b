//! Speed of the (A, B) solver: building the branch, one point, a 1,000-point table, the series
//! to order 60. Results are summarised in docs/benchmarks.md.

use criterion::{criterion_group, criterion_main, BenchmarkId, Criterion};
use fvk_sce::ab::{AbSeries, AbTable, Branch, SeriesParams};
use std::hint::black_box;

fn bench(c: &mut Criterion) {
    c.bench_function("ab/branch_build", |b| b.iter(|| Branch::new().unwrap()));

    let branch = Branch::new().unwrap();
    let g_lo = branch.lower_fold().g;
    let g_hi = branch.upper_fold().g;
    let mut group = c.benchmark_group("ab/point");
    for g in [0.0, 0.1, 0.5, 0.9, 0.9119, -0.5] {
        group.bench_with_input(BenchmarkId::new("solve", g), &g, |b, &g| {
            b.iter(|| branch.solve(black_box(g)).unwrap())
        });
    }
    group.finish();

    let gs: Vec<f64> = (0..1000)
        .map(|i| g_lo + (g_hi - g_lo) * (i as f64 + 0.5) / 1000.0)
        .collect();
    c.bench_function("ab/table_1000_points_prebuilt_branch", |b| {
        b.iter(|| AbTable::compute(&branch, black_box(&gs), 4).unwrap())
    });
    c.bench_function("ab/table_1000_points_including_branch_build", |b| {
        b.iter(|| {
            let br = Branch::new().unwrap();
            AbTable::compute(&br, black_box(&gs), 4).unwrap()
        })
    });

    let p0 = branch.solve(0.0).unwrap();
    let mut group = c.benchmark_group("ab/series");
    for order in [4usize, 20, 60, 200] {
        group.bench_with_input(BenchmarkId::new("order", order), &order, |b, &order| {
            b.iter(|| AbSeries::compute(SeriesParams { order }, p0.a, p0.b).unwrap())
        });
    }
    group.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
