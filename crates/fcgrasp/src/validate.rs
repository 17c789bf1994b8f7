//! Topological validation of normalised rings: simplicity, disjointness, hole containment.
//!
//! PLACEHOLDER (quadratic): to be replaced by a spatial-index implementation.

use glam::DVec2;

use crate::error::PolygonError;
use crate::orientation::Orientation;
use crate::polygon::Ring;

/// Checks that every ring is simple, rings are pairwise disjoint, every hole lies inside the
/// outer ring and no hole lies inside another.
pub(crate) fn check_rings(rings: &[Ring]) -> Result<(), PolygonError> {
    for (ra, a) in rings.iter().enumerate() {
        for (rb, b) in rings.iter().enumerate().skip(ra) {
            for i in 0..a.len() {
                let j0 = if ra == rb { i + 1 } else { 0 };
                for j in j0..b.len() {
                    let (p, q) = a.segment(i);
                    let (r, s) = b.segment(j);
                    let adjacent = ra == rb && (j == i + 1 || (i == 0 && j == a.len() - 1));
                    let bad = if adjacent {
                        // Consecutive edges share one vertex; they must not fold back on each other.
                        let (x, shared, y) = if j == i + 1 { (p, q, s) } else { (r, p, q) };
                        Orientation::of(x, shared, y) == Orientation::Collinear
                            && (shared - x).dot(y - shared) < 0.0
                    } else {
                        segments_intersect(p, q, r, s)
                    };
                    if bad {
                        return Err(if ra == rb {
                            PolygonError::SelfIntersection {
                                ring: ra,
                                edge_a: a.input_edge[i].min(a.input_edge[j]),
                                edge_b: a.input_edge[i].max(a.input_edge[j]),
                            }
                        } else {
                            PolygonError::RingsIntersect {
                                ring_a: ra,
                                edge_a: a.input_edge[i],
                                ring_b: rb,
                                edge_b: b.input_edge[j],
                            }
                        });
                    }
                }
            }
        }
    }
    for (h, hole) in rings.iter().enumerate().skip(1) {
        let probe = hole.points[0];
        if !point_in_ring(probe, &rings[0]) {
            return Err(PolygonError::HoleOutside { ring: h });
        }
        for (c, other) in rings.iter().enumerate().skip(1) {
            if c != h && point_in_ring(probe, other) {
                return Err(PolygonError::HoleInsideHole { ring: h, container: c });
            }
        }
    }
    Ok(())
}

/// Whether the closed segments `pq` and `rs` share a point (exact).
pub(crate) fn segments_intersect(p: DVec2, q: DVec2, r: DVec2, s: DVec2) -> bool {
    let o1 = Orientation::of(p, q, r);
    let o2 = Orientation::of(p, q, s);
    let o3 = Orientation::of(r, s, p);
    let o4 = Orientation::of(r, s, q);
    let within = |a: DVec2, b: DVec2, c: DVec2| {
        c.x >= a.x.min(b.x) && c.x <= a.x.max(b.x) && c.y >= a.y.min(b.y) && c.y <= a.y.max(b.y)
    };
    use Orientation::Collinear as C;
    if o1 != o2 && o3 != o4 && o1 != C && o2 != C && o3 != C && o4 != C {
        return true;
    }
    (o1 == C && within(p, q, r))
        || (o2 == C && within(p, q, s))
        || (o3 == C && within(r, s, p))
        || (o4 == C && within(r, s, q))
        || (o1 != o2 && o3 != o4 && o1 != C && o2 != C && o3 != C && o4 != C)
}

/// Even-odd point-in-ring test for a point known not to lie on the ring.
pub(crate) fn point_in_ring(p: DVec2, ring: &Ring) -> bool {
    let mut inside = false;
    let m = ring.len();
    for k in 0..m {
        let (a, b) = ring.segment(k);
        if (a.y > p.y) != (b.y > p.y) {
            // Exact side test: is p left of the upward-directed edge?
            let (lo, hi) = if a.y < b.y { (a, b) } else { (b, a) };
            if Orientation::of(lo, hi, p) == Orientation::CounterClockwise {
                inside = !inside;
            }
        }
    }
    inside
}
