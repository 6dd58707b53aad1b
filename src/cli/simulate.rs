//! Arguments of the simulator's commands: `simulate` (the Langevin equation), `sample` (the
//! thermal sheet's Boltzmann weight) and `merge` (array jobs into one run).

use super::{parse_count, parse_seed, parse_steps, LatticeSelect, ModesArg, OutputArgs};
use clap::Args;
use std::path::PathBuf;

/// Integrator of `simulate`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum IntegratorArg {
    /// Euler-Maruyama (the paper's). At N = 20, g = 0.1: stable below ~3e-6; at the paper's
    /// dt = 1e-6, S_n is biased by -3.1 % (|n| 6-10) to +5.7 % (|n| > 25).
    Euler,
    /// Exponential integrator around the SCE Gamma_n (exact Ornstein-Uhlenbeck part). At N = 20,
    /// g = 0.1: stable below ~5e-6; at dt = 3e-6 its worst |n| band is 4.5 % off against Euler's
    /// 5.7 % at 1e-6, in a third of the steps (docs/benchmarks.md).
    Exp,
    /// Leimkuhler-Matthews: Euler with the noise of two consecutive steps averaged (same cost and
    /// stability as Euler; exact stationary variance for a linear mode). At N = 20, g = 0.1 and
    /// dt = 3e-6: within 1.1 % in every |n| band.
    Lm,
    /// The exponential integrator with the Leimkuhler-Matthews noise split: the most accurate
    /// per step. At N = 20, g = 0.1: stable below ~5e-6, within 1.0 % in every |n| band at
    /// dt = 4e-6 (the paper's protocol in 4x fewer steps than Euler at 1e-6, which is 5.7 % off).
    ExpLm,
    /// Stabilised Leimkuhler-Matthews: s undamped Chebyshev (SK-ROCK) stages per step, s chosen
    /// from a measured spectral radius of the drift's Jacobian; exact stationary variance for
    /// a linear mode at any step.
    Rock,
    /// `rock` around the exact Ornstein-Uhlenbeck part of the SCE Gamma_n (one stage is
    /// exp-lm): a few stages whatever the step.
    ExpRock,
}

/// Precision of the simulator's cubic term.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum PrecisionArg {
    /// Double precision throughout.
    F64,
    /// The cubic term's transforms and products in single precision; the field, the linear
    /// part, the noise and the statistics stay f64 (docs/benchmarks.md: S_n band by band
    /// against f64).
    F32,
}

/// `--dt`: a step, or the advised one.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum StepArg {
    /// This step.
    Fixed(f64),
    /// exp-lm's advised step ([`fvk_sce::langevin::advice::advised_dt`]).
    Auto,
}

fn parse_dt(s: &str) -> Result<StepArg, String> {
    if s == "auto" {
        return Ok(StepArg::Auto);
    }
    s.parse::<f64>()
        .map(StepArg::Fixed)
        .map_err(|_| format!("'{s}' is neither a number nor auto"))
}

/// Arguments of `simulate`.
#[derive(Debug, Args)]
pub struct SimulateArgs {
    /// g, N, mode set.
    #[command(flatten)]
    pub lattice: LatticeSelect,
    /// Time step (> 0), or `auto`: exp-lm's advised step from the lattice SCE,
    /// c/max(Gamma_n - g|n|^4) with c = 0.5 where max Gamma_n is >= 10x that nonlinear part
    /// (g >~ 1), else 0.25, and at most 0.25/Gamma_1 (exp-lm only: it takes g|n|^4 exactly).
    #[arg(long, allow_negative_numbers = true, value_parser = parse_dt)]
    pub dt: StepArg,
    /// Steps per run (>= 1).
    #[arg(long, allow_negative_numbers = true, value_parser = parse_steps)]
    pub steps: u64,
    /// Steps discarded before S is accumulated (< steps). Default: 20/(Gamma_1 dt), at most
    /// steps/2.
    #[arg(long, allow_negative_numbers = true, value_parser = parse_steps)]
    pub burn_in: Option<u64>,
    /// Independent runs (>= 1).
    #[arg(long, default_value_t = 10, value_parser = parse_count, allow_negative_numbers = true)]
    pub runs: usize,
    /// Seed; run k uses the seed's stream jumped k times.
    #[arg(long, default_value_t = 1, value_parser = parse_seed, allow_negative_numbers = true)]
    pub seed: u64,
    /// Integrator.
    #[arg(long, value_enum, default_value_t = IntegratorArg::Euler)]
    pub integrator: IntegratorArg,
    /// Drop the cubic term (then S_n = 1/(2 g |n|^2)).
    #[arg(long)]
    pub linear: bool,
    /// Checkpoint file, rewritten every --checkpoint-every steps.
    #[arg(long, value_name = "FILE")]
    pub out: Option<PathBuf>,
    /// Continue the run saved in this checkpoint (same configuration required).
    #[arg(long, value_name = "FILE")]
    pub resume: Option<PathBuf>,
    /// Start from the SCE's stationary Gaussian field instead of xi = 0.
    #[arg(long)]
    pub sce_start: bool,
    /// Index of this job's first run among the seed's streams (for array jobs merged later).
    #[arg(long, default_value_t = 0, value_parser = parse_count, allow_negative_numbers = true)]
    pub first_run: usize,
    /// Steps between checkpoints (default: steps/20, at least 1000).
    #[arg(long, value_parser = parse_steps, allow_negative_numbers = true)]
    pub checkpoint_every: Option<u64>,
    /// Measure the time correlations C_n(t) of every mode (multiple-tau correlator, lags from
    /// dt to the run length); the output gains decay rates per ray mode.
    #[arg(long)]
    pub correlations: bool,
    /// Correlator lags per level (p, even, 4..=256; implies --correlations).
    #[arg(long, value_name = "P", value_parser = parse_count, allow_negative_numbers = true)]
    pub corr_lags: Option<usize>,
    /// Precision of the cubic term's transforms and products (default: f32, which reproduces
    /// f64's S_n and decay rates to far below their errors, 1.4x faster; docs/benchmarks.md).
    #[arg(long, value_enum)]
    pub precision: Option<PrecisionArg>,
    /// `--json`.
    #[command(flatten)]
    pub output: OutputArgs,
}

/// The proposal of `sample`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum ProposalArg {
    /// The preconditioned Euler step (MALA proper).
    Euler,
    /// The preconditioned exponential-integrator step.
    Exp,
}

/// Arguments of `sample`.
#[derive(Debug, Args)]
pub struct SampleArgs {
    /// Coupling g (>= 0; --linear needs > 0).
    #[arg(long, allow_negative_numbers = true)]
    pub g: f64,
    /// Half-width N of the mode set (>= 1).
    #[arg(long, value_parser = parse_count, allow_negative_numbers = true)]
    pub n: usize,
    /// Mode set.
    #[arg(long, value_enum, default_value_t = ModesArg::Square)]
    pub modes: ModesArg,
    /// The dimensionless step eps (> 0; < 2 for --proposal euler): mode n proposes a Langevin
    /// move of time eps/Gamma_n, Gamma_n of the white SCE.
    #[arg(long, default_value_t = 0.2, allow_negative_numbers = true)]
    pub step: f64,
    /// The proposal: the Euler step, or the exponential integrator's step (the SCE's Gaussian
    /// proposed exactly, so only what it misses is rejected).
    #[arg(long, value_enum, default_value_t = ProposalArg::Exp)]
    pub proposal: ProposalArg,
    /// Proposals per run (>= 1).
    #[arg(long, allow_negative_numbers = true, value_parser = parse_steps)]
    pub steps: u64,
    /// Proposals discarded before S is accumulated (< steps). Default: 100/eps (twenty of
    /// every mode's relaxation times at an acceptance of 0.2), at most steps/2.
    #[arg(long, allow_negative_numbers = true, value_parser = parse_steps)]
    pub burn_in: Option<u64>,
    /// Independent runs (>= 1).
    #[arg(long, default_value_t = 4, value_parser = parse_count, allow_negative_numbers = true)]
    pub runs: usize,
    /// Seed; run k uses the seed's stream jumped k times.
    #[arg(long, default_value_t = 1, value_parser = parse_seed, allow_negative_numbers = true)]
    pub seed: u64,
    /// Drop the quartic energy (then S_n = 1/(2 g |n|^4) exactly).
    #[arg(long)]
    pub linear: bool,
    /// Start from the SCE's Gaussian field instead of xi = 0.
    #[arg(long)]
    pub sce_start: bool,
    /// Checkpoint file, rewritten every --checkpoint-every proposals.
    #[arg(long, value_name = "FILE")]
    pub out: Option<PathBuf>,
    /// Continue the run saved in this checkpoint (same configuration required).
    #[arg(long, value_name = "FILE")]
    pub resume: Option<PathBuf>,
    /// Index of this job's first run among the seed's streams (for array jobs merged later).
    #[arg(long, default_value_t = 0, value_parser = parse_count, allow_negative_numbers = true)]
    pub first_run: usize,
    /// Proposals between checkpoints (default: steps/20, at least 1000).
    #[arg(long, value_parser = parse_steps, allow_negative_numbers = true)]
    pub checkpoint_every: Option<u64>,
    /// Lags per level of the autocorrelation record (even, 4..=256).
    #[arg(long, default_value_t = 16, value_parser = parse_count, allow_negative_numbers = true)]
    pub lags: usize,
    /// `--json`.
    #[command(flatten)]
    pub output: OutputArgs,
}

/// Arguments of `merge`.
#[derive(Debug, Args)]
pub struct MergeArgs {
    /// Checkpoints written by `simulate --out`.
    #[arg(required = true, num_args = 1..)]
    pub inputs: Vec<PathBuf>,
    /// Where to write the combined checkpoint.
    #[arg(long, value_name = "FILE")]
    pub out: PathBuf,
    /// `--json`.
    #[command(flatten)]
    pub output: OutputArgs,
}
