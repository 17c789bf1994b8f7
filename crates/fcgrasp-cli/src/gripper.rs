//! Gripper limits from the command line and from a gripper file.
//!
//! ```json
//! {"max_aperture": 5, "min_aperture": 0.5, "finger_radius": 0.4}
//! ```
//!
//! Every field is optional (`null` counts as absent); a field left unset does not constrain.
//! Unknown fields are an error naming the field, so that a misspelt limit is not silently
//! ignored. The flags `--max-aperture`, `--min-aperture` and `--finger-radius` override the
//! file's values (with a note on standard error). Both are checked by
//! [`fcgrasp::Gripper::try_new`]: a bad flag is a usage error (exit status 2), a bad file an
//! input error naming the file (exit status 1).

use std::path::Path;

use fcgrasp::{Gripper, GripperError};
use serde_json::Value;

use crate::args::GripperArgs;
use crate::error::{CliError, InputError};
use crate::input::{as_number, describe};
use crate::output::fmt_num;

/// The limits of a gripper file, each `None` when absent.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct GripperLimits {
    pub max_aperture: Option<f64>,
    pub min_aperture: Option<f64>,
    pub finger_radius: Option<f64>,
}

/// The field names of a gripper file, in the order of [`GripperLimits`].
pub const FIELDS: [&str; 3] = ["max_aperture", "min_aperture", "finger_radius"];

impl GripperLimits {
    fn get(&self, k: usize) -> Option<f64> {
        [self.max_aperture, self.min_aperture, self.finger_radius][k]
    }

    fn set(&mut self, k: usize, value: Option<f64>) {
        match k {
            0 => self.max_aperture = value,
            1 => self.min_aperture = value,
            _ => self.finger_radius = value,
        }
    }

    /// The library's gripper, or why it is rejected.
    fn try_gripper(&self) -> Result<Gripper, GripperError> {
        Gripper::try_new(self.max_aperture, self.min_aperture, self.finger_radius)
    }
}

/// Where a value came from, for messages.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Source {
    Flag,
    File,
}

/// Index in [`FIELDS`] of the library's field name (`"max_aperture"`, …).
fn field_index(library_field: &str) -> usize {
    FIELDS.iter().position(|f| *f == library_field).unwrap_or(2)
}

/// How a limit is named: `--max-aperture` for a flag, `"max_aperture"` in a file.
fn name(k: usize, source: Source) -> String {
    match source {
        Source::Flag => format!("--{}", FIELDS[k].replace('_', "-")),
        Source::File => format!("\"{}\"", FIELDS[k]),
    }
}

/// The message of a rejected gripper, with each limit named as where it came from.
fn describe_error(err: &GripperError, source_of: impl Fn(usize) -> Source) -> String {
    match *err {
        GripperError::Invalid { field, value } => {
            let k = field_index(field);
            format!(
                "{} {} must be finite and non-negative",
                name(k, source_of(k)),
                fmt_num(value)
            )
        }
        GripperError::EmptyApertureRange { min, max } => format!(
            "{} {} exceeds {} {} (the aperture range is empty)",
            name(1, source_of(1)),
            fmt_num(min),
            name(0, source_of(0)),
            fmt_num(max)
        ),
        _ => err.to_string(),
    }
}

/// Parses the text of a gripper file.
pub fn parse_gripper_file(text: &str) -> Result<GripperLimits, InputError> {
    let example = "{\"max_aperture\": W, \"min_aperture\": w, \"finger_radius\": r}";
    if text.trim().is_empty() {
        return Err(InputError::Shape(format!(
            "the file is empty (expected a gripper such as {example})"
        )));
    }
    let value: Value = serde_json::from_str(text).map_err(|e| InputError::from_json(&e))?;
    let Value::Object(fields) = &value else {
        return Err(InputError::Shape(format!(
            "expected a JSON object {example}, found {}",
            describe(&value)
        )));
    };
    let mut limits = GripperLimits::default();
    for (key, v) in fields {
        let Some(k) = FIELDS.iter().position(|f| f == key) else {
            return Err(InputError::Shape(format!(
                "unknown field \"{key}\" (a gripper file has {})",
                FIELDS.map(|f| format!("\"{f}\"")).join(", ")
            )));
        };
        let number = match v {
            Value::Null => None,
            other => Some(as_number(other).ok_or_else(|| {
                InputError::Shape(format!(
                    "\"{key}\": expected a number, found {}",
                    describe(other)
                ))
            })?),
        };
        limits.set(k, number);
    }
    Ok(limits)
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
    for (k, field) in FIELDS.iter().enumerate() {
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
    let input_error = |source: InputError| CliError::Input {
        path: path.to_path_buf(),
        source,
    };
    let limits = parse_gripper_file(&text).map_err(input_error)?;
    limits
        .try_gripper()
        .map_err(|e| input_error(InputError::Shape(describe_error(&e, |_| Source::File))))?;
    Ok(limits)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn err(text: &str) -> String {
        parse_gripper_file(text).unwrap_err().to_string()
    }

    #[test]
    fn all_optional_null_is_absent() {
        assert_eq!(parse_gripper_file("{}").unwrap(), GripperLimits::default());
        let limits = parse_gripper_file(
            r#"{"max_aperture": 5, "min_aperture": null, "finger_radius": 0.4}"#,
        )
        .unwrap();
        assert_eq!(
            limits,
            GripperLimits {
                max_aperture: Some(5.0),
                min_aperture: None,
                finger_radius: Some(0.4)
            }
        );
        let g = limits.try_gripper().unwrap();
        assert_eq!(g.max_aperture, Some(5.0));
        assert_eq!(g.finger_radius, 0.4);
    }

    #[test]
    fn file_errors_name_the_field() {
        assert_eq!(
            err(r#"{"max_aperture": 5, "finger": 1}"#),
            "unknown field \"finger\" (a gripper file has \"max_aperture\", \"min_aperture\", \"finger_radius\")"
        );
        assert_eq!(
            err(r#"{"finger_radius": "big"}"#),
            "\"finger_radius\": expected a number, found the string \"big\""
        );
        assert!(err("[5]").starts_with("expected a JSON object {\"max_aperture\""));
        assert!(err(" ").starts_with("the file is empty"));
        assert!(err("{\"max_aperture\": }").starts_with("invalid JSON: "));
        // Beyond f64: infinite, then rejected by the range check.
        let huge = parse_gripper_file(r#"{"max_aperture": 1e999}"#).unwrap();
        assert_eq!(huge.max_aperture, Some(f64::INFINITY));
        let e = huge.try_gripper().unwrap_err();
        assert_eq!(
            describe_error(&e, |_| Source::File),
            "\"max_aperture\" inf must be finite and non-negative"
        );
    }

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
        for (k, f) in FIELDS.iter().enumerate() {
            assert_eq!(field_index(&f.replace('_', "-")), k);
        }
    }
}
