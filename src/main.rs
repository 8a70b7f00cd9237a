//! The `cosine-astar` command-line interface: plan on a map, run a Moving AI scenario.
//!
//! Every bad input is reported on stderr with exit status 2, never a panic.

mod cli;

use std::process::ExitCode;

use clap::Parser;

fn main() -> ExitCode {
    let args = cli::Cli::parse();
    match cli::run(args) {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("error: {e}");
            ExitCode::from(2)
        }
    }
}
