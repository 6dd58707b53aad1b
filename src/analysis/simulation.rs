//! A finished Langevin ensemble read against the theory: S_n on the paper's rays with error
//! bars, the first-order SCE |n|²/(2Γ_n) of the same mode set beside it, `eq:S_n` fitted per
//! ray, the stationarity check, and the time correlations when they were measured.

use super::dynamics::{correlations, Correlations};
use crate::error::Result;
use crate::langevin::stats::{moments, stationarity, BATCHES};
use crate::langevin::{Checkpoint, Integrator, Precision};
use crate::modes::{ModeKind, ModeSet};
use serde::Serialize;

/// One ray of a simulation result.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct SimRay {
    /// Angle, degrees.
    pub degrees: f64,
    /// |n| of each point.
    pub n: Vec<f64>,
    /// Measured S_n.
    #[serde(rename = "S")]
    pub s: Vec<f64>,
    /// Its standard error.
    #[serde(rename = "S_err")]
    pub s_err: Vec<f64>,
    /// The SCE prediction |n|²/(2Γ_n) of the same mode set (1/(2g|n|²) in the linear model).
    #[serde(rename = "S_sce")]
    pub s_sce: Vec<f64>,
    /// `eq:S_n` fitted with A, B free, weighted by the error bars (None below 3 points).
    pub fit: Option<crate::fit::Fit>,
}

/// What `fvk-sce simulate` reports.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct SimResult {
    /// Coupling.
    pub g: f64,
    /// Half-width N.
    pub n: usize,
    /// Mode set.
    pub modes: ModeKind,
    /// Time step.
    pub dt: f64,
    /// Steps per run.
    pub steps: u64,
    /// Burn-in steps.
    pub burn_in: u64,
    /// Runs.
    pub runs: usize,
    /// Seed.
    pub seed: u64,
    /// Integrator.
    pub integrator: Integrator,
    /// Cubic term dropped.
    pub linear: bool,
    /// Precision of the cubic term.
    pub precision: Precision,
    /// Steps per second summed over the runs in flight (this invocation only).
    pub steps_per_second: f64,
    /// S_n as `S[N+nx][N+ny]` (0 off the mode set), averaged over the mode's symmetry orbit
    /// ([`crate::langevin::Moments::s`]).
    #[serde(rename = "S")]
    pub s: Vec<Vec<f64>>,
    /// Standard errors, same layout.
    #[serde(rename = "S_err")]
    pub s_err: Vec<Vec<f64>>,
    /// Each mode's own mean |ξ_n|², not orbit-averaged (to check the symmetry), same layout.
    #[serde(rename = "S_mode")]
    pub s_mode: Vec<Vec<f64>>,
    /// Its standard errors.
    #[serde(rename = "S_mode_err")]
    pub s_mode_err: Vec<Vec<f64>>,
    /// The paper's rays.
    pub angles: Vec<SimRay>,
    /// Stationarity check (THEORY.md §1): the mode-averaged relative change of S from the first
    /// to the second half of the accumulation, in standard errors between runs (a t-statistic
    /// with runs − 1 degrees of freedom); `None` with one run. Above ~4 the burn-in was probably
    /// too short.
    pub stationarity_z: Option<f64>,
    /// The time correlations of the ray modes, when the run measured them.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub correlations: Option<Correlations>,
}

impl SimResult {
    /// Statistics, rays, SCE prediction and fits of a finished run; solves the lattice SCE and
    /// the (A, B) branch itself (see [`SimResult::from_parts`] to pass them in).
    ///
    /// # Errors
    /// Lattice or fit errors.
    pub fn from_checkpoint(ck: &Checkpoint, steps_per_second: f64) -> Result<Self> {
        Self::with_theory(ck, steps_per_second, &crate::theory::Theory::new()?)
    }

    /// As [`SimResult::from_checkpoint`] with the command's [`crate::theory::Theory`]: solves
    /// only the lattice SCE of the run's mode set.
    ///
    /// # Errors
    /// Lattice or fit errors.
    pub fn with_theory(
        ck: &Checkpoint,
        steps_per_second: f64,
        theory: &crate::theory::Theory,
    ) -> Result<Self> {
        let cfg = &ck.config;
        let sce = crate::lattice::sce_gamma(&cfg.model()?)?;
        Self::from_parts(ck, steps_per_second, &sce, theory.fit_start(cfg.g))
    }

    /// As [`SimResult::from_checkpoint`], with the lattice SCE Γ of the run's mode set (`sce`,
    /// on [`ModeSet::index`]) and the fits' starting (A, B) given.
    ///
    /// # Errors
    /// Fit errors.
    pub fn from_parts(
        ck: &Checkpoint,
        steps_per_second: f64,
        sce: &[f64],
        (a0, b0): (f64, f64),
    ) -> Result<Self> {
        let cfg = &ck.config;
        let ms = ModeSet::new(cfg.modes, cfg.n)?;
        let m = moments(ck)?;
        let side = ms.side();
        let nn = cfg.n as i64;
        let grid = |values: &[f64]| {
            let mut out = vec![vec![0.0; side]; side];
            for (j, &(x, y)) in m.modes.iter().enumerate() {
                for (u, v) in [(x, y), (-x, -y)] {
                    out[(u + nn) as usize][(v + nn) as usize] = values[j];
                }
            }
            out
        };
        let (s, e) = (grid(&m.s), grid(&m.s_err));
        let (s_mode, s_mode_err) = (grid(&m.s_mode), grid(&m.s_mode_err));
        let mut angles = Vec::new();
        for deg in crate::lattice::PAPER_ANGLES {
            let pts = ms.ray(deg);
            let mut ray = SimRay {
                degrees: deg,
                n: vec![],
                s: vec![],
                s_err: vec![],
                s_sce: vec![],
                fit: None,
            };
            for (x, y) in pts {
                let n2 = (x * x + y * y) as f64;
                ray.n.push(n2.sqrt());
                ray.s.push(s[(x + nn) as usize][(y + nn) as usize]);
                ray.s_err.push(e[(x + nn) as usize][(y + nn) as usize]);
                // In the linear model the prediction is the exact OU one, w(n)/(2g|n|⁴).
                ray.s_sce.push(if cfg.linear {
                    cfg.noise.s_of_gamma(n2, cfg.g * n2 * n2)
                } else {
                    cfg.noise.s_of_gamma(n2, sce[ms.index(x, y)])
                });
            }
            let usable = ray.s.iter().all(|v| *v > 0.0) && ray.n.len() >= 3;
            if usable {
                let err = (ck.runs.len() > 1 || BATCHES > 1).then_some(ray.s_err.as_slice());
                ray.fit = Some(crate::fit::fit_s_form_weighted(
                    &ray.n,
                    &ray.s,
                    err.filter(|e| e.iter().all(|v| *v > 0.0)),
                    ms.n_max(),
                    a0,
                    b0,
                )?);
            }
            angles.push(ray);
        }
        let correlations = match cfg.corr_lags {
            Some(_) => Some(correlations(ck, sce)?),
            None => None,
        };
        Ok(SimResult {
            g: cfg.g,
            n: cfg.n,
            modes: cfg.modes,
            dt: cfg.dt,
            steps: cfg.steps,
            burn_in: cfg.burn_in,
            runs: cfg.runs,
            seed: cfg.seed,
            integrator: cfg.integrator,
            precision: cfg.precision,
            linear: cfg.linear,
            steps_per_second,
            s,
            s_err: e,
            s_mode,
            s_mode_err,
            angles,
            stationarity_z: stationarity(ck),
            correlations,
        })
    }
}
