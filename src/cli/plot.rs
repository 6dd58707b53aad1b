//! Arguments of `plot` and its figures.

use super::{parse_count, ModesArg, OutputArgs};
use clap::{Args, Subcommand};
use std::path::PathBuf;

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
    #[arg(long, default_value_t = 400, value_parser = parse_count, allow_negative_numbers = true)]
    pub points: usize,
    /// Order of the high-order series curve (1 ≤ order ≤ 1000).
    #[arg(long, default_value_t = 60, value_parser = parse_count, allow_negative_numbers = true)]
    pub high_order: usize,
    /// `--json`.
    #[command(flatten)]
    pub output: OutputArgs,
}
