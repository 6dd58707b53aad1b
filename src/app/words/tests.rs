use super::*;
use crate::cli::Cli;
use clap::CommandFactory;
use fvk_sce::model::Noise;

#[test]
fn flags_are_spelled_with_dashes() {
    let any = Flags {
        long: Vec::new(),
        any: true,
    };
    assert_eq!(flag_for(Param::BurnIn, &any), "--burn-in");
    assert_eq!(flag_for(Param::QMin, &any), "--q-min");
    assert_eq!(flag_for(Param::G, &any), "--g");
    assert_eq!(flag_for(Param::From, &any), "--from");
    assert_eq!(Param::From.name(), "start");
}

#[test]
fn the_library_says_numbers_and_the_binary_adds_flags_and_advice() {
    let lattice = Flags::of(command(&["lattice"]));
    let e = Error::bad(Param::G, -1, Range::FiniteAtLeast(0.0));
    assert_eq!(
        e.to_string(),
        "invalid g = -1: must be a finite number >= 0"
    );
    assert_eq!(
        words_for(&e, &lattice),
        "invalid --g = -1: must be a finite number >= 0"
    );
    let e = Error::bad(
        Param::BurnIn,
        10,
        Range::Below {
            other: Param::Steps,
            bound: 10,
        },
    );
    assert_eq!(e.to_string(), "invalid burn_in = 10: must be < steps = 10");
    let simulate = Flags::of(command(&["simulate"]));
    assert_eq!(
        words_for(&e, &simulate),
        "invalid --burn-in = 10: must be < --steps = 10"
    );
    let e = Error::not_converged(
        "lattice iteration",
        Reached::Residual {
            value: 0.5,
            sweeps: 2000,
        },
    );
    assert!(!e.to_string().contains("--"));
    assert!(words_for(&e, &lattice).ends_with("; loosen --tol"));
    // `simulate` solves the same lattice SCE but has no --tol: no advice it cannot follow.
    assert!(!words_for(&e, &simulate).contains("--"));
}

#[test]
fn a_flag_another_command_spells_otherwise_is_its_own() {
    let plot_ab = Flags::of(command(&["plot", "ab"]));
    let e = Error::bad(Param::Order, 0, Range::Between { lo: 1, hi: 1000 });
    assert!(
        words_for(&e, &plot_ab).starts_with("invalid --high-order = 0:"),
        "{}",
        words_for(&e, &plot_ab)
    );
    let merge = Flags::of(command(&["merge"]));
    let e = Error::bad(Param::Inputs, "a.json", Range::AllFinished);
    assert!(words_for(&e, &merge).starts_with("invalid input a.json:"));
}

/// Every subcommand of the binary, `plot`'s figures one by one, with its path.
fn commands() -> Vec<(String, clap::Command)> {
    let mut out = Vec::new();
    for c in Cli::command().get_subcommands() {
        if c.has_subcommands() {
            for s in c.get_subcommands() {
                out.push((format!("{} {}", c.get_name(), s.get_name()), s.clone()));
            }
        } else {
            out.push((c.get_name().to_string(), c.clone()));
        }
    }
    out
}

/// The subcommand at `path` (`["plot", "ab"]`).
fn command(path: &[&str]) -> &'static clap::Command {
    let root: &'static clap::Command = Box::leak(Box::new(Cli::command()));
    let mut c = root;
    for p in path {
        c = c.find_subcommand(p).expect("a subcommand");
    }
    c
}

/// Every `--flag` a message names, with the command it is meant for: the running one, or the
/// one a quoted `fvk-sce CMD …` suggestion names.
fn suggested(msg: &str, own: &str) -> Vec<(String, String)> {
    let mut out = Vec::new();
    let mut cmd = own.to_string();
    let words: Vec<&str> = msg.split(|c: char| c.is_whitespace() || c == '`').collect();
    for (i, w) in words.iter().enumerate() {
        if *w == "fvk-sce" {
            if let Some(next) = words.get(i + 1) {
                cmd = next.to_string();
            }
        }
        if let Some(rest) = w.strip_prefix("--") {
            let name: String = rest
                .chars()
                .take_while(|c| c.is_ascii_alphanumeric() || *c == '-')
                .collect();
            if !name.is_empty() {
                out.push((cmd.clone(), format!("--{name}")));
            }
        }
    }
    out
}

/// One of every kind of numerical failure, for every solver that reports it.
fn failures() -> Vec<Error> {
    use fvk_sce::continuum::{screened, screened_two_point};
    let methods = [
        "lattice iteration",
        "screened lattice iteration",
        screened::METHOD,
        screened_two_point::METHOD,
        "shoot-q",
        "shoot-log",
        "Langevin integration",
        "branch continuation",
        "fit",
    ];
    let limits = [
        StepLimit::LinearExplicit {
            limit: 1e-3,
            suggested_dt: 5e-4,
        },
        StepLimit::LinearExact { g: 1e-9 },
        StepLimit::Cubic {
            limit: 1e-5,
            gamma_max: 1e5,
            suggested_dt: 5e-6,
            exp_lm_dt: Some(4e-6),
        },
        StepLimit::Cubic {
            limit: 1e-5,
            gamma_max: 1e5,
            suggested_dt: 5e-6,
            exp_lm_dt: None,
        },
        StepLimit::Stabilised {
            limit: 1e-4,
            gamma_max: 1e5,
            suggested_dt: 5e-5,
            exp_lm_dt: 5e-6,
        },
        StepLimit::Unknown { suggested_dt: 1e-6 },
    ];
    let mut reached = vec![
        Reached::Residual {
            value: 1.5,
            sweeps: 400,
        },
        Reached::Stalled {
            value: 1e-14,
            sweeps: 60,
            best: 6e-15,
            window: 40,
            tol: 1e-16,
            min_tol: 6e-14,
        },
        Reached::RoundingFloor {
            rounding: 4.9,
            limit: 1e-8,
            sweep: 32,
        },
        Reached::Collapsed {
            noise: Noise::Conserved,
            g: 0.0,
            components: 1e6,
            ratio: Some(1e-167),
            rounding: Some(1e-13),
            sweep: 3,
        },
        Reached::NonFinite { sweep: 328 },
        Reached::Bracket {
            lo: 1.0,
            hi: 1.1,
            evals: 100,
            tol: 1e-15,
            min_tol: 1e-12,
        },
        Reached::Precision {
            gamma_at_cutoff: 1.0,
            lo: 1.0,
            hi: 1.0,
            tol: 1e-16,
            min_tol: 1e-14,
        },
        Reached::NoSignChange {
            tried: vec![(1.0, 2.0)],
        },
        Reached::Integrator {
            message: "step size too small".into(),
        },
        Reached::Newton {
            a: 0.1,
            b: -0.2,
            g: 0.0,
            last_step: Some(1e-2),
        },
        Reached::Newton {
            a: 0.1,
            b: -0.2,
            g: 0.0,
            last_step: None,
        },
        Reached::NoCollocationRoot {
            g: 0.0,
            components: 5.0,
            representable: false,
        },
        Reached::NoCollocationRoot {
            g: 0.9,
            components: 1.0,
            representable: true,
        },
        Reached::StepSize {
            h: 1e-12,
            a: 1.0,
            b: 0.0,
            g: 0.5,
        },
        Reached::NoFold {
            steps: 10,
            a: 1.0,
            b: 0.0,
            g: 0.5,
        },
        Reached::NoRoot {
            g: 0.5,
            lo: 0.4,
            hi: 0.6,
        },
        Reached::BadStart {
            a0: 0.0,
            b0: 0.0,
            residual: [1.0, 1.0],
            det: 0.0,
        },
        Reached::TooFewPoints { points: 1 },
        Reached::Optimizer {
            message: "failed".into(),
        },
    ];
    reached.extend(limits.into_iter().map(|limit| Reached::BlowUp {
        step: 10,
        dt: 1e-5,
        integrator: "exp-lm",
        limit,
    }));
    methods
        .iter()
        .flat_map(|m| reached.iter().map(|r| Error::not_converged(m, r.clone())))
        .collect()
}

/// One bad value of every parameter with every kind of range that names another parameter.
fn invalid_inputs() -> Vec<Error> {
    let params = [
        Param::G,
        Param::N,
        Param::Dt,
        Param::Steps,
        Param::BurnIn,
        Param::Runs,
        Param::Tol,
        Param::Order,
        Param::Cutoff,
        Param::QMin,
        Param::Points,
        Param::Friction,
        Param::From,
        Param::To,
        Param::Step,
        Param::Resume,
        Param::Inputs,
        Param::CorrLags,
        Param::Correlations,
        Param::Budget,
        Param::Shard,
        Param::Lags,
        Param::Components,
        Param::Closure,
        Param::Method,
        Param::SeriesOrder,
        Param::FirstRun,
    ];
    let ranges = |p: Param| {
        vec![
            Range::FiniteAtLeast(0.0),
            Range::Below {
                other: Param::Steps,
                bound: 10,
            },
            Range::NotBelow {
                other: Param::From,
                bound: 1.0,
            },
            Range::OpenBelow {
                other: Param::Cutoff,
                bound: 1.0,
            },
            Range::FrictionForm,
            Range::PositiveForLinear,
            Range::Memory {
                need_gib: 500.0,
                have_gib: 8.0,
                max: 3000,
            },
            Range::NotBothZero { other: p },
            Range::SameAutocorr,
            Range::Checkpoint {
                reason: "runs[0].xi: holds 3 modes, config (n = 4, square box) has 40".into(),
            },
        ]
    };
    params
        .iter()
        .flat_map(|&p| ranges(p).into_iter().map(move |r| Error::bad(p, "x", r)))
        .collect()
}

#[test]
fn every_flag_an_error_suggests_exists_on_its_command() {
    let all: Vec<(String, clap::Command)> = commands();
    let flags_of = |name: &str| -> Vec<String> {
        all.iter()
            .find(|(n, _)| n == name)
            .map(|(_, c)| Flags::of(c).long)
            .unwrap_or_else(|| panic!("no command {name}"))
    };
    let errors: Vec<Error> = failures().into_iter().chain(invalid_inputs()).collect();
    let mut checked = 0;
    for (name, cmd) in &all {
        let flags = Flags::of(cmd);
        for e in &errors {
            let msg = words_for(e, &flags);
            for (target, flag) in suggested(&msg, name) {
                assert!(
                    flags_of(&target).contains(&flag),
                    "`{name}` says {flag} (a flag of `{target}`?), which `{target}` lacks: {msg}"
                );
                checked += 1;
            }
        }
    }
    // Something was checked: the advice does name flags where the command has them.
    assert!(checked > 100, "only {checked} flags seen");
}
