//! The `fcgrasp` binary end to end: exit codes, messages, reports and pictures.

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

use serde_json::Value;

const NO_GRASP: &str = "no force-closure grasp exists for this object with the given friction";

fn data(name: &str) -> String {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("tests/data")
        .join(name)
        .display()
        .to_string()
}

/// A scratch directory of its own for each test.
fn scratch(test: &str) -> PathBuf {
    let dir = PathBuf::from(env!("CARGO_TARGET_TMPDIR"))
        .join("cli")
        .join(test);
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

fn write(dir: &Path, name: &str, contents: &[u8]) -> String {
    let path = dir.join(name);
    std::fs::write(&path, contents).unwrap();
    path.display().to_string()
}

fn run_in(dir: Option<&Path>, args: &[&str]) -> Output {
    let mut cmd = Command::new(env!("CARGO_BIN_EXE_fcgrasp"));
    cmd.args(args);
    if let Some(dir) = dir {
        cmd.current_dir(dir);
    }
    cmd.output().expect("the binary runs")
}

fn run(args: &[&str]) -> Output {
    run_in(None, args)
}

fn stdout(out: &Output) -> String {
    String::from_utf8(out.stdout.clone()).unwrap()
}

fn stderr(out: &Output) -> String {
    String::from_utf8(out.stderr.clone()).unwrap()
}

fn json(out: &Output) -> Value {
    assert_eq!(out.status.code(), Some(0), "stderr: {}", stderr(out));
    serde_json::from_slice(&out.stdout).expect("stdout is JSON")
}

/// Runs `plan` on a file with `contents` and returns the single error line, checking exit
/// status 1, that nothing went to stdout and that the line names the file.
fn plan_error(test: &str, contents: &str) -> String {
    let dir = scratch(test);
    let file = write(&dir, "part.json", contents.as_bytes());
    let out = run(&["plan", &file]);
    assert_eq!(
        out.status.code(),
        Some(1),
        "{test}: stderr {}",
        stderr(&out)
    );
    assert!(out.stdout.is_empty(), "{test}: stdout {}", stdout(&out));
    let err = stderr(&out);
    assert_eq!(err.lines().count(), 1, "{test}: one line expected: {err}");
    let prefix = format!("fcgrasp: error: {file}: ");
    assert!(err.starts_with(&prefix), "{test}: {err}");
    err.trim_end()[prefix.len()..].to_string()
}

const TRIANGLE: &str = "[[0,0],[4,0],[0,4]]";

// ---------------------------------------------------------------- file and syntax errors

#[test]
fn missing_file() {
    let dir = scratch("missing_file");
    let file = dir.join("nope.json").display().to_string();
    let out = run(&["plan", &file]);
    assert_eq!(out.status.code(), Some(1));
    assert_eq!(
        stderr(&out),
        format!("fcgrasp: error: {file}: no such file\n")
    );
}

#[test]
fn directory_instead_of_file() {
    let dir = scratch("directory_instead_of_file");
    let path = dir.display().to_string();
    let out = run(&["plan", &path]);
    assert_eq!(out.status.code(), Some(1));
    assert!(
        stderr(&out).starts_with(&format!("fcgrasp: error: {path}: ")),
        "{}",
        stderr(&out)
    );
    assert_eq!(stderr(&out).lines().count(), 1);
}

#[test]
fn empty_and_blank_files() {
    for (i, contents) in ["", "  \n\t\n"].iter().enumerate() {
        let msg = plan_error(&format!("empty_{i}"), contents);
        assert_eq!(
            msg,
            "the file is empty (expected a JSON object with an \"outer\" ring)"
        );
    }
}

#[test]
fn invalid_json_names_line_and_column() {
    let msg = plan_error("invalid_json", "{\"outer\": [[0, 0],\n  [1, 0] [0, 1]]}");
    assert!(msg.starts_with("invalid JSON: "), "{msg}");
    assert!(msg.ends_with("at line 2 column 10"), "{msg}");
    let msg = plan_error("truncated_json", "{\"outer\": [[0, 0],");
    assert!(msg.starts_with("invalid JSON: EOF while parsing"), "{msg}");
    assert!(msg.contains("line 1 column"), "{msg}");
}

#[test]
fn not_utf8() {
    let dir = scratch("not_utf8");
    let file = write(&dir, "part.json", b"{\"outer\": \xff}");
    let out = run(&["plan", &file]);
    assert_eq!(out.status.code(), Some(1));
    assert!(stderr(&out).contains("not UTF-8 text"), "{}", stderr(&out));
}

// ---------------------------------------------------------------- wrong shape

#[test]
fn wrong_shapes_say_where() {
    let cases = [
        ("top_list", "[[0,0],[1,0],[0,1]]".to_string(), "expected a JSON object with an \"outer\" ring, found a list of 3 values"),
        ("no_outer", "{\"holes\": []}".to_string(), "missing field \"outer\" (the outer ring, a list of [x, y] points)"),
        ("outer_number", "{\"outer\": 5}".to_string(), "ring 0 (\"outer\"): expected a list of [x, y] points, found the number 5"),
        (
            "outer_flat",
            "{\"outer\": [0, 0, 1, 0, 0, 1]}".to_string(),
            "ring 0 (\"outer\"), vertex 0: expected a point [x, y], found the number 0",
        ),
        (
            "three_numbers",
            "{\"outer\": [[0,0],[1,0],[0,1,2]]}".to_string(),
            "ring 0 (\"outer\"), vertex 2: expected a point [x, y], found a list of 3 values",
        ),
        (
            "string_coordinate",
            format!("{{\"outer\": {TRIANGLE}, \"holes\": [[[1,1],[\"2\",1],[1,2]]]}}"),
            "ring 1 (holes[0]), vertex 1: x coordinate must be a number, found the string \"2\"",
        ),
        (
            "holes_object",
            format!("{{\"outer\": {TRIANGLE}, \"holes\": {{\"a\": 1}}}}"),
            "\"holes\": expected a list of rings (each a list of [x, y] points), found an object",
        ),
        (
            "friction_string",
            format!("{{\"outer\": {TRIANGLE}, \"friction\": \"0.5\"}}"),
            "\"friction\": expected a number or an object {\"outer\": [μ per edge], \"holes\": [[μ per edge], ...]}, found the string \"0.5\"",
        ),
        (
            "friction_list",
            format!("{{\"outer\": {TRIANGLE}, \"friction\": [0.5, 0.5, 0.5]}}"),
            "\"friction\": expected a number or an object {\"outer\": [μ per edge], \"holes\": [[μ per edge], ...]}, found a list of 3 values",
        ),
        (
            "friction_entry",
            format!("{{\"outer\": {TRIANGLE}, \"friction\": {{\"outer\": [0.5, null, 0.5]}}}}"),
            "friction of ring 0, edge 1: expected a number, found null",
        ),
        (
            "friction_negative",
            format!("{{\"outer\": {TRIANGLE}, \"friction\": -0.5}}"),
            "\"friction\": -0.5 must be a finite, non-negative number",
        ),
        (
            "friction_huge",
            format!("{{\"outer\": {TRIANGLE}, \"friction\": 1e999}}"),
            "\"friction\": 1e+999 must be a finite, non-negative number",
        ),
    ];
    for (name, contents, want) in cases {
        assert_eq!(plan_error(name, &contents), want, "case {name}");
    }
}

#[test]
fn unknown_top_level_fields_are_ignored() {
    let dir = scratch("unknown_fields");
    let file = write(
        &dir,
        "part.json",
        br#"{"name": "plate", "units": "mm", "outer": [[0,0],[2,0],[2,2],[0,2]]}"#,
    );
    let doc = json(&run(&["plan", &file, "--format", "json"]));
    assert_eq!(doc["grasps"].as_array().unwrap().len(), 2);
}

// ---------------------------------------------------------------- every PolygonError variant

#[test]
fn every_polygon_error_variant() {
    let square = "[[0,0],[10,0],[10,10],[0,10]]";
    let cases = [
        ("too_few", "{\"outer\": [[0,0],[1,0],[1,0]]}".to_string(), "ring 0: 2 distinct vertices, at least 3 are needed"),
        (
            "not_finite",
            format!("{{\"outer\": {square}, \"holes\": [[[1,1],[1,2],[2,2],[1e999,1]]]}}"),
            "ring 1, vertex 3: coordinate is not finite",
        ),
        (
            "not_finite_negative",
            "{\"outer\": [[0,0],[-1e400,0],[0,1]]}".to_string(),
            "ring 0, vertex 1: coordinate is not finite",
        ),
        ("zero_area", "{\"outer\": [[0,0],[1,1],[3,3]]}".to_string(), "ring 0: zero area (all vertices are collinear)"),
        (
            "self_intersection",
            "{\"outer\": [[0,0],[2,2],[2,0],[0,2]]}".to_string(),
            "ring 0: edge 0 and edge 2 intersect (the ring is not simple)",
        ),
        (
            "rings_intersect",
            format!("{{\"outer\": {square}, \"holes\": [[[5,5],[15,5],[15,6],[5,6]]]}}"),
            "intersect (rings must be disjoint)",
        ),
        (
            "hole_outside",
            format!("{{\"outer\": {square}, \"holes\": [[[20,20],[21,20],[21,21]]]}}"),
            "ring 1: the hole lies outside the outer ring",
        ),
        (
            "hole_inside_hole",
            format!("{{\"outer\": {square}, \"holes\": [[[1,1],[9,1],[9,9],[1,9]], [[4,4],[5,4],[5,5]]]}}"),
            "ring 2: the hole lies inside hole ring 1",
        ),
        (
            "invalid_friction",
            format!("{{\"outer\": {square}, \"friction\": {{\"outer\": [0.5, -0.2, 0.5, 0.5]}}}}"),
            "ring 0, edge 1: friction coefficient -0.2 must be finite and non-negative",
        ),
        (
            "invalid_friction_huge",
            format!("{{\"outer\": {square}, \"friction\": {{\"outer\": [0.5, 0.5, 1e999, 0.5]}}}}"),
            "ring 0, edge 2: friction coefficient inf must be finite and non-negative",
        ),
        (
            "friction_count",
            format!("{{\"outer\": {square}, \"friction\": {{\"outer\": [0.5, 0.5, 0.5]}}}}"),
            "ring 0: 3 friction coefficients for 4 edges",
        ),
        (
            "friction_hole_count",
            format!(
                "{{\"outer\": {square}, \"holes\": [[[1,1],[1,2],[2,2]]], \"friction\": {{\"outer\": [0.5, 0.5, 0.5, 0.5]}}}}"
            ),
            "friction is given for 0 holes, but the polygon has 1",
        ),
    ];
    for (name, contents, want) in cases {
        let msg = plan_error(name, &contents);
        if name == "rings_intersect" {
            assert!(
                msg.starts_with("ring 0 edge ")
                    && msg.contains(" and ring 1 edge ")
                    && msg.ends_with(want),
                "{msg}"
            );
        } else {
            assert_eq!(msg, want, "case {name}");
        }
    }
}

// ---------------------------------------------------------------- usage errors

#[test]
fn usage_errors_exit_2() {
    let square = data("square.json");
    let cases: [&[&str]; 9] = [
        &["plan"],
        &["plan", &square, "--friction", "-1"],
        &["plan", &square, "--friction", "lots"],
        &["plan", &square, "--kind", "pinch"],
        &["plan", &square, "--format", "xml"],
        &["plan", &square, "--top", "0"],
        &["plan", &square, "--threads", "0"],
        &["plan", &square, "--bogus"],
        &["frobnicate"],
    ];
    for args in cases {
        let out = run(args);
        assert_eq!(out.status.code(), Some(2), "{args:?}: {}", stderr(&out));
        assert!(stderr(&out).contains("error"), "{args:?}");
        assert!(!stderr(&out).contains("panicked"), "{args:?}");
    }
    let out = run(&["plan", &square, "--friction", "-1"]);
    assert!(
        stderr(&out).contains("must be finite and non-negative"),
        "{}",
        stderr(&out)
    );
}

#[test]
fn help_and_version_exit_0() {
    let out = run(&["--help"]);
    assert_eq!(out.status.code(), Some(0));
    assert!(stdout(&out).contains("plan") && stdout(&out).contains("demo"));
    let out = run(&["plan", "--help"]);
    assert!(stdout(&out).contains("--exhaustive") && stdout(&out).contains("--threads"));
}

// ---------------------------------------------------------------- reports

#[test]
fn json_report_of_a_square() {
    let doc = json(&run(&[
        "plan",
        &data("square.json"),
        "--friction",
        "0.3",
        "--format",
        "json",
    ]));
    let keys = |v: &Value| {
        let mut k: Vec<String> = v.as_object().unwrap().keys().cloned().collect();
        k.sort();
        k
    };
    assert_eq!(keys(&doc), ["grasps", "notes", "stats"]);
    assert_eq!(
        keys(&doc["stats"]),
        ["edge_pairs", "edges", "elapsed_ms", "pairs_evaluated"]
    );
    assert_eq!(doc["stats"]["edges"], 4);
    assert_eq!(doc["stats"]["edge_pairs"], 6);
    assert!(doc["stats"]["elapsed_ms"].as_f64().unwrap() >= 0.0);
    assert!(doc["stats"]["pairs_evaluated"].as_u64().unwrap() <= 6);
    let grasps = doc["grasps"].as_array().unwrap();
    // Only the two pairs of opposite sides hold (μ < 1: adjacent sides fail Criterion 1).
    assert_eq!(grasps.len(), 2);
    for g in grasps {
        assert_eq!(
            keys(g),
            [
                "aperture",
                "axis_offset",
                "contacts",
                "epsilon",
                "kind",
                "max_width",
                "min_width",
                "mu_required",
                "obstacle",
                "reachable",
                "unique"
            ]
        );
        // Centre grasp across opposite sides through the centre: opening 2, no friction
        // needed, axis through the centroid; point fingers reach it.
        assert!((g["aperture"].as_f64().unwrap() - 2.0).abs() < 1e-12, "{g}");
        assert!(g["mu_required"].as_f64().unwrap().abs() < 1e-12, "{g}");
        assert!(g["axis_offset"].as_f64().unwrap().abs() < 1e-12, "{g}");
        assert!(g["epsilon"].as_f64().unwrap() > 0.0, "{g}");
        assert_eq!(g["reachable"], true);
        assert_eq!(g["obstacle"], Value::Null);
        assert_eq!(g["kind"], "squeeze");
        // Opposite sides of a square: the fingers may slip by μ·side.
        assert!(
            (g["min_width"].as_f64().unwrap() - 0.3 * 2.0).abs() < 1e-12,
            "{g}"
        );
        assert!(
            (g["max_width"].as_f64().unwrap() - 0.6).abs() < 1e-12,
            "{g}"
        );
        assert_eq!(g["unique"], false, "parallel sides: the pair may slide");
        let contacts = g["contacts"].as_array().unwrap();
        assert_eq!(contacts.len(), 2);
        let mut edges = Vec::new();
        for c in contacts {
            assert_eq!(
                keys(c),
                ["edge", "friction", "point", "region", "ring", "width"]
            );
            assert_eq!(c["ring"], 0);
            assert_eq!(c["friction"], 0.3);
            let xy = |v: &Value| [v[0].as_f64().unwrap(), v[1].as_f64().unwrap()];
            let [s, e] = [xy(&c["region"][0]), xy(&c["region"][1])];
            let p = xy(&c["point"]);
            assert!(
                (p[0] - (s[0] + e[0]) / 2.0).abs() < 1e-12
                    && (p[1] - (s[1] + e[1]) / 2.0).abs() < 1e-12
            );
            let w = ((e[0] - s[0]).powi(2) + (e[1] - s[1]).powi(2)).sqrt();
            assert!((c["width"].as_f64().unwrap() - w).abs() < 1e-12);
            edges.push(c["edge"].as_u64().unwrap());
            // The region lies on the input edge it names (edge k: vertex k to k + 1).
            let corners = [[0.0, 0.0], [2.0, 0.0], [2.0, 2.0], [0.0, 2.0]];
            let k = c["edge"].as_u64().unwrap() as usize;
            let (a, b) = (corners[k], corners[(k + 1) % 4]);
            for q in [s, e] {
                let cross = (b[0] - a[0]) * (q[1] - a[1]) - (b[1] - a[1]) * (q[0] - a[0]);
                assert!(cross.abs() < 1e-12, "{q:?} not on edge {k}");
            }
        }
        edges.sort();
        assert!(edges == [0, 2] || edges == [1, 3], "{edges:?}");
    }
    assert!(doc["notes"].as_array().unwrap().is_empty());
}

#[test]
fn json_grasps_are_sorted_best_first() {
    let doc = json(&run(&[
        "plan",
        &data("plate_hole.json"),
        "--format",
        "json",
        "--top",
        "50",
    ]));
    let grasps = doc["grasps"].as_array().unwrap();
    assert!(grasps.len() > 4);
    let key = |g: &Value| {
        (
            g["min_width"].as_f64().unwrap(),
            g["max_width"].as_f64().unwrap(),
        )
    };
    for pair in grasps.windows(2) {
        let (a, b) = (key(&pair[0]), key(&pair[1]));
        assert!(
            a.0 > b.0 || (a.0 == b.0 && a.1 >= b.1),
            "{a:?} before {b:?}"
        );
    }
    for g in grasps {
        let widths: Vec<f64> = g["contacts"]
            .as_array()
            .unwrap()
            .iter()
            .map(|c| c["width"].as_f64().unwrap())
            .collect();
        assert_eq!(key(g), (widths[0].min(widths[1]), widths[0].max(widths[1])));
    }
}

#[test]
fn top_limits_the_report() {
    let doc = json(&run(&[
        "plan",
        &data("plate_hole.json"),
        "--format",
        "json",
        "--top",
        "3",
    ]));
    assert_eq!(doc["grasps"].as_array().unwrap().len(), 3);
}

#[test]
fn text_report_has_the_table_and_stats() {
    let out = run(&["plan", &data("square.json"), "--friction", "0.3"]);
    assert_eq!(out.status.code(), Some(0));
    let text = stdout(&out);
    let file = data("square.json");
    assert!(
        text.starts_with(&format!("{file}: 2 force-closure grasps, best first")),
        "{text}"
    );
    let header = text
        .lines()
        .find(|l| l.starts_with("rank"))
        .expect("a header row");
    for column in [
        "kind",
        "min width",
        "max width",
        "ring",
        "edge",
        "region start",
        "region end",
        "point",
        "width",
        "μ",
    ] {
        assert!(header.contains(column), "missing column {column}: {header}");
    }
    let rows: Vec<&str> = text
        .lines()
        .filter(|l| l.contains(") ") && l.contains("0.3"))
        .collect();
    assert_eq!(rows.len(), 4, "two rows per grasp: {text}");
    assert!(rows[0].trim_start().starts_with("1  squeeze"), "{text}");
    assert!(rows[2].trim_start().starts_with("2  squeeze"), "{text}");
    assert!(
        rows.iter().all(|r| r.contains("0.6")),
        "region width μ·side: {text}"
    );
    assert!(
        text.lines()
            .any(|l| l.starts_with("stats: 4 planning edges, 6 edge pairs, ")),
        "{text}"
    );
    assert!(stderr(&out).is_empty());
}

#[test]
fn default_friction_is_one_half() {
    let doc = json(&run(&["plan", &data("square.json"), "--format", "json"]));
    assert_eq!(doc["grasps"][0]["contacts"][0]["friction"], 0.5);
    assert!((doc["grasps"][0]["min_width"].as_f64().unwrap() - 1.0).abs() < 1e-12);
}

#[test]
fn file_friction_wins_over_the_option_with_a_note() {
    let file = data("plate_hole.json");
    let out = run(&["plan", &file, "--friction", "0.9", "--format", "json"]);
    let doc = json(&out);
    assert!(doc["grasps"]
        .as_array()
        .unwrap()
        .iter()
        .all(|g| g["contacts"][0]["friction"] == 0.4));
    assert_eq!(
        stderr(&out),
        format!("fcgrasp: note: {file}: the file gives friction; --friction 0.9 is not used\n")
    );
}

#[test]
fn per_edge_friction_reaches_the_contacts() {
    let doc = json(&run(&["plan", &data("per_edge.json"), "--format", "json"]));
    let grasps = doc["grasps"].as_array().unwrap();
    assert_eq!(grasps.len(), 2, "{doc}");
    // Short sides (μ = 0.8, 4 apart): end to end, whole sides.
    let best = &grasps[0];
    assert!((best["min_width"].as_f64().unwrap() - 1.0).abs() < 1e-12);
    let mut edges: Vec<u64> = best["contacts"]
        .as_array()
        .unwrap()
        .iter()
        .map(|c| c["edge"].as_u64().unwrap())
        .collect();
    edges.sort();
    assert_eq!(edges, [1, 3]);
    assert!(best["contacts"]
        .as_array()
        .unwrap()
        .iter()
        .all(|c| c["friction"] == 0.8));
    // Long sides (μ = 0.2 and 0.3, 1 apart): the smaller cone decides, 0.2 · 1.
    let second = &grasps[1];
    assert!(
        (second["min_width"].as_f64().unwrap() - 0.2).abs() < 1e-12,
        "{second}"
    );
    let mut mus: Vec<f64> = second["contacts"]
        .as_array()
        .unwrap()
        .iter()
        .map(|c| c["friction"].as_f64().unwrap())
        .collect();
    mus.sort_by(f64::total_cmp);
    assert_eq!(mus, [0.2, 0.3]);
}

#[test]
fn notes_go_to_stderr_and_json() {
    let file = data("clockwise_repeated.json");
    let out = run(&["plan", &file, "--format", "json"]);
    let doc = json(&out);
    let err = stderr(&out);
    let want_repeat = "ring 0, vertex 3 repeats the previous vertex and was dropped";
    let want_reversed = "ring 0 was reversed so that the material lies on the left of its edges";
    assert!(
        err.lines()
            .any(|l| l == format!("fcgrasp: note: {file}: {want_repeat}")),
        "{err}"
    );
    assert!(
        err.lines()
            .any(|l| l == format!("fcgrasp: note: {file}: {want_reversed}")),
        "{err}"
    );
    let notes: Vec<&str> = doc["notes"]
        .as_array()
        .unwrap()
        .iter()
        .map(|n| n.as_str().unwrap())
        .collect();
    assert!(
        notes.contains(&want_repeat) && notes.contains(&want_reversed),
        "{notes:?}"
    );
    // Edges are named in the input's terms: the 3 × 4 rectangle's sides are input edges 0, 1,
    // 3 and 4 (edge 2 has length zero), and region ends follow the input direction.
    let corners = [[0.0, 0.0], [0.0, 3.0], [4.0, 3.0], [4.0, 3.0], [4.0, 0.0]];
    for g in doc["grasps"].as_array().unwrap() {
        for c in g["contacts"].as_array().unwrap() {
            let k = c["edge"].as_u64().unwrap() as usize;
            assert_ne!(k, 2);
            let (a, b) = (corners[k], corners[(k + 1) % 5]);
            let s = [
                c["region"][0][0].as_f64().unwrap(),
                c["region"][0][1].as_f64().unwrap(),
            ];
            let e = [
                c["region"][1][0].as_f64().unwrap(),
                c["region"][1][1].as_f64().unwrap(),
            ];
            let along = |q: [f64; 2]| (q[0] - a[0]) * (b[0] - a[0]) + (q[1] - a[1]) * (b[1] - a[1]);
            assert!(
                along(s) <= along(e),
                "region runs in the input direction of edge {k}"
            );
        }
    }
}

#[test]
fn kind_filters() {
    let file = data("plate_hole.json");
    let all = json(&run(&["plan", &file, "--format", "json", "--top", "100"]));
    let kinds: Vec<&str> = all["grasps"]
        .as_array()
        .unwrap()
        .iter()
        .map(|g| g["kind"].as_str().unwrap())
        .collect();
    assert!(kinds.contains(&"squeeze") && kinds.contains(&"expand"));
    for kind in ["expand", "squeeze"] {
        let doc = json(&run(&[
            "plan", &file, "--format", "json", "--kind", kind, "--top", "100",
        ]));
        let grasps = doc["grasps"].as_array().unwrap();
        assert!(!grasps.is_empty());
        assert!(grasps.iter().all(|g| g["kind"] == kind), "{kind}: {doc}");
        assert_eq!(grasps.len(), kinds.iter().filter(|k| **k == kind).count());
        if kind == "expand" {
            // Expand grasps press on the hole's walls (ring 1).
            assert!(grasps.iter().all(|g| g["contacts"]
                .as_array()
                .unwrap()
                .iter()
                .all(|c| c["ring"] == 1)));
            // The 2 × 2 hole, μ = 0.4: opposite walls, regions μ·2 = 0.8 wide.
            assert!((grasps[0]["min_width"].as_f64().unwrap() - 0.8).abs() < 1e-12);
        }
    }
}

#[test]
fn exhaustive_and_threads_do_not_change_the_grasps() {
    let file = data("plate_hole.json");
    let base = json(&run(&["plan", &file, "--format", "json", "--top", "20"]));
    for extra in [
        &["--exhaustive"][..],
        &["--threads", "1"],
        &["--threads", "3"],
        &["--exhaustive", "--threads", "2"],
    ] {
        let mut args = vec!["plan", file.as_str(), "--format", "json", "--top", "20"];
        args.extend_from_slice(extra);
        let doc = json(&run(&args));
        assert_eq!(doc["grasps"], base["grasps"], "{extra:?}");
        if extra.contains(&"--exhaustive") {
            assert_eq!(doc["stats"]["pairs_evaluated"], doc["stats"]["edge_pairs"]);
        }
    }
}

#[test]
fn no_grasp_is_a_valid_answer() {
    let file = data("square.json");
    let out = run(&["plan", &file, "--friction", "0"]);
    assert_eq!(out.status.code(), Some(0));
    let text = stdout(&out);
    assert!(text.starts_with(&format!("{file}: {NO_GRASP}\n")), "{text}");
    assert!(text.contains("stats: 4 planning edges"));
    let doc = json(&run(&[
        "plan",
        &file,
        "--friction",
        "0",
        "--format",
        "json",
    ]));
    assert_eq!(doc["grasps"], Value::Array(vec![]));
    assert_eq!(doc["stats"]["edges"], 4);
}

// ---------------------------------------------------------------- pictures

fn check_svg(svg: &str, regions: usize) {
    assert!(
        svg.starts_with("<svg xmlns=\"http://www.w3.org/2000/svg\""),
        "{}",
        &svg[..80.min(svg.len())]
    );
    assert!(svg.trim_end().ends_with("</svg>"));
    assert_eq!(svg.matches("<svg").count(), 1);
    assert_eq!(
        svg.matches("<g").count(),
        svg.matches("</g>").count(),
        "balanced groups"
    );
    assert!(svg.contains("fill-rule=\"evenodd\""));
    assert_eq!(svg.matches("class=\"region\"").count(), regions);
    assert_eq!(svg.matches("class=\"contact\"").count(), regions);
    assert_eq!(svg.matches("class=\"friction-cone\"").count(), regions);
    assert!(
        !svg.contains("NaN") && !svg.contains("inf"),
        "finite coordinates only"
    );
}

#[test]
fn plan_writes_a_picture() {
    let dir = scratch("plan_writes_a_picture");
    let svg_path = dir.join("plate.svg").display().to_string();
    let out = run(&[
        "plan",
        &data("plate_hole.json"),
        "--top",
        "5",
        "--svg",
        &svg_path,
    ]);
    assert_eq!(out.status.code(), Some(0), "{}", stderr(&out));
    let svg = std::fs::read_to_string(&svg_path).unwrap();
    check_svg(&svg, 10);
    assert_eq!(svg.matches("class=\"grasp-cone\"").count(), 1);
    assert!(svg.contains("friction μ = 0.4"));
    // JSON on stdout stays clean when a picture is written.
    let doc = json(&run(&[
        "plan",
        &data("plate_hole.json"),
        "--format",
        "json",
        "--svg",
        &svg_path,
    ]));
    assert!(doc["grasps"].is_array());
}

#[test]
fn picture_of_no_grasp() {
    let dir = scratch("picture_of_no_grasp");
    let svg_path = dir.join("none.svg").display().to_string();
    let out = run(&[
        "plan",
        &data("square.json"),
        "--friction",
        "0",
        "--svg",
        &svg_path,
    ]);
    assert_eq!(out.status.code(), Some(0));
    let svg = std::fs::read_to_string(&svg_path).unwrap();
    check_svg(&svg, 0);
    assert!(svg.contains("no force-closure grasp exists"));
}

#[test]
fn unwritable_picture_is_an_error() {
    let dir = scratch("unwritable_picture");
    let svg_path = dir.join("no/such/dir/out.svg").display().to_string();
    let out = run(&["plan", &data("square.json"), "--svg", &svg_path]);
    assert_eq!(out.status.code(), Some(1));
    assert_eq!(
        stderr(&out),
        format!("fcgrasp: error: {svg_path}: cannot write: no such file\n")
    );
}

#[test]
fn demo_plans_and_writes_demo_svg() {
    let dir = scratch("demo");
    let out = run_in(Some(&dir), &["demo"]);
    assert_eq!(out.status.code(), Some(0), "{}", stderr(&out));
    let text = stdout(&out);
    assert!(
        text.starts_with("demo: Z-shaped plate with a hole: 6 force-closure grasps, best first"),
        "{text}"
    );
    assert!(text.lines().any(|l| l.starts_with("rank")));
    let kinds: Vec<&str> = text
        .lines()
        .filter_map(|l| l.split_whitespace().nth(1))
        .filter(|k| *k == "squeeze" || *k == "expand")
        .collect();
    assert!(
        kinds.contains(&"squeeze") && kinds.contains(&"expand"),
        "both kinds: {text}"
    );
    assert!(
        text.contains("do not intersect, yet grasp 1 holds the plate on AB and CD"),
        "{text}"
    );
    assert!(text.trim_end().ends_with("picture: demo.svg"));
    let svg =
        std::fs::read_to_string(dir.join("demo.svg")).expect("demo.svg in the current directory");
    check_svg(&svg, 12);
    for name in ["A", "B", "C", "D", "Δ1", "Δ2"] {
        assert!(svg.contains(&format!(">{name}</text>")), "label {name}");
    }
    assert_eq!(
        svg.matches("class=\"outline\"").count(),
        2,
        "Nguyen's triangles"
    );
    // The object path holds the outer ring and the hole.
    let object = svg
        .lines()
        .find(|l| l.contains("class=\"object\""))
        .unwrap();
    assert_eq!(object.matches('M').count(), 2);
}

#[test]
fn demo_json_and_options() {
    let dir = scratch("demo_json");
    let doc = json(&run_in(
        Some(&dir),
        &["demo", "--format", "json", "--top", "3", "--svg", "z.svg"],
    ));
    let grasps = doc["grasps"].as_array().unwrap();
    assert_eq!(grasps.len(), 3);
    // Grasp 1: AB (outer edge 0) and CD (outer edge 5), 2.75 wide each.
    let mut edges: Vec<u64> = grasps[0]["contacts"]
        .as_array()
        .unwrap()
        .iter()
        .map(|c| c["edge"].as_u64().unwrap())
        .collect();
    edges.sort();
    assert_eq!(edges, [0, 5]);
    assert!((grasps[0]["min_width"].as_f64().unwrap() - 2.75).abs() < 1e-9);
    assert_eq!(grasps[1]["kind"], "expand");
    assert!(dir.join("z.svg").exists() && !dir.join("demo.svg").exists());
}

// ---------------------------------------------------------------- generate

#[test]
fn generate_writes_plannable_deterministic_files() {
    let dir = scratch("generate");
    let a = dir.join("a.json").display().to_string();
    let b = dir.join("b.json").display().to_string();
    let c = dir.join("c.json").display().to_string();
    let gen = |seed: &str, out: &str| {
        run(&[
            "generate",
            "blob",
            "--edges",
            "200",
            "--seed",
            seed,
            "--holes",
            "2",
            "--hole-edges",
            "12",
            "-o",
            out,
        ])
    };
    let out = gen("7", &a);
    assert_eq!(out.status.code(), Some(0), "{}", stderr(&out));
    assert_eq!(
        stdout(&out),
        format!("wrote {a}: blob with 224 edges (2 holes)\n")
    );
    assert_eq!(gen("7", &b).status.code(), Some(0));
    assert_eq!(gen("8", &c).status.code(), Some(0));
    let (ta, tb, tc) = (
        std::fs::read(&a).unwrap(),
        std::fs::read(&b).unwrap(),
        std::fs::read(&c).unwrap(),
    );
    assert_eq!(ta, tb, "same seed, same file");
    assert_ne!(ta, tc, "another seed, another shape");
    let doc: Value = serde_json::from_slice(&ta).unwrap();
    assert_eq!(doc["outer"].as_array().unwrap().len(), 200);
    assert_eq!(doc["holes"].as_array().unwrap().len(), 2);
    assert_eq!(doc["generator"]["kind"], "blob");
    assert_eq!(doc["generator"]["seed"], 7);
    assert!(
        doc.get("friction").is_none(),
        "no friction unless asked for"
    );
    let plan = json(&run(&["plan", &a, "--format", "json", "--top", "5"]));
    assert_eq!(plan["stats"]["edges"].as_u64().unwrap(), 224);
    assert!(!plan["grasps"].as_array().unwrap().is_empty());
}

#[test]
fn generate_other_families_to_stdout() {
    for (kind, edges) in [("star", "12"), ("comb", "16"), ("regular", "9")] {
        let out = run(&[
            "generate",
            kind,
            "--edges",
            edges,
            "--friction",
            "0.4",
            "-o",
            "-",
        ]);
        assert_eq!(out.status.code(), Some(0), "{kind}: {}", stderr(&out));
        let doc: Value = serde_json::from_slice(&out.stdout).unwrap();
        assert_eq!(
            doc["outer"].as_array().unwrap().len(),
            edges.parse::<usize>().unwrap(),
            "{kind}"
        );
        assert_eq!(doc["friction"], 0.4);
    }
}

#[test]
fn generate_usage_errors_exit_2() {
    let dir = scratch("generate_usage");
    let out_file = dir.join("x.json").display().to_string();
    let cases: [(&[&str], &str); 5] = [
        (
            &["generate", "star", "--edges", "7", "-o", &out_file],
            "generate star: --edges 7: a star has 2 edges per spike",
        ),
        (
            &["generate", "comb", "--edges", "6", "-o", &out_file],
            "generate comb: --edges 6: a comb has 4 edges per tooth",
        ),
        (
            &[
                "generate", "regular", "--edges", "12", "--holes", "1", "-o", &out_file,
            ],
            "--holes is only supported for blob",
        ),
        (
            &["generate", "blob", "--edges", "2", "-o", &out_file],
            "at least 3 edges are needed",
        ),
        (
            &["generate", "triangle", "--edges", "3", "-o", &out_file],
            "invalid value 'triangle'",
        ),
    ];
    for (args, want) in cases {
        let out = run(args);
        assert_eq!(out.status.code(), Some(2), "{args:?}: {}", stderr(&out));
        assert!(stderr(&out).contains(want), "{args:?}: {}", stderr(&out));
    }
    assert!(
        !dir.join("x.json").exists(),
        "nothing written on a usage error"
    );
    let out = run(&["generate", "blob", "--edges", "10"]);
    assert_eq!(out.status.code(), Some(2), "-o is required");
}

#[test]
fn generate_to_an_unwritable_path() {
    let dir = scratch("generate_unwritable");
    let path = dir.join("missing/dir/x.json").display().to_string();
    let out = run(&["generate", "regular", "--edges", "5", "-o", &path]);
    assert_eq!(out.status.code(), Some(1));
    assert_eq!(
        stderr(&out),
        format!("fcgrasp: error: {path}: cannot write: no such file\n")
    );
}

// ---------------------------------------------------------------- robustness

#[test]
fn closed_stdout_is_not_a_panic() {
    use std::process::Stdio;
    for args in [
        &["demo", "--svg", "closed.svg"][..],
        &["generate", "regular", "--edges", "50", "-o", "-"],
    ] {
        let dir = scratch("closed_stdout");
        let mut child = Command::new(env!("CARGO_BIN_EXE_fcgrasp"))
            .args(args)
            .current_dir(&dir)
            .stdout(Stdio::piped())
            .stderr(Stdio::piped())
            .spawn()
            .unwrap();
        drop(child.stdout.take());
        let out = child.wait_with_output().unwrap();
        assert_eq!(out.status.code(), Some(0), "{args:?}: {}", stderr(&out));
        assert!(
            !stderr(&out).contains("panicked"),
            "{args:?}: {}",
            stderr(&out)
        );
    }
}

#[test]
fn extreme_scales_give_finite_pictures_and_readable_tables() {
    // Near the supported range: |x| ≤ 1e120 and object size ≥ 1e-120.
    for (name, s) in [("huge", 1e119), ("tiny", 1e-119)] {
        let dir = scratch(&format!("scale_{name}"));
        let ring = format!("[[{m},{m}],[{s},{m}],[{s},{s}],[{m},{s}]]", m = -s);
        let file = write(
            &dir,
            "part.json",
            format!("{{\"outer\": {ring}}}").as_bytes(),
        );
        let svg = dir.join("p.svg").display().to_string();
        let out = run(&["plan", &file, "--svg", &svg]);
        assert_eq!(out.status.code(), Some(0), "{name}: {}", stderr(&out));
        let text = stdout(&out);
        assert!(text.contains("2 force-closure grasps"), "{name}: {text}");
        // Midpoints of the centred regions are 0 up to rounding noise, and shown as 0.
        let first_row = text
            .lines()
            .find(|l| l.trim_start().starts_with("1  squeeze"))
            .unwrap();
        assert!(first_row.contains("(0, "), "{name}: {text}");
        check_svg(&std::fs::read_to_string(&svg).unwrap(), 4);
    }
}

// ---------------------------------------------------------------- independent re-check

type P = [f64; 2];

fn xy(v: &Value) -> P {
    [v[0].as_f64().unwrap(), v[1].as_f64().unwrap()]
}

fn sub(a: P, b: P) -> P {
    [a[0] - b[0], a[1] - b[1]]
}

fn dot(a: P, b: P) -> f64 {
    a[0] * b[0] + a[1] * b[1]
}

fn cross(a: P, b: P) -> f64 {
    a[0] * b[1] - a[1] * b[0]
}

/// Re-checks every grasp of a `plan --format json` report against the polygon file it came
/// from, by the definition and with nothing from the library: each region lies on the input
/// edge it names; for every pair of points (start, midpoint, end) of the two regions the
/// segment between them lies in both friction cones (pointing into the material for squeeze,
/// out of it for expand), strictly when a midpoint is involved, up to a relative 10⁻⁹ at the
/// end points, which lie on the cone boundary for optimal regions.
fn recheck(file: &str, report: &Value) -> usize {
    let doc: Value = serde_json::from_slice(&std::fs::read(file).unwrap()).unwrap();
    let mut rings: Vec<Vec<P>> = vec![doc["outer"].as_array().unwrap().iter().map(xy).collect()];
    if let Some(holes) = doc["holes"].as_array() {
        rings.extend(
            holes
                .iter()
                .map(|h| h.as_array().unwrap().iter().map(xy).collect()),
        );
    }
    let scale = rings[0]
        .iter()
        .flat_map(|p| p.iter())
        .fold(0.0f64, |m, c| m.max(c.abs()))
        .max(1e-300);
    let grasps = report["grasps"].as_array().unwrap();
    for g in grasps {
        let squeeze = match g["kind"].as_str().unwrap() {
            "squeeze" => true,
            "expand" => false,
            other => panic!("unknown kind {other}"),
        };
        let mut samples = Vec::new();
        let mut cones = Vec::new();
        for c in g["contacts"].as_array().unwrap() {
            let ring = &rings[c["ring"].as_u64().unwrap() as usize];
            let k = c["edge"].as_u64().unwrap() as usize;
            let (a, b) = (ring[k], ring[(k + 1) % ring.len()]);
            let len = dot(sub(b, a), sub(b, a)).sqrt();
            assert!(len > 0.0, "{file}: region on a zero-length edge {k}");
            let u = [(b[0] - a[0]) / len, (b[1] - a[1]) / len];
            // Material on the left of a counter-clockwise outer ring and of a clockwise hole.
            let area2: f64 = (0..ring.len())
                .map(|i| cross(ring[i], ring[(i + 1) % ring.len()]))
                .sum();
            let is_outer = std::ptr::eq(ring, &rings[0]);
            let left = (area2 > 0.0) == is_outer;
            let n = if left { [-u[1], u[0]] } else { [u[1], -u[0]] };
            let (s, e) = (xy(&c["region"][0]), xy(&c["region"][1]));
            for q in [s, e] {
                let t = dot(sub(q, a), u);
                assert!(
                    cross(u, sub(q, a)).abs() <= 1e-9 * scale,
                    "{file}: {q:?} off edge {k}"
                );
                assert!(
                    t >= -1e-9 * scale && t <= len + 1e-9 * scale,
                    "{file}: {q:?} beyond edge {k}"
                );
            }
            let mid = xy(&c["point"]);
            assert!(
                dot(
                    sub(mid, [(s[0] + e[0]) / 2.0, (s[1] + e[1]) / 2.0]),
                    [1.0, 1.0]
                )
                .abs()
                    <= 1e-12 * scale
            );
            samples.push([s, mid, e]);
            cones.push((u, n, c["friction"].as_f64().unwrap()));
        }
        // Margin of w in the cone (u, n, μ): μ (n·w) − |u·w|, relative to |w|.
        let margin =
            |(u, n, mu): (P, P, f64), w: P| (mu * dot(n, w) - dot(u, w).abs()) / dot(w, w).sqrt();
        for (i, p) in samples[0].iter().enumerate() {
            for (j, q) in samples[1].iter().enumerate() {
                let w = if squeeze { sub(*q, *p) } else { sub(*p, *q) };
                let m0 = margin(cones[0], w);
                let m1 = margin(cones[1], [-w[0], -w[1]]);
                if i == 1 || j == 1 {
                    assert!(
                        m0 > 0.0 && m1 > 0.0,
                        "{file}: {g}: pair ({i}, {j}) not strictly force-closure"
                    );
                } else {
                    assert!(
                        m0 >= -1e-9 && m1 >= -1e-9,
                        "{file}: {g}: corner pair ({i}, {j}) outside a cone"
                    );
                }
                // Pointing into the material at both contacts (not the opposite nappe).
                assert!(dot(cones[0].1, w) > 0.0 && dot(cones[1].1, [-w[0], -w[1]]) > 0.0);
            }
        }
    }
    grasps.len()
}

#[test]
fn every_reported_grasp_is_force_closure_by_an_independent_check() {
    let dir = scratch("recheck");
    let blob = dir.join("blob.json").display().to_string();
    let out = run(&[
        "generate",
        "blob",
        "--edges",
        "300",
        "--seed",
        "11",
        "--holes",
        "3",
        "--hole-edges",
        "9",
        "-o",
        &blob,
    ]);
    assert_eq!(out.status.code(), Some(0));
    let mixed = write(
        &dir,
        "mixed.json",
        br#"{"outer": [[0,0],[10,0],[10,6],[6,6],[6,3],[4,3],[4,6],[0,6]],
             "holes": [[[1,1],[1,2.5],[3,2.5],[3,1]], [[7,1],[9,1],[9,4],[7,4]]],
             "friction": {"outer": [0.3, 0.6, 0.2, 0.9, 0.4, 0.9, 0.25, 0.5], "holes": [[0.7, 0.1, 0.5, 0.8], [0.4, 0.4, 0.6, 0.3]]}}"#,
    );
    let mut total = 0;
    let mut kinds = std::collections::BTreeSet::new();
    for file in [
        data("plate_hole.json"),
        data("per_edge.json"),
        data("clockwise_repeated.json"),
        data("square.json"),
        blob,
        mixed,
    ] {
        for extra in [&["--kind", "all"][..], &["--exhaustive"]] {
            let mut args = vec!["plan", file.as_str(), "--format", "json", "--top", "60"];
            args.extend_from_slice(extra);
            let report = json(&run(&args));
            for g in report["grasps"].as_array().unwrap() {
                kinds.insert(g["kind"].as_str().unwrap().to_string());
            }
            total += recheck(&file, &report);
        }
    }
    assert!(total > 100, "{total} grasps checked");
    assert_eq!(kinds.len(), 2, "both kinds checked");
}
