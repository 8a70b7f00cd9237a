//! The `cosine-astar` command-line interface: plan on a map, run a Moving AI scenario.
//!
//! Every bad input is reported on stderr with exit status 2, never a panic.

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

    let args = cli::Cli::parse();
    match cli::run(args) {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("error: {e}");
            ExitCode::from(2)
        }
    }
}

/// The CLI is native only; `wasm-pack test` builds every target of the package for wasm32,
/// so the binary is empty there.
#[cfg(target_arch = "wasm32")]
fn main() {}
