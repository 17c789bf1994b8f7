//! Stanford PLY: `ascii` and `binary_little_endian` (and `binary_big_endian`), version 1.0.
//!
//! The `vertex` element must have `x`, `y`, `z` properties; the `face` element a list property
//! `vertex_indices` (or `vertex_index`). Other elements and properties are skipped.

use glam::DVec3;

use super::{triangulate_polygon, RawTriangles, ReadFault};

#[derive(Clone, Copy, Debug, PartialEq)]
enum Scalar {
    I8,
    U8,
    I16,
    U16,
    I32,
    U32,
    F32,
    F64,
}

impl Scalar {
    fn parse(s: &str) -> Option<Scalar> {
        Some(match s {
            "char" | "int8" => Scalar::I8,
            "uchar" | "uint8" => Scalar::U8,
            "short" | "int16" => Scalar::I16,
            "ushort" | "uint16" => Scalar::U16,
            "int" | "int32" => Scalar::I32,
            "uint" | "uint32" => Scalar::U32,
            "float" | "float32" => Scalar::F32,
            "double" | "float64" => Scalar::F64,
            _ => return None,
        })
    }

    fn size(self) -> usize {
        match self {
            Scalar::I8 | Scalar::U8 => 1,
            Scalar::I16 | Scalar::U16 => 2,
            Scalar::I32 | Scalar::U32 | Scalar::F32 => 4,
            Scalar::F64 => 8,
        }
    }

    fn decode(self, b: &[u8], little: bool) -> f64 {
        macro_rules! num {
            ($t:ty, $n:expr) => {{
                let mut a = [0u8; $n];
                a.copy_from_slice(&b[..$n]);
                (if little {
                    <$t>::from_le_bytes(a)
                } else {
                    <$t>::from_be_bytes(a)
                }) as f64
            }};
        }
        match self {
            Scalar::I8 => b[0] as i8 as f64,
            Scalar::U8 => b[0] as f64,
            Scalar::I16 => num!(i16, 2),
            Scalar::U16 => num!(u16, 2),
            Scalar::I32 => num!(i32, 4),
            Scalar::U32 => num!(u32, 4),
            Scalar::F32 => num!(f32, 4),
            Scalar::F64 => num!(f64, 8),
        }
    }
}

#[derive(Clone, Debug)]
enum Property {
    Scalar(String, Scalar),
    List(String, Scalar, Scalar),
}

#[derive(Clone, Debug)]
struct Element {
    name: String,
    count: usize,
    properties: Vec<Property>,
}

impl Element {
    /// The most records of this element (with at least one property) that `bytes` bytes can
    /// hold: binary, a record takes its scalars and list counts (lists may be empty); ASCII, at
    /// least one character per value and a separator between values and records.
    fn max_records(&self, encoding: Encoding, bytes: usize) -> usize {
        match encoding {
            Encoding::Ascii => (bytes + 1) / (2 * self.properties.len()).max(1),
            Encoding::Binary { .. } => {
                let size: usize = self
                    .properties
                    .iter()
                    .map(|p| match p {
                        Property::Scalar(_, ty) | Property::List(_, ty, _) => ty.size(),
                    })
                    .sum();
                bytes / size.max(1)
            }
        }
    }
}

#[derive(Clone, Copy, PartialEq)]
enum Encoding {
    Ascii,
    Binary { little: bool },
}

pub(crate) fn read(bytes: &[u8]) -> Result<RawTriangles, ReadFault> {
    // Header: ASCII lines up to "end_header".
    let end = bytes
        .windows(10)
        .position(|w| w == b"end_header")
        .ok_or_else(|| ReadFault::Other("no `end_header` line".into()))?;
    let header = std::str::from_utf8(&bytes[..end])
        .map_err(|_| ReadFault::Other("the header is not ASCII text".into()))?;
    let mut body_start = end + 10;
    while body_start < bytes.len() && bytes[body_start] != b'\n' {
        body_start += 1;
    }
    body_start += 1;
    let mut lines = header.lines().enumerate();
    match lines.next() {
        Some((_, l)) if l.trim() == "ply" => {}
        _ => return Err(ReadFault::Line(1, "expected `ply`".into())),
    }
    let mut encoding = None;
    let mut elements: Vec<Element> = Vec::new();
    for (i, l) in lines {
        let line = i + 1;
        let t: Vec<&str> = l.split_whitespace().collect();
        match t.as_slice() {
            [] | ["comment", ..] | ["obj_info", ..] => {}
            ["format", f, _version] => {
                encoding = Some(match *f {
                    "ascii" => Encoding::Ascii,
                    "binary_little_endian" => Encoding::Binary { little: true },
                    "binary_big_endian" => Encoding::Binary { little: false },
                    other => {
                        return Err(ReadFault::Line(line, format!("unknown format `{other}`")))
                    }
                })
            }
            ["element", name, count] => {
                if elements.iter().any(|e| e.name == *name) {
                    // The vertices (or faces) would be two lists of different layouts.
                    return Err(ReadFault::Line(
                        line,
                        format!("element `{name}` is declared twice"),
                    ));
                }
                elements.push(Element {
                    name: name.to_string(),
                    count: count.parse().map_err(|_| {
                        ReadFault::Line(line, format!("element `{name}`: bad count `{count}`"))
                    })?,
                    properties: Vec::new(),
                })
            }
            ["property", "list", c, v, name] => {
                let (c, v) = (Scalar::parse(c), Scalar::parse(v));
                let e = elements
                    .last_mut()
                    .ok_or_else(|| ReadFault::Line(line, "property before any element".into()))?;
                match (c, v) {
                    (Some(c), Some(v)) => e.properties.push(Property::List(name.to_string(), c, v)),
                    _ => {
                        return Err(ReadFault::Line(
                            line,
                            format!("property `{name}`: unknown type"),
                        ))
                    }
                }
            }
            ["property", ty, name] => {
                let e = elements
                    .last_mut()
                    .ok_or_else(|| ReadFault::Line(line, "property before any element".into()))?;
                let ty = Scalar::parse(ty).ok_or_else(|| {
                    ReadFault::Line(line, format!("property `{name}`: unknown type `{ty}`"))
                })?;
                e.properties.push(Property::Scalar(name.to_string(), ty));
            }
            _ => {
                return Err(ReadFault::Line(
                    line,
                    format!("unexpected header line `{l}`"),
                ))
            }
        }
    }
    let encoding = encoding.ok_or_else(|| ReadFault::Other("no `format` line".into()))?;
    let vertex = elements
        .iter()
        .find(|e| e.name == "vertex")
        .ok_or_else(|| ReadFault::Other("no `vertex` element".into()))?;
    let xyz: Vec<usize> = ["x", "y", "z"]
        .iter()
        .map(|n| {
            vertex
                .properties
                .iter()
                .position(|p| matches!(p, Property::Scalar(name, _) if name == n))
                .ok_or_else(|| {
                    ReadFault::Other(format!("the vertex element has no `{n}` property"))
                })
        })
        .collect::<Result<_, _>>()?;
    let nv = vertex.count;
    let body = &bytes[body_start.min(bytes.len())..];
    // Header counts are not trusted for allocation: no more records than the body can hold.
    let mut raw = RawTriangles {
        positions: Vec::with_capacity(nv.min(vertex.max_records(encoding, body.len()))),
        ..Default::default()
    };
    let mut faces: Vec<Vec<usize>> = Vec::new();
    let mut reader = Reader {
        body,
        pos: 0,
        encoding,
        line: header.lines().count() + 1,
    };
    for e in &elements {
        let face_prop =
            e.properties.iter().position(|p| matches!(p, Property::List(n, _, _) if n == "vertex_indices" || n == "vertex_index"));
        if e.properties.is_empty() {
            // Records without properties hold no bytes (and no values).
            continue;
        }
        let left = body.len() - reader.pos.min(body.len());
        let room = e.max_records(encoding, left);
        if e.count > room {
            return Err(ReadFault::Other(format!(
                "the header announces {} `{}` records, the {left} bytes left in the file hold at most {room} (truncated, or a wrong count)",
                e.count, e.name,
            )));
        }
        for k in 0..e.count {
            reader.start_record();
            let mut values: Vec<f64> = Vec::new();
            let mut list: Vec<usize> = Vec::new();
            for (pi, p) in e.properties.iter().enumerate() {
                match p {
                    Property::Scalar(_, ty) => values.push(reader.scalar(*ty, &e.name, k)?),
                    Property::List(_, cty, vty) => {
                        let n = reader.scalar(*cty, &e.name, k)?;
                        if !(n >= 0.0 && n.fract() == 0.0) {
                            return Err(ReadFault::Other(format!(
                                "{} {k}: bad list length {n}",
                                e.name
                            )));
                        }
                        for _ in 0..n as usize {
                            let v = reader.scalar(*vty, &e.name, k)?;
                            if Some(pi) == face_prop {
                                if !(v >= 0.0 && v.fract() == 0.0 && (v as usize) < nv) {
                                    return Err(ReadFault::Face(
                                        k,
                                        format!("vertex index {v} is out of range ({nv} vertices)"),
                                    ));
                                }
                                list.push(v as usize);
                            }
                        }
                        values.push(f64::NAN);
                    }
                }
            }
            reader.end_record(&e.name, k)?;
            if e.name == "vertex" {
                raw.positions
                    .push(DVec3::new(values[xyz[0]], values[xyz[1]], values[xyz[2]]));
            } else if e.name == "face" {
                if face_prop.is_none() {
                    return Err(ReadFault::Other(
                        "the face element has no `vertex_indices` list".into(),
                    ));
                }
                faces.push(list);
            }
        }
    }
    for (f, poly) in faces.iter().enumerate() {
        let tris = triangulate_polygon(&raw.positions, poly).map_err(|m| ReadFault::Face(f, m))?;
        for t in tris {
            raw.triangles.push(t);
            raw.source_face.push(f);
        }
    }
    Ok(raw)
}

/// Reads values of the body, ASCII (one record per line) or binary.
struct Reader<'a> {
    body: &'a [u8],
    pos: usize,
    encoding: Encoding,
    line: usize,
}

impl Reader<'_> {
    fn start_record(&mut self) {
        if self.encoding == Encoding::Ascii {
            // Skip blank lines.
            while self.pos < self.body.len() && self.body[self.pos].is_ascii_whitespace() {
                if self.body[self.pos] == b'\n' {
                    self.line += 1;
                }
                self.pos += 1;
            }
        }
    }

    fn end_record(&mut self, element: &str, k: usize) -> Result<(), ReadFault> {
        if self.encoding == Encoding::Ascii {
            while self.pos < self.body.len() && self.body[self.pos] != b'\n' {
                if !self.body[self.pos].is_ascii_whitespace() {
                    return Err(ReadFault::Line(
                        self.line,
                        format!("{element} {k}: extra values at the end of the line"),
                    ));
                }
                self.pos += 1;
            }
        }
        Ok(())
    }

    fn scalar(&mut self, ty: Scalar, element: &str, k: usize) -> Result<f64, ReadFault> {
        match self.encoding {
            Encoding::Binary { little } => {
                let n = ty.size();
                if self.pos + n > self.body.len() {
                    return Err(ReadFault::Other(format!(
                        "the file ends inside {element} {k} (truncated)"
                    )));
                }
                let v = ty.decode(&self.body[self.pos..], little);
                self.pos += n;
                Ok(v)
            }
            Encoding::Ascii => {
                while self.pos < self.body.len()
                    && matches!(self.body[self.pos], b' ' | b'\t' | b'\r')
                {
                    self.pos += 1;
                }
                let start = self.pos;
                while self.pos < self.body.len() && !self.body[self.pos].is_ascii_whitespace() {
                    self.pos += 1;
                }
                if start == self.pos {
                    return Err(ReadFault::Line(
                        self.line,
                        format!("{element} {k}: too few values"),
                    ));
                }
                let s = std::str::from_utf8(&self.body[start..self.pos]).unwrap_or("?");
                s.parse::<f64>().map_err(|_| {
                    ReadFault::Line(self.line, format!("{element} {k}: `{s}` is not a number"))
                })
            }
        }
    }
}
