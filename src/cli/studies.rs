//! Arguments of the studies built on the simulator and the whole report: `validity`, `report`.

use super::{parse_count, parse_seed, ModesArg, NoiseArg, OutputArgs};
use clap::Args;
use std::path::PathBuf;

/// `validity --step`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum StepRuleArg {
    /// 0.25/max(Gamma_n - g|n|^4), at most 0.25/Gamma_1: the map's step.
    Sweep,
    /// `simulate --dt auto`'s step: twice that where the linear part dominates.
    Advised,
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
    #[arg(
        long,
        value_delimiter = ',',
        default_value = "4,8,12",
        value_parser = parse_count,
        allow_negative_numbers = true
    )]
    pub n: Vec<usize>,
    /// Mode sets, comma-separated.
    #[arg(long, value_delimiter = ',', value_enum, default_value = "square,disk")]
    pub modes: Vec<ModesArg>,
    /// Wall time of one cell at N = 12 on two cores, seconds (0 < budget <= 1e6; other N
    /// scale by their cost). (36 s: the default grid's 42 cells then take ≈ 15 min on 2 cores
    /// by the measured cost model, docs/benchmarks.md.)
    #[arg(long, default_value_t = 36.0, allow_negative_numbers = true)]
    pub budget: f64,
    /// Independent runs per cell (>= 2).
    #[arg(long, default_value_t = 4, value_parser = parse_count, allow_negative_numbers = true)]
    pub runs: usize,
    /// Seed of every cell.
    #[arg(long, default_value_t = 1, value_parser = parse_seed, allow_negative_numbers = true)]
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
    /// Run again the cells the cache records as failed (at their step and at half of it);
    /// without it they are reported as failed with the recorded reason and not rerun.
    #[arg(long, conflicts_with = "zero_d")]
    pub retry_failed: bool,
    /// Each cell's exp-lm step: `sweep`, 0.25/max(Gamma_n - g|n|^4) (the map's step, so cached
    /// cells keep their keys), or `advised`, twice that where max Gamma_n >= 10x its nonlinear
    /// part (g >~ 1), as `simulate --dt auto`.
    #[arg(long, value_enum, default_value_t = StepRuleArg::Sweep)]
    pub step: StepRuleArg,
    /// Print how far the sweep in --out is (cells and steps done, the time the rest takes)
    /// from its cache, without running anything.
    #[arg(long, conflicts_with = "zero_d")]
    pub status: bool,
    /// `--json`.
    #[command(flatten)]
    pub output: OutputArgs,
}

/// `report --only`'s help, from the report's list of scenes.
fn only_help() -> String {
    format!(
        "Only these scenes, comma-separated: {}",
        fvk_sce::report::SCENES.join(", ")
    )
}

/// Arguments of `report`.
#[derive(Debug, Args)]
pub struct ReportArgs {
    /// Output directory.
    #[arg(long, default_value = "report")]
    pub out: PathBuf,
    /// Only these scenes, comma-separated (the list in the help is the report's own, so it
    /// names every scene).
    #[arg(long, value_delimiter = ',', value_name = "SCENES", help = only_help())]
    pub only: Option<Vec<String>>,
    /// Small simulations (the whole report in well under 2 minutes).
    #[arg(long)]
    pub quick: bool,
    /// `--json`.
    #[command(flatten)]
    pub output: OutputArgs,
}
