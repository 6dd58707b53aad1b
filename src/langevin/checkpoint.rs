//! A run's complete state, the ensemble's checkpoint, and the exact merge of array jobs.

use super::autocorr::AutocorrRecord;
use super::config::SimConfig;
use super::correlator::MultiTau;
use super::rng::Rng;
use crate::error::{Error, Param, Range, Result};
use serde::{Deserialize, Serialize};

/// One run's complete state: enough to continue it bit for bit.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct RunState {
    /// Steps done.
    pub step: u64,
    /// ξ on the independent half-modes, as (re, im) bit patterns.
    pub xi: Vec<(u64, u64)>,
    /// The generator.
    pub rng: Rng,
    /// Σ |ξ_n|² per batch and half-mode, as bit patterns.
    pub sums: Vec<Vec<u64>>,
    /// Samples per batch.
    pub counts: Vec<u64>,
    /// The time-correlation accumulator of every independent mode, when the configuration asks
    /// for correlations.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub corr: Option<MultiTau>,
    /// The stabilised integrators' stage count in force ([`super::rock`]); absent otherwise.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub rock: Option<super::rock::RockState>,
    /// The sampler's Metropolis–Hastings counts after the burn-in ([`super::mala`]); absent for
    /// the Langevin integrators.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub mh: Option<MhCounts>,
    /// The autocorrelation record of the watched orbits' S estimators
    /// ([`super::autocorr`]), when the run keeps one (always for `sample`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub acf: Option<AutocorrRecord>,
}

/// Proposals and acceptances of a Metropolis–Hastings chain.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Serialize, Deserialize)]
pub struct MhCounts {
    /// Proposals made after the burn-in.
    pub proposed: u64,
    /// Of them, accepted.
    pub accepted: u64,
}

/// The checkpoint format written now. Version 2: the normals are the ziggurat's (version 1 was
/// Box–Muller with a spare normal in the generator state), so a version-1 file cannot continue
/// its stream and is refused.
pub const CHECKPOINT_VERSION: u32 = 2;

/// A checkpoint: configuration and every run's state.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Checkpoint {
    /// Format version.
    pub version: u32,
    /// The configuration these states belong to.
    pub config: SimConfig,
    /// Run states.
    pub runs: Vec<RunState>,
}

impl Checkpoint {
    /// Whether every run has done all its steps.
    pub fn finished(&self) -> bool {
        self.runs.iter().all(|r| r.step >= self.config.steps)
    }
}

/// Check that a checkpoint can continue `cfg` with `modes` independent modes, of which the
/// correlator records `corr_modes` (or all `modes`, as checkpoints before that did): every field
/// first ([`Checkpoint::validate`]), then the configuration. Errors name `resume` = `name`.
///
/// # Errors
/// [`Error::Invalid`] (named `resume`) for another format version, a corrupt file, another
/// configuration, or a checkpoint without the correlations `cfg` asks for (or with correlations
/// it does not ask for).
pub(crate) fn check_resume(
    c: &Checkpoint,
    cfg: &SimConfig,
    modes: usize,
    corr_modes: usize,
    name: &str,
) -> Result<()> {
    c.validate(Param::Resume, name)?;
    if &c.config != cfg {
        let mut other = c.config.clone();
        other.corr_lags = cfg.corr_lags;
        if &other == cfg {
            // The configurations differ only in corr_lags.
            return Err(Error::bad(
                Param::Resume,
                name,
                Range::SameCorrelations {
                    file: c.config.corr_lags,
                    asked: cfg.corr_lags,
                },
            ));
        }
        return Err(Error::bad(Param::Resume, name, Range::SameConfig));
    }
    let corr_ok = |r: &RunState| match (&r.corr, cfg.corr_lags) {
        (None, None) => true,
        (Some(m), Some(p)) => {
            m.lags_per_level() == p && (m.modes() == modes || m.modes() == corr_modes)
        }
        _ => false,
    };
    if c.runs.len() != cfg.runs || c.runs.iter().any(|r| r.xi.len() != modes || !corr_ok(r)) {
        return Err(Error::bad(Param::Resume, name, Range::Consistent));
    }
    Ok(())
}

/// Combine finished checkpoints of one configuration made as separate jobs (disjoint
/// `first_run` ranges) into the checkpoint of a single job over all their runs. When the ranges
/// tile 0..R it equals, state for state, the checkpoint of one `--runs R` invocation (each run's
/// correlator travels with its run, so correlations merge exactly too). Each part is checked
/// first ([`Checkpoint::validate`]); errors name it by its position, `[0]`, `[1]`, … (as a
/// Python list is indexed): [`merge_named`] names them by file.
///
/// # Errors
/// As [`merge_named`].
pub fn merge(parts: Vec<Checkpoint>) -> Result<Checkpoint> {
    merge_named(
        parts
            .into_iter()
            .enumerate()
            .map(|(i, c)| (format!("[{i}]"), c))
            .collect(),
    )
}

/// [`merge`] of checkpoints with names (their files): an error names the part it is about.
///
/// # Errors
/// [`Error::Invalid`] (named `inputs`) for an empty list, a part that fails
/// [`Checkpoint::validate`], differing configurations, overlapping run ranges, or unfinished
/// runs.
pub fn merge_named(mut parts: Vec<(String, Checkpoint)>) -> Result<Checkpoint> {
    if parts.is_empty() {
        return Err(Error::bad(Param::Inputs, "(none)", Range::NonEmpty));
    }
    for (name, p) in &parts {
        p.validate(Param::Inputs, name)?;
    }
    parts.sort_by_key(|(_, c)| c.config.first_run);
    let base = parts[0].1.config.clone();
    let same = |c: &SimConfig| {
        let mut a = c.clone();
        a.runs = base.runs;
        a.first_run = base.first_run;
        a == base
    };
    let mut next = base.first_run;
    for (name, p) in &parts {
        if !same(&p.config) {
            return Err(Error::bad(Param::Inputs, name, Range::Mergeable));
        }
        if p.config.first_run < next {
            return Err(Error::bad(
                Param::Inputs,
                name,
                Range::Disjoint {
                    run: p.config.first_run,
                },
            ));
        }
        if p.runs.iter().any(|r| r.step != p.config.steps) {
            return Err(Error::bad(Param::Inputs, name, Range::AllFinished));
        }
        // Validated: first_run + runs does not overflow.
        next = p.config.first_run + p.config.runs;
    }
    let mut config = base;
    config.runs = parts.iter().map(|(_, p)| p.config.runs).sum();
    Ok(Checkpoint {
        version: CHECKPOINT_VERSION,
        config,
        runs: parts.into_iter().flat_map(|(_, p)| p.runs).collect(),
    })
}
