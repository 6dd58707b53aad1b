//! What determines a simulation: the integrator and the configuration, validated once.

use crate::error::{Error, Param, Range, Result};
use crate::model::{Model, Noise};
use crate::modes::{ModeKind, ModeSet};
use serde::{Deserialize, Serialize};

/// Which integrator.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Integrator {
    /// Euler–Maruyama.
    Euler,
    /// Exponential integrator around the SCE Γ_n.
    Exp,
    /// Leimkuhler–Matthews: Euler with the noise of two consecutive steps averaged,
    /// x_{k+1} = x_k + dt f(x_k) + (σ√dt/2)(ξ_k + ξ_{k+1}); same cost and stability as Euler.
    Lm,
    /// The exponential integrator with Leimkuhler–Matthews noise: the OU part around Γ_n exact,
    /// the noise split over two consecutive steps as in `Lm`.
    #[serde(rename = "exp-lm")]
    ExpLm,
    /// Not an integrator of the dynamics: the Metropolis-adjusted Langevin sampler of the
    /// Boltzmann weight exp(−2E) (white noise only, `fvk-sce sample`, [`super::mala`]). The
    /// proposal is the Euler step with the per-mode time step dt/Γ_n (Γ_n the SCE's), so `dt` is
    /// the dimensionless step ε; the Metropolis–Hastings acceptance makes the law exact.
    Mala,
    /// The sampler with the exponential integrator's step over dt/Γ_n as proposal (the
    /// Ornstein–Uhlenbeck part around the SCE's Γ_n exact): exact for the SCE's Gaussian, so
    /// only the rest of exp(−2E) is rejected.
    #[serde(rename = "mala-exp")]
    MalaExp,
    /// Stabilised Leimkuhler–Matthews: s undamped Chebyshev (SK-ROCK) stages per step, s from
    /// a measured spectral radius of the drift's Jacobian ([`super::rock`]).
    Rock,
    /// `Rock` preconditioned by the exact OU part around Γ_n (s = 1 is `ExpLm`).
    #[serde(rename = "exp-rock")]
    ExpRock,
}

impl Integrator {
    /// The integrator's short name ("euler", "exp", "lm", "exp-lm"), as serialised.
    pub fn name(self) -> &'static str {
        match self {
            Integrator::Euler => "euler",
            Integrator::Exp => "exp",
            Integrator::Lm => "lm",
            Integrator::ExpLm => "exp-lm",
            Integrator::Mala => "mala",
            Integrator::MalaExp => "mala-exp",
            Integrator::Rock => "rock",
            Integrator::ExpRock => "exp-rock",
        }
    }

    /// Whether the linear part is the SCE Γ_n, integrated exactly.
    pub fn exponential(self) -> bool {
        matches!(
            self,
            Integrator::Exp | Integrator::ExpLm | Integrator::ExpRock
        )
    }

    /// Whether a step takes a number of stages chosen from the stiffness ([`super::rock`]).
    pub fn stabilised(self) -> bool {
        matches!(self, Integrator::Rock | Integrator::ExpRock)
    }

    /// Whether the noise is split over consecutive steps (the state is y_k = x_k − noise_k/2;
    /// for the stabilised steps noise_k is Q_k/s).
    pub fn split_noise(self) -> bool {
        matches!(
            self,
            Integrator::Lm | Integrator::ExpLm | Integrator::Rock | Integrator::ExpRock
        )
    }

    /// Whether this is the Metropolis–Hastings sampler rather than a time integrator.
    pub fn sampler(self) -> bool {
        matches!(self, Integrator::Mala | Integrator::MalaExp)
    }
}

/// The precision of the cubic term's transforms and products. The field, the linear part, the
/// noise and every accumulator are f64 in both; f32 rounds ξ once on the way into the
/// transforms and evaluates N(ξ) to ~1e-6 of its largest mode (tests/langevin.rs), far below
/// the noise a step adds.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Precision {
    /// Double precision throughout.
    #[default]
    F64,
    /// The cubic term in single precision (its transforms do twice the lanes per
    /// instruction).
    F32,
}

impl Precision {
    /// "f64" or "f32", as serialised.
    pub fn name(self) -> &'static str {
        match self {
            Precision::F64 => "f64",
            Precision::F32 => "f32",
        }
    }

    /// Whether this is f64 (which configurations leave out of their JSON, so that those made
    /// before the choice existed keep their serialised form).
    pub fn is_f64(&self) -> bool {
        *self == Precision::F64
    }
}

/// The precision a simulation uses unless told otherwise (`simulate --precision`, the report,
/// the validity map, Python): f32, decided by the comparison in docs/benchmarks.md (N = 20,
/// g = 0.1, exp-lm at 4e-6, 8 runs × 1 time unit): on the same seed f32 reproduces f64's S_n
/// band by band and the 82 ray modes' Γ_half to 0.00 standard errors (S per mode within
/// 1e-6 relative: the noise keeps the two trajectories together), on independent seeds it
/// differs from f64 exactly as much as f64 does from itself, and it is 1.4× faster.
/// [`Precision::default`] is something else: what a configuration without the field means (f64,
/// as every configuration before the choice existed).
pub const DEFAULT_PRECISION: Precision = Precision::F32;

/// The valid range of the correlator's lags per level (p of the multiple-tau scheme).
pub const CORR_LAGS_RANGE: (usize, usize) = (4, 256);

/// A simulation's configuration (everything that determines its result).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct SimConfig {
    /// Coupling g.
    pub g: f64,
    /// Half-width N.
    pub n: usize,
    /// Mode set.
    pub modes: ModeKind,
    /// Time step; for [`Integrator::Mala`] the dimensionless step ε (mode n proposes a move
    /// of dt_n = ε/Γ_n).
    pub dt: f64,
    /// Steps per run.
    pub steps: u64,
    /// Steps discarded before S is accumulated.
    pub burn_in: u64,
    /// Independent runs.
    pub runs: usize,
    /// Seed.
    pub seed: u64,
    /// Integrator.
    pub integrator: Integrator,
    /// Drop the cubic term.
    pub linear: bool,
    /// Index of this invocation's first run in the seed's family of streams: separate jobs with
    /// disjoint ranges merge ([`super::merge`]) into exactly one run over all of them.
    #[serde(default)]
    pub first_run: usize,
    /// Start from the SCE's stationary Gaussian field (ξ_n with ⟨|ξ_n|²⟩ = |n|²/(2Γ_n)) instead
    /// of ξ = 0: the fast modes start equilibrated, which shortens the burn-in and avoids the
    /// growth transient.
    #[serde(default)]
    pub sce_start: bool,
    /// Measure the time correlations C_n(t) with a multiple-tau correlator of this many lags
    /// per level ([`super::correlator::MultiTau`]); `None`: not measured. Absent from the JSON
    /// when `None`, so configurations without correlations keep their serialised form.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub corr_lags: Option<usize>,
    /// The precision of the cubic term ([`Precision`]); absent from the JSON when f64.
    #[serde(default, skip_serializing_if = "Precision::is_f64")]
    pub precision: Precision,
    /// The forcing ([`Noise`]): variance |n|² per mode (conserved, the paper's) or 1 (white);
    /// absent from the JSON when conserved, so older configurations keep their form.
    #[serde(default, skip_serializing_if = "Noise::is_conserved")]
    pub noise: Noise,
}

/// Bytes one run of half-width `n` holds while it runs: its integrator (the cubic term's
/// transform grids, [`super::cubic::grid_for`], about 118 bytes per grid point, and its column
/// blocks, 128 bytes per lane value of which there are about 10 per grid row for every 8
/// columns k_y ≤ 2N, counted by a global allocator in `tests/memory_estimate.rs`) and its
/// state with one serialised copy (the checkpoint's JSON). Counted per run in f64, the larger
/// precision (16 runs against one, two steps and the checkpoint serialised): 116 KB at N = 4,
/// 3.7 MB at N = 32, 54.6 MB at N = 128; this bound is 1.06 to 1.21 times those. It bounds
/// bytes allocated, so also resident memory, which counts only the pages a run has touched.
pub fn run_memory_bytes(n: usize) -> u128 {
    let m = super::cubic::grid_for(n) as u128;
    let side = 2 * n as u128 + 1;
    let blocks = side.div_ceil(8) * (m + 8);
    128 * m * m + 1024 * m + 160 * side * side + 640 * blocks + 16 * 1024
}

/// Bytes a multiple-tau correlator of `p` lags per level over `signals` signals holds after
/// `steps` samples (a level per halving of the sample rate, each with three p-lag rings and
/// their JSON), [`super::correlator::MultiTau`].
pub fn correlator_memory_bytes(p: usize, signals: usize, steps: u64) -> u128 {
    let levels = (64 - steps.max(1).leading_zeros() as u128 + 1).min(60);
    levels * 96 * p as u128 * signals as u128
}

/// Bytes a whole simulation holds: `runs` runs of [`run_memory_bytes`], each with its time
/// correlator (`corr_lags`; the ray orbits' modes, at most 64N of them) and its sampler's
/// autocorrelation record (`watch_lags`; at most 8N orbits), and the result's (2N+1)² arrays.
pub fn sim_memory_bytes(
    n: usize,
    runs: usize,
    steps: u64,
    corr_lags: Option<usize>,
    watch_lags: Option<usize>,
) -> u128 {
    let side = 2 * n as u128 + 1;
    let corr = corr_lags.map_or(0, |p| correlator_memory_bytes(p, 64 * n, steps));
    let watch = watch_lags.map_or(0, |p| correlator_memory_bytes(p, 8 * n, steps));
    runs as u128 * (run_memory_bytes(n) + corr + watch) + 256 * side * side
}

impl SimConfig {
    /// Refuse a configuration whose [`sim_memory_bytes`] (with the sampler's record of
    /// `watch_lags` lags per level, if any) exceeds this machine's budget, before anything of
    /// its size is allocated: the runs if one run fits, else the half-width N.
    ///
    /// # Errors
    /// [`Error::Invalid`] naming `runs` or `n`, with the largest value that fits.
    pub fn check_memory(&self, watch_lags: Option<usize>) -> Result<()> {
        use crate::sysinfo::{check_fits, largest_fitting, memory_budget};
        let need = |n: usize, runs: usize| {
            sim_memory_bytes(n, runs, self.steps, self.corr_lags, watch_lags)
        };
        if need(self.n, 1) <= memory_budget() {
            return check_fits(Param::Runs, self.runs, |r| need(self.n, r));
        }
        // Not even one run fits: the largest N for these runs, or for one run if none does.
        let runs = if largest_fitting(self.n, |m| need(m, self.runs)) > 0 {
            self.runs
        } else {
            1
        };
        check_fits(Param::N, self.n, |m| need(m, runs))
    }

    /// The model simulated: g, the mode set and the noise.
    ///
    /// # Errors
    /// An invalid g or N.
    pub fn model(&self) -> Result<Model> {
        Model::with_noise(self.g, ModeSet::new(self.modes, self.n)?, self.noise)
    }

    /// Validate every field; the message names the argument and its range.
    ///
    /// # Errors
    /// [`Error::Invalid`].
    pub fn validate(&self) -> Result<()> {
        ModeSet::new(self.modes, self.n)?;
        if !(self.g.is_finite() && self.g >= 0.0) {
            return Err(Error::bad(Param::G, self.g, Range::FiniteAtLeast(0.0)));
        }
        if self.linear && self.g <= 0.0 {
            return Err(Error::bad(Param::G, self.g, Range::PositiveForLinear));
        }
        if self.integrator.sampler() {
            // Euler: ε ≥ 2 makes even the linear proposal overshoot (|1 − ε| ≥ 1), nothing is
            // accepted. Exponential: any ε > 0 (e^{−ε} → 0 proposes independent Gaussians).
            if self.integrator == Integrator::Mala && !(self.dt > 0.0 && self.dt < 2.0) {
                return Err(Error::bad(
                    Param::Step,
                    self.dt,
                    Range::Open { lo: 0.0, hi: 2.0 },
                ));
            }
            if !(self.dt.is_finite() && self.dt > 0.0) {
                return Err(Error::bad(Param::Step, self.dt, Range::FiniteAbove(0.0)));
            }
            if self.noise != Noise::White {
                return Err(Error::bad(
                    Param::Noise,
                    self.noise.name(),
                    Range::WhiteNoiseOnly,
                ));
            }
            if self.corr_lags.is_some() {
                return Err(Error::bad(Param::Correlations, "on", Range::NotForSampler));
            }
        } else if !(self.dt.is_finite() && self.dt > 0.0) {
            return Err(Error::bad(Param::Dt, self.dt, Range::FiniteAbove(0.0)));
        }
        if self.steps == 0 {
            return Err(Error::bad(Param::Steps, 0, Range::AtLeast(1)));
        }
        if self.burn_in >= self.steps {
            return Err(Error::bad(
                Param::BurnIn,
                self.burn_in,
                Range::Below {
                    other: Param::Steps,
                    bound: self.steps,
                },
            ));
        }
        if self.runs == 0 {
            return Err(Error::bad(Param::Runs, 0, Range::AtLeast(1)));
        }
        // Run k's stream is the seed's jumped first_run + k times: the indices must exist.
        if self.first_run.checked_add(self.runs).is_none() {
            return Err(Error::bad(
                Param::FirstRun,
                self.first_run,
                Range::Between {
                    lo: 0,
                    hi: (usize::MAX - self.runs) as u64,
                },
            ));
        }
        if let Some(p) = self.corr_lags {
            let (lo, hi) = CORR_LAGS_RANGE;
            if p < lo || p > hi || !p.is_multiple_of(2) {
                return Err(Error::bad(
                    Param::CorrLags,
                    p,
                    Range::EvenBetween { lo, hi },
                ));
            }
        }
        Ok(())
    }
}
