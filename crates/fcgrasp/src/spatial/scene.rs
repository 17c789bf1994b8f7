//! A coloured triangle scene of a mesh with its grasps marked, for a PLY (or any mesh) writer.
//!
//! The mesh is grey. Each grasp adds, in its own colour, a thin box along each contact region,
//! a small octahedron at each contact point and a thin box along the grasp axis between them.
//! Marker sizes are relative to the mesh scale.

use glam::DVec3;

use crate::model::Region;
use crate::spatial::Grasp;
use crate::spatial::TriangleMesh;

/// Coloured triangles: plain data.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Scene {
    pub positions: Vec<DVec3>,
    /// sRGB colour per vertex.
    pub colors: Vec<[u8; 3]>,
    pub triangles: Vec<[usize; 3]>,
}

/// Distinct colours for successive grasps.
pub const GRASP_COLORS: [[u8; 3]; 6] = [
    [220, 40, 40],
    [40, 110, 230],
    [30, 170, 60],
    [230, 150, 20],
    [150, 60, 200],
    [20, 170, 170],
];

impl Scene {
    fn push_box(&mut self, a: DVec3, b: DVec3, half: f64, color: [u8; 3]) {
        let axis = b - a;
        let len = axis.length();
        let dir = if len > 0.0 { axis / len } else { DVec3::X };
        let u = dir.any_orthonormal_vector() * half;
        let v = dir.cross(u.normalize()) * half;
        let base = self.positions.len();
        for end in [a, b] {
            for (su, sv) in [(-1.0, -1.0), (1.0, -1.0), (1.0, 1.0), (-1.0, 1.0)] {
                self.positions.push(end + su * u + sv * v);
                self.colors.push(color);
            }
        }
        // Sides (outward), then the two end caps.
        for k in 0..4 {
            let j = (k + 1) % 4;
            self.triangles.push([base + k, base + j, base + 4 + j]);
            self.triangles.push([base + k, base + 4 + j, base + 4 + k]);
        }
        self.triangles.push([base, base + 3, base + 2]);
        self.triangles.push([base, base + 2, base + 1]);
        self.triangles.push([base + 4, base + 5, base + 6]);
        self.triangles.push([base + 4, base + 6, base + 7]);
    }

    fn push_octahedron(&mut self, c: DVec3, r: f64, color: [u8; 3]) {
        let base = self.positions.len();
        for d in [
            DVec3::X,
            -DVec3::X,
            DVec3::Y,
            -DVec3::Y,
            DVec3::Z,
            -DVec3::Z,
        ] {
            self.positions.push(c + r * d);
            self.colors.push(color);
        }
        for (a, b) in [(0, 2), (2, 1), (1, 3), (3, 0)] {
            self.triangles.push([base + a, base + b, base + 4]);
            self.triangles.push([base + b, base + a, base + 5]);
        }
    }
}

/// The mesh (grey) with `grasps` marked in [`GRASP_COLORS`] order.
pub fn scene(mesh: &TriangleMesh, grasps: &[Grasp]) -> Scene {
    let mut s = Scene {
        positions: mesh.positions().to_vec(),
        colors: vec![[190, 190, 190]; mesh.positions().len()],
        triangles: mesh.triangles().to_vec(),
    };
    let h = 0.004 * mesh.scale();
    for (k, g) in grasps.iter().enumerate() {
        let color = GRASP_COLORS[k % GRASP_COLORS.len()];
        for c in &g.contacts {
            // Lift the marker off the face a little so that it shows.
            let lift = c.normal * h;
            s.push_box(c.start + lift, c.end + lift, h, color);
            s.push_octahedron(c.midpoint(), 3.0 * h, color);
        }
        let [p, q] = g.points();
        s.push_box(p, q, 0.5 * h, color);
    }
    s
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::spatial::shapes::cuboid;
    use crate::spatial::MeshOptions;
    use crate::spatial::{plan, PlanOptions};
    use crate::spatial::{FaceOptions, FaceSet};

    #[test]
    fn scene_adds_closed_markers() {
        let (p, t) = cuboid(DVec3::ONE);
        let mesh = TriangleMesh::try_new(p, t, MeshOptions::default()).unwrap();
        let faces = FaceSet::build(&mesh, &FaceOptions::default()).unwrap();
        let plan = plan(&faces, &PlanOptions::default());
        let s = scene(&mesh, &plan.grasps);
        assert_eq!(s.positions.len(), s.colors.len());
        // Per grasp: 2 boxes of 8 + 2 octahedra of 6 + the axis box of 8 vertices.
        assert_eq!(
            s.positions.len(),
            8 + plan.grasps.len() * (2 * 8 + 2 * 6 + 8)
        );
        assert_eq!(
            s.triangles.len(),
            12 + plan.grasps.len() * (2 * 12 + 2 * 8 + 12)
        );
        // The markers are closed, outward surfaces: the whole scene validates as shells.
        let m = TriangleMesh::try_new(
            s.positions.clone(),
            s.triangles.clone(),
            MeshOptions {
                weld_rel: 0.0,
                ..MeshOptions::default()
            },
        )
        .unwrap();
        assert!(
            m.notes()
                .iter()
                .all(|n| !matches!(n, crate::spatial::MeshNote::Flipped { .. })),
            "{:?}",
            m.notes()
        );
    }
}
