//! Spatial planner: known answers, invariance under rigid motions, pruned = exhaustive, every
//! grasp re-checked densely by code independent of the planner.

mod support;

use support::mesh::{faces_of, random_hull};

use fcgrasp::spatial::shapes::{
    convex_hull, cuboid, extrude, extrude_frame, l_outline, transform, RawMesh,
};
use fcgrasp::spatial::{
    self, FaceOptions, FaceSet, Grasp, MeshFriction, MeshOptions, Plan, PlanOptions, TriangleMesh,
};
use fcgrasp::{GraspKind, KindFilter, SearchMethod};
use glam::{DMat3, DVec2, DVec3};

fn plan(faces: &FaceSet, top_k: usize, method: SearchMethod) -> Plan {
    spatial::plan(
        faces,
        &PlanOptions {
            top_k,
            kinds: KindFilter::All,
            method,
            ..PlanOptions::default()
        },
    )
}

/// Independent dense check: `n` evenly spaced points on each region, every pair strictly inside
/// both cones except end-point pairs, which may lie on the boundary (relative slack 1e-8).
/// The cone test here is by angles (acos), unlike both the planner and the library verifier.
fn assert_holds_densely(g: &Grasp, n: usize) {
    let [a, b] = &g.contacts;
    let sign = if g.kind == GraspKind::Squeeze {
        1.0
    } else {
        -1.0
    };
    for i in 0..=n {
        for j in 0..=n {
            let p = a.start.lerp(a.end, i as f64 / n as f64);
            let q = b.start.lerp(b.end, j as f64 / n as f64);
            let w = sign * (q - p);
            let ang_a = (w.dot(-a.normal) / w.length()).clamp(-1.0, 1.0).acos();
            let ang_b = ((-w).dot(-b.normal) / w.length()).clamp(-1.0, 1.0).acos();
            let end = (i == 0 || i == n) && (j == 0 || j == n);
            let slack = if end { 1e-7 } else { 0.0 };
            assert!(
                ang_a < a.friction.atan() + slack && ang_b < b.friction.atan() + slack,
                "pair ({i},{j}) not force-closure: {ang_a} / {ang_b} vs {} / {}; {g:?}",
                a.friction.atan(),
                b.friction.atan()
            );
        }
    }
}

/// The pruned search reports the exhaustive search's grasps for each `top_k` of `ks`.
#[track_caller]
fn assert_pruned_is_exhaustive(faces: &FaceSet, ks: impl IntoIterator<Item = usize>) {
    for k in ks {
        assert_eq!(
            plan(faces, k, SearchMethod::Pruned).grasps,
            plan(faces, k, SearchMethod::Exhaustive).grasps
        );
    }
}

fn rotation(seed: f64) -> DMat3 {
    DMat3::from_axis_angle(
        DVec3::new(seed.sin(), 0.3 + seed.cos(), 0.7).normalize(),
        1.0 + seed,
    )
}

#[test]
fn unit_cube_gives_mu_along_the_diagonal() {
    for mu in [0.1, 0.5, 1.0, 1.4, 2.0] {
        let faces = faces_of(&cuboid(DVec3::ONE), MeshFriction::Uniform(mu));
        let result = plan(&faces, 10, SearchMethod::Pruned);
        assert_eq!(result.stats.rejected_by_verification, 0);
        // Three pairs of opposite faces, all squeeze, width min(μ, √2) each. Adjacent faces
        // (90° apart) join in only when 2·atan μ > 90°, i.e. μ > 1, and then rank below.
        if mu <= 1.0 {
            assert_eq!(result.grasps.len(), 3, "μ = {mu}");
        } else {
            assert_eq!(result.grasps.len(), 10, "μ = {mu}");
            assert!(result.grasps[3].min_width() < mu.min(2f64.sqrt()) - 1e-6);
            assert!(result.grasps[3..].iter().all(|g| g.contacts[0]
                .normal
                .dot(g.contacts[1].normal)
                .abs()
                < 1e-12));
        }
        let expect = mu.min(2f64.sqrt());
        for g in &result.grasps[..3] {
            assert_eq!(g.kind, GraspKind::Squeeze);
            assert!(
                (g.min_width() - expect).abs() < 1e-9,
                "μ = {mu}: {}",
                g.min_width()
            );
            assert!((g.max_width() - expect).abs() < 1e-9);
            let [a, b] = &g.contacts;
            assert!((a.normal + b.normal).length() < 1e-12, "opposite faces");
            // Along a diagonal of the face: the region direction has two equal components.
            let d = (a.end - a.start).normalize();
            let tangential: Vec<f64> = [d.x, d.y, d.z]
                .into_iter()
                .filter(|c| c.abs() > 1e-9)
                .collect();
            assert_eq!(tangential.len(), 2, "{d:?}");
            assert!((tangential[0].abs() - tangential[1].abs()).abs() < 1e-9);
            assert_holds_densely(g, 16);
        }
        for g in &result.grasps {
            assert_holds_densely(g, 16);
        }
        assert_eq!(
            result.grasps,
            plan(&faces, 10, SearchMethod::Exhaustive).grasps
        );
    }
}

fn widths(result: &Plan) -> Vec<(f64, f64, GraspKind)> {
    result
        .grasps
        .iter()
        .map(|g| (g.min_width(), g.max_width(), g.kind))
        .collect()
}

fn assert_same_widths(x: &[(f64, f64, GraspKind)], y: &[(f64, f64, GraspKind)], scale: f64) {
    assert_eq!(x.len(), y.len(), "{x:?} vs {y:?}");
    for (a, b) in x.iter().zip(y) {
        assert!(
            (a.0 - b.0).abs() < 1e-9 * scale && (a.1 - b.1).abs() < 1e-9 * scale && a.2 == b.2,
            "{x:?} vs {y:?}"
        );
    }
}

#[test]
fn box_and_prism_widths_are_invariant_under_rigid_motions() {
    let prism_ring = [(0.0, 0.0), (3.0, 0.0), (1.0, 2.0)].map(|(x, y)| DVec2::new(x, y));
    for (name, raw) in [
        ("box", cuboid(DVec3::new(1.0, 2.0, 3.0))),
        ("prism", extrude(&prism_ring, 1.5)),
    ] {
        let base = plan(
            &faces_of(&raw, MeshFriction::Uniform(0.6)),
            20,
            SearchMethod::Exhaustive,
        );
        assert!(!base.grasps.is_empty(), "{name}");
        for seed in [0.0, 1.3, 2.9] {
            let moved = transform(&raw, rotation(seed), DVec3::new(10.0 * seed, -3.0, 7.5));
            let faces = faces_of(&moved, MeshFriction::Uniform(0.6));
            let result = plan(&faces, 20, SearchMethod::Pruned);
            assert_same_widths(&widths(&base), &widths(&result), 10.0);
            for g in &result.grasps {
                assert_holds_densely(g, 8);
            }
        }
    }
    // Box: the best grasp is across the 1 × 2 faces (gap 3), width min(μ·3, √5) = 1.8.
    let b = plan(
        &faces_of(
            &cuboid(DVec3::new(1.0, 2.0, 3.0)),
            MeshFriction::Uniform(0.6),
        ),
        3,
        SearchMethod::Pruned,
    );
    assert!(
        (b.grasps[0].min_width() - 1.8).abs() < 1e-9,
        "{}",
        b.grasps[0].min_width()
    );
    // Next: across the 1 × 3 faces (gap 2): min(1.2, √10) = 1.2; then the 2 × 3 faces: 0.6.
    assert!((b.grasps[1].min_width() - 1.2).abs() < 1e-9);
    assert!((b.grasps[2].min_width() - 0.6).abs() < 1e-9);
}

#[test]
fn box_with_a_through_hole_has_expand_grasps_inside() {
    let sq = |h: f64| [[-h, -h], [h, -h], [h, h], [-h, h]].map(|[x, y]| DVec2::new(x, y));
    let raw = extrude_frame(&sq(2.0), &sq(0.5), 1.0);
    let faces = faces_of(&raw, MeshFriction::Uniform(0.5));
    let all = plan(&faces, 1000, SearchMethod::Exhaustive);
    assert_eq!(all.stats.rejected_by_verification, 0);
    let expand: Vec<_> = all
        .grasps
        .iter()
        .filter(|g| g.kind == GraspKind::Expand)
        .collect();
    assert!(!expand.is_empty());
    // Opposite hole walls are 1 apart and 1 × 1: expand width min(μ·1, √2) = 0.5.
    assert!(
        (expand[0].min_width() - 0.5).abs() < 1e-9,
        "{}",
        expand[0].min_width()
    );
    for g in &all.grasps {
        assert_holds_densely(g, 8);
    }
    assert_pruned_is_exhaustive(&faces, [1, 5, 20]);
}

#[test]
fn l_shaped_extrusion() {
    let l = l_outline();
    let faces = faces_of(&extrude(&l, 1.0), MeshFriction::Uniform(0.4));
    let all = plan(&faces, 1000, SearchMethod::Exhaustive);
    assert!(!all.grasps.is_empty());
    for g in &all.grasps {
        assert_holds_densely(g, 8);
        assert_eq!(g.kind, GraspKind::Squeeze);
    }
    assert_pruned_is_exhaustive(&faces, [1, 3, 10]);
}

#[test]
fn separate_shells_are_planned_separately_and_named() {
    let a = cuboid(DVec3::ONE);
    let b = transform(
        &cuboid(DVec3::new(2.0, 2.0, 2.0)),
        DMat3::IDENTITY,
        DVec3::new(5.0, 0.0, 0.0),
    );
    let mut pos = a.0.clone();
    pos.extend(&b.0);
    let mut tris = a.1.clone();
    tris.extend(b.1.iter().map(|t| t.map(|i| i + 8)));
    let faces = faces_of(&(pos, tris), MeshFriction::Uniform(0.5));
    let result = plan(&faces, 10, SearchMethod::Pruned);
    assert_eq!(result.stats.shells, 2);
    assert_eq!(result.grasps.len(), 6);
    // The big cube (shell 1) first: width 0.5 · 2 = 1.
    for (k, g) in result.grasps.iter().enumerate() {
        let shell = if k < 3 { 1 } else { 0 };
        assert_eq!(g.contacts[0].shell, shell);
        assert_eq!(g.contacts[1].shell, shell);
        assert!((g.min_width() - if k < 3 { 1.0 } else { 0.5 }).abs() < 1e-9);
        for c in &g.contacts {
            assert!(c
                .triangles
                .iter()
                .all(|&t| (shell * 12..shell * 12 + 12).contains(&t)));
        }
    }
}

#[test]
fn random_convex_hulls_pruned_equals_exhaustive_and_every_grasp_holds() {
    for seed in 0..40 {
        let (raw, friction) = random_hull(seed, 12 + (seed as usize % 20));
        let faces = faces_of(&raw, MeshFriction::PerTriangle(friction));
        for k in [1, 4, 15] {
            let p = plan(&faces, k, SearchMethod::Pruned);
            let e = plan(&faces, k, SearchMethod::Exhaustive);
            assert_eq!(p.grasps, e.grasps, "seed {seed}, k {k}");
            assert_eq!(p.stats.rejected_by_verification, 0);
            assert!(p.stats.pairs_evaluated <= e.stats.pairs_evaluated);
        }
        for g in &plan(&faces, 10_000, SearchMethod::Exhaustive).grasps {
            assert_holds_densely(g, 10);
        }
    }
}

/// A hexahedron: the unit cube with its top face tilted by `tilt` radians about the x-axis
/// through its centre line.
fn tilted_top_box(tilt: f64) -> RawMesh {
    let (mut p, t) = cuboid(DVec3::ONE);
    for v in p.iter_mut().filter(|v| v.z > 0.5) {
        v.z += (v.y - 0.5) * tilt.tan();
    }
    (p, t)
}

#[test]
fn nearly_parallel_faces_approach_the_parallel_result() {
    let base = plan(
        &faces_of(&tilted_top_box(0.0), MeshFriction::Uniform(0.5)),
        10,
        SearchMethod::Pruned,
    );
    for tilt in [1e-12, 1e-9, 1e-6] {
        let faces = faces_of(&tilted_top_box(tilt), MeshFriction::Uniform(0.5));
        let p = plan(&faces, 10, SearchMethod::Pruned);
        assert_eq!(p.grasps, plan(&faces, 10, SearchMethod::Exhaustive).grasps);
        assert_eq!(p.grasps.len(), base.grasps.len(), "tilt {tilt}");
        for (a, b) in p.grasps.iter().zip(&base.grasps) {
            assert!(
                (a.min_width() - b.min_width()).abs() < 1e-5,
                "tilt {tilt}: {} vs {}",
                a.min_width(),
                b.min_width()
            );
            assert_holds_densely(a, 8);
        }
    }
    // A visible tilt: the top/bottom pair narrows, and everything still holds.
    let faces = faces_of(&tilted_top_box(0.2), MeshFriction::Uniform(0.5));
    for g in &plan(&faces, 10, SearchMethod::Exhaustive).grasps {
        assert_holds_densely(g, 8);
    }
}

#[test]
fn adjacent_faces_grasp_iff_the_dihedral_angle_is_below_twice_phi() {
    // A wedge: the prism over a triangle with a 40° corner. Its two faces at that edge can be
    // pinched iff 2·atan μ > 40°, i.e. μ > tan 20° ≈ 0.364.
    let a = 40f64.to_radians();
    let ring = [
        DVec2::new(0.0, 0.0),
        DVec2::new(2.0, 0.0),
        DVec2::new(2.0 * a.cos(), 2.0 * a.sin()),
    ];
    let wedge = |mu| faces_of(&extrude(&ring, 1.0), MeshFriction::Uniform(mu));
    let corner_pair = |faces: &FaceSet| {
        let all = plan(faces, 1000, SearchMethod::Exhaustive);
        all.grasps.iter().any(|g| {
            let ns = [g.contacts[0].normal, g.contacts[1].normal];
            // The faces at the 40° corner: y = 0 (normal −y) and the slanted one.
            ns.iter().any(|n| (n.y + 1.0).abs() < 1e-9)
                && ns
                    .iter()
                    .any(|n| (n.dot(DVec3::new(-a.sin(), a.cos(), 0.0)) - 1.0).abs() < 1e-9)
        })
    };
    assert!(!corner_pair(&wedge(0.35)));
    assert!(corner_pair(&wedge(0.38)));
    for g in &plan(&wedge(0.38), 1000, SearchMethod::Exhaustive).grasps {
        assert_holds_densely(g, 8);
    }
}

mod property {
    use super::*;
    use proptest::prelude::*;

    proptest! {
        #![proptest_config(ProptestConfig { cases: 24, ..ProptestConfig::default() })]

        /// Pruned search = exhaustive search on hulls of random points with mixed friction.
        #[test]
        fn pruned_equals_exhaustive(
            pts in proptest::collection::vec((-2.0f64..2.0, -1.0f64..1.0, -1.5f64..1.5), 6..30),
            mus in proptest::collection::vec(0.1f64..1.2, 64),
            k in 1usize..12,
        ) {
            let points: Vec<DVec3> = pts.iter().map(|&(x, y, z)| DVec3::new(x, y, z)).collect();
            let Some(raw) = convex_hull(&points) else { return Ok(()) };
            let Ok(mesh) = TriangleMesh::try_new(raw.0, raw.1, MeshOptions::default()) else { return Ok(()) };
            let friction = (0..mesh.triangles().len()).map(|t| mus[t % mus.len()]).collect();
            let faces = FaceSet::build(&mesh, &FaceOptions { friction: MeshFriction::PerTriangle(friction), ..FaceOptions::default() }).unwrap();
            let p = plan(&faces, k, SearchMethod::Pruned);
            let e = plan(&faces, k, SearchMethod::Exhaustive);
            prop_assert_eq!(&p.grasps, &e.grasps);
            prop_assert_eq!(p.stats.rejected_by_verification, 0);
            for g in &p.grasps {
                assert_holds_densely(g, 6);
            }
        }
    }
}
