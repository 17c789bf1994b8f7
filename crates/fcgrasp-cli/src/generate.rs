//! `fcgrasp generate`: polygon files from the library's shape generators
//! ([`fcgrasp::planar::shapes`]), e.g. for benchmarks and stress tests.
//!
//! The file is in the input format of `fcgrasp plan` (see [`fcgrasp_io::parse_polygon`]) with one extra
//! top-level field, `"generator"`, recording the arguments; `plan` ignores it. Coordinates are
//! written in shortest round-trip form, so reading the file back gives bit-identical values.

use std::fs::File;
use std::io::{BufWriter, Write};

use fcgrasp::planar::shapes::{comb, regular_polygon, star, NoisyBlob, Shape};
use fcgrasp::DVec2;
use serde::Serialize;

use crate::args::{GenerateArgs, ShapeKind};
use crate::error::CliError;

/// Inner radius of generated stars (outer radius 1).
const STAR_INNER: f64 = 0.4;

#[derive(Debug, Serialize)]
struct GeneratorInfo {
    kind: &'static str,
    edges: usize,
    seed: u64,
    holes: usize,
    hole_edges: usize,
}

#[derive(Debug, Serialize)]
struct ShapeFile {
    generator: GeneratorInfo,
    outer: Vec<[f64; 2]>,
    holes: Vec<Vec<[f64; 2]>>,
    #[serde(skip_serializing_if = "Option::is_none")]
    friction: Option<f64>,
}

/// The most edges a generated file may have, holes included (a file of about 400 MB).
pub const MAX_EDGES: usize = 10_000_000;

/// The most holes of a generated blob.
pub const MAX_HOLES: usize = 100_000;

fn usage(message: String) -> CliError {
    CliError::Usage(message)
}

/// The shape the arguments describe, or a usage error saying which argument does not fit.
pub fn shape(args: &GenerateArgs) -> Result<Shape, CliError> {
    let n = args.edges;
    let kind = args.kind.name();
    if n > MAX_EDGES {
        return Err(usage(format!(
            "generate {kind}: --edges {n}: at most {MAX_EDGES} edges"
        )));
    }
    if args.holes > MAX_HOLES {
        return Err(usage(format!(
            "generate {kind}: --holes {}: at most {MAX_HOLES} holes",
            args.holes
        )));
    }
    let hole_edges = args.holes.saturating_mul(args.hole_edges);
    if args.holes > 0 && n.saturating_add(hole_edges) > MAX_EDGES {
        return Err(usage(format!(
            "generate {kind}: --edges {n} with --holes {} of --hole-edges {}: at most {MAX_EDGES} edges in all",
            args.holes, args.hole_edges
        )));
    }
    if args.holes > 0 && args.kind != ShapeKind::Blob {
        return Err(usage(format!(
            "generate {kind}: --holes is only supported for blob"
        )));
    }
    let generated = match args.kind {
        ShapeKind::Blob => {
            if n < 3 {
                return Err(usage(format!(
                    "generate blob: --edges {n}: at least 3 edges are needed"
                )));
            }
            if args.holes > 0 && args.hole_edges < 3 {
                return Err(usage(format!(
                    "generate blob: --hole-edges {}: at least 3 edges per hole are needed",
                    args.hole_edges
                )));
            }
            NoisyBlob::new(n, args.seed)
                .with_holes(args.holes, args.hole_edges)
                .generate()
        }
        ShapeKind::Star => {
            if n < 4 || n % 2 != 0 {
                return Err(usage(format!(
                    "generate star: --edges {n}: a star has 2 edges per spike and at least 2 spikes (an even number ≥ 4)"
                )));
            }
            star(n / 2, STAR_INNER, 1.0)
        }
        ShapeKind::Comb => {
            if n < 4 || n % 4 != 0 {
                return Err(usage(format!(
                    "generate comb: --edges {n}: a comb has 4 edges per tooth (a multiple of 4, at least 4)"
                )));
            }
            comb(n / 4)
        }
        ShapeKind::Regular => {
            if n < 3 {
                return Err(usage(format!(
                    "generate regular: --edges {n}: at least 3 edges are needed"
                )));
            }
            regular_polygon(n, 1.0)
        }
    };
    generated.ok_or_else(|| {
        usage(format!(
            "generate {kind}: the generator rejected these arguments"
        ))
    })
}

fn xy(p: &DVec2) -> [f64; 2] {
    [p.x, p.y]
}

/// Runs `fcgrasp generate`.
pub fn run_generate(args: &GenerateArgs) -> Result<(), CliError> {
    let shape = shape(args)?;
    // The generators promise valid polygons; check, rather than write a file `plan` rejects.
    shape
        .to_polygon(args.friction.unwrap_or(0.5))
        .map_err(|source| CliError::Generated {
            path: args.output.clone(),
            source,
        })?;
    let doc = ShapeFile {
        generator: GeneratorInfo {
            kind: args.kind.name(),
            edges: args.edges,
            seed: args.seed,
            holes: args.holes,
            hole_edges: if args.holes > 0 { args.hole_edges } else { 0 },
        },
        outer: shape.outer.iter().map(xy).collect(),
        holes: shape
            .holes
            .iter()
            .map(|h| h.iter().map(xy).collect())
            .collect(),
        friction: args.friction,
    };
    let to_stdout = args.output.as_os_str() == "-";
    let write = |w: &mut dyn Write| -> std::io::Result<()> {
        serde_json::to_writer(&mut *w, &doc).map_err(std::io::Error::from)?;
        w.write_all(b"\n")?;
        w.flush()
    };
    if to_stdout {
        let mut out = std::io::stdout().lock();
        write(&mut out).map_err(CliError::Stdout)?;
    } else {
        let write_error = |source| CliError::Write {
            path: args.output.clone(),
            source,
        };
        let mut file = BufWriter::new(File::create(&args.output).map_err(write_error)?);
        write(&mut file).map_err(write_error)?;
        crate::commands::stdout_text(&format!(
            "wrote {}: {} with {} edges{}\n",
            args.output.display(),
            args.kind.name(),
            shape.edge_count(),
            match shape.holes.len() {
                0 => String::new(),
                1 => " (1 hole)".to_string(),
                h => format!(" ({h} holes)"),
            }
        ))?;
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use clap::Parser;

    use crate::args::{Cli, Command};
    use fcgrasp_io::parse_polygon;

    fn args(cmd: &[&str]) -> GenerateArgs {
        let mut all = vec!["fcgrasp", "generate"];
        all.extend_from_slice(cmd);
        match Cli::try_parse_from(all).unwrap().command {
            Command::Generate(a) => a,
            other => panic!("generate expected, got {other:?}"),
        }
    }

    #[test]
    fn edge_counts_match_the_request() {
        for (kind, n) in [("blob", 50), ("star", 40), ("comb", 40), ("regular", 7)] {
            let s = shape(&args(&[kind, "--edges", &n.to_string(), "-o", "x.json"])).unwrap();
            assert_eq!(s.outer.len(), n, "{kind}");
            assert!(s.holes.is_empty());
        }
        let s = shape(&args(&[
            "blob",
            "--edges",
            "60",
            "--holes",
            "3",
            "--hole-edges",
            "5",
            "-o",
            "x",
        ]))
        .unwrap();
        assert_eq!(s.holes.len(), 3);
        assert!(s.holes.iter().all(|h| h.len() == 5));
    }

    #[test]
    fn bad_combinations_are_usage_errors() {
        for cmd in [
            &["star", "--edges", "7", "-o", "x"][..],
            &["comb", "--edges", "10", "-o", "x"],
            &["regular", "--edges", "2", "-o", "x"],
            &["blob", "--edges", "2", "-o", "x"],
            &[
                "blob",
                "--edges",
                "20",
                "--holes",
                "1",
                "--hole-edges",
                "2",
                "-o",
                "x",
            ],
            &["comb", "--edges", "8", "--holes", "1", "-o", "x"],
        ] {
            let err = shape(&args(cmd)).unwrap_err();
            assert!(matches!(err, CliError::Usage(_)), "{cmd:?}: {err}");
            assert_eq!(err.exit_code(), 2);
        }
    }

    #[test]
    fn sizes_beyond_the_limits_are_usage_errors() {
        for (cmd, expected) in [
            (
                &["blob", "--edges", "10000000000", "-o", "x"][..],
                "--edges 10000000000: at most 10000000 edges",
            ),
            (
                &["regular", "--edges", "10000001", "-o", "x"],
                "at most 10000000 edges",
            ),
            (
                &["blob", "--edges", "10", "--holes", "1000000000", "-o", "x"],
                "--holes 1000000000: at most 100000 holes",
            ),
            (
                &[
                    "blob",
                    "--edges",
                    "10",
                    "--holes",
                    "100000",
                    "--hole-edges",
                    "100",
                    "-o",
                    "x",
                ],
                "at most 10000000 edges in all",
            ),
        ] {
            let err = shape(&args(cmd)).unwrap_err();
            assert!(matches!(err, CliError::Usage(_)), "{cmd:?}: {err}");
            assert!(err.to_string().contains(expected), "{cmd:?}: {err}");
        }
    }

    #[test]
    fn the_file_format_round_trips_exactly() {
        let a = args(&[
            "blob", "--edges", "40", "--seed", "9", "--holes", "2", "-o", "x",
        ]);
        let s = shape(&a).unwrap();
        let doc = ShapeFile {
            generator: GeneratorInfo {
                kind: "blob",
                edges: 40,
                seed: 9,
                holes: 2,
                hole_edges: 16,
            },
            outer: s.outer.iter().map(xy).collect(),
            holes: s.holes.iter().map(|h| h.iter().map(xy).collect()).collect(),
            friction: Some(0.3),
        };
        let text = serde_json::to_string(&doc).unwrap();
        let back = parse_polygon(&text).unwrap();
        assert_eq!(back.outer, s.outer, "bit-identical coordinates");
        assert_eq!(back.holes, s.holes);
        assert_eq!(back.friction, Some(fcgrasp::planar::Friction::Uniform(0.3)));
    }
}
