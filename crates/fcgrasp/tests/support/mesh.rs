//! Mesh fixtures of the spatial tests: faces of a raw mesh, random convex hulls, the C prism.

use fcgrasp::spatial::shapes::{convex_hull, extrude, RawMesh};
use fcgrasp::spatial::{FaceOptions, FaceSet, MeshFriction, MeshOptions, TriangleMesh};
use glam::{DVec2, DVec3};

/// The planar faces of a closed raw mesh with the given friction.
pub fn faces_of(raw: &RawMesh, friction: MeshFriction) -> FaceSet {
    let mesh = TriangleMesh::try_new(raw.0.clone(), raw.1.clone(), MeshOptions::default()).unwrap();
    FaceSet::build(
        &mesh,
        &FaceOptions {
            friction,
            ..FaceOptions::default()
        },
    )
    .unwrap()
}

/// The convex hull of `n` random points in [−2, 2] × [−1, 1] × [−1.5, 1.5] (xorshift from
/// `seed`), with random per-triangle friction in [0.2, 1).
pub fn random_hull(seed: u64, n: usize) -> (RawMesh, Vec<f64>) {
    let mut rng = super::rng::Rng(seed.wrapping_mul(0x9E3779B97F4A7C15) | 1);
    let mut rnd = move || rng.unit();
    let pts: Vec<DVec3> = (0..n)
        .map(|_| DVec3::new(rnd() * 4.0 - 2.0, rnd() * 2.0 - 1.0, rnd() * 3.0 - 1.5))
        .collect();
    let raw = convex_hull(&pts).unwrap();
    let friction = (0..raw.1.len()).map(|_| 0.2 + 0.8 * rnd()).collect();
    (raw, friction)
}

/// The prism of height `h` over a C: [0, 4] × [0, 3] less the slot [1, 4] × [1, 2] (width 1,
/// open towards +x), for expand grasps and blocked fingers (the CLI's
/// `tests/data/c_prism.obj` has h = 1.5).
pub fn c_prism(h: f64) -> RawMesh {
    let ring = [
        (0.0, 0.0),
        (4.0, 0.0),
        (4.0, 1.0),
        (1.0, 1.0),
        (1.0, 2.0),
        (4.0, 2.0),
        (4.0, 3.0),
        (0.0, 3.0),
    ]
    .map(|(x, y)| DVec2::new(x, y));
    extrude(&ring, h)
}
