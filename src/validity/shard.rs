//! One task's share of a sweep (a filter on the plan's cells) and what it returns.

use super::Cell;
use crate::error::{Error, Param, Range, Result};
use serde::Serialize;

/// One task's share of a sweep: the cells whose index in [`super::ValidityParams::cells`] (sweep
/// order) is ≡ `index` (mod `count`). Round robin, so every shard gets cells of every N.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
pub struct Shard {
    /// K, 0 ≤ K < M: this task's index (Slurm's `SLURM_ARRAY_TASK_ID` of an array `0-(M-1)`).
    pub index: usize,
    /// M ≥ 1: the number of tasks.
    pub count: usize,
}

impl Shard {
    /// Shard `index` of `count`.
    ///
    /// # Errors
    /// [`Error::Invalid`] (named `shard`) unless `count ≥ 1` and `index < count`.
    pub fn new(index: usize, count: usize) -> Result<Self> {
        if count == 0 || index >= count {
            return Err(Error::bad(
                Param::Shard,
                format!("{index}/{count}"),
                Range::ShardForm,
            ));
        }
        Ok(Shard { index, count })
    }

    /// Parse `"K/M"`.
    ///
    /// # Errors
    /// [`Error::Invalid`] (named `shard`) for anything but two whole numbers `K/M` with
    /// `0 ≤ K < M`.
    pub fn parse(s: &str) -> Result<Self> {
        let shown = if s.is_empty() { "(empty)" } else { s };
        let bad = || Error::bad(Param::Shard, shown, Range::ShardForm);
        let (k, m) = s.split_once('/').ok_or_else(bad)?;
        let whole = |t: &str| t.trim().parse::<usize>().map_err(|_| bad());
        let (k, m) = (whole(k)?, whole(m)?);
        Shard::new(k, m).map_err(|_| bad())
    }

    /// Whether cell `k` (its index in sweep order) belongs to this shard.
    pub fn holds(&self, k: usize) -> bool {
        k % self.count == self.index
    }
}

impl std::fmt::Display for Shard {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "{}/{}", self.index, self.count)
    }
}

/// What one shard swept: its cells only, each with its index in the whole plan.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ShardResult {
    /// Which shard.
    pub shard: Shard,
    /// Cells in the whole plan (every shard together).
    pub plan_cells: usize,
    /// This shard's cells, in sweep order.
    pub cells: Vec<ShardCell>,
}

/// A cell of a shard.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ShardCell {
    /// Its index in the plan (sweep order).
    pub index: usize,
    /// The cell.
    #[serde(flatten)]
    pub cell: Cell,
}
