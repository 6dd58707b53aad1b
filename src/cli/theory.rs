//! Arguments of the paper's algebra and continuum: `ab`, `fold` (shares [`super::OutputArgs`]),
//! `series`, `g`, `continuum`.

use super::{parse_count, OutputArgs};
use clap::Args;
use std::path::PathBuf;

pub(super) const SERIES_HELP: &str = "\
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
    /// Order of the Taylor series columns (first order; the paper's is 4, the default;
    /// 1 ≤ order ≤ 1000).
    #[arg(long, value_parser = parse_count, allow_negative_numbers = true)]
    pub order: Option<usize>,
    /// The closure: the paper's first order (eq:A,B 1, eq:A,B 2) or the screened two-point
    /// approximation Γ ≈ q⁴ √C (A − ln q)^β (1 + Bq), fixed by collocation (conserved noise).
    #[arg(long, value_enum, default_value_t = super::ClosureArg::First)]
    pub closure: super::ClosureArg,
    /// Out-of-plane components d_c >= 1 of the screened closure (β = 2/(4 + d_c)).
    #[arg(long, allow_negative_numbers = true, value_name = "D")]
    pub components: Option<f64>,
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
    /// The closure: only the first order has a series (the screened constants come from Newton
    /// on quadratures, not algebraic equations; use `ab --closure screened`).
    #[arg(long, value_enum, default_value_t = super::ClosureArg::First)]
    pub closure: super::ClosureArg,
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
    /// Smallest q of the grid (0 < q-min < cutoff; with --closure screened
    /// 1e-30·cutoff < q-min < cutoff).
    #[arg(long, default_value_t = 1e-6, allow_negative_numbers = true)]
    pub q_min: f64,
    /// Solvers to run beside the exact solution (first order; default all).
    #[arg(long, value_enum)]
    pub method: Option<MethodArg>,
    /// Relative tolerance of the shooting solvers (1e-14 <= tol < 1; first order; default
    /// 1e-10).
    #[arg(long, allow_negative_numbers = true)]
    pub tol: Option<f64>,
    /// Order of the (A, B) series used by the two-point-series column (first order; default 4).
    #[arg(long, value_parser = parse_count, allow_negative_numbers = true)]
    pub series_order: Option<usize>,
    /// The closure: the paper's first order (exact solution, shooting, approximations) or the
    /// response-screened SCE's continuum beside the first order's exact solution.
    #[arg(long, value_enum, default_value_t = super::ClosureArg::First)]
    pub closure: super::ClosureArg,
    /// The forcing (screened closure only): conserved (the paper's) or white (the thermal
    /// sheet; Γ in lattice units, only g*cutoff enters).
    #[arg(long, value_enum)]
    pub noise: Option<super::NoiseArg>,
    /// Out-of-plane components d_c >= 1 of the screened closure (its bubble carries d_c).
    #[arg(long, allow_negative_numbers = true, value_name = "D")]
    pub components: Option<f64>,
    /// Also write the table as CSV to this file.
    #[arg(long, value_name = "FILE")]
    pub csv: Option<PathBuf>,
    /// `--json`.
    #[command(flatten)]
    pub output: OutputArgs,
}
