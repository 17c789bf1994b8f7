//! The built-in demo object, after the paper's Fig. 3.
//!
//! A Z-shaped plate with a rectangular hole, μ = 0.5 on every edge. Its bottom edge AB and its
//! top edge CD face each other but are offset sideways, so Nguyen's triangles for them (the
//! apex positions of the grasp generating cone whose both boundary lines meet the edge) do not
//! intersect and his construction finds no grasp on AB and CD. The closed form does: regions
//! of width μ·H/2 − (offset)/2 on each, the best grasp of the object. The hole adds expand
//! grasps (fingers pressing apart against its walls).

use fcgrasp::planar::{Edge, Friction, Grasp, Polygon};
use fcgrasp::{DVec2, GraspKind};

use fcgrasp_draw::{direction_cone, Label, Outline};

pub const TITLE: &str = "demo: Z-shaped plate with a hole";

/// Outer ring, counter-clockwise. Edge 0 is AB, edge 5 is CD.
const OUTER: [[f64; 2]; 10] = [
    [0.0, 0.0],
    [8.0, 0.0],
    [8.0, 2.0],
    [11.0, 7.5],
    [15.0, 7.5],
    [15.0, 11.0],
    [8.0, 11.0],
    [8.0, 9.5],
    [5.0, 4.5],
    [0.0, 4.5],
];

/// The hole, clockwise (the material lies on the left of its edges).
const HOLE: [[f64; 2]; 4] = [[1.0, 1.0], [1.0, 3.5], [6.0, 3.5], [6.0, 1.0]];

const MU: f64 = 0.5;

/// Input edges of the outer ring that carry the names AB and CD.
const AB: usize = 0;
const CD: usize = 5;

fn v([x, y]: [f64; 2]) -> DVec2 {
    DVec2::new(x, y)
}

/// The demo polygon.
pub fn polygon() -> Polygon {
    Polygon::try_new(
        OUTER.iter().copied().map(v).collect(),
        vec![HOLE.iter().copied().map(v).collect()],
        Friction::Uniform(MU),
    )
    .expect("the demo polygon is valid")
}

/// Vertex names A, B (ends of the bottom edge) and C, D (ends of the top edge).
pub fn labels() -> Vec<Label> {
    let named = [
        ("A", OUTER[0], [-0.5, -0.5]),
        ("B", OUTER[1], [0.5, -0.5]),
        ("C", OUTER[5], [0.5, 0.5]),
        ("D", OUTER[6], [-0.5, 0.5]),
    ];
    named
        .iter()
        .map(|(name, at, off)| Label {
            at: v(*at) + v(*off),
            text: (*name).to_string(),
        })
        .collect()
}

/// The planning edge of the outer ring that contains input edge `k`.
fn outer_edge(polygon: &Polygon, k: usize) -> Option<&Edge> {
    let ring = &polygon.rings()[0];
    polygon.edges().iter().find(|e| {
        e.ring == 0 && (0..e.span).any(|s| ring.input_edges()[(e.first + s) % ring.len()] == k)
    })
}

/// Nguyen's triangle of `edge` for the cone of directions (`lo`, `hi`): the points v on the
/// material side from which both boundary lines of the grasp generating cone at v meet the edge.
/// Its base is the edge, its apex where the boundary lines through the two ends cross.
fn nguyen_triangle(edge: &Edge, lo: DVec2, hi: DVec2) -> Option<[DVec2; 3]> {
    let n = edge.cone().axis;
    let inward = |w: DVec2| if n.dot(w) >= 0.0 { w } else { -w };
    let (a, b) = (inward(lo), inward(hi));
    // tail + s·x = head + t·y with s, t > 0.
    for (x, y) in [(a, b), (b, a)] {
        let det = x.perp_dot(-y);
        if det.abs() < 1e-15 {
            continue;
        }
        let d = edge.head - edge.tail;
        let s = d.perp_dot(-y) / det;
        let t = x.perp_dot(d) / det;
        if s > 0.0 && t > 0.0 {
            return Some([edge.tail, edge.head, edge.tail + s * x]);
        }
    }
    None
}

/// Whether two triangles share a point (separating axis test on their edge normals).
fn triangles_intersect(p: &[DVec2; 3], q: &[DVec2; 3]) -> bool {
    let project = |t: &[DVec2; 3], axis: DVec2| {
        t.iter()
            .map(|x| axis.dot(*x))
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), d| {
                (lo.min(d), hi.max(d))
            })
    };
    for t in [p, q] {
        for k in 0..3 {
            let axis = (t[(k + 1) % 3] - t[k]).perp();
            let (a0, a1) = project(p, axis);
            let (b0, b1) = project(q, axis);
            if a1 < b0 || b1 < a0 {
                return false;
            }
        }
    }
    true
}

/// Nguyen's triangles Δ1 (on AB) and Δ2 (on CD), when the squeeze cone of AB and CD exists.
pub fn nguyen_triangles(polygon: &Polygon) -> Option<[[DVec2; 3]; 2]> {
    let (ab, cd) = (outer_edge(polygon, AB)?, outer_edge(polygon, CD)?);
    let (lo, hi) = direction_cone(GraspKind::Squeeze, ab, cd)?;
    Some([nguyen_triangle(ab, lo, hi)?, nguyen_triangle(cd, lo, hi)?])
}

/// Whether `grasp` has one region on AB and one on CD.
pub fn is_on_ab_and_cd(polygon: &Polygon, grasp: &Grasp) -> bool {
    let (Some(ab), Some(cd)) = (outer_edge(polygon, AB), outer_edge(polygon, CD)) else {
        return false;
    };
    let mut edges = [grasp.contacts[0].edge, grasp.contacts[1].edge];
    edges.sort_unstable();
    let mut want = [ab.index, cd.index];
    want.sort_unstable();
    edges == want
}

/// What the picture adds for the demo: Nguyen's triangles and an explanation.
pub struct DemoStory {
    pub outlines: Vec<Outline>,
    pub notes: Vec<String>,
}

/// The story of Fig. 3 for the reported `grasps`.
pub fn story(polygon: &Polygon, grasps: &[Grasp]) -> DemoStory {
    let mut outlines = Vec::new();
    let mut notes = Vec::new();
    if let Some([t1, t2]) = nguyen_triangles(polygon) {
        outlines.push(Outline {
            points: t1.to_vec(),
            name: "Δ1".into(),
        });
        outlines.push(Outline {
            points: t2.to_vec(),
            name: "Δ2".into(),
        });
        let relation = if triangles_intersect(&t1, &t2) {
            "intersect"
        } else {
            "do not intersect"
        };
        let found = match grasps.iter().position(|g| is_on_ab_and_cd(polygon, g)) {
            Some(rank) => format!(
                "yet grasp {} holds the plate on AB and CD (paper, Fig. 3).",
                rank + 1
            ),
            None => "and no grasp on AB and CD is among those reported.".into(),
        };
        notes.push(format!(
            "Nguyen's triangles Δ1 (on AB) and Δ2 (on CD) {relation}, {found}"
        ));
    }
    DemoStory { outlines, notes }
}

#[cfg(test)]
mod tests {
    use super::*;
    use fcgrasp::planar::verify_grasp;
    use fcgrasp::planar::{plan, Plan, PlanOptions};

    #[test]
    fn demo_is_non_convex_with_a_hole() {
        let p = polygon();
        assert_eq!(p.rings().len(), 2);
        assert!(
            p.notes().is_empty(),
            "the demo is given in normalised orientation"
        );
        let ring = p.rings()[0].points();
        let m = ring.len();
        let reflex = (0..m)
            .filter(|&k| {
                (ring[k] - ring[(k + m - 1) % m]).perp_dot(ring[(k + 1) % m] - ring[k]) < 0.0
            })
            .count();
        assert!(reflex >= 2, "the outer ring has reflex vertices");
    }

    /// The demo polygon and its best six grasps.
    fn planned() -> (Polygon, Plan) {
        let p = polygon();
        let options = PlanOptions {
            top_k: 6,
            ..PlanOptions::default()
        };
        let result = plan(&p, &options);
        (p, result)
    }

    #[test]
    fn best_grasp_is_on_ab_and_cd_and_nguyen_triangles_are_disjoint() {
        let (p, result) = planned();
        let best = &result.grasps[0];
        assert!(is_on_ab_and_cd(&p, best));
        assert_eq!(best.kind, GraspKind::Squeeze);
        assert!(verify_grasp(&p, best).is_ok());
        // AB: y = 0, x ∈ [0, 8]; CD: y = 11, x ∈ [8, 15]. Direction q − p needs |Δx| ≤ μ·11 and
        // Δx ≥ 0, so both regions end at x = 8 and have width μ·11/2 = 2.75.
        assert!((best.min_width() - 2.75).abs() < 1e-9);
        assert!((best.max_width() - 2.75).abs() < 1e-9);
        let [t1, t2] = nguyen_triangles(&p).unwrap();
        // Δ1 has base AB and apex (4, 4/μ); Δ2 base CD and apex (11.5, 11 − 3.5/μ).
        assert!((t1[2] - DVec2::new(4.0, 8.0)).length() < 1e-9, "{t1:?}");
        assert!((t2[2] - DVec2::new(11.5, 4.0)).length() < 1e-9, "{t2:?}");
        assert!(!triangles_intersect(&t1, &t2));
        let story = story(&p, &result.grasps);
        assert_eq!(story.outlines.len(), 2);
        assert_eq!(
            story.notes,
            ["Nguyen's triangles Δ1 (on AB) and Δ2 (on CD) do not intersect, yet grasp 1 holds the plate on AB and CD (paper, Fig. 3)."]
        );
    }

    #[test]
    fn demo_has_squeeze_and_expand_grasps_in_its_report() {
        let (_, result) = planned();
        assert!(result.grasps.iter().any(|g| g.kind == GraspKind::Squeeze));
        let expand = result
            .grasps
            .iter()
            .find(|g| g.kind == GraspKind::Expand)
            .expect("an expand grasp");
        assert!(
            expand.contacts.iter().all(|c| c.ring == 1),
            "expand grasps press on the hole's walls"
        );
    }

    #[test]
    fn triangle_intersection_test() {
        let t = [
            DVec2::new(0.0, 0.0),
            DVec2::new(2.0, 0.0),
            DVec2::new(0.0, 2.0),
        ];
        let shifted = t.map(|p| p + DVec2::new(0.9, 0.9));
        let far = t.map(|p| p + DVec2::new(1.1, 1.1));
        assert!(triangles_intersect(&t, &shifted));
        assert!(!triangles_intersect(&t, &far));
    }
}
