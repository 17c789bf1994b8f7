//! `fcgrasp`: the command-line front end of the fcgrasp library.
//!
//! ```text
//! fcgrasp plan part.json [--friction MU] [--top K] [--kind squeeze|expand|all]
//!                        [--format text|json] [--svg OUT.svg] [--exhaustive] [--threads N]
//!                        [--rank width|epsilon|mu|offset] [--max-aperture W] [--min-aperture w]
//!                        [--finger-radius r] [--gripper FILE.json] [--reachable-only]
//! fcgrasp plan part.obj|.stl|.off|.ply [--friction MU] [--top K] [--kind ...] [--format ...]
//!                        [--svg OUT.svg] [--exhaustive] [--threads N] [--allow-open]
//!                        [--scene OUT.ply]
//! fcgrasp demo [same search options]
//! fcgrasp generate blob|star|comb|regular --edges N [--seed S] [--holes H] -o OUT.json
//! ```
//!
//! Exit status: 0 on success (also when no force-closure grasp exists), 1 for bad input or a
//! failed write, 2 for bad usage.

mod args;
mod commands;
mod demo;
mod error;
mod generate;
mod gripper;
mod report;

use std::process::ExitCode;

use clap::Parser;

fn main() -> ExitCode {
    let cli = args::Cli::parse();
    match commands::run(cli) {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) if e.is_broken_pipe() => ExitCode::SUCCESS,
        Err(e) => {
            commands::stderr_line(&format!("fcgrasp: error: {e}"));
            ExitCode::from(e.exit_code())
        }
    }
}
