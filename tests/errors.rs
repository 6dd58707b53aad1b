//! Error bars that hold: every statistic's error is the scatter between independent
//! runs. Checked seed against seed: K independent seeds of one configuration, each giving a
//! value x_k and its quoted error σ_k, must scatter as the σ_k say.
//!
//! The bound, derived. For one statistic, F = s²_x / mean_k(σ_k²) with s²_x the sample variance
//! of the x_k over the K seeds. It equals the mean of the squared pulls (x_i − x_j)²/(σ_i² +
//! σ_j²) over all K(K − 1)/2 pairs when the denominators are pooled, so √F is the rms pull.
//! If x_k is a linear statistic of R Gaussian run means and σ_k² its between-run variance
//! estimate (ν = R − 1 dof), then s²_x ~ σ²χ²_{K−1}/(K − 1) and mean σ_k² ~ σ²χ²_{Kν}/(Kν),
//! independent, so F ~ F(K − 1, Kν) exactly (approximately for the jackknife of a fit). A
//! family of statistics (the bands, the fits, the rates) is judged by the mean of its F values,
//! against the two-sided 0.1 % quantiles of a single F(K − 1, Kν): exact if the family's
//! statistics were fully correlated, and conservative otherwise (a mean of identically
//! distributed variables is less dispersed, in the convex order, than one of them). With
//! K = 20, R = 6 the bounds are F ∈ [0.244, 2.79] (rms pull 0.49–1.67); errors 3× too small
//! (F ≈ 9.4) pass with probability 0.3 % and 3× too large (F ≈ 0.11) with 0.6 % even in the
//! fully correlated case: the test can fail.

use fvk_sce::analysis::jackknife::{jackknife, jackknife_many, t_p_value, t_quantile};
use fvk_sce::analysis::simulation::SimResult;
use fvk_sce::langevin::{simulate, Integrator, Quiet, SimConfig};
use fvk_sce::modes::ModeKind;
use statrs::distribution::{ContinuousCDF, FisherSnedecor};
use std::sync::OnceLock;

const SEEDS: u64 = 20;
const RUNS: usize = 6;

/// The configuration of one seed: N = 4 square at g = 0.1 (strongly nonlinear: φ ≈ 0.8 at
/// |n| = 1), exp-lm at the validity map's planned dt = 0.25/max(Γ − g|n|⁴) ≈ 1e-3, started
/// from the SCE Gaussian with a burn-in of 3/Γ₁, 10 time units of statistics per run, with
/// correlations for the rates.
fn config(seed: u64) -> SimConfig {
    SimConfig {
        g: 0.1,
        n: 4,
        modes: ModeKind::Square,
        dt: 1e-3,
        steps: 11_700,
        burn_in: 1_700,
        runs: RUNS,
        seed,
        integrator: Integrator::ExpLm,
        linear: false,
        first_run: 0,
        sce_start: true,
        corr_lags: Some(16),
        precision: fvk_sce::langevin::config::DEFAULT_PRECISION,
        noise: Default::default(),
    }
}

/// The K independent results, simulated once per test binary.
fn seeds() -> &'static [SimResult] {
    static CELL: OnceLock<Vec<SimResult>> = OnceLock::new();
    CELL.get_or_init(|| {
        let theory = fvk_sce::theory::Theory::new().unwrap();
        (1..=SEEDS)
            .map(|seed| {
                let (ck, _) = simulate(&config(seed), None, 100_000, &Quiet, &mut |_| Ok(()))
                    .expect("N = 4 at dt 1e-3 is stable");
                SimResult::with_theory(&ck, f64::NAN, &theory).unwrap()
            })
            .collect()
    })
}

/// F = s²_x / mean σ² of one statistic over the seeds.
fn f_ratio(x: &[f64], err: &[f64]) -> f64 {
    let k = x.len() as f64;
    let m = x.iter().sum::<f64>() / k;
    let var = x.iter().map(|v| (v - m).powi(2)).sum::<f64>() / (k - 1.0);
    var / (err.iter().map(|e| e * e).sum::<f64>() / k)
}

/// Judge a family: every statistic is (values, errors) over the seeds.
fn judge(family: &str, stats: &[(String, Vec<f64>, Vec<f64>)]) {
    let k = SEEDS as usize;
    let d2 = (k * (RUNS - 1)) as f64;
    let f = FisherSnedecor::new((k - 1) as f64, d2).unwrap();
    let (lo, hi) = (f.inverse_cdf(0.0005), f.inverse_cdf(0.9995));
    let fs: Vec<f64> = stats.iter().map(|(_, x, e)| f_ratio(x, e)).collect();
    let mean = fs.iter().sum::<f64>() / fs.len() as f64;
    let detail: Vec<String> = stats
        .iter()
        .zip(&fs)
        .map(|((name, _, _), f)| format!("{name}: rms pull {:.2}", f.sqrt()))
        .collect();
    eprintln!(
        "{family}: mean F {mean:.3} (rms pull {:.3}), bounds [{lo:.3}, {hi:.3}]; {}",
        mean.sqrt(),
        detail.join(", ")
    );
    assert!(!stats.is_empty(), "{family}: nothing to judge");
    assert!(
        (lo..=hi).contains(&mean),
        "{family}: mean F = {mean:.3} outside [{lo:.3}, {hi:.3}] ({detail:?})"
    );
}

#[test]
fn band_means_scatter_between_seeds_as_their_errors_say() {
    let r = seeds();
    let mut stats = Vec::new();
    for (b, band) in r[0].bands.iter().enumerate() {
        assert!(r.iter().all(|x| x.bands[b].dof == RUNS - 1));
        stats.push((
            format!("[{:.1},{:.1})", band.n_lo, band.n_hi),
            r.iter().map(|x| x.bands[b].excess).collect(),
            r.iter().map(|x| x.bands[b].excess_err).collect(),
        ));
    }
    stats.push((
        "|n| >= 2".into(),
        r.iter().map(|x| x.excess_all.unwrap()).collect(),
        r.iter().map(|x| x.excess_all_err.unwrap()).collect(),
    ));
    judge("bands", &stats);
}

#[test]
fn fitted_a_and_b_per_ray_scatter_between_seeds_as_their_errors_say() {
    let r = seeds();
    let mut stats = Vec::new();
    for (k, ray) in r[0].angles.iter().enumerate() {
        let fits: Vec<_> = r.iter().map(|x| x.angles[k].fit.unwrap()).collect();
        assert!(fits.iter().all(|f| f.dof == Some(RUNS - 1)));
        stats.push((
            format!("A {}°", ray.degrees),
            fits.iter().map(|f| f.a).collect(),
            fits.iter().map(|f| f.a_err.unwrap()).collect(),
        ));
        stats.push((
            format!("B {}°", ray.degrees),
            fits.iter().map(|f| f.b).collect(),
            fits.iter().map(|f| f.b_err.unwrap()).collect(),
        ));
    }
    judge("fits", &stats);
}

#[test]
fn decay_rates_scatter_between_seeds_as_their_errors_say() {
    let r = seeds();
    let modes = &r[0].correlations.as_ref().unwrap().modes;
    let mut stats = Vec::new();
    let mut seen = std::collections::HashSet::new();
    for (j, m) in modes.iter().enumerate() {
        // A mode on two rays (e.g. (1, 0)) is one statistic.
        if !seen.insert(m.n) {
            continue;
        }
        let per: Vec<_> = r
            .iter()
            .map(|x| &x.correlations.as_ref().unwrap().modes[j])
            .collect();
        let vals: Option<Vec<(f64, f64)>> = per
            .iter()
            .map(|c| c.gamma_half.zip(c.gamma_half_err))
            .collect();
        if let Some(v) = vals {
            stats.push((
                format!("Gamma_half ({}, {})", m.n[0], m.n[1]),
                v.iter().map(|p| p.0).collect(),
                v.iter().map(|p| p.1).collect(),
            ));
        }
    }
    assert!(
        stats.len() >= 6,
        "too few modes with a rate: {}",
        stats.len()
    );
    judge("rates", &stats);
}

#[test]
fn the_stationarity_check_is_calibrated_across_seeds() {
    // Each seed's z is |t| with runs − 1 dof when the runs are stationary; p < 0.01 in 4 or
    // more of 20 seeds has probability 4e-5 (binomial), while a denominator 3× too small would
    // put most seeds there.
    let r = seeds();
    let small = r
        .iter()
        .filter(|x| x.stationarity_dof == Some(RUNS - 1) && x.stationarity_p.unwrap() < 0.01)
        .count();
    assert!(small <= 3, "{small} of {SEEDS} seeds have p < 0.01");
}

#[test]
fn student_t_quantiles_match_the_published_table() {
    // Two-sided 95 % points (e.g. Abramowitz & Stegun, table 26.10).
    for (dof, t) in [(1, 12.706), (3, 3.182), (4, 2.776), (9, 2.262), (30, 2.042)] {
        assert!((t_quantile(0.95, dof) - t).abs() < 1e-3, "dof {dof}");
        assert!((t_p_value(t, dof) - 0.05).abs() < 1e-4, "dof {dof}");
    }
    assert!(t_quantile(0.95, 0).is_infinite());
}

#[test]
fn the_jackknife_of_a_linear_statistic_is_the_between_unit_standard_error() {
    let units: Vec<Vec<f64>> = [1.0, 3.0, 2.0, 6.0, 4.0]
        .iter()
        .map(|&x: &f64| vec![x, 2.0 * x + 1.0])
        .collect();
    let e = jackknife(&units, |m| Some(m[1] - m[0])).unwrap();
    // x₁ − x₀ = x + 1 per unit: mean 4.2, SE = sd(1, 3, 2, 6, 4)/√5.
    let xs = [1.0, 3.0, 2.0, 6.0, 4.0];
    let sd = (xs.iter().map(|x: &f64| (x - 3.2).powi(2)).sum::<f64>() / 4.0).sqrt();
    assert!((e.value - 4.2).abs() < 1e-12);
    assert!((e.err - sd / 5f64.sqrt()).abs() < 1e-12);
    assert_eq!(e.dof, 4);
    // A statistic that fails on a subsample has no error; one unit has none.
    assert!(jackknife(&units, |m| (m[0] > 3.0).then_some(m[0])).is_none());
    assert!(
        jackknife_many(&units[..1], 2, |m| vec![Some(m[0]), Some(m[1])])
            .iter()
            .all(Option::is_none)
    );
}
