//! Plan reports: the text table for people and the JSON document for programs.
//!
//! The JSON field names are a contract other tools read:
//!
//! ```json
//! {"grasps": [{"kind": "squeeze", "min_width": 0.5, "max_width": 0.5,
//!              "aperture": 1, "mu_required": 0, "epsilon": 0.27735, "axis_offset": 0,
//!              "unique": false, "reachable": true, "obstacle": null,
//!              "contacts": [{"ring": 0, "edge": 0, "region": [[0.25, 0], [0.75, 0]],
//!                            "point": [0.5, 0], "width": 0.5, "friction": 0.5}, …]}, …],
//!  "stats": {"edges": 4, "edge_pairs": 6, "pairs_evaluated": 6, "elapsed_ms": 0.01},
//!  "notes": ["ring 0 was reversed so that the material lies on the left of its edges"]}
//! ```
//!
//! Ring 0 is the outer ring, ring r ≥ 1 is hole r − 1; `edge` is the input edge (of that ring)
//! on which the region starts; `region` is [start, end] in the input ring's direction and
//! `point` its midpoint. Grasps are sorted best first by the `--rank` order: `width` (default)
//! larger smaller width, then larger larger width; `epsilon` larger ε; `mu` smaller
//! `mu_required`; `offset` smaller `axis_offset` (ties by the widths).
//!
//! Quality measures of the centre grasp (both fingers at the `point`s, **p** and **q**):
//! * `aperture` = |**q** − **p**|, the finger opening;
//! * `mu_required`: the smallest friction coefficient, common to both contacts, at which the
//!   centre pair is force-closure; `null` stands for +∞ (JSON has no infinity), which a reported
//!   grasp does not have in practice;
//! * `epsilon`: the Ferrari–Canny L1 measure of two hard fingers with friction: the radius of the
//!   largest origin-centred ball in the convex hull of the four primitive wrenches
//!   (f_x, f_y, τ/L), the forces **n** ± μ**u** (unit normal component, cone edges), torques
//!   τ = (**c** − **o**) × **f** about the area centroid **o**, L the object's largest
//!   centroid-to-vertex distance (`Polygon::max_radius`). 0 when not force-closure;
//! * `axis_offset`: the distance from the area centroid to the grasp axis (line **p q**).
//!
//! Reachability (`fcgrasp::planar::reach`): fingers are disks of radius r (`--finger-radius`,
//! 0 = points) centred at **c** − r**n** (outside the material). A squeeze grasp closes along
//! its axis from the open gripper (`--max-aperture`, or twice the object's size, apart); an
//! expand grasp opens from the midpoint of its contacts. The grasp is `"reachable": true` when
//! the disks sweep to both contact points, and to every region end with the other finger at its
//! point, without touching the object. Otherwise `"reachable": false` and `"obstacle"` names
//! the first hit: `{"finger": 0 | 1 (index in "contacts"), "ring": r, "edge": k (input edge of
//! that ring), "point": [x, y] (the point of that edge nearest the finger's path)}`;
//! `"obstacle"` is `null` for a reachable grasp (always present, so the keys are the same for
//! every grasp).
//!
//! With `--max-aperture` / `--min-aperture` every contact pair of the two regions is within the
//! limits: the regions are shrunk about their centres by a common factor (conservative: a
//! narrower but differently placed pair is not searched, and an edge pair whose centre grasp
//! violates a limit is dropped; see `fcgrasp::planar::aperture`).

use std::fmt::Write as _;

use fcgrasp::planar::Obstacle;
use fcgrasp::planar::{ContactRegion, Grasp, Plan, PlanOptions, PolygonNote, Reach};
use fcgrasp::{DVec2, GraspQuality, Gripper, Ranking};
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
    #[serde(flatten)]
    pub quality: QualityJson,
    pub unique: bool,
    pub reachable: bool,
    /// `None` (JSON `null`) when reachable.
    pub obstacle: Option<ObstacleJson>,
    pub contacts: [ContactJson; 2],
}

/// The quality measures of a grasp's centre contacts, polygon or mesh.
#[derive(Debug, Serialize)]
pub struct QualityJson {
    pub aperture: f64,
    /// `None` (JSON `null`) for +∞.
    pub mu_required: Option<f64>,
    pub epsilon: f64,
    pub axis_offset: f64,
}

impl From<&GraspQuality> for QualityJson {
    fn from(q: &GraspQuality) -> QualityJson {
        QualityJson {
            aperture: q.aperture,
            mu_required: Some(q.mu_required).filter(|m| m.is_finite()),
            epsilon: q.epsilon,
            axis_offset: q.axis_offset,
        }
    }
}

#[derive(Debug, Serialize)]
pub struct ObstacleJson {
    pub finger: usize,
    pub ring: usize,
    pub edge: usize,
    pub point: [f64; 2],
}

impl From<&Obstacle> for ObstacleJson {
    fn from(o: &Obstacle) -> ObstacleJson {
        ObstacleJson {
            finger: o.finger,
            ring: o.ring,
            edge: o.edge,
            point: xy(o.point),
        }
    }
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
            quality: QualityJson::from(&g.quality),
            unique: g.unique,
            reachable: g.reach.is_reachable(),
            obstacle: match &g.reach {
                Reach::Reachable => None,
                Reach::Blocked(o) => Some(ObstacleJson::from(o)),
            },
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

/// The sentence printed when the search finds nothing: [`NO_GRASP`], and when gripper limits
/// or `--reachable-only` applied, that they did.
pub fn no_grasp_sentence(options: &PlanOptions) -> String {
    no_grasp_within(&options.gripper, options.reachable_only)
}

/// [`NO_GRASP`], and when the gripper's aperture limits or `--reachable-only` applied, that
/// they did.
pub fn no_grasp_within(g: &Gripper, reachable_only: bool) -> String {
    if g.limits_aperture() || reachable_only {
        format!("{NO_GRASP} within the gripper's limits")
    } else {
        NO_GRASP.to_string()
    }
}

/// The quality line of each grasp (aperture, μ required, ε, offset, reach), indented by
/// `indent` spaces, its labelled values aligned across grasps.
pub fn quality_lines(grasps: &[(GraspQuality, String)], indent: usize) -> Vec<String> {
    let cells: Vec<[String; 5]> = grasps
        .iter()
        .map(|(q, reach)| {
            [
                fmt_num(q.aperture),
                if q.mu_required.is_finite() {
                    fmt_num(q.mu_required)
                } else {
                    "∞".to_string()
                },
                fmt_num(q.epsilon),
                fmt_num(q.axis_offset),
                reach.clone(),
            ]
        })
        .collect();
    let labels = ["aperture", "μ req", "ε", "offset", "reach"];
    let mut widths = [0usize; 5];
    for row in &cells {
        for (w, cell) in widths.iter_mut().zip(row) {
            *w = (*w).max(cell.chars().count());
        }
    }
    cells
        .iter()
        .map(|row| {
            let mut s = " ".repeat(indent);
            for (i, cell) in row.iter().enumerate() {
                if i > 0 {
                    s.push_str("   ");
                }
                s.push_str(labels[i]);
                s.push(' ');
                s.push_str(cell);
                s.extend(std::iter::repeat_n(' ', widths[i] - cell.chars().count()));
            }
            s.trim_end().to_string()
        })
        .collect()
}

/// The order of the report, for the title line.
pub fn ranking_name(rank: Ranking) -> &'static str {
    match rank {
        Ranking::Width => "region widths",
        Ranking::Epsilon => "largest ε",
        Ranking::MuRequired => "least μ required",
        Ranking::AxisOffset => "smallest axis offset",
    }
}

/// The gripper, for people: `finger radius 0.4, aperture ≤ 5`; `None` for the default.
pub fn gripper_summary(g: &Gripper) -> Option<String> {
    let mut parts = Vec::new();
    if g.finger_radius > 0.0 {
        parts.push(format!("finger radius {}", fmt_num(g.finger_radius)));
    } else {
        parts.push("point fingers".to_string());
    }
    match (g.min_aperture.filter(|&w| w > 0.0), g.max_aperture) {
        (Some(w), Some(big)) => parts.push(format!("aperture {} to {}", fmt_num(w), fmt_num(big))),
        (Some(w), None) => parts.push(format!("aperture ≥ {}", fmt_num(w))),
        (None, Some(big)) => parts.push(format!("aperture ≤ {}", fmt_num(big))),
        (None, None) => {}
    }
    (*g != Gripper::default()).then(|| parts.join(", "))
}

/// `first` or `second`: a finger (0 or 1, the grasp's contact rows) for people.
pub fn finger_name(finger: usize) -> &'static str {
    if finger == 0 {
        "first"
    } else {
        "second"
    }
}

/// Why a grasp is not reachable, for people: `second finger hits ring 0, edge 5 near (1, 3)`
/// (first and second as the grasp's contact rows; JSON's `"finger"` 0 and 1).
pub fn obstacle_text(o: &Obstacle, scale: f64) -> String {
    format!(
        "{} finger hits ring {}, edge {} near {}",
        finger_name(o.finger),
        o.ring,
        o.edge,
        fmt_point(o.point, scale)
    )
}

/// The text report: a title line, the table (per grasp one row per contact and a line of
/// quality measures) and the stats. `scale` is the object's size
/// ([`fcgrasp::planar::Polygon::scale`]), for showing coordinates.
pub fn plan_text(title: &str, plan: &Plan, scale: f64, options: &PlanOptions) -> String {
    let mut out = String::new();
    if plan.grasps.is_empty() {
        let _ = writeln!(out, "{title}: {}", no_grasp_sentence(options));
    } else {
        let n = plan.grasps.len();
        let _ = writeln!(
            out,
            "{title}: {n} force-closure grasp{}, best first by {}",
            if n == 1 { "" } else { "s" },
            ranking_name(options.rank)
        );
        if let Some(g) = gripper_summary(&options.gripper) {
            let _ = writeln!(out, "gripper: {g}");
        }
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
        let line = |cells: &[&str]| crate::table::align_row(cells, &widths, &left);
        let quality = quality_lines(
            &plan
                .grasps
                .iter()
                .map(|g| {
                    let reach = match &g.reach {
                        Reach::Reachable => "yes".to_string(),
                        Reach::Blocked(o) => format!("no, {}", obstacle_text(o, scale)),
                    };
                    (g.quality, reach)
                })
                .collect::<Vec<_>>(),
            widths[0] + 2,
        );
        let _ = writeln!(out, "{}", line(&header));
        let rule: Vec<String> = widths.iter().map(|&w| "-".repeat(w)).collect();
        let _ = writeln!(
            out,
            "{}",
            line(&rule.iter().map(String::as_str).collect::<Vec<_>>())
        );
        for (k, row) in rows.iter().enumerate() {
            let _ = writeln!(
                out,
                "{}",
                line(&row.iter().map(String::as_str).collect::<Vec<_>>())
            );
            if k % 2 == 1 {
                let _ = writeln!(out, "{}", quality[k / 2]);
            }
        }
        let _ = writeln!(out);
        let _ = writeln!(
            out,
            "Each fingertip may be placed anywhere in its region (ring 0 = outer boundary, ring r = hole r-1; \
             edge k runs from vertex k to k+1)."
        );
        let _ = writeln!(
            out,
            "At the points: aperture = finger opening, μ req = least friction that holds, \
             ε = Ferrari-Canny quality (larger is better), offset = centroid to grasp axis, \
             reach = whether the fingers get there without hitting the object."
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
    use fcgrasp::planar::{plan, PlanOptions, Polygon};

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
        let text = plan_text("square.json", &p, 2.0, &PlanOptions::default());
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
    fn infinite_mu_is_null_and_obstacles_are_reported() {
        let (_, p) = square_plan();
        let mut blocked = p.clone();
        let o = Obstacle {
            finger: 1,
            ring: 0,
            edge: 3,
            point: DVec2::new(0.0, 1.5),
        };
        blocked.grasps[0].quality.mu_required = f64::INFINITY;
        blocked.grasps[0].reach = Reach::Blocked(o);
        let doc = serde_json::to_value(plan_json(&blocked, &[])).unwrap();
        let (g, h) = (&doc["grasps"][0], &doc["grasps"][1]);
        assert_eq!(g["mu_required"], serde_json::Value::Null);
        assert_eq!(g["reachable"], false);
        assert_eq!(
            g["obstacle"],
            serde_json::json!({"finger": 1, "ring": 0, "edge": 3, "point": [0.0, 1.5]})
        );
        assert_eq!(h["reachable"], true);
        assert_eq!(h["obstacle"], serde_json::Value::Null);
        assert_eq!(h["mu_required"], 0.0);
        assert_eq!(h["aperture"], 2.0);
        let text = plan_text("sq", &blocked, 2.0, &PlanOptions::default());
        let quality: Vec<&str> = text
            .lines()
            .filter(|l| l.trim_start().starts_with("aperture "))
            .collect();
        assert_eq!(quality.len(), 2, "one quality line per grasp: {text}");
        assert!(
            quality[0].contains("μ req ∞")
                && quality[0]
                    .ends_with("reach no, second finger hits ring 0, edge 3 near (0, 1.5)"),
            "{text}"
        );
        assert!(
            quality[1].contains("μ req 0 ") && quality[1].ends_with("reach yes"),
            "{text}"
        );
        // The labelled values line up across grasps (in characters).
        let column = |line: &str, label: &str| line[..line.find(label).unwrap()].chars().count();
        for label in ["μ req", "ε", "offset", "reach"] {
            assert_eq!(
                column(quality[0], label),
                column(quality[1], label),
                "{label}: {text}"
            );
        }
    }

    #[test]
    fn gripper_and_ranking_in_the_title() {
        let (_, p) = square_plan();
        let options = PlanOptions {
            rank: Ranking::Epsilon,
            gripper: Gripper::try_new(Some(5.0), Some(0.5), Some(0.25)).unwrap(),
            ..PlanOptions::default()
        };
        let text = plan_text("sq", &p, 2.0, &options);
        assert!(
            text.starts_with(
                "sq: 2 force-closure grasps, best first by largest ε\n\
                 gripper: finger radius 0.25, aperture 0.5 to 5\n"
            ),
            "{text}"
        );
        assert_eq!(gripper_summary(&Gripper::default()), None);
        let points = Gripper::try_new(None, Some(1.0), None).unwrap();
        assert_eq!(
            gripper_summary(&points).as_deref(),
            Some("point fingers, aperture ≥ 1")
        );
        let empty = Plan {
            grasps: vec![],
            stats: p.stats,
        };
        assert!(plan_text("sq", &empty, 2.0, &options)
            .starts_with(&format!("sq: {NO_GRASP} within the gripper's limits\n")));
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
        assert!(plan_text("t", &p, 1.0, &PlanOptions::default())
            .starts_with(&format!("t: {NO_GRASP}\n")));
    }
}
