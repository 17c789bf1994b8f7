//! The gripper of the command line: `--gripper FILE.json` (the format is
//! [`fcgrasp_io::parse_gripper_file`]'s) overridden by `--max-aperture`, `--min-aperture` and
//! `--finger-radius` (with a note on standard error). Both are checked by
//! [`fcgrasp::Gripper::try_new`]: a bad flag is a usage error (exit status 2), a bad file an
//! input error naming the file (exit status 1). Messages name each limit as it was given.

use std::path::Path;

use fcgrasp::{Gripper, GripperError};
use fcgrasp_io::{
    describe_gripper_error, fmt_num, parse_gripper_file, GripperLimits, GRIPPER_FIELDS,
};

use crate::args::GripperArgs;
use crate::error::CliError;

/// Where a value came from, for messages.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Source {
    Flag,
    File,
}

/// How a limit is named: `--max-aperture` for a flag, `"max_aperture"` in a file.
fn name(k: usize, source: Source) -> String {
    match source {
        Source::Flag => format!("--{}", GRIPPER_FIELDS[k].replace('_', "-")),
        Source::File => format!("\"{}\"", GRIPPER_FIELDS[k]),
    }
}

/// The message of a rejected gripper, with each limit named as where it came from.
fn describe_error(err: &GripperError, source_of: impl Fn(usize) -> Source) -> String {
    describe_gripper_error(err, |k| name(k, source_of(k)))
}

/// The gripper of the command line: the file's limits (if `--gripper` is given) overridden by
/// the flags. Checks the flags first (usage errors), then the file (input errors naming it),
/// then their combination; prints a note for every file value a flag overrides.
pub fn resolve_gripper(args: &GripperArgs) -> Result<Gripper, CliError> {
    let flags = GripperLimits {
        max_aperture: args.max_aperture,
        min_aperture: args.min_aperture,
        finger_radius: args.finger_radius,
    };
    let from_flags = flags
        .try_gripper()
        .map_err(|e| CliError::Usage(describe_error(&e, |_| Source::Flag)))?;
    let Some(path) = &args.gripper_file else {
        return Ok(from_flags);
    };
    let file = load_gripper_file(path)?;
    let mut merged = file;
    for (k, field) in GRIPPER_FIELDS.iter().enumerate() {
        if let Some(value) = flags.get(k) {
            if let Some(old) = file.get(k) {
                crate::commands::note(
                    path,
                    &format!(
                        "{} {} overrides \"{field}\": {} of the file",
                        name(k, Source::Flag),
                        fmt_num(value),
                        fmt_num(old)
                    ),
                );
            }
            merged.set(k, Some(value));
        }
    }
    merged.try_gripper().map_err(|e| {
        let source_of = |k: usize| {
            if flags.get(k).is_some() {
                Source::Flag
            } else {
                Source::File
            }
        };
        let message = describe_error(&e, source_of);
        // Both bounds from the file would have been caught above: one is a flag.
        CliError::Usage(format!("{message}; {} gives the other", path.display()))
    })
}

/// Reads and checks a gripper file on its own.
fn load_gripper_file(path: &Path) -> Result<GripperLimits, CliError> {
    let text = crate::commands::read_text(path)?;
    let input_error = |source| CliError::GripperFile {
        path: path.to_path_buf(),
        source,
    };
    let limits = parse_gripper_file(&text).map_err(input_error)?;
    limits.check().map_err(input_error)?;
    Ok(limits)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn messages_name_the_source_of_each_limit() {
        let e = Gripper::try_new(None, None, Some(-1.0)).unwrap_err();
        assert_eq!(
            describe_error(&e, |_| Source::Flag),
            "--finger-radius -1 must be finite and non-negative"
        );
        let e = Gripper::try_new(Some(1.0), Some(2.0), None).unwrap_err();
        assert_eq!(
            describe_error(&e, |k| if k == 0 { Source::Flag } else { Source::File }),
            "\"min_aperture\" 2 exceeds --max-aperture 1 (the aperture range is empty)"
        );
    }
}
