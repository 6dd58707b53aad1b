//! Command-line arguments (clap derive): one struct per subcommand. Parsing only; validation of
//! ranges happens in the library's parameter types so that the messages name the valid range.

use clap::{Args, Parser, Subcommand};
use std::num::FpCategory;
use std::path::PathBuf;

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

/// Arguments of `validity`.
#[derive(Debug, Args)]
pub struct ValidityArgs {
    /// Couplings g >= 0, comma-separated.
    #[arg(
        long,
        value_delimiter = ',',
        default_value = "0,0.01,0.1,0.3,1,3,10",
        allow_negative_numbers = true
    )]
    pub g: Vec<f64>,
    /// Half-widths N (2..=64), comma-separated.
    #[arg(long, value_delimiter = ',', default_value = "4,8,12")]
    pub n: Vec<usize>,
    /// Mode sets, comma-separated.
    #[arg(long, value_delimiter = ',', value_enum, default_value = "square,disk")]
    pub modes: Vec<ModesArg>,
    /// Wall time of one cell at N = 12 on two cores, seconds (other N scale by their cost).
    /// (36 s: the default grid's 42 cells then take ≈ 15 min on 2 cores by the measured cost model, docs/benchmarks.md.)
    #[arg(long, default_value_t = 36.0)]
    pub budget: f64,
    /// Independent runs per cell (>= 2).
    #[arg(long, default_value_t = 4)]
    pub runs: usize,
    /// Seed of every cell.
    #[arg(long, default_value_t = 1)]
    pub seed: u64,
    /// The forcing of every cell: conserved (the paper's) or white (the thermal sheet; each
    /// cell then against the white SCE). Conserved cells keep their cache files.
    #[arg(long, value_enum, default_value_t = NoiseArg::Conserved)]
    pub noise: NoiseArg,
    /// Directory for the cache of cells (a killed sweep resumes from it) and the figures.
    #[arg(long, default_value = "validity")]
    pub out: PathBuf,
    /// Also write one CSV row per band to this file.
    #[arg(long, value_name = "FILE")]
    pub csv: Option<PathBuf>,
    /// Print only the 0-D curves (no simulation).
    #[arg(long)]
    pub zero_d: bool,
    /// Run only this task's share K/M of the grid (0 <= K < M): the cells whose index is K mod
    /// M, into --out's cache (on a file system every task sees). A plain `validity` with the
    /// same grid and --out afterwards reads every cell from the cache and writes the map
    /// (docs/cluster.md). With --status: the status of this share.
    #[arg(
        long,
        value_name = "K/M",
        conflicts_with = "zero_d",
        allow_hyphen_values = true
    )]
    pub shard: Option<String>,
    /// Print how far the sweep in --out is (cells and steps done, the time the rest takes)
    /// from its cache, without running anything.
    #[arg(long, conflicts_with = "zero_d")]
    pub status: bool,
    /// `--json`.
    #[command(flatten)]
    pub output: OutputArgs,
}

const SERIES_HELP: &str = "\
Exact Taylor coefficients A_n, B_n of A(g), B(g) at g = 0 (eq:A power series, eq:B power series),
computed order by order with power-series arithmetic, and the radius of convergence estimated from
them (Domb-Sykes). The nearest singularity is the fold at g = -0.5593, so the series converge only
for |g| < 0.5593; beyond that, and near the fold at +0.912, use `fvk-sce ab`.

Where the truncated series can be trusted: the interval on which the relative error of both A
and B against the roots stays below a tolerance, measured on a 0.001 grid (`fvk-sce series
--order K` measures and prints it for its own K):
  order    1e-2              1e-3              1e-6              1e-12
      4    [-0.362, 0.373]   [-0.233, 0.235]   [-0.059, 0.059]   [-0.003, 0.003]
     10    [-0.488, 0.523]   [-0.407, 0.423]   [-0.223, 0.225]   [-0.064, 0.064]
     20    [-0.521, 0.567]   [-0.485, 0.508]   [-0.358, 0.365]   [-0.187, 0.188]
     60    [-0.545, 0.577]   [-0.532, 0.556]   [-0.487, 0.496]   [-0.391, 0.395]
The paper's order-4 series is \"faithful for g <~ 0.4\": within 1% up to g = 0.373.";

/// A count (order, points): a non-negative integer. Its range is checked by the library, whose
/// message names it; this only turns "-3" or "2.5" into a message that says what is expected.
fn parse_count(s: &str) -> Result<usize, String> {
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

/// Arguments of `ab`.
#[derive(Debug, Args)]
#[command(group(clap::ArgGroup::new("input").required(true).args(["g", "from"])))]
pub struct AbArgs {
    /// Couplings g (any number), e.g. `--g 0 0.1 0.5 0.9`.
    #[arg(long, num_args = 1.., allow_negative_numbers = true, value_name = "G")]
    pub g: Vec<f64>,
    /// Range form: first g.
    #[arg(long, allow_negative_numbers = true, requires_all = ["to", "step"], conflicts_with = "g")]
    pub from: Option<f64>,
    /// Range form: last g (included when on the grid).
    #[arg(long, allow_negative_numbers = true, requires = "from")]
    pub to: Option<f64>,
    /// Range form: step (> 0).
    #[arg(long, allow_negative_numbers = true, requires = "from")]
    pub step: Option<f64>,
    /// Order of the Taylor series columns (the paper's is 4; 1 ≤ order ≤ 1000).
    #[arg(long, default_value_t = 4, value_parser = parse_count, allow_negative_numbers = true)]
    pub order: usize,
    /// Also write the table as CSV to this file.
    #[arg(long, value_name = "FILE")]
    pub csv: Option<PathBuf>,
    /// `--json`.
    #[command(flatten)]
    pub output: OutputArgs,
}

/// Arguments of `series`.
#[derive(Debug, Args)]
pub struct SeriesArgs {
    /// Highest order K (1 ≤ K ≤ 1000).
    #[arg(long, default_value_t = 4, value_parser = parse_count, allow_negative_numbers = true)]
    pub order: usize,
    /// `--json`.
    #[command(flatten)]
    pub output: OutputArgs,
}

/// Arguments of `g`.
#[derive(Debug, Args)]
#[command(group(clap::ArgGroup::new("alpha").required(true).args(["friction", "density"])))]
pub struct CouplingArgs {
    /// Thickness h (m).
    #[arg(long, allow_negative_numbers = true)]
    pub thickness: f64,
    /// Young's modulus E (Pa).
    #[arg(long, allow_negative_numbers = true)]
    pub young: f64,
    /// Poisson ratio ν (the paper takes 1 − ν² ≈ 1, i.e. 0).
    #[arg(long, default_value_t = 0.0, allow_negative_numbers = true)]
    pub poisson: f64,
    /// Friction coefficient α (kg m⁻² s⁻¹).
    #[arg(long, allow_negative_numbers = true, conflicts_with_all = ["density", "damping_rate"])]
    pub friction: Option<f64>,
    /// Density ρ (kg/m³); with --damping-rate gives α = ρhγ.
    #[arg(long, allow_negative_numbers = true, requires = "damping_rate")]
    pub density: Option<f64>,
    /// Damping rate γ (1/s).
    #[arg(long, allow_negative_numbers = true, requires = "density")]
    pub damping_rate: Option<f64>,
    /// Noise strength D (N²/Hz).
    #[arg(long, allow_negative_numbers = true)]
    pub noise: f64,
    /// `--json`.
    #[command(flatten)]
    pub output: OutputArgs,
}

/// Which continuum solvers to run.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum MethodArg {
    /// The exact solution only (and the approximations).
    Exact,
    /// The paper's shooting from q = Λ downward.
    ShootQ,
    /// The stable shooting in ln q.
    ShootLog,
    /// Both shooting solvers.
    All,
}

/// Arguments of `continuum`.
#[derive(Debug, Args)]
pub struct ContinuumArgs {
    /// Coupling g (>= 0).
    #[arg(long, allow_negative_numbers = true)]
    pub g: f64,
    /// Cut-off Λ (> 0).
    #[arg(long, default_value_t = 1.0, allow_negative_numbers = true)]
    pub cutoff: f64,
    /// Grid points, log-spaced from --q-min to the cut-off (>= 2).
    #[arg(long, default_value_t = 200, value_parser = parse_count, allow_negative_numbers = true)]
    pub points: usize,
    /// Smallest q of the grid (0 < q-min < cutoff).
    #[arg(long, default_value_t = 1e-6, allow_negative_numbers = true)]
    pub q_min: f64,
    /// Solvers to run beside the exact solution.
    #[arg(long, value_enum, default_value_t = MethodArg::All)]
    pub method: MethodArg,
    /// Relative tolerance of the shooting solvers (1e-14 <= tol < 1).
    #[arg(long, default_value_t = 1e-10, allow_negative_numbers = true)]
    pub tol: f64,
    /// Order of the (A, B) series used by the two-point-series column.
    #[arg(long, default_value_t = 4, value_parser = parse_count, allow_negative_numbers = true)]
    pub series_order: usize,
    /// Also write the table as CSV to this file.
    #[arg(long, value_name = "FILE")]
    pub csv: Option<PathBuf>,
    /// `--json`.
    #[command(flatten)]
    pub output: OutputArgs,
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
pub enum ClosureArg {
    /// The paper's first order (eq:disc integ equ).
    First,
    /// The response-screened SCE (THEORY.md 9).
    Screened,
}

/// Arguments of `lattice`.
#[derive(Debug, Args)]
pub struct LatticeArgs {
    /// g, N, mode set.
    #[command(flatten)]
    pub lattice: LatticeSelect,
    /// Stop when max |T(Gamma)/Gamma - 1| <= tol (0 < tol < 1).
    #[arg(long, default_value_t = 1e-12, allow_negative_numbers = true)]
    pub tol: f64,
    /// Iteration.
    #[arg(long, value_enum, default_value_t = IterationArg::Anderson)]
    pub iteration: IterationArg,
    /// Closure of the SCE: the paper's first order, or the response-screened SCE (THEORY.md
    /// 9: the stress propagator 1/|m|^4 screened to 1/(|m|^4 + Pi(m)) by the sheet's linear
    /// response; solved from the first order's solution).
    #[arg(long, value_enum, default_value_t = ClosureArg::First)]
    pub closure: ClosureArg,
    /// Also write every mode (nx, ny, |n|, Gamma, continuum, S) as CSV to this file.
    #[arg(long, value_name = "FILE")]
    pub csv: Option<PathBuf>,
    /// `--json`.
    #[command(flatten)]
    pub output: OutputArgs,
}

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

/// Arguments of `simulate`.
#[derive(Debug, Args)]
pub struct SimulateArgs {
    /// g, N, mode set.
    #[command(flatten)]
    pub lattice: LatticeSelect,
    /// Time step (> 0).
    #[arg(long, allow_negative_numbers = true)]
    pub dt: f64,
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
    #[arg(long, default_value_t = 1)]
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
    #[arg(long, default_value_t = 0, value_parser = parse_count)]
    pub first_run: usize,
    /// Steps between checkpoints (default: steps/20, at least 1000).
    #[arg(long, value_parser = parse_steps)]
    pub checkpoint_every: Option<u64>,
    /// Measure the time correlations C_n(t) of every mode (multiple-tau correlator, lags from
    /// dt to the run length); the output gains decay rates per ray mode.
    #[arg(long)]
    pub correlations: bool,
    /// Correlator lags per level (p, even, 4..=256; implies --correlations).
    #[arg(long, value_name = "P", value_parser = parse_count)]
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
    #[arg(long, default_value_t = 1)]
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
    #[arg(long, default_value_t = 0, value_parser = parse_count)]
    pub first_run: usize,
    /// Proposals between checkpoints (default: steps/20, at least 1000).
    #[arg(long, value_parser = parse_steps)]
    pub checkpoint_every: Option<u64>,
    /// Lags per level of the autocorrelation record (even, 4..=256).
    #[arg(long, default_value_t = 16, value_parser = parse_count)]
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

/// A step count: accepts 1000000 or 1e6.
fn parse_steps(s: &str) -> Result<u64, String> {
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

/// Arguments of `plot`.
#[derive(Debug, Args)]
pub struct PlotArgs {
    /// Which figure.
    #[command(subcommand)]
    pub figure: Figure,
}

/// Figures `plot` can draw.
#[derive(Debug, Subcommand)]
pub enum Figure {
    /// "A and B as functions of g": the branch up to the fold and the series.
    Ab(PlotAbArgs),
    /// "Comparison between numerical solutions of (ODE) and the theory", for several g.
    Ode(PlotOdeArgs),
    /// Relative error of each approximation against the exact Γ(q), one panel per g.
    ContinuumError(PlotErrArgs),
    /// Heat map of Γ_n / continuum over the lattice's mode set.
    LatticeHeatmap(PlotLatticeArgs),
    /// S_n along the rays at 0, 15, 30, 45 degrees with the continuum curve and the fits.
    LatticeRays(PlotLatticeArgs),
    /// A(θ), B(θ) fitted on the lattice SCE against g, with the branch's A(g), B(g).
    LatticeAb(PlotLatticeAbArgs),
    /// The paper's simulation figures from finished `simulate --out` checkpoints: S_n on the
    /// rays with fits (one panel per file) and the fitted A, B against g with theory and the
    /// square-box SCE.
    Simulation(PlotSimArgs),
    /// Time correlations from finished `simulate --correlations --out` checkpoints: C_n(t)/S_n
    /// against Γ_n t beside e^(−Γ_n t), and the measured decay rates over Γ_n against |n|.
    Dynamics(PlotSimArgs),
}

/// Arguments of `plot simulation`.
#[derive(Debug, Args)]
pub struct PlotSimArgs {
    /// Finished checkpoints (one per g), e.g. from `simulate --out run_g0.1.json`.
    #[arg(required = true, num_args = 1..)]
    pub inputs: Vec<PathBuf>,
    /// Directory for sim_structure.svg and sim_ab.svg.
    #[arg(long, default_value = ".")]
    pub out_dir: PathBuf,
    /// `--json`.
    #[command(flatten)]
    pub output: OutputArgs,
}

/// Arguments of `plot lattice-heatmap` and `plot lattice-rays`.
#[derive(Debug, Args)]
pub struct PlotLatticeArgs {
    /// SVG file to write.
    #[arg(long, default_value = "lattice.svg")]
    pub out: PathBuf,
    /// Coupling g (>= 0).
    #[arg(long, default_value_t = 0.1, allow_negative_numbers = true)]
    pub g: f64,
    /// Half-width N (>= 1).
    #[arg(long, default_value_t = 20, value_parser = parse_count, allow_negative_numbers = true)]
    pub n: usize,
    /// Mode set.
    #[arg(long, value_enum, default_value_t = ModesArg::Square)]
    pub modes: ModesArg,
    /// `--json`.
    #[command(flatten)]
    pub output: OutputArgs,
}

/// Arguments of `plot lattice-ab`.
#[derive(Debug, Args)]
pub struct PlotLatticeAbArgs {
    /// SVG file to write.
    #[arg(long, default_value = "lattice_ab.svg")]
    pub out: PathBuf,
    /// Couplings (each >= 0).
    #[arg(long, num_args = 1.., default_values_t = [0.0, 0.01, 0.03, 0.1, 0.2, 0.4, 0.6, 0.9], allow_negative_numbers = true)]
    pub g: Vec<f64>,
    /// Half-width N (>= 3).
    #[arg(long, default_value_t = 20, value_parser = parse_count, allow_negative_numbers = true)]
    pub n: usize,
    /// Mode set.
    #[arg(long, value_enum, default_value_t = ModesArg::Square)]
    pub modes: ModesArg,
    /// `--json`.
    #[command(flatten)]
    pub output: OutputArgs,
}

/// Arguments of `plot ode`.
#[derive(Debug, Args)]
pub struct PlotOdeArgs {
    /// SVG file to write.
    #[arg(long, default_value = "ode.svg")]
    pub out: PathBuf,
    /// Couplings (each >= 0).
    #[arg(long, num_args = 1.., default_values_t = [0.0, 0.1, 0.5, 1.0], allow_negative_numbers = true)]
    pub g: Vec<f64>,
    /// Points on q/Λ in (0, 1] (>= 2).
    #[arg(long, default_value_t = 200, value_parser = parse_count, allow_negative_numbers = true)]
    pub points: usize,
    /// `--json`.
    #[command(flatten)]
    pub output: OutputArgs,
}

/// Arguments of `plot continuum-error`.
#[derive(Debug, Args)]
pub struct PlotErrArgs {
    /// SVG file to write.
    #[arg(long, default_value = "continuum_error.svg")]
    pub out: PathBuf,
    /// Couplings, one panel each (each >= 0).
    #[arg(long, num_args = 1.., default_values_t = [0.0, 0.1, 0.5, 0.9], allow_negative_numbers = true)]
    pub g: Vec<f64>,
    /// Smallest q/Λ (0 < q-min < 1).
    #[arg(long, default_value_t = 1e-6, allow_negative_numbers = true)]
    pub q_min: f64,
    /// `--json`.
    #[command(flatten)]
    pub output: OutputArgs,
}

/// Arguments of `plot ab`.
#[derive(Debug, Args)]
pub struct PlotAbArgs {
    /// SVG file to write.
    #[arg(long, default_value = "ab.svg")]
    pub out: PathBuf,
    /// Samples along the branch (≥ 2).
    #[arg(long, default_value_t = 400, value_parser = parse_count)]
    pub points: usize,
    /// Order of the high-order series curve (1 ≤ order ≤ 1000).
    #[arg(long, default_value_t = 60, value_parser = parse_count)]
    pub high_order: usize,
    /// `--json`.
    #[command(flatten)]
    pub output: OutputArgs,
}

/// Arguments of `report`.
#[derive(Debug, Args)]
pub struct ReportArgs {
    /// Output directory.
    #[arg(long, default_value = "report")]
    pub out: PathBuf,
    /// Only these scenes, comma-separated: ab, structure-theory, ode, continuum-error, lattice,
    /// lattice-ab, simulation, work-precision.
    #[arg(long, value_delimiter = ',')]
    pub only: Option<Vec<String>>,
    /// Small simulations (the whole report in well under 2 minutes).
    #[arg(long)]
    pub quick: bool,
    /// `--json`.
    #[command(flatten)]
    pub output: OutputArgs,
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
