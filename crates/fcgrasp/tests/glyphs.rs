//! Real shapes: glyph outlines (with holes) from DejaVu Sans, planned exhaustively and pruned,
//! compared with the LP reference for the best grasp and the top-10 widths, every returned grasp
//! checked for force closure independently.
//!
//! Needs /usr/share/fonts/truetype/dejavu/DejaVuSans.ttf (Debian package fonts-dejavu-core).
//! Run: `cargo test -p fcgrasp --test glyphs`.

mod support;

use fcgrasp::planar::{plan, Edge, Friction, PlanOptions, Polygon};
use fcgrasp::MIN_WIDTH_REL;
use fcgrasp::{DVec2, GraspKind, SearchMethod};
use ttf_parser::{Face, OutlineBuilder};

use support::closure::check_grasp;
use support::lp::reference_pair;
use support::plans::every_grasp;

const FONT: &str = "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf";

/// Line segments per quadratic or cubic curve.
const CURVE_SEGMENTS: usize = 8;

fn font_data() -> Vec<u8> {
    std::fs::read(FONT).unwrap_or_else(|e| {
        panic!("cannot read {FONT} ({e}): install the Debian package fonts-dejavu-core (apt-get install fonts-dejavu-core)")
    })
}

/// Collects a glyph outline as closed contours, curves flattened into `CURVE_SEGMENTS` pieces.
#[derive(Default)]
struct Flattener {
    contours: Vec<Vec<DVec2>>,
    current: Vec<DVec2>,
}

impl Flattener {
    fn last(&self) -> DVec2 {
        *self.current.last().expect("outline segment after move_to")
    }

    fn push(&mut self, p: DVec2) {
        if self.current.last() != Some(&p) {
            self.current.push(p);
        }
    }
}

impl OutlineBuilder for Flattener {
    fn move_to(&mut self, x: f32, y: f32) {
        self.close();
        self.current.push(DVec2::new(x as f64, y as f64));
    }

    fn line_to(&mut self, x: f32, y: f32) {
        self.push(DVec2::new(x as f64, y as f64));
    }

    fn quad_to(&mut self, x1: f32, y1: f32, x: f32, y: f32) {
        let (p0, p1, p2) = (
            self.last(),
            DVec2::new(x1 as f64, y1 as f64),
            DVec2::new(x as f64, y as f64),
        );
        for k in 1..=CURVE_SEGMENTS {
            let t = k as f64 / CURVE_SEGMENTS as f64;
            let s = 1.0 - t;
            self.push(s * s * p0 + 2.0 * s * t * p1 + t * t * p2);
        }
    }

    fn curve_to(&mut self, x1: f32, y1: f32, x2: f32, y2: f32, x: f32, y: f32) {
        let p0 = self.last();
        let (p1, p2, p3) = (
            DVec2::new(x1 as f64, y1 as f64),
            DVec2::new(x2 as f64, y2 as f64),
            DVec2::new(x as f64, y as f64),
        );
        for k in 1..=CURVE_SEGMENTS {
            let t = k as f64 / CURVE_SEGMENTS as f64;
            let s = 1.0 - t;
            self.push(
                s * s * s * p0 + 3.0 * s * s * t * p1 + 3.0 * s * t * t * p2 + t * t * t * p3,
            );
        }
    }

    fn close(&mut self) {
        let mut ring = std::mem::take(&mut self.current);
        while ring.len() > 1 && ring.first() == ring.last() {
            ring.pop();
        }
        if ring.len() >= 3 {
            self.contours.push(ring);
        }
    }
}

/// Even-odd point in polygon.
fn inside(p: DVec2, ring: &[DVec2]) -> bool {
    let mut c = false;
    for k in 0..ring.len() {
        let (a, b) = (ring[k], ring[(k + 1) % ring.len()]);
        if (a.y > p.y) != (b.y > p.y) && p.x < a.x + (p.y - a.y) * (b.x - a.x) / (b.y - a.y) {
            c = !c;
        }
    }
    c
}

/// The glyph's polygons: each contour at even nesting depth with the contours directly inside it
/// as holes (orientation left as the font gives it; the library normalises).
fn glyph_polygons(face: &Face, ch: char) -> Vec<(Vec<DVec2>, Vec<Vec<DVec2>>)> {
    let id = face
        .glyph_index(ch)
        .unwrap_or_else(|| panic!("no glyph for {ch:?}"));
    let mut f = Flattener::default();
    face.outline_glyph(id, &mut f)
        .unwrap_or_else(|| panic!("no outline for {ch:?}"));
    f.close();
    let contours = f.contours;
    let depth: Vec<usize> = (0..contours.len())
        .map(|i| {
            (0..contours.len())
                .filter(|&j| j != i && inside(contours[i][0], &contours[j]))
                .count()
        })
        .collect();
    (0..contours.len())
        .filter(|&i| depth[i] % 2 == 0)
        .map(|i| {
            let holes = (0..contours.len())
                .filter(|&j| depth[j] == depth[i] + 1 && inside(contours[j][0], &contours[i]))
                .map(|j| contours[j].clone())
                .collect();
            (contours[i].clone(), holes)
        })
        .collect()
}

/// Whether some direction **w** lies strictly in C_i with −**w** strictly in C_j, i.e. the inward
/// normals are within φ_i + φ_j of opposite. Pairs failing it have no force-closure contact pair at
/// all, so the reference skips their LPs (a mechanical fact, not the closed form's Criterion 1).
fn cones_can_oppose(ei: &Edge, ej: &Edge) -> bool {
    let (ni, nj) = (
        (ei.head - ei.tail).perp().normalize(),
        (ej.head - ej.tail).perp().normalize(),
    );
    let angle = ni.angle_to(-nj).abs();
    angle < ei.friction.atan() + ej.friction.atan() + 1e-9
}

/// Plans the glyph both ways and compares with the LP; returns the number of grasps checked.
fn check_glyph(ch: char, outer: Vec<DVec2>, holes: Vec<Vec<DVec2>>, friction: Friction) -> usize {
    let n_holes = holes.len();
    let poly = Polygon::try_new(outer, holes, friction)
        .unwrap_or_else(|e| panic!("glyph {ch:?} rejected: {e}"));
    assert_eq!(poly.rings().len(), n_holes + 1);
    let edges = poly.edges();
    let scale = poly.scale();
    let tol = MIN_WIDTH_REL * scale;
    // Reference over every pair and kind.
    let mut reference = Vec::new();
    for i in 0..edges.len() {
        for j in i + 1..edges.len() {
            if !cones_can_oppose(&edges[i], &edges[j]) {
                continue;
            }
            let r = reference_pair(&edges[i], &edges[j]);
            for k in [r.squeeze, r.expand].into_iter().flatten() {
                if k.min_width > tol {
                    reference.push((i, j, k));
                }
            }
        }
    }
    reference.sort_by(|a, b| b.2.min_width.total_cmp(&a.2.min_width));
    assert!(!reference.is_empty(), "glyph {ch:?}: the LP finds no grasp");
    eprintln!(
        "glyph {ch:?}: {} planning edges, {} holes, {} LP grasps, best {:?}",
        edges.len(),
        n_holes,
        reference.len(),
        reference[0]
    );
    let mut checked = 0;
    for method in [SearchMethod::Exhaustive, SearchMethod::Pruned] {
        let result = plan(
            &poly,
            &PlanOptions {
                top_k: 10,
                method,
                ..PlanOptions::default()
            },
        );
        assert_eq!(
            result.stats.rejected_by_verification, 0,
            "glyph {ch:?} ({method:?})"
        );
        assert_eq!(
            result.grasps.len(),
            reference.len().min(10),
            "glyph {ch:?} ({method:?})"
        );
        for (k, g) in result.grasps.iter().enumerate() {
            let [c0, c1] = g.contacts;
            check_grasp(g, edges, 1e-9 * scale)
                .unwrap_or_else(|e| panic!("glyph {ch:?} ({method:?}) grasp {k} {g:?}: {e}"));
            // Rank k has the LP's k-th largest smaller width.
            let lp_k = reference[k].2.min_width;
            assert!(
                (g.min_width() - lp_k).abs() <= 1e-9 * scale,
                "glyph {ch:?} ({method:?}) rank {k}: {} vs LP {lp_k}",
                g.min_width()
            );
            // And its own pair's LP optimum, both widths.
            let own = reference
                .iter()
                .find(|(i, j, r)| (*i, *j, r.kind) == (c0.edge, c1.edge, g.kind))
                .unwrap_or_else(|| {
                    panic!("glyph {ch:?} ({method:?}): grasp {g:?} on a pair the LP rejects")
                })
                .2;
            assert!(
                (g.min_width() - own.min_width).abs() <= 1e-9 * scale
                    && (g.max_width() - own.max_width).abs() <= 1e-9 * scale,
                "glyph {ch:?} ({method:?}) {g:?} vs LP {own:?}"
            );
            checked += 1;
        }
        // Best grasp: the largest larger width among the LP's (near-)ties at the top.
        let best = &result.grasps[0];
        let top = reference[0].2.min_width;
        let max_at_top = reference
            .iter()
            .filter(|e| e.2.min_width >= top - 1e-9 * scale)
            .map(|e| e.2.max_width)
            .fold(f64::NEG_INFINITY, f64::max);
        assert!(
            best.max_width() <= max_at_top + 1e-9 * scale,
            "glyph {ch:?}: best {best:?}"
        );
    }
    checked
}

const GLYPHS: [char; 9] = ['o', 'e', 'B', 'A', '8', 'g', 'R', '0', '4'];

#[test]
fn glyphs_with_uniform_friction_match_the_lp() {
    let data = font_data();
    let face = Face::parse(&data, 0).expect("DejaVu Sans parses");
    let mut total = 0;
    for (k, &ch) in GLYPHS.iter().enumerate() {
        let polygons = glyph_polygons(&face, ch);
        assert_eq!(polygons.len(), 1, "glyph {ch:?} has one outer contour");
        let mu = [0.3, 0.5, 0.8][k % 3];
        for (outer, holes) in polygons {
            assert!(!holes.is_empty(), "glyph {ch:?} has a hole");
            total += check_glyph(ch, outer, holes, Friction::Uniform(mu));
        }
    }
    assert!(total > 150, "only {total} grasps checked");
}

#[test]
fn glyphs_with_mixed_friction_match_the_lp() {
    let data = font_data();
    let face = Face::parse(&data, 0).expect("DejaVu Sans parses");
    for &ch in &['B', '8', 'g', 'A'] {
        for (outer, holes) in glyph_polygons(&face, ch) {
            // Deterministic per-edge friction in [0.1, 1.1], with some frictionless edges.
            let mu = |ring: usize, k: usize| {
                let x = ((ring * 7919 + k * 104729) % 1000) as f64 / 1000.0;
                if x < 0.08 {
                    0.0
                } else {
                    0.1 + x
                }
            };
            let friction = Friction::PerEdge {
                outer: (0..outer.len()).map(|k| mu(0, k)).collect(),
                holes: holes
                    .iter()
                    .enumerate()
                    .map(|(h, r)| (0..r.len()).map(|k| mu(h + 1, k)).collect())
                    .collect(),
            };
            check_glyph(ch, outer, holes, friction);
        }
    }
}

#[test]
fn glyph_grasps_are_expand_inside_holes_and_squeeze_outside() {
    // The 'o' ring: the best grasp overall pinches the ring's wall or spans its hole; either way
    // the kinds present must include both (outer sides squeeze, hole walls expand).
    let data = font_data();
    let face = Face::parse(&data, 0).expect("DejaVu Sans parses");
    let (outer, holes) = glyph_polygons(&face, 'o').remove(0);
    let poly = Polygon::try_new(outer, holes, Friction::Uniform(0.5)).unwrap();
    let n = poly.edges().len();
    let result = plan(&poly, &every_grasp(n, SearchMethod::Pruned));
    let kinds: Vec<GraspKind> = result.grasps.iter().map(|g| g.kind).collect();
    assert!(kinds.contains(&GraspKind::Squeeze) && kinds.contains(&GraspKind::Expand));
    for g in &result.grasps {
        let rings = (g.contacts[0].ring, g.contacts[1].ring);
        if g.kind == GraspKind::Expand {
            // Fingers pressing apart need the empty space between them: both on the hole.
            assert_eq!(rings, (1, 1), "{g:?}");
        }
    }
}

/// Spanning regions on curved glyphs (issue 11): the branch and bound equals the exhaustive
/// staircase, every grasp certified and re-checked by the dense sampler
/// (`support::span_plans`); the best spanning grasp is at least the per-edge optimum (a region
/// on one edge is a spanning region) and, on these curved outlines, at least 4× wider (6.8–10.6×
/// at μ = 0.5 when written).
#[test]
fn curved_glyphs_have_spanning_regions_wider_than_per_edge() {
    use support::span_plans::pruned_matches_exhaustive;
    let data = font_data();
    let face = Face::parse(&data, 0).expect("DejaVu Sans parses");
    for ch in ['O', 'e', 'S', '8'] {
        for (outer, holes) in glyph_polygons(&face, ch) {
            let polygon = Polygon::try_new(outer, holes, Friction::Uniform(0.5)).unwrap();
            let spans = pruned_matches_exhaustive(&polygon, 4).unwrap();
            let edge = plan(&polygon, &PlanOptions::default()).grasps[0].min_width();
            let best = spans[0].min_width();
            eprintln!("{ch:?}: spanning {best}, per-edge {edge}");
            assert!(
                best >= 4.0 * edge,
                "glyph {ch:?}: {best} vs per-edge {edge}"
            );
            assert!(spans[0].spans.iter().any(|s| s.first != s.last), "{ch:?}");
        }
    }
}
