//! Orthographic pictures of a mesh and its grasps, as plain 2-D data for an SVG writer.
//!
//! Conventions: the view looks along the unit vector **d** (from the eye into the scene). The
//! picture's right is **x̂** = normalize(**d** × **up**) and its up **ŷ** = **x̂** × **d** (y grows
//! upward: an SVG writer flips it), so that **x̂** × **ŷ** = −**d** points at the eye and the
//! picture is not mirrored.
//! Depth is **p**·**d** (larger is farther).

use glam::{DVec2, DVec3};

use crate::model::Region;
use crate::spatial::FaceSet;
use crate::spatial::Grasp;
use crate::spatial::TriangleMesh;

/// An orthographic camera.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct OrthoView {
    /// Unit viewing direction **d** (eye → scene).
    pub direction: DVec3,
    /// Picture right **x̂** and up **ŷ** (unit, orthogonal to **d**).
    pub right: DVec3,
    pub up: DVec3,
}

impl OrthoView {
    /// A view along `direction` with `up` projected to the picture's vertical, or `None` if
    /// `direction` is zero or parallel to `up`.
    pub fn try_new(direction: DVec3, up: DVec3) -> Option<OrthoView> {
        let d = direction.try_normalize()?;
        let right = d.cross(up).try_normalize()?;
        Some(OrthoView {
            direction: d,
            right,
            up: right.cross(d),
        })
    }

    /// The usual isometric-like view: from (1, −1.4, 0.9) towards the origin, z up.
    pub fn isometric() -> OrthoView {
        OrthoView::try_new(DVec3::new(-1.0, 1.4, -0.9), DVec3::Z).expect("valid view")
    }

    /// Picture coordinates of `p` (y up).
    pub fn project(&self, p: DVec3) -> DVec2 {
        DVec2::new(p.dot(self.right), p.dot(self.up))
    }

    /// Depth of `p` (larger is farther from the eye).
    pub fn depth(&self, p: DVec3) -> f64 {
        p.dot(self.direction)
    }
}

/// One projected triangle.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ViewTriangle {
    /// Input triangle index.
    pub triangle: usize,
    pub face: usize,
    pub points: [DVec2; 3],
    /// Mean depth of the corners.
    pub depth: f64,
    /// Lambert shade in [0, 1] from a light over the viewer's right shoulder.
    pub shade: f64,
}

/// A mesh seen by an [`OrthoView`].
#[derive(Clone, Debug, PartialEq)]
pub struct MeshView {
    /// Triangles facing the viewer, far to near (draw in order: painter's algorithm).
    pub triangles: Vec<ViewTriangle>,
    /// Edges between different planar faces and open edges (a wireframe of the faces), projected.
    pub edges: Vec<[DVec2; 2]>,
    /// Silhouette: edges between a triangle facing the viewer and one facing away, and open
    /// edges (the outline drawing; for a scan much shorter than `edges`).
    pub silhouette: Vec<[DVec2; 2]>,
    /// Bounding box of the projected mesh: lower-left and upper-right corners.
    pub bounds: [DVec2; 2],
}

/// A grasp seen by an [`OrthoView`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct GraspView {
    /// The two contact regions.
    pub regions: [[DVec2; 2]; 2],
    /// The contact points (region midpoints); the grasp axis joins them.
    pub points: [DVec2; 2],
    /// Depths of the contact points (to decide what the mesh hides).
    pub depths: [f64; 2],
}

/// Projects the mesh: shaded front-facing triangles sorted far to near, and face edges.
pub fn view_mesh(mesh: &TriangleMesh, faces: &FaceSet, view: &OrthoView) -> MeshView {
    let light = (-view.direction + 0.6 * view.right + 0.8 * view.up).normalize();
    let mut triangles = Vec::new();
    let mut lo = DVec2::splat(f64::INFINITY);
    let mut hi = DVec2::splat(f64::NEG_INFINITY);
    for t in 0..mesh.triangles().len() {
        let c = mesh.corners(t);
        for p in c {
            let q = view.project(p);
            lo = lo.min(q);
            hi = hi.max(q);
        }
        let n = mesh.normal(t);
        if n.dot(view.direction) >= 0.0 {
            continue;
        }
        triangles.push(ViewTriangle {
            triangle: t,
            face: faces.triangle_face[t],
            points: c.map(|p| view.project(p)),
            depth: c.iter().map(|p| view.depth(*p)).sum::<f64>() / 3.0,
            shade: 0.25 + 0.75 * n.dot(light).max(0.0),
        });
    }
    triangles.sort_by(|a, b| {
        b.depth
            .total_cmp(&a.depth)
            .then(a.triangle.cmp(&b.triangle))
    });
    let front = |t: usize| mesh.normal(t).dot(view.direction) < 0.0;
    let mut edges = Vec::new();
    let mut silhouette = Vec::new();
    for t in 0..mesh.triangles().len() {
        let tri = mesh.triangles()[t];
        for (k, nb) in mesh.neighbours(t).into_iter().enumerate() {
            let (feature, outline) = match nb {
                None => (true, true),
                Some(u) => (
                    u > t && faces.triangle_face[u] != faces.triangle_face[t],
                    u > t && front(u) != front(t),
                ),
            };
            if feature || outline {
                let (a, b) = (mesh.positions()[tri[k]], mesh.positions()[tri[(k + 1) % 3]]);
                let seg = [view.project(a), view.project(b)];
                if feature {
                    edges.push(seg);
                }
                if outline {
                    silhouette.push(seg);
                }
            }
        }
    }
    MeshView {
        triangles,
        edges,
        silhouette,
        bounds: [lo, hi],
    }
}

/// Projects a grasp.
pub fn view_grasp(grasp: &Grasp, view: &OrthoView) -> GraspView {
    let points = grasp.points();
    GraspView {
        regions: [0, 1].map(|k| grasp.contacts[k].ends().map(|p| view.project(p))),
        points: points.map(|p| view.project(p)),
        depths: points.map(|p| view.depth(p)),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::spatial::shapes::cuboid;
    use crate::spatial::FaceOptions;
    use crate::spatial::MeshOptions;

    #[test]
    fn cube_from_a_corner_shows_three_faces() {
        let (p, t) = cuboid(DVec3::ONE);
        let mesh = TriangleMesh::try_new(p, t, MeshOptions::default()).unwrap();
        let faces = FaceSet::build(&mesh, &FaceOptions::default()).unwrap();
        let view = OrthoView::isometric();
        let v = view_mesh(&mesh, &faces, &view);
        assert_eq!(v.triangles.len(), 6);
        // Far to near.
        assert!(v.triangles.windows(2).all(|w| w[0].depth >= w[1].depth));
        // 12 cube edges between different faces (the square diagonals are inside faces).
        assert_eq!(v.edges.len(), 12);
        // From a corner, the silhouette is a hexagon.
        assert_eq!(v.silhouette.len(), 6);
        // Not mirrored: right × up = −direction (towards the eye).
        assert!((view.right.cross(view.up) + view.direction).length() < 1e-12);
        assert!(v.bounds[0].x < v.bounds[1].x && v.bounds[0].y < v.bounds[1].y);
        assert!(OrthoView::try_new(DVec3::Z, DVec3::Z).is_none());
    }
}
