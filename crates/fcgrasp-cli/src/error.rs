//! Errors of the command-line tool.
//!
//! Every error names the file it concerns and is printed as one line,
//! `fcgrasp: error: FILE: problem`, followed by exit status 1. Usage errors (unknown options,
//! values that do not parse) are clap's and exit with status 2.

use std::io;
use std::path::PathBuf;

use fcgrasp::planar::PolygonError;
use fcgrasp::spatial::{FaceError, MeshError};
use fcgrasp_io::{GripperFileError, InputError, MeshReadError, PolygonFileError};
use thiserror::Error;

/// Any failure of a command; see [`CliError::exit_code`].
#[derive(Debug, Error)]
pub enum CliError {
    #[error("{}: {}", path.display(), describe_io(source))]
    Read { path: PathBuf, source: io::Error },
    /// Too large, or its first bytes are no JSON text (see [`fcgrasp_io::read_input`]).
    #[error("{}: {source}", path.display())]
    Input { path: PathBuf, source: InputError },
    #[error("{}: not UTF-8 text (invalid byte at offset {offset})", path.display())]
    NotUtf8 { path: PathBuf, offset: usize },
    #[error("{}: {source}", path.display())]
    Polygon {
        path: PathBuf,
        source: PolygonFileError,
    },
    #[error("{}: {source}", path.display())]
    GripperFile {
        path: PathBuf,
        source: GripperFileError,
    },
    /// A mesh file that cannot be read or is not a valid mesh; the message starts with the file
    /// and names the line, vertex, triangle, face or edge. An open mesh gets the flag that
    /// accepts it.
    #[error("{0}{hint}", hint = open_mesh_hint(.0))]
    Mesh(MeshReadError),
    /// The planar faces of a mesh could not be built (friction).
    #[error("{}: {source}", path.display())]
    MeshFaces { path: PathBuf, source: FaceError },
    /// A file whose extension is neither a polygon's nor a mesh's.
    #[error("{}: unknown file type \"{extension}\" (expected .json for a polygon, or .obj, .stl, .off or .ply for a triangle mesh)", path.display())]
    UnknownExtension { path: PathBuf, extension: String },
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
}

impl From<MeshReadError> for CliError {
    /// Mesh read errors; a file that cannot be opened gets the same message as a polygon file.
    fn from(e: MeshReadError) -> CliError {
        match e {
            MeshReadError::Io { path, source } => CliError::Read { path, source },
            e => CliError::Mesh(e),
        }
    }
}

impl CliError {
    /// Exit status: 2 for bad usage, 1 for everything else.
    pub fn exit_code(&self) -> u8 {
        match self {
            CliError::Usage(_) => 2,
            _ => 1,
        }
    }

    /// Whether the error is a closed standard output (e.g. `fcgrasp plan f.json | head -c 0`),
    /// which ends the program quietly (no message: the reader has gone) with exit status 1, the
    /// status of a failed write.
    pub fn is_broken_pipe(&self) -> bool {
        matches!(self, CliError::Stdout(e) if e.kind() == io::ErrorKind::BrokenPipe)
    }
}

/// The flag that accepts an open mesh, after the library's message that the mesh is open.
fn open_mesh_hint(err: &MeshReadError) -> &'static str {
    match err {
        MeshReadError::Invalid {
            source: MeshError::OpenEdge { .. },
            ..
        } => "; use --allow-open to accept it",
        _ => "",
    }
}

fn describe_io(err: &io::Error) -> String {
    match err.kind() {
        io::ErrorKind::NotFound => "no such file".to_string(),
        io::ErrorKind::PermissionDenied => "permission denied".to_string(),
        io::ErrorKind::IsADirectory => "is a directory, not a file".to_string(),
        _ => err.to_string(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn messages_name_the_file_first() {
        let err = CliError::Read {
            path: PathBuf::from("part.json"),
            source: io::Error::from(io::ErrorKind::NotFound),
        };
        assert_eq!(err.to_string(), "part.json: no such file");
        let err = CliError::Polygon {
            path: PathBuf::from("part.json"),
            source: PolygonFileError::Polygon(PolygonError::NonFiniteCoordinate {
                ring: 1,
                vertex: 3,
            }),
        };
        assert_eq!(
            err.to_string(),
            "part.json: ring 1, vertex 3: coordinate is not finite"
        );
    }
}
