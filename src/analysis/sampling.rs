//! A finished sampler (or simulator) ensemble read as a Monte Carlo: the statistics of
//! [`SimResult`] (S_n by orbit with errors, rays, the SCE beside them, fits), the
//! Metropolis–Hastings acceptance, and the integrated autocorrelation time of each watched
//! orbit's S estimator with its effective samples ([`crate::langevin::autocorr`]).

use super::simulation::SimResult;
use crate::error::Result;
use crate::langevin::autocorr::{integrated_time, tau_error};
use crate::langevin::stats::{independent_modes, orbit_positions};
use crate::langevin::Checkpoint;
use crate::model::Noise;
use serde::Serialize;

/// The integrated autocorrelation time of one orbit's S estimator.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct OrbitTau {
    /// The orbit's representative mode.
    pub mode: (i64, i64),
    /// |n|.
    pub abs_n: f64,
    /// τ_int in steps (Sokal's window; ½ for independent samples).
    pub tau: f64,
    /// Madras–Sokal's standard error of τ_int.
    pub tau_err: f64,
    /// The window W in steps.
    pub window: u64,
    /// Whether the window condition W ≥ 6τ was met (else the runs were too short to say).
    pub window_ok: bool,
    /// Effective samples of the estimator over all runs, n/(2τ_int).
    pub ess: f64,
}

/// What `fvk-sce sample` reports.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct SampleResult {
    /// S_n with errors, rays, the SCE beside them, the fits (for the sampler `dt` is the step ε
    /// and `integrator` is "mala").
    #[serde(flatten)]
    pub statistics: SimResult,
    /// The noise (white for the sampler).
    pub noise: Noise,
    /// The dimensionless step ε of the sampler (the time step for a Langevin ensemble).
    pub step: f64,
    /// Accepted over proposed after the burn-in, all runs (`None` for a Langevin ensemble).
    pub acceptance: Option<f64>,
    /// Its standard error between runs (`None` with one run).
    pub acceptance_err: Option<f64>,
    /// τ_int per watched orbit (the paper's ray modes), empty without a record.
    pub autocorrelation: Vec<OrbitTau>,
    /// The same for S_1, the orbit of (1, 0).
    #[serde(rename = "S1")]
    pub s1: Option<OrbitTau>,
    /// Process CPU time of this invocation's steps (getrusage: every thread), seconds.
    pub cpu_seconds: f64,
    /// Steps of this invocation (all runs) per CPU second.
    pub steps_per_cpu_second: f64,
    /// Effective samples of S_1 per CPU second: steps_per_cpu_second/(2τ_int(S_1)), the steady
    /// state's rate (the burn-in is not charged); `None` when τ_int's window was not reached.
    #[serde(rename = "S1_ess_per_cpu_second")]
    pub s1_ess_per_cpu_second: Option<f64>,
}

impl SampleResult {
    /// Read a finished checkpoint: [`SimResult::from_parts`] with the lattice SCE `sce` of the
    /// run's model and the fits' start, then acceptance and τ_int. `steps_done` and
    /// `cpu_seconds` are this invocation's (steps over all runs and their CPU time; NaN when
    /// unknown, as after a merge).
    ///
    /// # Errors
    /// As [`SimResult::from_parts`].
    pub fn from_parts(
        ck: &Checkpoint,
        sce: &[f64],
        fit_start: (f64, f64),
        steps_done: u64,
        cpu_seconds: f64,
    ) -> Result<Self> {
        let rate = steps_done as f64 / cpu_seconds;
        let statistics = SimResult::from_parts(ck, rate, sce, fit_start)?;
        let (acceptance, acceptance_err) = acceptance(ck);
        let autocorrelation = autocorrelation_times(ck)?;
        let s1 = autocorrelation.iter().find(|o| o.mode == (1, 0)).cloned();
        Ok(SampleResult {
            statistics,
            noise: ck.config.noise,
            step: ck.config.dt,
            acceptance,
            acceptance_err,
            s1_ess_per_cpu_second: s1
                .as_ref()
                .filter(|o| o.window_ok)
                .map(|o| rate / (2.0 * o.tau)),
            autocorrelation,
            s1,
            cpu_seconds,
            steps_per_cpu_second: rate,
        })
    }
}

/// The acceptance over all runs and its standard error between runs.
fn acceptance(ck: &Checkpoint) -> (Option<f64>, Option<f64>) {
    let counts: Vec<_> = ck.runs.iter().filter_map(|r| r.mh).collect();
    if counts.is_empty() || counts.len() != ck.runs.len() {
        return (None, None);
    }
    let (p, a) = counts
        .iter()
        .fold((0u64, 0u64), |(p, a), c| (p + c.proposed, a + c.accepted));
    if p == 0 {
        return (None, None);
    }
    let rates: Vec<f64> = counts
        .iter()
        .map(|c| c.accepted as f64 / c.proposed.max(1) as f64)
        .collect();
    let err = (rates.len() > 1).then(|| {
        let m = rates.iter().sum::<f64>() / rates.len() as f64;
        let var = rates.iter().map(|r| (r - m).powi(2)).sum::<f64>() / (rates.len() - 1) as f64;
        (var / rates.len() as f64).sqrt()
    });
    (Some(a as f64 / p as f64), err)
}

/// τ_int of every watched orbit, from the runs' records: each run's autocovariance made
/// connected with its own mean (from its batch sums), averaged over runs, windowed. Empty when
/// a run has no record.
///
/// # Errors
/// An invalid mode set in the configuration.
pub fn autocorrelation_times(ck: &Checkpoint) -> Result<Vec<OrbitTau>> {
    let records: Vec<_> = ck.runs.iter().filter_map(|r| r.acf.as_ref()).collect();
    if records.is_empty() || records.len() != ck.runs.len() {
        return Ok(Vec::new());
    }
    let modes = independent_modes(ck)?;
    let orbits = orbit_positions(&modes);
    let lags = records
        .iter()
        .map(|a| a.corr.lags())
        .min_by_key(Vec::len)
        .unwrap_or_default();
    let n_total: u64 = ck.runs.iter().map(|r| r.counts.iter().sum::<u64>()).sum();
    let mut out = Vec::new();
    for (k, &mode) in records[0].orbits.iter().enumerate() {
        let Some(j) = modes.iter().position(|&m| m == mode) else {
            continue;
        };
        let pos = &orbits[j];
        let mut cov = vec![0.0; lags.len()];
        for (r, a) in ck.runs.iter().zip(&records) {
            let total = r.counts.iter().sum::<u64>().max(1) as f64;
            let mean = pos
                .iter()
                .map(|&p| r.sums.iter().map(|b| f64::from_bits(b[p])).sum::<f64>() / total)
                .sum::<f64>()
                / pos.len() as f64
                - f64::from_bits(a.offset[k]);
            let raw = &a.corr.correlation()[k];
            for (c, x) in cov.iter_mut().zip(raw) {
                *c += (x - mean * mean) / records.len() as f64;
            }
        }
        let Some((tau, window, ok)) = integrated_time(&lags, &cov) else {
            continue;
        };
        out.push(OrbitTau {
            mode,
            abs_n: ((mode.0 * mode.0 + mode.1 * mode.1) as f64).sqrt(),
            tau,
            tau_err: tau_error(tau, window, n_total as f64),
            window,
            window_ok: ok,
            ess: n_total as f64 / (2.0 * tau),
        });
    }
    Ok(out)
}
