//! Steps from the SCE's stiffness: the limit after a blow-up, as numbers (the integrator's
//! approximate stable step there and a step to try), and exp-lm's step before a run
//! ([`sweep_dt`] for the validity sweep, [`advised_dt`] for `simulate --dt auto`).
//!
//! With the linear model, Euler's bound is exactly 2/max g|n|⁴ (and exp is exact for any dt).
//! With the cubic term the limit is set by the drift's Jacobian, whose largest eigenvalue is
//! about 3.7 times the largest SCE Γ_n at a stationary state (examples/langevin_stiffness.rs):
//! the measured limits are ≈ 0.55/max Γ_n for Euler and ≈ 0.8/max Γ_n for exp at N = 20, and
//! between 0.4 and 0.8 over max Γ_n for both at N = 8 (docs/benchmarks.md). The suggestions,
//! 0.3/max Γ_n and 0.4/max Γ_n, ran 20,000 steps without blow-up at N = 8 and N = 20
//! [tests/langevin.rs].
//!
//! The stabilised steps (rock, exp-rock) choose their stages from the measured stiffness, so a
//! blow-up there is the nonlinearity's, not the linear stability's: exp-rock ran
//! 4 × 1.5 time units at dt·max Γ_n = 2.7 and blew up at 5.4 (N = 12, g = 0.1); rock, whose
//! undamped stages leave marginal directions, blew up from 1.2 on at N = 3 and ran 2.7 at N = 12
//! (docs/benchmarks.md, "Larger steps"). Half the step is suggested, and exp-lm at 0.5/max Γ_n
//! when S_n is wanted within 1 % (the stabilised steps are 3–6 % off at 1.4–2.7/max Γ_n).

use super::config::{Integrator, SimConfig};
use crate::modes::ModeSet;

/// Where the step limit lies, as numbers: the error a blow-up carries, so it lives with the
/// crate's errors ([`crate::error::StepLimit`]).
pub use crate::error::StepLimit;

/// The step limit of `cfg`, from the SCE Γ_n of its mode set (`sce`, any order; `None` in the
/// linear model or when it is not known).
pub fn step_limit(cfg: &SimConfig, sce: Option<&[f64]>) -> StepLimit {
    let fallback = StepLimit::Unknown {
        suggested_dt: cfg.dt / 4.0,
    };
    let Ok(ms) = ModeSet::new(cfg.modes, cfg.n) else {
        return fallback;
    };
    // A smaller step for the same integrator; a step for exp-lm stands on its own.
    let suggest = |d: f64| if d < cfg.dt { d } else { cfg.dt / 4.0 };
    if cfg.linear {
        // The largest g|n|⁴ of the mode set: the square's corner or the disk's rim.
        let lin_max = cfg.g * ms.n_max().powi(4);
        return match cfg.integrator {
            Integrator::Euler | Integrator::Lm if lin_max > 0.0 => StepLimit::LinearExplicit {
                limit: 2.0 / lin_max,
                suggested_dt: suggest(1.0 / lin_max),
            },
            _ => StepLimit::LinearExact { g: cfg.g },
        };
    }
    let Some(gamma) = sce else {
        return fallback;
    };
    let gmax = gamma.iter().copied().fold(0.0, f64::max);
    if gmax <= 0.0 {
        return fallback;
    }
    if cfg.integrator.stabilised() {
        let seen = if cfg.integrator.exponential() {
            5.4
        } else {
            1.2
        };
        return StepLimit::Stabilised {
            limit: seen / gmax,
            gamma_max: gmax,
            suggested_dt: cfg.dt / 2.0,
            exp_lm_dt: 0.5 / gmax,
        };
    }
    if cfg.integrator.exponential() {
        StepLimit::Cubic {
            limit: 0.8 / gmax,
            gamma_max: gmax,
            suggested_dt: suggest(0.4 / gmax),
            exp_lm_dt: None,
        }
    } else {
        StepLimit::Cubic {
            limit: 0.55 / gmax,
            gamma_max: gmax,
            suggested_dt: suggest(0.3 / gmax),
            exp_lm_dt: Some(0.4 / gmax),
        }
    }
}

/// The stiffness of a mode set as its SCE Γ_n gives it: what the step rules read.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Stiffness {
    /// max Γ_n.
    pub gamma_max: f64,
    /// The largest nonlinear part, max(Γ_n − g|n|⁴) (0 if Γ_n is linear throughout).
    pub nonlinear_max: f64,
    /// Γ at n = (1, 0), the slowest rate.
    pub gamma1: f64,
}

impl Stiffness {
    /// From the SCE `sce` (on [`ModeSet::index`]) of `modes` at coupling `g`.
    pub fn new(g: f64, modes: &ModeSet, sce: &[f64]) -> Self {
        let (mut nl, mut gmax) = (0.0f64, 0.0f64);
        for (x, y) in modes.modes() {
            let n2 = (x * x + y * y) as f64;
            let gamma = sce[modes.index(x, y)];
            nl = nl.max(gamma - g * n2 * n2);
            gmax = gmax.max(gamma);
        }
        Stiffness {
            gamma_max: gmax,
            nonlinear_max: nl,
            gamma1: sce[modes.index(1, 0)],
        }
    }

    /// `c` over the nonlinear part (over max Γ_n if there is none), at most 0.25/Γ₁.
    fn over_nonlinear(&self, c: f64) -> f64 {
        let stiff = if self.nonlinear_max > 0.0 {
            c / self.nonlinear_max
        } else {
            c / self.gamma_max
        };
        stiff.min(0.25 / self.gamma1)
    }
}

/// The validity sweep's exp-lm step: 0.25/max(Γ_n − g|n|⁴), at most 0.25/Γ₁. exp-lm takes the
/// linear part g|n|⁴ exactly, so only the nonlinear part limits its step: at g ≥ 1 this is
/// 2.7–185 over max Γ_n (N = 12), where a step from max Γ_n (0.4/max Γ_n, [`step_limit`]'s
/// suggestion) is 7–460× smaller. Measured against a quarter of it (examples/step_work_precision
/// `--advised`, docs/data/step_advice.csv), every judged band is within 0.14–0.76 % at N = 12
/// (g = 0 … 10) and 0.34–0.46 % at N = 20 (g = 0.1 … 3). The sweep keeps this rule where [`advised_dt`] allows
/// twice it, so the cells already in a cache keep their keys.
pub fn sweep_dt(g: f64, modes: &ModeSet, sce: &[f64]) -> f64 {
    Stiffness::new(g, modes, sce).over_nonlinear(0.25)
}

/// Where the linear part dominates the stiffness enough for [`advised_dt`] to double the step:
/// max Γ_n at least this many times its nonlinear part. Measured: 11–11.5 at g = 1 (N = 12, 20),
/// where twice [`sweep_dt`] holds every band within 0.53 %; 1.4 at g = 0.1, where it is 1.3–1.5 %
/// off. Between the two nothing was measured, and the rule keeps the smaller step.
pub const LINEAR_DOMINANT: f64 = 10.0;

/// Whether `cfg` may take [`advised_dt`] (`--dt auto`): exp-lm on the cubic model only, the
/// integrator whose exact linear part the rule relies on.
///
/// # Errors
/// [`crate::Error::Invalid`] naming dt = auto, for any other integrator or the linear model.
pub fn check_auto(cfg: &SimConfig) -> crate::Result<()> {
    if cfg.integrator == Integrator::ExpLm && !cfg.linear {
        Ok(())
    } else {
        Err(crate::Error::bad(
            crate::error::Param::Dt,
            "auto",
            crate::error::Range::PositiveOrAuto,
        ))
    }
}

/// exp-lm's advised step (`simulate --dt auto`): [`sweep_dt`], doubled where max Γ_n is at least
/// [`LINEAR_DOMINANT`] times its nonlinear part, always at most 0.25/Γ₁. Against a step four times
/// [`sweep_dt`]'s smaller (docs/data/step_advice.csv): at g ≥ 1 the doubled step holds every judged
/// band within 0.23–0.53 % (N = 12, 20; g = 1, 3, 10), at dt·max Γ_n = 5.5–370; at g ≤ 0.1 the
/// single step holds 0.41–0.76 % and twice it would not (1.3–1.8 %). With the bias linear in dt,
/// the single step's at g = 0 (0.76 % against a quarter step) is about 1.0 % against dt → 0: the
/// limit of the 1 % target.
pub fn advised_dt(g: f64, modes: &ModeSet, sce: &[f64]) -> f64 {
    let s = Stiffness::new(g, modes, sce);
    let c = if s.gamma_max >= LINEAR_DOMINANT * s.nonlinear_max {
        0.5
    } else {
        0.25
    };
    s.over_nonlinear(c)
}
