//! Star polygons with many spikes.

use std::f64::consts::PI;

use glam::DVec2;

use super::{polar_ring, Shape};

/// A star with `spikes` spikes: 2 × `spikes` vertices, counter-clockwise, alternating between
/// radius `outer_radius` at angles 2πk / spikes and `inner_radius` half-way between.
///
/// Star-shaped about the origin with strictly increasing angles, hence simple. With many spikes
/// the edges are long and thin, and a vertical line meets a large fraction of them.
///
/// `None` unless `spikes` ≥ 2 and both radii are finite and positive.
pub fn star(spikes: usize, inner_radius: f64, outer_radius: f64) -> Option<Shape> {
    let positive = |r: f64| r.is_finite() && r > 0.0;
    if spikes < 2 || !positive(inner_radius) || !positive(outer_radius) {
        return None;
    }
    let n = 2 * spikes;
    let outer = polar_ring(
        n,
        DVec2::ZERO,
        |k| PI * k as f64 / spikes as f64,
        |k| {
            if k % 2 == 0 {
                outer_radius
            } else {
                inner_radius
            }
        },
    );
    Some(Shape::simply_connected(outer))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn stars_are_valid() {
        for &spikes in &[2, 3, 5, 64, 5_000] {
            for &(inner, outer) in &[(0.5, 1.0), (0.01, 1.0), (1.0, 0.2), (1.0, 1.0)] {
                let s = star(spikes, inner, outer).unwrap();
                assert_eq!(s.outer.len(), 2 * spikes);
                let poly = s
                    .to_polygon(0.2)
                    .unwrap_or_else(|e| panic!("{spikes} {inner} {outer}: {e}"));
                assert!(poly.notes().is_empty());
            }
        }
    }

    #[test]
    fn area_matches_the_closed_form() {
        // Each of the 2s triangles (origin, outer vertex, inner vertex) has area ½ R r sin(π/s).
        let (s, r, big_r) = (7, 0.4, 1.5);
        let poly = star(s, r, big_r).unwrap().to_polygon(0.1).unwrap();
        let expected = s as f64 * big_r * r * (PI / s as f64).sin();
        assert!((poly.area() - expected).abs() < 1e-12);
    }

    #[test]
    fn rejects_degenerate_parameters() {
        assert_eq!(star(1, 0.5, 1.0), None);
        assert_eq!(star(5, 0.0, 1.0), None);
        assert_eq!(star(5, 0.5, f64::INFINITY), None);
    }
}
