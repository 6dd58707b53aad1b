//! Integrated autocorrelation times of the structure-factor estimators, for the sampler's (and
//! the simulator's) effective samples. The signal of an orbit is the mean of |ξ_m|² over the
//! orbit's independent modes m, the very average S_n is reported as ([`super::stats::moments`]),
//! minus a constant (the SCE's S, to keep the sums small). Each run feeds its signals to a
//! multiple-tau correlator ([`MultiTau`], lags from one step to the run length); the record
//! travels in the run's state, so it resumes and merges with the run.
//!
//! τ_int = ½ + Σ_{t≥1} ρ(t), with ρ the connected autocorrelation averaged over runs, summed
//! exactly on the correlator's unit-spaced first level and by trapezoids on the coarser ones, up
//! to Sokal's automatic window: the smallest lag W with W ≥ c·τ_int(W), c = 6. Its error is
//! Madras and Sokal's, σ_τ ≈ τ √(2(2W + 1)/n) for n samples in all (J. Stat. Phys. 50, 109
//! (1988)). Then Var(S̄) = 2τ_int Var(signal)/n, and the effective samples are n/(2τ_int).

use super::correlator::MultiTau;
use rustfft::num_complex::Complex;
use serde::{Deserialize, Serialize};

type C = Complex<f64>;

/// Sokal's window constant c (W ≥ c·τ): 6 trades bias e^{−c} against noise ∝ √W.
pub const SOKAL_C: f64 = 6.0;

/// One run's autocorrelation record.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct AutocorrRecord {
    /// The representative mode of each watched orbit.
    pub orbits: Vec<(i64, i64)>,
    /// The constant subtracted from each signal, as bits.
    pub offset: Vec<u64>,
    /// The signals' correlator.
    pub corr: MultiTau,
}

/// What an ensemble watches: each orbit's independent-mode positions and offset.
#[derive(Debug, Clone, PartialEq)]
pub struct Watch {
    /// Lags per level of the correlator.
    pub lags: usize,
    /// The representative mode of each orbit.
    pub orbits: Vec<(i64, i64)>,
    /// Positions (among the independent modes) of each orbit's members.
    pub positions: Vec<Vec<usize>>,
    /// The constant subtracted from each signal.
    pub offset: Vec<f64>,
}

impl Watch {
    /// An empty record for one run.
    pub fn record(&self) -> AutocorrRecord {
        AutocorrRecord {
            orbits: self.orbits.clone(),
            offset: self.offset.iter().map(|x| x.to_bits()).collect(),
            corr: MultiTau::new(self.lags, self.orbits.len()),
        }
    }

    /// Fill `out` with the signals of the sample `sample(j)` (one per watched orbit).
    #[inline]
    pub fn signals(&self, sample: impl Fn(usize) -> C, out: &mut [C]) {
        for ((o, pos), off) in out.iter_mut().zip(&self.positions).zip(&self.offset) {
            let m = pos.iter().map(|&j| sample(j).norm_sqr()).sum::<f64>() / pos.len() as f64;
            *o = C::new(m - off, 0.0);
        }
    }
}

/// τ_int of one signal from its lag grid (steps, increasing, starting at 0) and its connected
/// autocovariance there: (τ, window W in steps, whether the window condition was met). Without
/// the condition met (runs too short against τ, or a chain that barely moves) τ is the partial
/// sum at the longest lag: not an estimate.
pub fn integrated_time(lags: &[u64], cov: &[f64]) -> Option<(f64, u64, bool)> {
    let c0 = *cov.first()?;
    // A constant signal (or NaN) has no time to measure.
    if lags.first() != Some(&0) || c0.is_nan() || c0 <= 0.0 {
        return None;
    }
    let rho: Vec<f64> = cov.iter().map(|c| c / c0).collect();
    let mut tau = 0.5;
    for k in 1..lags.len() {
        let span = (lags[k] - lags[k - 1]) as f64;
        // Unit spacing: the term itself; wider: the trapezoid over the integers (t_{k−1}, t_k].
        tau += if span <= 1.0 {
            rho[k]
        } else {
            0.5 * span * (rho[k - 1] + rho[k])
        };
        if lags[k] as f64 >= SOKAL_C * tau {
            return Some((tau, lags[k], true));
        }
    }
    Some((tau, *lags.last()?, false))
}

/// Madras–Sokal's standard error of τ_int with window `w` from `n` samples in all.
pub fn tau_error(tau: f64, w: u64, n: f64) -> f64 {
    tau * (2.0 * (2.0 * w as f64 + 1.0) / n).sqrt()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::langevin::rng::Rng;

    #[test]
    fn an_ar1_series_has_tau_one_half_plus_rho_over_one_minus_rho() {
        // x_{k+1} = ρx_k + √(1 − ρ²)ζ: ρ(t) = ρ^t, τ_int = ½ + ρ/(1 − ρ) exactly. ρ = 0.98 puts
        // the window (~6τ ≈ 300 steps) on the correlator's coarse levels (p = 16), where the
        // trapezoids and block means are what is being tested.
        for rho in [0.5f64, 0.9, 0.98] {
            let want = 0.5 + rho / (1.0 - rho);
            let mut rng = Rng::new(9);
            let mut mt = MultiTau::new(16, 1);
            let n = 2_000_000;
            let (mut x, mut sum) = (0.0f64, 0.0);
            for _ in 0..n {
                x = rho * x + (1.0 - rho * rho).sqrt() * rng.normal();
                sum += x;
                let s = [C::new(x, 0.0)];
                mt.push(&s, &s);
            }
            let mean = sum / n as f64;
            let cov: Vec<f64> = mt.correlation()[0]
                .iter()
                .map(|c| c - mean * mean)
                .collect();
            let (tau, w, ok) = integrated_time(&mt.lags(), &cov).unwrap();
            let err = tau_error(tau, w, n as f64);
            assert!(
                ok && (tau - want).abs() < 4.0 * err + 0.01 * want,
                "ρ {rho}: {tau} ± {err} vs {want}"
            );
            assert!(err < 0.05 * want);
        }
    }
}
