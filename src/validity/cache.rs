//! What the sweep keeps in its cache beside the simulations (those are
//! [`crate::sim_cache`]'s, one checkpoint per configuration): the record of a cell that
//! failed at its step and again at half of it. Later shards, collecting calls and `--status`
//! read the record and report the cell as failed instead of rerunning it; a sweep asked to
//! retry failed cells ([`super::Plan::retry_failed`]) runs it again and removes the record if
//! it then succeeds.
//!
//! The record is `cache/sim-<key>.failed.json` beside the cell's checkpoint `sim-<key>.json`
//! (the same key: the cell's configuration at its planned step), holding that configuration and
//! the reason. It is written atomically, like the checkpoints, so concurrent shards never see
//! half a record.

use crate::error::{Error, Result};
use crate::langevin::SimConfig;
use crate::output::write_file;
use serde::{Deserialize, Serialize};
use std::path::{Path, PathBuf};

/// A cell that failed twice: its planned configuration and what both attempts reached.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Failure {
    /// The cell's configuration at its planned step (the retry ran at half of it).
    pub config: SimConfig,
    /// Both attempts' errors, as the map reports them.
    pub reason: String,
}

/// Where the failure record of the cell planned as `cfg` lives under `out`.
pub fn failure_path(out: &Path, cfg: &SimConfig) -> PathBuf {
    crate::sim_cache::path(out, cfg).with_extension("failed.json")
}

/// The reason the cell planned as `cfg` failed, if the cache under `out` records it (and the
/// record is of this very configuration).
pub fn read_failure(out: &Path, cfg: &SimConfig) -> Option<String> {
    std::fs::read_to_string(failure_path(out, cfg))
        .ok()
        .and_then(|t| serde_json::from_str::<Failure>(&t).ok())
        .filter(|f| &f.config == cfg)
        .map(|f| f.reason)
}

/// Record that the cell planned as `cfg` failed twice, with `reason`.
///
/// # Errors
/// [`Error::Io`] if the cache cannot be written.
pub fn write_failure(out: &Path, cfg: &SimConfig, reason: &str) -> Result<()> {
    let f = Failure {
        config: cfg.clone(),
        reason: reason.to_string(),
    };
    write_file(
        &failure_path(out, cfg),
        &serde_json::to_string(&f).unwrap_or_default(),
    )
}

/// Remove the failure record of `cfg`, if there is one (its retry succeeded).
///
/// # Errors
/// [`Error::Io`] if the record exists and cannot be removed.
pub fn clear_failure(out: &Path, cfg: &SimConfig) -> Result<()> {
    let p = failure_path(out, cfg);
    match std::fs::remove_file(&p) {
        Ok(()) => Ok(()),
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => Ok(()),
        Err(source) => Err(Error::Io {
            path: p.display().to_string(),
            source,
        }),
    }
}
