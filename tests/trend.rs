//! The trend fit against N (`analysis::trend`): known lines recovered, the closed-form
//! covariance of equal error bars, a residual pattern orthogonal to the line with its χ² in
//! closed form, the quadratic law in 1/N, and the coverage of the errors on synthetic Gaussian
//! data.

use fvk_sce::analysis::trend::{fit_line, fit_trend, Law};
use fvk_sce::langevin::rng::Rng;

#[test]
fn a_noise_free_law_is_recovered_and_the_other_law_does_not_fit() {
    let ns = [4.0, 8.0, 12.0, 16.0, 20.0, 24.0];
    let sig = [0.001; 6];
    // y = 0.3 − 0.8/N exactly.
    let y: Vec<f64> = ns.iter().map(|n| 0.3 - 0.8 / n).collect();
    let inv = fit_trend(Law::InverseN, &ns, &y, &sig, f64::INFINITY).unwrap();
    assert!((inv.fit.coef[0] - 0.3).abs() < 1e-12 && (inv.fit.coef[1] + 0.8).abs() < 1e-12);
    assert!(inv.fit.chi2 < 1e-12 && inv.fit.dof == 4);
    assert!((inv.value - 0.3).abs() < 1e-12);
    let ln = fit_trend(Law::LnN, &ns, &y, &sig, 100.0).unwrap();
    assert!(ln.fit.chi2_per_dof() > 10.0 && ln.fit.p_value() < 1e-6);
    // y = 0.1 + 0.05 ln N exactly.
    let y: Vec<f64> = ns.iter().map(|n: &f64| 0.1 + 0.05 * n.ln()).collect();
    let ln = fit_trend(Law::LnN, &ns, &y, &sig, 100.0).unwrap();
    assert!((ln.fit.coef[0] - 0.1).abs() < 1e-12 && (ln.fit.coef[1] - 0.05).abs() < 1e-12);
    assert!((ln.value - (0.1 + 0.05 * 100f64.ln())).abs() < 1e-12);
    let inv = fit_trend(Law::InverseN, &ns, &y, &sig, f64::INFINITY).unwrap();
    assert!(inv.fit.chi2_per_dof() > 10.0);
    // y = −0.2 + 0.6/N − 1.5/N² exactly: the quadratic law recovers it, the line in 1/N does not.
    let y: Vec<f64> = ns.iter().map(|n| -0.2 + 0.6 / n - 1.5 / (n * n)).collect();
    let q = fit_trend(Law::InverseN2, &ns, &y, &sig, f64::INFINITY).unwrap();
    for (c, want) in q.fit.coef.iter().zip([-0.2, 0.6, -1.5]) {
        assert!((c - want).abs() < 1e-10, "{c} against {want}");
    }
    assert!(q.fit.chi2 < 1e-10 && q.fit.dof == 3 && (q.value + 0.2).abs() < 1e-10);
    assert!(
        fit_trend(Law::InverseN, &ns, &y, &sig, 64.0)
            .unwrap()
            .fit
            .chi2_per_dof()
            > 10.0
    );
}

#[test]
fn equal_error_bars_give_the_textbook_covariance() {
    // σ equal: Var b = σ²/Sxx, Var a = σ²(1/k + x̄²/Sxx), Cov = −σ² x̄/Sxx.
    let x = [0.5, 1.0, 2.5, 4.0];
    let y = [1.0, 0.7, 2.0, 1.1];
    let s = 0.3;
    let f = fit_line(&x, &y, &[s; 4]).unwrap();
    let k = x.len() as f64;
    let xm = x.iter().sum::<f64>() / k;
    let sxx: f64 = x.iter().map(|v| (v - xm).powi(2)).sum();
    let ym = y.iter().sum::<f64>() / k;
    let sxy: f64 = x.iter().zip(&y).map(|(a, b)| (a - xm) * (b - ym)).sum();
    assert!((f.coef[1] - sxy / sxx).abs() < 1e-14);
    assert!((f.coef[0] - (ym - f.coef[1] * xm)).abs() < 1e-14);
    assert!((f.cov[1][1] - s * s / sxx).abs() < 1e-15);
    assert!((f.cov[0][0] - s * s * (1.0 / k + xm * xm / sxx)).abs() < 1e-15);
    assert!((f.cov[0][1] + s * s * xm / sxx).abs() < 1e-15);
    // The error of the line at x̄ is σ/√k: the covariance term cancels the slope's.
    assert!((f.at(&[1.0, xm]).1 - s / k.sqrt()).abs() < 1e-15);
}

#[test]
fn a_residual_orthogonal_to_the_line_leaves_it_and_sets_chi2() {
    // At x = 0, 1, 2 the pattern (1, −2, 1) is orthogonal to 1 and to x, so the fit is the
    // line itself and χ² = δ²(1 + 4 + 1)/σ².
    let (a, b, d, s) = (0.2, -0.7, 0.03, 0.01);
    let x = [0.0, 1.0, 2.0];
    let y: Vec<f64> = x
        .iter()
        .zip([1.0, -2.0, 1.0])
        .map(|(x, p)| a + b * x + d * p)
        .collect();
    let f = fit_line(&x, &y, &[s; 3]).unwrap();
    assert!((f.coef[0] - a).abs() < 1e-13 && (f.coef[1] - b).abs() < 1e-13);
    assert!((f.chi2 - 6.0 * d * d / (s * s)).abs() < 1e-9);
    // χ²/dof = 54 > 1: the scaled error is √54 times the plain one.
    let (_, e) = f.at(&[1.0, 5.0]);
    let (_, es) = f.at_scaled(&[1.0, 5.0]);
    assert!((es / e - 54f64.sqrt()).abs() < 1e-9);
}

#[test]
fn on_gaussian_data_chi2_averages_dof_and_the_errors_cover() {
    // 4000 data sets of 5 points with unequal σ: the mean χ² is dof = 3 (its standard error
    // √(2·3/4000) = 0.039) and the pull of the extrapolated intercept has unit variance
    // (standard error of the variance ≈ √(2/4000) = 0.022).
    let ns = [4.0, 8.0, 12.0, 16.0, 24.0];
    let sig = [0.02, 0.01, 0.005, 0.004, 0.003];
    let mut rng = Rng::new(29);
    let (mut chi2, mut pull2) = (0.0, 0.0);
    let reps = 4000;
    for _ in 0..reps {
        let y: Vec<f64> = ns
            .iter()
            .zip(&sig)
            .map(|(n, s)| 0.25 - 0.5 / n + s * rng.normal())
            .collect();
        let f = fit_trend(Law::InverseN, &ns, &y, &sig, f64::INFINITY).unwrap();
        chi2 += f.fit.chi2;
        let (v, e) = f.fit.at(&[1.0, 0.0]);
        pull2 += ((v - 0.25) / e).powi(2);
    }
    let (chi2, pull2) = (chi2 / reps as f64, pull2 / reps as f64);
    assert!((chi2 - 3.0).abs() < 4.0 * 0.039, "mean χ² {chi2}");
    assert!((pull2 - 1.0).abs() < 4.0 * 0.022, "pull variance {pull2}");
}
