//! The (A, B) solver against independent routes: the explicit parametrisation by A, the fold as
//! the maximum of g(A), a complex Cauchy integral for the Taylor coefficients, the paper's
//! published numbers, and the matching condition behind "A alone".

// Reference values are quoted with all the digits mpmath gave.
#![allow(clippy::excessive_precision)]

use fvk_sce::ab::{
    a_alone, derivatives, explicit_branch_point, residual, AbSeries, AbTable, Branch, SeriesParams,
    C1,
};
use fvk_sce::Error;
use nalgebra::Complex;

fn rel(x: f64, y: f64) -> f64 {
    ((x - y) / y).abs()
}

#[test]
fn c1_is_16_over_sqrt_3pi() {
    let exact = 16.0 / (3.0 * std::f64::consts::PI).sqrt();
    assert!(rel(C1, exact) < 2e-16, "{C1} vs {exact}");
}

#[test]
fn analytic_derivatives_match_central_differences() {
    for &(a, b, g) in &[(0.14, -0.26, 0.0), (0.5, -0.15, 0.6), (0.003, -0.85, -0.55)] {
        let d = derivatives(a, b, g);
        let h = 1e-6 * a;
        let fd = |da: f64, db: f64, dg: f64, h: f64| {
            let p = residual(a + da * h, b + db * h, g + dg * h);
            let m = residual(a - da * h, b - db * h, g - dg * h);
            [(p[0] - m[0]) / (2.0 * h), (p[1] - m[1]) / (2.0 * h)]
        };
        let (fa, fb, fg) = (
            fd(1.0, 0.0, 0.0, h),
            fd(0.0, 1.0, 0.0, h),
            fd(0.0, 0.0, 1.0, h),
        );
        for (an, num) in [
            (d.f1[0], fa[0]),
            (d.f1[1], fb[0]),
            (d.f1[2], fg[0]),
            (d.f2[0], fa[1]),
            (d.f2[1], fb[1]),
        ] {
            assert!((an - num).abs() <= 1e-6 * (1.0 + an.abs()), "{an} vs {num}");
        }
        let det = |a: f64, b: f64, g: f64| derivatives(a, b, g).det;
        let dd = [
            (det(a + h, b, g) - det(a - h, b, g)) / (2.0 * h),
            (det(a, b + h, g) - det(a, b - h, g)) / (2.0 * h),
            (det(a, b, g + h) - det(a, b, g - h)) / (2.0 * h),
        ];
        for (an, num) in d.det_grad.iter().zip(dd) {
            assert!((an - num).abs() <= 1e-5 * (1.0 + an.abs()), "{an} vs {num}");
        }
    }
}

/// The physical root at g = 0 is where g(A) of the explicit parametrisation vanishes: found by
/// bisection, independent of Newton.
fn explicit_root_g0() -> (f64, f64) {
    let (mut lo, mut hi) = (0.1, 0.2);
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        if explicit_branch_point(mid).unwrap().g < 0.0 {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    let p = explicit_branch_point(0.5 * (lo + hi)).unwrap();
    (p.a, p.b)
}

#[test]
fn root_at_g0_is_the_papers_and_the_explicit_one() {
    let branch = Branch::new().unwrap();
    let p = branch.solve(0.0).unwrap();
    let (a, b) = explicit_root_g0();
    assert!(
        rel(p.a, a) < 1e-13 && rel(p.b, b) < 1e-13,
        "{p:?} vs {a}, {b}"
    );
    // THEORY.md §4: A ≈ 0.1374, B ≈ −0.2654.
    assert!((p.a - 0.1374).abs() < 5e-5 && (p.b + 0.2654).abs() < 5e-5);
}

/// Fold of the explicit curve: the A where dg/dA = 0, i.e. 2A(8 + 10B + (10A − 1)B′) = N with
/// B′ = −F2_A/F2_B and N = (8A − 1) + (10A − 1)B, by bisection on the sign change.
fn explicit_fold(lo: f64, hi: f64) -> (f64, f64, f64) {
    let h = |a: f64| {
        let p = explicit_branch_point(a).unwrap();
        let d = derivatives(a, p.b, p.g);
        let bp = -d.f2[0] / d.f2[1];
        let n = (8.0 * a - 1.0) + (10.0 * a - 1.0) * p.b;
        2.0 * a * (8.0 + 10.0 * p.b + (10.0 * a - 1.0) * bp) - n
    };
    let (mut lo, mut hi) = (lo, hi);
    let slo = h(lo).signum();
    assert!(slo != h(hi).signum(), "no sign change of dg/dA");
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        if h(mid).signum() == slo {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    let p = explicit_branch_point(0.5 * (lo + hi)).unwrap();
    (p.g, p.a, p.b)
}

#[test]
fn folds_match_the_extrema_of_the_explicit_curve() {
    let branch = Branch::new().unwrap();
    let up = branch.upper_fold();
    let (g, a, b) = explicit_fold(0.5, 1.2);
    assert!(rel(up.g, g) < 1e-13, "g {} vs {g}", up.g);
    assert!(rel(up.a, a) < 1e-12, "A {} vs {a}", up.a);
    assert!(rel(up.b, b) < 1e-12, "B {} vs {b}", up.b);
    // The paper: "ceases to exist for values of g greater than roughly 0.912".
    assert!((up.g - 0.912).abs() < 5e-4);

    let lo = branch.lower_fold();
    let (g, a, b) = explicit_fold(1e-4, 0.02);
    assert!(rel(lo.g, g) < 1e-13, "g {} vs {g}", lo.g);
    assert!(rel(lo.a, a) < 1e-12, "A {} vs {a}", lo.a);
    assert!(rel(lo.b, b) < 1e-12, "B {} vs {b}", lo.b);
    assert!(up.residual < 1e-13 && lo.residual < 1e-13);
}

#[test]
fn roots_agree_with_the_explicit_parametrisation_along_the_whole_branch() {
    let branch = Branch::new().unwrap();
    let (lo, up) = (branch.lower_fold(), branch.upper_fold());
    let mut worst: f64 = 0.0;
    let n = 2000;
    for i in 1..n {
        // Uniform in ln A covers the lower fold's neighbourhood (A ≈ 0.002) as well as the upper.
        let t = i as f64 / n as f64;
        let a = (lo.a.ln() + t * (up.a.ln() - lo.a.ln())).exp();
        let p = explicit_branch_point(a).unwrap();
        // The reference g(A) carries rounding δg ≲ 1e-14 (its numerator cancels), which moves
        // the root by (dA/dg)·δg: allow for it through the relative condition number
        // |dA/dg|/A, which grows without bound at the folds. `mpmath_reference_points` checks
        // the product near the lower fold to 1e-12 against 50-digit values instead.
        let (p1, p2) = (
            explicit_branch_point(a * (1.0 - 1e-6)).unwrap(),
            explicit_branch_point(a * (1.0 + 1e-6)).unwrap(),
        );
        let cond = (2e-6 / (p2.g - p1.g)).abs();
        if cond > 1e4 {
            continue;
        }
        let q = branch.solve(p.g).unwrap();
        let err = rel(q.a, p.a).max(rel(q.b, p.b));
        worst = worst.max(err / (1e-12 + cond * 1e-14));
        let r = residual(q.a, q.b, q.g);
        assert!(
            r[0].abs().max(r[1].abs()) < 1e-14,
            "residual {r:?} at g = {}",
            p.g
        );
    }
    assert!(
        worst < 1.0,
        "worst error / (1e-12 + cond·1e-14) = {worst:e}"
    );
}

#[test]
fn mpmath_reference_points() {
    // 50-digit values from a one-off mpmath computation (docs/benchmarks.md, "Accuracy"): the
    // roots of B = −2/(b + √(b² − 4c)), g(A) = ((8A − 1) + (10A − 1)B)/(c₁√A) by findroot, and the
    // folds as the roots of dg/dA.
    let branch = Branch::new().unwrap();
    let cases = [
        (0.0, 0.13741176714709582881, -0.26540883991488907129),
        (
            -0.5592504847288939,
            0.0020497337583783589025,
            -0.86946468947602501974,
        ),
        (
            -0.5592058481553945,
            0.0021274509438877949869,
            -0.86699854875540539948,
        ),
    ];
    for (g, a, b) in cases {
        let p = branch.solve(g).unwrap();
        assert!(rel(p.a, a) < 1e-12 && rel(p.b, b) < 1e-12, "g = {g}: {p:?}");
    }
    let up = branch.upper_fold();
    assert!(rel(up.g, 0.91196937251680534494) < 1e-12);
    assert!(rel(up.a, 0.90551284614515039141) < 1e-12);
    assert!(rel(up.b, -0.21368435115629861780) < 1e-12);
    let lo = branch.lower_fold();
    assert!(rel(lo.g, -0.55930551401196522823) < 1e-12);
    assert!(rel(lo.a, 0.0018332054997589058005) < 1e-12);
    assert!(rel(lo.b, -0.87659713943969451948) < 1e-12);
}

#[test]
fn double_double_residual_agrees_with_plain_f64() {
    use fvk_sce::ab::residual_f64;
    for &(a, b, g) in &[
        (0.14, -0.26, 0.0),
        (0.5, -0.15, 0.6),
        (0.003, -0.85, -0.55),
        (2.0, 1.0, 3.0),
    ] {
        let (x, y) = (residual(a, b, g), residual_f64(a, b, g));
        for k in 0..2 {
            assert!(
                (x[k] - y[k]).abs() < 1e-14 * (1.0 + y[k].abs()),
                "{x:?} vs {y:?}"
            );
        }
    }
}

#[test]
fn near_the_folds_the_root_stays_on_the_physical_side() {
    let branch = Branch::new().unwrap();
    let (lo, up) = (branch.lower_fold(), branch.upper_fold());
    for d in [1e-2, 1e-4, 1e-6, 1e-8, 1e-10] {
        for (f, sign) in [(up, -1.0), (lo, 1.0)] {
            let g = f.g + sign * d * f.g.abs();
            let p = branch.solve(g).unwrap();
            // Physical side: A between the folds' A, and the explicit curve at that A gives g back.
            assert!(p.a > lo.a && p.a < up.a, "A = {} at g = {g}", p.a);
            let e = explicit_branch_point(p.a).unwrap();
            assert!((e.g - g).abs() < 1e-12, "g(A) = {} vs {g}", e.g);
            assert!((e.b - p.b).abs() < 1e-9, "B {} vs {}", p.b, e.b);
        }
    }
}

/// Newton on (s = √A, B) at fixed g, where √A never appears.
fn newton_s(g: f64, s: f64, b: f64) -> (f64, f64) {
    let (mut s, mut b) = (s, b);
    for _ in 0..100 {
        let a = s * s;
        let f1 = 8.0 * a - 1.0 + (10.0 * a - 1.0) * b - C1 * g * s;
        let f2 =
            1.0 + (2.0 + 20.0 * a - 20.0 * a * a) * b + (1.0 + 12.0 * a - 20.0 * a * a) * b * b;
        let j11 = 16.0 * s + 20.0 * s * b - C1 * g;
        let j12 = 10.0 * a - 1.0;
        let j21 = 2.0 * s * ((20.0 - 40.0 * a) * b + (12.0 - 40.0 * a) * b * b);
        let j22 = (2.0 + 20.0 * a - 20.0 * a * a) + 2.0 * (1.0 + 12.0 * a - 20.0 * a * a) * b;
        let det = j11 * j22 - j12 * j21;
        s -= (j22 * f1 - j12 * f2) / det;
        b -= (-j21 * f1 + j11 * f2) / det;
    }
    (s * s, b)
}

#[test]
fn other_real_roots_exist_at_g0_and_are_not_returned() {
    // THEORY.md §4: other roots near (0.0723, −1.523) and (2.515, −0.792).
    let branch = Branch::new().unwrap();
    let p = branch.solve(0.0).unwrap();
    for (a0, b0) in [(0.0723f64, -1.523), (2.515, -0.792)] {
        let (a, b) = newton_s(0.0, a0.sqrt(), b0);
        let r = residual(a, b, 0.0);
        assert!(
            r[0].abs().max(r[1].abs()) < 1e-12,
            "({a0}, {b0}) is not a root: {r:?}"
        );
        assert!(
            (a - p.a).abs() > 0.05,
            "the branch returned a spurious root"
        );
    }
}

#[test]
fn outside_the_branch_is_an_error_that_names_the_end() {
    let branch = Branch::new().unwrap();
    for g in [0.913, 5.0, -0.56, -3.0] {
        let e = branch.solve(g).unwrap_err();
        assert!(matches!(e, Error::BeyondBranch { .. }), "{e}");
        assert_eq!(e.exit_code(), 2);
        assert!(e.to_string().contains("fold"));
    }
    for g in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
        let e = branch.solve(g).unwrap_err();
        assert!(matches!(e, Error::Invalid { .. }), "{e}");
    }
    // The fold's own g is on the branch.
    let f = branch.upper_fold();
    let p = branch.solve(f.g).unwrap();
    assert!(rel(p.a, f.a) < 1e-15);
}

/// Taylor coefficients by the Cauchy integral: solve the system at M points of the circle
/// |g| = r in complex arithmetic (Newton in (√A, B), continued around the circle) and take the
/// discrete Fourier transform. Aliasing is O((r/R)^M) with R ≈ 0.559 the radius.
fn cauchy_coefficients(r: f64, m: usize, kmax: usize, s0: f64, b0: f64) -> (Vec<f64>, Vec<f64>) {
    type C = Complex<f64>;
    let one = C::new(1.0, 0.0);
    let (mut s, mut b) = (C::new(s0, 0.0), C::new(b0, 0.0));
    let mut av = Vec::with_capacity(m);
    let mut bv = Vec::with_capacity(m);
    for k in 0..m {
        let g = C::from_polar(r, 2.0 * std::f64::consts::PI * k as f64 / m as f64);
        for _ in 0..60 {
            let a = s * s;
            let f1 = a * 8.0 - one + (a * 10.0 - one) * b - g * s * C1;
            let cb = one * 2.0 + a * 20.0 - a * a * 20.0;
            let cc = one + a * 12.0 - a * a * 20.0;
            let f2 = one + cb * b + cc * b * b;
            let j11 = s * 16.0 + s * b * 20.0 - g * C1;
            let j12 = a * 10.0 - one;
            let j21 = s * 2.0 * ((one * 20.0 - a * 40.0) * b + (one * 12.0 - a * 40.0) * b * b);
            let j22 = cb + cc * b * 2.0;
            let det = j11 * j22 - j12 * j21;
            let ds = (j22 * f1 - j12 * f2) / det;
            let db = (j11 * f2 - j21 * f1) / det;
            s -= ds;
            b -= db;
            if ds.norm() + db.norm() < 1e-17 {
                break;
            }
        }
        av.push(s * s);
        bv.push(b);
    }
    let coef = |v: &[C], n: usize| {
        let sum: C = v
            .iter()
            .enumerate()
            .map(|(k, x)| {
                x * C::from_polar(1.0, -2.0 * std::f64::consts::PI * (k * n) as f64 / m as f64)
            })
            .sum();
        sum.re / m as f64 / r.powi(n as i32)
    };
    (
        (0..=kmax).map(|n| coef(&av, n)).collect(),
        (0..=kmax).map(|n| coef(&bv, n)).collect(),
    )
}

#[test]
fn series_coefficients_match_the_cauchy_integral_through_order_20() {
    let branch = Branch::new().unwrap();
    let r = 0.45;
    let start = branch.solve(r).unwrap();
    let (ca, cb) = cauchy_coefficients(r, 512, 20, start.a.sqrt(), start.b);
    let p0 = branch.solve(0.0).unwrap();
    let s = AbSeries::compute(SeriesParams { order: 20 }, p0.a, p0.b).unwrap();
    for n in 0..=20 {
        assert!(rel(s.a[n], ca[n]) < 1e-10, "A_{n}: {} vs {}", s.a[n], ca[n]);
        assert!(rel(s.b[n], cb[n]) < 1e-10, "B_{n}: {} vs {}", s.b[n], cb[n]);
    }
}

#[test]
fn series_reproduces_the_papers_coefficients() {
    let branch = Branch::new().unwrap();
    let p0 = branch.solve(0.0).unwrap();
    let s = AbSeries::compute(SeriesParams::default(), p0.a, p0.b).unwrap();
    // eq:A power series, eq:B power series, printed to three decimals.
    let paper_a = [0.137, 0.336, 0.243, 0.112];
    let paper_b = [-0.265, 0.360, -0.395, 0.311];
    for n in 0..4 {
        assert!((s.a[n] - paper_a[n]).abs() <= 5e-4, "A_{n} = {}", s.a[n]);
        assert!((s.b[n] - paper_b[n]).abs() <= 5e-4, "B_{n} = {}", s.b[n]);
    }
}

#[test]
fn high_order_series_converges_to_the_roots_and_its_radius_is_the_lower_fold() {
    let branch = Branch::new().unwrap();
    let p0 = branch.solve(0.0).unwrap();
    let s = AbSeries::compute(SeriesParams { order: 100 }, p0.a, p0.b).unwrap();
    for g in [-0.3, -0.1, 0.05, 0.2, 0.3] {
        let p = branch.solve(g).unwrap();
        let (a, b) = s.eval(g);
        assert!(
            rel(a, p.a) < 1e-12 && rel(b, p.b) < 1e-12,
            "g = {g}: {a}, {b} vs {p:?}"
        );
    }
    // The nearest singularity of A(g) is the square-root branch point at the lower fold.
    let radius = s.radius.unwrap();
    assert!(
        rel(radius, branch.lower_fold().g.abs()) < 1e-4,
        "radius {radius}"
    );
}

#[test]
fn series_orders_outside_the_range_are_refused() {
    for order in [0, fvk_sce::ab::series::MAX_ORDER + 1] {
        let e = AbSeries::compute(SeriesParams { order }, 0.1374, -0.2654).unwrap_err();
        assert_eq!(e.exit_code(), 2);
        assert!(e.to_string().contains("order"));
    }
}

#[test]
fn a_alone_satisfies_the_small_q_matching_condition() {
    // Γ = q⁴√(c(A − ln q)), c = 3π/4, has Γ′(1) = 4√(cA) − c/(2√(cA)); eq:large q BC sets it to 4g.
    let c = 0.75 * std::f64::consts::PI;
    for g in [0.0, 0.01, 0.1, 0.5, 0.9, 3.0, 100.0] {
        let a = a_alone(g);
        let u = (c * a).sqrt();
        let lhs = 4.0 * u - c / (2.0 * u);
        assert!((lhs - 4.0 * g).abs() <= 1e-13 * (1.0 + g), "g = {g}: {lhs}");
    }
    assert!((a_alone(0.0) - 0.125).abs() < 1e-16);
}

#[test]
fn table_rows_are_roots_series_and_a_alone() {
    let branch = Branch::new().unwrap();
    let t = AbTable::compute(&branch, &[0.0, 0.1, 0.5, 0.9], 4).unwrap();
    assert_eq!(t.points.len(), 4);
    assert_eq!(t.series_order, 4);
    for r in &t.points {
        let p = branch.solve(r.g).unwrap();
        assert!(rel(r.a, p.a) < 1e-15 && rel(r.b, p.b) < 1e-15);
        assert!((r.a_alone - a_alone(r.g)).abs() < 1e-16);
    }
    // Order 4 against the roots at g = 0.1: the neglected terms are O(g⁵) with |A_5| ≈ 0.02.
    assert!((t.points[1].a_series - t.points[1].a).abs() < 1e-5);
    assert!(AbTable::compute(&branch, &[0.95], 4).is_err());
}
