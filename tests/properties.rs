//! Identities that hold for every input, checked on random ones (proptest, fixed case counts so
//! the file runs in seconds): the lattice symmetries of Γ_n (inversion, the 90° rotation and the
//! reflection of both mode sets, for both closures), the Taylor series of A(g), B(g) against the branch roots for
//! small |g|, and the exact continuum Γ against the residual of the integral equation.

use approx::assert_relative_eq;
use fvk_sce::ab::{AbSeries, Branch, SeriesParams};
use fvk_sce::continuum::residual::relative_residual;
use fvk_sce::continuum::ExactGamma;
use fvk_sce::lattice::fft::FftOperator;
use fvk_sce::lattice::solve::{solve, LatticeParams};
use fvk_sce::lattice::LatticeProblem;
use fvk_sce::modes::{ModeKind, ModeSet};
use proptest::prelude::*;
use std::sync::OnceLock;
use std::time::Instant;

fn branch() -> &'static Branch {
    static B: OnceLock<Branch> = OnceLock::new();
    B.get_or_init(|| Branch::new().unwrap())
}

fn kind() -> impl Strategy<Value = ModeKind> {
    prop_oneof![Just(ModeKind::Square), Just(ModeKind::Disk)]
}

/// Γ on the (2N+1)² grid, solved to the default 1e-12 from the continuum guess.
fn lattice_gamma(g: f64, kind: ModeKind, n: usize) -> (ModeSet, Vec<f64>) {
    let ms = ModeSet::new(kind, n).unwrap();
    let p = LatticeProblem::new(g, ms.clone()).unwrap();
    let mut op = FftOperator::new(&p);
    let s = solve(&p, &mut op, LatticeParams::default(), Instant::now()).unwrap();
    (ms, s.gamma)
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(64))]

    /// Γ_n = Γ_{−n}, Γ is invariant under (x, y) → (−y, x) and (x, y) → (y, x): the solver
    /// does not impose them, the equation has them (both mode sets are symmetric).
    #[test]
    fn lattice_solution_has_the_lattice_symmetries(
        g in 0.0f64..2.0,
        kind in kind(),
        n in 2usize..8,
    ) {
        let (ms, gamma) = lattice_gamma(g, kind, n);
        let at = |x: i64, y: i64| gamma[ms.index(x, y)];
        for (x, y) in ms.modes() {
            let v = at(x, y);
            assert_relative_eq!(at(-x, -y), v, max_relative = 1e-11);
            assert_relative_eq!(at(-y, x), v, max_relative = 1e-11);
            assert_relative_eq!(at(y, x), v, max_relative = 1e-11);
        }
    }

    /// The same for the screened closure (THEORY.md §9): its bubble Π and kernel are built
    /// from the same cross products and moduli, so the equation keeps the symmetries.
    #[test]
    fn screened_solution_has_the_lattice_symmetries(
        g in 0.0f64..2.0,
        kind in kind(),
        n in 2usize..7,
    ) {
        let ms = ModeSet::new(kind, n).unwrap();
        let p = LatticeProblem::new(g, ms.clone()).unwrap();
        let gamma = fvk_sce::lattice::sce_gamma_with(&p, fvk_sce::lattice::Closure::Screened)
            .unwrap();
        let at = |x: i64, y: i64| gamma[ms.index(x, y)];
        for (x, y) in ms.modes() {
            let v = at(x, y);
            assert_relative_eq!(at(-x, -y), v, max_relative = 1e-11);
            assert_relative_eq!(at(-y, x), v, max_relative = 1e-11);
            assert_relative_eq!(at(y, x), v, max_relative = 1e-11);
            assert_relative_eq!(at(x, -y), v, max_relative = 1e-11);
        }
    }

    /// The order-20 series meets the roots within 1e-12 for |g| ≤ 0.187 (`fvk-sce series
    /// --help`); 0.15 leaves room.
    #[test]
    fn series_matches_the_roots_for_small_g(g in -0.15f64..0.15) {
        let b = branch();
        let r0 = b.solve(0.0).unwrap();
        let s = AbSeries::compute(SeriesParams { order: 20 }, r0.a, r0.b).unwrap();
        let (a, bb) = s.eval(g);
        let root = b.solve(g).unwrap();
        assert_relative_eq!(a, root.a, max_relative = 1e-11);
        assert_relative_eq!(bb, root.b, max_relative = 1e-11);
    }

    /// The exact Γ solves `eq:cont integ equ`: its relative residual by quadrature is at
    /// rounding level over the whole range of q.
    #[test]
    fn exact_continuum_gamma_has_no_residual(g in 0.0f64..3.0, lq in -6.0f64..0.0) {
        let q = 10f64.powf(lq);
        let ex = ExactGamma::new(g, 1.0);
        let u = |k: f64| ex.u(k);
        let r = relative_residual(&u, g, q);
        prop_assert!(r.abs() < 1e-12, "g = {}, q = {}: residual {:e}", g, q, r);
    }
}
