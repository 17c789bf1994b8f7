//! Coulomb friction cones of planar edges.

use glam::DVec2;

/// The friction cone of a point contact on a planar edge.
///
/// Conventions: an edge runs along the unit vector **u** with the material on its left, so its
/// inward normal is **n** = (−u_y, u_x). With friction coefficient μ the half-angle of the cone is
/// φ = atan μ, and the cone is
///
/// C = { **w** : |**u**·**w**| ≤ μ (**n**·**w**) },
///
/// the set of forces a fingertip can push into the material without slipping. Seen standing on
/// the edge facing the material, its boundary rays are (paper, Sec. II-A)
///
/// **u**_l = cos φ **n** − sin φ **u**  (left hand, pointing back along −**u**),
/// **u**_r = cos φ **n** + sin φ **u**.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FrictionCone {
    /// Unit tangent **u** of the edge (material on its left).
    pub tangent: DVec2,
    /// The cone's axis: the inward unit normal **n** = (−u_y, u_x), the direction a finger
    /// pushes (the negated [`Edge::normal`](crate::planar::Edge::normal)).
    pub axis: DVec2,
    /// Friction coefficient μ ≥ 0.
    pub mu: f64,
}

impl FrictionCone {
    /// The cone of an edge with unit direction `tangent` (material on the left) and friction `mu`.
    pub fn new(tangent: DVec2, mu: f64) -> FrictionCone {
        FrictionCone {
            tangent,
            axis: tangent.perp(),
            mu,
        }
    }

    /// Half-angle φ = atan μ.
    pub fn half_angle(&self) -> f64 {
        self.mu.atan()
    }

    /// (cos φ, sin φ) computed from μ without trigonometry: (1, μ)/√(1 + μ²).
    pub fn cos_sin(&self) -> (f64, f64) {
        let h = (1.0 + self.mu * self.mu).sqrt();
        (1.0 / h, self.mu / h)
    }

    /// Left boundary ray **u**_l = cos φ **n** − sin φ **u**.
    pub fn left(&self) -> DVec2 {
        let (c, s) = self.cos_sin();
        c * self.axis - s * self.tangent
    }

    /// Right boundary ray **u**_r = cos φ **n** + sin φ **u**.
    pub fn right(&self) -> DVec2 {
        let (c, s) = self.cos_sin();
        c * self.axis + s * self.tangent
    }

    /// Signed margin of **w** in the cone: μ (**n**·**w**) − |**u**·**w**|.
    ///
    /// Positive strictly inside, zero on the boundary rays, negative outside. It is linear in
    /// |**w**|, so compare it with a tolerance scaled by |**w**|.
    pub fn margin(&self, w: DVec2) -> f64 {
        self.mu * self.axis.dot(w) - self.tangent.dot(w).abs()
    }

    /// Whether **w** ≠ 0 lies strictly inside the cone.
    pub fn contains_strictly(&self, w: DVec2) -> bool {
        w != DVec2::ZERO && self.margin(w) > 0.0
    }

    /// Whether **w** lies in the closed cone, allowing a relative slack `rel_tol`·|**w**|.
    pub fn contains_closed(&self, w: DVec2, rel_tol: f64) -> bool {
        self.margin(w) >= -rel_tol * w.length() && self.axis.dot(w) >= -rel_tol * w.length()
    }

    /// The smallest μ for which **w** lies in the closed cone of this edge: |**u**·**w**| / (**n**·**w**),
    /// or `None` when **w** does not point into the material.
    pub fn mu_required(&self, w: DVec2) -> Option<f64> {
        let nw = self.axis.dot(w);
        (nw > 0.0).then(|| self.tangent.dot(w).abs() / nw)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn boundary_rays_are_on_the_boundary_at_angle_phi() {
        let cone = FrictionCone::new(DVec2::new(0.6, 0.8), 0.7);
        for ray in [cone.left(), cone.right()] {
            assert!((ray.length() - 1.0).abs() < 1e-15);
            assert!(cone.margin(ray).abs() < 1e-15);
            let angle = ray.dot(cone.axis).acos();
            assert!((angle - cone.half_angle()).abs() < 1e-12);
        }
        // Left ray points back along −u, right ray forward along +u.
        assert!(cone.left().dot(cone.tangent) < 0.0);
        assert!(cone.right().dot(cone.tangent) > 0.0);
    }

    #[test]
    fn membership() {
        let cone = FrictionCone::new(DVec2::X, 0.5); // normal = +y
        assert!(cone.contains_strictly(DVec2::new(0.1, 1.0)));
        assert!(!cone.contains_strictly(DVec2::new(0.5, 1.0))); // on the boundary
        assert!(cone.contains_closed(DVec2::new(0.5, 1.0), 1e-12));
        assert!(!cone.contains_strictly(DVec2::new(0.0, -1.0)));
        assert!(!cone.contains_strictly(DVec2::ZERO));
        assert_eq!(cone.mu_required(DVec2::new(0.25, 1.0)), Some(0.25));
        assert_eq!(cone.mu_required(DVec2::new(0.25, -1.0)), None);
    }

    #[test]
    fn frictionless_cone_is_the_normal_ray() {
        let cone = FrictionCone::new(DVec2::Y, 0.0);
        assert_eq!(cone.left(), cone.axis);
        assert!(!cone.contains_strictly(cone.axis));
        assert!(cone.contains_closed(cone.axis, 0.0));
    }
}
