//! Command-line arguments (clap derive): one struct per subcommand, one file per command
//! family. Parsing only; validation of ranges happens in the library's parameter types so that
//! the messages name the valid range.
//!
//! `theory.rs` has `ab`, `fold`, `series`, `g` and `continuum` (the paper's algebra and
//! continuum); `lattice.rs` `lattice`; `simulate.rs` `simulate`, `sample` and `merge`; `plot.rs`
//! `plot` and its figures; `studies.rs` `validity` and `report`.

mod lattice;
mod plot;
mod simulate;
mod studies;
mod theory;

pub use lattice::*;
pub use plot::*;
pub use simulate::*;
pub use studies::*;
pub use theory::*;

use clap::{Args, Parser, Subcommand};
use std::num::FpCategory;

/// fvk-sce: numerics for the self-consistent expansion of fluctuating thin sheets.
#[derive(Debug, Parser)]
#[command(name = "fvk-sce", version, about, long_about = None)]
pub struct Cli {
    /// What to compute.
    #[command(subcommand)]
    pub command: Command,
}

/// Subcommands.
#[derive(Debug, Subcommand)]
pub enum Command {
    /// A(g), B(g) of the two-point approximation: roots on the physical branch, the Taylor
    /// series, and "A alone" (eq:A,B 1, eq:A,B 2, eq:A alone).
    Ab(AbArgs),
    /// Both ends of the physical (A, B) branch: the fold at positive g and the one at negative g.
    Fold(OutputArgs),
    /// Exact Taylor coefficients A_n, B_n at g = 0 and the radius of convergence.
    #[command(long_about = SERIES_HELP)]
    Series(SeriesArgs),
    /// The coupling g = 2π/(12(1−ν²))·√(αh⁵E/D) from material constants in SI units.
    G(CouplingArgs),
    /// Continuum Γ(q): the exact solution, the two shooting solvers, and the paper's
    /// approximations with their errors (eq:cont integ equ, eq:ODE, eq:ODE sol).
    Continuum(ContinuumArgs),
    /// The discrete SCE on the integer lattice (eq:disc integ equ), FFT-fast, and the continuum
    /// validated against it along rays at 0, 15, 30, 45 degrees.
    Lattice(LatticeArgs),
    /// Simulate the Langevin equation (eq:fvk fourier dmnless) pseudo-spectrally with conserved
    /// noise, and measure S_n along the paper's rays.
    Simulate(SimulateArgs),
    /// Sample the thermal sheet's Boltzmann weight exp(-2E) (white noise) with no step bias:
    /// the Metropolis-adjusted Langevin algorithm, preconditioned by the SCE's Gamma_n.
    Sample(SampleArgs),
    /// Combine finished `simulate --out` checkpoints of separate jobs (disjoint --first-run
    /// ranges) into the statistics of one run over all of them.
    Merge(MergeArgs),
    /// Figures as SVG.
    Plot(PlotArgs),
    /// Write every table and figure into a directory (the main job).
    Report(ReportArgs),
    /// Where the first-order SCE holds: simulations over a grid of (g, N, mode set), the excess
    /// S/S_SCE − 1 by bands of |n| with the nonlinear fraction φ, beside the exactly solvable 0-D
    /// analogue of the same closure.
    Validity(ValidityArgs),
}

/// A count (order, points): a non-negative integer. Its range is checked by the library, whose
/// message names it; this only turns "-3" or "2.5" into a message that says what is expected.
pub(super) fn parse_count(s: &str) -> Result<usize, String> {
    s.parse::<usize>()
        .map_err(|_| format!("'{s}' is not a non-negative integer"))
}

/// How a result is printed: shared by every subcommand.
#[derive(Debug, Args)]
pub struct OutputArgs {
    /// Print one JSON document on stdout instead of a table (for figures: the data behind it).
    #[arg(long)]
    pub json: bool,
}

/// Which lattice: the coupling, the half-width, the mode set and the noise (`lattice`,
/// `simulate`).
#[derive(Debug, Args)]
pub struct LatticeSelect {
    /// Coupling g (>= 0; `simulate --linear` needs > 0).
    #[arg(long, allow_negative_numbers = true)]
    pub g: f64,
    /// Half-width N of the mode set (>= 1).
    #[arg(long, value_parser = parse_count, allow_negative_numbers = true)]
    pub n: usize,
    /// Mode set.
    #[arg(long, value_enum, default_value_t = ModesArg::Square)]
    pub modes: ModesArg,
    /// The forcing: conserved (variance |n|^2 per mode, the paper's) or white (1 per mode: the
    /// thermal sheet, whose steady state is the Boltzmann weight exp(-2E)).
    #[arg(long, value_enum, default_value_t = NoiseArg::Conserved)]
    pub noise: NoiseArg,
}

/// Mode set of the lattice.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum ModesArg {
    /// The square box [-N, N]^2 (n_max = N sqrt 2).
    Square,
    /// The disk |n| <= N (n_max = N).
    Disk,
}

/// The noise of `lattice`, `simulate` and `validity`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum NoiseArg {
    /// Variance |n|^2 per mode (the paper's).
    Conserved,
    /// Variance 1 per mode (the thermal sheet).
    White,
}

/// Closure of the lattice SCE.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum ClosureArg {
    /// The paper's first order (eq:disc integ equ).
    First,
    /// The response-screened SCE (THEORY.md 9).
    Screened,
}

/// A seed: any whole number 0 ..= 2⁶⁴ − 1.
pub(super) fn parse_seed(s: &str) -> Result<u64, String> {
    s.parse::<u64>()
        .map_err(|_| format!("'{s}' is not a whole number 0 <= seed <= {}", u64::MAX))
}

/// A step count: accepts 1000000 or 1e6.
pub(super) fn parse_steps(s: &str) -> Result<u64, String> {
    if let Ok(v) = s.parse::<u64>() {
        return Ok(v);
    }
    match s.parse::<f64>() {
        Ok(v) if v >= 0.0 && v.fract().classify() == FpCategory::Zero && v <= u64::MAX as f64 => {
            Ok(v as u64)
        }
        _ => Err(format!("'{s}' is not a non-negative whole number")),
    }
}

#[cfg(test)]
mod tests {
    use super::Cli;
    use clap::CommandFactory;

    #[test]
    fn cli_definition_is_consistent() {
        Cli::command().debug_assert();
    }
}
