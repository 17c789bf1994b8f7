//! Reports of a triangle-mesh plan: the text table for people and the JSON document for
//! programs.
//!
//! The JSON field names are a contract other tools read:
//!
//! ```json
//! {"grasps": [{"kind": "squeeze", "min_width": 0.5, "max_width": 0.5, "aperture": 1,
//!              "mu_required": 0, "epsilon": 0.05, "axis_offset": 0,
//!              "unique": false, "reachable": true, "obstacle": null,
//!              "contacts": [{"shell": 0, "face": 0, "triangles": [0, 1],
//!                            "region": [[0, 0.25, 0.5], [0, 0.75, 0.5]], "point": [0, 0.5, 0.5],
//!                            "normal": [-1, 0, 0], "width": 0.5, "friction": 0.5}, …]}, …],
//!  "stats": {"triangles": 12, "shells": 1, "faces": 6, "pieces": 6, "piece_pairs": 15,
//!            "pairs_evaluated": 3, "elapsed_ms": 0.05},
//!  "notes": ["welded 36 vertices into 8"]}
//! ```
//!
//! * `shell`: the connected component of the mesh (numbered by its lowest triangle);
//! * `face`: the planar face (a maximal set of edge-connected coplanar triangles), numbered
//!   in the order of its lowest triangle; `triangles`: its input triangles (0-based, in file
//!   order; a polygon of the file contributes consecutive triangles);
//! * `region`: the two end points of the contact segment on that face, `point` its midpoint
//!   (the contact of the grasp the regions define), `width` its length;
//! * `normal`: the outward unit normal of the face (inward is −`normal`, where a finger
//!   pushes); for a mesh accepted with `--allow-open`, the normal as the triangles give it;
//! * `aperture`: the distance between the two `point`s.
//!
//! Every contact pair, one point from each region, is force-closure for soft fingers: the
//! segment between them lies strictly inside both friction cones (half-angle atan μ about
//! −`normal`; paper, Theorem 3). Grasps are sorted best first by the `--rank` order: `width`
//! (default) larger smaller width, then larger larger width; `epsilon` larger ε; `mu` smaller
//! `mu_required`; `offset` smaller `axis_offset` (ties by the widths).
//!
//! Quality measures of the centre grasp (both fingers at the `point`s), as for polygons but in
//! space (`fcgrasp::spatial::quality`): `mu_required` (`null` for +∞), `axis_offset` (from the
//! shell's volume centroid, or area centroid for an open shell), and `epsilon`, the
//! Ferrari–Canny L1 measure of two soft fingers in the wrench space (**f**, **τ**/L) with
//! torques about that centroid, L the shell's maximum radius, each friction cone linearised by
//! an inscribed 4-sided pyramid, torsional friction γ = κ·μ·L (`--torsion κ`, default 0.1).
//!
//! Reachability (`fcgrasp::spatial::reach`): fingers are spheres of radius r (`--finger-radius`,
//! 0 = points) centred at **c** + r·`normal`; a squeeze closes along its axis from the open
//! gripper (`--max-aperture`, or twice the mesh's size, apart), an expand opens from the
//! midpoint of its contacts; checked at both points and at every region end. When blocked,
//! `"obstacle"` is `{"finger": 0 | 1, "triangle": t (input triangle, 0-based), "point": [x, y,
//! z] (its point nearest the finger's path)}`, else `null`. With `--max-aperture` /
//! `--min-aperture` the regions are shrunk about their centres so that every contact pair is
//! within the limits (conservative, see `fcgrasp::aperture`).

use std::fmt::Write as _;

use fcgrasp::spatial::{ContactRegion, Grasp, MeshNote, Plan, PlanOptions};
use fcgrasp::spatial::{Obstacle, Reach};
use glam::DVec3;
use serde::Serialize;

use crate::output::{
    finger_name, fmt_num, gripper_summary, no_grasp_within, quality_lines, ranking_name,
    QualityJson,
};

#[derive(Debug, Serialize)]
pub struct MeshPlanJson {
    pub grasps: Vec<MeshGraspJson>,
    pub stats: MeshStatsJson,
    pub notes: Vec<String>,
}

#[derive(Debug, Serialize)]
pub struct MeshGraspJson {
    pub kind: &'static str,
    pub min_width: f64,
    pub max_width: f64,
    #[serde(flatten)]
    pub quality: QualityJson,
    pub unique: bool,
    pub reachable: bool,
    /// `None` (JSON `null`) when reachable.
    pub obstacle: Option<MeshObstacleJson>,
    pub contacts: [MeshContactJson; 2],
}

#[derive(Debug, Serialize)]
pub struct MeshObstacleJson {
    pub finger: usize,
    pub triangle: usize,
    pub point: [f64; 3],
}

#[derive(Debug, Serialize)]
pub struct MeshContactJson {
    pub shell: usize,
    pub face: usize,
    pub triangles: Vec<usize>,
    pub region: [[f64; 3]; 2],
    pub point: [f64; 3],
    pub normal: [f64; 3],
    pub width: f64,
    pub friction: f64,
}

#[derive(Debug, Serialize)]
pub struct MeshStatsJson {
    pub triangles: usize,
    pub shells: usize,
    pub faces: usize,
    pub pieces: usize,
    pub piece_pairs: u64,
    pub pairs_evaluated: u64,
    pub elapsed_ms: f64,
}

fn xyz(p: DVec3) -> [f64; 3] {
    [p.x, p.y, p.z]
}

impl From<&ContactRegion> for MeshContactJson {
    fn from(c: &ContactRegion) -> MeshContactJson {
        MeshContactJson {
            shell: c.shell,
            face: c.face,
            triangles: c.triangles.clone(),
            region: c.region.map(xyz),
            point: xyz(c.point()),
            normal: xyz(c.normal),
            width: c.width(),
            friction: c.friction,
        }
    }
}

/// Distance between the two contact points.
pub fn aperture(g: &Grasp) -> f64 {
    g.quality.aperture
}

impl From<&Grasp> for MeshGraspJson {
    fn from(g: &Grasp) -> MeshGraspJson {
        MeshGraspJson {
            kind: g.kind.as_str(),
            min_width: g.min_width(),
            max_width: g.max_width(),
            quality: QualityJson::from(&g.quality),
            unique: g.unique,
            reachable: g.reach.is_reachable(),
            obstacle: match &g.reach {
                Reach::Reachable => None,
                Reach::Blocked(o) => Some(MeshObstacleJson {
                    finger: o.finger,
                    triangle: o.triangle,
                    point: xyz(o.point),
                }),
            },
            contacts: [
                MeshContactJson::from(&g.contacts[0]),
                MeshContactJson::from(&g.contacts[1]),
            ],
        }
    }
}

/// The JSON document of a mesh plan; `triangles` is the mesh's triangle count.
pub fn mesh_plan_json(plan: &Plan, triangles: usize, notes: &[MeshNote]) -> MeshPlanJson {
    let s = &plan.stats;
    MeshPlanJson {
        grasps: plan.grasps.iter().map(MeshGraspJson::from).collect(),
        stats: MeshStatsJson {
            triangles,
            shells: s.shells,
            faces: s.faces,
            pieces: s.pieces,
            piece_pairs: s.piece_pairs,
            pairs_evaluated: s.pairs_evaluated,
            elapsed_ms: s.elapsed.as_secs_f64() * 1e3,
        },
        notes: notes.iter().map(ToString::to_string).collect(),
    }
}

/// A coordinate for people: [`fmt_num`], 0 below 10⁻¹² of the mesh scale (rounding noise).
fn fmt_coord(x: f64, scale: f64) -> String {
    if x.abs() <= 1e-12 * scale {
        "0".to_string()
    } else {
        fmt_num(x)
    }
}

fn fmt_point(p: DVec3, scale: f64) -> String {
    format!(
        "({}, {}, {})",
        fmt_coord(p.x, scale),
        fmt_coord(p.y, scale),
        fmt_coord(p.z, scale)
    )
}

/// The text report of a mesh plan: a title line, the table (two rows per grasp, one per
/// contact) and the stats. `scale` is the mesh's size (bounding-box diagonal), for showing
/// coordinates; `triangles` its triangle count.
pub fn mesh_plan_text(
    title: &str,
    plan: &Plan,
    scale: f64,
    triangles: usize,
    options: &PlanOptions,
) -> String {
    let mut out = String::new();
    if plan.grasps.is_empty() {
        let sentence = no_grasp_within(&options.gripper, options.reachable_only);
        let _ = writeln!(out, "{title}: {sentence}");
    } else {
        let n = plan.grasps.len();
        let _ = writeln!(
            out,
            "{title}: {n} force-closure grasp{}, best first by {}",
            if n == 1 { "" } else { "s" },
            ranking_name(options.rank)
        );
        if let Some(g) = gripper_summary(&options.gripper) {
            let _ = writeln!(
                out,
                "gripper: {}",
                g.replace("finger radius", "sphere finger radius")
            );
        }
        let _ = writeln!(out);
        let header = [
            "rank",
            "kind",
            "min width",
            "max width",
            "unique",
            "shell",
            "face",
            "region start",
            "region end",
            "point",
            "normal",
            "width",
            "μ",
        ];
        let mut rows: Vec<[String; 13]> = Vec::new();
        for (rank, g) in plan.grasps.iter().enumerate() {
            for (k, c) in g.contacts.iter().enumerate() {
                let grasp_cell = |s: String| if k == 0 { s } else { String::new() };
                rows.push([
                    grasp_cell((rank + 1).to_string()),
                    grasp_cell(g.kind.to_string()),
                    grasp_cell(fmt_num(g.min_width())),
                    grasp_cell(fmt_num(g.max_width())),
                    grasp_cell(if g.unique { "yes" } else { "no" }.to_string()),
                    c.shell.to_string(),
                    c.face.to_string(),
                    fmt_point(c.region[0], scale),
                    fmt_point(c.region[1], scale),
                    fmt_point(c.point(), scale),
                    // A unit vector: its own scale.
                    fmt_point(c.normal, 1.0),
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
        let left = [
            false, true, false, false, true, false, false, true, true, true, true, false, false,
        ];
        let line = |cells: &[&str]| crate::table::align_row(cells, &widths, &left);
        let _ = writeln!(out, "{}", line(&header));
        let rule: Vec<String> = widths.iter().map(|&w| "-".repeat(w)).collect();
        let _ = writeln!(
            out,
            "{}",
            line(&rule.iter().map(String::as_str).collect::<Vec<_>>())
        );
        let indent = " ".repeat(widths[0] + 2);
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
        for (k, row) in rows.iter().enumerate() {
            let _ = writeln!(
                out,
                "{}",
                line(&row.iter().map(String::as_str).collect::<Vec<_>>())
            );
            if k % 2 == 1 {
                let g = &plan.grasps[k / 2];
                let tris = |c: &ContactRegion| triangle_list(&c.triangles);
                let _ = writeln!(out, "{}", quality[k / 2]);
                let _ = writeln!(
                    out,
                    "{indent}triangles {} | {}",
                    tris(&g.contacts[0]),
                    tris(&g.contacts[1])
                );
            }
        }
        let _ = writeln!(out);
        let _ = writeln!(
            out,
            "Each fingertip may be placed anywhere on its region (a segment on the planar face; \
             normal = outward unit normal of the face, triangles = its input triangles, from 0)."
        );
        let _ = writeln!(
            out,
            "At the points: aperture = finger opening, μ req = least friction that holds, \
             ε = Ferrari-Canny quality of two soft fingers (larger is better), offset = centroid to grasp axis, \
             reach = whether the fingers get there without hitting the object."
        );
    }
    let s = &plan.stats;
    let _ = writeln!(
        out,
        "stats: {triangles} triangles, {} shell{}, {} planar faces, {} convex pieces, {} piece pairs, {} evaluated, {} ms",
        s.shells,
        if s.shells == 1 { "" } else { "s" },
        s.faces,
        s.pieces,
        s.piece_pairs,
        s.pairs_evaluated,
        fmt_num(s.elapsed.as_secs_f64() * 1e3)
    );
    out
}

/// Why a grasp is not reachable, for people: `second finger hits triangle 7 near (1, 3, 0)`.
pub fn obstacle_text(o: &Obstacle, scale: f64) -> String {
    format!(
        "{} finger hits triangle {} near {}",
        finger_name(o.finger),
        o.triangle,
        fmt_point(o.point, scale)
    )
}

/// Triangle indices for people: `0 1`, or the first few and how many (`0 1 2 3 … (40 in all)`).
fn triangle_list(triangles: &[usize]) -> String {
    const SHOWN: usize = 4;
    let mut s: Vec<String> = triangles
        .iter()
        .take(SHOWN)
        .map(ToString::to_string)
        .collect();
    if triangles.len() > SHOWN {
        s.push(format!("… ({} in all)", triangles.len()));
    }
    s.join(" ")
}

#[cfg(test)]
mod tests {
    use super::*;
    use fcgrasp::spatial::{
        plan, shapes, FaceOptions, FaceSet, MeshOptions, PlanOptions, TriangleMesh,
    };

    fn cube_plan() -> Plan {
        let (p, t) = shapes::cuboid(DVec3::ONE);
        let mesh = TriangleMesh::try_new(p, t, MeshOptions::default()).unwrap();
        let faces = FaceSet::build(&mesh, &FaceOptions::default()).unwrap();
        plan(&faces, &PlanOptions::default())
    }

    #[test]
    fn json_has_the_contract_names() {
        let plan = cube_plan();
        let doc =
            serde_json::to_value(mesh_plan_json(&plan, 12, &[MeshNote::Flipped { shell: 0 }]))
                .unwrap();
        assert_eq!(doc["grasps"].as_array().unwrap().len(), 3);
        let g = &doc["grasps"][0];
        assert_eq!(g["kind"], "squeeze");
        assert!((g["min_width"].as_f64().unwrap() - 0.5).abs() < 1e-12);
        assert!((g["aperture"].as_f64().unwrap() - 1.0).abs() < 1e-12);
        let c = &g["contacts"][0];
        for key in [
            "shell",
            "face",
            "triangles",
            "region",
            "point",
            "normal",
            "width",
            "friction",
        ] {
            assert!(!c[key].is_null(), "missing {key}");
        }
        assert_eq!(c["triangles"].as_array().unwrap().len(), 2);
        assert_eq!(c["region"][0].as_array().unwrap().len(), 3);
        let n: Vec<f64> = c["normal"]
            .as_array()
            .unwrap()
            .iter()
            .map(|x| x.as_f64().unwrap())
            .collect();
        assert!((n.iter().map(|x| x * x).sum::<f64>() - 1.0).abs() < 1e-12);
        let stats = &doc["stats"];
        assert_eq!(stats["triangles"], 12);
        assert_eq!(stats["faces"], 6);
        assert_eq!(stats["piece_pairs"], 15);
        assert!(stats["elapsed_ms"].as_f64().unwrap() >= 0.0);
        assert_eq!(
            doc["notes"][0],
            "shell 0: triangles faced inward (negative signed volume); flipped outward"
        );
    }

    #[test]
    fn text_table_has_two_rows_and_a_line_per_grasp() {
        let plan = cube_plan();
        let text = mesh_plan_text("cube.obj", &plan, 3f64.sqrt(), 12, &PlanOptions::default());
        assert!(
            text.starts_with("cube.obj: 3 force-closure grasps, best first by region widths\n"),
            "{text}"
        );
        let ranks: Vec<&str> = text.lines().filter(|l| l.contains("  squeeze  ")).collect();
        assert_eq!(ranks.len(), 3, "{text}");
        assert_eq!(
            ranks[0].split_whitespace().take(5).collect::<Vec<_>>(),
            ["1", "squeeze", "0.5", "0.5", "no"],
            "{text}"
        );
        assert_eq!(
            text.lines()
                .filter(|l| l.trim_start().starts_with("aperture 1 "))
                .count(),
            3,
            "{text}"
        );
        assert!(
            text.contains(
                "stats: 12 triangles, 1 shell, 6 planar faces, 6 convex pieces, 15 piece pairs"
            ),
            "{text}"
        );
        let empty = Plan {
            grasps: vec![],
            stats: plan.stats,
        };
        assert!(
            mesh_plan_text("t.off", &empty, 1.0, 4, &PlanOptions::default())
                .starts_with(&format!("t.off: {}\n", crate::output::NO_GRASP))
        );
    }

    #[test]
    fn long_triangle_lists_are_cut() {
        assert_eq!(triangle_list(&[3, 4]), "3 4");
        assert_eq!(triangle_list(&[0, 1, 2, 3, 4, 5]), "0 1 2 3 … (6 in all)");
    }
}
