//! STL, ASCII and binary.
//!
//! * Binary: an 80-byte header, the triangle count n (little-endian `u32`), then n records of
//!   50 bytes (normal and three vertices as `f32`, two attribute bytes). Bytes after the n
//!   records are ignored.
//! * ASCII: `solid NAME`, facets (`facet normal nx ny nz`, `outer loop`, three
//!   `vertex x y z`, `endloop`, `endfacet`), `endsolid [NAME]`. Keywords in any case; every
//!   `solid` block of the file is read; facets without a `solid` line are read too. A UTF-8
//!   byte-order mark is skipped.
//!
//! Which of the two: a file of exactly 84 + 50·n bytes (n from bytes 80–83) is binary, even when
//! its header starts with `solid` as some exporters write it. Otherwise a file whose first word
//! is `solid` or `facet` (any case) is ASCII, unless it is long enough to be binary and its first
//! kilobyte holds neither `facet` nor `endsolid`; anything else is binary.
//!
//! Vertices are shared by exact `f32` value, numbered in order of first appearance.

use std::collections::HashMap;

use glam::DVec3;

use super::{RawTriangles, ReadFault};

type Triangle = [[f32; 3]; 3];

const BOM: &[u8] = b"\xEF\xBB\xBF";

pub(crate) fn read(bytes: &[u8]) -> Result<RawTriangles, ReadFault> {
    let triangles = if is_ascii(bytes) {
        read_ascii(bytes)?
    } else {
        read_binary(bytes)?
    };
    Ok(index(&triangles))
}

/// The binary size 84 + 50·n the header announces, if the file has a header.
fn binary_size(bytes: &[u8]) -> Option<u64> {
    let count = bytes.get(80..84)?;
    let count = u32::from_le_bytes([count[0], count[1], count[2], count[3]]);
    Some(84 + 50 * u64::from(count))
}

/// Whether the first word (after a byte-order mark) is `solid` or `facet`, in any case.
fn starts_like_ascii(bytes: &[u8]) -> bool {
    let text = bytes.strip_prefix(BOM).unwrap_or(bytes).trim_ascii_start();
    let word = text
        .split(u8::is_ascii_whitespace)
        .next()
        .unwrap_or_default();
    word.eq_ignore_ascii_case(b"solid") || word.eq_ignore_ascii_case(b"facet")
}

/// For a file that is binary whatever its length (its first word is not `solid` or `facet`):
/// the length 84 + 50·n its header announces, all that is read of it.
pub(crate) fn binary_length(head: &[u8]) -> Option<u64> {
    (!starts_like_ascii(head))
        .then(|| binary_size(head))
        .flatten()
}

fn is_ascii(bytes: &[u8]) -> bool {
    let size = binary_size(bytes);
    if size == Some(bytes.len() as u64) || !starts_like_ascii(bytes) {
        return false;
    }
    let fits_binary = size.is_some_and(|s| bytes.len() as u64 >= s);
    let head = bytes[..bytes.len().min(1024)].to_ascii_lowercase();
    !fits_binary || contains(&head, b"facet") || contains(&head, b"endsolid")
}

fn contains(haystack: &[u8], needle: &[u8]) -> bool {
    haystack.windows(needle.len()).any(|w| w == needle)
}

fn read_binary(bytes: &[u8]) -> Result<Vec<Triangle>, ReadFault> {
    let Some(need) = binary_size(bytes) else {
        return Err(ReadFault::Other(format!(
            "binary STL truncated: {} bytes, the 80-byte header and the triangle count need 84{}",
            bytes.len(),
            text_hint(bytes)
        )));
    };
    let count = (need - 84) / 50;
    if (bytes.len() as u64) < need {
        return Err(ReadFault::Other(format!(
            "binary STL truncated: the header announces {count} triangles ({need} bytes), the file has {} bytes ({} complete triangles){}",
            bytes.len(),
            (bytes.len() - 84) / 50,
            text_hint(bytes)
        )));
    }
    let f = |b: &[u8], k: usize| {
        f32::from_le_bytes([b[4 * k], b[4 * k + 1], b[4 * k + 2], b[4 * k + 3]])
    };
    Ok(bytes[84..]
        .chunks_exact(50)
        .take(count as usize)
        .map(|r| [3, 6, 9].map(|k| [f(r, k), f(r, k + 1), f(r, k + 2)]))
        .collect())
}

/// For a file taken as binary that looks like text: how an ASCII STL must start.
fn text_hint(bytes: &[u8]) -> &'static str {
    let head = &bytes[..bytes.len().min(80)];
    if head
        .iter()
        .all(|b| b.is_ascii_graphic() || b.is_ascii_whitespace())
    {
        " (the file looks like text, but an ASCII STL starts with `solid` or `facet`)"
    } else {
        ""
    }
}

/// The non-blank lines as (line number, words).
fn words(bytes: &[u8]) -> impl Iterator<Item = (usize, Vec<&[u8]>)> {
    let bytes = bytes.strip_prefix(BOM).unwrap_or(bytes);
    bytes
        .split(|&b| b == b'\n')
        .enumerate()
        .map(|(i, line)| {
            let words = line
                .split(u8::is_ascii_whitespace)
                .filter(|w| !w.is_empty())
                .collect::<Vec<_>>();
            (i + 1, words)
        })
        .filter(|(_, words)| !words.is_empty())
}

fn is(word: Option<&&[u8]>, keyword: &str) -> bool {
    word.is_some_and(|w| w.eq_ignore_ascii_case(keyword.as_bytes()))
}

fn shown(word: &[u8]) -> String {
    String::from_utf8_lossy(word).chars().take(40).collect()
}

fn read_ascii(bytes: &[u8]) -> Result<Vec<Triangle>, ReadFault> {
    let mut lines = words(bytes);
    let mut triangles = Vec::new();
    // The line of the open `solid`, if any.
    let mut solid: Option<usize> = None;
    while let Some((line, w)) = lines.next() {
        if is(w.first(), "solid") {
            if let Some(open) = solid {
                return Err(ReadFault::Line(
                    line,
                    format!("`solid` inside the solid of line {open} (missing `endsolid`)"),
                ));
            }
            solid = Some(line);
        } else if is(w.first(), "endsolid") {
            if solid.take().is_none() {
                return Err(ReadFault::Line(line, "`endsolid` without `solid`".into()));
            }
        } else if is(w.first(), "facet") {
            triangles.push(read_facet(line, &w, &mut lines)?);
        } else {
            return Err(ReadFault::Line(
                line,
                format!(
                    "expected `facet`, `endsolid` or `solid`, found `{}`",
                    shown(w[0])
                ),
            ));
        }
    }
    if let Some(open) = solid {
        return Err(ReadFault::Line(
            open,
            "this solid has no `endsolid` (the file is truncated?)".into(),
        ));
    }
    Ok(triangles)
}

/// One facet from its `facet` line (number `start`, words `header`) on.
fn read_facet<'a>(
    start: usize,
    header: &[&[u8]],
    lines: &mut impl Iterator<Item = (usize, Vec<&'a [u8]>)>,
) -> Result<Triangle, ReadFault> {
    if !(header.len() == 5 && is(header.get(1), "normal")) {
        return Err(ReadFault::Line(
            start,
            "expected `facet normal nx ny nz`".into(),
        ));
    }
    for w in &header[2..] {
        number(start, w)?;
    }
    expect(lines, start, &["outer", "loop"])?;
    let mut triangle = [[0f32; 3]; 3];
    for vertex in &mut triangle {
        let (line, w) = next_line(lines, start, "`vertex x y z`")?;
        if !(w.len() == 4 && is(w.first(), "vertex")) {
            return Err(ReadFault::Line(line, "expected `vertex x y z`".into()));
        }
        for (c, word) in vertex.iter_mut().zip(&w[1..]) {
            *c = number(line, word)?;
            if !c.is_finite() {
                return Err(ReadFault::Line(
                    line,
                    format!(
                        "vertex coordinate `{}` is not a finite 32-bit number",
                        shown(word)
                    ),
                ));
            }
        }
    }
    expect(lines, start, &["endloop"])?;
    expect(lines, start, &["endfacet"])?;
    Ok(triangle)
}

/// The next line of the facet that starts at line `start`, which should be `what`.
fn next_line<'a>(
    lines: &mut impl Iterator<Item = (usize, Vec<&'a [u8]>)>,
    start: usize,
    what: &str,
) -> Result<(usize, Vec<&'a [u8]>), ReadFault> {
    lines.next().ok_or_else(|| {
        ReadFault::Line(
            start,
            format!("the file ends inside this facet (expected {what})"),
        )
    })
}

/// The next line of the facet that starts at line `start` is `keywords` (in any case).
fn expect<'a>(
    lines: &mut impl Iterator<Item = (usize, Vec<&'a [u8]>)>,
    start: usize,
    keywords: &[&str],
) -> Result<(), ReadFault> {
    let what = format!("`{}`", keywords.join(" "));
    let (line, w) = next_line(lines, start, &what)?;
    if w.len() == keywords.len() && keywords.iter().zip(&w).all(|(k, w)| is(Some(w), k)) {
        Ok(())
    } else {
        Err(ReadFault::Line(line, format!("expected {what}")))
    }
}

fn number(line: usize, word: &[u8]) -> Result<f32, ReadFault> {
    std::str::from_utf8(word)
        .ok()
        .and_then(|s| s.parse::<f32>().ok())
        .ok_or_else(|| ReadFault::Line(line, format!("`{}` is not a number", shown(word))))
}

/// Shares vertices of equal `f32` bits, numbered in order of first appearance.
fn index(triangles: &[Triangle]) -> RawTriangles {
    let mut number: HashMap<[u32; 3], usize> = HashMap::new();
    let mut raw = RawTriangles::default();
    for t in triangles {
        let corners = t.map(|v| {
            *number.entry(v.map(f32::to_bits)).or_insert_with(|| {
                raw.positions
                    .push(DVec3::new(v[0] as f64, v[1] as f64, v[2] as f64));
                raw.positions.len() - 1
            })
        });
        raw.source_face.push(raw.triangles.len());
        raw.triangles.push(corners);
    }
    raw
}
