//! The one check of a checkpoint against its own configuration, made by every reader (`simulate
//! --resume`, `merge`, `plot simulation`/`dynamics`, the report's and the validity map's cache,
//! Python's `merge`) before any index into it is trusted: the format, every configuration field
//! in range, the runs it declares, and per run the field, the batch sums and counts, the
//! correlator, the stabilised steps' state, the sampler's counts and its autocorrelation record
//! — sizes from the configuration alone (counted, not allocated, so an edited `n` costs
//! nothing), counts from the steps done. A file that passes is one a run could have written.

use super::checkpoint::{Checkpoint, RunState, CHECKPOINT_VERSION};
use super::config::SimConfig;
use super::stats::BATCHES;
use crate::error::{Error, Param, Range, Result};
use crate::modes::{ModeKind, ModeSet};
use std::path::Path;

impl Checkpoint {
    /// Check every field against the configuration ([`check`]); the error names `param` with
    /// `name` (the file, or a Python list position) as its value.
    ///
    /// # Errors
    /// [`Error::Invalid`]: [`Range::FormatVersion`] for another format, [`Range::Checkpoint`]
    /// naming the first bad field otherwise.
    pub fn validate(&self, param: Param, name: &str) -> Result<()> {
        if self.version != CHECKPOINT_VERSION {
            return Err(Error::bad(
                param,
                name,
                Range::FormatVersion {
                    file: self.version,
                    current: CHECKPOINT_VERSION,
                },
            ));
        }
        check(self).map_err(|reason| Error::bad(param, name, Range::Checkpoint { reason }))
    }

    /// Parse checkpoint JSON and [`Checkpoint::validate`] it.
    ///
    /// # Errors
    /// [`Error::Invalid`] naming `param` = `name`: [`Range::Checkpoint`] with the parser's
    /// message, or [`Checkpoint::validate`]'s.
    pub fn from_json(bytes: &[u8], param: Param, name: &str) -> Result<Self> {
        let ck: Checkpoint = serde_json::from_slice(bytes).map_err(|e| {
            Error::bad(
                param,
                name,
                Range::Checkpoint {
                    reason: e.to_string(),
                },
            )
        })?;
        ck.validate(param, name)?;
        Ok(ck)
    }

    /// Read the checkpoint file at `path` and [`Checkpoint::validate`] it; errors name `param`
    /// with the file.
    ///
    /// # Errors
    /// [`Range::Readable`] when the file cannot be read; as [`Checkpoint::from_json`].
    pub fn read(path: &Path, param: Param) -> Result<Self> {
        let name = path.display().to_string();
        let bytes = std::fs::read(path).map_err(|e| {
            Error::bad(
                param,
                &name,
                Range::Readable {
                    reason: e.to_string(),
                },
            )
        })?;
        Self::from_json(&bytes, param, &name)
    }
}

/// The independent modes (k_y > 0, or k_y = 0 and k_x > 0) of a mode set, counted without
/// listing them: ((2N+1)² − 1)/2 for the square box, half the lattice points 0 < |n| ≤ N for
/// the disk. `None` when the count would exceed `cap` (a disk's count is bounded below by
/// 1.4(N − 1)² < π(N − √2)²/2 before it is summed, so an absurd N costs nothing).
pub fn independent_count(kind: ModeKind, n: usize, cap: usize) -> Option<usize> {
    let n = n as u128;
    let count = match kind {
        ModeKind::Square => {
            let side = 2 * n + 1;
            (side.checked_mul(side)? - 1) / 2
        }
        ModeKind::Disk => {
            let lower = 1.4 * (n.saturating_sub(1) as f64).powi(2);
            if lower > cap as f64 {
                return None;
            }
            let n = n as i64;
            let all: i64 = (-n..=n)
                .map(|x| 2 * (((n * n - x * x) as f64).sqrt().floor() as i64) + 1)
                .sum();
            ((all - 1) / 2) as u128
        }
    };
    usize::try_from(count).ok().filter(|&c| c <= cap)
}

/// Samples (steps past the burn-in) in each of the [`BATCHES`] batches after `step` steps: the
/// sample at step s > burn-in falls in batch ⌊(s − burn-in − 1)·B/span⌋ (at most B − 1), span =
/// steps − burn-in, as the ensemble assigns them.
pub fn batch_counts(cfg: &SimConfig, step: u64) -> [u64; BATCHES] {
    let span = u128::from(cfg.steps - cfg.burn_in);
    let done = u128::from(step.saturating_sub(cfg.burn_in));
    let b = BATCHES as u128;
    // Batch k holds the samples s' = s − burn-in − 1 in [⌈k·span/B⌉, ⌈(k+1)·span/B⌉).
    let start = |k: u128| (k * span).div_ceil(b).min(done);
    let mut out = [0u64; BATCHES];
    for (k, c) in out.iter_mut().enumerate() {
        let k = k as u128;
        let end = if k + 1 == b { done } else { start(k + 1) };
        *c = (end - start(k).min(end)) as u64;
    }
    out
}

/// Every field of `ck` against its configuration (the format version is the caller's):
/// `Err` names the first bad field and what is wrong with it, in numbers.
///
/// # Errors
/// That description.
pub fn check(ck: &Checkpoint) -> std::result::Result<(), String> {
    let cfg = &ck.config;
    cfg.validate().map_err(|e| match e {
        Error::Invalid {
            param,
            value,
            valid,
        } => format!(
            "config.{} = {value}: {}",
            param.name(),
            valid.describe(param.name(), &|p| format!("config.{}", p.name()))
        ),
        other => format!("config: {other}"),
    })?;
    if ck.runs.len() != cfg.runs {
        return Err(format!(
            "runs: holds {} runs, config.runs = {}",
            ck.runs.len(),
            cfg.runs
        ));
    }
    // The field of every run sets the mode count it can be checked against: a configuration
    // whose count differs (an edited n or mode set) is refused before anything is sized by it.
    let shape = |kind: ModeKind| match kind {
        ModeKind::Square => "square box",
        ModeKind::Disk => "disk",
    };
    let modes = ck.runs.first().map_or(0, |r| r.xi.len());
    match independent_count(cfg.modes, cfg.n, modes) {
        Some(m) if m == modes => {}
        found => {
            return Err(format!(
                "runs[0].xi: holds {modes} modes, config (n = {}, {}) has {}",
                cfg.n,
                shape(cfg.modes),
                found.map_or_else(|| format!("more than {modes}"), |m| m.to_string())
            ))
        }
    }
    let ms = ModeSet::new(cfg.modes, cfg.n).map_err(|e| format!("config: {e}"))?;
    let independent = super::stats::independent_of(&ms);
    let corr_modes = super::stats::correlated_positions(&ms, &independent).len();
    let acf = ck.runs[0].acf.as_ref().map(|a| &a.orbits);
    for (k, r) in ck.runs.iter().enumerate() {
        check_run(cfg, r, modes, corr_modes, &independent)
            .map_err(|why| format!("runs[{k}].{why}"))?;
        if r.acf.as_ref().map(|a| &a.orbits) != acf {
            return Err(format!(
                "runs[{k}].acf: watches other orbits than runs[0] (or none where it has some)"
            ));
        }
    }
    Ok(())
}

/// One run against the configuration; `Err` starts with the field's name.
fn check_run(
    cfg: &SimConfig,
    r: &RunState,
    modes: usize,
    corr_modes: usize,
    independent: &[(i64, i64)],
) -> std::result::Result<(), String> {
    if r.step > cfg.steps {
        return Err(format!(
            "step = {}: beyond config.steps = {}",
            r.step, cfg.steps
        ));
    }
    if r.xi.len() != modes {
        return Err(format!("xi: holds {} modes, not {modes}", r.xi.len()));
    }
    if let Some(j) =
        r.xi.iter()
            .position(|&(a, b)| !(f64::from_bits(a).is_finite() && f64::from_bits(b).is_finite()))
    {
        return Err(format!("xi[{j}]: not finite"));
    }
    if r.rng.state() == [0; 4] {
        return Err("rng: the all-zero state (xoshiro never leaves it)".into());
    }
    if r.sums.len() != BATCHES || r.counts.len() != BATCHES {
        return Err(format!(
            "sums/counts: {} and {} batches, not {BATCHES}",
            r.sums.len(),
            r.counts.len()
        ));
    }
    let want = batch_counts(cfg, r.step);
    for (b, ((&count, sums), &want)) in r.counts.iter().zip(&r.sums).zip(&want).enumerate() {
        if count != want {
            return Err(format!(
                "counts[{b}] = {count}: {} steps of which {} burn-in put {want} samples there",
                r.step, cfg.burn_in
            ));
        }
        if sums.len() != modes {
            return Err(format!(
                "sums[{b}]: holds {} modes, not {modes}",
                sums.len()
            ));
        }
        let bad = sums.iter().position(|&x| {
            let v = f64::from_bits(x);
            !(v.is_finite() && v >= 0.0) || (want == 0 && v != 0.0)
        });
        if let Some(j) = bad {
            return Err(format!(
                "sums[{b}][{j}] = {:e}: a sum of {want} squares must be finite, >= 0{}",
                f64::from_bits(sums[j]),
                if want == 0 { " and 0" } else { "" }
            ));
        }
    }
    let samples = r.step.saturating_sub(cfg.burn_in);
    match (&r.corr, cfg.corr_lags) {
        (None, None) => {}
        (Some(c), Some(p)) => {
            if c.lags_per_level() != p || !(c.modes() == modes || c.modes() == corr_modes) {
                return Err(format!(
                    "corr: {} lags per level over {} modes, config asks {p} over {corr_modes}",
                    c.lags_per_level(),
                    c.modes()
                ));
            }
            c.check(samples).map_err(|why| format!("corr: {why}"))?;
        }
        (Some(_), None) => return Err("corr: present, config.corr_lags is absent".into()),
        (None, Some(_)) => return Err("corr: absent, config.corr_lags asks for one".into()),
    }
    let started = r.step > 0;
    match (&r.rock, cfg.integrator.stabilised() && started) {
        (None, false) => {}
        (Some(s), true) => {
            let rho = f64::from_bits(s.rho);
            if s.stages == 0
                || s.stages as usize > super::rock::MAX_STAGES
                || rho.is_nan()
                || rho < 0.0
            {
                return Err(format!(
                    "rock: {} stages (1..={}) with radius {rho:e} (>= 0)",
                    s.stages,
                    super::rock::MAX_STAGES
                ));
            }
        }
        (Some(_), false) => {
            return Err(format!(
                "rock: present for {} at step {}",
                cfg.integrator.name(),
                r.step
            ))
        }
        (None, true) => return Err(format!("rock: absent for {}", cfg.integrator.name())),
    }
    match (&r.mh, cfg.integrator.sampler() && started) {
        (None, false) => {}
        (Some(m), true) => {
            if m.proposed != samples || m.accepted > m.proposed {
                return Err(format!(
                    "mh: {} accepted of {} proposed; {samples} samples past the burn-in",
                    m.accepted, m.proposed
                ));
            }
        }
        (Some(_), false) => return Err(format!("mh: present for {}", cfg.integrator.name())),
        (None, true) => return Err("mh: absent for the sampler".into()),
    }
    if let Some(a) = &r.acf {
        let n = a.orbits.len();
        if a.offset.len() != n || a.corr.modes() != n {
            return Err(format!(
                "acf: {n} orbits, {} offsets, a correlator over {}",
                a.offset.len(),
                a.corr.modes()
            ));
        }
        if let Some(o) = a.orbits.iter().find(|o| !independent.contains(o)) {
            return Err(format!("acf: orbit {o:?} is not an independent mode"));
        }
        a.corr
            .check(samples)
            .map_err(|why| format!("acf.corr: {why}"))?;
    }
    Ok(())
}
