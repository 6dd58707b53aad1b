//! The `fvk-sce` binary: parse, run, and map errors onto exit codes (2 bad input, 1 numerical
//! failure). Every error is one line on stderr.

mod app;
mod cli;

use clap::error::ErrorKind;
use clap::Parser;

/// clap's lexer takes `-1e-3`, `-inf` for flags, not negative numbers. Rewrite such tokens into
/// forms it accepts and that parse to the same f64: Rust's `Display` for f64 never uses an
/// exponent and round-trips exactly; −∞ becomes `-1e999`, which parses back to −∞.
fn normalise_negative_numbers(args: impl Iterator<Item = String>) -> Vec<String> {
    args.map(|t| match t.parse::<f64>() {
        Ok(x) if t.starts_with('-') && x.is_finite() => format!("{x}"),
        Ok(x) if t.starts_with('-') && x.is_infinite() && x < 0.0 => "-1e999".to_string(),
        _ => t,
    })
    .collect()
}

/// clap's error text, without the usage block, on one line.
fn one_line(e: &clap::Error) -> String {
    let text = e.render().to_string();
    let parts: Vec<&str> = text
        .lines()
        .take_while(|l| !l.starts_with("Usage:") && !l.starts_with("For more information"))
        .map(str::trim)
        .filter(|l| !l.is_empty())
        .collect();
    format!("{} (see --help)", parts.join(" "))
}

/// The flags of the (sub)command `args` run (`plot ab`'s, not `plot`'s), so that error messages
/// suggest only flags it has; none when the arguments do not parse.
fn running_command(args: &[String]) -> app::words::Flags {
    use clap::CommandFactory;
    let root = cli::Cli::command();
    let Ok(m) = root.clone().try_get_matches_from(args) else {
        return app::words::Flags::default();
    };
    let (mut cmd, mut m) = (&root, &m);
    while let Some((name, sub)) = m.subcommand() {
        match cmd.find_subcommand(name) {
            Some(c) => (cmd, m) = (c, sub),
            None => break,
        }
    }
    app::words::Flags::of(cmd)
}

fn main() {
    // Rust ignores SIGPIPE, so `fvk-sce … --json | head` would panic in println! once head
    // exits. Restore the default: the process then ends quietly, as a Unix filter should.
    // SAFETY: called first thing, before any thread exists; SIG_DFL is always a valid handler.
    unsafe {
        libc::signal(libc::SIGPIPE, libc::SIG_DFL);
    }
    let args = normalise_negative_numbers(std::env::args());
    app::words::set_command(running_command(&args));
    let cli = match cli::Cli::try_parse_from(args) {
        Ok(cli) => cli,
        Err(e) => match e.kind() {
            ErrorKind::DisplayHelp | ErrorKind::DisplayVersion => e.exit(),
            ErrorKind::DisplayHelpOnMissingArgumentOrSubcommand => {
                eprintln!("error: give a command: ab, fold, series, g, plot, report (see --help)");
                std::process::exit(2);
            }
            _ => {
                eprintln!("{}", one_line(&e));
                std::process::exit(2);
            }
        },
    };
    if let Err(e) = app::run(cli) {
        eprintln!("error: {}", app::words::words(&e));
        std::process::exit(e.exit_code());
    }
}
