//! How far an iterative method got before it stopped ([`Reached`]): numbers, not advice.

use super::Short;
use std::fmt;

/// How far an iterative method got before it stopped.
#[derive(Debug, Clone, PartialEq)]
#[non_exhaustive]
pub enum Reached {
    /// The residual after the sweep cap.
    Residual {
        /// The last residual.
        value: f64,
        /// Sweeps done.
        sweeps: usize,
    },
    /// The residual stopped improving above the tolerance: rounding wins.
    Stalled {
        /// The last residual.
        value: f64,
        /// Sweeps done.
        sweeps: usize,
        /// The best residual seen.
        best: f64,
        /// Sweeps without halving the best residual.
        window: usize,
        /// The tolerance asked for.
        tol: f64,
        /// A tolerance rounding allows here.
        min_tol: f64,
    },
    /// The iteration met a tolerance only because its rounding estimate had grown past any
    /// meaningful one: Γ collapsed toward 0 where the transforms' output did not.
    RoundingFloor {
        /// The operator's rounding estimate at the would-be solution.
        rounding: f64,
        /// The largest estimate a solution is accepted at.
        limit: f64,
        /// At this sweep.
        sweep: usize,
    },
    /// The screened lattice iteration's Γ collapsed toward 0 (at small g with many components
    /// the screening's equation is nearly scale-free, and Γ drifts down until rounding or
    /// underflow): how that showed.
    Collapsed {
        /// The noise.
        noise: crate::model::Noise,
        /// The coupling.
        g: f64,
        /// Out-of-plane components d_c.
        components: f64,
        /// min over modes of Γ/Γ_first, where Γ stayed finite.
        ratio: Option<f64>,
        /// The operator's rounding estimate relative to Γ, where that is what stopped it.
        rounding: Option<f64>,
        /// At this sweep.
        sweep: usize,
    },
    /// A residual turned non-finite.
    NonFinite {
        /// At this sweep.
        sweep: usize,
    },
    /// A root bracket that did not shrink to the tolerance.
    Bracket {
        /// One end.
        lo: f64,
        /// The other end.
        hi: f64,
        /// Function evaluations spent.
        evals: usize,
        /// The tolerance asked for.
        tol: f64,
        /// The smallest tolerance the method resolves.
        min_tol: f64,
    },
    /// The tolerance asked for is below double precision; the answer at the smallest one.
    Precision {
        /// Γ(Λ) found at `min_tol`.
        gamma_at_cutoff: f64,
        /// One end of the final bracket.
        lo: f64,
        /// The other end.
        hi: f64,
        /// The tolerance asked for.
        tol: f64,
        /// The smallest tolerance the method meets.
        min_tol: f64,
    },
    /// No sign change of a shooting function over the values tried (x, f(x)).
    NoSignChange {
        /// The values tried.
        tried: Vec<(f64, f64)>,
    },
    /// The ODE integrator stopped (its own message).
    Integrator {
        /// What the integrator said.
        message: String,
    },
    /// A Newton iteration (A, B or the fold's augmented system) did not converge.
    Newton {
        /// Starting A.
        a: f64,
        /// Starting B.
        b: f64,
        /// Starting g.
        g: f64,
        /// Size of the last step, if one was taken.
        last_step: Option<f64>,
    },
    /// The screened two-point form's collocation equations have no root at g: Newton failed
    /// from its default start and from every fit of the form through the screened continuum's
    /// Γ at the collocation points (`representable`: whether there was such a fit at all).
    NoCollocationRoot {
        /// The coupling.
        g: f64,
        /// Out-of-plane components d_c.
        components: f64,
        /// Whether the form passes through the screened Γ at the collocation points with
        /// A > 0 and B > −1 (if not, the form cannot represent that Γ).
        representable: bool,
    },
    /// The branch continuation's step fell below its floor at (a, b, g).
    StepSize {
        /// The step.
        h: f64,
        /// A there.
        a: f64,
        /// B there.
        b: f64,
        /// g there.
        g: f64,
    },
    /// The branch continuation ran out of steps at (a, b, g) without a fold.
    NoFold {
        /// Steps taken.
        steps: usize,
        /// A there.
        a: f64,
        /// B there.
        b: f64,
        /// g there.
        g: f64,
    },
    /// No root on the branch between two stored nodes.
    NoRoot {
        /// The coupling asked for.
        g: f64,
        /// g of the lower node.
        lo: f64,
        /// g of the upper node.
        hi: f64,
    },
    /// The series' start is not a regular root at g = 0.
    BadStart {
        /// A0.
        a0: f64,
        /// B0.
        b0: f64,
        /// The residual there.
        residual: [f64; 2],
        /// det J there.
        det: f64,
    },
    /// A fit had too few points.
    TooFewPoints {
        /// Points given.
        points: usize,
    },
    /// The simulation blew up (an amplitude non-finite or above 1e6).
    BlowUp {
        /// At this step (1-based).
        step: u64,
        /// With this time step.
        dt: f64,
        /// The integrator (its name: Euler, exp, lm, exp-lm).
        integrator: &'static str,
        /// Where the integrator's step limit lies here, and the step to try.
        limit: crate::langevin::advice::StepLimit,
    },
    /// An optimiser failed (its own message).
    Optimizer {
        /// What it said.
        message: String,
    },
}

impl fmt::Display for Reached {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Reached::Residual { value, sweeps } => {
                write!(f, "residual {value:.3e} after {sweeps} sweeps")
            }
            Reached::Stalled {
                value,
                sweeps,
                best,
                window,
                ..
            } => write!(
                f,
                "residual {value:.3e} after {sweeps} sweeps (no halving in the last {window}; \
                 best {best:.3e})"
            ),
            Reached::NonFinite { sweep } => write!(f, "a non-finite residual at sweep {sweep}"),
            Reached::RoundingFloor {
                rounding,
                limit,
                sweep,
            } => write!(
                f,
                "a residual within the transforms' rounding at sweep {sweep}, but that rounding \
                 ({rounding:.1e} relative) is above {limit:.0e}: Γ has collapsed toward 0"
            ),
            Reached::Collapsed {
                noise,
                g,
                components,
                ratio,
                rounding,
                sweep,
            } => {
                write!(
                    f,
                    "Γ has collapsed toward 0 at sweep {sweep} ({} noise, g = {}, d_c = {}): ",
                    noise.name(),
                    Short(*g),
                    Short(*components)
                )?;
                match (ratio, rounding) {
                    (Some(r), _) => {
                        write!(f, "its smallest ratio to the first order's Γ is {r:.1e}")
                    }
                    (None, Some(r)) => {
                        write!(f, "the transforms' rounding is {r:.1e} relative to it")
                    }
                    (None, None) => f.write_str("it underflowed (a non-finite residual)"),
                }
            }
            Reached::Bracket { lo, hi, evals, .. } => write!(
                f,
                "bracket [{lo:.17e}, {hi:.17e}] (relative width {:.1e}) after {evals} evaluations",
                (hi - lo).abs() / hi.abs().max(1.0)
            ),
            Reached::Precision {
                gamma_at_cutoff,
                lo,
                hi,
                tol,
                min_tol,
            } => write!(
                f,
                "Gamma(cutoff) = {gamma_at_cutoff:.17e} with the bracket [{lo:.17e}, {hi:.17e}] \
                 at tolerance {min_tol:e}; tol = {tol:e} is below what double precision allows"
            ),
            Reached::NoSignChange { tried } => {
                let list: Vec<String> = tried
                    .iter()
                    .map(|(x, y)| format!("{x:.6e} -> {y:.3e}"))
                    .collect();
                write!(
                    f,
                    "no sign change of the shooting function; tried {}",
                    list.join(", ")
                )
            }
            Reached::Integrator { message } => write!(f, "Dop853 stopped: {message}"),
            Reached::Newton {
                a,
                b,
                g,
                last_step: Some(h),
            } => write!(
                f,
                "last step {h:e} from start A = {}, B = {}, g = {}",
                Short(*a),
                Short(*b),
                Short(*g)
            ),
            Reached::Newton { a, b, g, .. } => {
                write!(
                    f,
                    "no convergence from A = {}, B = {}, g = {}",
                    Short(*a),
                    Short(*b),
                    Short(*g)
                )
            }
            Reached::NoCollocationRoot {
                g,
                components,
                representable: false,
            } => write!(
                f,
                "no root at g = {} with d_c = {}: the form cannot pass through the screened \
                 continuum's Γ at q/Λ = 1, 1/2, 1/8 with A > 0 and B > −1",
                Short(*g),
                Short(*components)
            ),
            Reached::NoCollocationRoot { g, components, .. } => write!(
                f,
                "no root at g = {} with d_c = {}, from the default start or from the form fitted \
                 through the screened continuum's Γ at q/Λ = 1, 1/2, 1/8",
                Short(*g),
                Short(*components)
            ),
            Reached::StepSize { h, a, b, g } => {
                write!(
                    f,
                    "step size {h:e} at A = {}, B = {}, g = {}",
                    Short(*a),
                    Short(*b),
                    Short(*g)
                )
            }
            Reached::NoFold { steps, a, b, g } => {
                write!(
                    f,
                    "{steps} steps without a fold, at A = {}, B = {}, g = {}",
                    Short(*a),
                    Short(*b),
                    Short(*g)
                )
            }
            Reached::NoRoot { lo, hi, .. } => {
                write!(
                    f,
                    "no root on the branch between g = {} and g = {}",
                    Short(*lo),
                    Short(*hi)
                )
            }
            Reached::BadStart {
                a0,
                b0,
                residual,
                det,
            } => write!(
                f,
                "start A0 = {}, B0 = {} has residual {residual:?}, det J {}",
                Short(*a0),
                Short(*b0),
                Short(*det)
            ),
            Reached::TooFewPoints { points } => write!(f, "{points} points on the ray"),
            Reached::BlowUp {
                step, dt, limit, ..
            } => write!(
                f,
                "blow-up (an amplitude non-finite or above 1e6) at step {step} with dt = {} \
                 (suggested dt = {:.1e})",
                Short(*dt),
                limit.suggested_dt(*dt)
            ),
            Reached::Optimizer { message } => f.write_str(message),
        }
    }
}
