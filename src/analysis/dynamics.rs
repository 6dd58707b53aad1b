//! The time correlations C_n(t) of a finished ensemble against the SCE's e^{−Γ_n t}
//! (THEORY.md §7): for each mode on the paper's rays, C_n(t) averaged over its symmetry orbit
//! with standard errors between runs, and three rates that separate the *rate* from the *shape*
//! of the decay:
//!
//! * `gamma_initial` = |n|²/(2 S_n): the initial decay rate, exact for any nonlinearity in
//!   continuous time (dC_n/dt(0⁺) = −|n|²/2);
//! * `gamma_half` = ln 2 / t½, t½ where C/S crosses ½ (ln C interpolated linearly between the
//!   bracketing lags, which is exact for an exponential);
//! * 1/`tau`, tau = ∫₀^∞ C dt / S: piecewise-exponential quadrature between lags (exact for an
//!   exponential, where the trapezoid rule would be off by (Γh)²/12 on the one-step lags), up to
//!   the first lag where C/S < 0.05, plus an exponential tail fitted (least squares on ln C) to
//!   the last decade of lags before it;
//!
//! and `nonexp` = gamma_initial·tau − 1, zero exactly when C_n is one exponential (positive when
//! the decay slows down later). Errors of the derived quantities are jackknife errors over runs.

use crate::error::{Error, Param, Range, Result};
use crate::langevin::stats::{independent_modes, orbit_mean, orbit_positions};
use crate::langevin::Checkpoint;
use crate::modes::ModeSet;
use serde::Serialize;

/// C/S below which the quadrature of tau stops and the tail takes over.
const TAU_CUT: f64 = 0.05;

/// The correlations of a run, per ray mode.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Correlations {
    /// Lags in time units (steps × dt).
    pub lags: Vec<f64>,
    /// Lags in steps.
    pub lag_steps: Vec<u64>,
    /// The correlator's lags per level (p).
    pub lags_per_level: usize,
    /// One entry per mode on each of the paper's rays.
    pub modes: Vec<ModeCorrelation>,
    /// Degrees of freedom of every error here (jackknife over runs: runs − 1).
    pub dof: usize,
}

/// C_n(t) of one mode and the rates read off it.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ModeCorrelation {
    /// The mode (nx, ny).
    pub n: [i64; 2],
    /// |n|.
    pub abs_n: f64,
    /// The ray's angle, degrees.
    pub angle: f64,
    /// C_n at each lag, averaged over the mode's symmetry orbit.
    #[serde(rename = "C")]
    pub c: Vec<f64>,
    /// Its standard error between runs (`None` with one run).
    #[serde(rename = "C_err")]
    pub c_err: Option<Vec<f64>>,
    /// The first-order SCE's Γ_n of the mode set (g|n|⁴ in the linear model).
    pub gamma_sce: f64,
    /// The screened closure's Γ_n (THEORY.md §9), when it was given.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub gamma_screened: Option<f64>,
    /// |n|²/(2 S_n) with S_n = C_n(0).
    pub gamma_initial: f64,
    /// Its jackknife error.
    pub gamma_initial_err: Option<f64>,
    /// ln 2 / t½; `None` when C/S never falls below ½ (see `gamma_half_reason`).
    pub gamma_half: Option<f64>,
    /// Its jackknife error.
    pub gamma_half_err: Option<f64>,
    /// Why `gamma_half` is missing.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub gamma_half_reason: Option<String>,
    /// ∫C dt / S; `None` when C/S never falls below ½ (see `tau_reason`).
    pub tau: Option<f64>,
    /// Its jackknife error.
    pub tau_err: Option<f64>,
    /// Why `tau` is missing.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub tau_reason: Option<String>,
    /// gamma_initial · tau − 1.
    pub nonexp: Option<f64>,
    /// Its jackknife error.
    pub nonexp_err: Option<f64>,
}

/// `[run][mode][lag]`.
pub type PerRun = Vec<Vec<Vec<f64>>>;

/// Each run's C_n(t) of every independent mode, `[run][mode][lag]`, with the lag grid in steps
/// (not orbit-averaged): the correlator's X(t) scaled to the run's S_n at t = 0. Only the modes
/// the correlator records have curves ([`crate::langevin::stats::correlated_positions`]: the
/// orbits of the ray modes, or every mode in a checkpoint written before it kept to those); the
/// others are empty.
///
/// # Errors
/// A checkpoint without correlations, or whose runs have different lag grids (unfinished).
pub fn per_run(ck: &Checkpoint) -> Result<(Vec<u64>, PerRun)> {
    let mut lags: Option<Vec<u64>> = None;
    let mut out = Vec::new();
    for r in &ck.runs {
        let Some(c) = &r.corr else {
            return Err(Error::bad(
                Param::Correlations,
                "(checkpoint)",
                Range::Measured,
            ));
        };
        let l = c.lags();
        match &lags {
            Some(prev) if prev != &l => {
                return Err(Error::bad(
                    Param::Correlations,
                    "(checkpoint)",
                    Range::SameLags,
                ))
            }
            _ => lags = Some(l),
        }
        // C = S · X(t)/X(0): X is the sample's autocorrelation (X(0) = S) for Euler and exp,
        // its cross-correlation with the state for the split-noise integrators, whose lag-0
        // value is Var y, not S (Stepper::observed_pair).
        let total: u64 = r.counts.iter().sum();
        let modes = r.xi.len();
        let pos: Vec<usize> = if c.modes() == modes {
            (0..modes).collect()
        } else {
            let ms = ModeSet::new(ck.config.modes, ck.config.n)?;
            crate::langevin::stats::correlated_positions(&ms, &independent_modes(ck)?)
        };
        let mut runs_c: Vec<Vec<f64>> = vec![Vec::new(); modes];
        for (&m, x) in pos.iter().zip(c.correlation()) {
            let s: f64 =
                r.sums.iter().map(|b| f64::from_bits(b[m])).sum::<f64>() / total.max(1) as f64;
            let x0 = x[0];
            runs_c[m] = x.into_iter().map(|v| s * (v / x0)).collect();
        }
        out.push(runs_c);
    }
    Ok((lags.unwrap_or_default(), out))
}

/// ln 2 / t½ of a curve `c` on lags `t` (`c[0]` at t = 0).
///
/// # Errors
/// The reason in words when C/S does not fall below ½ within the lags.
pub fn half_rate(t: &[f64], c: &[f64]) -> std::result::Result<f64, String> {
    let c0 = c[0];
    if c0.partial_cmp(&0.0) != Some(std::cmp::Ordering::Greater) {
        return Err("C(0) is not positive".into());
    }
    for k in 1..c.len() {
        let (rp, r) = (c[k - 1] / c0, c[k] / c0);
        if r < 0.5 {
            let frac = if r > 0.0 {
                (0.5f64.ln() - rp.ln()) / (r.ln() - rp.ln())
            } else {
                (rp - 0.5) / (rp - r)
            };
            let th = t[k - 1] + frac * (t[k] - t[k - 1]);
            return Ok(std::f64::consts::LN_2 / th);
        }
    }
    let last = c.len() - 1;
    Err(format!(
        "C/S = {:.3} at the longest lag t = {:.3e}: the run is too short for this mode's decay",
        c[last] / c0,
        t[last]
    ))
}

/// ∫₀^∞ C dt / C(0) of a curve `c` on lags `t`: piecewise-exponential quadrature up to the
/// first lag with C/S < 0.05, and an exponential tail fitted to the last decade of lags
/// before it.
///
/// # Errors
/// The reason in words when C/S stays above ½ (no decay to extrapolate from) or the tail does
/// not decay.
pub fn correlation_time(t: &[f64], c: &[f64]) -> std::result::Result<f64, String> {
    let c0 = c[0];
    if c0.partial_cmp(&0.0) != Some(std::cmp::Ordering::Greater) {
        return Err("C(0) is not positive".into());
    }
    let last = c.len() - 1;
    let cut = (1..c.len()).find(|&k| c[k] / c0 < TAU_CUT).unwrap_or(last);
    if c[cut] / c0 >= 0.5 {
        return Err(format!(
            "C/S = {:.3} at the longest lag t = {:.3e}: the run is too short to integrate this mode's decay",
            c[cut] / c0,
            t[cut]
        ));
    }
    let mut integral = 0.0;
    for k in 1..=cut {
        let (a, b, h) = (c[k - 1], c[k], t[k] - t[k - 1]);
        // ∫ of the exponential through both points: (a − b)h/ln(a/b); trapezoid where that is
        // undefined (a sign change, or a == b).
        let ratio = a / b;
        integral += if a > 0.0 && b > 0.0 && (ratio - 1.0).abs() > 1e-12 {
            (a - b) * h / ratio.ln()
        } else {
            0.5 * (a + b) * h
        };
    }
    // Tail: ln C = α − r t fitted over lags in [t_cut/10, t_cut] with C > 0.
    let pts: Vec<(f64, f64)> = (1..=cut)
        .filter(|&k| t[k] >= t[cut] / 10.0 && c[k] > 0.0)
        .map(|k| (t[k], c[k].ln()))
        .collect();
    if pts.len() < 2 {
        return Err("too few positive lags to fit the tail".into());
    }
    let np = pts.len() as f64;
    let (mt, my) = (
        pts.iter().map(|p| p.0).sum::<f64>() / np,
        pts.iter().map(|p| p.1).sum::<f64>() / np,
    );
    let sxx: f64 = pts.iter().map(|p| (p.0 - mt).powi(2)).sum();
    let sxy: f64 = pts.iter().map(|p| (p.0 - mt) * (p.1 - my)).sum();
    let rate = -sxy / sxx;
    if rate.is_nan() || rate <= 0.0 {
        return Err("the fitted tail does not decay".into());
    }
    let at_cut = (my - rate * (t[cut] - mt)).exp();
    Ok((integral + at_cut / rate) / c0)
}

/// The jackknife error of `f` over leave-one-out means of the `samples` (each a curve, one per
/// run): [`super::jackknife::jackknife_error`].
fn jackknife(samples: &[Vec<f64>], f: &dyn Fn(&[f64]) -> Option<f64>) -> Option<f64> {
    super::jackknife::jackknife_error(samples, f)
}

/// The correlations of every mode on the paper's rays, against the lattice SCE Γ of the run's
/// mode set (`sce`, on [`ModeSet::index`]).
///
/// # Errors
/// A checkpoint without correlations or with unfinished runs.
pub fn correlations(ck: &Checkpoint, sce: &[f64]) -> Result<Correlations> {
    correlations_with(ck, sce, None)
}

/// [`correlations`] with the screened closure's Γ of the same mode set beside the first order's
/// (each mode's `gamma_screened`), so the rates can be read over both.
///
/// # Errors
/// As [`correlations`].
pub fn correlations_with(
    ck: &Checkpoint,
    sce: &[f64],
    screened: Option<&[f64]>,
) -> Result<Correlations> {
    let cfg = &ck.config;
    let ms = ModeSet::new(cfg.modes, cfg.n)?;
    let modes = independent_modes(ck)?;
    let orbits = orbit_positions(&modes);
    let (lag_steps, raw) = per_run(ck)?;
    let lags: Vec<f64> = lag_steps.iter().map(|&s| s as f64 * cfg.dt).collect();
    // [run][mode][lag], orbit-averaged lag by lag.
    let sym: Vec<Vec<Vec<f64>>> = raw
        .iter()
        .map(|run| {
            let nl = lags.len();
            let by_lag: Vec<Vec<f64>> = (0..nl)
                .map(|k| {
                    // Modes outside the ray orbits have no curve; no ray orbit reads them.
                    let v: Vec<f64> = run
                        .iter()
                        .map(|c| c.get(k).copied().unwrap_or(0.0))
                        .collect();
                    orbit_mean(&orbits, &v)
                })
                .collect();
            (0..modes.len())
                .map(|m| by_lag.iter().map(|l| l[m]).collect())
                .collect()
        })
        .collect();
    let runs = sym.len();
    let position: std::collections::HashMap<(i64, i64), usize> =
        modes.iter().enumerate().map(|(j, &m)| (m, j)).collect();
    let mut out = Vec::new();
    for deg in crate::lattice::PAPER_ANGLES {
        for (x, y) in ms.ray(deg) {
            let canon = if y > 0 || (y == 0 && x > 0) {
                (x, y)
            } else {
                (-x, -y)
            };
            let Some(&j) = position.get(&canon) else {
                continue;
            };
            let samples: Vec<Vec<f64>> = sym.iter().map(|r| r[j].clone()).collect();
            let mut mc = mode_correlation(
                (x, y),
                deg,
                &lags,
                &samples,
                if cfg.linear {
                    cfg.g * ((x * x + y * y) as f64).powi(2)
                } else {
                    sce[ms.index(x, y)]
                },
                cfg.noise.weight((x * x + y * y) as f64),
                runs,
            );
            mc.gamma_screened = screened.map(|gs| gs[ms.index(x, y)]);
            out.push(mc);
        }
    }
    Ok(Correlations {
        lags,
        lag_steps,
        lags_per_level: cfg.corr_lags.unwrap_or(0),
        modes: out,
        dof: runs.saturating_sub(1),
    })
}

/// The rates of one mode from its per-run curves.
fn mode_correlation(
    (x, y): (i64, i64),
    angle: f64,
    lags: &[f64],
    samples: &[Vec<f64>],
    gamma_sce: f64,
    weight: f64,
    runs: usize,
) -> ModeCorrelation {
    let n2 = (x * x + y * y) as f64;
    let len = lags.len();
    let mean: Vec<f64> = (0..len)
        .map(|k| samples.iter().map(|s| s[k]).sum::<f64>() / runs as f64)
        .collect();
    let c_err = (runs >= 2).then(|| {
        (0..len)
            .map(|k| {
                let v = samples
                    .iter()
                    .map(|s| (s[k] - mean[k]).powi(2))
                    .sum::<f64>()
                    / (runs - 1) as f64;
                (v / runs as f64).sqrt()
            })
            .collect()
    });
    // Γ_initial = w(n)/(2S): dC/dt(0⁺) = −w(n)/2 for any nonlinearity (THEORY.md §7).
    let initial = |c: &[f64]| weight / (2.0 * c[0]);
    let half = half_rate(lags, &mean);
    let tau = correlation_time(lags, &mean);
    let nonexp = |c: &[f64]| correlation_time(lags, c).ok().map(|t| initial(c) * t - 1.0);
    ModeCorrelation {
        n: [x, y],
        abs_n: n2.sqrt(),
        angle,
        gamma_sce,
        gamma_screened: None,
        gamma_initial: initial(&mean),
        gamma_initial_err: jackknife(samples, &|c| Some(initial(c))),
        gamma_half: half.as_ref().ok().copied(),
        gamma_half_err: half
            .as_ref()
            .ok()
            .and_then(|_| jackknife(samples, &|c| half_rate(lags, c).ok())),
        gamma_half_reason: half.as_ref().err().cloned(),
        tau: tau.as_ref().ok().copied(),
        tau_err: tau
            .as_ref()
            .ok()
            .and_then(|_| jackknife(samples, &|c| correlation_time(lags, c).ok())),
        tau_reason: tau.as_ref().err().cloned(),
        nonexp: nonexp(&mean),
        nonexp_err: tau.as_ref().ok().and_then(|_| jackknife(samples, &nonexp)),
        c: mean,
        c_err,
    }
}
