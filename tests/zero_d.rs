//! The 0-D analogue of the SCE's closure (THEORY.md §8): the quadrature against its closed
//! forms at a = 0 and its b → 0 limit, the curve's dependence on φ alone, and a 0-D Langevin
//! run against the quadrature.

use fvk_sce::zero_d::{at_phi, closure_gamma, exact_moment, langevin_moment, point, Field};

#[test]
fn at_a_zero_the_quadrature_gives_the_gamma_function_closed_forms() {
    for b in [0.01f64, 1.0, 37.0] {
        // Real: ⟨x²⟩ = √(2/b) Γ(3/4)/Γ(1/4).
        let real = (2.0 / b).sqrt() * libm::tgamma(0.75) / libm::tgamma(0.25);
        let got = exact_moment(Field::Real, 0.0, b);
        assert!(
            (got / real - 1.0).abs() < 1e-12,
            "real b = {b}: {got} vs {real}"
        );
        // Complex: ⟨|ξ|²⟩ = 1/√(πb).
        let cx = 1.0 / (std::f64::consts::PI * b).sqrt();
        let got = exact_moment(Field::Complex, 0.0, b);
        assert!(
            (got / cx - 1.0).abs() < 1e-12,
            "complex b = {b}: {got} vs {cx}"
        );
    }
    // The ratios THEORY.md states: +17.1 % (real), 2/√π − 1 = +12.8 % (complex).
    let r = point(Field::Real, 0.0, 1.0);
    assert!(
        (r.excess - (12f64.sqrt() * libm::tgamma(0.75) / libm::tgamma(0.25) - 1.0)).abs() < 1e-12
    );
    assert!((r.excess - 0.1708).abs() < 5e-4 && (r.phi - 1.0).abs() < 1e-15);
    let c = point(Field::Complex, 0.0, 1.0);
    assert!((c.excess - (2.0 / std::f64::consts::PI.sqrt() - 1.0)).abs() < 1e-12);
}

#[test]
fn the_closure_is_exact_to_first_order_in_b() {
    // Without the cubic term both are the OU variance; for small b the excess is O(b²) = O(φ²).
    for field in [Field::Real, Field::Complex] {
        let lin = exact_moment(field, 2.0, 0.0);
        assert!((lin - 0.25).abs() < 1e-13, "{field:?}: {lin}");
        let small = [1e-2, 1e-3].map(|phi| at_phi(field, phi).excess);
        // Quadratic: a tenth of φ gives a hundredth of the excess.
        assert!(small[0].abs() < 1e-3, "{field:?}: {small:?}");
        let ratio = small[0] / small[1];
        assert!((60.0..140.0).contains(&ratio), "{field:?}: ratio {ratio}");
    }
}

#[test]
fn the_excess_depends_on_phi_alone() {
    // Rescaling x → x/s, t → t/s² maps (a, b) to (a s², b s⁴)·…: same φ, same excess.
    for field in [Field::Real, Field::Complex] {
        let p = point(field, 0.7, 0.3);
        let s2: f64 = 5.0;
        let q = point(field, 0.7 * s2, 0.3 * s2 * s2);
        assert!((p.phi - q.phi).abs() < 1e-14 && (p.excess - q.excess).abs() < 1e-12);
        let r = at_phi(field, p.phi);
        assert!((r.excess - p.excess).abs() < 1e-12, "{field:?}");
        assert!((closure_gamma(field, p.a, p.b) * (1.0 - p.phi) - p.a).abs() < 1e-12);
    }
}

#[test]
fn a_zero_d_langevin_run_agrees_with_the_quadrature() {
    for field in [Field::Real, Field::Complex] {
        // φ ≈ 0.9: the closure is 15 % (real) or 11 % (complex) below the exact value.
        let (a, b) = (0.1, 1.0);
        let (m, e) = langevin_moment(field, (a, b), 2e-3, (2_000_000, 5_000, 8), 9).unwrap();
        let want = exact_moment(field, a, b);
        assert!(
            ((m - want) / e).abs() < 5.0,
            "{field:?}: {m} ± {e} vs {want}"
        );
        // And it is not the closure's value: the two differ by many error bars.
        let closure = 0.5 / closure_gamma(field, a, b);
        assert!(
            ((m - closure) / e).abs() > 10.0,
            "{field:?}: {m} vs closure {closure}"
        );
    }
}
