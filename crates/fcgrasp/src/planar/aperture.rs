//! The aperture trim for planar regions: [`crate::aperture`] on segments in the plane z = 0.

use glam::DVec2;

use crate::aperture::Segment3;

/// A planar region as its two end points.
pub type Segment = (DVec2, DVec2);

fn lift((a, b): Segment) -> Segment3 {
    [a.extend(0.0), b.extend(0.0)]
}

/// [`crate::aperture::trim_factor`] of two planar regions.
pub fn trim_factor(
    i: Segment,
    j: Segment,
    min_aperture: Option<f64>,
    max_aperture: Option<f64>,
) -> Option<f64> {
    crate::aperture::trim_factor(lift(i), lift(j), min_aperture, max_aperture)
}

/// The planar regions scaled about their centres by [`trim_factor`].
pub fn trim_to_aperture(
    i: Segment,
    j: Segment,
    min_aperture: Option<f64>,
    max_aperture: Option<f64>,
) -> Option<(Segment, Segment)> {
    let (a, b) = crate::aperture::trim_to_aperture(lift(i), lift(j), min_aperture, max_aperture)?;
    let drop = |[p, q]: Segment3| (p.truncate(), q.truncate());
    Some((drop(a), drop(b)))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::segment::segment_distance;

    #[test]
    fn planar_regions_are_trimmed_in_their_plane() {
        let v = DVec2::new;
        let i = (v(0.0, 0.0), v(4.0, 0.0));
        let j = (v(0.0, 1.0), v(4.0, 3.0));
        let (a, b) = trim_to_aperture(i, j, Some(1.5), Some(4.0)).unwrap();
        assert!(segment_distance(a.0, a.1, b.0, b.1) >= 1.5 - 1e-12);
        for p in [a.0, a.1] {
            for q in [b.0, b.1] {
                assert!((q - p).length() <= 4.0 + 1e-12);
            }
        }
    }
}
