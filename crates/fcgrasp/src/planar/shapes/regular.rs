//! Regular polygons.

use std::f64::consts::TAU;

use glam::DVec2;

use super::{polar_ring, Shape};

/// The regular polygon with `edges` edges inscribed in the circle of radius `radius` about the
/// origin, counter-clockwise, vertex k at angle 2πk / `edges`.
///
/// All edges have length 2 r sin(π / N) up to rounding of the vertex coordinates.
///
/// `None` unless `edges` ≥ 3 and `radius` is finite and positive.
pub fn regular_polygon(edges: usize, radius: f64) -> Option<Shape> {
    if edges < 3 || !(radius.is_finite() && radius > 0.0) {
        return None;
    }
    let outer = polar_ring(
        edges,
        DVec2::ZERO,
        |k| TAU * k as f64 / edges as f64,
        |_| radius,
    );
    Some(Shape::simply_connected(outer))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn regular_polygons_are_valid_and_equilateral() {
        for &n in &[3, 4, 6, 17, 10_000] {
            let shape = regular_polygon(n, 2.5).unwrap();
            let poly = shape.to_polygon(0.5).unwrap();
            assert_eq!(poly.rings()[0].len(), n);
            let side = 2.0 * 2.5 * (std::f64::consts::PI / n as f64).sin();
            for k in 0..n {
                let (a, b) = poly.rings()[0].segment(k);
                assert!(
                    ((b - a).length() - side).abs() <= 1e-12 * 2.5,
                    "n {n}, edge {k}"
                );
            }
        }
    }

    #[test]
    fn rejects_degenerate_parameters() {
        assert_eq!(regular_polygon(2, 1.0), None);
        assert_eq!(regular_polygon(5, -1.0), None);
    }
}
