//! Where an integrator's step limit lies and what step to try instead ([`StepLimit`]): the
//! numbers a blow-up's error carries ([`super::Reached::BlowUp`]), computed by
//! `langevin::advice::step_limit`; the command line words them.

/// Where the step limit of a configuration lies, and what to try instead.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum StepLimit {
    /// The linear model with an explicit linear part: stable below `limit` = 2/max g|n|⁴.
    LinearExplicit {
        /// 2/max g|n|⁴.
        limit: f64,
        /// A step to try with the same integrator.
        suggested_dt: f64,
    },
    /// The linear model with an exact linear part: no step limit; an amplitude beyond the
    /// guard means g itself is too small.
    LinearExact {
        /// The coupling.
        g: f64,
    },
    /// The cubic term's stiffness: stable below about `limit`.
    Cubic {
        /// The approximate limit (0.55 or 0.8 over max Γ_n).
        limit: f64,
        /// The largest SCE Γ_n.
        gamma_max: f64,
        /// A step to try with the same integrator.
        suggested_dt: f64,
        /// For Euler and lm, a step for exp-lm (its limit is larger); `None` for exp, exp-lm.
        exp_lm_dt: Option<f64>,
    },
    /// A stabilised step (rock, exp-rock) blew up although its stages covered the measured
    /// stiffness: the nonlinearity's limit, about `limit`.
    Stabilised {
        /// Where blow-ups were seen (5.4 or 1.2 over max Γ_n).
        limit: f64,
        /// The largest SCE Γ_n.
        gamma_max: f64,
        /// Half the step.
        suggested_dt: f64,
        /// exp-lm's step for S_n within 1 %: 0.5/max Γ_n.
        exp_lm_dt: f64,
    },
    /// Nothing better known: a quarter of the step.
    Unknown {
        /// dt/4.
        suggested_dt: f64,
    },
}

impl StepLimit {
    /// The step to try next, whatever the case.
    pub fn suggested_dt(&self, dt: f64) -> f64 {
        match *self {
            StepLimit::LinearExplicit { suggested_dt, .. }
            | StepLimit::Cubic { suggested_dt, .. }
            | StepLimit::Stabilised { suggested_dt, .. }
            | StepLimit::Unknown { suggested_dt } => suggested_dt,
            StepLimit::LinearExact { .. } => dt,
        }
    }
}
