//! The supported ranges of coordinates and friction (docs/DERIVATION.md §8): inside them the
//! grasps and their quality measures are exact (they scale with the object, and follow the closed
//! forms up to μ = `MAX_FRICTION`), outside them the input is rejected with a typed error, in both
//! dimensions.
//!
//! Run: `cargo test -p fcgrasp --test scale`.

use fcgrasp::planar::{self, Polygon, PolygonError};
use fcgrasp::spatial::shapes::cuboid;
use fcgrasp::spatial::{
    self, FaceError, FaceOptions, FaceSet, MeshError, MeshFriction, MeshOptions, TriangleMesh,
};
use fcgrasp::{DVec2, Grasp, GraspKind, GraspQuality, Region, MAX_FRICTION};
use glam::DVec3;

/// Scales from 10⁻⁹ to 10¹², and the ends of each dimension's range.
const SCALES: [f64; 8] = [1e-9, 1e-6, 1e-3, 1.0, 1e3, 1e6, 1e9, 1e12];

fn rectangle_with(s: f64, mu: f64) -> Result<Polygon, PolygonError> {
    let ring = [[0.0, 0.0], [4.0, 0.0], [4.0, 2.0], [0.0, 2.0]];
    Polygon::try_new(
        ring.iter().map(|&[x, y]| s * DVec2::new(x, y)).collect(),
        vec![],
        planar::Friction::Uniform(mu),
    )
}

fn rectangle(s: f64) -> Result<Polygon, PolygonError> {
    rectangle_with(s, 1.5)
}

/// What a grasp is, with lengths divided by `s`: its kind, its two elements (edges or faces),
/// its regions, widths and quality.
type Key<P> = (GraspKind, [usize; 2], [[P; 2]; 2], [f64; 2], [f64; 4]);
type PlanarKey = Key<DVec2>;

fn grasp_key<R: Region>(g: &Grasp<R>, elements: [usize; 2], s: f64) -> Key<R::Point> {
    let regions = g.contacts.each_ref().map(|c| c.ends().map(|p| p / s));
    let widths = [g.min_width() / s, g.max_width() / s];
    (g.kind, elements, regions, widths, quality(&g.quality, s))
}

/// The top 50 of `poly`, nothing rejected.
fn plan_polygon_50(poly: &Polygon) -> planar::Plan {
    let result = planar::plan(
        poly,
        &planar::PlanOptions {
            top_k: 50,
            ..planar::PlanOptions::default()
        },
    );
    assert_eq!(result.stats.rejected_by_verification, 0);
    result
}

fn planar_keys(poly: &Polygon, s: f64) -> Vec<PlanarKey> {
    plan_polygon_50(poly)
        .grasps
        .iter()
        .map(|g| grasp_key(g, g.contacts.each_ref().map(|c| c.edge), s))
        .collect()
}

/// Whether `b` is `a` up to order (grasps of equal rank may swap places by rounding), matching
/// each element of `a` with a different one of `b`.
fn assert_same_set<T: std::fmt::Debug>(
    a: &[T],
    b: &[T],
    same: impl Fn(&T, &T) -> bool,
) -> Result<(), String> {
    if a.len() != b.len() {
        return Err(format!("{} vs {} grasps: {a:?} vs {b:?}", a.len(), b.len()));
    }
    let mut used = vec![false; b.len()];
    for x in a {
        let Some(k) = (0..b.len()).find(|&k| !used[k] && same(x, &b[k])) else {
            return Err(format!("{x:?} has no match in {b:?}"));
        };
        used[k] = true;
    }
    Ok(())
}

/// The quality measures with lengths divided by `s`.
fn quality(q: &GraspQuality, s: f64) -> [f64; 4] {
    [
        q.aperture / s,
        q.mu_required
            .expect("a reported grasp needs finite friction"),
        q.epsilon,
        q.axis_offset / s,
    ]
}

/// Same quality measures (to 10⁻⁹; ε and μ are dimensionless).
fn same_quality(a: &[f64; 4], b: &[f64; 4]) -> bool {
    a.iter().zip(b).all(|(x, y)| (x - y).abs() <= 1e-9)
}

fn close2(a: DVec2, b: DVec2) -> bool {
    (a - b).abs().max_element() <= 1e-12
}

#[test]
fn the_rectangle_scales_exactly_from_1e_9_to_1e12_and_to_the_range_ends() {
    let unit = planar_keys(&rectangle(1.0).unwrap(), 1.0);
    // Long sides and short sides (the whole short side, 2, both), and the four corners
    // (2·atan 1.5 > 90°).
    assert_eq!(unit.len(), 6, "{unit:?}");
    // The range ends: the rectangle's size is 4s, its largest coordinate 4s.
    let ends = [
        planar::MIN_SCALE / 4.0 * 1.0001,
        planar::MAX_COORDINATE / 4.0 * 0.9999,
    ];
    for s in SCALES.into_iter().chain(ends) {
        let keys = planar_keys(&rectangle(s).unwrap(), s);
        assert_same_set(&unit, &keys, |a, b| {
            (a.0, a.1) == (b.0, b.1)
                && same_quality(&a.4, &b.4)
                && (0..2).all(|k| {
                    close2(a.2[k][0], b.2[k][0])
                        && close2(a.2[k][1], b.2[k][1])
                        && (a.3[k] - b.3[k]).abs() <= 1e-12
                })
        })
        .unwrap_or_else(|e| panic!("s = {s:e}: {e}"));
    }
    assert!(matches!(
        rectangle(planar::MAX_COORDINATE / 4.0 * 1.01),
        Err(PolygonError::CoordinateOutOfRange { .. })
    ));
    assert!(matches!(
        rectangle(planar::MIN_SCALE / 4.0 * 0.99),
        Err(PolygonError::TooSmall { .. })
    ));
}

fn cube(s: f64) -> Result<TriangleMesh, MeshError> {
    let (p, t) = cuboid(DVec3::ONE);
    TriangleMesh::try_new(
        p.into_iter().map(|x| s * x).collect(),
        t,
        MeshOptions::default(),
    )
}

type SpatialKey = Key<DVec3>;

/// The faces of `mesh` at friction `mu` and their top 50, nothing rejected.
fn plan_mesh_50(mesh: &TriangleMesh, mu: f64) -> (FaceSet, spatial::Plan) {
    let faces = FaceSet::build(mesh, &FaceOptions::uniform(mu)).unwrap();
    let result = spatial::plan(
        &faces,
        &spatial::PlanOptions {
            top_k: 50,
            ..spatial::PlanOptions::default()
        },
    );
    assert_eq!(result.stats.rejected_by_verification, 0, "μ = {mu}");
    (faces, result)
}

fn spatial_keys(mesh: &TriangleMesh, mu: f64, s: f64) -> Vec<SpatialKey> {
    let (faces, result) = plan_mesh_50(mesh, mu);
    assert!(!result.grasps.is_empty(), "s = {s:e}");
    result
        .grasps
        .iter()
        .map(|g| {
            spatial::verify_grasp(&faces, g).unwrap();
            grasp_key(g, g.contacts.each_ref().map(|c| c.face), s)
        })
        .collect()
}

#[test]
fn the_cube_scales_exactly_from_1e_9_to_1e12_and_to_the_range_ends() {
    let ends = [
        spatial::MIN_SCALE * 1.0001,
        spatial::MAX_COORDINATE * 0.9999,
    ];
    // μ = 0.5: the three pairs of opposite faces, regions along a diagonal. μ = 1.5 > 1: also the
    // twelve pairs of adjacent faces, whose regions have a mirror image of equal widths (the
    // cube's symmetry), so rounding may pick either: those are compared by widths, and each is
    // verified.
    for (mu, count, regions) in [(0.5, 3, true), (1.5, 15, false)] {
        let unit = spatial_keys(&cube(1.0).unwrap(), mu, 1.0);
        assert_eq!(unit.len(), count, "{unit:?}");
        for s in SCALES.into_iter().chain(ends) {
            let keys = spatial_keys(&cube(s).unwrap(), mu, s);
            assert_same_set(&unit, &keys, |a, b| {
                (a.0, a.1) == (b.0, b.1)
                    && same_quality(&a.4, &b.4)
                    && (0..2).all(|k| {
                        (!regions
                            || (0..2).all(|e| (a.2[k][e] - b.2[k][e]).abs().max_element() <= 1e-12))
                            && (a.3[k] - b.3[k]).abs() <= 1e-12
                    })
            })
            .unwrap_or_else(|e| panic!("μ = {mu}, s = {s:e}: {e}"));
        }
    }
    assert_eq!(
        cube(spatial::MAX_COORDINATE * 1.01).unwrap_err(),
        MeshError::CoordinateOutOfRange {
            vertex: 1,
            value: spatial::MAX_COORDINATE * 1.01
        }
    );
    assert!(matches!(
        cube(spatial::MIN_SCALE * 0.99),
        Err(MeshError::TooSmall { .. })
    ));
}

#[test]
fn high_friction_up_to_the_limit_follows_the_closed_forms() {
    // The 4 × 2 rectangle: the long sides and the short sides whole (4 and 2), and at each corner
    // regions 2/μ … 2 from it on both sides (q − p inside both cones needs b₁ < μ·a₀ and
    // a₁ < μ·b₀ for distances a from the corner on one side and b on the other), width 2 − 2/μ.
    // The cube: opposite faces min(μ, √2) = √2; adjacent faces are a 90° wedge like the corner.
    for mu in [10.0, 1e3, 1e5, MAX_FRICTION] {
        let poly = rectangle_with(1.0, mu).unwrap();
        let result = plan_polygon_50(&poly);
        let widths: Vec<f64> = result.grasps.iter().map(|g| g.min_width()).collect();
        let corner = 2.0 - 2.0 / mu;
        let expected = [4.0, 2.0, corner, corner, corner, corner];
        assert_eq!(widths.len(), expected.len(), "μ = {mu}: {widths:?}");
        for (w, e) in widths.iter().zip(expected) {
            assert!((w - e).abs() <= 1e-9, "μ = {mu}: {widths:?}");
        }
        for g in &result.grasps {
            planar::verify_grasp(&poly, g).unwrap();
        }

        let (faces, result) = plan_mesh_50(&cube(1.0).unwrap(), mu);
        assert_eq!(result.grasps.len(), 15, "μ = {mu}");
        for (k, g) in result.grasps.iter().enumerate() {
            spatial::verify_grasp(&faces, g).unwrap();
            let opposite = g.contacts[0].normal.dot(g.contacts[1].normal) < -0.5;
            assert_eq!(opposite, k < 3, "μ = {mu}: grasp {k}");
            if opposite {
                assert!(
                    (g.min_width() - 2f64.sqrt()).abs() <= 1e-9,
                    "μ = {mu}: {g:?}"
                );
            }
        }
    }
}

#[test]
fn friction_beyond_the_limit_is_rejected_in_both_dimensions() {
    for mu in [MAX_FRICTION * 1.000001, 1e16, 1.4e154, 1e300] {
        assert_eq!(
            rectangle_with(1.0, mu).unwrap_err(),
            PolygonError::UniformFrictionOutOfRange { value: mu }
        );
        let err = FaceSet::build(&cube(1.0).unwrap(), &FaceOptions::uniform(mu)).unwrap_err();
        assert_eq!(err, FaceError::UniformFrictionOutOfRange { value: mu });
    }
    let mut per_triangle = vec![0.5; 12];
    per_triangle[7] = 2e6;
    let err = FaceSet::build(
        &cube(1.0).unwrap(),
        &FaceOptions {
            friction: MeshFriction::PerTriangle(per_triangle),
            ..FaceOptions::default()
        },
    )
    .unwrap_err();
    assert_eq!(
        err.to_string(),
        "triangle 7: friction coefficient 2e6 is out of the supported range (μ ≤ 1e6)"
    );
}

#[test]
fn mesh_grasps_narrower_than_the_minimum_width_are_counted() {
    // The unit cube at μ = 0.5: three grasps of width 0.5. With the minimum width at 0.5 they
    // are discarded and counted; just below, they are reported.
    let faces = FaceSet::build(&cube(1.0).unwrap(), &FaceOptions::default()).unwrap();
    for method in [
        fcgrasp::SearchMethod::Exhaustive,
        fcgrasp::SearchMethod::Pruned,
    ] {
        let with = |min_width| {
            spatial::plan(
                &faces,
                &spatial::PlanOptions {
                    method,
                    min_width: Some(min_width),
                    ..spatial::PlanOptions::default()
                },
            )
        };
        let hidden = with(0.5);
        assert!(hidden.grasps.is_empty());
        assert_eq!(hidden.stats.min_width, 0.5);
        assert_eq!(hidden.stats.narrow.count, 3, "{:?}", hidden.stats);
        assert!((hidden.stats.narrow.widest - 0.5).abs() <= 1e-12);
        let shown = with(0.4999);
        assert_eq!(shown.grasps.len(), 3);
        assert_eq!(shown.stats.narrow.count, 0);
    }
}
