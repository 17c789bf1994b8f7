//! Closed test and demo meshes: boxes, extrusions, frames with a through hole, convex hulls,
//! noisy spheres. Each returns `(positions, triangles)` with outward-facing triangles.

use glam::{DVec2, DVec3};

use crate::geom::ear_clip;

/// A raw triangle mesh: positions and triangles as index triples.
pub type RawMesh = (Vec<DVec3>, Vec<[usize; 3]>);

/// The axis-aligned box [0, size.x] × [0, size.y] × [0, size.z], 12 triangles.
pub fn cuboid(size: DVec3) -> RawMesh {
    let p = (0..8)
        .map(|i| {
            DVec3::new(
                (i & 1) as f64 * size.x,
                ((i >> 1) & 1) as f64 * size.y,
                ((i >> 2) & 1) as f64 * size.z,
            )
        })
        .collect();
    let quads = [
        [0, 2, 3, 1],
        [4, 5, 7, 6],
        [0, 1, 5, 4],
        [2, 6, 7, 3],
        [0, 4, 6, 2],
        [1, 3, 7, 5],
    ];
    (
        p,
        quads
            .iter()
            .flat_map(|q| [[q[0], q[1], q[2]], [q[0], q[2], q[3]]])
            .collect(),
    )
}

/// The prism over a simple counter-clockwise polygon `ring` (in the xy-plane) from z = 0 to
/// z = `height`. The caps are ear-clipped.
pub fn extrude(ring: &[DVec2], height: f64) -> RawMesh {
    let n = ring.len();
    let mut p: Vec<DVec3> = ring.iter().map(|q| DVec3::new(q.x, q.y, 0.0)).collect();
    p.extend(ring.iter().map(|q| DVec3::new(q.x, q.y, height)));
    let mut t = Vec::new();
    for [a, b, c] in ear_clip(ring) {
        t.push([a, c, b]); // bottom faces −z
        t.push([a + n, b + n, c + n]);
    }
    for k in 0..n {
        let j = (k + 1) % n;
        t.push([k, j, j + n]);
        t.push([k, j + n, k + n]);
    }
    (p, t)
}

/// The prism over the region between two counter-clockwise rings with the same number of
/// vertices, `inner` inside `outer`, each vertex of `inner` visible from the matching one of
/// `outer` (e.g. two concentric squares): a block with a through hole.
pub fn extrude_frame(outer: &[DVec2], inner: &[DVec2], height: f64) -> RawMesh {
    let n = outer.len();
    assert_eq!(n, inner.len());
    let mut p = Vec::new();
    for z in [0.0, height] {
        p.extend(outer.iter().map(|q| DVec3::new(q.x, q.y, z)));
        p.extend(inner.iter().map(|q| DVec3::new(q.x, q.y, z)));
    }
    let (o0, i0, o1, i1) = (0, n, 2 * n, 3 * n);
    let mut t = Vec::new();
    for k in 0..n {
        let j = (k + 1) % n;
        // Caps: quad outer k, outer j, inner j, inner k.
        t.push([o1 + k, o1 + j, i1 + j]);
        t.push([o1 + k, i1 + j, i1 + k]);
        t.push([o0 + k, i0 + j, o0 + j]);
        t.push([o0 + k, i0 + k, i0 + j]);
        // Outer wall faces out, inner wall faces into the hole.
        t.push([o0 + k, o0 + j, o1 + j]);
        t.push([o0 + k, o1 + j, o1 + k]);
        t.push([i0 + k, i1 + j, i0 + j]);
        t.push([i0 + k, i1 + k, i1 + j]);
    }
    (p, t)
}

/// The L-shaped hexagon [0, 2]² ∖ (1, 2]², counter-clockwise: the outline of the non-convex
/// test prisms (`extrude(&l_outline(), h)`), whose top and bottom faces split into two convex
/// pieces.
pub fn l_outline() -> [DVec2; 6] {
    [
        [0.0, 0.0],
        [2.0, 0.0],
        [2.0, 1.0],
        [1.0, 1.0],
        [1.0, 2.0],
        [0.0, 2.0],
    ]
    .map(|[x, y]| DVec2::new(x, y))
}

/// Convex hull of points in general position (incremental, exact `orient3d`), or `None` if
/// all points are coplanar.
pub fn convex_hull(points: &[DVec3]) -> Option<RawMesh> {
    let o3 = |a: DVec3, b: DVec3, c: DVec3, d: DVec3| {
        let k = |p: DVec3| robust::Coord3D {
            x: p.x,
            y: p.y,
            z: p.z,
        };
        // robust::orient3d > 0 iff d lies below the plane of a, b, c (seen counter-clockwise
        // from above), i.e. on the side opposite to (b − a) × (c − a).
        robust::orient3d(k(a), k(b), k(c), k(d))
    };
    let n = points.len();
    if n < 4 {
        return None;
    }
    let (i0, i1) = (0, 1);
    let i2 = (2..n).find(|&i| {
        (points[i1] - points[i0])
            .cross(points[i] - points[i0])
            .length_squared()
            > 0.0
    })?;
    let i3 =
        (2..n).find(|&i| i != i2 && o3(points[i0], points[i1], points[i2], points[i]) != 0.0)?;
    let mut faces: Vec<[usize; 3]> = if o3(points[i0], points[i1], points[i2], points[i3]) > 0.0 {
        // i3 is on the side opposite to the normal of (i0, i1, i2): that face is outward.
        vec![[i0, i1, i2], [i0, i3, i1], [i1, i3, i2], [i2, i3, i0]]
    } else {
        vec![[i0, i2, i1], [i0, i1, i3], [i1, i2, i3], [i2, i0, i3]]
    };
    for i in 0..n {
        if [i0, i1, i2, i3].contains(&i) {
            continue;
        }
        let p = points[i];
        // Visible: p strictly on the outer side of the face.
        let visible: Vec<bool> = faces
            .iter()
            .map(|f| o3(points[f[0]], points[f[1]], points[f[2]], p) < 0.0)
            .collect();
        if !visible.iter().any(|&v| v) {
            continue;
        }
        let mut directed = std::collections::HashSet::new();
        for (f, _) in faces.iter().zip(&visible).filter(|x| *x.1) {
            for k in 0..3 {
                directed.insert((f[k], f[(k + 1) % 3]));
            }
        }
        let mut next: Vec<[usize; 3]> = Vec::new();
        for (f, &vis) in faces.iter().zip(&visible) {
            if !vis {
                next.push(*f);
            }
        }
        for (f, _) in faces.iter().zip(&visible).filter(|x| *x.1) {
            for k in 0..3 {
                let (a, b) = (f[k], f[(k + 1) % 3]);
                if !directed.contains(&(b, a)) {
                    next.push([a, b, i]);
                }
            }
        }
        faces = next;
    }
    // Keep only used points.
    let mut map = vec![usize::MAX; n];
    let mut pos = Vec::new();
    for f in &mut faces {
        for v in f.iter_mut() {
            if map[*v] == usize::MAX {
                map[*v] = pos.len();
                pos.push(points[*v]);
            }
            *v = map[*v];
        }
    }
    Some((pos, faces))
}

/// A UV sphere of radius `r` with `rings` latitude bands and `segments` longitudes
/// (2·segments·(rings − 1) triangles), every vertex moved radially by a deterministic
/// pseudo-random amount in [−noise, noise]·r.
pub fn noisy_sphere(r: f64, rings: usize, segments: usize, noise: f64, seed: u64) -> RawMesh {
    scan_like_sphere(r, rings, segments, noise, 0.0, seed)
}

/// Like [`noisy_sphere`], and every vertex off the poles also moved along the sphere by up to
/// `jitter` (a fraction of the grid spacing, < 0.5) in latitude and longitude, so that the
/// triangles vary in size and shape as in a scan.
pub fn scan_like_sphere(
    r: f64,
    rings: usize,
    segments: usize,
    noise: f64,
    jitter: f64,
    seed: u64,
) -> RawMesh {
    let mut state = seed
        .wrapping_mul(6364136223846793005)
        .wrapping_add(1442695040888963407);
    let mut rnd = move || {
        state = state
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        ((state >> 11) as f64 / (1u64 << 53) as f64) * 2.0 - 1.0
    };
    let mut p = vec![DVec3::new(0.0, 0.0, -r * (1.0 + noise * rnd()))];
    for i in 1..rings {
        for j in 0..segments {
            let theta = std::f64::consts::PI * (i as f64 + jitter * rnd()) / rings as f64;
            let phi = std::f64::consts::TAU * (j as f64 + jitter * rnd()) / segments as f64;
            let rr = r * (1.0 + noise * rnd());
            p.push(
                rr * DVec3::new(
                    theta.sin() * phi.cos(),
                    theta.sin() * phi.sin(),
                    -theta.cos(),
                ),
            );
        }
    }
    p.push(DVec3::new(0.0, 0.0, r * (1.0 + noise * rnd())));
    let top = p.len() - 1;
    let at = |i: usize, j: usize| 1 + (i - 1) * segments + j % segments;
    let mut t = Vec::new();
    for j in 0..segments {
        t.push([0, at(1, j + 1), at(1, j)]);
        t.push([top, at(rings - 1, j), at(rings - 1, j + 1)]);
    }
    for i in 1..rings - 1 {
        for j in 0..segments {
            let (a, b, c, d) = (at(i, j), at(i, j + 1), at(i + 1, j + 1), at(i + 1, j));
            t.push([a, b, c]);
            t.push([a, c, d]);
        }
    }
    (p, t)
}

/// Applies the rigid motion x ↦ R x + t (R orthonormal, det R = 1) to a mesh.
pub fn transform(mesh: &RawMesh, rotation: glam::DMat3, translation: DVec3) -> RawMesh {
    (
        mesh.0.iter().map(|p| rotation * *p + translation).collect(),
        mesh.1.clone(),
    )
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::spatial::{MeshOptions, TriangleMesh};

    #[test]
    fn generated_meshes_are_closed_and_outward() {
        let l = l_outline();
        let sq = |h: f64, c: f64| {
            [[-h, -h], [h, -h], [h, h], [-h, h]].map(|[x, y]| DVec2::new(x + c, y + c))
        };
        let pts: Vec<DVec3> = (0..40)
            .map(|i| {
                let f = i as f64;
                DVec3::new(
                    (f * 1.3).sin(),
                    (f * 2.7).cos(),
                    (f * 0.77).sin() * (f * 0.31).cos(),
                )
            })
            .collect();
        for (name, mesh, volume) in [
            ("box", cuboid(DVec3::new(1.0, 2.0, 3.0)), Some(6.0)),
            ("L", extrude(&l, 1.0), Some(3.0)),
            (
                "frame",
                extrude_frame(&sq(1.5, 0.0), &sq(0.5, 0.0), 2.0),
                Some(16.0),
            ),
            ("hull", convex_hull(&pts).unwrap(), None),
            ("sphere", noisy_sphere(1.0, 12, 16, 0.01, 7), None),
        ] {
            let m = TriangleMesh::try_new(mesh.0, mesh.1, MeshOptions::default())
                .unwrap_or_else(|e| panic!("{name}: {e}"));
            assert!(m.notes().is_empty(), "{name}: {:?}", m.notes());
            assert_eq!(m.shells().len(), 1, "{name}");
            if let Some(v) = volume {
                assert!(
                    (m.shells()[0].volume - v).abs() < 1e-9,
                    "{name}: {}",
                    m.shells()[0].volume
                );
            }
        }
    }

    #[test]
    fn hull_contains_all_points() {
        let pts: Vec<DVec3> = (0..60)
            .map(|i| {
                let f = i as f64 + 0.5;
                DVec3::new((f * 12.9898).sin(), (f * 78.233).sin(), (f * 37.719).sin())
            })
            .collect();
        let (pos, tris) = convex_hull(&pts).unwrap();
        for t in &tris {
            let [a, b, c] = t.map(|i| pos[i]);
            let n = (b - a).cross(c - a);
            for p in &pts {
                assert!(n.dot(*p - a) <= 1e-12, "point outside face");
            }
        }
    }
}
