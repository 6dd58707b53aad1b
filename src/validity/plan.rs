//! A sweep planned once: each cell's configuration from its own lattice SCE (the step, the
//! burn-in, the length from the cost model), and the sweep through the cache, whole or by shard.

use super::{
    read_cell, zero_d_curves, Cell, Shard, ShardCell, ShardResult, ValidityParams, ValidityResult,
};
use crate::error::Result;
use crate::langevin::{Integrator, Observe, SimConfig};
use crate::model::Noise;
use crate::modes::{ModeKind, ModeSet};
use std::path::Path;

/// Steps per second of one run on one core at half-width `n`, exp-lm with the default (f32)
/// cubic term: one step costs a + b·M² ln M with M = [`crate::langevin::cubic::grid_for`]`(n)`,
/// the cubic term's grid, a = 6.9 µs (noise, linear part, bookkeeping) and b = 2.27e-3 µs
/// (the transforms), fitted to CPU time per step measured here at N = 4 and 12 (9.0 and
/// 33.3 µs; N = 8 and 16 measured 13.5 and 58.6 µs against the model's 17.4 and 57.2). The
/// cells' step counts are planned from this model, so the printed estimate is the sweep's time.
/// (A fixed 8,000 steps/s at N = 12, the Box–Muller simulator's rate, is 3.7× slow: cells would run
/// 3.7× fewer steps than their budget allows.)
pub fn steps_per_second(n: usize) -> f64 {
    let m = crate::langevin::cubic::grid_for(n) as f64;
    1e6 / (6.9 + 2.27e-3 * m * m * m.ln())
}

/// The per-step cost measured against [`steps_per_second`]'s model: (half-width, measured CPU
/// µs per step of one exp-lm run on the disk in f32, the median of two to four runs here on a
/// quiet machine, one core and two cores alike within their ±15 % scatter). The model's
/// 2.27e-3·M² ln M treats every grid alike, but at N = 20 the grid M = 84 = 2²·3·7 has a
/// factor 7 and its transforms are slower than the fit (ratio 1.28).
pub const MEASURED_STEP_US: [(usize, f64); 6] = [
    (4, 7.0),
    (8, 14.3),
    (12, 33.0),
    (16, 54.0),
    (20, 100.0),
    (24, 152.0),
];

/// Estimated CPU seconds of one step of one run at half-width `n`, for the budget a sweep
/// prints ([`Plan::budget`]) and the time `--status` says is left: [`steps_per_second`]'s
/// model times the measured/model ratio of [`MEASURED_STEP_US`], interpolated linearly in
/// `n` between the measured half-widths, held at the ends, and never below 1. The ratios
/// under 1 (N ≤ 16) time the steps alone, while a sweep's wall time also holds each cell's
/// SCE, analysis and checkpoints: the default grid (N = 4–12) swept quietly in 16.4 min
/// against the model's 15.1. The cells' step counts stay planned from the model alone, so
/// the cache keys of cells already run do not move.
pub fn step_seconds(n: usize) -> f64 {
    let model_us = |n: usize| 1e6 / steps_per_second(n);
    let ratio = |k: usize| MEASURED_STEP_US[k].1 / model_us(MEASURED_STEP_US[k].0);
    let last = MEASURED_STEP_US.len() - 1;
    let r = if n <= MEASURED_STEP_US[0].0 {
        ratio(0)
    } else if n >= MEASURED_STEP_US[last].0 {
        ratio(last)
    } else {
        let k = MEASURED_STEP_US
            .iter()
            .position(|&(m, _)| m >= n)
            .unwrap_or(last);
        let (n0, n1) = (
            MEASURED_STEP_US[k - 1].0 as f64,
            MEASURED_STEP_US[k].0 as f64,
        );
        let t = (n as f64 - n0) / (n1 - n0);
        ratio(k - 1) * (1.0 - t) + ratio(k) * t
    };
    r.max(1.0) * model_us(n) * 1e-6
}

/// The configuration of one cell, from its lattice SCE `sce` (on [`ModeSet::index`]).
pub fn plan_cell(g: f64, n: usize, kind: ModeKind, sce: &[f64], p: &ValidityParams) -> SimConfig {
    let ms = ModeSet { kind, n };
    let gamma1 = sce[ms.index(1, 0)];
    let dt = match p.step {
        super::StepRule::Sweep => crate::langevin::advice::sweep_dt(g, &ms, sce),
        super::StepRule::Advised => crate::langevin::advice::advised_dt(g, &ms, sce),
    };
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

/// A sweep planned once: every cell's configuration and lattice SCE (solved once per cell and
/// used for the step, the burn-in, the start and the excess).
#[derive(Debug, Clone)]
pub struct Plan {
    /// Per cell: its configuration and the SCE Γ of its mode set.
    pub cells: Vec<(SimConfig, Vec<f64>)>,
    pub(super) runs: usize,
    /// Whether cells recorded as failed are run again ([`Plan::retry_failed`]).
    pub(super) retry_failed: bool,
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
        Self::with_noise_observed(p, noise, &crate::observe::Quiet)
    }

    /// [`Plan::with_noise`], each cell's lattice SCE reporting to `obs`, which is asked
    /// between cells and between sweeps whether to stop ([`Observe::interrupted`]): a grid's
    /// set-up grows with its cells and N.
    ///
    /// # Errors
    /// As [`Plan::new`]; [`crate::Error::Interrupted`] when `obs` asks to stop.
    pub fn with_noise_observed(
        p: &ValidityParams,
        noise: Noise,
        obs: &dyn Observe,
    ) -> Result<Self> {
        p.validate()?;
        let mut cells = Vec::new();
        for (g, n, kind) in p.cells() {
            if obs.interrupted() {
                return Err(crate::Error::Interrupted);
            }
            let model = crate::model::Model::with_noise(g, ModeSet::new(kind, n)?, noise)?;
            // sce_gamma's solve, observed.
            let mut op = crate::lattice::fft::FftOperator::new(&model);
            let sce = crate::lattice::solve::solve_observed(
                &model,
                &mut op,
                crate::lattice::solve::LatticeParams::default(),
                std::time::Instant::now(),
                obs,
            )?
            .gamma;
            let mut cfg = plan_cell(g, n, kind, &sce, p);
            cfg.noise = noise;
            cells.push((cfg, sce));
        }
        Ok(Plan {
            cells,
            runs: p.runs,
            retry_failed: false,
        })
    }

    /// Whether the sweep runs again the cells its cache records as failed (at their step and at
    /// half of it). By default it does not: it reports them as failed, with the recorded reason,
    /// so that every shard and collecting call does not spend a cell's time again on a cell
    /// that will fail again. Ask for it after a change that might let them pass (more steps,
    /// a fix).
    pub fn retry_failed(mut self, yes: bool) -> Self {
        self.retry_failed = yes;
        self
    }

    /// Steps (summed over runs) and estimated seconds on two cores of the whole sweep, before
    /// it starts: the progress bar's total and the budget printed before the first cell. The
    /// seconds are at the measured cost of a step ([`step_seconds`]), not at the model the
    /// cells are planned with, so they can differ from the cells' budget by the measured ratio.
    pub fn budget(&self) -> (u64, f64) {
        let (mut steps, mut secs) = (0u64, 0.0);
        for (c, _) in &self.cells {
            steps += c.steps * c.runs as u64;
            secs += c.steps as f64 * self.runs.div_ceil(2) as f64 * step_seconds(c.n);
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
    /// it (e.g. [`crate::Error::Interrupted`]) stops the sweep at once, finished chunks cached.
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
        crate::report::check_out_dir(out)?;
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
        crate::report::check_out_dir(out)?;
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

    /// Cell `k`: its simulation (from the cache when finished) read by bands; after a blow-up
    /// the retry at half the step; after a second one the cell with its error, recorded in the
    /// cache ([`super::cache`]) so that later sweeps report it without rerunning it, unless
    /// they retry failed cells.
    fn cell(
        &self,
        k: usize,
        out: &Path,
        obs: &dyn Observe,
        hook: &mut dyn FnMut() -> Result<()>,
    ) -> Result<Cell> {
        use super::cache::{clear_failure, read_failure, write_failure};
        use crate::report::cache::simulation_hooked;
        let (cfg, sce) = &self.cells[k];
        if !self.retry_failed {
            if let Some(reason) = read_failure(out, cfg) {
                return Ok(failed(cfg, reason));
            }
        }
        let cell = match simulation_hooked(out, cfg, obs, hook) {
            Ok((ck, _)) => read_cell(&ck, sce, false)?,
            Err(first) if first.exit_code() == 1 => {
                let half = halved(cfg);
                match simulation_hooked(out, &half, obs, hook) {
                    Ok((ck, _)) => read_cell(&ck, sce, true)?,
                    Err(second) if second.exit_code() == 1 => {
                        let reason = format!("{first}; at half the step: {second}");
                        write_failure(out, cfg, &reason)?;
                        return Ok(failed(cfg, reason));
                    }
                    Err(e) => return Err(e),
                }
            }
            Err(e) => return Err(e),
        };
        clear_failure(out, cfg)?;
        Ok(cell)
    }
}

/// The map's entry for the cell planned as `cfg` that failed twice: no bands, the retry's step
/// and length, and why.
fn failed(cfg: &SimConfig, reason: String) -> Cell {
    let half = halved(cfg);
    Cell {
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
        error: Some(reason),
        noise: cfg.noise,
    }
}

/// The retry of a cell that blew up: half the step over the same time span.
pub(super) fn halved(cfg: &SimConfig) -> SimConfig {
    let mut half = cfg.clone();
    half.dt = cfg.dt / 2.0;
    half.steps = cfg.steps * 2;
    half.burn_in = cfg.burn_in * 2;
    half
}
