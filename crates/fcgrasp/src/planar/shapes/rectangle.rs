//! Axis-aligned rectangles.

use glam::DVec2;

use super::Shape;

/// The rectangle [0, `width`] × [0, `height`], counter-clockwise from the origin: (0, 0),
/// (w, 0), (w, h), (0, h). Edge 0 is the bottom side, edge 2 the top.
///
/// `None` unless both sides are finite and positive.
pub fn rectangle(width: f64, height: f64) -> Option<Shape> {
    let side = |s: f64| s.is_finite() && s > 0.0;
    (side(width) && side(height)).then(|| {
        Shape::simply_connected(vec![
            DVec2::ZERO,
            DVec2::new(width, 0.0),
            DVec2::new(width, height),
            DVec2::new(0.0, height),
        ])
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rectangles_are_valid_and_start_at_the_origin() {
        let poly = rectangle(4.0, 2.0).unwrap().to_polygon(0.5).unwrap();
        assert_eq!(
            poly.rings()[0].segment(0),
            (DVec2::ZERO, DVec2::new(4.0, 0.0))
        );
        assert_eq!(poly.rings()[0].len(), 4);
        assert_eq!(rectangle(0.0, 1.0), None);
        assert_eq!(rectangle(1.0, f64::NAN), None);
    }
}
