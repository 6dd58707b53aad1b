//! The screened two-point approximation against the screened continuum solution (an independent
//! route: the full iteration on a grid to q = 1e-6, not three collocation points), its fold, and
//! its small-q exponent.

use fvk_sce::continuum::screened::{ScreenedGamma, ScreenedProblem};
use fvk_sce::continuum::screened_two_point::{
    max_rel_err, screened_two_point, ScreenedBranch, COLLOCATION,
};
use fvk_sce::model::Noise;

fn solution(g: f64, components: f64) -> ScreenedGamma {
    let mut p = ScreenedProblem::new(g, Noise::Conserved);
    p.components = components;
    ScreenedGamma::solve(p).unwrap()
}

#[test]
fn the_approximation_is_within_six_percent_of_its_continuum_for_g_up_to_a_half() {
    for g in [0.0, 0.1, 0.25, 0.5] {
        let tp = screened_two_point(g, 1.0).unwrap();
        let sol = solution(g, 1.0);
        let e = max_rel_err(&tp, &sol, 1e-6, 200);
        assert!(e < 0.06, "g = {g}: {e}");
        // It is the screened law's form, not the first order's: at q = 1e-6 the first order's
        // exact Γ is over 40 % above the screened solution; the approximation stays within 6 %.
        let q = 1e-6;
        let first = fvk_sce::continuum::ExactGamma::new(g, 1.0).gamma(q);
        assert!(first / sol.gamma(q) > 1.3 && (tp.gamma(q, 1.0) / sol.gamma(q) - 1.0).abs() < 0.06);
    }
}

#[test]
fn with_two_components_the_exponent_is_a_third_and_the_form_still_holds() {
    let tp = screened_two_point(0.1, 2.0).unwrap();
    assert!((tp.beta - 1.0 / 3.0).abs() < 1e-15);
    let e = max_rel_err(&tp, &solution(0.1, 2.0), 1e-6, 200);
    assert!(e < 0.08, "{e}");
}

#[test]
fn the_branch_ends_at_a_fold_where_the_jacobian_is_singular() {
    let br = ScreenedBranch::new(1.0).unwrap();
    let r0 = br.solve(0.0, None).unwrap();
    let f = br.fold().unwrap();
    let gf = f.constants.g;
    assert!(gf > 0.5 && gf < 1.0, "{gf}");
    // det J (in ln C, A, B) shrinks by orders of magnitude at the fold: a turning point in g.
    assert!(
        f.det_jacobian.abs() < 1e-4 * r0.det_jacobian.abs(),
        "{} vs {}",
        f.det_jacobian,
        r0.det_jacobian
    );
    // Just below it a root exists (continued along the branch: at the fold itself J is singular
    // and no start); just above it Newton finds none from either side.
    let near = br.solve(0.8, Some(&r0.constants)).unwrap();
    let below = br.solve(gf - 0.01, Some(&near.constants)).unwrap();
    assert!(below.constants.a < f.constants.a);
    assert!(br.solve(gf + 0.01, Some(&near.constants)).is_err());
    assert!(br.solve(gf + 0.01, Some(&f.constants)).is_err());
    // Along the branch det J keeps its sign: one branch from g = 0 to the fold.
    let roots = br.trace(&[0.0, 0.2, 0.4, 0.6, 0.8]);
    for (g, r) in roots {
        let r = r.unwrap();
        assert!(r.det_jacobian * r0.det_jacobian > 0.0, "g = {g}");
    }
}

#[test]
fn the_collocation_points_are_the_boundary_and_inside_the_lattice_band() {
    assert_eq!(COLLOCATION[0], 1.0);
    assert!(COLLOCATION[1..]
        .iter()
        .all(|&q| (0.125..=0.75).contains(&q)));
    // The residual Newton reached is at its tolerance, the constants physical.
    let r = ScreenedBranch::new(1.0).unwrap().solve(0.3, None).unwrap();
    assert!(r.residual <= 1e-10);
    let c = r.constants;
    assert!(c.c > 0.0 && c.a > 0.0 && c.b > -1.0);
}
