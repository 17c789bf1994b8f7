//! Planning edges.

use glam::DVec2;

use crate::planar::FrictionCone;

/// A planning edge: a maximal run of collinear input edges of one ring with equal friction,
/// directed so that the material lies on its left.
///
/// Parametric form (paper, Sec. II-C): **e** = **t** + α **u**, 0 ≤ α ≤ d.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Edge {
    /// Tail **t**.
    pub tail: DVec2,
    /// Head **t** + d **u**.
    pub head: DVec2,
    /// Unit direction **u**.
    pub dir: DVec2,
    /// Length d > 0.
    pub length: f64,
    /// Friction coefficient μ.
    pub friction: f64,
    /// Ring of the edge (0 = outer, r ≥ 1 = hole r − 1).
    pub ring: usize,
    /// First normalised edge of the ring in this run.
    pub first: usize,
    /// Number of normalised edges in this run.
    pub span: usize,
    /// Index of this edge in [`Polygon::edges`](crate::planar::Polygon::edges).
    pub index: usize,
}

impl Edge {
    /// The unit tests' edge from `t` to `h` with friction `mu` (the points must differ).
    #[cfg(test)]
    pub(crate) fn between(t: (f64, f64), h: (f64, f64), mu: f64) -> Edge {
        Edge::try_from_points(DVec2::new(t.0, t.1), DVec2::new(h.0, h.1), mu).unwrap()
    }

    /// An edge from `tail` to `head` with friction `mu`, outside any polygon (ring 0, index 0),
    /// or `None` when the two points coincide or are not finite.
    pub fn try_from_points(tail: DVec2, head: DVec2, mu: f64) -> Option<Edge> {
        let length = (head - tail).length();
        (length > 0.0 && length.is_finite() && mu >= 0.0 && mu.is_finite()).then(|| Edge {
            tail,
            head,
            dir: (head - tail) / length,
            length,
            friction: mu,
            ring: 0,
            first: 0,
            span: 1,
            index: 0,
        })
    }

    /// Point at distance `alpha` from the tail.
    pub fn at(&self, alpha: f64) -> DVec2 {
        self.tail + alpha * self.dir
    }

    /// Outward unit normal (u_y, −u_x): out of the material, which lies on the left of **u**;
    /// a finger pushes along its negation, the axis of [`Edge::cone`]. Face normals of meshes
    /// point outward too.
    pub fn normal(&self) -> DVec2 {
        -self.dir.perp()
    }

    /// The friction cone of a contact on this edge.
    pub fn cone(&self) -> FrictionCone {
        FrictionCone::new(self.dir, self.friction)
    }

    /// Distance of `p` from the tail along the edge direction.
    pub fn param_of(&self, p: DVec2) -> f64 {
        (p - self.tail).dot(self.dir)
    }
}
