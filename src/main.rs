//! The `fvk-sce` binary: parse, run, and map errors onto exit codes (2 bad input, 1 numerical
//! failure).

mod app;
mod cli;

use clap::Parser;

fn main() {
    let cli = cli::Cli::parse();
    if let Err(e) = app::run(cli) {
        eprintln!("error: {e}");
        std::process::exit(e.exit_code());
    }
}
