//! Independent force-closure check of contact pairs and reported grasps.
//!
//! This module knows nothing of the closed form that found a grasp; it checks the definition.
//! Two hard fingers with Coulomb friction at **p** and **q** form a force-closure grasp iff the
//! segment **pq** lies strictly inside both friction cones (Nguyen; paper Sec. III): for a squeeze
//! **q** − **p** ∈ int C_p and **p** − **q** ∈ int C_q, for an expand the opposite signs.
//!
//! A reported region pair (I, J) is checked at the end points and midpoints of both regions:
//! the four end-point pairs must lie in the *closed* cones (up to a relative tolerance, since the
//! optimal regions end on the cone boundary), every pair involving a midpoint strictly inside.
//! That suffices for every pair of interior points: the set K = {(p, q) : q − p ∈ C_p ∩ −C_q} is
//! convex, so the end-point pairs put the whole box I × J in K, and for a point x in the relative
//! interior of the box, x = λ m + (1 − λ) y for the midpoint pair m, some y in the box and λ > 0;
//! since int K + K ⊂ int K for a convex cone, x is strictly force-closure.

use glam::DVec2;

use crate::model::GraspKind;
use crate::model::Region;
use crate::planar::FrictionCone;
use crate::planar::Grasp;
use crate::planar::Polygon;

/// Relative slack (to |**q** − **p**|) allowed for region end points on the cone boundary.
pub const BOUNDARY_REL_TOL: f64 = 1e-9;

/// Rounding slack of points with coordinates up to magnitude `m`: each coordinate of **p**, **q**
/// and of **q** − **p** carries an error of at most a few ulps of m, i.e. ≈ 8 ε m.
pub(crate) fn rounding_slack(m: f64) -> f64 {
    8.0 * f64::EPSILON * m
}

pub(crate) fn max_abs(points: &[DVec2]) -> f64 {
    points
        .iter()
        .map(|p| p.abs().max_element())
        .fold(0.0, f64::max)
}

/// Whether contacts **p** (cone `cone_p`) and **q** (cone `cone_q`) form a force-closure grasp of
/// the given kind: the segment lies strictly inside both cones.
pub fn is_force_closure(
    kind: GraspKind,
    p: DVec2,
    cone_p: &FrictionCone,
    q: DVec2,
    cone_q: &FrictionCone,
) -> bool {
    let w = kind.push_direction(p, q);
    cone_p.contains_strictly(w) && cone_q.contains_strictly(-w)
}

/// Closed version of [`is_force_closure`]: the segment lies in both closed cones up to a slack of
/// `rel_tol`·|**w**| plus the rounding error of the coordinates themselves, (1 + μ)·8 ε·m with m
/// the largest coordinate magnitude of **p** and **q** (so that thin features and objects far
/// from the origin are judged by their geometry, not by their last bits).
pub fn is_force_closure_closed(
    kind: GraspKind,
    p: DVec2,
    cone_p: &FrictionCone,
    q: DVec2,
    cone_q: &FrictionCone,
    rel_tol: f64,
) -> bool {
    let w = kind.push_direction(p, q);
    closed_with_rounding(w, [cone_p, cone_q], rel_tol, max_abs(&[p, q]))
}

/// Whether **w** lies in the first closed cone and −**w** in the second, with the rounding slack
/// of coordinates up to magnitude `m` ([`is_force_closure_closed`]).
pub(crate) fn closed_with_rounding(
    w: DVec2,
    [cone_p, cone_q]: [&FrictionCone; 2],
    rel_tol: f64,
    m: f64,
) -> bool {
    let abs = rounding_slack(m);
    let within = |cone: &FrictionCone, w: DVec2| {
        let slack = rel_tol * w.length() + (1.0 + cone.mu) * abs;
        cone.margin(w) >= -slack && cone.axis.dot(w) >= -slack
    };
    w != DVec2::ZERO && within(cone_p, w) && within(cone_q, -w)
}

/// Why a grasp failed verification.
#[derive(Clone, Copy, Debug, PartialEq)]
#[non_exhaustive]
pub enum VerificationFailure {
    /// Contact `contact` does not lie on its edge.
    OffEdge { contact: usize },
    /// The pair (point `i` of region 0, point `j` of region 1) is not force-closure, where point 0
    /// is the start, 1 the midpoint and 2 the end of a region.
    NotForceClosure { i: usize, j: usize },
}

/// Re-checks a grasp reported on `polygon` by the definition.
pub fn verify_grasp(polygon: &Polygon, grasp: &Grasp) -> Result<(), VerificationFailure> {
    let mut samples = [[DVec2::ZERO; 3]; 2];
    let mut cones = [FrictionCone::new(DVec2::X, 0.0); 2];
    // The region ends are computed from their edges' ends, so they carry the rounding of those
    // coordinates (an edge 10⁹ long ends a region near its far end within ~10⁻⁷).
    let mut magnitude = 0.0f64;
    for (c, region) in grasp.contacts.iter().enumerate() {
        let edge = &polygon.edges()[region.edge];
        magnitude = magnitude.max(max_abs(&[edge.tail, edge.head, region.start, region.end]));
        let tol = 1e-9 * polygon.scale() + rounding_slack(max_abs(&[edge.tail, edge.head]));
        for p in [region.start, region.end] {
            let t = edge.param_of(p);
            let off = edge.normal().dot(p - edge.tail).abs();
            if off > tol || t < -tol || t > edge.length + tol {
                return Err(VerificationFailure::OffEdge { contact: c });
            }
        }
        samples[c] = [region.start, region.midpoint(), region.end];
        cones[c] = edge.cone();
    }
    for (i, &p) in samples[0].iter().enumerate() {
        for (j, &q) in samples[1].iter().enumerate() {
            let ok = if i == 1 || j == 1 {
                is_force_closure(grasp.kind, p, &cones[0], q, &cones[1])
            } else {
                let w = grasp.kind.push_direction(p, q);
                closed_with_rounding(w, [&cones[0], &cones[1]], BOUNDARY_REL_TOL, magnitude)
            };
            if !ok {
                return Err(VerificationFailure::NotForceClosure { i, j });
            }
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn opposite_contacts_on_a_square() {
        let bottom = FrictionCone::new(DVec2::X, 0.5);
        let top = FrictionCone::new(-DVec2::X, 0.5);
        let p = DVec2::new(1.0, 0.0);
        assert!(is_force_closure(
            GraspKind::Squeeze,
            p,
            &bottom,
            DVec2::new(1.2, 2.0),
            &top
        ));
        assert!(!is_force_closure(
            GraspKind::Expand,
            p,
            &bottom,
            DVec2::new(1.2, 2.0),
            &top
        ));
        // Exactly on the cone boundary (offset μ·h): closed yes, strict no.
        let q = DVec2::new(2.0, 2.0);
        assert!(!is_force_closure(GraspKind::Squeeze, p, &bottom, q, &top));
        assert!(is_force_closure_closed(
            GraspKind::Squeeze,
            p,
            &bottom,
            q,
            &top,
            1e-12
        ));
        assert!(!is_force_closure(
            GraspKind::Squeeze,
            p,
            &bottom,
            DVec2::new(2.1, 2.0),
            &top
        ));
        assert!(!is_force_closure(GraspKind::Squeeze, p, &bottom, p, &top));
    }
}
