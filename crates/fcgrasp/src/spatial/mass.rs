//! Centroid and characteristic length of each shell, for the quality measures.
//!
//! A closed shell is a solid: its centroid is the volume centroid
//! **o** = Σₜ Vₜ·(**r** + **a**ₜ + **b**ₜ + **c**ₜ)/4 / Σₜ Vₜ, with the signed volumes
//! Vₜ = (**a**ₜ − **r**)·((**b**ₜ − **r**) × (**c**ₜ − **r**))/6 of the tetrahedra spanned by a
//! reference point **r** (the shell's first vertex, against cancellation) and each outward
//! triangle. An open shell (accepted with `allow_open`) has no volume: its centroid is the area
//! centroid of its triangles. The characteristic length is the largest distance from the
//! centroid to a vertex of the shell (the maximum radius), which scales torques in ε.
//!
//! Grasps are formed within a shell, so each grasp's measures use its own shell's centroid
//! (several shells in one file are taken as separate parts). An inner cavity shell is oriented
//! by its own volume, so it is measured as a solid of its own.

use glam::DVec3;

use crate::spatial::TriangleMesh;

/// Centroid and maximum radius of one shell.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ShellMass {
    /// Volume centroid (closed shells) or area centroid (open shells).
    pub centroid: DVec3,
    /// Largest distance from `centroid` to a vertex of the shell.
    pub max_radius: f64,
    /// Whether `centroid` is a volume centroid.
    pub solid: bool,
}

impl ShellMass {
    /// The mass properties of every shell of `mesh`, in shell order.
    pub fn of_mesh(mesh: &TriangleMesh) -> Vec<ShellMass> {
        mesh.shells()
            .iter()
            .map(|shell| {
                let corners: Vec<[DVec3; 3]> =
                    shell.triangles.iter().map(|&t| mesh.corners(t)).collect();
                ShellMass::of_triangles(&corners, shell.closed)
            })
            .collect()
    }

    /// The mass properties of a triangle set, a solid when `closed` (outward triangles).
    pub fn of_triangles(corners: &[[DVec3; 3]], closed: bool) -> ShellMass {
        let r = corners.first().map_or(DVec3::ZERO, |c| c[0]);
        let mut volume = 0.0;
        let mut moment = DVec3::ZERO;
        let mut area = 0.0;
        let mut area_moment = DVec3::ZERO;
        for &[a, b, c] in corners {
            let (a, b, c) = (a - r, b - r, c - r);
            let v = a.dot(b.cross(c)) / 6.0;
            volume += v;
            moment += v * (a + b + c) / 4.0;
            let s = 0.5 * (b - a).cross(c - a).length();
            area += s;
            area_moment += s * (a + b + c) / 3.0;
        }
        let solid = closed && volume > 0.0;
        let centroid = r + if solid {
            moment / volume
        } else if area > 0.0 {
            area_moment / area
        } else {
            DVec3::ZERO
        };
        let max_radius = corners
            .iter()
            .flatten()
            .map(|p| p.distance(centroid))
            .fold(0.0, f64::max);
        ShellMass {
            centroid,
            max_radius,
            solid,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::spatial::shapes;
    use crate::spatial::{MeshOptions, TriangleMesh};
    use glam::{DMat3, DVec2};

    fn mesh(raw: shapes::RawMesh, allow_open: bool) -> TriangleMesh {
        TriangleMesh::try_new(
            raw.0,
            raw.1,
            MeshOptions {
                allow_open,
                ..MeshOptions::default()
            },
        )
        .unwrap()
    }

    #[test]
    fn box_far_from_the_origin() {
        let (p, t) = shapes::cuboid(DVec3::new(2.0, 4.0, 6.0));
        let raw = shapes::transform(&(p, t), DMat3::IDENTITY, DVec3::new(1e6, -3.0, 7.0));
        let m = ShellMass::of_mesh(&mesh(raw, false));
        assert_eq!(m.len(), 1);
        assert!(m[0].solid);
        // cuboid spans [0, size]: its centre is size / 2 before the shift.
        let expected = DVec3::new(1e6 + 1.0, -1.0, 10.0);
        assert!(
            m[0].centroid.distance(expected) < 1e-9,
            "{:?}",
            m[0].centroid
        );
        assert!((m[0].max_radius - 14f64.sqrt()).abs() < 1e-9);
    }

    #[test]
    fn l_prism_volume_centroid_differs_from_its_vertex_mean() {
        // An L of two blocks of height 1, [0,2]×[0,1] (area 2, centre (1, 0.5)) and [0,1]×[1,2]
        // (area 1, centre (0.5, 1.5)): centroid ((1, 0.5)·2 + (0.5, 1.5)) / 3 = (5/6, 5/6), z = 1/2;
        // the mean of its 12 vertices is (2/3, 5/6, 1/2).
        let ring = shapes::l_outline();
        let m = ShellMass::of_mesh(&mesh(shapes::extrude(&ring, 1.0), false));
        let c = (DVec2::new(1.0, 0.5) * 2.0 + DVec2::new(0.5, 1.5)) / 3.0;
        assert!(
            m[0].centroid.distance(c.extend(0.5)) < 1e-12,
            "{:?}",
            m[0].centroid
        );
        assert!(m[0].solid);
    }

    #[test]
    fn open_shell_uses_the_area_centroid() {
        // One square sheet of two triangles.
        let p = vec![
            DVec3::new(0.0, 0.0, 0.0),
            DVec3::new(2.0, 0.0, 0.0),
            DVec3::new(2.0, 2.0, 0.0),
            DVec3::new(0.0, 2.0, 0.0),
        ];
        let m = ShellMass::of_mesh(&mesh((p, vec![[0, 1, 2], [0, 2, 3]]), true));
        assert!(!m[0].solid);
        assert!(m[0].centroid.distance(DVec3::new(1.0, 1.0, 0.0)) < 1e-15);
        assert!((m[0].max_radius - 2f64.sqrt()).abs() < 1e-15);
    }
}
