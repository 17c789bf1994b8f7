//! Object File Format (geomview's OFF), ASCII.
//!
//! ```text
//! [ST][C][N]OFF          header keyword, optional (texture, colour, normal prefixes allowed)
//! nv nf ne               counts (may follow the keyword on the same line)
//! x y z [extra…]         nv vertex lines; only the first three numbers are used
//! n i₁ … iₙ [colour…]    nf faces; only n and the n indices are used
//! ```
//!
//! `#` starts a comment. Rejected with a clear message: `4OFF`/`nOFF` (other dimensions),
//! binary OFF, geomview OOGL wrappers (`appearance { … }`, `LIST`, …).

use glam::DVec3;

use super::{triangulate_polygon, RawTriangles, ReadFault};

/// (line number, tokens) of the non-empty lines, comments removed.
fn lines(text: &str) -> Vec<(usize, Vec<&str>)> {
    text.lines()
        .enumerate()
        .filter_map(|(i, l)| {
            let l = l.split('#').next().unwrap_or("");
            let toks: Vec<&str> = l.split_whitespace().collect();
            (!toks.is_empty()).then_some((i + 1, toks))
        })
        .collect()
}

pub(crate) fn read(bytes: &[u8]) -> Result<RawTriangles, ReadFault> {
    let text = std::str::from_utf8(bytes).map_err(|e| {
        ReadFault::Other(format!(
            "not ASCII text at byte {} (binary OFF is not supported)",
            e.valid_up_to()
        ))
    })?;
    let lines = lines(text);
    let mut it = lines.iter();
    let (line, toks) = it
        .next()
        .ok_or_else(|| ReadFault::Other("no header".into()))?;
    // The keyword is optional (geomview): a file may start with the counts.
    let keyword_given = toks[0].parse::<usize>().is_err();
    if keyword_given {
        let keyword = toks[0];
        let body = keyword.strip_suffix("OFF").ok_or_else(|| {
            ReadFault::Line(
                *line,
                format!("expected the OFF header keyword, found `{keyword}` (geomview OOGL objects other than OFF are not supported)"),
            )
        })?;
        if body.contains('4') || body.contains('n') {
            return Err(ReadFault::Line(
                *line,
                format!("`{keyword}`: only 3-D OFF is supported"),
            ));
        }
        if !body.chars().all(|c| matches!(c, 'S' | 'T' | 'C' | 'N')) {
            return Err(ReadFault::Line(
                *line,
                format!("unknown OFF variant `{keyword}`"),
            ));
        }
        if toks.get(1) == Some(&"BINARY") {
            return Err(ReadFault::Line(*line, "binary OFF is not supported".into()));
        }
    }
    // Counts: rest of the header line, or the next line.
    let (count_line, counts): (usize, Vec<&str>) = if !keyword_given {
        (*line, toks.clone())
    } else if toks.len() > 1 {
        (*line, toks[1..].to_vec())
    } else {
        let (l, t) = it
            .next()
            .ok_or_else(|| ReadFault::Line(*line, "missing the vertex and face counts".into()))?;
        (*l, t.clone())
    };
    let parse_count = |s: Option<&&str>, what: &str| -> Result<usize, ReadFault> {
        s.ok_or_else(|| ReadFault::Line(count_line, format!("missing the {what} count")))?
            .parse::<usize>()
            .map_err(|_| {
                ReadFault::Line(
                    count_line,
                    format!("the {what} count is not a non-negative integer"),
                )
            })
    };
    let nv = parse_count(counts.first(), "vertex")?;
    let nf = parse_count(counts.get(1), "face")?;
    // The counts are not trusted for allocation: each vertex takes a line of its own, so the
    // lines left bound what the file can hold.
    let mut raw = RawTriangles {
        positions: Vec::with_capacity(nv.min(it.len())),
        ..Default::default()
    };
    for v in 0..nv {
        let (l, t) = it
            .next()
            .ok_or_else(|| ReadFault::Other(format!("the file ends after {v} of {nv} vertices")))?;
        if t.len() < 3 {
            return Err(ReadFault::Line(
                *l,
                format!("vertex {v}: expected three coordinates"),
            ));
        }
        let c: Result<Vec<f64>, _> = t[..3].iter().map(|s| s.parse::<f64>()).collect();
        let c = c.map_err(|_| {
            ReadFault::Line(*l, format!("vertex {v}: a coordinate is not a number"))
        })?;
        raw.positions.push(DVec3::new(c[0], c[1], c[2]));
    }
    for f in 0..nf {
        let (l, t) = it
            .next()
            .ok_or_else(|| ReadFault::Other(format!("the file ends after {f} of {nf} faces")))?;
        let n: usize = t[0].parse().map_err(|_| {
            ReadFault::Line(*l, format!("face {f}: the vertex count is not an integer"))
        })?;
        if t.len() - 1 < n {
            return Err(ReadFault::Line(
                *l,
                format!(
                    "face {f}: {n} vertex indices announced, {} given",
                    t.len() - 1
                ),
            ));
        }
        let mut poly = Vec::with_capacity(n);
        for s in &t[1..=n] {
            let i: usize = s.parse().map_err(|_| {
                ReadFault::Line(
                    *l,
                    format!("face {f}: index `{s}` is not a non-negative integer"),
                )
            })?;
            if i >= nv {
                return Err(ReadFault::Face(
                    f,
                    format!("vertex index {i} is out of range ({nv} vertices) (line {l})"),
                ));
            }
            poly.push(i);
        }
        let tris = triangulate_polygon(&raw.positions, &poly)
            .map_err(|m| ReadFault::Face(f, format!("{m} (line {l})")))?;
        for t in tris {
            raw.triangles.push(t);
            raw.source_face.push(f);
        }
    }
    Ok(raw)
}
