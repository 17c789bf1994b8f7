//! Readers on hand-written files of every format, error paths, and the polyhedra geomview
//! ships (read from /usr/share/geomview: the Debian package `geomview` must be installed).

use std::path::{Path, PathBuf};

use fcgrasp::spatial::{
    plan, verify_grasp, FaceOptions, FaceSet, MeshError, MeshNote, MeshOptions, PlanOptions,
};
use fcgrasp::{KindFilter, SearchMethod};

use super::*;
use crate::write_scene_ply;

/// The unit cube of the library's test shapes: its 8 corners and its 6 outward quads
/// (counter-clockwise seen from outside), each quad the two triangles `cuboid` gives it.
fn cube() -> (Vec<[f64; 3]>, Vec<[usize; 4]>) {
    let (positions, triangles) = fcgrasp::spatial::shapes::cuboid(DVec3::ONE);
    let quads = triangles
        .chunks_exact(2)
        .map(|t| [t[0][0], t[0][1], t[0][2], t[1][2]])
        .collect();
    (positions.iter().map(|p| p.to_array()).collect(), quads)
}

fn parse(text: &[u8], format: MeshFormat) -> Result<RawTriangles, MeshReadError> {
    parse_triangles(text, format, Path::new("test.mesh"))
}

fn validate(raw: RawTriangles) -> Result<TriangleMesh, MeshError> {
    TriangleMesh::try_new(raw.positions, raw.triangles, MeshOptions::default())
}

/// The planar faces of a mesh with uniform friction `mu`.
fn faces_of(mesh: &TriangleMesh, mu: f64) -> FaceSet {
    FaceSet::build(mesh, &FaceOptions::uniform(mu)).unwrap()
}

fn best_width(mesh: &TriangleMesh, mu: f64) -> f64 {
    plan(&faces_of(mesh, mu), &PlanOptions::default()).grasps[0].min_width()
}

fn off_cube(header: &str, extra: &str) -> String {
    let mut s = format!("# a cube\n{header}\n8 6 12\n");
    for v in cube().0 {
        s += &format!("{} {} {} {extra}\n", v[0], v[1], v[2]);
    }
    for q in cube().1 {
        s += &format!("4 {} {} {} {}  # quad\n", q[0], q[1], q[2], q[3]);
    }
    s
}

#[test]
fn off_cube_with_quads_comments_and_colours() {
    for (header, extra) in [("OFF", ""), ("COFF", "0.1 0.2 0.3 1.0"), ("NOFF", "0 0 1")] {
        let raw = parse(off_cube(header, extra).as_bytes(), MeshFormat::Off).unwrap();
        assert_eq!(raw.triangles.len(), 12);
        assert_eq!(raw.source_face, vec![0, 0, 1, 1, 2, 2, 3, 3, 4, 4, 5, 5]);
        let mesh = validate(raw).unwrap();
        assert!(mesh.notes().is_empty());
        assert!((best_width(&mesh, 0.5) - 0.5).abs() < 1e-9);
    }
    // Counts on the header line; no keyword (it is optional).
    for (from, to) in [("OFF\n8 6 12", "OFF 8 6 12"), ("OFF\n", "")] {
        let text = off_cube("OFF", "").replace(from, to);
        let raw = parse(text.as_bytes(), MeshFormat::Off).unwrap();
        assert_eq!(raw.triangles.len(), 12, "{to:?}");
    }
}

#[test]
fn off_errors_name_the_line_or_face() {
    let e = parse(b"4OFF\n1 0 0\n0 0 0 0\n", MeshFormat::Off)
        .unwrap_err()
        .to_string();
    assert!(e.contains("line 1") && e.contains("3-D"), "{e}");
    let e = parse(b"appearance { }\nOFF\n", MeshFormat::Off)
        .unwrap_err()
        .to_string();
    assert!(e.contains("line 1") && e.contains("OFF"), "{e}");
    let bad = off_cube("OFF", "").replace("4 1 3 7 5", "4 1 3 7 9");
    let e = parse(bad.as_bytes(), MeshFormat::Off).unwrap_err();
    assert!(matches!(e, MeshReadError::Face { face: 5, .. }), "{e}");
    assert!(e.to_string().contains("out of range"), "{e}");
    let short = off_cube("OFF", "");
    let cut = &short[..short.len() - 40];
    let e = parse(cut.as_bytes(), MeshFormat::Off)
        .unwrap_err()
        .to_string();
    assert!(e.contains("ends after"), "{e}");
    let e = parse(b"OFF\n1 1 0\n0 0 x\n1 0\n", MeshFormat::Off)
        .unwrap_err()
        .to_string();
    assert!(e.contains("line 3") && e.contains("vertex 0"), "{e}");
}

#[test]
fn obj_with_split_vertices_is_welded() {
    // Each face has its own four vertices, as exporters write at normal seams.
    let mut s = String::from("o cube\n");
    let mut next = 1;
    let (corners, quads) = cube();
    for q in quads {
        for &i in &q {
            let v = corners[i];
            s += &format!("v {} {} {}\n", v[0], v[1], v[2]);
        }
        s += "vn 0 0 1\n";
        s += &format!(
            "f {}//1 {}//1 {}//1 {}//1\n",
            next,
            next + 1,
            next + 2,
            next + 3
        );
        next += 4;
    }
    let raw = parse(s.as_bytes(), MeshFormat::Obj).unwrap();
    assert_eq!(raw.positions.len(), 24);
    assert_eq!(raw.triangles.len(), 12);
    let mesh = validate(raw).unwrap();
    assert_eq!(mesh.positions().len(), 8);
    assert!(matches!(
        mesh.notes()[0],
        MeshNote::Welded {
            before: 24,
            after: 8
        }
    ));
    assert!((best_width(&mesh, 0.3) - 0.3).abs() < 1e-9);
    let e = parse(b"v 0 0 0\nf 1 2 3\n", MeshFormat::Obj)
        .unwrap_err()
        .to_string();
    assert!(e.contains("test.mesh"), "{e}");
}

fn stl_triangles() -> Vec<[[f32; 3]; 3]> {
    let (positions, triangles) = fcgrasp::spatial::shapes::cuboid(DVec3::ONE);
    triangles
        .iter()
        .map(|t| t.map(|i| positions[i].to_array().map(|c| c as f32)))
        .collect()
}

fn binary_stl(tris: &[[[f32; 3]; 3]]) -> Vec<u8> {
    let mut b = vec![0u8; 80];
    b[..5].copy_from_slice(b"solid"); // binary files may start with "solid" too
    b.extend((tris.len() as u32).to_le_bytes());
    for t in tris {
        b.extend([0f32; 3].iter().flat_map(|c| c.to_le_bytes()));
        for v in t {
            b.extend(v.iter().flat_map(|c| c.to_le_bytes()));
        }
        b.extend([0u8, 0]);
    }
    b
}

/// An ASCII STL solid of `tris` after the line `start` (`solid NAME` or nothing).
fn ascii_stl(start: &str, tris: &[[[f32; 3]; 3]]) -> String {
    let mut ascii = String::from(start);
    for t in tris {
        ascii += "facet normal 0 0 0\n outer loop\n";
        for v in t {
            ascii += &format!("  vertex {} {} {}\n", v[0], v[1], v[2]);
        }
        ascii += " endloop\nendfacet\n";
    }
    if !start.is_empty() {
        ascii += "endsolid cube\n";
    }
    ascii
}

#[test]
fn stl_ascii_and_binary() {
    let tris = stl_triangles();
    for bytes in [
        ascii_stl("solid cube\n", &tris).into_bytes(),
        binary_stl(&tris),
    ] {
        let raw = parse(&bytes, MeshFormat::Stl).unwrap();
        assert_eq!(raw.triangles.len(), 12);
        let mesh = validate(raw).unwrap();
        assert!(mesh.shells()[0].closed);
        assert!((best_width(&mesh, 0.5) - 0.5).abs() < 1e-6);
    }
}

#[test]
fn stl_error_paths() {
    let full = binary_stl(&stl_triangles());
    let e = parse(&full[..full.len() - 30], MeshFormat::Stl)
        .unwrap_err()
        .to_string();
    assert!(
        e.contains("truncated") && e.contains("12 triangles") && e.contains("11 complete"),
        "{e}"
    );
    let e = parse(&full[..50], MeshFormat::Stl).unwrap_err().to_string();
    assert!(e.contains("truncated"), "{e}");
    assert!(matches!(
        parse(b"", MeshFormat::Stl),
        Err(MeshReadError::EmptyFile { .. })
    ));
    assert!(matches!(
        parse(b"  \n", MeshFormat::Off),
        Err(MeshReadError::EmptyFile { .. })
    ));
    // Zero triangles.
    let e = parse(&binary_stl(&[]), MeshFormat::Stl).unwrap_err();
    assert!(matches!(e, MeshReadError::NoTriangles { .. }), "{e}");
}

#[test]
fn ply_ascii_and_binary() {
    let header = |format: &str| {
        format!(
            "ply\nformat {format} 1.0\ncomment cube\nelement vertex 8\nproperty float x\nproperty float y\nproperty float z\nproperty uchar red\nelement face 6\nproperty list uchar int vertex_indices\nend_header\n"
        )
    };
    let mut ascii = header("ascii");
    for v in cube().0 {
        ascii += &format!("{} {} {} 255\n", v[0], v[1], v[2]);
    }
    for q in cube().1 {
        ascii += &format!("4 {} {} {} {}\n", q[0], q[1], q[2], q[3]);
    }
    let mut binary = header("binary_little_endian").into_bytes();
    for v in cube().0 {
        for c in v {
            binary.extend((c as f32).to_le_bytes());
        }
        binary.push(255);
    }
    for q in cube().1 {
        binary.push(4);
        for i in q {
            binary.extend((i as i32).to_le_bytes());
        }
    }
    for bytes in [ascii.clone().into_bytes(), binary.clone()] {
        let raw = parse(&bytes, MeshFormat::Ply).unwrap();
        assert_eq!(raw.triangles.len(), 12);
        let mesh = validate(raw).unwrap();
        assert!((best_width(&mesh, 0.5) - 0.5).abs() < 1e-9);
    }
    let e = parse(&binary[..binary.len() - 3], MeshFormat::Ply)
        .unwrap_err()
        .to_string();
    assert!(e.contains("truncated") && e.contains("face 5"), "{e}");
    let bad = ascii.replace("4 1 3 7 5", "4 1 3 7 8");
    assert!(matches!(
        parse(bad.as_bytes(), MeshFormat::Ply),
        Err(MeshReadError::Face { face: 5, .. })
    ));
}

#[test]
fn invalid_meshes_are_rejected_with_the_mesh_error() {
    // Open: a cube without its top; non-manifold: an extra fin; inverted: all faces reversed.
    let open: String = off_cube("OFF", "")
        .replace("8 6 12", "8 5 12")
        .replace("4 4 5 7 6  # quad\n", "");
    let dir = std::env::temp_dir().join(format!("fcgrasp-mesh-io-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let write = |name: &str, text: &str| -> PathBuf {
        let p = dir.join(name);
        std::fs::write(&p, text).unwrap();
        p
    };
    let p = write("open.off", &open);
    let e = load_mesh(&p, MeshOptions::default()).unwrap_err();
    assert!(
        matches!(
            e,
            MeshReadError::Invalid {
                source: MeshError::OpenEdge { .. },
                ..
            }
        ),
        "{e}"
    );
    assert!(
        // The library's message, without the command line's hint (the CLI adds `--allow-open`).
        e.to_string().contains("open.off")
            && e.to_string().contains("the mesh is open")
            && !e.to_string().contains("--allow-open"),
        "{e}"
    );
    assert!(e.to_string().contains("file face"), "{e}");
    let m = load_mesh(
        &p,
        MeshOptions {
            allow_open: true,
            ..MeshOptions::default()
        },
    )
    .unwrap();
    assert!(!m.shells()[0].closed);

    let fin = off_cube("OFF", "").replace("8 6 12", "9 7 12").replacen(
        "4 0 2 3 1",
        "0.5 -1 0.5\n4 0 2 3 1",
        1,
    ) + "3 0 1 8\n";
    let e = load_mesh(&write("fin.off", &fin), MeshOptions::default()).unwrap_err();
    assert!(
        matches!(
            e,
            MeshReadError::Invalid {
                source: MeshError::NonManifoldEdge { .. },
                ..
            }
        ),
        "{e}"
    );

    let mut inverted = String::from("OFF\n8 6 12\n");
    for v in cube().0 {
        inverted += &format!("{} {} {}\n", v[0], v[1], v[2]);
    }
    for q in cube().1 {
        inverted += &format!("4 {} {} {} {}\n", q[3], q[2], q[1], q[0]);
    }
    let m = load_mesh(&write("inverted.off", &inverted), MeshOptions::default()).unwrap();
    assert_eq!(m.notes(), &[MeshNote::Flipped { shell: 0 }]);
    assert!((best_width(&m, 0.5) - 0.5).abs() < 1e-9);

    let e = load_mesh(&write("empty.stl", ""), MeshOptions::default()).unwrap_err();
    assert!(
        matches!(e, MeshReadError::EmptyFile { .. }) && e.to_string().contains("empty.stl"),
        "{e}"
    );
    let e = load_mesh(&dir.join("missing.obj"), MeshOptions::default()).unwrap_err();
    assert!(
        matches!(e, MeshReadError::Io { .. }) && e.to_string().contains("missing.obj"),
        "{e}"
    );
    assert!(matches!(
        load_mesh(Path::new("x.dxf"), MeshOptions::default()),
        Err(MeshReadError::UnknownFormat { .. })
    ));
    std::fs::remove_dir_all(&dir).ok();
}

fn off_files(dir: &Path, out: &mut Vec<PathBuf>) {
    let Ok(entries) = std::fs::read_dir(dir) else {
        return;
    };
    let mut entries: Vec<_> = entries.flatten().map(|e| e.path()).collect();
    entries.sort();
    for p in entries {
        if p.is_dir() {
            off_files(&p, out);
        } else if p.extension().is_some_and(|e| e == "off") {
            out.push(p);
        }
    }
}

/// The polyhedra of the Debian package `geomview` (installed by `.ci/run`).
#[test]
fn geomview_polyhedra() {
    let root = Path::new("/usr/share/geomview");
    assert!(
        root.exists(),
        "/usr/share/geomview is missing: apt-get install geomview (.ci/run installs it)"
    );
    let mut files = Vec::new();
    off_files(root, &mut files);
    assert!(files.len() >= 10, "{files:?}");
    let mut planned = Vec::new();
    for path in &files {
        match load_mesh(path, MeshOptions::default()) {
            Err(e) => {
                // Every failure is a clear, located message, never a panic.
                let msg = e.to_string();
                assert!(msg.starts_with(&path.display().to_string()), "{msg}");
                eprintln!("{msg}");
            }
            Ok(mesh) => {
                let faces = faces_of(&mesh, 0.5);
                let opts = |method| PlanOptions {
                    top_k: 10,
                    kinds: KindFilter::All,
                    method,
                    ..PlanOptions::default()
                };
                let pruned = plan(&faces, &opts(SearchMethod::Pruned));
                let full = plan(&faces, &opts(SearchMethod::Exhaustive));
                assert_eq!(pruned.grasps, full.grasps, "{}", path.display());
                for g in &pruned.grasps {
                    assert_eq!(verify_grasp(&faces, g), Ok(()));
                }
                eprintln!(
                    "{}: {} triangles, {} faces, {} grasps, best {:.4}",
                    path.display(),
                    mesh.triangles().len(),
                    faces.faces.len(),
                    pruned.grasps.len(),
                    pruned.grasps.first().map_or(0.0, |g| g.min_width())
                );
                planned.push((
                    path.file_name().unwrap().to_string_lossy().to_string(),
                    faces,
                    pruned,
                ));
            }
        }
    }
    let get = |name: &str| {
        planned
            .iter()
            .find(|p| p.0 == name)
            .unwrap_or_else(|| panic!("{name} did not load"))
    };
    // cube.off: a rotated cube of edge 2·1.632993/√2 = 2.309401: opposite faces, width μ·edge.
    let (_, faces, result) = get("cube.off");
    assert_eq!(faces.faces.len(), 6);
    assert_eq!(result.grasps.len(), 3);
    for g in &result.grasps {
        assert!(
            (g.min_width() - 0.5 * 2.309401).abs() < 1e-5,
            "{}",
            g.min_width()
        );
    }
    // The other Platonic solids: dodecahedron and icosahedron have parallel opposite faces,
    // the tetrahedron has no pair within 2·atan 0.5 ≈ 53° of opposite.
    for name in ["dodec.off", "icosa.off", "octa.off"] {
        let (_, faces, found) = get(name);
        assert!(!found.grasps.is_empty(), "{name}");
        assert!(faces.faces.len() >= 8);
    }
    assert!(get("tetra.off").2.grasps.is_empty());

    // The open ones plan with --allow-open (normals as given), every grasp still verified.
    let mut open = 0;
    for path in &files {
        if let Err(MeshReadError::Invalid {
            source: MeshError::OpenEdge { .. },
            ..
        }) = load_mesh(path, MeshOptions::default())
        {
            let mesh = load_mesh(
                path,
                MeshOptions {
                    allow_open: true,
                    ..MeshOptions::default()
                },
            )
            .unwrap();
            assert!(mesh.shells().iter().any(|s| !s.closed));
            let faces = faces_of(&mesh, 0.5);
            for g in &plan(&faces, &PlanOptions::default()).grasps {
                assert_eq!(verify_grasp(&faces, g), Ok(()), "{}", path.display());
            }
            open += 1;
        }
    }
    assert!(open >= 2, "{open}");
}

#[test]
fn scene_ply_reads_back() {
    let raw = parse(off_cube("OFF", "").as_bytes(), MeshFormat::Off).unwrap();
    let mesh = validate(raw).unwrap();
    let faces = FaceSet::build(&mesh, &FaceOptions::default()).unwrap();
    let plan = plan(&faces, &PlanOptions::default());
    let scene = fcgrasp::spatial::scene(&mesh, &plan.grasps);
    let mut out = Vec::new();
    write_scene_ply(&mut out, &scene).unwrap();
    let back = parse(&out, MeshFormat::Ply).unwrap();
    assert_eq!(back.positions.len(), scene.positions.len());
    assert_eq!(back.triangles, scene.triangles);
}

#[test]
fn rotated_cube_in_float32_stl_still_has_six_planar_faces() {
    // f32 rounding moves the corners off the exact planes by ~1e-7 relative: the coplanar merge
    // (tolerance 1e-6 of the scale) must still see six square faces.
    let rot = glam::DMat3::from_axis_angle(glam::DVec3::new(0.3, -0.5, 0.8).normalize(), 0.7);
    let tris: Vec<[[f32; 3]; 3]> = stl_triangles()
        .into_iter()
        .map(|t| {
            t.map(|v| {
                (rot * glam::DVec3::new(v[0] as f64, v[1] as f64, v[2] as f64) * 37.0
                    + glam::DVec3::splat(1000.0))
                .to_array()
                .map(|c| c as f32)
            })
        })
        .collect();
    let mesh = validate(parse(&binary_stl(&tris), MeshFormat::Stl).unwrap()).unwrap();
    let faces = faces_of(&mesh, 0.5);
    assert_eq!(faces.faces.len(), 6);
    let plan = plan(&faces, &PlanOptions::default());
    assert_eq!(plan.grasps.len(), 3);
    for g in &plan.grasps {
        assert!(
            (g.min_width() - 0.5 * 37.0).abs() < 1e-3,
            "{}",
            g.min_width()
        );
        assert_eq!(verify_grasp(&faces, g), Ok(()));
    }
}

/// The message of a read error and the line it names (`None` for errors of the whole file).
fn line_error(bytes: &[u8], format: MeshFormat) -> (Option<usize>, String) {
    let e = parse(bytes, format).unwrap_err();
    let line = match &e {
        MeshReadError::Line { line, .. } => Some(*line),
        _ => None,
    };
    (line, e.to_string())
}

#[test]
fn header_counts_do_not_size_allocations() {
    // Without the bound these abort (capacity overflow or out of memory).
    let ply = b"ply\nformat binary_little_endian 1.0\nelement vertex 3000000000\nproperty float x\nproperty float y\nproperty float z\nend_header\n";
    let e = parse(ply, MeshFormat::Ply).unwrap_err();
    assert!(matches!(e, MeshReadError::Parse { .. }), "{e}");
    let msg = e.to_string();
    assert!(
        msg.contains("3000000000 `vertex` records") && msg.contains("hold at most 0"),
        "{msg}"
    );
    let ascii = String::from_utf8_lossy(ply).replace("binary_little_endian", "ascii") + "0 0 0\n";
    let msg = parse(ascii.as_bytes(), MeshFormat::Ply)
        .unwrap_err()
        .to_string();
    assert!(msg.contains("hold at most 1"), "{msg}");
    // An element without properties and a huge count holds no bytes: skipped, not looped over.
    let empty = "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\nelement nothing 18446744073709551615\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n";
    assert_eq!(
        parse(empty.as_bytes(), MeshFormat::Ply).unwrap().triangles,
        vec![[0, 1, 2]]
    );

    let e = parse(b"OFF\n10000000000 1 0\n", MeshFormat::Off).unwrap_err();
    assert!(matches!(e, MeshReadError::Parse { .. }), "{e}");
    assert!(
        e.to_string()
            .contains("the file ends after 0 of 10000000000 vertices"),
        "{e}"
    );
    // A face whose vertex count is the largest integer (n + 1 overflowed).
    let (line, msg) = line_error(
        b"OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n18446744073709551615 0 1 2\n",
        MeshFormat::Off,
    );
    assert_eq!(line, Some(6), "{msg}");
    assert!(msg.contains("face 0: 18446744073709551615 vertex indices announced, 3 given"));

    // Binary STL: the count is checked against the file length before anything is read.
    let mut stl = binary_stl(&stl_triangles());
    stl[80..84].copy_from_slice(&u32::MAX.to_le_bytes());
    let msg = parse(&stl, MeshFormat::Stl).unwrap_err().to_string();
    assert!(
        msg.contains("announces 4294967295 triangles") && msg.contains("12 complete triangles"),
        "{msg}"
    );
}

#[test]
fn ascii_stl_reads_every_solid_block() {
    let tris = stl_triangles();
    let two = ascii_stl("solid a\n", &tris[..5]) + &ascii_stl("solid b\n", &tris[5..]);
    let raw = parse(two.as_bytes(), MeshFormat::Stl).unwrap();
    assert_eq!(raw.triangles.len(), 12);
    assert!(validate(raw).unwrap().shells()[0].closed);
    // A block left open or a block inside a block is an error naming its line.
    let open = ascii_stl("solid a\n", &tris).replace("endsolid cube\n", "");
    assert_eq!(line_error(open.as_bytes(), MeshFormat::Stl).0, Some(1));
    let nested = format!("solid a\n{two}");
    let (line, msg) = line_error(nested.as_bytes(), MeshFormat::Stl);
    assert_eq!(line, Some(2), "{msg}");
    assert!(msg.contains("missing `endsolid`"), "{msg}");
}

#[test]
fn ascii_stl_is_recognised_in_every_spelling() {
    let tris = stl_triangles();
    let plain = ascii_stl("solid cube\n", &tris);
    for text in [
        ascii_stl("", &tris),
        plain.to_uppercase(),
        format!("\u{feff}{plain}"),
        format!("\u{feff}  \n{}", ascii_stl("", &tris).to_uppercase()),
    ] {
        let raw = parse(text.as_bytes(), MeshFormat::Stl)
            .unwrap_or_else(|e| panic!("{e}\n{}", &text[..60]));
        assert_eq!(raw.triangles.len(), 12);
        assert!(validate(raw).unwrap().shells()[0].closed);
    }
    // A binary file whose header reads like ASCII is binary when its size is 84 + 50 n.
    let mut binary = binary_stl(&tris);
    binary[..19].copy_from_slice(b"solid x\nfacet norma");
    let raw = parse(&binary, MeshFormat::Stl).unwrap();
    assert_eq!(raw.triangles.len(), 12);
    // Text that is no STL: the binary reading says how ASCII files start.
    let msg = parse(
        b"hello, this is not an STL file at all, just some text long enough to have a header....",
        MeshFormat::Stl,
    )
    .unwrap_err()
    .to_string();
    assert!(msg.contains("starts with `solid` or `facet`"), "{msg}");
}

#[test]
fn ascii_stl_errors_name_the_line() {
    let text = ascii_stl("solid cube\n", &stl_triangles());
    // Line 4 is the first facet's first vertex.
    for (bad, expected) in [
        ("  vertex 0 0 x\n", "`x` is not a number"),
        (
            "  vertex 0 0 1e39\n",
            "`1e39` is not a finite 32-bit number",
        ),
        ("  vertex 0 0\n", "expected `vertex x y z`"),
        ("  vertices 0 0 0\n", "expected `vertex x y z`"),
    ] {
        let mut lines: Vec<&str> = text.split_inclusive('\n').collect();
        lines[3] = bad;
        let (line, msg) = line_error(lines.concat().as_bytes(), MeshFormat::Stl);
        assert_eq!(line, Some(4), "{msg}");
        assert!(msg.contains(expected), "{msg}");
    }
    let cut = &text[..text.find("endloop").unwrap()];
    let (line, msg) = line_error(cut.as_bytes(), MeshFormat::Stl);
    assert_eq!(line, Some(2), "{msg}");
    assert!(msg.contains("the file ends inside this facet"), "{msg}");
}

/// A cube of triangles in OBJ, `extra` lines inserted after the vertices (line 9 on).
fn obj_cube(extra: &str) -> String {
    let (corners, quads) = cube();
    let mut s: String = corners
        .iter()
        .map(|v| format!("v {} {} {}\n", v[0], v[1], v[2]))
        .collect();
    s += extra;
    for q in quads {
        s += &format!("f {} {} {} {}\n", q[0] + 1, q[1] + 1, q[2] + 1, q[3] + 1);
    }
    s
}

#[test]
fn obj_errors_name_the_line() {
    assert_eq!(
        parse(obj_cube("").as_bytes(), MeshFormat::Obj)
            .unwrap()
            .triangles
            .len(),
        12
    );
    // Lines inserted after the vertices (`\n` a line break, `BAD` an invalid byte), the line
    // the error names, and what it says.
    const CASES: &str = r"
        f 1 2                | 9  | at least 3 vertices, this one has 2
        \nf 1                | 10 | at least 3 vertices, this one has 1
        f                    | 9  | this one has 0
        f 1 2 9              | 9  | vertex index 9 is out of range (8 vertices)
        f 1 2 -9             | 9  | index -9 is out of range (only 8 vertices
        f 1 0 2              | 9  | index 0 (OBJ indices start at 1)
        f 1 2 3/x            | 9  | `x` is not an index
        f 1 2 3/1/1/1        | 9  | expected v, v/vt, v//vn or v/vt/vn
        vt 0 0\nf 1/1 2/2 3/1 | 10 | texture index 2 is out of range
        v 1 2                | 9  | expected a vertex `v x y z`
        v 1 2 z              | 9  | `z` is not a number
        v 1 2 3 0            | 9  | vertex weight w is 0
        vn 0 0               | 9  | expected a normal `vn x y z`
        # café\n# BAD        | 10 | not UTF-8 text (invalid byte at column 3)";
    for case in CASES.lines().skip(1) {
        let [extra, line, expected] = [0, 1, 2].map(|k| case.split('|').nth(k).unwrap().trim());
        let extra = extra.replace("\\n", "\n") + "\n";
        let line: usize = line.parse().unwrap();
        let mut bytes = obj_cube(&extra).into_bytes();
        if let Some(at) = bytes.windows(3).position(|w| w == b"BAD") {
            // An invalid byte in a comment, after valid UTF-8.
            bytes.splice(at..at + 3, [0xff]);
        }
        let e = parse(&bytes, MeshFormat::Obj).unwrap_err();
        assert!(matches!(e, MeshReadError::Line { .. }), "{extra:?}: {e}");
        let (got, msg) = line_error(&bytes, MeshFormat::Obj);
        assert_eq!(got, Some(line), "{extra:?}: {msg}");
        assert!(msg.contains(expected), "{extra:?}: {msg}");
        assert!(msg.starts_with("test.mesh: line "), "{msg}");
    }
    // Forward references within a group are tobj's (and accepted); after the group ends, not.
    let ahead = "o a\nf 1 2 3\nv 0 0 0\nv 1 0 0\nv 0 1 0\n";
    assert_eq!(
        parse(ahead.as_bytes(), MeshFormat::Obj).unwrap().triangles,
        vec![[0, 1, 2]]
    );
    let late = "o a\nf 1 2 4\nv 0 0 0\nv 1 0 0\nv 0 1 0\no b\nv 0 0 1\nf 1 2 4\n";
    let (line, msg) = line_error(late.as_bytes(), MeshFormat::Obj);
    assert_eq!(line, Some(2), "{msg}");
    assert!(
        msg.contains("index 4 is out of range (3 vertices)"),
        "{msg}"
    );
}

#[test]
fn obj_polylines_and_points_are_not_faces() {
    // tobj reads a three-point polyline as a triangle; it is no surface.
    let with_lines = obj_cube("l 1 2 3\nl 1 8\np 1\n");
    let raw = parse(with_lines.as_bytes(), MeshFormat::Obj).unwrap();
    let plain = parse(obj_cube("").as_bytes(), MeshFormat::Obj).unwrap();
    assert_eq!(raw, plain);
}

#[test]
fn ply_element_declared_twice_is_an_error() {
    // Found by fuzzing: the second `vertex` element, with one property, was read with the
    // first one's x, y, z positions (an index out of bounds).
    let text = "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\nproperty float z\nelement vertex 1\nproperty uchar red\nend_header\n0 0 0\n1\n";
    let (line, msg) = line_error(text.as_bytes(), MeshFormat::Ply);
    assert_eq!(line, Some(7), "{msg}");
    assert!(msg.ends_with("element `vertex` is declared twice"), "{msg}");
}
