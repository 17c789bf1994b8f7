//! Degenerate geometry, each case on purpose with asserted results: parallel, collinear,
//! near-parallel, adjacent (wedge), frictionless, nearly touching, tiny and huge coordinates,
//! and collinear input edges merged into one planning edge.
//!
//! Run: `cargo test -p fcgrasp --test degenerate`.

mod support;

use fcgrasp::planar::solve_edge_pair;
use fcgrasp::planar::{plan, Edge, Friction, Grasp, Plan, PlanOptions, Polygon};
use fcgrasp::Region;
use fcgrasp::Widths;
use fcgrasp::MIN_WIDTH_REL;
use fcgrasp::{DVec2, GraspKind, SearchMethod};

use support::closure::{check_grasp, check_intervals, check_regions_with};
use support::lp::{reference_pair, reference_segments};
use support::plans::every_grasp;

const fn v(x: f64, y: f64) -> DVec2 {
    DVec2::new(x, y)
}

fn edge(t: DVec2, h: DVec2, mu: f64) -> Edge {
    Edge::try_from_points(t, h, mu).expect("non-degenerate test edge")
}

/// A polygon without holes.
fn simple(outer: &[DVec2], mu: f64) -> Polygon {
    polygon(outer, &[], mu)
}

fn polygon(outer: &[DVec2], holes: &[Vec<DVec2>], mu: f64) -> Polygon {
    Polygon::try_new(outer.to_vec(), holes.to_vec(), Friction::Uniform(mu))
        .expect("valid test polygon")
}

/// Every grasp of the polygon (top_k = all pairs), exhaustive and pruned, after checking that
/// both agree, nothing was rejected and every grasp passes the independent check.
fn plan_all(poly: &Polygon) -> Plan {
    let n = poly.edges().len();
    let [result, pruned] = [SearchMethod::Exhaustive, SearchMethod::Pruned]
        .map(|method| plan(poly, &every_grasp(n, method)));
    assert_eq!(result.grasps, pruned.grasps, "exhaustive and pruned differ");
    assert_eq!(result.stats.rejected_by_verification, 0);
    assert_eq!(pruned.stats.rejected_by_verification, 0);
    for g in &result.grasps {
        check_grasp(g, poly.edges(), 1e-9 * poly.scale()).unwrap_or_else(|e| panic!("{g:?}: {e}"));
    }
    result
}

/// Index of the planning edge running from `tail` to `head` (in normalised direction).
fn edge_index(poly: &Polygon, tail: DVec2, head: DVec2) -> usize {
    poly.edges()
        .iter()
        .position(|e| {
            (e.tail - tail).length() < 1e-12 * poly.scale()
                && (e.head - head).length() < 1e-12 * poly.scale()
        })
        .unwrap_or_else(|| panic!("no planning edge {tail:?} → {head:?} in {:?}", poly.edges()))
}

/// The grasp of `plan` on planning edges i, j, checked to be of `kind` and `width` wide (to
/// `tol`); failure messages start with `case` and say `across` what a grasp was wanted.
#[track_caller]
fn assert_grasp_on<'a>(
    plan: &'a Plan,
    (i, j): (usize, usize),
    across: &str,
    (kind, width, tol): (GraspKind, f64, f64),
    case: &str,
) -> &'a Grasp {
    let g = grasp_on(plan, i, j).unwrap_or_else(|| panic!("{case}: no grasp {across}"));
    assert_eq!(g.kind, kind);
    assert!(close(g.min_width(), width, tol), "{case}: {g:?}");
    g
}

fn grasp_on(plan: &Plan, i: usize, j: usize) -> Option<&Grasp> {
    let (i, j) = (i.min(j), i.max(j));
    plan.grasps
        .iter()
        .find(|g| (g.contacts[0].edge, g.contacts[1].edge) == (i, j))
}

/// The LP's best smaller width on planning edges i, j.
fn lp_min_width(poly: &Polygon, i: usize, j: usize) -> f64 {
    reference_pair(&poly.edges()[i], &poly.edges()[j])
        .best()
        .map_or(0.0, |k| k.min_width)
}

fn close(a: f64, b: f64, tol: f64) -> bool {
    (a - b).abs() <= tol
}

/// A unit-size non-convex heptagon and a triangular hole in it: (outer ring, hole).
const HEPTAGON_WITH_HOLE: ([DVec2; 7], [DVec2; 3]) = (
    [
        v(0.0, 0.0),
        v(3.0, 0.2),
        v(2.5, 1.0),
        v(3.2, 2.5),
        v(1.4, 1.8),
        v(0.2, 2.9),
        v(0.6, 1.2),
    ],
    [v(1.0, 0.8), v(1.6, 1.4), v(2.0, 0.7)],
);

// ---------------------------------------------------------------------------------------------

#[test]
fn parallel_sides_of_a_rectangle_give_non_unique_centred_regions() {
    // 4 × 1 rectangle, μ = 0.5: across the long sides the fingers may slip by μ·h = 0.5, and any
    // common slide is optimal; the reported regions are centred (x ∈ [1.75, 2.25]).
    let rect = simple(&[v(0.0, 0.0), v(4.0, 0.0), v(4.0, 1.0), v(0.0, 1.0)], 0.5);
    let result = plan_all(&rect);
    let bottom = edge_index(&rect, v(0.0, 0.0), v(4.0, 0.0));
    let top = edge_index(&rect, v(4.0, 1.0), v(0.0, 1.0));
    let g = grasp_on(&result, bottom, top).expect("grasp across the long sides");
    assert_eq!(g.kind, GraspKind::Squeeze);
    assert!(!g.unique, "{g:?}");
    assert!(
        close(g.min_width(), 0.5, 1e-12) && close(g.max_width(), 0.5, 1e-12),
        "{g:?}"
    );
    for c in &g.contacts {
        assert!(close(c.midpoint().x, 2.0, 1e-12), "not centred: {g:?}");
    }
    // Across the short sides: μ·w = 2 ≥ h, so the whole sides (width 1), and again not unique.
    let left = edge_index(&rect, v(0.0, 1.0), v(0.0, 0.0));
    let right = edge_index(&rect, v(4.0, 0.0), v(4.0, 1.0));
    let g = grasp_on(&result, left, right).expect("grasp across the short sides");
    assert!(close(g.min_width(), 1.0, 1e-12), "{g:?}");
    assert!(close(lp_min_width(&rect, bottom, top), 0.5, 1e-9));
}

#[test]
fn offset_parallel_edges_centre_the_slide_in_its_feasible_range() {
    // Bottom 0..4 at y = 0, top 1..3 at y = 1 (running −x), μ = 0.5: regions [a, a + 0.5] on both
    // for a ∈ [1, 2.5]; the centred choice is a = 1.75, both regions centred at x = 2.
    let e1 = edge(v(0.0, 0.0), v(4.0, 0.0), 0.5);
    let e2 = edge(v(3.0, 1.0), v(1.0, 1.0), 0.5);
    let sol = solve_edge_pair(&e1, &e2, 1e-12).expect("grasp");
    assert_eq!(sol.kind, GraspKind::Squeeze);
    assert!(!sol.unique);
    assert!(
        close(sol.min_width(), 0.5, 1e-12) && close(sol.max_width(), 0.5, 1e-12),
        "{sol:?}"
    );
    let [(a0, a1), (b0, b1)] = sol.intervals;
    assert!(close(e1.at(0.5 * (a0 + a1)).x, 2.0, 1e-12), "{sol:?}");
    assert!(close(e2.at(0.5 * (b0 + b1)).x, 2.0, 1e-12), "{sol:?}");
    let r = reference_pair(&e1, &e2).squeeze.expect("LP grasp");
    assert!(
        close(r.min_width, 0.5, 1e-9) && close(r.max_width, 0.5, 1e-9),
        "{r:?}"
    );
}

#[test]
fn parallel_edges_of_equal_direction_have_no_grasp() {
    // Same direction: material on the same side of both, Criterion 1 fails.
    let e1 = edge(v(0.0, 0.0), v(1.0, 0.0), 0.9);
    let e2 = edge(v(0.0, 1.0), v(1.0, 1.0), 0.9);
    assert_eq!(solve_edge_pair(&e1, &e2, 1e-12), None);
    assert!(reference_pair(&e1, &e2)
        .best()
        .is_none_or(|k| k.min_width < 1e-12));
}

#[test]
fn exactly_collinear_edges_have_no_grasp() {
    // Opposite directions on one line (h = 0) and the same direction on one line.
    for (t, h) in [(v(3.0, 0.0), v(2.0, 0.0)), (v(2.0, 0.0), v(3.0, 0.0))] {
        let e1 = edge(v(0.0, 0.0), v(1.0, 0.0), 0.9);
        let e2 = edge(t, h, 0.9);
        assert_eq!(solve_edge_pair(&e1, &e2, 1e-12), None);
        assert!(reference_pair(&e1, &e2)
            .best()
            .is_none_or(|k| k.min_width < 1e-12));
    }
    // In a polygon: the two bottom edges of a notched block lie on one line.
    let notched = simple(
        &[
            v(0.0, 0.0),
            v(1.0, 0.0),
            v(1.0, 1.0),
            v(2.0, 1.0),
            v(2.0, 0.0),
            v(3.0, 0.0),
            v(3.0, 2.0),
            v(0.0, 2.0),
        ],
        0.9,
    );
    let result = plan_all(&notched);
    let a = edge_index(&notched, v(0.0, 0.0), v(1.0, 0.0));
    let b = edge_index(&notched, v(2.0, 0.0), v(3.0, 0.0));
    assert!(grasp_on(&result, a, b).is_none());
    assert!(lp_min_width(&notched, a, b) < 1e-12);
    // The notch walls face each other across empty space: an expand grasp of width μ·1 capped at 1.
    let w1 = edge_index(&notched, v(1.0, 0.0), v(1.0, 1.0));
    let w2 = edge_index(&notched, v(2.0, 1.0), v(2.0, 0.0));
    let g = grasp_on(&result, w1, w2).expect("expand grasp in the notch");
    assert_eq!(g.kind, GraspKind::Expand);
    assert!(close(g.min_width(), 0.9, 1e-12), "{g:?}");
}

#[test]
fn near_parallel_edges_are_continuous_with_parallel_ones() {
    // Top edge of a unit-height 4-wide block tilted about its midpoint; μ = 0.3, width → μ·h = 0.3.
    for tilt in [0.0, 1e-14, -1e-13, 1e-12, 1e-11, -1e-10, 1e-9, 1e-7, -1e-6] {
        let half = DVec2::from_angle(tilt).rotate(v(2.0, 0.0));
        let e1 = edge(v(0.0, 0.0), v(4.0, 0.0), 0.3);
        let e2 = edge(v(2.0, 1.0) + half, v(2.0, 1.0) - half, 0.3);
        let sol =
            solve_edge_pair(&e1, &e2, 1e-12).unwrap_or_else(|| panic!("tilt {tilt:e}: no grasp"));
        assert_eq!(sol.kind, GraspKind::Squeeze);
        // Width changes by O(tilt · length).
        assert!(
            close(sol.min_width(), 0.3, 1e-12 + 8.0 * tilt.abs()),
            "tilt {tilt:e}: {sol:?}"
        );
        let r = reference_pair(&e1, &e2).squeeze.expect("LP grasp");
        assert!(
            close(sol.min_width(), r.min_width, 1e-9) && close(sol.max_width(), r.max_width, 1e-9),
            "tilt {tilt:e}"
        );
        check_intervals(sol.kind, &e1, &e2, sol.intervals, 1e-9, 0.0)
            .unwrap_or_else(|e| panic!("tilt {tilt:e}: {e}"));
    }
}

#[test]
fn near_antiparallel_crossing_edges_split_once() {
    // From the noisy cube of issue 10 (a face-pair plane of `spatial::search`): two nearly
    // anti-parallel, overlapping segments cross at α ≈ d₁ − 1.6·10⁻⁸. The split point rounds onto
    // the half edges so that, recomputed from them, the crossing lay strictly inside both halves
    // again (1.25·10⁻⁹·d from their ends, above `SNAP_REL`), and the split recursed ~18,700 deep
    // until the stack overflowed. Now the halves are solved with O at their ends.
    let e1 = edge(v(-0.0, 0.0), v(0.3333333449609035, 0.0), 5.0);
    let e2 = edge(
        v(0.3333333449609035, 7.850462676051819e-17),
        v(2.7462982734594317e-18, -1.6161837788824023e-9),
        5.0,
    );
    for (a, b) in [(&e1, &e2), (&e2, &e1)] {
        for mu in [0.1, 1.0, 5.0] {
            let (a, b) = (Edge { friction: mu, ..*a }, Edge { friction: mu, ..*b });
            let sol = solve_edge_pair(&a, &b, 1e-12).expect("expand grasp");
            // At x = 0 the segments are 1.616·10⁻⁹ apart, and e₁ lies inside the hole side of
            // e₂ there: an expand of width μ times that gap, at the end where the gap is widest.
            assert_eq!(sol.kind, GraspKind::Expand);
            let gap = 1.6161837788824023e-9;
            assert!(
                close(sol.min_width(), mu * gap, 1e-6 * mu * gap),
                "μ = {mu}: {sol:?}"
            );
            check_intervals(sol.kind, &a, &b, sol.intervals, 1e-12, 0.0)
                .unwrap_or_else(|e| panic!("μ = {mu}: {e}"));
        }
    }
}

#[test]
fn adjacent_edges_pinch_a_wedge_iff_its_angle_is_below_twice_the_friction_angle() {
    // Isosceles triangle with apex angle θ at the origin; the two sides meet there.
    for theta_deg in [10.0f64, 30.0, 60.0, 89.0, 120.0] {
        let theta = theta_deg.to_radians();
        let apex = v(0.0, 0.0);
        let (a, b) = (
            DVec2::from_angle(-0.5 * theta) * 2.0,
            DVec2::from_angle(0.5 * theta) * 2.0,
        );
        let threshold = (0.5 * theta).tan(); // θ < 2 atan μ ⇔ μ > tan(θ/2)
        for (mu, expect) in [
            (threshold * 0.99, false),
            (threshold * 1.01, true),
            (threshold * 2.0, true),
        ] {
            let tri = polygon(&[apex, a, b], &[], mu);
            let result = plan_all(&tri);
            let (s1, s2) = (edge_index(&tri, apex, a), edge_index(&tri, b, apex));
            let g = grasp_on(&result, s1, s2);
            assert_eq!(g.is_some(), expect, "θ = {theta_deg}°, μ = {mu}: {g:?}");
            let lp = lp_min_width(&tri, s1, s2);
            match g {
                Some(g) => {
                    assert_eq!(g.kind, GraspKind::Squeeze);
                    assert!(
                        close(g.min_width(), lp, 1e-9),
                        "θ = {theta_deg}°, μ = {mu}: {g:?} vs LP {lp}"
                    );
                }
                None => assert!(
                    lp <= MIN_WIDTH_REL * tri.scale(),
                    "θ = {theta_deg}°, μ = {mu}: LP {lp}"
                ),
            }
        }
    }
}

#[test]
fn reflex_corner_walls_give_an_expand_grasp_iff_the_gap_angle_is_small() {
    // An L-shaped notch: walls meeting at a reflex vertex with free angle 90°; fingers inside the
    // notch push apart iff 90° < 2 atan μ, i.e. μ > 1.
    let outer = [
        v(0.0, 0.0),
        v(2.0, 0.0),
        v(2.0, 1.0),
        v(1.0, 1.0),
        v(1.0, 2.0),
        v(0.0, 2.0),
    ];
    for (mu, expect) in [(0.95, false), (1.05, true)] {
        let ell = polygon(&outer, &[], mu);
        let result = plan_all(&ell);
        let w1 = edge_index(&ell, v(2.0, 1.0), v(1.0, 1.0));
        let w2 = edge_index(&ell, v(1.0, 1.0), v(1.0, 2.0));
        let g = grasp_on(&result, w1, w2);
        assert_eq!(g.is_some(), expect, "μ = {mu}: {g:?}");
        if let Some(g) = g {
            assert_eq!(g.kind, GraspKind::Expand);
            assert!(close(g.min_width(), lp_min_width(&ell, w1, w2), 1e-9));
        }
    }
}

#[test]
fn zero_friction_gives_no_grasp() {
    let square = [v(0.0, 0.0), v(1.0, 0.0), v(1.0, 1.0), v(0.0, 1.0)];
    let hole = vec![v(0.3, 0.3), v(0.3, 0.7), v(0.7, 0.7), v(0.7, 0.3)];
    let frictionless = polygon(&square, std::slice::from_ref(&hole), 0.0);
    assert!(plan_all(&frictionless).grasps.is_empty());
    // One frictionless edge: no grasp uses it, the others still grasp.
    let mixed = Polygon::try_new(
        square.to_vec(),
        vec![hole],
        Friction::PerEdge {
            outer: vec![0.0, 0.5, 0.5, 0.5],
            holes: vec![vec![0.5; 4]],
        },
    )
    .unwrap();
    let result = plan_all(&mixed);
    let bottom = edge_index(&mixed, v(0.0, 0.0), v(1.0, 0.0));
    assert_eq!(mixed.edges()[bottom].friction, 0.0);
    assert!(!result.grasps.is_empty());
    assert!(
        result
            .grasps
            .iter()
            .all(|g| g.contacts.iter().all(|c| c.edge != bottom)),
        "{:?}",
        result.grasps
    );
    for j in 0..mixed.edges().len() {
        if j != bottom {
            assert!(lp_min_width(&mixed, bottom, j) < 1e-12);
        }
    }
}

#[test]
fn nearly_touching_edges_give_tiny_but_correct_grasps() {
    nearly_touching(&[1e-3, 1e-5, 1e-6]);
}

/// Fails while `fcgrasp::verify` allows region end points a slack relative to |**q** − **p**|
/// only: across a 1e-8 slot at unit coordinates the optimal end points are off the cone
/// boundary by rounding (5.6e-17, one ulp of 0.6) while the slack is 1e-9 · 1e-8, so the
/// correct grasp is rejected and silently dropped (`rejected_by_verification == 1`).
#[test]

fn nearly_touching_edges_at_1e_8() {
    nearly_touching(&[1e-8, 1e-9]);
}

/// A slot of width g cut into a block (expand across the slot) and a hole at distance g from
/// the outer boundary (squeeze across the thin wall). Both widths are μ·g.
fn nearly_touching(gaps: &[f64]) {
    let mu = 0.5;
    for &gap in gaps {
        let slot = simple(
            &[
                v(0.0, 0.0),
                v(1.0, 0.0),
                v(1.0, 1.0),
                v(0.5 + gap, 1.0),
                v(0.5 + gap, 0.2),
                v(0.5, 0.2),
                v(0.5, 1.0),
                v(0.0, 1.0),
            ],
            mu,
        );
        let result = plan_all(&slot);
        let w1 = edge_index(&slot, v(0.5 + gap, 1.0), v(0.5 + gap, 0.2));
        let w2 = edge_index(&slot, v(0.5, 0.2), v(0.5, 1.0));
        let case = format!("gap {gap:e}");
        let want = |kind| (kind, mu * gap, 1e-9 * gap + 1e-14);
        let g = assert_grasp_on(
            &result,
            (w1, w2),
            "across the slot",
            want(GraspKind::Expand),
            &case,
        );
        assert!(close(
            g.min_width(),
            lp_min_width(&slot, w1, w2),
            1e-9 * slot.scale()
        ));

        let wall = polygon(
            &[v(0.0, 0.0), v(1.0, 0.0), v(1.0, 1.0), v(0.0, 1.0)],
            &[vec![v(0.2, gap), v(0.8, gap), v(0.8, 0.5), v(0.2, 0.5)]],
            mu,
        );
        let result = plan_all(&wall);
        let bottom = edge_index(&wall, v(0.0, 0.0), v(1.0, 0.0));
        let hole_bottom = edge_index(&wall, v(0.8, gap), v(0.2, gap));
        let wall_grasp = want(GraspKind::Squeeze);
        assert_grasp_on(
            &result,
            (bottom, hole_bottom),
            "on the wall",
            wall_grasp,
            &case,
        );
    }
}

#[test]
fn a_very_long_nearly_parallel_edge_gives_verified_grasps() {
    // Issue 10: the trapezoid (0, 0), (x, 0), (4, 2), (0, 2). Its long edge is within 2/x rad of
    // the bottom; at x = 10⁹ the grasp between them ends at (5, 2), computed from the far end
    // (10⁹, 0), and the verifier's rounding slack, taken from the points alone, rejected it
    // ("this is a bug"). Both grasps hold: bottom–top (width μ·2 = 1, parallel) and bottom–long
    // edge (width → 1 as x grows).
    for x in [1e6, 1e8, 1e9, 3e9] {
        let trapezoid = simple(&[v(0.0, 0.0), v(x, 0.0), v(4.0, 2.0), v(0.0, 2.0)], 0.5);
        let n = trapezoid.edges().len();
        let result = plan(&trapezoid, &every_grasp(n, SearchMethod::Pruned));
        assert_eq!(result.stats.rejected_by_verification, 0, "x = {x:e}");
        let widths: Vec<f64> = result.grasps.iter().map(|g| g.min_width()).collect();
        assert_eq!(widths.len(), 2, "x = {x:e}: {widths:?}");
        assert!(close(widths[0], 1.0, 1e-12), "x = {x:e}: {widths:?}");
        assert!(close(widths[1], 1.0, 1e-5), "x = {x:e}: {widths:?}");
        for g in &result.grasps {
            let c = &g.contacts;
            let (ei, ej) = (&trapezoid.edges()[c[0].edge], &trapezoid.edges()[c[1].edge]);
            check_regions_with(
                g.kind,
                ei,
                (c[0].start, c[0].end),
                ej,
                (c[1].start, c[1].end),
                1e-9 * trapezoid.scale(),
                8.0 * f64::EPSILON * x,
            )
            .unwrap_or_else(|e| panic!("x = {x:e}: {g:?}: {e}"));
        }
    }
}

#[test]
fn tiny_and_huge_coordinates_scale_the_grasps() {
    // A non-convex polygon with a hole, at unit scale and scaled by 1e-6 and 1e6, also far from
    // the origin: the ranked widths scale exactly with the object (to 1e-9 relative).
    let (outer, hole) = HEPTAGON_WITH_HOLE;
    let mu = Friction::PerEdge {
        outer: vec![0.3, 0.5, 0.8, 0.2, 1.1, 0.6, 0.4],
        holes: vec![vec![0.7, 0.9, 0.5]],
    };
    let make = |s: f64, t: DVec2| {
        let map = |p: &DVec2| t + s * *p;
        Polygon::try_new(
            outer.iter().map(map).collect(),
            vec![hole.iter().map(map).collect()],
            mu.clone(),
        )
        .unwrap()
    };
    let unit = plan_all(&make(1.0, DVec2::ZERO));
    assert!(unit.grasps.len() > 5);
    for (s, t) in [
        (1e-6, DVec2::ZERO),
        (1e6, DVec2::ZERO),
        (1e-6, v(1.0, -2.0)),
        (1.0, v(1e6, 1e6)),
        (1e6, v(-3e9, 2e9)),
    ] {
        let poly = make(s, t);
        let result = plan_all(&poly);
        assert_eq!(
            result.grasps.len(),
            unit.grasps.len(),
            "scale {s:e}, offset {t:?}"
        );
        for (a, b) in unit.grasps.iter().zip(&result.grasps) {
            assert_eq!(
                (a.kind, a.contacts[0].edge, a.contacts[1].edge),
                (b.kind, b.contacts[0].edge, b.contacts[1].edge)
            );
            assert!(
                close(b.min_width(), s * a.min_width(), 1e-9 * poly.scale()),
                "scale {s:e}"
            );
            assert!(
                close(b.max_width(), s * a.max_width(), 1e-9 * poly.scale()),
                "scale {s:e}"
            );
            for (ca, cb) in a.contacts.iter().zip(&b.contacts) {
                assert!((cb.start - (t + s * ca.start)).length() <= 1e-9 * poly.scale());
                assert!((cb.end - (t + s * ca.end)).length() <= 1e-9 * poly.scale());
            }
        }
        // And against the LP directly at this scale.
        let best = &result.grasps[0];
        let lp = reference_pair(
            &poly.edges()[best.contacts[0].edge],
            &poly.edges()[best.contacts[1].edge],
        )
        .get(best.kind)
        .unwrap();
        assert!(
            close(best.min_width(), lp.min_width, 1e-9 * poly.scale()),
            "scale {s:e}"
        );
    }
}

#[test]
fn collinear_input_edges_merge_and_a_region_spans_them() {
    // 3 × 3 square whose bottom side is given as three collinear input edges (equal friction):
    // one planning edge; the optimal regions across the square (μ·3 = 1.5, centred) run from
    // x = 0.75 to 2.25, across the input vertices at x = 1 and 2.
    #[rustfmt::skip]
    let outer = [
        v(0.0, 0.0), v(1.0, 0.0), v(2.0, 0.0), v(3.0, 0.0),
        v(3.0, 3.0), v(0.0, 3.0),
    ];
    let square = polygon(&outer, &[], 0.5);
    assert_eq!(square.edges().len(), 4);
    let result = plan_all(&square);
    let bottom = edge_index(&square, v(0.0, 0.0), v(3.0, 0.0));
    let top = edge_index(&square, v(3.0, 3.0), v(0.0, 3.0));
    let g = grasp_on(&result, bottom, top).expect("grasp across the square");
    assert!(close(g.min_width(), 1.5, 1e-12), "{g:?}");
    let c = g.contacts.iter().find(|c| c.edge == bottom).unwrap();
    assert!(
        close(c.start.x, 0.75, 1e-12) && close(c.end.x, 2.25, 1e-12),
        "{c:?}"
    );
    assert_eq!(c.input_edge, 0, "region starts on input edge 0: {c:?}");
    // The same square with the middle piece of different friction is not merged: the best
    // bottom-to-top region then lies on one piece only.
    let mixed = Polygon::try_new(
        outer.to_vec(),
        vec![],
        Friction::PerEdge {
            outer: vec![0.5, 0.4, 0.5, 0.5, 0.5, 0.5],
            holes: vec![],
        },
    )
    .unwrap();
    assert_eq!(mixed.edges().len(), 6);
    let result = plan_all(&mixed);
    let middle = edge_index(&mixed, v(1.0, 0.0), v(2.0, 0.0));
    let g = grasp_on(
        &result,
        middle,
        edge_index(&mixed, v(3.0, 3.0), v(0.0, 3.0)),
    )
    .expect("grasp");
    let lp = lp_min_width(&mixed, g.contacts[0].edge, g.contacts[1].edge);
    assert!(close(g.min_width(), lp, 1e-9), "{g:?} vs LP {lp}");
    assert!(
        g.min_width() <= 1.0 + 1e-12,
        "a region cannot leave its unit-length piece: {g:?}"
    );
    // The same square given clockwise, with a repeated vertex: the same planning edges and the
    // same ranked widths.
    let mut reversed: Vec<DVec2> = outer.iter().rev().copied().collect();
    reversed.insert(2, reversed[1]);
    let again = polygon(&reversed, &[], 0.5);
    assert_eq!(again.edges().len(), 4);
    let (r1, r2) = (plan_all(&square), plan_all(&again));
    assert_eq!(r1.grasps.len(), r2.grasps.len());
    for (a, b) in r1.grasps.iter().zip(&r2.grasps) {
        assert!(
            close(a.min_width(), b.min_width(), 1e-12)
                && close(a.max_width(), b.max_width(), 1e-12)
        );
    }
}

#[test]
fn reference_agrees_on_a_pair_given_as_bare_segments() {
    // Sanity link between the two entry points of the reference.
    let (e1, e2) = (
        edge(v(0.0, 0.0), v(2.0, 0.0), 0.4),
        edge(v(2.0, 1.0), v(0.0, 1.5), 0.6),
    );
    assert_eq!(
        reference_pair(&e1, &e2),
        reference_segments(e1.tail, e1.head, 0.4, e2.tail, e2.head, 0.6)
    );
}

#[test]
fn objects_far_from_the_origin_plan_like_at_the_origin() {
    far_from_origin(&[1e3, 1e5, 1e6, 1e7]);
}

/// A unit-size object at 1e8 has its coordinates rounded to 1.5e-8 (4e-9 of its scale);
/// `fcgrasp::verify` includes that rounding (ε·|coordinates|) in its off-edge and boundary
/// slack, so its grasps are kept.
#[test]
fn objects_at_1e8_from_the_origin() {
    far_from_origin(&[1e8]);
}

/// A unit-size non-convex polygon with a hole, translated by `offsets`: the same grasps, moved.
fn far_from_origin(offsets: &[f64]) {
    let (outer, hole) = HEPTAGON_WITH_HOLE;
    let make = |t: DVec2| {
        let map = |p: &DVec2| t + *p;
        Polygon::try_new(
            outer.iter().map(map).collect(),
            vec![hole.iter().map(map).collect()],
            Friction::Uniform(0.6),
        )
        .unwrap()
    };
    let home = plan_all(&make(DVec2::ZERO));
    assert!(home.grasps.len() > 10);
    for &off in offsets {
        let t = v(off, -0.7 * off);
        let poly = make(t);
        let result = plan_all(&poly);
        assert_eq!(result.grasps.len(), home.grasps.len(), "offset {off:e}");
        // Input rounding at this offset moves vertices by up to an ulp of the coordinates.
        let tol = 1e-9 * poly.scale() + 64.0 * f64::EPSILON * off;
        for (a, b) in home.grasps.iter().zip(&result.grasps) {
            assert!(
                close(a.min_width(), b.min_width(), tol)
                    && close(a.max_width(), b.max_width(), tol),
                "offset {off:e}"
            );
            for (ca, cb) in a.contacts.iter().zip(&b.contacts) {
                assert!(
                    (cb.midpoint() - (ca.midpoint() + t)).length() <= tol + 1e-9,
                    "offset {off:e}"
                );
            }
        }
    }
}

#[test]
fn grasps_narrower_than_the_minimum_width_are_counted_not_hidden() {
    // Issue 10: at x = 10¹⁰ the relative minimum width (10⁻¹⁰ × scale ≈ 1) discards both
    // width-1 grasps; the plan says so, and an absolute minimum width brings them back.
    let trapezoid = simple(&[v(0.0, 0.0), v(1e10, 0.0), v(4.0, 2.0), v(0.0, 2.0)], 0.5);
    for method in [SearchMethod::Exhaustive, SearchMethod::Pruned] {
        let options = PlanOptions {
            method,
            ..PlanOptions::default()
        };
        let hidden = plan(&trapezoid, &options);
        assert!(hidden.grasps.is_empty());
        assert!(close(
            hidden.stats.min_width,
            MIN_WIDTH_REL * trapezoid.scale(),
            0.0
        ));
        assert_eq!(hidden.stats.narrow.count, 2, "{:?}", hidden.stats);
        assert!(
            close(hidden.stats.narrow.widest, 1.0, 1e-5),
            "{:?}",
            hidden.stats
        );
        let shown = plan(
            &trapezoid,
            &PlanOptions {
                min_width: Some(0.5),
                ..options
            },
        );
        assert_eq!(shown.stats.rejected_by_verification, 0);
        assert_eq!(shown.grasps.len(), 2);
        assert_eq!(shown.stats.narrow.count, 0);
        let parallel = &shown.grasps[0];
        assert_eq!(
            (parallel.contacts[0].edge, parallel.contacts[1].edge),
            (0, 2)
        );
        assert!(close(parallel.min_width(), 1.0, 1e-12), "{parallel:?}");
    }
    // Regions of zero width (a wedge too wide to pinch, touching at its vertex) are not counted.
    let square = simple(&[v(0.0, 0.0), v(1.0, 0.0), v(1.0, 1.0), v(0.0, 1.0)], 0.5);
    assert_eq!(plan(&square, &PlanOptions::default()).stats.narrow.count, 0);
}
