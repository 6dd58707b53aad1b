//! How far a sweep is, read from its cache without running anything ([`Plan::status`]).

use super::plan::{halved, step_seconds};
use super::{Plan, Shard};
use crate::langevin::SimConfig;
use crate::modes::ModeKind;
use serde::Serialize;
use std::path::Path;

/// How far a sweep is, read from its cache ([`Plan::status`]).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct SweepStatus {
    /// The shard asked about (`None`: the whole plan).
    pub shard: Option<Shard>,
    /// Whether there is a cache under the directory at all (`DIR/cache`); without one every
    /// count below is that of a sweep not begun.
    pub cache_found: bool,
    /// Cells whose simulation is finished in the cache.
    pub cells_done: usize,
    /// Cells the cache records as failed twice (not rerun unless the plan retries them; their
    /// steps then count as still to run).
    pub cells_failed: usize,
    /// Cells asked about.
    pub cells_total: usize,
    /// Steps (summed over runs) in the cache.
    pub steps_done: u64,
    /// Steps (summed over runs) of every cell asked about (a retried cell counts its retry).
    pub steps_total: u64,
    /// The steps still to run at [`step_seconds`], one process on two cores, seconds.
    pub remaining_seconds: f64,
    /// Per cell.
    pub cells: Vec<CellStatus>,
}

/// One cell's state in the cache.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct CellStatus {
    /// Its index in the plan (sweep order).
    pub index: usize,
    /// Coupling.
    pub g: f64,
    /// Half-width.
    pub n: usize,
    /// Mode set.
    pub modes: ModeKind,
    /// Steps (summed over runs) in the cache.
    pub steps_done: u64,
    /// Steps (summed over runs) of the cell.
    pub steps_total: u64,
    /// Whether its simulation is finished.
    pub done: bool,
    /// Whether the cache holds its retry at half the step (the first attempt blew up).
    pub retried: bool,
    /// Why it failed twice, if the cache records that.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub failed: Option<String>,
}

impl Plan {
    /// How far the cells of `shard` (every cell for `None`) are in the cache under `out`,
    /// without running anything: cells and steps done, and the time the rest takes at
    /// [`step_seconds`] (one process on two cores, as [`Plan::budget`]). A cell whose
    /// retry at half the step is in the cache counts the retry. One that the cache records as
    /// failed twice ([`super::cache`]) is "failed", not "done": the steps it ran count, and
    /// nothing is left of it unless the plan retries failed cells ([`Plan::retry_failed`]).
    pub fn status(&self, out: &Path, shard: Option<Shard>) -> SweepStatus {
        use crate::sim_cache::remaining_steps;
        let rounds = self.runs.div_ceil(2) as f64;
        let mut s = SweepStatus {
            shard,
            cache_found: out.join("cache").is_dir(),
            cells_done: 0,
            cells_failed: 0,
            cells_total: 0,
            steps_done: 0,
            steps_total: 0,
            remaining_seconds: 0.0,
            cells: Vec::new(),
        };
        for index in self.indices(shard) {
            let cfg = &self.cells[index].0;
            let total = |c: &SimConfig| c.steps * c.runs as u64;
            let half = halved(cfg);
            let (mut used, mut left, mut retried) = (cfg, remaining_steps(out, cfg), false);
            if left > 0 && remaining_steps(out, &half) < total(&half) {
                (used, left, retried) = (&half, remaining_steps(out, &half), true);
            }
            let failed = super::cache::read_failure(out, cfg).filter(|_| left > 0);
            let mut all = total(used);
            if failed.is_some() && !self.retry_failed {
                // What ran stays counted; nothing is left to run.
                all -= left;
                left = 0;
            }
            s.cells_total += 1;
            s.cells_done += usize::from(left == 0 && failed.is_none());
            s.cells_failed += usize::from(failed.is_some());
            s.steps_done += all - left;
            s.steps_total += all;
            s.remaining_seconds += left as f64 * rounds * step_seconds(used.n) / used.runs as f64;
            s.cells.push(CellStatus {
                index,
                g: cfg.g,
                n: cfg.n,
                modes: cfg.modes,
                steps_done: all - left,
                steps_total: all,
                done: left == 0 && failed.is_none(),
                retried,
                failed,
            });
        }
        s
    }
}
