//! Wavefront OBJ, read by `tobj` (faces with more than three corners fan-triangulated, a model
//! per `o` or `g` group).
//!
//! A check of our own runs first, line by line, so that every error names its line: vertex
//! lines (`v x y z`, optionally `w` or `r g b`), texture and normal lines, and face lines
//! (`f`), whose indices must be in range (1-based, or negative: relative to the vertices read so
//! far) and which need at least three vertices (`tobj` would drop shorter ones silently).
//! Polylines (`l`) and points (`p`) are not surfaces and are ignored. Errors `tobj` still finds
//! are placed at the line it stopped on.

use std::borrow::Cow;
use std::io::{BufRead, Read};

use glam::DVec3;

use super::{RawTriangles, ReadFault};

pub(crate) fn read(bytes: &[u8]) -> Result<RawTriangles, ReadFault> {
    let bytes = check(bytes)?;
    let options = tobj::LoadOptions {
        triangulate: true,
        single_index: false,
        ignore_points: true,
        ignore_lines: true,
    };
    let mut reader = LineCounter {
        bytes: &bytes,
        pos: 0,
    };
    let (models, _materials) = tobj::load_obj_buf(&mut reader, &options, |_| {
        Err(tobj::LoadError::OpenFileFailed)
    })
    .map_err(|e| ReadFault::Line(reader.line(), format!("{e}")))?;
    let mut raw = RawTriangles::default();
    for model in &models {
        let base = raw.positions.len();
        let mesh = &model.mesh;
        raw.positions.extend(
            mesh.positions
                .chunks_exact(3)
                .map(|c| DVec3::new(c[0], c[1], c[2])),
        );
        for t in mesh.indices.chunks_exact(3) {
            raw.source_face.push(raw.triangles.len());
            raw.triangles.push([
                base + t[0] as usize,
                base + t[1] as usize,
                base + t[2] as usize,
            ]);
        }
    }
    Ok(raw)
}

/// The bytes handed to `tobj`, counting the lines it has taken.
struct LineCounter<'a> {
    bytes: &'a [u8],
    pos: usize,
}

impl LineCounter<'_> {
    /// The line `tobj` read last (1-based).
    fn line(&self) -> usize {
        let taken = &self.bytes[..self.pos];
        let newlines = taken.iter().filter(|&&b| b == b'\n').count();
        newlines + usize::from(!taken.is_empty() && !taken.ends_with(b"\n"))
    }
}

impl Read for LineCounter<'_> {
    fn read(&mut self, buf: &mut [u8]) -> std::io::Result<usize> {
        let n = buf.len().min(self.bytes.len() - self.pos);
        buf[..n].copy_from_slice(&self.bytes[self.pos..self.pos + n]);
        self.pos += n;
        Ok(n)
    }
}

impl BufRead for LineCounter<'_> {
    fn fill_buf(&mut self) -> std::io::Result<&[u8]> {
        Ok(&self.bytes[self.pos..])
    }

    fn consume(&mut self, amount: usize) {
        self.pos = (self.pos + amount).min(self.bytes.len());
    }
}

/// The three index kinds of a face corner `v/vt/vn`, and what they refer to.
const KINDS: [&str; 3] = ["vertex", "texture", "normal"];
const ITEMS: [&str; 3] = ["vertices", "texture coordinates", "normals"];

/// One index of a face corner, checked when its group ends (`tobj` resolves positive indices
/// against everything read by then).
struct Corner {
    line: usize,
    kind: usize,
    written: isize,
    index: usize,
}

/// Checks the file line by line; returns the bytes for `tobj`, polyline lines blanked.
fn check(bytes: &[u8]) -> Result<Cow<'_, [u8]>, ReadFault> {
    // Vertices, texture coordinates and normals read so far.
    let mut counts = [0usize; 3];
    let mut pending: Vec<Corner> = Vec::new();
    let mut blank: Vec<(usize, usize)> = Vec::new();
    let mut start = 0;
    for (i, raw_line) in bytes.split(|&b| b == b'\n').enumerate() {
        let line = i + 1;
        let range = (start, start + raw_line.len());
        start += raw_line.len() + 1;
        let text = std::str::from_utf8(raw_line).map_err(|e| {
            ReadFault::Line(
                line,
                format!(
                    "not UTF-8 text (invalid byte at column {})",
                    e.valid_up_to() + 1
                ),
            )
        })?;
        let mut words = text.split_whitespace();
        match words.next() {
            Some("v") => {
                vertex(line, words)?;
                counts[0] += 1;
            }
            Some("vt") => {
                numbers(line, &mut words, 2, "a texture coordinate `vt u v`")?;
                counts[1] += 1;
            }
            Some("vn") => {
                numbers(line, &mut words, 3, "a normal `vn x y z`")?;
                counts[2] += 1;
            }
            Some("f") => face(line, words, &counts, &mut pending)?,
            Some("l") => blank.push(range),
            Some("o" | "g") => check_pending(&mut pending, &counts)?,
            _ => {}
        }
    }
    check_pending(&mut pending, &counts)?;
    if blank.is_empty() {
        return Ok(Cow::Borrowed(bytes));
    }
    let mut owned = bytes.to_vec();
    for (a, b) in blank {
        owned[a..b].fill(b' ');
    }
    Ok(Cow::Owned(owned))
}

/// `v x y z`, then nothing, a weight `w` ≠ 0, or a colour `r g b`.
fn vertex<'a>(line: usize, mut words: impl Iterator<Item = &'a str>) -> Result<(), ReadFault> {
    const FORM: &str = "a vertex `v x y z` (then optionally `w`, or `r g b`)";
    numbers(line, &mut words, 3, FORM)?;
    let rest: Vec<&str> = words.collect();
    match rest.as_slice() {
        [] | [_, _, _] => Ok(()),
        [w] => match w.parse::<f64>() {
            Ok(w) if w != 0.0 => Ok(()),
            Ok(_) => Err(ReadFault::Line(line, "vertex weight w is 0".into())),
            Err(_) => Err(ReadFault::Line(line, format!("expected {FORM}"))),
        },
        _ => Err(ReadFault::Line(line, format!("expected {FORM}"))),
    }
}

/// `n` numbers follow (more are ignored).
fn numbers<'a>(
    line: usize,
    words: &mut impl Iterator<Item = &'a str>,
    n: usize,
    form: &str,
) -> Result<(), ReadFault> {
    for _ in 0..n {
        match words.next() {
            Some(w) if w.parse::<f64>().is_ok() => {}
            Some(w) => {
                return Err(ReadFault::Line(
                    line,
                    format!("expected {form}: `{}` is not a number", shown(w)),
                ))
            }
            None => return Err(ReadFault::Line(line, format!("expected {form}"))),
        }
    }
    Ok(())
}

fn shown(word: &str) -> String {
    word.chars().take(40).collect()
}

/// `f c₁ c₂ c₃ …`, each corner `v`, `v/vt`, `v//vn` or `v/vt/vn`.
fn face<'a>(
    line: usize,
    words: impl Iterator<Item = &'a str>,
    counts: &[usize; 3],
    pending: &mut Vec<Corner>,
) -> Result<(), ReadFault> {
    let mut corners = 0;
    for word in words {
        corners += 1;
        let parts: Vec<&str> = word.split('/').collect();
        if parts.len() > 3 || parts[0].is_empty() {
            return Err(ReadFault::Line(
                line,
                format!(
                    "face corner `{}`: expected v, v/vt, v//vn or v/vt/vn",
                    shown(word)
                ),
            ));
        }
        for (kind, part) in parts.iter().enumerate().filter(|(_, p)| !p.is_empty()) {
            let written: isize = part.parse().map_err(|_| {
                ReadFault::Line(
                    line,
                    format!("face corner `{}`: `{part}` is not an index", shown(word)),
                )
            })?;
            let index = match written {
                0 => {
                    return Err(ReadFault::Line(
                        line,
                        format!("face {} index 0 (OBJ indices start at 1)", KINDS[kind]),
                    ))
                }
                w if w > 0 => w as usize - 1,
                w => counts[kind].checked_sub(w.unsigned_abs()).ok_or_else(|| {
                    ReadFault::Line(
                        line,
                        format!(
                            "face {} index {w} is out of range (only {} {} before this line)",
                            KINDS[kind], counts[kind], ITEMS[kind]
                        ),
                    )
                })?,
            };
            pending.push(Corner {
                line,
                kind,
                written,
                index,
            });
        }
    }
    if corners < 3 {
        return Err(ReadFault::Line(
            line,
            format!("a face needs at least 3 vertices, this one has {corners}"),
        ));
    }
    Ok(())
}

/// At the end of a group: every index of its faces refers to a vertex (texture coordinate,
/// normal: when the file has any) read by now.
fn check_pending(pending: &mut Vec<Corner>, counts: &[usize; 3]) -> Result<(), ReadFault> {
    let bad = pending
        .iter()
        .find(|c| c.index >= counts[c.kind] && (c.kind == 0 || counts[c.kind] > 0));
    if let Some(c) = bad {
        return Err(ReadFault::Line(
            c.line,
            format!(
                "face {} index {} is out of range ({} {})",
                KINDS[c.kind], c.written, counts[c.kind], ITEMS[c.kind]
            ),
        ));
    }
    pending.clear();
    Ok(())
}
