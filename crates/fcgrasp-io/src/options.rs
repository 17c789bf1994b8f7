//! The options of a plan as a person gives them, shared by every front end (the command line,
//! its batch runs, the Python binding) so that each checks them the same way and words its
//! errors the same: [`OptionValues::resolve`] turns them into the library's validated
//! [`PlanOptions`] (with [`fcgrasp::Gripper::try_new`], [`fcgrasp::Torsion::try_new`] and the
//! friction range) and the [`InputOptions`] of the reader. Messages name the options as the
//! command line spells them (`--max-aperture 3 exceeds …`); a binding's keyword is the flag's
//! name with underscores.

use std::num::NonZeroUsize;
use std::path::{Path, PathBuf};

use fcgrasp::{Gripper, GripperError, KindFilter, PlanOptions, Ranking, SearchMethod, Torsion};

use crate::part::{read_text, InputOptions, LoadError};
use crate::{describe_gripper_error, fmt_num, parse_gripper_file, GripperLimits, GRIPPER_FIELDS};

/// The kinds of grasps a plan may report, by name (`--kind`).
pub const KIND_NAMES: [(&str, KindFilter); 3] = [
    ("all", KindFilter::All),
    ("squeeze", KindFilter::Squeeze),
    ("expand", KindFilter::Expand),
];

/// The orders of a plan, by name (`--rank`).
pub const RANK_NAMES: [(&str, Ranking); 4] = [
    ("width", Ranking::Width),
    ("epsilon", Ranking::Epsilon),
    ("mu", Ranking::MuRequired),
    ("offset", Ranking::AxisOffset),
];

/// The value of `table` named `name`, or a message naming the option and the choices.
pub fn parse_choice<T: Copy>(option: &str, name: &str, table: &[(&str, T)]) -> Result<T, String> {
    table
        .iter()
        .find(|(n, _)| *n == name)
        .map(|&(_, v)| v)
        .ok_or_else(|| {
            let names: Vec<&str> = table.iter().map(|(n, _)| *n).collect();
            format!(
                "invalid value {name:?} for --{option} (expected one of: {})",
                names.join(", ")
            )
        })
}

/// A friction coefficient as given (`text` as the user wrote it): finite, ≥ 0 and at most
/// [`fcgrasp::MAX_FRICTION`].
pub fn check_friction(mu: f64, text: &str) -> Result<f64, String> {
    if !(mu.is_finite() && mu >= 0.0) {
        Err(format!(
            "friction coefficient {text} must be finite and non-negative"
        ))
    } else if mu > fcgrasp::MAX_FRICTION {
        Err(format!(
            "friction coefficient {text} is out of the supported range (μ ≤ 1e6)"
        ))
    } else {
        Ok(mu)
    }
}

/// The smallest region width reported, as given: finite and ≥ 0.
pub fn check_min_width(width: f64, text: &str) -> Result<f64, String> {
    if width.is_finite() && width >= 0.0 {
        Ok(width)
    } else {
        Err(format!(
            "--min-width {text} must be finite and non-negative"
        ))
    }
}

/// The soft fingers' torsional friction κ, `None` for the default.
pub fn check_torsion(kappa: Option<f64>) -> Result<Torsion, String> {
    match kappa {
        None => Ok(Torsion::DEFAULT),
        Some(kappa) => Torsion::try_new(kappa)
            .map_err(|_| format!("--torsion {kappa} must be finite and non-negative")),
    }
}

/// The options of a plan by the command line's names, unchecked. [`OptionValues::default`] is
/// `fcgrasp plan FILE` without options.
#[derive(Clone, Debug, PartialEq)]
pub struct OptionValues {
    /// `--friction`: where the file gives none.
    pub friction: Option<f64>,
    /// `--top`, at least 1.
    pub top: i64,
    pub kind: KindFilter,
    pub rank: Ranking,
    pub exhaustive: bool,
    /// `--threads`, at least 1; `None`: rayon's current pool.
    pub threads: Option<i64>,
    /// `--max-aperture`, `--min-aperture`, `--finger-radius`.
    pub gripper: GripperLimits,
    /// `--gripper FILE.json`, whose limits the flags override.
    pub gripper_file: Option<PathBuf>,
    pub reachable_only: bool,
    pub min_width: Option<f64>,
    /// Meshes only.
    pub allow_open: bool,
    /// Meshes only.
    pub torsion: Option<f64>,
}

impl Default for OptionValues {
    fn default() -> Self {
        OptionValues {
            friction: None,
            top: 10,
            kind: KindFilter::All,
            rank: Ranking::Width,
            exhaustive: false,
            threads: None,
            gripper: GripperLimits::default(),
            gripper_file: None,
            reachable_only: false,
            min_width: None,
            allow_open: false,
            torsion: None,
        }
    }
}

/// Checked options: the library's and the reader's, and notes for the user (`(file, sentence)`,
/// e.g. a flag that overrides a value of the gripper file).
#[derive(Clone, Debug, PartialEq)]
pub struct Resolved {
    pub plan: PlanOptions,
    pub input: InputOptions,
    pub notes: Vec<(PathBuf, String)>,
}

impl OptionValues {
    /// Checks every option (bad values are [`LoadError::Option`], a bad gripper file names the
    /// file) and builds the library's options.
    pub fn resolve(&self) -> Result<Resolved, LoadError> {
        let option = |m: String| LoadError::Option(m);
        if let Some(mu) = self.friction {
            check_friction(mu, &fmt_num(mu)).map_err(option)?;
        }
        if let Some(w) = self.min_width {
            check_min_width(w, &fmt_num(w)).map_err(option)?;
        }
        let at_least_one = |name: &str, n: i64| {
            usize::try_from(n)
                .ok()
                .and_then(NonZeroUsize::new)
                .ok_or_else(|| option(format!("--{name} {n} must be at least 1")))
        };
        let top_k = at_least_one("top", self.top)?.get();
        let threads = match self.threads {
            None => None,
            Some(n) => Some(at_least_one("threads", n)?),
        };
        let torsion = check_torsion(self.torsion).map_err(option)?;
        let mut notes = Vec::new();
        let gripper = resolve_gripper(&self.gripper, self.gripper_file.as_deref(), &mut notes)?;
        let plan = PlanOptions {
            top_k,
            kinds: self.kind,
            method: if self.exhaustive {
                SearchMethod::Exhaustive
            } else {
                SearchMethod::Pruned
            },
            rank: self.rank,
            gripper,
            reachable_only: self.reachable_only,
            torsion,
            threads,
            min_width: self.min_width,
        };
        let input = InputOptions {
            friction: self.friction,
            allow_open: self.allow_open,
        };
        Ok(Resolved { plan, input, notes })
    }
}

/// Where a gripper limit came from, for messages.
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

/// The gripper of the flags' limits and, if given, a gripper file's (the format is
/// [`parse_gripper_file`]'s), the flags overriding the file. Checks the flags first (option
/// errors), then the file (input errors naming it), then their combination; adds a note for
/// every file value a flag overrides.
pub fn resolve_gripper(
    flags: &GripperLimits,
    file: Option<&Path>,
    notes: &mut Vec<(PathBuf, String)>,
) -> Result<Gripper, LoadError> {
    let from_flags = flags
        .try_gripper()
        .map_err(|e| LoadError::Option(describe_error(&e, |_| Source::Flag)))?;
    let Some(path) = file else {
        return Ok(from_flags);
    };
    let file = load_gripper_file(path)?;
    let mut merged = file;
    for (k, field) in GRIPPER_FIELDS.iter().enumerate() {
        if let Some(value) = flags.get(k) {
            if let Some(old) = file.get(k) {
                notes.push((
                    path.to_path_buf(),
                    format!(
                        "{} {} overrides \"{field}\": {} of the file",
                        name(k, Source::Flag),
                        fmt_num(value),
                        fmt_num(old)
                    ),
                ));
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
        LoadError::Option(format!("{message}; {} gives the other", path.display()))
    })
}

/// Reads and checks a gripper file on its own.
fn load_gripper_file(path: &Path) -> Result<GripperLimits, LoadError> {
    let text = read_text(path)?;
    let input_error = |source| LoadError::GripperFile {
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

    #[test]
    fn friction_range() {
        assert_eq!(check_friction(1e6, "1e6"), Ok(1e6));
        assert!(check_friction(f64::NAN, "NaN").is_err());
        assert!(check_friction(1e7, "1e7")
            .unwrap_err()
            .contains("supported range"));
    }

    #[test]
    fn values_resolve_to_the_library_options() {
        let values = OptionValues {
            top: 3,
            kind: KindFilter::Expand,
            exhaustive: true,
            threads: Some(2),
            torsion: Some(0.3),
            ..OptionValues::default()
        };
        let r = values.resolve().unwrap();
        assert_eq!(r.plan.top_k, 3);
        assert_eq!(r.plan.method, SearchMethod::Exhaustive);
        assert_eq!(r.plan.threads, NonZeroUsize::new(2));
        assert_eq!(r.plan.torsion.get(), 0.3);
        let err = |v: OptionValues| v.resolve().unwrap_err().to_string();
        assert_eq!(
            err(OptionValues {
                friction: Some(-0.5),
                ..OptionValues::default()
            }),
            "friction coefficient -0.5 must be finite and non-negative"
        );
        assert_eq!(
            err(OptionValues {
                torsion: Some(-1.0),
                ..OptionValues::default()
            }),
            "--torsion -1 must be finite and non-negative"
        );
        assert_eq!(
            parse_choice("rank", "best", &RANK_NAMES).unwrap_err(),
            "invalid value \"best\" for --rank (expected one of: width, epsilon, mu, offset)"
        );
        assert_eq!(
            parse_choice("kind", "expand", &KIND_NAMES),
            Ok(KindFilter::Expand)
        );
    }
}
