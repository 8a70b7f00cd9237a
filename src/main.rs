//! The `cosine-astar` command-line interface: plan on a map, run a Moving AI scenario.
//!
//! Every bad input is reported on stderr in one line with exit status 2, never a panic;
//! so is a failure to write the output (a full disk or /dev/full).

#[cfg(not(target_arch = "wasm32"))]
mod cli;

#[cfg(not(target_arch = "wasm32"))]
fn main() -> std::process::ExitCode {
    use clap::Parser;
    use std::process::ExitCode;

    // Die quietly when the reader of stdout goes away (`| head`), as Unix tools do,
    // instead of panicking inside println!.
    #[cfg(unix)]
    // SAFETY: called first thing, before any other thread exists; SIG_DFL is always valid.
    unsafe {
        libc::signal(libc::SIGPIPE, libc::SIG_DFL);
    }

    let args = match cli::Cli::try_parse() {
        Ok(args) => args,
        Err(e) => return cli::clap_failure(&e),
    };
    match cli::run(args) {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => cli::fail(&e.to_string()),
    }
}

/// The CLI is native only; `wasm-pack test` builds every target of the package for wasm32,
/// so the binary is empty there.
#[cfg(target_arch = "wasm32")]
fn main() {}
