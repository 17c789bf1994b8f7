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
//! fcgrasp plan - [--input-format json|obj|stl|off|ply] [options as above]
//! fcgrasp batch INPUTS… [--list FILE] -o OUT.jsonl [options as plan]
//! fcgrasp demo [same search options]
//! fcgrasp generate blob|star|comb|regular --edges N [--seed S] [--holes H] -o OUT.json
//! ```
//!
//! Exit status: 0 on success (also when no force-closure grasp exists), 1 for bad input or a
//! failed write (a closed standard output too, without a message), 2 for bad usage; `batch`
//! exits 1 when any object of the run failed.

mod args;
mod batch;
mod commands;
mod demo;
mod error;
mod generate;
mod report;

use std::process::ExitCode;

use clap::Parser;

fn main() -> ExitCode {
    let cli = args::Cli::parse();
    let (status, message) = outcome(commands::run(cli));
    if let Some(message) = message {
        commands::stderr_line(&message);
    }
    ExitCode::from(status)
}

/// The exit status of a run and the error line to print, if any.
fn outcome(result: Result<(), error::CliError>) -> (u8, Option<String>) {
    match result {
        Ok(()) => (0, None),
        // The output was not all written: a failure, but whoever would read a message has gone.
        Err(e) if e.is_broken_pipe() => (e.exit_code(), None),
        Err(e) => (e.exit_code(), Some(format!("fcgrasp: error: {e}"))),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_closed_standard_output_fails_quietly() {
        let closed = std::io::Error::from(std::io::ErrorKind::BrokenPipe);
        assert_eq!(outcome(Err(error::CliError::Stdout(closed))), (1, None));
        let full = std::io::Error::from(std::io::ErrorKind::StorageFull);
        let (status, message) = outcome(Err(error::CliError::Stdout(full)));
        assert_eq!(status, 1);
        assert!(message
            .unwrap()
            .starts_with("fcgrasp: error: cannot write to standard output"));
        assert_eq!(outcome(Ok(())), (0, None));
    }
}
