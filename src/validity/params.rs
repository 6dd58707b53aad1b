//! What a sweep covers: the grid of (g, N, mode set), the budget, the runs and the seed, validated
//! once, and the cells in sweep order (the order every shard indexes).

use crate::error::{Error, Param, Range, Result};
use crate::modes::ModeKind;

/// The largest budget of a cell at N = 12, seconds (11.6 days: the default grid's 42 cells
/// would then take some two years on two cores). Beyond it a cell's steps leave what its
/// counters and the progress totals hold.
pub const MAX_BUDGET: f64 = 1e6;

/// What to sweep.
#[derive(Debug, Clone, PartialEq)]
pub struct ValidityParams {
    /// Couplings g ≥ 0.
    pub gs: Vec<f64>,
    /// Half-widths N ≥ 2.
    pub ns: Vec<usize>,
    /// Mode sets.
    pub modes: Vec<ModeKind>,
    /// Wall-time budget of a cell at N = 12 on this machine's two cores, seconds (other N
    /// scale with the cost model); the default grid takes ≈ 14 cells × (1 + 0.3 + 0.1) × this.
    pub seconds_at_12: f64,
    /// Independent runs per cell (even, so both cores stay busy).
    pub runs: usize,
    /// Seed of every cell.
    pub seed: u64,
    /// How each cell's exp-lm step is chosen.
    pub step: StepRule,
}

/// How a sweep chooses each cell's exp-lm step from the cell's SCE.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum StepRule {
    /// 0.25/max(Γ_n − g|n|⁴), at most 0.25/Γ₁ ([`crate::langevin::advice::sweep_dt`]): the
    /// map's own step, so every cell already in a cache keeps its key.
    #[default]
    Sweep,
    /// [`crate::langevin::advice::advised_dt`]: twice that where the linear part dominates
    /// (g ≳ 1), the same elsewhere. At g ≥ 1 a cell then covers twice the time for its budget;
    /// its cache key differs from the sweep rule's.
    Advised,
}

impl Default for ValidityParams {
    fn default() -> Self {
        ValidityParams {
            gs: vec![0.0, 0.01, 0.1, 0.3, 1.0, 3.0, 10.0],
            ns: vec![4, 8, 12],
            modes: vec![ModeKind::Square, ModeKind::Disk],
            seconds_at_12: 36.0,
            runs: 4,
            seed: 1,
            step: StepRule::Sweep,
        }
    }
}

impl ValidityParams {
    /// Validate every list.
    ///
    /// # Errors
    /// [`Error::Invalid`] naming the list and its range.
    pub fn validate(&self) -> Result<()> {
        if self.gs.is_empty() {
            return Err(Error::bad(Param::G, "(none)", Range::NonEmpty));
        }
        if let Some(g) = self.gs.iter().find(|g| !(g.is_finite() && **g >= 0.0)) {
            return Err(Error::bad(Param::G, g, Range::FiniteAtLeast(0.0)));
        }
        if self.ns.is_empty() {
            return Err(Error::bad(Param::N, "(none)", Range::NonEmpty));
        }
        if let Some(n) = self.ns.iter().find(|n| !(2..=64).contains(*n)) {
            return Err(Error::bad(Param::N, n, Range::Between { lo: 2, hi: 64 }));
        }
        if self.modes.is_empty() {
            return Err(Error::bad(
                Param::Modes,
                "(none)",
                Range::OneOf(&["square", "disk"]),
            ));
        }
        if !(self.seconds_at_12 > 0.0 && self.seconds_at_12 <= MAX_BUDGET) {
            return Err(Error::bad(
                Param::Budget,
                self.seconds_at_12,
                Range::LeftOpen {
                    lo: 0.0,
                    hi: MAX_BUDGET,
                },
            ));
        }
        if self.runs < 2 {
            return Err(Error::bad(Param::Runs, self.runs, Range::AtLeast(2)));
        }
        // The largest N's cell holds the most; no correlators in a sweep.
        let n = self.ns.iter().copied().max().unwrap_or(2);
        crate::sysinfo::check_fits(Param::Runs, self.runs, |r| {
            crate::langevin::config::sim_memory_bytes(n, r, 1, None, None)
        })?;
        // A repeated value would plan two cells of one configuration, one cache file: two
        // shards would then run the same simulation side by side.
        if let Some(g) = repeated(&self.gs) {
            return Err(Error::bad(Param::G, g, Range::Distinct));
        }
        if let Some(n) = repeated(&self.ns) {
            return Err(Error::bad(Param::N, n, Range::Distinct));
        }
        if let Some(m) = repeated(&self.modes) {
            return Err(Error::bad(
                Param::Modes,
                format!("{m:?}").to_lowercase(),
                Range::Distinct,
            ));
        }
        Ok(())
    }

    /// Every cell, in sweep order (N, then mode set, then g).
    pub fn cells(&self) -> Vec<(f64, usize, ModeKind)> {
        let mut out = Vec::new();
        for &n in &self.ns {
            for &m in &self.modes {
                for &g in &self.gs {
                    out.push((g, n, m));
                }
            }
        }
        out
    }
}

/// The first value of `v` that occurs again later in it.
fn repeated<T: PartialEq + Copy>(v: &[T]) -> Option<T> {
    v.iter()
        .enumerate()
        .find(|(i, x)| v[i + 1..].contains(x))
        .map(|(_, x)| *x)
}
