//! Library errors in the command line's words: flags (`--burn-in`) for parameters, and the
//! advice a user of this binary can act on ("loosen --tol", "try --dt …"). The library's own
//! messages carry the same numbers without either (src/error.rs).

use fvk_sce::error::{Param, Range, Reached, Short};
use fvk_sce::langevin::advice::StepLimit;
use fvk_sce::Error;

/// The flag that sets `p`.
pub fn flag(p: Param) -> String {
    match p {
        // The range form of `ab`: --from/--to/--step (the library says start/stop).
        Param::From => "--from".into(),
        Param::To => "--to".into(),
        _ => format!("--{}", p.name().replace('_', "-")),
    }
}

/// One line for stderr (without the leading "error: ").
pub fn words(e: &Error) -> String {
    match e {
        Error::Invalid {
            param,
            value,
            valid,
        } => format!(
            "invalid {} = {value}: {}",
            flag(*param),
            range(*param, valid)
        ),
        Error::BeyondBranch {
            g,
            g_min,
            g_max,
            end,
            g_end,
        } => format!(
            "invalid {} = {}: beyond the {end} of the physical (A, B) branch at g = {}; \
             valid range {} <= g <= {}",
            flag(Param::G),
            Short(*g),
            Short(*g_end),
            Short(*g_min),
            Short(*g_max)
        ),
        Error::NotConverged {
            method,
            reached:
                Reached::BlowUp {
                    step,
                    dt,
                    integrator,
                    limit,
                },
        } => format!(
            "{method} did not converge: blow-up (an amplitude non-finite or above 1e6) at step \
             {step} with dt = {}; {}",
            Short(*dt),
            blow_up(integrator, limit)
        ),
        Error::NotConverged {
            method,
            reached:
                Reached::Precision {
                    gamma_at_cutoff,
                    lo,
                    hi,
                    tol,
                    min_tol,
                },
        } => format!(
            "{method} did not converge: Gamma(cutoff) = {gamma_at_cutoff:.17e} with the bracket \
             [{lo:.17e}, {hi:.17e}] at tolerance {min_tol:e}; --tol {tol:e} is below what double \
             precision allows; use --tol >= {min_tol:e}"
        ),
        Error::NotConverged { method, reached } => match advice(reached) {
            Some(a) => format!("{method} did not converge: {reached}; {a}"),
            None => format!("{method} did not converge: {reached}"),
        },
        Error::ScenesFailed { .. } => {
            format!("report: {e}; the other scenes were written; see report.md")
        }
        other => other.to_string(),
    }
}

/// The valid range of `param`, with flags where the library names parameters.
fn range(param: Param, valid: &Range) -> String {
    let name = flag(param);
    let bare = name.trim_start_matches('-');
    match valid {
        Range::Memory {
            need_gib,
            have_gib,
            max,
        } => format!(
            "needs {need_gib:.1} GiB, more than 80% of this machine's {have_gib:.1} GiB; \
             use {bare} <= {max}"
        ),
        Range::PositiveForLinear => {
            "must be > 0 with --linear (the linear model has no stationary state at g = 0)".into()
        }
        Range::NonEmpty if param == Param::G => "give at least one coupling".into(),
        Range::NonEmpty if param == Param::Inputs => "give at least one checkpoint".into(),
        Range::FrictionForm => {
            "give --friction ALPHA, or --density RHO with --damping-rate GAMMA".into()
        }
        Range::Finished => "holds an unfinished run: resume it first".into(),
        other => other.describe(bare, &flag),
    }
}

/// After a blow-up: the step limit and what to try, with the flags.
fn blow_up(name: &str, limit: &StepLimit) -> String {
    match *limit {
        StepLimit::LinearExplicit {
            limit,
            suggested_dt,
        } => format!(
            "{name} is stable below 2/max(g|n|^4) = {limit:.2e} here: try --dt \
             {suggested_dt:.1e}, or --integrator exp (exact for any dt)"
        ),
        StepLimit::LinearExact { g } => format!(
            "{name} is exact for the linear model at any dt, so the amplitude itself passed the \
             1e6 guard (g = {} is very small): increase g",
            Short(g)
        ),
        StepLimit::Cubic {
            limit,
            gamma_max,
            suggested_dt,
            exp_lm_dt,
        } => {
            let (bound, tail) = match exp_lm_dt {
                None => ("0.8", String::new()),
                Some(e) => ("0.55", format!(", or --integrator exp-lm --dt {e:.1e}")),
            };
            format!(
                "{name} is stable below about {bound}/max(Gamma_n) = {limit:.1e} here (max \
                 Gamma_n = {gamma_max:.3e}; the cubic term stiffens the drift to ~3.7 max \
                 Gamma_n): try --dt {suggested_dt:.1e}{tail}"
            )
        }
        StepLimit::Stabilised {
            limit,
            gamma_max,
            suggested_dt,
            exp_lm_dt,
        } => format!(
            "{name} takes as many stages as the measured stiffness needs, so this is the cubic \
             term's own limit (blow-ups seen from about {limit:.1e} here, max Gamma_n = \
             {gamma_max:.3e}): try --dt {suggested_dt:.1e}, or --integrator exp-lm --dt \
             {exp_lm_dt:.1e} for S_n within 1 %"
        ),
        StepLimit::Unknown { suggested_dt } => format!("try --dt {suggested_dt:.1e}"),
    }
}

/// What a user of the binary can change after `reached`.
fn advice(reached: &Reached) -> Option<String> {
    Some(match reached {
        Reached::Stalled { tol, min_tol, .. } => {
            format!("--tol {tol:e} is below what rounding allows here; use --tol >= {min_tol:.0e}")
        }
        Reached::Residual { .. } => "raise the sweep cap or loosen --tol".into(),
        Reached::NonFinite { .. } => "use --iteration baseline".into(),
        Reached::RoundingFloor { .. } => "the amplitude collapses for white noise at g = 0 with \
             several components (the SCSA's, as in the continuum); use --g > 0"
            .into(),
        Reached::Bracket { tol, min_tol, .. } => format!(
            "a tolerance of {tol:e} is below what the shooting function resolves; \
             use --tol >= {min_tol:e}"
        ),
        Reached::NoSignChange { .. } => "check g and the cut-off".into(),
        Reached::Integrator { .. } => "loosen --tol".into(),
        Reached::Newton {
            last_step: Some(_), ..
        } => "this is a bug: the fold is a regular root of the augmented system".into(),
        Reached::Newton { .. } => "this is a bug".into(),
        Reached::StepSize { .. } => "this is a bug: the branch is smooth between its folds".into(),
        Reached::NoFold { .. } => "this is a bug: the branch has a fold on each side".into(),
        Reached::NoRoot { g, .. } => {
            format!(
                "this is a bug at g = {}; the nearest fold is given by `fvk-sce fold`",
                Short(*g)
            )
        }
        Reached::BadStart { .. } => {
            "start from the physical root at g = 0 (Branch::solve(0.0))".into()
        }
        Reached::TooFewPoints { .. } => "use a larger --n".into(),
        Reached::Optimizer { .. } => "check the data on the ray".into(),
        _ => return None,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn flags_are_spelled_with_dashes() {
        assert_eq!(flag(Param::BurnIn), "--burn-in");
        assert_eq!(flag(Param::QMin), "--q-min");
        assert_eq!(flag(Param::G), "--g");
        assert_eq!(flag(Param::From), "--from");
        assert_eq!(Param::From.name(), "start");
    }

    #[test]
    fn the_library_says_numbers_and_the_binary_adds_flags_and_advice() {
        let e = Error::bad(Param::G, -1, Range::FiniteAtLeast(0.0));
        assert_eq!(
            e.to_string(),
            "invalid g = -1: must be a finite number >= 0"
        );
        assert_eq!(words(&e), "invalid --g = -1: must be a finite number >= 0");
        let e = Error::bad(
            Param::BurnIn,
            10,
            Range::Below {
                other: Param::Steps,
                bound: 10,
            },
        );
        assert_eq!(e.to_string(), "invalid burn_in = 10: must be < steps = 10");
        assert_eq!(words(&e), "invalid --burn-in = 10: must be < --steps = 10");
        let e = Error::not_converged(
            "lattice iteration",
            Reached::Residual {
                value: 0.5,
                sweeps: 2000,
            },
        );
        assert!(!e.to_string().contains("--"));
        assert!(words(&e).ends_with("; raise the sweep cap or loosen --tol"));
    }
}
