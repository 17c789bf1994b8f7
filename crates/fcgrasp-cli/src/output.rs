//! Plan reports: the text table for people and the JSON document for programs.
//!
//! The JSON field names are a contract other tools read:
//!
//! ```json
//! {"grasps": [{"kind": "squeeze", "min_width": 0.5, "max_width": 0.5, "unique": false,
//!              "contacts": [{"ring": 0, "edge": 0, "region": [[0.25, 0], [0.75, 0]],
//!                            "point": [0.5, 0], "width": 0.5, "friction": 0.5}, …]}, …],
//!  "stats": {"edges": 4, "edge_pairs": 6, "pairs_evaluated": 6, "elapsed_ms": 0.01},
//!  "notes": ["ring 0 was reversed so that the material lies on the left of its edges"]}
//! ```
//!
//! Ring 0 is the outer ring, ring r ≥ 1 is hole r − 1; `edge` is the input edge (of that ring)
//! on which the region starts; `region` is [start, end] in the input ring's direction and
//! `point` its midpoint. Grasps are sorted best first: larger smaller width, then larger larger
//! width.

use std::fmt::Write as _;

use fcgrasp::{ContactRegion, DVec2, Grasp, Plan, PolygonNote};
use serde::Serialize;

/// The sentence printed when the search finds nothing.
pub const NO_GRASP: &str = "no force-closure grasp exists for this object with the given friction";

#[derive(Debug, Serialize)]
pub struct PlanJson {
    pub grasps: Vec<GraspJson>,
    pub stats: StatsJson,
    pub notes: Vec<String>,
}

#[derive(Debug, Serialize)]
pub struct GraspJson {
    pub kind: &'static str,
    pub min_width: f64,
    pub max_width: f64,
    pub unique: bool,
    pub contacts: [ContactJson; 2],
}

#[derive(Debug, Serialize)]
pub struct ContactJson {
    pub ring: usize,
    pub edge: usize,
    pub region: [[f64; 2]; 2],
    pub point: [f64; 2],
    pub width: f64,
    pub friction: f64,
}

#[derive(Debug, Serialize)]
pub struct StatsJson {
    pub edges: usize,
    pub edge_pairs: u64,
    pub pairs_evaluated: u64,
    pub elapsed_ms: f64,
}

fn xy(p: DVec2) -> [f64; 2] {
    [p.x, p.y]
}

impl From<&ContactRegion> for ContactJson {
    fn from(c: &ContactRegion) -> ContactJson {
        ContactJson {
            ring: c.ring,
            edge: c.input_edge,
            region: [xy(c.start), xy(c.end)],
            point: xy(c.midpoint()),
            width: c.width(),
            friction: c.friction,
        }
    }
}

impl From<&Grasp> for GraspJson {
    fn from(g: &Grasp) -> GraspJson {
        GraspJson {
            kind: g.kind.as_str(),
            min_width: g.min_width(),
            max_width: g.max_width(),
            unique: g.unique,
            contacts: [
                ContactJson::from(&g.contacts[0]),
                ContactJson::from(&g.contacts[1]),
            ],
        }
    }
}

/// The JSON document of a plan.
pub fn plan_json(plan: &Plan, notes: &[PolygonNote]) -> PlanJson {
    PlanJson {
        grasps: plan.grasps.iter().map(GraspJson::from).collect(),
        stats: StatsJson {
            edges: plan.stats.edges,
            edge_pairs: plan.stats.edge_pairs,
            pairs_evaluated: plan.stats.pairs_evaluated,
            elapsed_ms: plan.stats.elapsed.as_secs_f64() * 1e3,
        },
        notes: notes.iter().map(ToString::to_string).collect(),
    }
}

/// Puts every JSON list of plain numbers (such as a point `[x, y]`) of pretty-printed JSON on one
/// line: `[\n    1.5,\n    2\n  ]` becomes `[1.5, 2]`. Text inside strings is left alone.
pub fn compact_number_lists(pretty: &str) -> String {
    let bytes = pretty.as_bytes();
    let mut out = String::with_capacity(pretty.len());
    let mut i = 0;
    let mut in_string = false;
    while i < bytes.len() {
        let c = bytes[i];
        if in_string {
            if c == b'\\' {
                out.push_str(&pretty[i..i + 2]);
                i += 2;
                continue;
            }
            in_string = c != b'"';
        } else if c == b'"' {
            in_string = true;
        } else if c == b'[' {
            // A list of numbers only: no nested list, object or string before its end.
            if let Some(len) = pretty[i + 1..].find([']', '[', '{', '"']) {
                let inner = &pretty[i + 1..i + 1 + len];
                if bytes[i + 1 + len] == b']' && !inner.trim().is_empty() {
                    let items: Vec<&str> = inner.split(',').map(str::trim).collect();
                    out.push('[');
                    out.push_str(&items.join(", "));
                    out.push(']');
                    i += len + 2;
                    continue;
                }
            }
        }
        // Copy one whole UTF-8 character.
        let width = pretty[i..].chars().next().map_or(1, char::len_utf8);
        out.push_str(&pretty[i..i + width]);
        i += width;
    }
    out
}

/// A number for people: six significant digits, trailing zeros dropped, no `-0`.
pub fn fmt_num(x: f64) -> String {
    if x == 0.0 {
        return "0".to_string();
    }
    let magnitude = x.abs().log10().floor();
    let s = if (-4.0..9.0).contains(&magnitude) {
        let decimals = (5.0 - magnitude).max(0.0) as usize;
        let s = format!("{x:.decimals$}");
        if s.contains('.') {
            s.trim_end_matches('0').trim_end_matches('.').to_string()
        } else {
            s
        }
    } else {
        let s = format!("{x:.5e}");
        match s.split_once('e') {
            Some((mantissa, exponent)) if mantissa.contains('.') => {
                format!(
                    "{}e{exponent}",
                    mantissa.trim_end_matches('0').trim_end_matches('.')
                )
            }
            _ => s,
        }
    };
    if s == "-0" {
        "0".to_string()
    } else {
        s
    }
}

/// A coordinate for people: like [`fmt_num`], but shown as 0 when it is below 10⁻¹² of the
/// object's size `scale` (rounding noise, e.g. −4.5e133 on an object 10¹⁵⁰ wide).
fn fmt_coord(x: f64, scale: f64) -> String {
    if x.abs() <= 1e-12 * scale {
        "0".to_string()
    } else {
        fmt_num(x)
    }
}

fn fmt_point(p: DVec2, scale: f64) -> String {
    format!("({}, {})", fmt_coord(p.x, scale), fmt_coord(p.y, scale))
}

/// The text report: a title line, the table (two rows per grasp, one per contact) and the stats.
/// `scale` is the object's size ([`fcgrasp::Polygon::scale`]), for showing coordinates.
pub fn plan_text(title: &str, plan: &Plan, scale: f64) -> String {
    let mut out = String::new();
    if plan.grasps.is_empty() {
        let _ = writeln!(out, "{title}: {NO_GRASP}");
    } else {
        let n = plan.grasps.len();
        let _ = writeln!(
            out,
            "{title}: {n} force-closure grasp{}, best first",
            if n == 1 { "" } else { "s" }
        );
        let _ = writeln!(out);
        let header = [
            "rank",
            "kind",
            "min width",
            "max width",
            "unique",
            "ring",
            "edge",
            "region start",
            "region end",
            "point",
            "width",
            "μ",
        ];
        let mut rows: Vec<[String; 12]> = Vec::new();
        for (rank, g) in plan.grasps.iter().enumerate() {
            for (k, c) in g.contacts.iter().enumerate() {
                let first = k == 0;
                let grasp_cell = |s: String| if first { s } else { String::new() };
                rows.push([
                    grasp_cell((rank + 1).to_string()),
                    grasp_cell(g.kind.to_string()),
                    grasp_cell(fmt_num(g.min_width())),
                    grasp_cell(fmt_num(g.max_width())),
                    grasp_cell(if g.unique { "yes" } else { "no" }.to_string()),
                    c.ring.to_string(),
                    c.input_edge.to_string(),
                    fmt_point(c.start, scale),
                    fmt_point(c.end, scale),
                    fmt_point(c.midpoint(), scale),
                    fmt_num(c.width()),
                    fmt_num(c.friction),
                ]);
            }
        }
        let mut widths = header.map(|h| h.chars().count());
        for row in &rows {
            for (w, cell) in widths.iter_mut().zip(row) {
                *w = (*w).max(cell.chars().count());
            }
        }
        // Text columns left-aligned, numeric ones right-aligned.
        let left = [
            false, true, false, false, true, false, false, true, true, true, false, false,
        ];
        let line = |cells: &[&str]| {
            let mut s = String::new();
            for (i, cell) in cells.iter().enumerate() {
                let pad = widths[i] - cell.chars().count();
                if i > 0 {
                    s.push_str("  ");
                }
                if left[i] {
                    s.push_str(cell);
                    s.extend(std::iter::repeat_n(' ', pad));
                } else {
                    s.extend(std::iter::repeat_n(' ', pad));
                    s.push_str(cell);
                }
            }
            s.trim_end().to_string()
        };
        let _ = writeln!(out, "{}", line(&header));
        let rule: Vec<String> = widths.iter().map(|&w| "-".repeat(w)).collect();
        let _ = writeln!(
            out,
            "{}",
            line(&rule.iter().map(String::as_str).collect::<Vec<_>>())
        );
        for row in &rows {
            let _ = writeln!(
                out,
                "{}",
                line(&row.iter().map(String::as_str).collect::<Vec<_>>())
            );
        }
        let _ = writeln!(out);
        let _ = writeln!(
            out,
            "Each fingertip may be placed anywhere in its region (ring 0 = outer boundary, ring r = hole r-1; \
             edge k runs from vertex k to k+1)."
        );
    }
    let s = &plan.stats;
    let _ = writeln!(
        out,
        "stats: {} planning edges, {} edge pairs, {} evaluated, {} ms",
        s.edges,
        s.edge_pairs,
        s.pairs_evaluated,
        fmt_num(s.elapsed.as_secs_f64() * 1e3)
    );
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use fcgrasp::{plan, PlanOptions, Polygon};

    #[test]
    fn numbers_are_short_and_exact_enough() {
        assert_eq!(fmt_num(0.0), "0");
        assert_eq!(fmt_num(-0.0), "0");
        assert_eq!(fmt_num(0.5), "0.5");
        assert_eq!(fmt_num(2.0), "2");
        assert_eq!(fmt_num(1.0 / 3.0), "0.333333");
        assert_eq!(fmt_num(123.456789), "123.457");
        assert_eq!(fmt_num(-1e-12), "-1e-12");
        assert_eq!(fmt_num(-3.0000001e-7), "-3e-7");
        assert_eq!(fmt_num(1.234567e150), "1.23457e150");
        assert_eq!(fmt_num(5e-151), "5e-151");
        assert_eq!(fmt_coord(-4.5e133, 2e150), "0");
        assert_eq!(fmt_coord(0.25, 2.0), "0.25");
    }

    fn square_plan() -> (Polygon, Plan) {
        let square =
            Polygon::try_from_arrays(&[[0.0, 0.0], [2.0, 0.0], [2.0, 2.0], [0.0, 2.0]], &[], 0.25)
                .unwrap();
        let p = plan(&square, &PlanOptions::default());
        (square, p)
    }

    #[test]
    fn json_has_the_contract_names() {
        let (_, p) = square_plan();
        let doc =
            serde_json::to_value(plan_json(&p, &[PolygonNote::Reoriented { ring: 0 }])).unwrap();
        let g = &doc["grasps"][0];
        assert_eq!(g["kind"], "squeeze");
        assert!((g["min_width"].as_f64().unwrap() - 0.5).abs() < 1e-12);
        let c = &g["contacts"][0];
        for key in ["ring", "edge", "region", "point", "width", "friction"] {
            assert!(!c[key].is_null(), "missing {key}");
        }
        assert_eq!(c["friction"], 0.25);
        assert_eq!(doc["stats"]["edges"], 4);
        assert_eq!(doc["stats"]["edge_pairs"], 6);
        assert_eq!(
            doc["notes"][0],
            "ring 0 was reversed so that the material lies on the left of its edges"
        );
    }

    #[test]
    fn text_table_has_two_rows_per_grasp() {
        let (_, p) = square_plan();
        let text = plan_text("square.json", &p, 2.0);
        assert!(
            text.starts_with("square.json: 2 force-closure grasps, best first"),
            "{text}"
        );
        let rows: Vec<&str> = text
            .lines()
            .filter(|l| l.contains("(0") || l.contains("(2"))
            .collect();
        assert_eq!(rows.len(), 4, "{text}");
        assert!(rows[0].trim_start().starts_with("1  squeeze"), "{text}");
        assert!(
            text.contains("stats: 4 planning edges, 6 edge pairs"),
            "{text}"
        );
    }

    #[test]
    fn number_lists_go_on_one_line() {
        let doc = serde_json::json!({"point": [1.5, -2], "region": [[0, 0], [1, 1e-7]], "notes": ["a [1,\n 2] \"q\" μ"], "empty": []});
        let pretty = serde_json::to_string_pretty(&doc).unwrap();
        let compact = compact_number_lists(&pretty);
        assert!(compact.contains("\"point\": [1.5, -2]"), "{compact}");
        assert!(compact.contains("[0, 0],"), "{compact}");
        let back: serde_json::Value = serde_json::from_str(&compact).unwrap();
        assert_eq!(back, doc);
    }

    #[test]
    fn empty_plan_says_so() {
        let tri =
            Polygon::try_from_arrays(&[[0.0, 0.0], [1.0, 0.0], [0.0, 1.0]], &[], 0.0).unwrap();
        let p = plan(&tri, &PlanOptions::default());
        assert!(p.grasps.is_empty());
        assert!(plan_text("t", &p, 1.0).starts_with(&format!("t: {NO_GRASP}\n")));
    }
}
