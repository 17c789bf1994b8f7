//! The parser fuzzing of `tests/fuzz.rs` (a bounded run in CI) and of
//! `examples/fuzz_parsers.rs` (long runs): random bytes and mutated valid files (bit flips,
//! truncation, lines duplicated, deleted or swapped, numbers replaced by huge, tiny, NaN or
//! infinite ones or perturbed by 1e-12 to 1e-3, bytes inserted, files spliced) fed to every
//! parser. Each input must give `Ok` or `Err`: a panic is caught and reported, an abort ends
//! the run (the example's `--trace FILE` keeps the input being parsed). Memory is measured by a
//! counting allocator that the including binary installs ([`CountingAllocator`]).

#![allow(dead_code)]

use std::alloc::{GlobalAlloc, Layout, System};
use std::panic::{catch_unwind, AssertUnwindSafe};
use std::path::Path;
use std::sync::atomic::{AtomicUsize, Ordering};

use fcgrasp::spatial::{MeshOptions, TriangleMesh};
use fcgrasp_io::{parse_gripper_file, parse_polygon, parse_triangles, MeshFormat};

#[path = "../../../fcgrasp/src/test_rng.rs"]
mod test_rng;
pub use test_rng::Rng;

/// The system allocator, counting the bytes in use and their peak.
pub struct CountingAllocator;

static IN_USE: AtomicUsize = AtomicUsize::new(0);
static PEAK: AtomicUsize = AtomicUsize::new(0);

unsafe impl GlobalAlloc for CountingAllocator {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        let p = unsafe { System.alloc(layout) };
        if !p.is_null() {
            let now = IN_USE.fetch_add(layout.size(), Ordering::Relaxed) + layout.size();
            PEAK.fetch_max(now, Ordering::Relaxed);
        }
        p
    }

    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        unsafe { System.dealloc(ptr, layout) };
        IN_USE.fetch_sub(layout.size(), Ordering::Relaxed);
    }
}

/// Bytes allocated above `base` at the peak since the last [`reset_peak`].
pub fn peak_above(base: usize) -> usize {
    PEAK.load(Ordering::Relaxed).saturating_sub(base)
}

/// Starts a new peak; returns the bytes in use now.
pub fn reset_peak() -> usize {
    let now = IN_USE.load(Ordering::Relaxed);
    PEAK.store(now, Ordering::Relaxed);
    now
}

/// A parser under test.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Target {
    Polygon,
    Gripper,
    Obj,
    StlAscii,
    StlBinary,
    Off,
    PlyAscii,
    PlyBinary,
}

pub const TARGETS: [Target; 8] = [
    Target::Polygon,
    Target::Gripper,
    Target::Obj,
    Target::StlAscii,
    Target::StlBinary,
    Target::Off,
    Target::PlyAscii,
    Target::PlyBinary,
];

impl Target {
    pub fn name(self) -> &'static str {
        match self {
            Target::Polygon => "polygon",
            Target::Gripper => "gripper",
            Target::Obj => "obj",
            Target::StlAscii => "stl-ascii",
            Target::StlBinary => "stl-binary",
            Target::Off => "off",
            Target::PlyAscii => "ply-ascii",
            Target::PlyBinary => "ply-binary",
        }
    }

    /// The target of a regression file's name (`off-….off`, `stl-binary-….stl`).
    pub fn of_file(name: &str) -> Option<Target> {
        let mut targets = TARGETS;
        // Longest names first: `stl-binary` before `stl`.
        targets.sort_by_key(|t| std::cmp::Reverse(t.name().len()));
        targets
            .into_iter()
            .find(|t| name.starts_with(&format!("{}-", t.name())))
    }

    pub fn format(self) -> Option<MeshFormat> {
        match self {
            Target::Polygon | Target::Gripper => None,
            Target::Obj => Some(MeshFormat::Obj),
            Target::StlAscii | Target::StlBinary => Some(MeshFormat::Stl),
            Target::Off => Some(MeshFormat::Off),
            Target::PlyAscii | Target::PlyBinary => Some(MeshFormat::Ply),
        }
    }

    /// Valid files to mutate.
    pub fn seeds(self) -> Vec<Vec<u8>> {
        let (corners, quads) = cube();
        let tris: Vec<[usize; 3]> = quads
            .iter()
            .flat_map(|q| [[q[0], q[1], q[2]], [q[0], q[2], q[3]]])
            .collect();
        match self {
            Target::Polygon => vec![
                br#"{"outer": [[0,0],[4,0],[4,3],[0,3]]}"#.to_vec(),
                br#"{"name": "plate", "outer": [[0,0],[4,0],[4,3],[0,3]],
  "holes": [[[1,1],[1,2],[2,2]]],
  "friction": {"outer": [0.1, 0.2, 0.3, 0.4], "holes": [[0.5, 0.6, 0.7]]}}"#
                    .to_vec(),
                br#"{"outer": [[0,0],[1e10,0],[4,2],[0,2]], "friction": 0.3, "holes": null}"#
                    .to_vec(),
            ],
            Target::Gripper => vec![
                br#"{"max_aperture": 5, "min_aperture": 0.5, "finger_radius": 0.4}"#.to_vec(),
                br#"{"max_aperture": null}"#.to_vec(),
            ],
            Target::Obj => {
                let mut s: String = corners
                    .iter()
                    .map(|v| format!("v {} {} {}\n", v[0], v[1], v[2]))
                    .collect();
                s += "vt 0 0\nvn 0 0 1\no cube\n";
                for q in &quads {
                    s += &format!(
                        "f {}/1/1 {} {} {}\n",
                        q[0] + 1,
                        q[1] + 1,
                        q[2] + 1,
                        -8 + q[3] as i64
                    );
                }
                vec![s.into_bytes()]
            }
            Target::StlAscii => {
                let mut s = String::from("solid cube\n");
                for t in &tris {
                    s += "facet normal 0 0 0\n outer loop\n";
                    for &i in t {
                        let v = corners[i];
                        s += &format!("  vertex {} {} {}\n", v[0], v[1], v[2]);
                    }
                    s += " endloop\nendfacet\n";
                }
                s += "endsolid cube\nsolid two\nendsolid\n";
                vec![s.into_bytes()]
            }
            Target::StlBinary => {
                let mut b = b"solid binary".to_vec();
                b.resize(80, b' ');
                b.extend((tris.len() as u32).to_le_bytes());
                for t in &tris {
                    b.extend([0u8; 12]);
                    for &i in t {
                        b.extend(corners[i].iter().flat_map(|&c| (c as f32).to_le_bytes()));
                    }
                    b.extend([0u8; 2]);
                }
                vec![b]
            }
            Target::Off => {
                let mut s = format!("OFF\n# cube\n{} {} 12\n", corners.len(), quads.len());
                for v in &corners {
                    s += &format!("{} {} {}\n", v[0], v[1], v[2]);
                }
                for q in &quads {
                    s += &format!("4 {} {} {} {}\n", q[0], q[1], q[2], q[3]);
                }
                vec![s.into_bytes()]
            }
            Target::PlyAscii | Target::PlyBinary => {
                let binary = self == Target::PlyBinary;
                let mut b = format!(
                    "ply\nformat {} 1.0\ncomment cube\nelement vertex {}\nproperty float x\nproperty float y\nproperty double z\nproperty uchar red\nelement face {}\nproperty list uchar int vertex_indices\nend_header\n",
                    if binary { "binary_little_endian" } else { "ascii" },
                    corners.len(),
                    quads.len()
                )
                .into_bytes();
                for v in &corners {
                    if binary {
                        b.extend((v[0] as f32).to_le_bytes());
                        b.extend((v[1] as f32).to_le_bytes());
                        b.extend(v[2].to_le_bytes());
                        b.push(255);
                    } else {
                        b.extend(format!("{} {} {} 255\n", v[0], v[1], v[2]).bytes());
                    }
                }
                for q in &quads {
                    if binary {
                        b.push(4);
                        b.extend(q.iter().flat_map(|&i| (i as i32).to_le_bytes()));
                    } else {
                        b.extend(format!("4 {} {} {} {}\n", q[0], q[1], q[2], q[3]).bytes());
                    }
                }
                vec![b]
            }
        }
    }

    /// Parses (and validates, as the command line does) one input; `Ok(true)` when accepted.
    pub fn parse(self, bytes: &[u8]) -> bool {
        match self {
            Target::Polygon => std::str::from_utf8(bytes)
                .ok()
                .and_then(|t| parse_polygon(t).ok())
                .is_some_and(|input| input.into_polygon(0.5).is_ok()),
            Target::Gripper => std::str::from_utf8(bytes)
                .ok()
                .and_then(|t| parse_gripper_file(t).ok())
                .is_some_and(|limits| limits.check().is_ok()),
            _ => {
                let format = self.format().unwrap();
                match parse_triangles(bytes, format, Path::new("fuzz")) {
                    Ok(raw) => {
                        TriangleMesh::try_new(raw.positions, raw.triangles, MeshOptions::default())
                            .is_ok()
                    }
                    Err(e) => {
                        // Every message names the file.
                        assert!(e.to_string().starts_with("fuzz: "), "{e}");
                        false
                    }
                }
            }
        }
    }
}

/// The unit cube: corners and outward quads.
fn cube() -> (Vec<[f64; 3]>, Vec<[usize; 4]>) {
    let (positions, triangles) = fcgrasp::spatial::shapes::cuboid(glam::DVec3::ONE);
    let quads = triangles
        .chunks_exact(2)
        .map(|t| [t[0][0], t[0][1], t[0][2], t[1][2]])
        .collect();
    (positions.iter().map(|p| p.to_array()).collect(), quads)
}

/// A uniform integer in 0..n (n ≥ 1).
pub fn below(rng: &mut Rng, n: usize) -> usize {
    ((rng.unit() * n as f64) as usize).min(n - 1)
}

/// Numbers that break readers: huge, tiny, not finite, beyond the integer types.
const NASTY: [&str; 16] = [
    "1e308",
    "-1e308",
    "1e999",
    "1e-320",
    "NaN",
    "nan",
    "inf",
    "-inf",
    "-0",
    "0",
    "4294967295",
    "4294967296",
    "18446744073709551615",
    "18446744073709551616",
    "-9223372036854775808",
    "99999999999999999999999",
];

/// One fuzz input for `target`: random bytes (1 in 8) or a seed mutated 1 to 4 times.
pub fn input(target: Target, seeds: &[Vec<u8>], rng: &mut Rng) -> Vec<u8> {
    if below(rng, 8) == 0 {
        let n = below(rng, 600);
        return (0..n).map(|_| below(rng, 256) as u8).collect();
    }
    let mut bytes = seeds[below(rng, seeds.len())].clone();
    for _ in 0..1 + below(rng, 4) {
        mutate(&mut bytes, target, seeds, rng);
    }
    bytes
}

/// The (start, end) of each line, newline excluded.
fn lines(bytes: &[u8]) -> Vec<(usize, usize)> {
    let mut out = Vec::new();
    let mut start = 0;
    for (i, &b) in bytes.iter().enumerate() {
        if b == b'\n' {
            out.push((start, i));
            start = i + 1;
        }
    }
    out.push((start, bytes.len()));
    out
}

/// The (start, end) of each number-like token.
fn numbers(bytes: &[u8]) -> Vec<(usize, usize)> {
    let mut out = Vec::new();
    let mut i = 0;
    while i < bytes.len() {
        if bytes[i].is_ascii_digit()
            || (bytes[i] == b'-' && bytes.get(i + 1).is_some_and(u8::is_ascii_digit))
        {
            let start = i;
            i += 1;
            while i < bytes.len()
                && matches!(bytes[i], b'0'..=b'9' | b'.' | b'e' | b'E' | b'-' | b'+')
            {
                i += 1;
            }
            out.push((start, i));
        } else {
            i += 1;
        }
    }
    out
}

fn mutate(bytes: &mut Vec<u8>, target: Target, seeds: &[Vec<u8>], rng: &mut Rng) {
    let len = bytes.len();
    match below(rng, 11) {
        // Bit flips.
        0 if len > 0 => {
            for _ in 0..1 + below(rng, 8) {
                let at = below(rng, len);
                bytes[at] ^= 1 << below(rng, 8);
            }
        }
        // Truncation.
        1 => bytes.truncate(below(rng, len + 1)),
        // A line duplicated (up to many times), deleted or swapped with another.
        2 | 3 => {
            let ls = lines(bytes);
            let (a, b) = ls[below(rng, ls.len())];
            let line = bytes[a..b.min(len)].to_vec();
            match below(rng, 3) {
                0 => {
                    let copies = if below(rng, 4) == 0 {
                        1 + below(rng, 200)
                    } else {
                        1
                    };
                    let mut insert = Vec::new();
                    for _ in 0..copies {
                        insert.extend_from_slice(&line);
                        insert.push(b'\n');
                    }
                    bytes.splice(a..a, insert);
                }
                1 => {
                    bytes.drain(a..(b + 1).min(len));
                }
                _ => {
                    let (c, d) = ls[below(rng, ls.len())];
                    if d <= a {
                        let other = bytes[c..d].to_vec();
                        bytes.splice(a..b, other);
                        bytes.splice(c..d, line);
                    }
                }
            }
        }
        // A number replaced by a nasty one.
        4 | 5 => {
            let ns = numbers(bytes);
            if !ns.is_empty() {
                let (a, b) = ns[below(rng, ns.len())];
                let nasty = NASTY[below(rng, NASTY.len())];
                bytes.splice(a..b, nasty.bytes());
            }
        }
        // A number perturbed by a relative 1e-12 to 1e-3.
        6 => {
            let ns = numbers(bytes);
            if !ns.is_empty() {
                let (a, b) = ns[below(rng, ns.len())];
                if let Some(x) = std::str::from_utf8(&bytes[a..b])
                    .ok()
                    .and_then(|s| s.parse::<f64>().ok())
                {
                    let eps = 10f64.powf(rng.range(-12.0, -3.0))
                        * if below(rng, 2) == 0 { 1.0 } else { -1.0 };
                    let y = if x == 0.0 { eps } else { x * (1.0 + eps) };
                    bytes.splice(a..b, format!("{y:e}").into_bytes());
                }
            }
        }
        // Random or structural bytes inserted.
        7 => {
            let at = below(rng, len + 1);
            let pieces: [&[u8]; 12] = [
                b"\0",
                b"\xff\xfe",
                b"{",
                b"}",
                b"[",
                b"]",
                b"\"",
                b",",
                b"\n",
                b"\r\n",
                b"\xef\xbb\xbf",
                b"\"outer\": 1, \"outer\": 2, ",
            ];
            let piece: Vec<u8> = if below(rng, 2) == 0 {
                pieces[below(rng, pieces.len())].to_vec()
            } else {
                (0..1 + below(rng, 16))
                    .map(|_| below(rng, 256) as u8)
                    .collect()
            };
            bytes.splice(at..at, piece);
        }
        // Binary fields overwritten with extreme values (counts, floats).
        8 if len >= 4 => {
            let at = if target == Target::StlBinary && below(rng, 2) == 0 {
                80.min(len - 4)
            } else {
                below(rng, len - 3)
            };
            let word: [u8; 4] = match below(rng, 5) {
                0 => u32::MAX.to_le_bytes(),
                1 => f32::NAN.to_le_bytes(),
                2 => f32::INFINITY.to_le_bytes(),
                3 => f32::MAX.to_le_bytes(),
                _ => (below(rng, 1 << 20) as u32).to_le_bytes(),
            };
            bytes[at..at + 4].copy_from_slice(&word);
        }
        // Two seeds spliced.
        9 => {
            let other = &seeds[below(rng, seeds.len())];
            let cut = below(rng, len + 1);
            let from = below(rng, other.len() + 1);
            bytes.truncate(cut);
            bytes.extend_from_slice(&other[from..]);
        }
        // A keyword's case changed, or the file repeated.
        _ => {
            if below(rng, 2) == 0 {
                bytes.make_ascii_uppercase();
            } else if len < 100_000 {
                let copy = bytes.clone();
                bytes.extend_from_slice(&copy);
            }
        }
    }
}

/// What a run found.
#[derive(Debug, Default)]
pub struct Report {
    pub inputs: usize,
    pub accepted: usize,
    /// (input number, message, input) of each panic.
    pub panics: Vec<(usize, String, Vec<u8>)>,
    /// The largest allocation peak over the input length (bytes), and its input.
    pub worst_memory: (usize, usize, usize),
    /// The slowest input (seconds) and its number.
    pub slowest: (f64, usize),
}

/// Runs `count` inputs against `target` from `seed`; `trace` is called with each input before
/// it is parsed (to keep it, should the parse abort).
pub fn run(target: Target, count: usize, seed: u64, mut trace: impl FnMut(&[u8])) -> Report {
    let seeds = target.seeds();
    let mut rng = Rng(seed.max(1) ^ 0x9e37_79b9_7f4a_7c15);
    let mut report = Report::default();
    for k in 0..count {
        let bytes = input(target, &seeds, &mut rng);
        trace(&bytes);
        let base = reset_peak();
        let start = std::time::Instant::now();
        let result = catch_unwind(AssertUnwindSafe(|| target.parse(&bytes)));
        let seconds = start.elapsed().as_secs_f64();
        let memory = peak_above(base);
        report.inputs += 1;
        match result {
            Ok(accepted) => report.accepted += usize::from(accepted),
            Err(panic) => {
                let message = panic
                    .downcast_ref::<String>()
                    .cloned()
                    .or_else(|| panic.downcast_ref::<&str>().map(|s| s.to_string()))
                    .unwrap_or_default();
                report.panics.push((k, message, bytes.clone()));
            }
        }
        if memory > report.worst_memory.0 {
            report.worst_memory = (memory, bytes.len(), k);
        }
        if seconds > report.slowest.0 {
            report.slowest = (seconds, k);
        }
    }
    report
}

/// The most memory a parse of `len` bytes may take: the parsers hold the text, its lines or
/// tokens and the mesh, each a small multiple of the input.
pub fn memory_bound(len: usize) -> usize {
    (1 << 20) + 200 * len
}
