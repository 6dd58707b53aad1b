//! Library errors in the command line's words: flags (`--burn-in`) for parameters, and the
//! advice a user of this binary can act on ("loosen --tol", "try --dt …"). The library's own
//! messages carry the same numbers without either (src/error.rs). Advice names only flags the
//! running command has ([`Flags`], set once by main from the parsed command line), so the same
//! solver failure is worded for `lattice` with `--tol` and for `simulate` without it.

use fvk_sce::error::{Param, Range, Reached, Short};
use fvk_sce::langevin::advice::StepLimit;
use fvk_sce::Error;
use std::sync::OnceLock;

/// The long flags of one command (`--tol`, …): what its error messages may suggest.
#[derive(Debug, Clone, Default)]
pub struct Flags {
    long: Vec<String>,
    /// No command known (unit tests of the wording): every flag is taken to exist.
    any: bool,
}

impl Flags {
    /// The flags of `cmd` (a clap subcommand).
    pub fn of(cmd: &clap::Command) -> Self {
        Flags {
            long: cmd
                .get_arguments()
                .filter_map(|a| a.get_long().map(|l| format!("--{l}")))
                .collect(),
            any: false,
        }
    }

    /// Whether the command has `flag` (spelled with its dashes).
    pub fn has(&self, flag: &str) -> bool {
        self.any || self.long.iter().any(|l| l == flag)
    }
}

static COMMAND: OnceLock<Flags> = OnceLock::new();

/// Set the running command's flags (once, before any error is worded).
pub fn set_command(flags: Flags) {
    let _ = COMMAND.set(flags);
}

fn current() -> &'static Flags {
    static ANY: Flags = Flags {
        long: Vec::new(),
        any: true,
    };
    COMMAND.get().unwrap_or(&ANY)
}

/// The flag that sets `p` on a command with `flags`: `--name`, or where the command spells it
/// otherwise its own flag (`plot ab --high-order`), or the plain word for a positional one
/// (`merge`'s input files).
pub fn flag_for(p: Param, flags: &Flags) -> String {
    let plain = match p {
        // The range form of `ab`: --from/--to/--step (the library says start/stop).
        Param::From => "--from".to_string(),
        Param::To => "--to".to_string(),
        _ => format!("--{}", p.name().replace('_', "-")),
    };
    if flags.has(&plain) {
        return plain;
    }
    match p {
        Param::Order if flags.has("--high-order") => "--high-order".into(),
        Param::Inputs => "input".into(),
        Param::Resume => "checkpoint".into(),
        Param::Correlations => "input".into(),
        _ => p.name().to_string(),
    }
}

/// One line for stderr (without the leading "error: "), for the running command.
pub fn words(e: &Error) -> String {
    words_for(e, current())
}

/// [`words`] for a command with `flags`.
pub fn words_for(e: &Error, flags: &Flags) -> String {
    let fl = |p: Param| flag_for(p, flags);
    match e {
        Error::Invalid {
            param,
            value,
            valid,
        } => {
            let name = fl(*param);
            let valid = range(*param, valid, flags);
            // A positional argument (merge's files) is named by what it is, not as a flag.
            let positional = matches!(param, Param::Inputs | Param::Resume | Param::Correlations);
            if positional && !name.starts_with("--") {
                format!("invalid {name} {value}: {valid}")
            } else {
                format!("invalid {name} = {value}: {valid}")
            }
        }
        Error::BeyondBranch {
            g,
            g_min,
            g_max,
            end,
            g_end,
        } => format!(
            "invalid {} = {}: beyond the {end} of the physical (A, B) branch at g = {}; \
             valid range {} <= g <= {}",
            fl(Param::G),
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
        } => {
            let tail = blow_up(integrator, limit, flags);
            format!(
                "{method} did not converge: blow-up (an amplitude non-finite or above 1e6) at \
                 step {step} with dt = {}{}{tail}",
                Short(*dt),
                if tail.is_empty() { "" } else { "; " }
            )
        }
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
        } if flags.has("--tol") => format!(
            "{method} did not converge: Gamma(cutoff) = {gamma_at_cutoff:.17e} with the bracket \
             [{lo:.17e}, {hi:.17e}] at tolerance {min_tol:e}; --tol {tol:e} is below what double \
             precision allows; use --tol >= {min_tol:e}"
        ),
        Error::NotConverged { method, reached } => match advice(method, reached, flags) {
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
fn range(param: Param, valid: &Range, flags: &Flags) -> String {
    let name = flag_for(param, flags);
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
        Range::PositiveForLinear if flags.has("--linear") => {
            "must be > 0 with --linear (the linear model has no stationary state at g = 0)".into()
        }
        Range::NonEmpty if param == Param::G => "give at least one coupling".into(),
        Range::NonEmpty if param == Param::Inputs => "give at least one checkpoint".into(),
        Range::FrictionForm => format!(
            "give {} ALPHA, or {} RHO with {} GAMMA",
            flag_for(Param::Friction, flags),
            flag_for(Param::Density, flags),
            flag_for(Param::DampingRate, flags)
        ),
        Range::Finished => "holds an unfinished run: resume it first".into(),
        Range::Measured if param == Param::Correlations => {
            "has no time correlations: they were not measured in this run".into()
        }
        Range::KeepsReport { scenes, why } if flags.has("--only") && flags.has("--out") => {
            format!(
                "would leave out {scenes}, the other scenes of the report already in --out, \
                 and {why}: run without --only (cached simulations are reused) or give another \
                 --out"
            )
        }
        other => other.describe(bare, &|p| flag_for(p, flags)),
    }
}

/// After a blow-up: the step limit and what to try, with the flags the command has (`sample`
/// sets its step with --step, `simulate` with --dt and --integrator).
fn blow_up(name: &str, limit: &StepLimit, flags: &Flags) -> String {
    if !flags.has("--dt") {
        return if flags.has("--step") {
            format!("{name}: try a smaller --step")
        } else {
            String::new()
        };
    }
    let integrator = |tail: &str| {
        if flags.has("--integrator") {
            tail.to_string()
        } else {
            String::new()
        }
    };
    match *limit {
        StepLimit::LinearExplicit {
            limit,
            suggested_dt,
        } => format!(
            "{name} is stable below 2/max(g|n|^4) = {limit:.2e} here: try --dt \
             {suggested_dt:.1e}{}",
            integrator(", or --integrator exp (exact for any dt)")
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
                Some(e) => (
                    "0.55",
                    integrator(&format!(", or --integrator exp-lm --dt {e:.1e}")),
                ),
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
             {gamma_max:.3e}): try --dt {suggested_dt:.1e}{}",
            integrator(&format!(
                ", or --integrator exp-lm --dt {exp_lm_dt:.1e} for S_n within 1 %"
            ))
        ),
        StepLimit::Unknown { suggested_dt } => format!("try --dt {suggested_dt:.1e}"),
    }
}

/// `what` with each flag of `needs` that the command lacks: `None` (the advice is not for it).
fn needs(flags: &Flags, need: &[&str], what: String) -> Option<String> {
    need.iter().all(|f| flags.has(f)).then_some(what)
}

/// What a user of the binary can change after `reached` of `method`, in flags the command has.
fn advice(method: &str, reached: &Reached, flags: &Flags) -> Option<String> {
    use fvk_sce::continuum::{screened, screened_two_point};
    let screened_continuum = method == screened::METHOD;
    match reached {
        Reached::Stalled { tol, min_tol, .. } => needs(
            flags,
            &["--tol"],
            format!("--tol {tol:e} is below what rounding allows here; use --tol >= {min_tol:.0e}"),
        ),
        Reached::Residual { .. } | Reached::NonFinite { .. } if screened_continuum => {
            Some(match (flags.has("--g"), flags.has("--components")) {
                (true, true) => "at g = 0 the screened amplitude collapses as d_c grows and the \
                     iteration does not converge; use --g > 0 or fewer --components"
                    .into(),
                _ => "at g = 0 the screened amplitude collapses as d_c grows and the iteration \
                     does not converge"
                    .into(),
            })
        }
        Reached::Residual { .. } => needs(flags, &["--tol"], "loosen --tol".into()),
        Reached::NonFinite { .. } => {
            needs(flags, &["--iteration"], "use --iteration baseline".into())
        }
        Reached::RoundingFloor { .. } => needs(flags, &["--g"], "use a larger --g".into()),
        Reached::Collapsed { .. } => Some(match (flags.has("--g"), flags.has("--components")) {
            (true, true) => "the screened amplitude collapses at small g with many components; \
                 use a larger --g or fewer --components"
                .into(),
            _ => "the screened amplitude collapses at small g with many components".into(),
        }),
        Reached::Bracket { tol, min_tol, .. } => needs(
            flags,
            &["--tol"],
            format!(
                "a tolerance of {tol:e} is below what the shooting function resolves; \
                 use --tol >= {min_tol:e}"
            ),
        ),
        Reached::Precision { min_tol, .. } => Some(format!(
            "the shooting needs a tolerance >= {min_tol:e} here"
        )),
        Reached::NoSignChange { .. } => Some("check g and the cut-off".into()),
        Reached::Integrator { .. } => needs(flags, &["--tol"], "loosen --tol".into()),
        Reached::NoCollocationRoot { g, components, .. } => Some(format!(
            "the screened continuum's own Γ there: fvk-sce continuum --closure screened --g {} \
             --components {}",
            Short(*g),
            Short(*components)
        )),
        Reached::Newton { .. } if method == screened_two_point::METHOD => {
            Some("the two-point form has no root near this start".into())
        }
        Reached::Newton {
            last_step: Some(_), ..
        } => Some("this is a bug: the fold is a regular root of the augmented system".into()),
        Reached::Newton { .. } => Some("this is a bug".into()),
        Reached::StepSize { .. } => {
            Some("this is a bug: the branch is smooth between its folds".into())
        }
        Reached::NoFold { .. } => Some("this is a bug: the branch has a fold on each side".into()),
        Reached::NoRoot { g, .. } => Some(format!(
            "this is a bug at g = {}; the nearest fold is given by `fvk-sce fold`",
            Short(*g)
        )),
        Reached::BadStart { .. } => Some("this is a bug: the branch's start at g = 0".into()),
        Reached::TooFewPoints { .. } => needs(flags, &["--n"], "use a larger --n".into()),
        Reached::Optimizer { .. } => Some("check the data on the ray".into()),
        _ => None,
    }
}

#[cfg(test)]
mod tests;
