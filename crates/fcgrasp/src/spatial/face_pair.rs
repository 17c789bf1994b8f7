//! Independent regions of contact on one pair of convex face pieces (paper, Sec. VII).
//!
//! # Conventions
//!
//! Face A has outward unit normal **n**_A, plane **n**_A·**x** = d_A, friction μ_A, φ_A = atan μ_A,
//! ψ_A = π/2 − φ_A; its friction cone C_A has axis **m**_A = −**n**_A (see [`SpatialCone`]). Contacts
//! **p** ∈ A, **q** ∈ B are a squeeze grasp iff **q** − **p** ∈ int(C_A ∩ −C_B), an expand iff
//! **p** − **q** ∈ int(C_A ∩ −C_B) (Theorem 3). The grasp generating cone G = C_A ∩ −C_B is the
//! intersection of two circular cones with axes **a**₁ = −**n**_A and **a**₂ = **n**_B.
//!
//! # Necessary criteria
//!
//! 1. θ = ∠(**n**_A, **n**_B) > ψ_A + ψ_B, i.e. ∠(−**n**_A, **n**_B) < φ_A + φ_B: otherwise G = {0}.
//! 2. Some **p** ∈ A, **q** ∈ B with **pq** in front of both faces (**n**_A·**q** < d_A and
//!    **n**_B·**p** < d_B, squeeze) or behind both (both > , expand), tested on the vertices.
//!
//! # Construction
//!
//! The paper rotates B about the line l = plane A ∩ plane B into the plane of A. Restricted to
//! plane B that rotation is the reflection in the bisector plane of the two planes, i.e. the
//! parallel projection along **g** ∝ **n**_B − **n**_A (for parallel faces, **n**_B = −**n**_A,
//! the orthogonal projection). Here B is projected onto plane A along a direction **g** from a
//! small candidate set:
//!
//! * **g**_rot = (**n**_B − **n**_A)/|…|, the paper's rotation;
//! * **g**_axis, the axis of G on the great circle from **a**₁ to **a**₂: at angle
//!   ω = (max(−φ_A, δ − φ_B) + min(φ_A, δ + φ_B))/2 from **a**₁, δ = ∠(**a**₁, **a**₂) (equal to
//!   **g**_rot when μ_A = μ_B);
//! * **g**_c, from the centroid of A to the centroid of B, when it lies strictly inside G or −G
//!   (so that the faces' centres project onto each other).
//!
//! For each **g**: intersect A with the projection of B (both convex), split the intersection by
//! l (where λ = 0, λ the signed distance along **g** from plane A to plane B; a region cannot
//! contain a point of l), take the longest chord **A**₁**B**₁ of each part and map it back along
//! **g** to **A**₂ = **A**₁ + λ(**A**₁)**g**, **B**₂ = **B**₁ + λ(**B**₁)**g**. The best result over the
//! candidates and parts is kept per grasp kind (ranked by the smaller width, then the larger).
//!
//! # What is exact
//!
//! Because **A**₂ − **A**₁ and **B**₂ − **B**₁ are both parallel to **g**, the two segments are
//! **coplanar**, in the plane Π through **A**₁**B**₁ spanned by **A**₁**B**₁ and **g**. Every
//! **q** − **p** then lies in Π, and a circular cone cut by a plane through its apex is a planar
//! wedge: with **ν** the unit normal of Π, s = **m**·**ν**, and **v** the projection of **m** onto Π,
//! C ∩ Π = { x**u** + y**v̂** : |x| ≤ μ′ y } with μ′ = √(μ²(1 − s²) − s²) (empty if μ²(1 − s²) ≤ s²),
//! where **u** is the segment direction (it lies in the face, so **u** ⊥ **m**). The planar closed form
//! ([`solve_edge_pair`], with the corrections of ERRATA.md) on the two segments in Π with μ′_A,
//! μ′_B is therefore the **exact** optimum over sub-segments of these two segments — the
//! "dot-product form" of the paper's step 4 is exactly this planar problem, and no
//! approximation is involved once the segments are fixed ([`solve_segment_pair`]).
//!
//! What is **not** optimal: the choice of segments (longest chord of the projected overlap for
//! a few projection directions). A pair of faces may admit wider regions on other segments —
//! e.g. on two parallel faces at gap h, crossing perpendicular regions of width √2·μh hold
//! while matched (projected) regions, as constructed here and in the paper, reach μh — or
//! force-closure contacts whose overlap under every candidate projection is empty.
//!
//! Rounding: the result is re-checked against the cones at the region end points and
//! midpoints; if it fails (rounding only), both regions are shrunk about their midpoints by
//! bisection to the largest passing factor.

use glam::{DVec2, DVec3};

use crate::edge::Edge;
use crate::grasp::GraspKind;
use crate::planar::solve_edge_pair;
use crate::spatial::cone::SpatialCone;
use crate::spatial::convex::{clip_half_plane, diameter, intersect_convex, signed_area2};
use crate::spatial::face::{ConvexPiece, PlanarFace};

/// Optimal regions on one pair of pieces for one grasp kind.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PieceGrasp {
    pub kind: GraspKind,
    /// `regions[0]` on the first piece, `regions[1]` on the second.
    pub regions: [[DVec3; 2]; 2],
    pub unique: bool,
}

impl PieceGrasp {
    pub fn widths(&self) -> [f64; 2] {
        self.regions.map(|[a, b]| a.distance(b))
    }

    pub fn min_width(&self) -> f64 {
        let [a, b] = self.widths();
        a.min(b)
    }

    pub fn max_width(&self) -> f64 {
        let [a, b] = self.widths();
        a.max(b)
    }

    /// Whether `self` ranks strictly before `other` (larger smaller width, then larger larger
    /// width).
    fn better_than(&self, other: &PieceGrasp) -> bool {
        (self.min_width(), self.max_width()) > (other.min_width(), other.max_width())
    }
}

/// Counters of one piece pair (for search statistics).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct PairCounters {
    /// Segment pairs handed to the planar closed form.
    pub segment_pairs: u32,
    /// Results that needed shrinking after the rounding check.
    pub shrunk: u32,
}

/// Necessary Criterion 1 in 3-D: ∠(−**n**_A, **n**_B) < φ_A + φ_B (equivalently θ > ψ_A + ψ_B).
pub fn criterion_1(n_a: DVec3, mu_a: f64, n_b: DVec3, mu_b: f64) -> bool {
    let a1 = -n_a;
    let angle = a1.cross(n_b).length().atan2(a1.dot(n_b));
    angle < mu_a.atan() + mu_b.atan()
}

/// The best squeeze (`[0]`) and expand (`[1]`) regions on pieces `pa` (of face `fa`) and `pb`
/// (of `fb`) whose smaller width exceeds `min_width`. `tol` is the distance tolerance (relative
/// to the mesh scale) of the criteria and the coplanarity check.
pub fn solve_piece_pair(
    pa: &ConvexPiece,
    fa: &PlanarFace,
    pb: &ConvexPiece,
    fb: &PlanarFace,
    min_width: f64,
    tol: f64,
    counters: &mut PairCounters,
) -> [Option<PieceGrasp>; 2] {
    let mut best: [Option<PieceGrasp>; 2] = [None, None];
    let (na, nb) = (fa.frame.normal, fb.frame.normal);
    let (mua, mub) = (fa.friction, fb.friction);
    if !criterion_1(na, mua, nb, mub) {
        return best;
    }
    let (da, db) = (fa.frame.offset(), fb.frame.offset());
    let a_pts: Vec<DVec3> = pa.outline.iter().map(|&q| fa.frame.to_space(q)).collect();
    let b_pts: Vec<DVec3> = pb.outline.iter().map(|&q| fb.frame.to_space(q)).collect();
    // Criterion 2.
    let side_b: Vec<f64> = b_pts.iter().map(|v| na.dot(*v) - da).collect();
    let side_a: Vec<f64> = a_pts.iter().map(|v| nb.dot(*v) - db).collect();
    let min_of = |v: &[f64]| v.iter().copied().fold(f64::INFINITY, f64::min);
    let max_of = |v: &[f64]| v.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    let squeeze_possible = min_of(&side_b) < -tol && min_of(&side_a) < -tol;
    let expand_possible = max_of(&side_b) > tol && max_of(&side_a) > tol;
    if !squeeze_possible && !expand_possible {
        return best;
    }
    let cone_a = SpatialCone::of_face(na, mua);
    let cone_b = SpatialCone::of_face(nb, mub);
    for g in candidate_directions(na, mua, nb, mub, pa.center, pb.center) {
        let (nag, nbg) = (na.dot(g), nb.dot(g));
        if nag.abs() < 1e-9 || nbg.abs() < 1e-9 {
            continue;
        }
        let mut projected: Vec<DVec2> = b_pts
            .iter()
            .map(|v| fa.frame.to_plane(*v - ((na.dot(*v) - da) / nag) * g))
            .collect();
        if signed_area2(&projected) < 0.0 {
            projected.reverse();
        }
        let overlap = intersect_convex(&projected, &pa.outline);
        if overlap.len() < 2 {
            continue;
        }
        let lambda = |y: DVec2| (db - nb.dot(fa.frame.to_space(y))) / nbg;
        for side in [1.0, -1.0] {
            let part = clip_half_plane(&overlap, |y| side * lambda(y));
            let Some((i, j, len)) = diameter(&part) else {
                continue;
            };
            if len <= min_width {
                continue;
            }
            let (a1, b1) = (fa.frame.to_space(part[i]), fa.frame.to_space(part[j]));
            let (a2, b2) = (a1 + lambda(part[i]) * g, b1 + lambda(part[j]) * g);
            counters.segment_pairs += 1;
            let Some(found) =
                solve_segment_pair([a1, b1], cone_a, [a2, b2], cone_b, min_width, tol)
            else {
                continue;
            };
            let Some(settled) = settle(found, cone_a, cone_b, min_width, counters) else {
                continue;
            };
            let slot = &mut best[usize::from(settled.kind == GraspKind::Expand)];
            if slot.is_none_or(|s| settled.better_than(&s)) {
                *slot = Some(settled);
            }
        }
    }
    best
}

/// The candidate projection directions (unit vectors; see the module documentation).
pub fn candidate_directions(
    n_a: DVec3,
    mu_a: f64,
    n_b: DVec3,
    mu_b: f64,
    c_a: DVec3,
    c_b: DVec3,
) -> Vec<DVec3> {
    let (phi_a, phi_b) = (mu_a.atan(), mu_b.atan());
    let (a1, a2) = (-n_a, n_b);
    let mut dirs = Vec::with_capacity(3);
    let sum = a1 + a2;
    if sum.length_squared() > 0.0 {
        dirs.push(sum.normalize());
    }
    let cos_d = a1.dot(a2);
    let sin_d = a1.cross(a2).length();
    let delta = sin_d.atan2(cos_d);
    let t = if sin_d > 1e-12 {
        (a2 - cos_d * a1).normalize()
    } else {
        DVec3::ZERO
    };
    let omega = 0.5 * ((-phi_a).max(delta - phi_b) + phi_a.min(delta + phi_b));
    let g_axis = (omega.cos() * a1 + omega.sin() * t).normalize();
    let distinct = |dirs: &[DVec3], g: DVec3| dirs.iter().all(|d| d.cross(g).length() > 1e-9);
    if distinct(&dirs, g_axis) {
        dirs.push(g_axis);
    }
    let gc = c_b - c_a;
    if gc.length_squared() > 0.0 {
        let mut gc = gc.normalize();
        if gc.dot(a1) < 0.0 {
            gc = -gc;
        }
        let angle = |u: DVec3, v: DVec3| u.cross(v).length().atan2(u.dot(v));
        if angle(gc, a1) < phi_a && angle(gc, a2) < phi_b && distinct(&dirs, gc) {
            dirs.push(gc);
        }
    }
    dirs
}

/// The exact optimal independent regions on two **coplanar** segments `s1` (on a face with cone
/// `c1`) and `s2` (cone `c2`), both segments lying in their faces (each direction ⊥ its cone
/// axis): the planar closed form in their common plane with the effective frictions
/// μ′ = √(μ²(1 − s²) − s²), s = **m**·**ν**. `None` when no grasp with both widths above
/// `min_width` exists, or when the segments are collinear or not coplanar within `tol`.
pub fn solve_segment_pair(
    s1: [DVec3; 2],
    c1: SpatialCone,
    s2: [DVec3; 2],
    c2: SpatialCone,
    min_width: f64,
    tol: f64,
) -> Option<PieceGrasp> {
    let (l1, l2) = (s1[0].distance(s1[1]), s2[0].distance(s2[1]));
    if !(l1 > 0.0 && l2 > 0.0) {
        return None;
    }
    let u1 = (s1[1] - s1[0]) / l1;
    let spans = [s2[1] - s2[0], s2[0] - s1[0], s2[1] - s1[0]];
    let cross = spans
        .iter()
        .map(|w| u1.cross(*w))
        .max_by(|x, y| x.length_squared().total_cmp(&y.length_squared()))?;
    if cross.length() <= 1e-12 * (l1 + l2) {
        return None; // collinear
    }
    let nu = cross.normalize();
    if nu.dot(s2[0] - s1[0]).abs() > tol || nu.dot(s2[1] - s1[0]).abs() > tol {
        return None;
    }
    let (ex, ey) = (u1, nu.cross(u1));
    let to2d = |x: DVec3| DVec2::new((x - s1[0]).dot(ex), (x - s1[0]).dot(ey));
    let mut edges = [None, None];
    let mut reversed = [false; 2];
    for (k, (seg, cone)) in [(s1, c1), (s2, c2)].into_iter().enumerate() {
        let s = cone.axis.dot(nu);
        let mu2 = cone.mu * cone.mu * (1.0 - s * s) - s * s;
        if !(mu2 > 0.0) {
            return None;
        }
        let v = cone.axis - s * nu;
        let v2 = DVec2::new(v.dot(ex), v.dot(ey));
        let (tail, head) = (to2d(seg[0]), to2d(seg[1]));
        reversed[k] = (head - tail).perp().dot(v2) < 0.0;
        let (t, h) = if reversed[k] {
            (head, tail)
        } else {
            (tail, head)
        };
        edges[k] = Some(Edge::try_from_points(t, h, mu2.sqrt())?);
    }
    let (e1, e2) = (edges[0]?, edges[1]?);
    let sol = solve_edge_pair(&e1, &e2, min_width)?;
    let mut regions = [[DVec3::ZERO; 2]; 2];
    for (k, (seg, edge)) in [(s1, e1), (s2, e2)].into_iter().enumerate() {
        let (lo, hi) = sol.intervals[k];
        let len = seg[0].distance(seg[1]);
        // Parameters are measured in Π along the 2-D edge; rescale to the 3-D segment.
        let f = len / edge.length;
        let (from, dir) = if reversed[k] {
            (seg[1], (seg[0] - seg[1]) / len)
        } else {
            (seg[0], (seg[1] - seg[0]) / len)
        };
        regions[k] = [from + (lo * f) * dir, from + (hi * f) * dir];
    }
    Some(PieceGrasp {
        kind: sol.kind,
        regions,
        unique: sol.unique,
    })
}

/// Checks a result against the cones (corners closed with slack, midpoints strictly) and, if it
/// fails by rounding, shrinks both regions about their midpoints to the largest passing factor.
fn settle(
    g: PieceGrasp,
    ca: SpatialCone,
    cb: SpatialCone,
    min_width: f64,
    counters: &mut PairCounters,
) -> Option<PieceGrasp> {
    let sign = if g.kind == GraspKind::Squeeze {
        1.0
    } else {
        -1.0
    };
    let holds = |r: &[[DVec3; 2]; 2]| {
        let pts = |s: [DVec3; 2]| [s[0], 0.5 * (s[0] + s[1]), s[1]];
        let (pa, pb) = (pts(r[0]), pts(r[1]));
        (0..3).all(|i| {
            (0..3).all(|j| {
                let w = sign * (pb[j] - pa[i]);
                if i == 1 || j == 1 {
                    ca.contains_strictly(w) && cb.contains_strictly(-w)
                } else {
                    ca.contains_closed(w, 1e-10) && cb.contains_closed(-w, 1e-10)
                }
            })
        })
    };
    if holds(&g.regions) {
        return Some(g);
    }
    counters.shrunk += 1;
    let mids = g.regions.map(|[a, b]| 0.5 * (a + b));
    let scaled = |f: f64| {
        let mut r = g.regions;
        for k in 0..2 {
            r[k] = r[k].map(|p| mids[k] + f * (p - mids[k]));
        }
        r
    };
    let w = sign * (mids[1] - mids[0]);
    if !(ca.contains_strictly(w) && cb.contains_strictly(-w)) {
        return None;
    }
    let (mut lo, mut hi) = (0.0, 1.0);
    for _ in 0..50 {
        let mid = 0.5 * (lo + hi);
        if holds(&scaled(mid)) {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    let out = PieceGrasp {
        regions: scaled(lo),
        ..g
    };
    (out.min_width() > min_width).then_some(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn parallel_segments_give_mu_times_gap() {
        let bottom = SpatialCone::of_face(-DVec3::Z, 0.5);
        let top = SpatialCone::of_face(DVec3::Z, 0.5);
        let s1 = [DVec3::ZERO, DVec3::new(1.0, 1.0, 0.0)];
        let s2 = [DVec3::new(0.0, 0.0, 1.0), DVec3::new(1.0, 1.0, 1.0)];
        let g = solve_segment_pair(s1, bottom, s2, top, 1e-12, 1e-12).unwrap();
        assert_eq!(g.kind, GraspKind::Squeeze);
        assert!((g.min_width() - 0.5).abs() < 1e-12, "{g:?}");
        assert!(!g.unique);
    }

    #[test]
    fn tilted_plane_reduces_effective_friction() {
        // Segments along x on z = 0 and z = 1, offset in y by 0.3: the plane through them is
        // tilted, s = sin γ with tan γ = 0.3, μ′ = √(μ² cos²γ − sin²γ).
        let mu: f64 = 0.8;
        let bottom = SpatialCone::of_face(-DVec3::Z, mu);
        let top = SpatialCone::of_face(DVec3::Z, mu);
        let s1 = [DVec3::ZERO, DVec3::new(10.0, 0.0, 0.0)];
        let s2 = [DVec3::new(0.0, 0.3, 1.0), DVec3::new(10.0, 0.3, 1.0)];
        let g = solve_segment_pair(s1, bottom, s2, top, 1e-12, 1e-12).unwrap();
        let gamma = 0.3f64.atan();
        let mu_eff = (mu * mu * gamma.cos().powi(2) - gamma.sin().powi(2)).sqrt();
        // Gap in the tilted plane is √(1 + 0.09).
        let expect = mu_eff * (1.09f64).sqrt();
        assert!(
            (g.min_width() - expect).abs() < 1e-12,
            "{} vs {expect}",
            g.min_width()
        );
        // Beyond the friction angle the plane leaves the cone: no grasp.
        let s2_far = [DVec3::new(0.0, 0.9, 1.0), DVec3::new(10.0, 0.9, 1.0)];
        assert!(solve_segment_pair(s1, bottom, s2_far, top, 1e-12, 1e-12).is_none());
    }

    #[test]
    fn skew_segments_are_refused() {
        let c = SpatialCone::of_face(-DVec3::Z, 0.5);
        let d = SpatialCone::of_face(DVec3::Z, 0.5);
        let s1 = [DVec3::ZERO, DVec3::X];
        let s2 = [DVec3::new(0.0, 0.0, 1.0), DVec3::new(0.0, 1.0, 1.0)];
        assert!(solve_segment_pair(s1, c, s2, d, 1e-12, 1e-12).is_none());
    }

    #[test]
    fn criterion_1_window() {
        let mu = 0.5f64;
        let tilt = |a: f64| DVec3::new(a.sin(), 0.0, a.cos());
        // Normals 2φ − ε from opposite: holds; 2φ + ε: fails.
        let phi = mu.atan();
        assert!(criterion_1(-DVec3::Z, mu, tilt(2.0 * phi - 1e-9), mu));
        assert!(!criterion_1(-DVec3::Z, mu, tilt(2.0 * phi + 1e-9), mu));
    }
}
