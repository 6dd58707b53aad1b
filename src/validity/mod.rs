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
//! are simulated through [`crate::sim_cache`], so a killed sweep resumes where it stopped.
//!
//! Beyond one machine (docs/cluster.md): a [`Shard`] `K/M` is a filter on the planned cells
//! (index ≡ K mod M), so M processes on a shared file system sweep disjoint cells into the same
//! cache ([`Plan::sweep_shard`]) and a plain sweep afterwards reads them all; the cache is the
//! meeting point. [`Plan::status`] reads how far the cache is without running anything.
//!
//! One concept per file: [`params`] (the grid and its validation), [`plan`] (each cell's
//! configuration from its SCE, the cost model, the sweep), [`cache`] (what the cache holds
//! beyond the simulations: a cell that failed twice and why), [`shard`] (one task's share),
//! [`status`] (how far a cache is, read without running anything). A finished cell read by bands
//! against both closures, and the map, are result structs: [`crate::analysis::validity_map`]
//! (re-exported here), which the output layer draws without importing the sweep.

pub mod cache;
pub mod params;
pub mod plan;
pub mod shard;
pub mod status;

pub use crate::analysis::validity_map::{read_cell, zero_d_curves, Cell, ValidityResult, ZeroD};
pub use params::{StepRule, ValidityParams};
pub use plan::{plan_cell, step_seconds, steps_per_second, Plan, MEASURED_STEP_US};
pub use shard::{Shard, ShardCell, ShardResult};
pub use status::{CellStatus, SweepStatus};
