//! Independent soft-finger force-closure check (Theorem 3) of reported spatial grasps.
//!
//! Knows nothing of the construction. Two soft-finger contacts at **p** and **q** are force-closure
//! iff the segment **pq** lies strictly inside both friction cones (Theorem 3, after Nguyen):
//! for a squeeze **w** = **q** − **p** points into the material at **p** and −**w** at **q**, each
//! within the friction angle of the inward normal; for an expand the signs are reversed.
//! The angle test is evaluated here in the squared form
//! (**w**·**m**)² (1 + μ²) > |**w**|² with **w**·**m** > 0, a different formula from the
//! planner's margin μ (**w**·**m**) − |**w**ₜ|.
//!
//! A region pair (I, J) is checked at the end points and midpoints of both regions: the four
//! end-point pairs in the closed cones (relative slack, the optimal regions end on the cone
//! boundary), the five pairs involving a midpoint strictly inside. Since
//! K = {(**p**, **q**) : **q** − **p** ∈ C_p ∩ −C_q} is convex, the end points put all of I × J in K, and
//! the strict midpoint pair puts every relatively interior pair in int K.
//! The end points must also lie on their face: within 10⁻⁹·scale of its plane and inside the
//! outline of its convex piece.

use glam::DVec3;

use crate::geom::convex_contains;
use crate::model::GraspKind;
use crate::model::Region;
use crate::spatial::FaceSet;
use crate::spatial::Grasp;

/// Relative slack (to |**w**|) for region end points on the cone boundary.
pub const BOUNDARY_REL_TOL: f64 = 1e-9;

/// Why a spatial grasp failed verification.
#[derive(Clone, Copy, Debug, PartialEq)]
#[non_exhaustive]
pub enum VerificationFailure {
    /// An end point of contact `contact` is not on its face piece.
    OffFace { contact: usize },
    /// Point `i` of region 0 and point `j` of region 1 (0 start, 1 midpoint, 2 end) are not
    /// force-closure.
    NotForceClosure { i: usize, j: usize },
}

/// Whether **w** lies in the cone of inward normal `m`, friction `mu`: strictly, or closed with
/// relative slack `slack`.
fn in_cone(w: DVec3, m: DVec3, mu: f64, slack: Option<f64>) -> bool {
    let wm = w.dot(m);
    let ww = w.length_squared();
    match slack {
        None => ww > 0.0 && wm > 0.0 && wm * wm * (1.0 + mu * mu) > ww,
        Some(s) => {
            // cos of the angle between w and m must be ≥ cos φ − s (φ = atan μ).
            let cos_phi = 1.0 / (1.0 + mu * mu).sqrt();
            ww > 0.0 && wm >= (cos_phi - s) * ww.sqrt()
        }
    }
}

/// Whether soft-finger contacts at `p` (outward normal `np`, friction `mup`) and `q` form a
/// force-closure grasp of `kind` (strictly).
pub fn is_force_closure(
    kind: GraspKind,
    p: DVec3,
    np: DVec3,
    mup: f64,
    q: DVec3,
    nq: DVec3,
    muq: f64,
) -> bool {
    let w = kind.push_direction(p, q);
    in_cone(w, -np, mup, None) && in_cone(-w, -nq, muq, None)
}

/// Re-checks a grasp reported on `faces` by the definition.
pub fn verify_grasp(faces: &FaceSet, grasp: &Grasp) -> Result<(), VerificationFailure> {
    let tol = 1e-9 * faces.scale;
    for (c, contact) in grasp.contacts.iter().enumerate() {
        let piece = &faces.pieces[contact.piece];
        let frame = &faces.faces[piece.face].frame;
        for p in contact.ends() {
            let off = (frame.normal.dot(p) - frame.offset()).abs();
            if off > tol || !convex_contains(&piece.outline, frame.to_plane(p), tol) {
                return Err(VerificationFailure::OffFace { contact: c });
            }
        }
    }
    let [a, b] = &grasp.contacts;
    let sa = [a.start, a.midpoint(), a.end];
    let sb = [b.start, b.midpoint(), b.end];
    let sign = match grasp.kind {
        GraspKind::Squeeze => 1.0,
        GraspKind::Expand => -1.0,
    };
    for (i, &p) in sa.iter().enumerate() {
        for (j, &q) in sb.iter().enumerate() {
            let w = sign * (q - p);
            let slack = if i == 1 || j == 1 {
                None
            } else {
                Some(BOUNDARY_REL_TOL)
            };
            if !(in_cone(w, -a.normal, a.friction, slack)
                && in_cone(-w, -b.normal, b.friction, slack))
            {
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
    fn cube_opposite_faces() {
        let (nb, nt) = (DVec3::new(0.0, 0.0, -1.0), DVec3::new(0.0, 0.0, 1.0));
        let p = DVec3::new(0.5, 0.5, 0.0);
        // Bottom contact at p, top contact at q, μ = 0.5 on both.
        let holds = |kind, q| is_force_closure(kind, p, nb, 0.5, q, nt, 0.5);
        assert!(holds(GraspKind::Squeeze, DVec3::new(0.7, 0.5, 1.0)));
        assert!(!holds(GraspKind::Expand, DVec3::new(0.7, 0.5, 1.0)));
        // On the boundary (tangential offset exactly μ·h): not strictly.
        assert!(!holds(GraspKind::Squeeze, DVec3::new(0.8, 0.9, 1.0)));
        assert!(in_cone(
            DVec3::new(0.3, 0.4, 1.0),
            DVec3::Z,
            0.5,
            Some(1e-12)
        ));
        assert!(!in_cone(
            DVec3::new(0.3, 0.41, 1.0),
            DVec3::Z,
            0.5,
            Some(1e-12)
        ));
    }
}
