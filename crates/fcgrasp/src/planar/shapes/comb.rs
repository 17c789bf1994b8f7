//! Combs: a base bar with many identical parallel teeth.

use glam::DVec2;

use super::Shape;

/// Width of a tooth of [`comb`].
pub const TOOTH_WIDTH: f64 = 1.0;
/// Width of the gap between two teeth of [`comb`].
pub const GAP_WIDTH: f64 = 1.0;
/// Length of a tooth of [`comb`], above the bar.
pub const TOOTH_LENGTH: f64 = 8.0;
/// Height of the base bar of [`comb`].
pub const BAR_HEIGHT: f64 = 2.0;

/// A comb of `teeth` upright teeth on a base bar: exactly 4 × `teeth` edges, counter-clockwise.
///
/// The bar spans [0, W] × [0, h] with W = teeth · (w + g) − g; tooth i spans
/// [i (w + g), i (w + g) + w] × [h, h + L], with tooth width w = 1, gap
/// g = 1, length L = 8 and bar height h = 2. All
/// coordinates are small integers, so they are exact: every tooth has exactly the same width
/// and length, edges come in large families of exactly parallel (vertical or horizontal) edges,
/// and many vertices share an x or a y coordinate — a deliberately degenerate family.
///
/// `None` when `teeth` is 0 (or so large that the width overflows exact integers, > 2⁵⁰).
pub fn comb(teeth: usize) -> Option<Shape> {
    if teeth == 0 || teeth > 1 << 50 {
        return None;
    }
    let pitch = TOOTH_WIDTH + GAP_WIDTH;
    let top = BAR_HEIGHT + TOOTH_LENGTH;
    let left = |i: usize| i as f64 * pitch;
    let right = |i: usize| i as f64 * pitch + TOOTH_WIDTH;
    let last = teeth - 1;
    let mut outer = Vec::with_capacity(4 * teeth);
    outer.push(DVec2::new(0.0, 0.0));
    outer.push(DVec2::new(right(last), 0.0));
    // Right side of the last tooth, then right to left over the tops and the gaps.
    for i in (0..teeth).rev() {
        outer.push(DVec2::new(right(i), top));
        outer.push(DVec2::new(left(i), top));
        if i > 0 {
            outer.push(DVec2::new(left(i), BAR_HEIGHT));
            outer.push(DVec2::new(right(i - 1), BAR_HEIGHT));
        }
    }
    // The last vertex pushed is the top-left corner of tooth 0; the left side closes the ring.
    debug_assert_eq!(outer.len(), 4 * teeth);
    Some(Shape::simply_connected(outer))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn combs_are_valid_with_4t_edges() {
        for &t in &[1, 2, 3, 10, 1_000] {
            let c = comb(t).unwrap();
            assert_eq!(c.outer.len(), 4 * t);
            let poly = c
                .to_polygon(0.3)
                .unwrap_or_else(|e| panic!("{t} teeth: {e}"));
            assert!(poly.notes().is_empty(), "generated counter-clockwise");
            let width = t as f64 * (TOOTH_WIDTH + GAP_WIDTH) - GAP_WIDTH;
            let expected = width * BAR_HEIGHT + t as f64 * TOOTH_WIDTH * TOOTH_LENGTH;
            assert_eq!(poly.area(), expected);
            // No two consecutive edges are collinear, so every input edge is a planning edge.
            assert_eq!(poly.edges().len(), 4 * t);
        }
    }

    #[test]
    fn transposed_comb_is_valid() {
        let c = comb(500).unwrap().transposed();
        c.to_polygon(0.3).unwrap();
    }

    #[test]
    fn zero_teeth_is_none() {
        assert_eq!(comb(0), None);
    }
}
