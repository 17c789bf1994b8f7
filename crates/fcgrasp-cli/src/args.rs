//! Command-line arguments.

use std::path::PathBuf;

use clap::{Args, Parser, Subcommand, ValueEnum};
use fcgrasp::{KindFilter, PlanOptions, SearchMethod};

/// Two-finger force-closure grasps of polygons: for the best edge pairs, one region on each edge
/// such that any fingertip placement within the two regions holds the object.
#[derive(Debug, Parser)]
#[command(name = "fcgrasp", version)]
pub struct Cli {
    #[command(subcommand)]
    pub command: Command,
}

#[derive(Debug, Subcommand)]
pub enum Command {
    /// Plan grasps of the polygon in a JSON file.
    ///
    /// The file holds {"outer": [[x, y], ...], "holes": [[[x, y], ...], ...], "friction": μ}
    /// ("holes" and "friction" optional; friction may also be
    /// {"outer": [μ per edge], "holes": [[μ per edge], ...]}).
    Plan(PlanArgs),
    /// Plan a built-in non-convex object with a hole, print the table and write demo.svg.
    Demo(DemoArgs),
    /// Write a generated test shape (noisy blob, star, comb, regular polygon) as a polygon file.
    Generate(GenerateArgs),
}

/// Options shared by the commands that plan.
#[derive(Debug, Args)]
pub struct SearchArgs {
    /// Which grasps to report: squeeze (fingers press towards each other), expand (fingers
    /// press apart, e.g. inside a hole) or all.
    #[arg(long, value_enum, default_value_t = KindArg::All)]
    pub kind: KindArg,
    /// Output format on standard output.
    #[arg(long, value_enum, default_value_t = FormatArg::Text)]
    pub format: FormatArg,
    /// Evaluate every edge pair instead of the pruned search (same results, for checking).
    #[arg(long)]
    pub exhaustive: bool,
    /// Number of worker threads (default: one per core). Results do not depend on it.
    #[arg(long, value_name = "N", value_parser = clap::value_parser!(u32).range(1..))]
    pub threads: Option<u32>,
}

impl SearchArgs {
    /// The library's options, reporting the best `top` grasps.
    pub fn plan_options(&self, top: u32) -> PlanOptions {
        PlanOptions {
            top_k: top as usize,
            kinds: match self.kind {
                KindArg::All => KindFilter::All,
                KindArg::Squeeze => KindFilter::Squeeze,
                KindArg::Expand => KindFilter::Expand,
            },
            method: if self.exhaustive {
                SearchMethod::Exhaustive
            } else {
                SearchMethod::Pruned
            },
            ..PlanOptions::default()
        }
    }
}

#[derive(Debug, Args)]
pub struct PlanArgs {
    /// Polygon file (.json).
    pub file: PathBuf,
    /// Friction coefficient μ of every edge, used where the file gives none [default: 0.5].
    #[arg(long, value_name = "MU", value_parser = parse_mu, allow_negative_numbers = true)]
    pub friction: Option<f64>,
    /// Also draw the object and the grasps to this SVG file.
    #[arg(long, value_name = "OUT.svg")]
    pub svg: Option<PathBuf>,
    /// How many grasps to report, best first.
    #[arg(long, value_name = "K", default_value_t = 10, value_parser = clap::value_parser!(u32).range(1..))]
    pub top: u32,
    #[command(flatten)]
    pub search: SearchArgs,
}

#[derive(Debug, Args)]
pub struct DemoArgs {
    /// Where to write the picture.
    #[arg(long, value_name = "OUT.svg", default_value = "demo.svg")]
    pub svg: PathBuf,
    /// How many grasps to report, best first.
    #[arg(long, value_name = "K", default_value_t = 6, value_parser = clap::value_parser!(u32).range(1..))]
    pub top: u32,
    #[command(flatten)]
    pub search: SearchArgs,
}

#[derive(Debug, Args)]
pub struct GenerateArgs {
    /// Shape family: blob (noisy scanned-looking contour, optionally with holes), star (long
    /// thin spikes), comb (many parallel teeth) or regular (regular polygon).
    #[arg(value_enum)]
    pub kind: ShapeKind,
    /// Edges of the outer ring (star: even; comb: a multiple of 4).
    #[arg(long, value_name = "N")]
    pub edges: usize,
    /// Seed of the random families (blob); the same seed gives the same file.
    #[arg(long, value_name = "S", default_value_t = 0)]
    pub seed: u64,
    /// Number of holes (blob only).
    #[arg(long, value_name = "H", default_value_t = 0)]
    pub holes: usize,
    /// Edges of each hole (blob only).
    #[arg(long, value_name = "M", default_value_t = 16)]
    pub hole_edges: usize,
    /// Friction coefficient to write into the file [default: none, so `plan --friction` applies].
    #[arg(long, value_name = "MU", value_parser = parse_mu, allow_negative_numbers = true)]
    pub friction: Option<f64>,
    /// Output file, or - for standard output.
    #[arg(short = 'o', long = "output", value_name = "OUT.json")]
    pub output: PathBuf,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum ShapeKind {
    Blob,
    Star,
    Comb,
    Regular,
}

impl ShapeKind {
    pub fn name(self) -> &'static str {
        match self {
            ShapeKind::Blob => "blob",
            ShapeKind::Star => "star",
            ShapeKind::Comb => "comb",
            ShapeKind::Regular => "regular",
        }
    }
}

#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum KindArg {
    All,
    Squeeze,
    Expand,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum FormatArg {
    Text,
    Json,
}

/// Default friction coefficient where neither the file nor `--friction` gives one.
pub const DEFAULT_MU: f64 = 0.5;

fn parse_mu(s: &str) -> Result<f64, String> {
    let mu: f64 = s
        .trim()
        .parse()
        .map_err(|_| format!("{s:?} is not a number"))?;
    if mu.is_finite() && mu >= 0.0 {
        Ok(mu)
    } else {
        Err(format!(
            "the friction coefficient must be finite and non-negative, got {s}"
        ))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use clap::CommandFactory;

    #[test]
    fn clap_definition_is_consistent() {
        Cli::command().debug_assert();
    }

    #[test]
    fn friction_values() {
        assert_eq!(parse_mu("0.3"), Ok(0.3));
        assert_eq!(parse_mu("0"), Ok(0.0));
        assert!(parse_mu("-0.1").is_err());
        assert!(parse_mu("inf").is_err());
        assert!(parse_mu("NaN").is_err());
        assert!(parse_mu("abc").is_err());
    }

    #[test]
    fn options_map_to_the_library() {
        let cli = Cli::try_parse_from([
            "fcgrasp",
            "plan",
            "f.json",
            "--top",
            "3",
            "--kind",
            "expand",
            "--exhaustive",
        ])
        .unwrap();
        let Command::Plan(args) = cli.command else {
            panic!("plan expected")
        };
        let opts = args.search.plan_options(args.top);
        assert_eq!(opts.top_k, 3);
        assert_eq!(opts.kinds, KindFilter::Expand);
        assert_eq!(opts.method, SearchMethod::Exhaustive);
        assert!(Cli::try_parse_from(["fcgrasp", "plan", "f.json", "--top", "0"]).is_err());
        assert!(Cli::try_parse_from(["fcgrasp", "plan", "f.json", "--threads", "0"]).is_err());
    }
}
