//! The one rule for error bars: a statistic's error is its scatter between independent units —
//! the runs of an ensemble (or, for a single run, its batches) — never between orbits or modes
//! inside a run, which share the run's slow modes. Every error bar of a simulation (S_n, band
//! means, `excess_all`, the fitted A and B, decay rates, the stationarity check) comes from
//! [`jackknife`] or [`jackknife_many`], with `dof` = units − 1 beside it, and intervals or
//! "> kσ" statements use Student-t quantiles ([`t_quantile`]) with that `dof`.
//!
//! Delete-one jackknife (Efron & Stein): with θ̂ = f(ū) on the mean ū of all R units and θ₍ᵢ₎
//! = f(ū₍ᵢ₎) on the mean without unit i, σ² = (R − 1)/R · Σᵢ (θ₍ᵢ₎ − θ̄₍·₎)². For a statistic
//! linear in the unit means it equals the between-unit standard error exactly.

use serde::{Deserialize, Serialize};
use statrs::distribution::{ContinuousCDF, StudentsT};

/// A value with its error and the error's degrees of freedom.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Estimate {
    /// The statistic on the mean of all units.
    pub value: f64,
    /// Its jackknife standard error.
    pub err: f64,
    /// Degrees of freedom of the error: units − 1.
    pub dof: usize,
}

/// The mean vector of `units` (all of one length), leaving out unit `skip` if given.
fn mean_without(units: &[Vec<f64>], skip: Option<usize>) -> Vec<f64> {
    let len = units.first().map_or(0, Vec::len);
    let count = units.len() - usize::from(skip.is_some());
    let mut m = vec![0.0; len];
    for (i, u) in units.iter().enumerate() {
        if Some(i) == skip {
            continue;
        }
        for (mk, x) in m.iter_mut().zip(u) {
            *mk += x;
        }
    }
    m.iter_mut().for_each(|x| *x /= count as f64);
    m
}

/// The jackknife of a scalar statistic `f` of the units' mean. `None` with fewer than two
/// units, or where `f` fails on the whole sample or on a leave-one-out sample.
pub fn jackknife(units: &[Vec<f64>], f: impl Fn(&[f64]) -> Option<f64>) -> Option<Estimate> {
    jackknife_many(units, 1, |m| vec![f(m)]).pop().flatten()
}

/// The jackknife of `k` statistics computed together by `f` (one call per subsample: a fit
/// that returns A and B, every band of a spectrum). Entry j is `None` where `f` gives `None`
/// for it on any subsample, and all are `None` with fewer than two units.
pub fn jackknife_many(
    units: &[Vec<f64>],
    k: usize,
    f: impl Fn(&[f64]) -> Vec<Option<f64>>,
) -> Vec<Option<Estimate>> {
    let r = units.len();
    if r < 2 {
        return vec![None; k];
    }
    let full = f(&mean_without(units, None));
    let loo: Vec<Vec<Option<f64>>> = (0..r).map(|i| f(&mean_without(units, Some(i)))).collect();
    (0..k)
        .map(|j| {
            let value = (*full.get(j)?)?;
            let est: Vec<f64> = loo
                .iter()
                .map(|e| e.get(j).copied().flatten())
                .collect::<Option<_>>()?;
            let m = est.iter().sum::<f64>() / r as f64;
            let var = est.iter().map(|e| (e - m).powi(2)).sum::<f64>() * (r - 1) as f64 / r as f64;
            Some(Estimate {
                value,
                err: var.sqrt(),
                dof: r - 1,
            })
        })
        .collect()
}

/// The jackknife error alone of `f` over the leave-one-out means (no value on the whole sample
/// is needed: for statistics whose value the caller computes otherwise). `None` with fewer than
/// two units or where `f` fails on a subsample.
pub fn jackknife_error(units: &[Vec<f64>], f: impl Fn(&[f64]) -> Option<f64>) -> Option<f64> {
    let r = units.len();
    if r < 2 {
        return None;
    }
    let est: Vec<f64> = (0..r)
        .map(|i| f(&mean_without(units, Some(i))))
        .collect::<Option<_>>()?;
    let m = est.iter().sum::<f64>() / r as f64;
    Some((est.iter().map(|e| (e - m).powi(2)).sum::<f64>() * (r - 1) as f64 / r as f64).sqrt())
}

/// The two-sided Student-t quantile t with P(|T| ≤ t) = `level` for `dof` degrees of freedom
/// (`level` = 0.95 gives 2.776 at dof = 4; ∞ at dof = 0).
pub fn t_quantile(level: f64, dof: usize) -> f64 {
    match StudentsT::new(0.0, 1.0, dof as f64) {
        Ok(t) if dof > 0 => t.inverse_cdf(0.5 + level / 2.0),
        _ => f64::INFINITY,
    }
}

/// The two-sided p-value P(|T| ≥ |t|) of a t-statistic with `dof` degrees of freedom (1 at
/// dof = 0, where nothing can be said).
pub fn t_p_value(t: f64, dof: usize) -> f64 {
    match StudentsT::new(0.0, 1.0, dof as f64) {
        Ok(d) if dof > 0 => 2.0 * d.sf(t.abs()),
        _ => 1.0,
    }
}
