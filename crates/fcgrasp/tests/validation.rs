//! Input validation through `Polygon::try_new`: one test per `PolygonError` variant, asserting
//! the exact variant and the input indices it names, plus the degenerate contacts (T-junctions,
//! fold-backs, shared vertices, collinear overlaps, nearly touching rings) and the documented
//! choice among several problems.
//!
//! Run: `cargo test -p fcgrasp --test validation`.

use fcgrasp::planar::shapes::{comb, regular_polygon, star, NoisyBlob};
use fcgrasp::planar::{Friction, Polygon, PolygonError, PolygonNote};
use fcgrasp::DVec2;

fn v(x: f64, y: f64) -> DVec2 {
    DVec2::new(x, y)
}

fn pts(coords: &[(f64, f64)]) -> Vec<DVec2> {
    coords.iter().map(|&(x, y)| v(x, y)).collect()
}

fn try_polygon(outer: &[(f64, f64)], holes: &[&[(f64, f64)]]) -> Result<Polygon, PolygonError> {
    Polygon::try_new(
        pts(outer),
        holes.iter().map(|h| pts(h)).collect(),
        Friction::Uniform(0.5),
    )
}

/// Asserts that `try_polygon(outer, holes)` fails with `want`.
#[track_caller]
fn assert_rejected(outer: &[(f64, f64)], holes: &[&[(f64, f64)]], want: PolygonError) {
    assert_eq!(try_polygon(outer, holes).unwrap_err(), want);
}

/// The error of input edges `edge_a` and `edge_b` of ring `ring` touching.
fn self_intersection(ring: usize, edge_a: usize, edge_b: usize) -> PolygonError {
    PolygonError::SelfIntersection {
        ring,
        edge_a,
        edge_b,
    }
}

/// The error of two rings touching, each named as (ring, input edge).
fn rings_intersect(
    (ring_a, edge_a): (usize, usize),
    (ring_b, edge_b): (usize, usize),
) -> PolygonError {
    PolygonError::RingsIntersect {
        ring_a,
        edge_a,
        ring_b,
        edge_b,
    }
}

/// The error of [`SQUARE`] with [`TRIANGLE_HOLE`] and per-edge friction: 0.5 on the square's
/// four edges, `holes` on the holes.
fn friction_error(holes: Vec<Vec<f64>>) -> PolygonError {
    let friction = Friction::PerEdge {
        outer: vec![0.5; 4],
        holes,
    };
    Polygon::try_new(pts(SQUARE), vec![pts(TRIANGLE_HOLE)], friction).unwrap_err()
}

const SQUARE: &[(f64, f64)] = &[(0.0, 0.0), (10.0, 0.0), (10.0, 10.0), (0.0, 10.0)];
const TRIANGLE_HOLE: &[(f64, f64)] = &[(2.0, 2.0), (2.0, 4.0), (4.0, 2.0)];

// --- One test per variant -------------------------------------------------------------------

#[test]
fn too_few_vertices() {
    // The hole's four vertices are two distinct points, repeated.
    let err = try_polygon(
        SQUARE,
        &[
            TRIANGLE_HOLE,
            &[(5.0, 5.0), (5.0, 5.0), (6.0, 5.0), (6.0, 5.0)],
        ],
    )
    .unwrap_err();
    assert_eq!(err, PolygonError::TooFewVertices { ring: 2, count: 2 });
}

#[test]
fn non_finite_coordinate() {
    let err = try_polygon(
        SQUARE,
        &[&[(2.0, 2.0), (2.0, 4.0), (f64::NEG_INFINITY, 2.0)]],
    )
    .unwrap_err();
    assert_eq!(
        err,
        PolygonError::NonFiniteCoordinate { ring: 1, vertex: 2 }
    );
}

#[test]
fn zero_area() {
    let err =
        try_polygon(SQUARE, &[&[(2.0, 2.0), (3.0, 3.0), (5.0, 5.0), (4.0, 4.0)]]).unwrap_err();
    assert_eq!(err, PolygonError::ZeroArea { ring: 1 });
}

#[test]
fn self_intersection_names_input_edges() {
    // A bow tie with a repeated vertex: input edge 1 has zero length and is dropped; input
    // edges 0 and 3 cross at (1, 1).
    let bow_tie = [(0.0, 0.0), (2.0, 2.0), (2.0, 2.0), (2.0, 0.0), (0.0, 2.0)];
    assert_rejected(&bow_tie, &[], self_intersection(0, 0, 3));
    // The same ring the other way round is reversed by the constructor; the indices are still
    // those of the input: edge 0 (0,2)→(2,0) crosses edge 3 (2,2)→(0,0).
    let reversed: Vec<(f64, f64)> = bow_tie.iter().rev().copied().collect();
    assert_rejected(&reversed, &[], self_intersection(0, 0, 3));
}

#[test]
fn rings_intersect_names_rings_and_input_edges() {
    // The hole crosses the outer ring's right side (edge 1) with its edges 0 and 2; the pair
    // with the earliest later edge is (outer 1, hole 0).
    let hole = [(8.0, 4.0), (12.0, 4.0), (12.0, 6.0), (8.0, 6.0)];
    assert_rejected(SQUARE, &[&hole], rings_intersect((0, 1), (1, 0)));
}

#[test]
fn hole_outside() {
    // Hole 1 (ring 1) is fine, ring 2 lies outside.
    let far = [(20.0, 2.0), (24.0, 2.0), (24.0, 4.0)];
    assert_rejected(
        SQUARE,
        &[TRIANGLE_HOLE, &far],
        PolygonError::HoleOutside { ring: 2 },
    );
}

#[test]
fn hole_inside_hole() {
    let big = [(1.0, 1.0), (9.0, 1.0), (9.0, 9.0), (1.0, 9.0)];
    let small = [(4.0, 4.0), (6.0, 4.0), (6.0, 6.0)];
    assert_rejected(
        SQUARE,
        &[&big, &small],
        PolygonError::HoleInsideHole {
            ring: 2,
            container: 1,
        },
    );
    // The contained hole is reported whichever comes first.
    assert_rejected(
        SQUARE,
        &[&small, &big],
        PolygonError::HoleInsideHole {
            ring: 1,
            container: 2,
        },
    );
}

#[test]
fn invalid_friction() {
    assert_eq!(
        friction_error(vec![vec![0.5, 0.5, -0.5]]),
        PolygonError::InvalidFriction {
            ring: 1,
            edge: 2,
            value: -0.5
        }
    );
}

#[test]
fn friction_beyond_the_supported_range() {
    use fcgrasp::MAX_FRICTION;
    let friction = Friction::PerEdge {
        outer: vec![0.5, 0.5, MAX_FRICTION, 0.5],
        holes: vec![vec![0.5, MAX_FRICTION * 1.5, 0.5]],
    };
    let err = Polygon::try_new(pts(SQUARE), vec![pts(TRIANGLE_HOLE)], friction).unwrap_err();
    assert_eq!(
        err,
        PolygonError::FrictionOutOfRange {
            ring: 1,
            edge: 1,
            value: 1.5e6
        }
    );
    assert_eq!(
        err.to_string(),
        "ring 1, edge 1: friction coefficient 1.5e6 is out of the supported range (μ ≤ 1e6)"
    );
    for mu in [1e16, 1.4e154, 1e300] {
        assert_eq!(
            Polygon::try_new(pts(SQUARE), vec![], Friction::Uniform(mu)).unwrap_err(),
            PolygonError::UniformFrictionOutOfRange { value: mu }
        );
    }
    assert!(Polygon::try_new(pts(SQUARE), vec![], Friction::Uniform(MAX_FRICTION)).is_ok());
}

#[test]
fn friction_count_mismatch() {
    assert_eq!(
        friction_error(vec![vec![0.5; 4]]),
        PolygonError::FrictionCountMismatch {
            ring: 1,
            expected: 3,
            found: 4
        }
    );
}

#[test]
fn friction_hole_count_mismatch() {
    assert_eq!(
        friction_error(vec![vec![0.5; 3], vec![0.5; 3]]),
        PolygonError::FrictionHoleCountMismatch {
            expected: 1,
            found: 2
        }
    );
}

// --- Degenerate contacts, each on purpose ---------------------------------------------------

#[test]
fn consecutive_edges_folding_back_are_a_self_intersection() {
    // Edge 1 runs from (4,0) back to (2,0), over edge 0.
    let spike = [(0.0, 0.0), (4.0, 0.0), (2.0, 0.0), (2.0, 3.0)];
    assert_rejected(&spike, &[], self_intersection(0, 0, 1));
    // Collinear consecutive edges in the same direction are fine (and merged).
    let poly = try_polygon(&[(0.0, 0.0), (2.0, 0.0), (4.0, 0.0), (2.0, 3.0)], &[]).unwrap();
    assert_eq!(poly.edges().len(), 3);
}

#[test]
fn vertex_on_another_edge_is_a_self_intersection() {
    // Vertex 3 (2, 0) lies exactly on edge 0: a T-junction.
    let ring = [(0.0, 0.0), (4.0, 0.0), (4.0, 4.0), (2.0, 0.0), (0.0, 4.0)];
    assert_rejected(&ring, &[], self_intersection(0, 0, 2));
}

#[test]
fn ring_touching_itself_at_a_vertex_is_a_self_intersection() {
    // Vertices 1 and 4 coincide: a pinch.
    #[rustfmt::skip]
    let pinch = [
        (0.0, 0.0), (2.0, 1.0), (4.0, 0.0),
        (4.0, 2.0), (2.0, 1.0), (0.0, 2.0),
    ];
    assert_rejected(&pinch, &[], self_intersection(0, 0, 3));
}

#[test]
fn holes_sharing_a_vertex_intersect() {
    // Both holes are given counter-clockwise and reversed by the constructor. They share the
    // point (4, 4): hole 1's edges 1 and 2 meet hole 2's edges 3 and 0 there.
    let a = [(2.0, 2.0), (4.0, 2.0), (4.0, 4.0), (2.0, 4.0)];
    let b = [(4.0, 4.0), (6.0, 4.0), (6.0, 6.0), (4.0, 6.0)];
    assert_rejected(SQUARE, &[&a, &b], rings_intersect((1, 1), (2, 0)));
}

#[test]
fn hole_along_the_outer_boundary_intersects() {
    // Collinear overlap: the hole's edge 0 lies on the outer ring's edge 0.
    let hole = [(2.0, 0.0), (4.0, 0.0), (3.0, 3.0)];
    assert_rejected(SQUARE, &[&hole], rings_intersect((0, 0), (1, 0)));
}

#[test]
fn nearly_touching_rings_are_valid_and_one_ulp_further_they_cross() {
    let tiny = f64::from_bits(1); // the smallest positive double
    let inside = [(2.0, tiny), (4.0, 2.0), (3.0, 3.0)];
    let poly = try_polygon(SQUARE, &[&inside]).unwrap();
    assert_eq!(poly.rings().len(), 2);
    let across = [(2.0, -tiny), (4.0, 2.0), (3.0, 3.0)];
    assert_rejected(SQUARE, &[&across], rings_intersect((0, 0), (1, 0)));
    // A vertex exactly on, or one ulp off, a slanted edge far from the origin.
    let (a, b) = (v(1e8 + 0.5, 1e8 + 0.5), v(1e8 + 12.0, 1e8 + 12.0));
    let on = v(1e8 + 6.0, 1e8 + 6.0);
    let off = v(1e8 + 6.0, f64::from_bits((1e8f64 + 6.0).to_bits() + 1));
    let outer = vec![a, b, v(1e8 + 12.0, 1e8 + 20.0), v(1e8, 1e8 + 20.0)];
    let hole = |p: DVec2| vec![p, v(1e8 + 6.0, 1e8 + 10.0), v(1e8 + 4.0, 1e8 + 10.0)];
    assert!(Polygon::try_new(outer.clone(), vec![hole(off)], Friction::Uniform(0.5)).is_ok());
    assert_eq!(
        Polygon::try_new(outer, vec![hole(on)], Friction::Uniform(0.5)).unwrap_err(),
        rings_intersect((0, 0), (1, 0))
    );
}

#[test]
fn vertical_edges_and_ties_are_handled() {
    // A comb's many vertical edges and shared coordinates, upright and sideways.
    for shape in [comb(200).unwrap(), comb(200).unwrap().transposed()] {
        let poly = shape.to_polygon(0.4).unwrap();
        assert_eq!(poly.edges().len(), 800);
    }
    // Two vertical edges of one ring overlapping: input edges 1 and 5 share [1, 3] × {1}.
    #[rustfmt::skip]
    let ring = [
        (0.0, 0.0), (1.0, 0.0), (1.0, 3.0), (2.0, 3.0),
        (2.0, 4.0), (1.0, 4.0), (1.0, 1.0), (0.0, 1.0),
    ];
    assert_rejected(&ring, &[], self_intersection(0, 1, 5));
}

// --- Which problem is reported --------------------------------------------------------------

#[test]
fn intersections_take_precedence_over_containment() {
    // Hole 1 lies outside; hole 2 crosses the outer ring. The intersection is reported.
    let far = [(20.0, 2.0), (24.0, 2.0), (24.0, 4.0)];
    let crossing = [(8.0, 4.0), (12.0, 4.0), (12.0, 6.0)];
    assert_rejected(SQUARE, &[&far, &crossing], rings_intersect((0, 1), (2, 0)));
}

#[test]
fn the_first_edge_touching_an_earlier_one_is_reported() {
    // Ring 0 crosses itself late (edges 4 and 6) and ring 1 crosses ring 0 early; the reported
    // pair is the one whose later edge comes first in (ring, edge) order: (0/4, 0/6).
    #[rustfmt::skip]
    let outer = [
        (0.0, 0.0), (10.0, 0.0), (10.0, 10.0),
        (7.0, 10.0), (7.0, 13.0), (3.0, 11.0), (3.0, 13.0), (5.0, 11.0),
        (0.0, 10.0),
    ];
    let crossing = [(8.0, -1.0), (9.0, 1.0), (7.0, 1.0)];
    assert_rejected(&outer, &[&crossing], self_intersection(0, 4, 6));
    // Without the self-intersection the hole's crossing is reported: its edge 0 crosses the
    // outer edge 0 and so does its edge 1; edge 0 comes first.
    let fine = [(0.0, 0.0), (10.0, 0.0), (10.0, 10.0), (0.0, 10.0)];
    assert_rejected(&fine, &[&crossing], rings_intersect((0, 0), (1, 0)));
}

#[test]
fn large_comb_with_one_tooth_bent_onto_its_neighbour() {
    // Comb of T teeth: vertex 3 + 4j is the top-left corner of tooth T − 1 − j. Move the one
    // of tooth 500 onto the top-right corner of tooth 499 (vertex a + 3): the top edge of
    // tooth 500 (input edge a − 1) then ends where tooth 499's right side (edge a + 2) ends.
    let teeth = 1000;
    let mut shape = comb(teeth).unwrap();
    let a = 3 + 4 * (teeth - 1 - 500);
    shape.outer[a] = shape.outer[a + 3];
    assert_eq!(
        shape.to_polygon(0.5).unwrap_err(),
        self_intersection(0, a - 1, a + 2)
    );
}

#[test]
fn generated_shapes_pass() {
    for seed in 0..4 {
        let blob = NoisyBlob::new(5_000, seed)
            .with_holes(20, 16)
            .generate()
            .unwrap();
        let poly = blob.to_polygon(0.5).unwrap();
        assert_eq!(poly.rings().len(), 21);
        assert!(poly.notes().is_empty());
    }
    star(10_000, 0.2, 1.0).unwrap().to_polygon(0.5).unwrap();
    regular_polygon(10_000, 1.0)
        .unwrap()
        .to_polygon(0.5)
        .unwrap();
}

#[test]
fn reversed_and_deduplicated_rings_still_validate() {
    // Clockwise outer ring with a closing vertex: both changes are noted, validation passes.
    let mut outer: Vec<(f64, f64)> = SQUARE.iter().rev().copied().collect();
    outer.push(outer[0]);
    let poly = try_polygon(&outer, &[TRIANGLE_HOLE]).unwrap();
    assert!(poly.notes().contains(&PolygonNote::Reoriented { ring: 0 }));
    assert!(poly
        .notes()
        .contains(&PolygonNote::RepeatedVertexDropped { ring: 0, vertex: 0 }));
}

#[test]
fn error_messages_name_the_problem() {
    let msg = PolygonError::SelfIntersection {
        ring: 0,
        edge_a: 4,
        edge_b: 6,
    }
    .to_string();
    assert_eq!(
        msg,
        "ring 0: edge 4 and edge 6 intersect (the ring is not simple)"
    );
    let msg = PolygonError::HoleInsideHole {
        ring: 2,
        container: 1,
    }
    .to_string();
    assert_eq!(msg, "ring 2: the hole lies inside hole ring 1");
}
