//! Closest points between points, segments and triangles in 3-D, and an exact
//! segment–triangle intersection predicate.
//!
//! Distances are computed in floating point (closest-point projections, Ericson's
//! *Real-Time Collision Detection* §5.1). Whether a segment meets a triangle at all is decided
//! exactly with Shewchuk's `orient3d` (and `orient2d` in the coplanar case), so that a distance
//! of exactly zero is never missed by rounding.

use glam::{DVec2, DVec3};

use crate::geom::{segments_intersect, Orientation};

/// Exact sign of the orientation determinant of (**a**, **b**, **c**, **d**):
/// positive iff **d** lies on the side of the plane through **a**, **b**, **c** opposite to
/// (**b** − **a**) × (**c** − **a**), zero iff the four points are coplanar.
pub fn orient3d(a: DVec3, b: DVec3, c: DVec3, d: DVec3) -> f64 {
    let k = |p: DVec3| robust::Coord3D {
        x: p.x,
        y: p.y,
        z: p.z,
    };
    robust::orient3d(k(a), k(b), k(c), k(d))
}

/// The point of the closed triangle [**a**, **b**, **c**] nearest to **p** (Voronoi regions of
/// the corners, edges and interior). A degenerate triangle is handled as its longest edge.
pub fn point_triangle_closest(p: DVec3, [a, b, c]: [DVec3; 3]) -> DVec3 {
    let ab = b - a;
    let ac = c - a;
    if ab.cross(ac).length_squared() == 0.0 {
        // Collinear corners: nearest point of the three edges.
        return [(a, b), (b, c), (c, a)]
            .into_iter()
            .map(|(u, v)| point_segment_closest(p, u, v))
            .min_by(|x, y| x.distance_squared(p).total_cmp(&y.distance_squared(p)))
            .unwrap_or(a);
    }
    let ap = p - a;
    let d1 = ab.dot(ap);
    let d2 = ac.dot(ap);
    if d1 <= 0.0 && d2 <= 0.0 {
        return a;
    }
    let bp = p - b;
    let d3 = ab.dot(bp);
    let d4 = ac.dot(bp);
    if d3 >= 0.0 && d4 <= d3 {
        return b;
    }
    let vc = d1 * d4 - d3 * d2;
    if vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0 {
        return a + d1 / (d1 - d3) * ab;
    }
    let cp = p - c;
    let d5 = ab.dot(cp);
    let d6 = ac.dot(cp);
    if d6 >= 0.0 && d5 <= d6 {
        return c;
    }
    let vb = d5 * d2 - d1 * d6;
    if vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0 {
        return a + d2 / (d2 - d6) * ac;
    }
    let va = d3 * d6 - d5 * d4;
    if va <= 0.0 && d4 - d3 >= 0.0 && d5 - d6 >= 0.0 {
        return b + (d4 - d3) / ((d4 - d3) + (d5 - d6)) * (c - b);
    }
    let denom = 1.0 / (va + vb + vc);
    a + ab * (vb * denom) + ac * (vc * denom)
}

/// The point of the segment [**a**, **b**] nearest to **p** (**a** when the segment has zero
/// length).
pub fn point_segment_closest(p: DVec3, a: DVec3, b: DVec3) -> DVec3 {
    let ab = b - a;
    let len2 = ab.length_squared();
    if len2 == 0.0 {
        return a;
    }
    a + ((p - a).dot(ab) / len2).clamp(0.0, 1.0) * ab
}

/// Closest points of the segments [**p₁**, **q₁**] and [**p₂**, **q₂**]: parameters s, t ∈ [0, 1]
/// with the points **p₁** + s(**q₁** − **p₁**) and **p₂** + t(**q₂** − **p₂**). Zero-length and
/// parallel segments are handled (any closest pair is returned).
pub fn segment_segment_closest(p1: DVec3, q1: DVec3, p2: DVec3, q2: DVec3) -> (f64, f64) {
    let d1 = q1 - p1;
    let d2 = q2 - p2;
    let r = p1 - p2;
    let a = d1.length_squared();
    let e = d2.length_squared();
    let f = d2.dot(r);
    if a == 0.0 && e == 0.0 {
        return (0.0, 0.0);
    }
    if a == 0.0 {
        return (0.0, (f / e).clamp(0.0, 1.0));
    }
    let c = d1.dot(r);
    if e == 0.0 {
        return ((-c / a).clamp(0.0, 1.0), 0.0);
    }
    let b = d1.dot(d2);
    let denom = a * e - b * b;
    // Parallel (denominator ≤ 0 by rounding): start from s = 0.
    let mut s = if denom > 0.0 {
        ((b * f - c * e) / denom).clamp(0.0, 1.0)
    } else {
        0.0
    };
    let mut t = (b * s + f) / e;
    if t < 0.0 {
        t = 0.0;
        s = (-c / a).clamp(0.0, 1.0);
    } else if t > 1.0 {
        t = 1.0;
        s = ((b - c) / a).clamp(0.0, 1.0);
    }
    (s, t)
}

/// Distance between the segments [**a**, **b**] and [**c**, **d**] in space.
/// (closest points by [`segment_segment_closest`]).
pub fn segment_distance_3d(a: DVec3, b: DVec3, c: DVec3, d: DVec3) -> f64 {
    let (s, t) = segment_segment_closest(a, b, c, d);
    (a + s * (b - a)).distance(c + t * (d - c))
}

/// Whether the closed segment [**p**, **q**] and the closed triangle [**a**, **b**, **c**] share a
/// point, decided exactly.
///
/// * **p**, **q** strictly on one side of the triangle's plane: no.
/// * Not both on the plane: the line **pq** pierces the plane in the triangle iff the three
///   signs of `orient3d`(**p**, **q**, edge) are not mixed (zeros allowed: edges and corners
///   count).
/// * Both on the plane: the exact planar test (an end point inside, or an edge crossed) in the
///   coordinate plane the triangle projects onto without degenerating, which preserves
///   incidence.
pub fn segment_meets_triangle(p: DVec3, q: DVec3, [a, b, c]: [DVec3; 3]) -> bool {
    let lo = a.min(b).min(c);
    let hi = a.max(b).max(c);
    if p.max(q).cmplt(lo).any() || p.min(q).cmpgt(hi).any() {
        return false;
    }
    let sp = orient3d(a, b, c, p);
    let sq = orient3d(a, b, c, q);
    if (sp > 0.0 && sq > 0.0) || (sp < 0.0 && sq < 0.0) {
        return false;
    }
    if sp != 0.0 || sq != 0.0 {
        let s = [
            orient3d(p, q, a, b),
            orient3d(p, q, b, c),
            orient3d(p, q, c, a),
        ];
        return !(s.iter().any(|&x| x > 0.0) && s.iter().any(|&x| x < 0.0));
    }
    // Coplanar: drop the coordinate of the normal's largest component.
    let n = (b - a).cross(c - a).abs();
    let drop = if n.x >= n.y && n.x >= n.z {
        0
    } else if n.y >= n.z {
        1
    } else {
        2
    };
    let flat = |v: DVec3| match drop {
        0 => DVec2::new(v.y, v.z),
        1 => DVec2::new(v.z, v.x),
        _ => DVec2::new(v.x, v.y),
    };
    let (a2, b2, c2, p2, q2) = (flat(a), flat(b), flat(c), flat(p), flat(q));
    let inside = |x: DVec2| {
        let o = [
            Orientation::of(a2, b2, x),
            Orientation::of(b2, c2, x),
            Orientation::of(c2, a2, x),
        ];
        !(o.contains(&Orientation::CounterClockwise) && o.contains(&Orientation::Clockwise))
    };
    inside(p2)
        || inside(q2)
        || segments_intersect(p2, q2, a2, b2)
        || segments_intersect(p2, q2, b2, c2)
        || segments_intersect(p2, q2, c2, a2)
}

/// Closest points of a segment and a triangle.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SegmentTriangleClosest {
    /// Distance between the closed segment and the closed triangle; exactly 0 when they meet
    /// ([`segment_meets_triangle`]).
    pub distance: f64,
    /// Parameter t ∈ [0, 1] of a closest point **p** + t(**q** − **p**) of the segment.
    pub t: f64,
    /// The closest point of the triangle.
    pub on_triangle: DVec3,
    /// Whether the segment meets the triangle, decided exactly.
    pub meets: bool,
}

/// Distance between the segment [**p**, **q**] and the triangle `tri`, with closest points.
///
/// When they do not meet, a closest pair involves an end point of the segment or an edge of
/// the triangle: the minimum over **p** and **q** against the triangle and the segment against
/// the three edges. When they meet, the distance is 0 and t is the crossing of the triangle's
/// plane (the nearest candidate above when the segment lies in that plane).
pub fn segment_triangle_closest(p: DVec3, q: DVec3, tri: [DVec3; 3]) -> SegmentTriangleClosest {
    let [a, b, c] = tri;
    let mut best = {
        let x = point_triangle_closest(p, tri);
        SegmentTriangleClosest {
            distance: x.distance(p),
            t: 0.0,
            on_triangle: x,
            meets: false,
        }
    };
    let mut consider = |t: f64, on_triangle: DVec3| {
        let distance = p.lerp(q, t).distance(on_triangle);
        if distance < best.distance {
            best = SegmentTriangleClosest {
                distance,
                t,
                on_triangle,
                meets: false,
            };
        }
    };
    consider(1.0, point_triangle_closest(q, tri));
    for (u, v) in [(a, b), (b, c), (c, a)] {
        let (s, t) = segment_segment_closest(p, q, u, v);
        consider(s, u.lerp(v, t));
    }
    if segment_meets_triangle(p, q, tri) {
        let n = (b - a).cross(c - a);
        let (hp, hq) = (n.dot(p - a), n.dot(q - a));
        if hp != hq {
            let t = (hp / (hp - hq)).clamp(0.0, 1.0);
            best.t = t;
            best.on_triangle = point_triangle_closest(p.lerp(q, t), tri);
        }
        best.distance = 0.0;
        best.meets = true;
    }
    best
}

#[cfg(test)]
mod tests {
    use super::*;

    const TRI: [DVec3; 3] = [
        DVec3::new(0.0, 0.0, 0.0),
        DVec3::new(1.0, 0.0, 0.0),
        DVec3::new(0.0, 1.0, 0.0),
    ];

    #[test]
    fn point_triangle_regions() {
        let p = |x, y, z| DVec3::new(x, y, z);
        assert!(point_triangle_closest(p(0.2, 0.2, 3.0), TRI).distance(p(0.2, 0.2, 0.0)) < 1e-15);
        assert_eq!(point_triangle_closest(p(-1.0, -1.0, 1.0), TRI), TRI[0]);
        assert_eq!(point_triangle_closest(p(2.0, -0.5, 0.0), TRI), TRI[1]);
        assert_eq!(
            point_triangle_closest(p(0.5, -2.0, 0.0), TRI),
            p(0.5, 0.0, 0.0)
        );
        let x = point_triangle_closest(p(1.0, 1.0, -1.0), TRI);
        assert!(x.distance(p(0.5, 0.5, 0.0)) < 1e-15);
        // Degenerate triangle: its longest edge.
        let flat = [TRI[0], TRI[1], p(0.5, 0.0, 0.0)];
        assert_eq!(
            point_triangle_closest(p(0.3, 1.0, 0.0), flat),
            p(0.3, 0.0, 0.0)
        );
    }

    #[test]
    fn segment_segment_cases() {
        let p = |x, y, z| DVec3::new(x, y, z);
        // Skew.
        let (s, t) = segment_segment_closest(
            p(0.0, 0.0, 0.0),
            p(2.0, 0.0, 0.0),
            p(1.0, -1.0, 1.0),
            p(1.0, 1.0, 1.0),
        );
        assert!((s - 0.5).abs() < 1e-15 && (t - 0.5).abs() < 1e-15);
        // Parallel, overlapping: distance 1 whatever pair.
        let (s, t) = segment_segment_closest(
            p(0.0, 0.0, 0.0),
            p(2.0, 0.0, 0.0),
            p(1.0, 1.0, 0.0),
            p(3.0, 1.0, 0.0),
        );
        let d = p(2.0 * s, 0.0, 0.0).distance(p(1.0 + 2.0 * t, 1.0, 0.0));
        assert!((d - 1.0).abs() < 1e-15);
        // Zero length.
        let (s, t) = segment_segment_closest(
            p(1.0, 1.0, 1.0),
            p(1.0, 1.0, 1.0),
            p(0.0, 0.0, 0.0),
            p(2.0, 0.0, 0.0),
        );
        assert_eq!((s, t), (0.0, 0.5));
    }

    #[test]
    fn exact_crossing() {
        let p = |x, y, z| DVec3::new(x, y, z);
        assert!(segment_meets_triangle(
            p(0.2, 0.2, -1.0),
            p(0.2, 0.2, 1.0),
            TRI
        ));
        assert!(!segment_meets_triangle(
            p(0.7, 0.7, -1.0),
            p(0.7, 0.7, 1.0),
            TRI
        ));
        // Through an edge and a corner; ending on the face.
        assert!(segment_meets_triangle(
            p(0.5, 0.5, -1.0),
            p(0.5, 0.5, 1.0),
            TRI
        ));
        assert!(segment_meets_triangle(
            p(0.0, 0.0, -1.0),
            p(0.0, 0.0, 1.0),
            TRI
        ));
        assert!(segment_meets_triangle(
            p(0.1, 0.1, 0.0),
            p(0.1, 0.1, 1.0),
            TRI
        ));
        // A hair above the plane: no, though the float distance is tiny.
        let h = 1e-15;
        assert!(!segment_meets_triangle(
            p(0.1, 0.1, h),
            p(0.1, 0.1, 1.0),
            TRI
        ));
        let c = segment_triangle_closest(p(0.1, 0.1, h), p(0.1, 0.1, 1.0), TRI);
        assert!(c.distance > 0.0);
        // Coplanar: crossing an edge, inside, and beside.
        assert!(segment_meets_triangle(
            p(-1.0, 0.3, 0.0),
            p(2.0, 0.3, 0.0),
            TRI
        ));
        assert!(segment_meets_triangle(
            p(0.1, 0.1, 0.0),
            p(0.2, 0.1, 0.0),
            TRI
        ));
        assert!(!segment_meets_triangle(
            p(0.6, 0.6, 0.0),
            p(2.0, 0.6, 0.0),
            TRI
        ));
        // A tilted triangle, coplanar segment along its edge's extension touching its corner.
        let tilted = [p(0.0, 0.0, 0.0), p(1.0, 0.0, 1.0), p(0.0, 1.0, 1.0)];
        assert!(segment_meets_triangle(
            p(-1.0, 0.0, -1.0),
            p(0.0, 0.0, 0.0),
            tilted
        ));
        assert!(!segment_meets_triangle(
            p(-1.0, 0.0, -1.0),
            p(-0.5, 0.0, -0.5),
            tilted
        ));
    }

    #[test]
    fn segment_triangle_distances() {
        let p = |x, y, z| DVec3::new(x, y, z);
        let c = segment_triangle_closest(p(0.2, 0.2, -1.0), p(0.2, 0.2, 1.0), TRI);
        assert_eq!(c.distance, 0.0);
        assert!((c.t - 0.5).abs() < 1e-15);
        // Parallel above: end points decide.
        let c = segment_triangle_closest(p(0.1, 0.1, 0.5), p(0.2, 0.1, 0.5), TRI);
        assert!((c.distance - 0.5).abs() < 1e-15);
        // Skew past an edge.
        let c = segment_triangle_closest(p(0.5, -1.0, -1.0), p(0.5, -1.0, 1.0), TRI);
        assert!((c.distance - 1.0).abs() < 1e-15);
        assert!((c.t - 0.5).abs() < 1e-15);
        assert!(c.on_triangle.distance(p(0.5, 0.0, 0.0)) < 1e-15);
        // Zero-length segment: the point distance.
        let q = p(2.0, 2.0, 0.0);
        let c = segment_triangle_closest(q, q, TRI);
        assert!((c.distance - (2.0 * 1.5f64 * 1.5).sqrt()).abs() < 1e-14);
    }
}
