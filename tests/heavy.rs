//! Larger versions of the core checks (a few seconds in all).
//! They run with the rest of `cargo test --release`.

use fvk_sce::langevin::cubic::{triple_sum, Cubic};
use fvk_sce::langevin::rng::Rng;
use fvk_sce::langevin::sim::{moments, simulate, Integrator, Quiet, SimConfig};
use fvk_sce::lattice::fft::FftOperator;
use fvk_sce::lattice::naive::NaiveOperator;
use fvk_sce::lattice::{LatticeProblem, Operator};
use fvk_sce::modes::{ModeKind, ModeSet};
use rustfft::num_complex::Complex;

#[test]
fn cubic_term_equals_the_triple_sum_at_n_6() {
    for kind in [ModeKind::Square, ModeKind::Disk] {
        let ms = ModeSet::new(kind, 6).unwrap();
        let mut rng = Rng::new(3);
        let mut map = std::collections::HashMap::new();
        for (x, y) in ms.modes() {
            if y > 0 || (y == 0 && x > 0) {
                let v = Complex::new(rng.normal(), rng.normal());
                map.insert((x, y), v);
                map.insert((-x, -y), v.conj());
            }
        }
        let f = |x: i64, y: i64| map.get(&(x, y)).copied().unwrap_or_default();
        let mut cubic = Cubic::new(&ms);
        let mut xi = vec![Complex::new(0.0, 0.0); cubic.spectrum_len()];
        for (x, y) in ms.modes() {
            if y >= 0 {
                xi[cubic.index(x, y)] = f(x, y);
            }
        }
        let mut out = xi.clone();
        cubic.eval(&xi, &mut out);
        let reference = triple_sum(&ms, &f);
        let scale = reference.iter().map(|(_, v)| v.norm()).fold(0.0, f64::max);
        for ((x, y), v) in reference.into_iter().filter(|((_, y), _)| *y >= 0) {
            assert!(
                (out[cubic.index(x, y)] - v).norm() <= 1e-12 * scale,
                "{kind:?} ({x},{y})"
            );
        }
    }
}

#[test]
fn fft_operator_equals_the_direct_sum_at_n_16() {
    for kind in [ModeKind::Square, ModeKind::Disk] {
        let p = LatticeProblem::new(0.2, ModeSet::new(kind, 16).unwrap()).unwrap();
        let gamma = p.continuum_gamma();
        let (mut a, mut b) = (vec![0.0; gamma.len()], vec![0.0; gamma.len()]);
        NaiveOperator::new(&p).apply(&gamma, &mut a);
        FftOperator::new(&p).apply(&gamma, &mut b);
        for (x, y) in p.modes.modes() {
            let i = p.modes.index(x, y);
            assert!(((a[i] - b[i]) / a[i]).abs() < 1e-13);
        }
    }
}

#[test]
fn linear_limit_at_n_12_within_error_bars() {
    let c = SimConfig {
        g: 0.2,
        n: 12,
        modes: ModeKind::Square,
        dt: 0.02,
        steps: 60_000,
        burn_in: 1_000,
        runs: 8,
        seed: 11,
        integrator: Integrator::Exp,
        linear: true,
        first_run: 0,
        sce_start: false,
        corr_lags: None,
        precision: Default::default(),
        noise: Default::default(),
    };
    let (ck, _) = simulate(&c, None, 20_000, &Quiet, &mut |_| Ok(())).unwrap();
    let m = moments(&ck).unwrap();
    let mut beyond4 = 0;
    for (j, &(x, y)) in m.modes.iter().enumerate() {
        let expect = 1.0 / (2.0 * c.g * (x * x + y * y) as f64);
        if ((m.s[j] - expect) / m.s_err[j]).abs() > 4.0 {
            beyond4 += 1;
        }
    }
    // 312 modes, t-statistics with 7 degrees of freedom: P(|t| > 4) ≈ 0.5 %, so ~2 expected.
    assert!(beyond4 <= 8, "{beyond4} modes beyond 4 standard errors");
}
