//! Arguments of `lattice`: the discrete SCE on the integer lattice.

use super::{ClosureArg, LatticeSelect, OutputArgs};
use clap::Args;
use std::path::PathBuf;

/// Iteration of the lattice solver.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum IterationArg {
    /// Gamma <- sqrt(Gamma T(Gamma)).
    Baseline,
    /// Anderson acceleration of the same map in ln Gamma.
    Anderson,
}

/// Arguments of `lattice`.
#[derive(Debug, Args)]
pub struct LatticeArgs {
    /// g, N, mode set.
    #[command(flatten)]
    pub lattice: LatticeSelect,
    /// Stop when max |T(Gamma)/Gamma - 1| <= tol (0 < tol < 1), exactly as asked. Without it:
    /// 1e-12, or the iteration's rounding where that is larger (white noise at large N).
    #[arg(long, allow_negative_numbers = true)]
    pub tol: Option<f64>,
    /// Iteration.
    #[arg(long, value_enum, default_value_t = IterationArg::Anderson)]
    pub iteration: IterationArg,
    /// Closure of the SCE: the paper's first order, or the response-screened SCE (THEORY.md
    /// 9: the stress propagator 1/|m|^4 screened to 1/(|m|^4 + Pi(m)) by the sheet's linear
    /// response; solved from the first order's solution).
    #[arg(long, value_enum, default_value_t = ClosureArg::First)]
    pub closure: ClosureArg,
    /// Out-of-plane components d_c >= 1 of the screened closure (its bubble carries d_c).
    #[arg(long, allow_negative_numbers = true, value_name = "D")]
    pub components: Option<f64>,
    /// Also write every mode (nx, ny, |n|, Gamma, continuum, S) as CSV to this file.
    #[arg(long, value_name = "FILE")]
    pub csv: Option<PathBuf>,
    /// `--json`.
    #[command(flatten)]
    pub output: OutputArgs,
}
