//! Circular friction cones of contacts on planar faces.

use glam::DVec3;

/// The friction cone of a point contact on a face with inward unit normal **m** (the negated
/// outward normal) and friction μ:
///
/// C = { **w** : |**w** − (**w**·**m**)**m**| ≤ μ (**w**·**m**) },
///
/// the forces a fingertip can push into the material without slipping; its half-angle is
/// φ = atan μ. Membership is a second-order cone constraint, convex in **w**.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FrictionCone {
    /// Inward unit normal **m**.
    pub axis: DVec3,
    /// Friction coefficient μ ≥ 0.
    pub mu: f64,
}

impl FrictionCone {
    /// The cone of a face with outward unit normal `outward` and friction `mu`.
    pub fn of_face(outward: DVec3, mu: f64) -> FrictionCone {
        FrictionCone { axis: -outward, mu }
    }

    /// Half-angle φ = atan μ.
    pub fn half_angle(&self) -> f64 {
        self.mu.atan()
    }

    /// Signed margin μ (**w**·**m**) − |**w** − (**w**·**m**)**m**|: positive strictly inside, zero
    /// on the boundary; linear in |**w**|.
    pub fn margin(&self, w: DVec3) -> f64 {
        let along = w.dot(self.axis);
        self.mu * along - (w - along * self.axis).length()
    }

    /// Whether **w** ≠ 0 lies strictly inside.
    pub fn contains_strictly(&self, w: DVec3) -> bool {
        w != DVec3::ZERO && self.margin(w) > 0.0
    }

    /// Whether **w** lies in the closed cone up to a slack `rel_tol`·|**w**|.
    pub fn contains_closed(&self, w: DVec3, rel_tol: f64) -> bool {
        let l = w.length();
        self.margin(w) >= -rel_tol * l && w.dot(self.axis) >= -rel_tol * l
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn membership() {
        let c = FrictionCone::of_face(DVec3::new(0.0, 0.0, -1.0), 0.5); // axis +z
        assert!(c.contains_strictly(DVec3::new(0.3, 0.3, 1.0)));
        assert!(!c.contains_strictly(DVec3::new(0.3, 0.4, 1.0))); // |t| = 0.5: boundary
        assert!(c.contains_closed(DVec3::new(0.3, 0.4, 1.0), 1e-12));
        assert!(!c.contains_closed(DVec3::new(0.0, 0.0, -1.0), 1e-12));
        assert!((c.half_angle() - 0.5f64.atan()).abs() < 1e-15);
    }
}
