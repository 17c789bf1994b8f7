//! Exact orientation predicate.
//!
//! Whether a point is left of, right of, or on a directed line decides topology (merging collinear
//! edges, detecting crossings). Such signs are computed with Shewchuk's adaptive exact predicate
//! from the `robust` crate, never with a raw floating-point cross product.

use glam::DVec2;

/// The turn made by the path `a → b → c`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Orientation {
    /// `c` lies strictly left of the directed line `a → b` (counter-clockwise turn).
    CounterClockwise,
    /// `c` lies strictly right of the directed line `a → b` (clockwise turn).
    Clockwise,
    /// The three points are exactly collinear.
    Collinear,
}

impl Orientation {
    /// Exact orientation of the triple `(a, b, c)`.
    ///
    /// The sign is that of the determinant `(b − a) × (c − a)`, evaluated exactly.
    pub fn of(a: DVec2, b: DVec2, c: DVec2) -> Orientation {
        let det = robust::orient2d(
            robust::Coord { x: a.x, y: a.y },
            robust::Coord { x: b.x, y: b.y },
            robust::Coord { x: c.x, y: c.y },
        );
        if det > 0.0 {
            Orientation::CounterClockwise
        } else if det < 0.0 {
            Orientation::Clockwise
        } else {
            Orientation::Collinear
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn signs() {
        let a = DVec2::new(0.0, 0.0);
        let b = DVec2::new(1.0, 0.0);
        assert_eq!(
            Orientation::of(a, b, DVec2::new(0.5, 1.0)),
            Orientation::CounterClockwise
        );
        assert_eq!(
            Orientation::of(a, b, DVec2::new(0.5, -1.0)),
            Orientation::Clockwise
        );
        assert_eq!(
            Orientation::of(a, b, DVec2::new(7.0, 0.0)),
            Orientation::Collinear
        );
    }

    #[test]
    fn exact_where_naive_cross_product_fails() {
        // A point a hair off the line y = x far from the origin: the naive determinant
        // cancels catastrophically, the exact one still sees the side.
        let a = DVec2::new(0.5, 0.5);
        let b = DVec2::new(12.0, 12.0);
        let c = DVec2::new(24.0, 24.0 + 24.0 * f64::EPSILON);
        assert_eq!(Orientation::of(a, b, c), Orientation::CounterClockwise);
        let on = DVec2::new(24.0, 24.0);
        assert_eq!(Orientation::of(a, b, on), Orientation::Collinear);
    }
}
