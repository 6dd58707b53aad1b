//! Arguments of `lattice`: the discrete SCE on the integer lattice.

use super::{LatticeSelect, OutputArgs};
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

/// Closure of the lattice SCE.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum LatticeClosureArg {
    /// The paper's first order (eq:disc integ equ).
    First,
    /// The response-screened SCE (THEORY.md 9).
    Screened,
    /// The dynamic screened closure (THEORY.md 11): screening and noise with their full time
    /// dependence, C_n(t) and R_n(t) per mode.
    Dynamic,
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
    /// Closure of the SCE: the paper's first order; the response-screened SCE (THEORY.md 9:
    /// the stress propagator 1/|m|^4 screened to 1/(|m|^4 + Pi(m)) by the sheet's linear
    /// response; solved from the first order's solution); or the dynamic screened closure
    /// (THEORY.md 11, solved from the screened one; its gamma is the initial rate D/(2S), and
    /// the JSON adds the rates). With dynamic, --tol bounds a sweep's change of R(t) and
    /// C(t)/S (default 1e-9).
    #[arg(long, value_enum, default_value_t = LatticeClosureArg::First)]
    pub closure: LatticeClosureArg,
    /// Out-of-plane components d_c >= 1 of the screened and dynamic closures (their bubbles
    /// carry d_c).
    #[arg(long, allow_negative_numbers = true, value_name = "D")]
    pub components: Option<f64>,
    /// A mode nx,ny whose C(t) and R(t) the dynamic closure reports (repeat for more modes):
    /// in the JSON's "traces", and in --trace-out.
    #[arg(long, value_name = "NX,NY", allow_hyphen_values = true)]
    pub trace: Vec<String>,
    /// Write the traces to FILE: CSV (nx, ny, t, C, R), or JSON if FILE ends in .json.
    #[arg(long, value_name = "FILE")]
    pub trace_out: Option<PathBuf>,
    /// Also write every mode (nx, ny, |n|, Gamma, continuum, S) as CSV to this file.
    #[arg(long, value_name = "FILE")]
    pub csv: Option<PathBuf>,
    /// `--json`.
    #[command(flatten)]
    pub output: OutputArgs,
}
