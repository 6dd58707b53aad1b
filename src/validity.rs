//! Where the first-order SCE holds: a sweep of simulations over (g, N, mode set), each cell
//! read by bands of |n| against the SCE of its own mode set ([`crate::analysis::validity`]),
//! first order and screened (THEORY.md §9; the screened closure is theory read against the
//! same simulation, so it never enters a cell's plan or its cache key), beside the exactly
//! solvable 0-D analogue ([`crate::zero_d`]).
//!
//! A cell is planned from its own lattice SCE Γ_n (solved once per cell): exp-lm, whose OU part
//! around Γ_n is exact, with dt = 0.25/max_n(Γ_n − g|n|⁴) (the part it treats explicitly; at
//! g = 0.1 this is ≈ 0.4/max Γ_n, where docs/benchmarks.md measured exp-lm within ~1 % in
//! every band, and at g = 0 it is 0.25/max Γ_n), capped at 0.25/Γ₁ so slow modes are resolved,
//! started from the SCE Gaussian with a burn-in of 3/Γ₁, and run for a wall-time budget per
//! cell that grows with N (the cost model below). A cell that blows up is retried once at half
//! the step (same time span) and marked; a second failure is recorded, never fatal. Cells
//! are simulated through [`crate::report::cache`], so a killed sweep resumes where it stopped.
//!
//! Beyond one machine (docs/cluster.md): a [`Shard`] `K/M` is a filter on the planned cells
//! (index ≡ K mod M), so M processes on a shared file system sweep disjoint cells into the same
//! cache ([`Plan::sweep_shard`]) and a plain sweep afterwards reads them all; the cache is the
//! meeting point. [`Plan::status`] reads how far the cache is without running anything.

use crate::analysis::validity::{bands, with_screened, Band, Prediction};
use crate::error::{Error, Param, Range, Result};
use crate::langevin::{stats::units, Checkpoint, Integrator, Observe, SimConfig};
use crate::model::Noise;
use crate::modes::{ModeKind, ModeSet};
use crate::zero_d::{self, Field, ZeroDPoint};
use serde::Serialize;
use std::path::Path;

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
        if !(self.seconds_at_12.is_finite() && self.seconds_at_12 > 0.0) {
            return Err(Error::bad(
                Param::Budget,
                self.seconds_at_12,
                Range::FiniteAbove(0.0),
            ));
        }
        if self.runs < 2 {
            return Err(Error::bad(Param::Runs, self.runs, Range::AtLeast(2)));
        }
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

/// One task's share of a sweep: the cells whose index in [`ValidityParams::cells`] (sweep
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

/// Steps per second of one run on one core at half-width `n`, exp-lm with the default (f32)
/// cubic term: one step costs a + b·M² ln M with M = [`crate::langevin::cubic::grid_for`]`(n)`,
/// the cubic term's grid, a = 6.9 µs (noise, linear part, bookkeeping) and b = 2.27e-3 µs
/// (the transforms), fitted to CPU time per step measured here at N = 4 and 12 (9.0 and
/// 33.3 µs; N = 8 and 16 measured 13.5 and 58.6 µs against the model's 17.4 and 57.2). The
/// cells' step counts are planned from this model, so the printed estimate is the sweep's time.
/// (Until issue 18 the model was 8,000 steps/s at N = 12 from before the simulator's speed-up,
/// 3.7× slow: cells ran 3.7× fewer steps than their budget allowed.)
pub fn steps_per_second(n: usize) -> f64 {
    let m = crate::langevin::cubic::grid_for(n) as f64;
    1e6 / (6.9 + 2.27e-3 * m * m * m.ln())
}

/// The configuration of one cell, from its lattice SCE `sce` (on [`ModeSet::index`]).
pub fn plan_cell(g: f64, n: usize, kind: ModeKind, sce: &[f64], p: &ValidityParams) -> SimConfig {
    let ms = ModeSet { kind, n };
    let (mut nl_max, mut g_max) = (0.0f64, 0.0f64);
    for (x, y) in ms.modes() {
        let n2 = (x * x + y * y) as f64;
        let gamma = sce[ms.index(x, y)];
        nl_max = nl_max.max(gamma - g * n2 * n2);
        g_max = g_max.max(gamma);
    }
    let gamma1 = sce[ms.index(1, 0)];
    let dt_stiff = if nl_max > 0.0 {
        0.25 / nl_max
    } else {
        0.25 / g_max
    };
    let dt = dt_stiff.min(0.25 / gamma1);
    // Wall time of the cell: the N = 12 budget scaled by the cost ratio, at most 4× smaller.
    let rate = steps_per_second(n);
    let seconds = p.seconds_at_12 * (steps_per_second(12) / rate).max(0.25);
    // Two cores: runs/2 rounds of one run per core.
    let rounds = p.runs.div_ceil(2) as f64;
    let burn = ((3.0 / gamma1) / dt).ceil().max(1_000.0) as u64;
    let steps = ((seconds * rate / rounds) as u64).max(burn + 2_000);
    SimConfig {
        g,
        n,
        modes: kind,
        dt,
        steps,
        burn_in: burn,
        runs: p.runs,
        seed: p.seed,
        integrator: Integrator::ExpLm,
        linear: false,
        first_run: 0,
        sce_start: true,
        corr_lags: None,
        precision: crate::langevin::config::DEFAULT_PRECISION,
        noise: Default::default(),
    }
}

/// One cell of the map.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Cell {
    /// Coupling.
    pub g: f64,
    /// Half-width.
    pub n: usize,
    /// Mode set.
    pub modes: ModeKind,
    /// Time step used (halved after a blow-up).
    pub dt: f64,
    /// Runs.
    pub runs: usize,
    /// Time units per run after the burn-in.
    pub time_units: f64,
    /// S/S_SCE − 1 by bands of |n|.
    pub bands: Vec<Band>,
    /// Mean of S/S_SCE − 1 over the independent modes with |n| ≥ 2.
    pub excess_all: Option<f64>,
    /// Its standard error between runs.
    pub excess_all_err: Option<f64>,
    /// Mean of S/S_screened − 1 over the same modes against the screened closure (THEORY.md
    /// §9), solved from the cell's model when the cell is read (theory only: the cached
    /// simulation is the same); `None` when that solve failed (`screened_error`).
    pub excess_all_screened: Option<f64>,
    /// Its standard error between runs.
    pub excess_all_screened_err: Option<f64>,
    /// Why the cell has no screened comparison, if its screened solve failed.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub screened_error: Option<String>,
    /// Degrees of freedom of the errors (runs − 1).
    pub dof: usize,
    /// Whether the first attempt blew up and the cell was rerun at half the step.
    pub retried: bool,
    /// Why the cell has no result, if it failed twice.
    pub error: Option<String>,
    /// The forcing; absent from the JSON when conserved (the map's form before the choice).
    #[serde(skip_serializing_if = "Noise::is_conserved")]
    pub noise: Noise,
}

/// The whole map, with the 0-D curves.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ValidityResult {
    /// One per (g, N, mode set).
    pub cells: Vec<Cell>,
    /// The 0-D analogue: `real` and `complex` curves of exact/closure − 1 against φ.
    pub zero_d: ZeroD,
}

/// The two 0-D curves.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ZeroD {
    /// dx = −(ax + bx³)dt + dW.
    pub real: Vec<ZeroDPoint>,
    /// dξ = −(aξ + b|ξ|²ξ)dt + dW.
    pub complex: Vec<ZeroDPoint>,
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

/// How far a sweep is, read from its cache ([`Plan::status`]).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct SweepStatus {
    /// The shard asked about (`None`: the whole plan).
    pub shard: Option<Shard>,
    /// Cells whose simulation is finished in the cache.
    pub cells_done: usize,
    /// Cells asked about.
    pub cells_total: usize,
    /// Steps (summed over runs) in the cache.
    pub steps_done: u64,
    /// Steps (summed over runs) of every cell asked about (a retried cell counts its retry).
    pub steps_total: u64,
    /// The steps still to run at [`steps_per_second`], one process on two cores, seconds.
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
}

/// The 0-D curves on 41 values of φ from 0 to 1.
pub fn zero_d_curves() -> ZeroD {
    ZeroD {
        real: zero_d::curve(Field::Real, 41),
        complex: zero_d::curve(Field::Complex, 41),
    }
}

/// A finished cell's bands, against the first-order SCE `sce` and the screened closure (solved
/// here, once per cell; a failure is recorded in the cell, not returned).
///
/// # Errors
/// An invalid mode set in the checkpoint.
pub fn read_cell(ck: &Checkpoint, sce: &[f64], retried: bool) -> Result<Cell> {
    let c = &ck.config;
    let model = c.model()?;
    let u = units(ck)?;
    let (mut b, all) = bands(
        &u,
        &Prediction::from_gamma(&model, &u.modes, sce),
        &model.modes,
    );
    let (all_screened, screened_error) =
        match crate::lattice::sce_gamma_with(&model, crate::lattice::Closure::Screened) {
            Ok(gs) => (
                with_screened(
                    &mut b,
                    &u,
                    &Prediction::from_gamma(&model, &u.modes, &gs),
                    &model.modes,
                ),
                None,
            ),
            Err(e) => (None, Some(format!("the screened SCE did not solve: {e}"))),
        };
    Ok(Cell {
        g: c.g,
        n: c.n,
        modes: c.modes,
        dt: c.dt,
        runs: c.runs,
        time_units: (c.steps - c.burn_in) as f64 * c.dt,
        bands: b,
        excess_all: all.map(|a| a.value),
        excess_all_err: all.map(|a| a.err),
        excess_all_screened: all_screened.map(|a| a.value),
        excess_all_screened_err: all_screened.map(|a| a.err),
        screened_error,
        dof: u.dof(),
        retried,
        error: None,
        noise: c.noise,
    })
}

/// A sweep planned once: every cell's configuration and lattice SCE (solved once per cell and
/// used for the step, the burn-in, the start and the excess).
#[derive(Debug, Clone)]
pub struct Plan {
    /// Per cell: its configuration and the SCE Γ of its mode set.
    pub cells: Vec<(SimConfig, Vec<f64>)>,
    runs: usize,
}

impl Plan {
    /// Plan every cell of `p`.
    ///
    /// # Errors
    /// Invalid parameters; lattice solver errors.
    pub fn new(p: &ValidityParams) -> Result<Self> {
        Self::with_noise(p, Noise::Conserved)
    }

    /// Plan every cell of `p` with the forcing `noise`: each cell's SCE, step and excess are
    /// those of its own noise (for white noise S_SCE = 1/(2Γ_n) of the white SCE). The noise is
    /// part of each cell's configuration and so of its cache key, which for conserved noise is
    /// the one [`Plan::new`] always had (the configuration leaves conserved noise out of its
    /// JSON): caches of earlier sweeps stay valid.
    ///
    /// # Errors
    /// As [`Plan::new`].
    pub fn with_noise(p: &ValidityParams, noise: Noise) -> Result<Self> {
        p.validate()?;
        let mut cells = Vec::new();
        for (g, n, kind) in p.cells() {
            let model = crate::model::Model::with_noise(g, ModeSet::new(kind, n)?, noise)?;
            let sce = crate::lattice::sce_gamma(&model)?;
            let mut cfg = plan_cell(g, n, kind, &sce, p);
            cfg.noise = noise;
            cells.push((cfg, sce));
        }
        Ok(Plan {
            cells,
            runs: p.runs,
        })
    }

    /// Steps (summed over runs) and estimated seconds on two cores of the whole sweep, before
    /// it starts: the progress bar's total and the budget printed before the first cell.
    pub fn budget(&self) -> (u64, f64) {
        let (mut steps, mut secs) = (0u64, 0.0);
        for (c, _) in &self.cells {
            steps += c.steps * c.runs as u64;
            secs += c.steps as f64 * self.runs.div_ceil(2) as f64 / steps_per_second(c.n);
        }
        (steps, secs)
    }

    /// Sweep every cell, simulations cached under `out/cache`; `each` is told every finished
    /// cell (index, cell) as it completes, so a caller can save partial results.
    ///
    /// # Errors
    /// Errors other than a numerical failure (I/O of the cache). A cell's own blow-ups are
    /// recorded in the cell, not returned.
    pub fn sweep(
        &self,
        out: &Path,
        obs: &dyn Observe,
        each: &mut dyn FnMut(usize, &Cell),
    ) -> Result<ValidityResult> {
        self.sweep_hooked(out, obs, each, &mut || Ok(()))
    }

    /// [`Plan::sweep`] with `hook` called after every saved chunk of every cell: an error from
    /// it (e.g. [`Error::Interrupted`]) stops the sweep at once, finished chunks cached.
    ///
    /// # Errors
    /// As [`Plan::sweep`], and whatever `hook` returns.
    pub fn sweep_hooked(
        &self,
        out: &Path,
        obs: &dyn Observe,
        each: &mut dyn FnMut(usize, &Cell),
        hook: &mut dyn FnMut() -> Result<()>,
    ) -> Result<ValidityResult> {
        let mut cells = Vec::new();
        for k in 0..self.cells.len() {
            let cell = self.cell(k, out, obs, hook)?;
            each(k, &cell);
            cells.push(cell);
        }
        Ok(ValidityResult {
            cells,
            zero_d: zero_d_curves(),
        })
    }

    /// Sweep only the cells of `shard` into the cache under `out` (shared by every shard), as
    /// [`Plan::sweep_hooked`] does: shards hold disjoint cells and every cell is its own cache
    /// file, written atomically, so shards run side by side; a plain sweep afterwards reads
    /// every cell from the cache. `each` is told the plan's index of every finished cell.
    ///
    /// # Errors
    /// As [`Plan::sweep_hooked`].
    pub fn sweep_shard(
        &self,
        shard: Shard,
        out: &Path,
        obs: &dyn Observe,
        each: &mut dyn FnMut(usize, &Cell),
        hook: &mut dyn FnMut() -> Result<()>,
    ) -> Result<ShardResult> {
        let mut cells = Vec::new();
        for index in self.indices(Some(shard)) {
            let cell = self.cell(index, out, obs, hook)?;
            each(index, &cell);
            cells.push(ShardCell { index, cell });
        }
        Ok(ShardResult {
            shard,
            plan_cells: self.cells.len(),
            cells,
        })
    }

    /// The indices of the cells of `shard` (every cell for `None`), in sweep order.
    pub fn indices(&self, shard: Option<Shard>) -> Vec<usize> {
        (0..self.cells.len())
            .filter(|&k| shard.is_none_or(|s| s.holds(k)))
            .collect()
    }

    /// How far the cells of `shard` (every cell for `None`) are in the cache under `out`,
    /// without running anything: cells and steps done, and the time the rest takes at
    /// [`steps_per_second`] (one process on two cores, as [`Plan::budget`]). A cell whose
    /// retry at half the step is in the cache counts the retry; one that failed twice stays
    /// "not done" (the sweep records it without a result).
    pub fn status(&self, out: &Path, shard: Option<Shard>) -> SweepStatus {
        use crate::report::cache::remaining_steps;
        let rounds = self.runs.div_ceil(2) as f64;
        let mut s = SweepStatus {
            shard,
            cells_done: 0,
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
            let all = total(used);
            s.cells_total += 1;
            s.cells_done += usize::from(left == 0);
            s.steps_done += all - left;
            s.steps_total += all;
            s.remaining_seconds +=
                left as f64 * rounds / (used.runs as f64 * steps_per_second(used.n));
            s.cells.push(CellStatus {
                index,
                g: cfg.g,
                n: cfg.n,
                modes: cfg.modes,
                steps_done: all - left,
                steps_total: all,
                done: left == 0,
                retried,
            });
        }
        s
    }

    /// Cell `k`: its simulation (from the cache when finished) read by bands; after a blow-up
    /// the retry at half the step; after a second one the cell with its error.
    fn cell(
        &self,
        k: usize,
        out: &Path,
        obs: &dyn Observe,
        hook: &mut dyn FnMut() -> Result<()>,
    ) -> Result<Cell> {
        use crate::report::cache::simulation_hooked;
        let (cfg, sce) = &self.cells[k];
        Ok(match simulation_hooked(out, cfg, obs, hook) {
            Ok((ck, _)) => read_cell(&ck, sce, false)?,
            Err(first) if first.exit_code() == 1 => {
                let half = halved(cfg);
                match simulation_hooked(out, &half, obs, hook) {
                    Ok((ck, _)) => read_cell(&ck, sce, true)?,
                    Err(second) if second.exit_code() == 1 => Cell {
                        g: cfg.g,
                        n: cfg.n,
                        modes: cfg.modes,
                        dt: half.dt,
                        runs: half.runs,
                        time_units: (half.steps - half.burn_in) as f64 * half.dt,
                        bands: vec![],
                        excess_all: None,
                        excess_all_err: None,
                        excess_all_screened: None,
                        excess_all_screened_err: None,
                        screened_error: None,
                        dof: half.runs - 1,
                        retried: true,
                        error: Some(format!("{first}; at half the step: {second}")),
                        noise: cfg.noise,
                    },
                    Err(e) => return Err(e),
                }
            }
            Err(e) => return Err(e),
        })
    }
}

/// The retry of a cell that blew up: half the step over the same time span.
fn halved(cfg: &SimConfig) -> SimConfig {
    let mut half = cfg.clone();
    half.dt = cfg.dt / 2.0;
    half.steps = cfg.steps * 2;
    half.burn_in = cfg.burn_in * 2;
    half
}
