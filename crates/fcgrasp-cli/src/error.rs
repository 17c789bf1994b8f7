//! Errors of the command-line tool.
//!
//! Every error names the file it concerns and is printed as one line,
//! `fcgrasp: error: FILE: problem`, followed by exit status 1. Usage errors (unknown options,
//! values that do not parse) are clap's and exit with status 2.

use std::io;
use std::path::PathBuf;

use fcgrasp::planar::PolygonError;
use fcgrasp_io::{describe_io, LoadError};
use thiserror::Error;

/// Any failure of a command; see [`CliError::exit_code`].
#[derive(Debug, Error)]
pub enum CliError {
    /// An input or an option that names a file (the messages are shared with the Python
    /// binding: `fcgrasp_io::LoadError`).
    #[error(transparent)]
    Input(#[from] LoadError),
    /// `fcgrasp generate` made a polygon the library rejects (a bug).
    #[error("{}: generated shape is invalid (a bug in the generator): {source}", path.display())]
    Generated { path: PathBuf, source: PolygonError },
    #[error("{}: cannot write: {}", path.display(), describe_io(source))]
    Write { path: PathBuf, source: io::Error },
    #[error("cannot write to standard output: {0}")]
    Stdout(io::Error),
    /// Arguments that parse but do not fit together (exit status 2, like clap's usage errors).
    #[error("{0}")]
    Usage(String),
    /// `fcgrasp batch`: some objects failed (each has its line in the output); exit status 1.
    #[error("{0}")]
    Batch(String),
}

impl From<fcgrasp_io::MeshReadError> for CliError {
    fn from(e: fcgrasp_io::MeshReadError) -> CliError {
        CliError::Input(e.into())
    }
}

impl CliError {
    /// Exit status: 2 for bad usage, 1 for everything else.
    pub fn exit_code(&self) -> u8 {
        match self {
            CliError::Usage(_) | CliError::Input(LoadError::Option(_)) => 2,
            _ => 1,
        }
    }

    /// Whether the error is a closed standard output (e.g. `fcgrasp plan f.json | head`), which
    /// ends the program quietly rather than with a message.
    pub fn is_broken_pipe(&self) -> bool {
        matches!(self, CliError::Stdout(e) if e.kind() == io::ErrorKind::BrokenPipe)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn messages_name_the_file_first() {
        let err = CliError::Input(LoadError::Read {
            path: PathBuf::from("part.json"),
            source: io::Error::from(io::ErrorKind::NotFound),
        });
        assert_eq!(err.to_string(), "part.json: no such file");
        let err = CliError::Input(LoadError::Polygon {
            path: PathBuf::from("part.json"),
            source: fcgrasp_io::PolygonFileError::Polygon(PolygonError::NonFiniteCoordinate {
                ring: 1,
                vertex: 3,
            }),
        });
        assert_eq!(
            err.to_string(),
            "part.json: ring 1, vertex 3: coordinate is not finite"
        );
    }
}
