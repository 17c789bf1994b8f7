//! Quality measures of a spatial two-finger grasp with soft-finger contacts on a mesh: the
//! spatial counterpart of [`crate::planar::quality`], returning the same [`GraspQuality`].
//!
//! # Conventions
//!
//! A [`SoftContact`] has a point **c**, the *outward* unit normal **n** of its face (the inward
//! normal is **n**ᵢₙ = −**n**), Coulomb friction μ and torsional friction γ (a length: the moment
//! about the normal is bounded by |τₙ| ≤ γ·fₙ). With contacts **p** (contact `a`) and **q**
//! (contact `b`), a squeeze pushes along **w** = **q** − **p** at **p** and along −**w** at **q**;
//! an expand along **p** − **q** at **p** and **q** − **p** at **q**. Two soft-finger contacts are
//! force-closure iff the segment **pq** lies strictly inside both friction cones (Theorem 3; for
//! the coupled torsion bound used here that holds exactly only in the coplanar case, see below).
//!
//! # The ε model
//!
//! Wrenches live in ℝ⁶: **w** = (**f**, **τ**/L), with the torque **τ** = (**c** − **o**) × **f** +
//! τₙ **n**ᵢₙ about the point **o** (`centroid`) and the characteristic length L > 0 (`length`)
//! making torque commensurate with force.
//!
//! Each friction cone is linearised by the inscribed pyramid of m = 4 edges
//! **f**ₖ = **n**ᵢₙ + μ (cos θₖ **t**₁ + sin θₖ **t**₂), θₖ = kπ/2 (unit normal component), with
//! (**t**₁, **t**₂, **n**ᵢₙ) orthonormal; each edge is combined with the torsional moments
//! τₙ = ±γ, giving 8 primitive wrenches per contact and 16 in all ([`soft_wrenches`]). The grasp
//! wrench space is W = conv{**w**₁, …, **w**₁₆} and
//!
//! ε = max { r : B(0, r) ⊆ W } = min over the facets {**u**·**x** = b} of W (outward unit **u**) of b,
//!
//! or 0 when the origin is not strictly inside W (in particular when W is not full-dimensional).
//! Equivalently ε = min over unit **u** of the support value h(**u**) = maxᵢ **u**·**w**ᵢ. The
//! measure does not depend on the grasp kind: a pair with μ < ∞ is force-closure for at most one
//! kind.
//!
//! Relation to [`mu_required`] (both contacts at friction μ, γ > 0 at one contact at least):
//! * μ > `mu_required` ⇒ ε > 0. The pyramid's inscribed cone only guarantees this for
//!   μ·cos(π/4) > `mu_required`, but **t**₁ below follows the axis, so a pyramid edge lies in
//!   the axis's tangential direction and the axis is strictly inside both pyramids already for
//!   μ > `mu_required`; with torsional friction that is force closure.
//! * μ < `mu_required` ⇒ ε = 0 when the two normals, the axis and **o** are coplanar: the planar
//!   separating wrench functional has its moment ⊥ both normals, so torsion cannot help.
//!   Otherwise the coupled torsional moments |τₙ| ≤ γ·fₙ about two non-parallel normals can
//!   balance a small moment (**p** − **q**) × **f** of an off-axis force, and ε may be slightly
//!   positive just beyond the cones: Theorem 3's "only if" does not hold for this contact model
//!   (found by the tests and confirmed by the LP check: 3 of 40 random pairs have ε > 0 at
//!   μ = 0.999·`mu_required`).
//!
//! With γ = 0 the two contacts cannot resist a moment about the line **pq** (every primitive
//! force passes through the line), so W lies in a hyperplane through the origin and ε = 0.
//!
//! ## Tangent frames
//!
//! The pyramids are placed so that ε is invariant under rigid motions of the whole input and
//! under swapping the two contacts. At contact X (point **x**, normal **n**ₓ) with the other
//! contact Y (point **y**, normal **n**ᵧ), **t**₁ is the first of the normalised projections onto
//! the plane ⊥ **n**ₓ of **y** − **x**, **o** − **x**, **n**ᵧ that is not (relatively, 10⁻⁹) zero;
//! **t**₂ = **n**ᵢₙ × **t**₁. Neither sign matters: the pyramid is symmetric under **t**₁ ↦ −**t**₁ and
//! **t**₂ ↦ −**t**₂, so the rule is the same at both ends (the axis **q** − **p** projected first)
//! and a swap of `a` and `b` gives the same 16 wrenches. These steps are equivariant under
//! rotations and translations.
//!
//! If all three projections vanish at X, then **n**ᵧ ∥ **n**ₓ and **y**, **o** lie on the normal
//! line ℓ of X, so they vanish at Y too. Then **t**₁(a) is any unit vector ⊥ **n**ₐ
//! ([`DVec3::any_orthonormal_pair`]) and **t**₁(b) = **t**₁(a) (already ⊥ **n**_b). Both pyramids turn
//! together about ℓ with that choice, and a common rotation R about ℓ acts on the wrenches as
//! (**f**, **τ**) ↦ (R**f**, R**τ**) — an orthogonal map of ℝ⁶, because torques are taken about
//! **o** ∈ ℓ and R fixes **p**, **q**, **o** and both normals — so ε does not depend on the choice.
//! (Should rounding make only one end degenerate, it takes the other end's **t**₁, projected.)
//!
//! The rule switches, and ε may jump, where a projection becomes zero (e.g. the axis turning
//! parallel to a normal): the price of a finite pyramid.
//!
//! ## Computation
//!
//! [`epsilon_soft`] is exact up to rounding. Every facet of W is spanned by its active
//! wrenches, so it is the hyperplane through six affinely independent ones; the torsion pairs
//! **b** ± **t** of each pyramid edge cut the candidates from all C(16, 6) = 8,008 six-subsets to
//! 406 (see `nearest_facet`: per contact the facet takes the +γ points, the −γ points, or both
//! with **t** in the facet). Each candidate hyperplane is kept if all 16 wrenches lie on one side
//! of it (tolerance 10⁻⁹ × the largest wrench norm) and oriented, and ε is the smallest offset
//! of the origin — or 0 as soon as a supporting hyperplane has the origin on or outside it, or
//! when all wrenches lie on one hyperplane. The enumeration of all 8,008 subsets (depth-first,
//! one row eliminated per level) is kept in the tests as the reference, and agrees on 600
//! random and symmetric pairs. Cost per call: `cargo run --release -p fcgrasp --example
//! epsilon_cost` (figures in `docs/BENCHMARKS.md`).
//!
//! [`epsilon_upper_bound`] is the minimum of h(**u**) over 32 fixed directions adapted to the
//! grasp axis and to the coordinate axes (plus a relative rounding margin): cheap, and never
//! below [`epsilon_soft`], so it can prune an exact top-K by ε.

use glam::DVec3;

use crate::model::GraspKind;
use crate::model::GraspQuality;

/// One soft-finger contact: point, outward unit normal, Coulomb friction μ, torsional friction γ
/// (a length: the torsional moment about the normal is bounded by |τₙ| ≤ γ·fₙ).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SoftContact {
    /// Contact point **c**.
    pub point: DVec3,
    /// Outward unit normal **n** of the face (the finger pushes along −**n** at most φ = atan μ off).
    pub normal: DVec3,
    /// Coulomb friction coefficient μ ≥ 0.
    pub friction: f64,
    /// Torsional friction γ ≥ 0, a length.
    pub torsion: f64,
}

/// A wrench (f_x, f_y, f_z, τ_x/L, τ_y/L, τ_z/L).
pub type Wrench = [f64; 6];

/// Number of pyramid edges per friction cone.
pub const PYRAMID_EDGES: usize = 4;

/// Number of primitive wrenches of a contact pair: 2 contacts × 4 edges × ±γ.
pub const PRIMITIVE_WRENCHES: usize = 4 * PYRAMID_EDGES;

/// Relative tolerance for a projection to count as zero in the tangent-frame choice.
const FRAME_REL_TOL: f64 = 1e-9;
/// Pivot tolerance (relative to the largest wrench norm) of the facet enumeration.
const RANK_REL_TOL: f64 = 1e-10;
/// Side tolerance (relative to the largest wrench norm) of the facet enumeration.
const SIDE_REL_TOL: f64 = 1e-9;

/// All four measures of the contact pair; torques about `centroid` scaled by the length
/// `length` (> 0).
///
/// ```
/// use fcgrasp::spatial::quality::{grasp_quality, SoftContact};
/// use fcgrasp::GraspKind;
/// use glam::DVec3;
///
/// // Squeezing the cube [−1, 1]³ across its x faces: ε = min(γ/√3, μ/√(μ² + 8)).
/// let side = |s: f64| SoftContact { point: s * DVec3::X, normal: s * DVec3::X, friction: 0.5, torsion: 0.5 };
/// let q = grasp_quality(GraspKind::Squeeze, &side(1.0), &side(-1.0), DVec3::ZERO, 3f64.sqrt());
/// assert_eq!((q.aperture, q.mu_required, q.axis_offset), (2.0, Some(0.0), 0.0));
/// assert!((q.epsilon - 0.5 / 8.25f64.sqrt()).abs() < 1e-12);
/// ```
pub fn grasp_quality(
    kind: GraspKind,
    a: &SoftContact,
    b: &SoftContact,
    centroid: DVec3,
    length: f64,
) -> GraspQuality {
    GraspQuality {
        aperture: (b.point - a.point).length(),
        mu_required: mu_required(kind, a.point, a.normal, b.point, b.normal),
        epsilon: epsilon_soft(a, b, centroid, length),
        axis_offset: axis_offset(a.point, b.point, centroid),
    }
}

/// Smallest common μ at which the pair is force-closure: the larger over the two contacts of
/// tan ∠(push direction, inward normal) = |**v** × **n**| / (−**v**·**n**) for push **v** and outward
/// normal **n**; `None` if a push direction does not point into the material (**v**·(−**n**) ≤ 0,
/// also when **p** = **q**), where no friction suffices.
pub fn mu_required(kind: GraspKind, p: DVec3, np: DVec3, q: DVec3, nq: DVec3) -> Option<f64> {
    let w = kind.push_direction(p, q);
    let tan = |v: DVec3, outward: DVec3| {
        let along = -v.dot(outward);
        (along > 0.0).then(|| v.cross(outward).length() / along)
    };
    Some(tan(w, np)?.max(tan(-w, nq)?))
}

/// Distance from `centroid` to the line through `p` and `q`: |(**o** − **p**) × (**q** − **p**)| / |**q** − **p**|,
/// or |**o** − **p**| if **p** = **q**.
pub fn axis_offset(p: DVec3, q: DVec3, centroid: DVec3) -> f64 {
    let axis = q - p;
    let len = axis.length();
    if len > 0.0 {
        (centroid - p).cross(axis).length() / len
    } else {
        (centroid - p).length()
    }
}

/// Normalised projection of `v` onto the plane ⊥ `n` (unit), unless it is relatively zero.
fn tangent_of(v: DVec3, n: DVec3) -> Option<DVec3> {
    let t = v - v.dot(n) * n;
    let len = t.length();
    (len > FRAME_REL_TOL * v.length() && len > 0.0).then(|| t / len)
}

/// The tangents **t**₁ at `a` and at `b` (see the module docs).
fn tangent_frames(a: &SoftContact, b: &SoftContact, centroid: DVec3) -> (DVec3, DVec3) {
    let own = |x: &SoftContact, y: &SoftContact| {
        tangent_of(y.point - x.point, x.normal)
            .or_else(|| tangent_of(centroid - x.point, x.normal))
            .or_else(|| tangent_of(y.normal, x.normal))
    };
    match (own(a, b), own(b, a)) {
        (Some(ta), Some(tb)) => (ta, tb),
        (Some(ta), None) => (ta, tangent_or_any(ta, b.normal)),
        (None, Some(tb)) => (tangent_or_any(tb, a.normal), tb),
        (None, None) => {
            let ta = a.normal.any_orthonormal_pair().0;
            (ta, tangent_or_any(ta, b.normal))
        }
    }
}

/// The normalised projection of `v` onto the plane ⊥ `n`, or any unit vector ⊥ `n`.
fn tangent_or_any(v: DVec3, n: DVec3) -> DVec3 {
    tangent_of(v, n).unwrap_or_else(|| n.any_orthonormal_pair().0)
}

/// The 16 primitive wrenches of the pair: for `a` then `b`, pyramid edge k = 0..4 with τₙ = +γ
/// then −γ (index 8·contact + 2k + torsion sign).
pub fn soft_wrenches(
    a: &SoftContact,
    b: &SoftContact,
    centroid: DVec3,
    length: f64,
) -> [Wrench; PRIMITIVE_WRENCHES] {
    let (ta, tb) = tangent_frames(a, b, centroid);
    let mut out = [[0.0; 6]; PRIMITIVE_WRENCHES];
    for (ci, (c, t1)) in [(a, ta), (b, tb)].into_iter().enumerate() {
        let n_in = -c.normal;
        let t2 = n_in.cross(t1);
        let arm = c.point - centroid;
        for (k, dir) in [t1, t2, -t1, -t2].into_iter().enumerate() {
            let f = n_in + c.friction * dir;
            let moment = arm.cross(f);
            for (s, sign) in [1.0, -1.0].into_iter().enumerate() {
                let tau = (moment + sign * c.torsion * n_in) / length;
                out[8 * ci + 2 * k + s] = [f.x, f.y, f.z, tau.x, tau.y, tau.z];
            }
        }
    }
    out
}

fn dot6(a: &Wrench, b: &Wrench) -> f64 {
    a.iter().zip(b).map(|(x, y)| x * y).sum()
}

/// A supporting hyperplane {**x** : **u**·**x** = b} of W, |**u**| = 1, W ⊆ {**u**·**x** ≤ b}.
#[derive(Clone, Copy, Debug, PartialEq)]
struct Facet {
    normal: Wrench,
    offset: f64,
}

/// State of the depth-first facet enumeration.
#[cfg(test)]
struct FacetSearch<'a> {
    points: &'a [Wrench; PRIMITIVE_WRENCHES],
    rank_tol: f64,
    side_tol: f64,
    /// The differences **w**ⱼ − **w**_first of all points to the current first point.
    diffs: [Wrench; PRIMITIVE_WRENCHES],
    /// Elimination rows (reduced differences to the first point) and their pivot columns.
    rows: [Wrench; 5],
    pivots: [usize; 5],
    nearest: Option<Facet>,
    /// Set when the origin is found on or outside a supporting hyperplane, or W is flat.
    outside: bool,
}

#[cfg(test)]
impl FacetSearch<'_> {
    /// Extends the subset (first point `first`, `depth` rows so far, their pivot columns the
    /// bit set `used`) by points after `from`.
    fn extend(&mut self, first: usize, depth: usize, from: usize, used: u32) {
        for next in from..self.points.len() {
            if self.outside {
                return;
            }
            let mut r = self.diffs[next];
            for k in 0..depth {
                let (row, c) = (&self.rows[k], self.pivots[k]);
                let f = r[c] / row[c];
                for j in 0..6 {
                    r[j] -= f * row[j];
                }
                r[c] = 0.0;
            }
            let (mut pivot, mut size) = (usize::MAX, 0.0);
            for (c, x) in r.iter().enumerate() {
                if used & (1 << c) == 0 && x.abs() > size {
                    (pivot, size) = (c, x.abs());
                }
            }
            if size <= self.rank_tol {
                continue; // dependent on the prefix: every extension is rank-deficient
            }
            self.rows[depth] = r;
            self.pivots[depth] = pivot;
            if depth == 4 {
                self.hyperplane(first);
            } else {
                self.extend(first, depth + 1, next + 1, used | 1 << pivot);
            }
        }
    }

    /// The hyperplane through the current six points, kept if it supports all points.
    fn hyperplane(&mut self, first: usize) {
        let free = (0..6).find(|c| !self.pivots.contains(c)).unwrap_or(5);
        let mut u = [0.0; 6];
        u[free] = 1.0;
        for k in (0..5).rev() {
            let (row, c) = (&self.rows[k], self.pivots[k]);
            let s: f64 = (0..6).filter(|&j| j != c).map(|j| row[j] * u[j]).sum();
            u[c] = -s / row[c];
        }
        let norm = dot6(&u, &u).sqrt();
        if !(norm.is_finite() && norm > 0.0) {
            return;
        }
        // Side test on the unnormalised normal first: most hyperplanes fail it.
        let tol = self.side_tol * norm;
        let (mut above, mut below) = (false, false);
        for d in &self.diffs {
            let s = dot6(&u, d);
            above |= s > tol;
            below |= s < -tol;
            if above && below {
                return;
            }
        }
        u.iter_mut().for_each(|x| *x /= norm);
        let b = dot6(&u, &self.points[first]);
        let (u, b) = match (above, below) {
            (false, false) => {
                self.outside = true; // all points on one hyperplane: W is flat
                return;
            }
            (true, false) => (u.map(|x| -x), -b),
            _ => (u, b),
        };
        if b <= self.side_tol {
            self.outside = true;
        } else if self.nearest.is_none_or(|f| b < f.offset) {
            self.nearest = Some(Facet {
                normal: u,
                offset: b,
            });
        }
    }
}

/// The facet of conv(`points`) nearest to the origin, if the origin is strictly inside the
/// (full-dimensional) hull: every one of the C(16, 6) = 8,008 six-point subsets (the reference
/// of `nearest_facet` in the tests).
#[cfg(test)]
fn nearest_facet_brute_force(points: &[Wrench; PRIMITIVE_WRENCHES]) -> Option<Facet> {
    let scale = points.iter().map(|x| dot6(x, x).sqrt()).fold(0.0, f64::max);
    if !(scale.is_finite() && scale > 0.0) || points.iter().flatten().any(|x| !x.is_finite()) {
        return None;
    }
    let mut search = FacetSearch {
        points,
        rank_tol: RANK_REL_TOL * scale,
        side_tol: SIDE_REL_TOL * scale,
        diffs: [[0.0; 6]; PRIMITIVE_WRENCHES],
        rows: [[0.0; 6]; 5],
        pivots: [usize::MAX; 5],
        nearest: None,
        outside: false,
    };
    for first in 0..points.len() {
        for (d, x) in search.diffs.iter_mut().zip(points) {
            *d = std::array::from_fn(|j| x[j] - points[first][j]);
        }
        search.extend(first, 0, first + 1, 0);
    }
    if search.outside {
        None
    } else {
        search.nearest
    }
}

/// The unit normal of the hyperplane spanned by five direction vectors, if they are
/// independent (pivot above `rank_tol`): Gaussian elimination with the largest pivot of each row,
/// then back-substitution with the free column set to 1.
fn hyperplane_normal(mut rows: [Wrench; 5], rank_tol: f64) -> Option<Wrench> {
    let mut pivots = [usize::MAX; 5];
    let mut used = 0u32;
    for k in 0..5 {
        for i in 0..k {
            let c = pivots[i];
            let row = rows[i];
            let f = rows[k][c] / row[c];
            if f != 0.0 {
                for (x, y) in rows[k].iter_mut().zip(row) {
                    *x -= f * y;
                }
            }
            rows[k][c] = 0.0;
        }
        let (mut pivot, mut size) = (usize::MAX, 0.0);
        for (c, x) in rows[k].iter().enumerate() {
            if used & (1 << c) == 0 && x.abs() > size {
                (pivot, size) = (c, x.abs());
            }
        }
        if size <= rank_tol {
            return None;
        }
        pivots[k] = pivot;
        used |= 1 << pivot;
    }
    let free = (0..6).find(|c| used & (1 << c) == 0)?;
    let mut u = [0.0; 6];
    u[free] = 1.0;
    for k in (0..5).rev() {
        let (row, c) = (&rows[k], pivots[k]);
        let s: f64 = (0..6).filter(|&j| j != c).map(|j| row[j] * u[j]).sum();
        u[c] = -s / row[c];
    }
    let norm = dot6(&u, &u).sqrt();
    (norm.is_finite() && norm > 0.0).then(|| u.map(|x| x / norm))
}

/// How a candidate facet meets the torsion pair **w** ± **t** of one contact's pyramid edge.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum TorsionSide {
    /// **u**·**t** > 0: only the +γ points can lie on the facet.
    Plus,
    /// **u**·**t** < 0: only the −γ points.
    Minus,
    /// **u**·**t** = 0: the pairs lie on it together, and the facet contains the direction **t**.
    Both,
}

/// The facet of conv(`points`) nearest to the origin, if the origin is strictly inside the
/// (full-dimensional) hull, for the 16 primitive wrenches of [`soft_wrenches`].
///
/// **Structure used.** Contact c's eight wrenches are four base points **b**_{c,k} ± **t**_c, with
/// **t**_c = (0, γ_c**n**_in,c / L) the torsion direction. On a facet with normal **u**:
/// if **u**·**t**_c > 0 only the +γ points of c can be active, if < 0 only the −γ ones, and if
/// = 0 they are active in pairs and the facet contains the direction **t**_c. A facet is
/// spanned by its active points, so it is the hyperplane through 6 − |D| of the eight candidate
/// points (each contact's four points on its side; the +γ ones for `Both`) that contains the
/// directions D = {**t**_c : side `Both`}. Enumerating the sides (Plus, Minus, Both)² and the
/// subsets gives 4·C(8, 6) + 4·C(8, 5) + C(8, 4) = 406 candidate hyperplanes instead of
/// C(16, 6) = 8,008, each kept if every point lies on one side (tolerance 10⁻⁹ × the largest
/// wrench norm), and the same nearest facet as the enumeration of all six-point subsets (tested
/// against it).
fn nearest_facet(points: &[Wrench; PRIMITIVE_WRENCHES], torsion: [Wrench; 2]) -> Option<Facet> {
    nearest_facet_and_type(points, torsion).map(|(f, _)| f)
}

/// Which of the 406 candidate hyperplanes of `nearest_facet` a facet is: the torsion side of
/// each contact and the subset of the eight candidate points (a bit mask).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct FacetType {
    sides: [TorsionSide; 2],
    mask: u8,
}

/// What one candidate hyperplane of `nearest_facet` is.
enum CandidateFacet {
    /// Its points are dependent, or points lie on both sides.
    NotAFacet,
    /// Every point lies on it: W is flat.
    Flat,
    /// A supporting hyperplane with the origin on or outside it.
    OriginOutside,
    Facet(Facet),
}

/// Tolerances of the facet enumeration for `points`, or `None` for non-finite or zero input.
fn facet_tolerances(points: &[Wrench; PRIMITIVE_WRENCHES]) -> Option<(f64, f64)> {
    let scale = points.iter().map(|x| dot6(x, x).sqrt()).fold(0.0, f64::max);
    if !(scale.is_finite() && scale > 0.0) || points.iter().flatten().any(|x| !x.is_finite()) {
        return None;
    }
    Some((RANK_REL_TOL * scale, SIDE_REL_TOL * scale))
}

/// The candidate hyperplane of type `ty`.
fn candidate_facet(
    points: &[Wrench; PRIMITIVE_WRENCHES],
    torsion: [Wrench; 2],
    ty: FacetType,
    (rank_tol, side_tol): (f64, f64),
) -> CandidateFacet {
    let mut candidates = [[0.0; 6]; 8];
    let mut directions = [[0.0; 6]; 2];
    let mut n_directions = 0;
    for (c, side) in ty.sides.into_iter().enumerate() {
        let s = usize::from(side == TorsionSide::Minus);
        for k in 0..4 {
            candidates[4 * c + k] = points[8 * c + 2 * k + s];
        }
        if side == TorsionSide::Both {
            directions[n_directions] = torsion[c];
            n_directions += 1;
        }
    }
    let m = 6 - n_directions;
    if ty.mask.count_ones() as usize != m {
        return CandidateFacet::NotAFacet;
    }
    let mut chosen = [0usize; 6];
    let mut count = 0;
    for i in 0..8 {
        if ty.mask & (1 << i) != 0 {
            chosen[count] = i;
            count += 1;
        }
    }
    let first = &candidates[chosen[0]];
    let mut rows = [[0.0; 6]; 5];
    for (r, &i) in rows.iter_mut().zip(&chosen[1..m]) {
        let p = &candidates[i];
        *r = std::array::from_fn(|j| p[j] - first[j]);
    }
    for (r, d) in rows[m - 1..].iter_mut().zip(&directions[..n_directions]) {
        *r = *d;
    }
    let Some(u) = hyperplane_normal(rows, rank_tol) else {
        return CandidateFacet::NotAFacet;
    };
    let b = dot6(&u, first);
    let (mut above, mut below) = (false, false);
    for x in points {
        let d = dot6(&u, x) - b;
        above |= d > side_tol;
        below |= d < -side_tol;
        if above && below {
            return CandidateFacet::NotAFacet;
        }
    }
    let (u, b) = match (above, below) {
        (false, false) => return CandidateFacet::Flat,
        (true, false) => (u.map(|x| -x), -b),
        _ => (u, b),
    };
    if b <= side_tol {
        CandidateFacet::OriginOutside
    } else {
        CandidateFacet::Facet(Facet {
            normal: u,
            offset: b,
        })
    }
}

/// [`nearest_facet`] with the type of the facet found.
fn nearest_facet_and_type(
    points: &[Wrench; PRIMITIVE_WRENCHES],
    torsion: [Wrench; 2],
) -> Option<(Facet, FacetType)> {
    let tolerances = facet_tolerances(points)?;
    const ALL: [TorsionSide; 3] = [TorsionSide::Plus, TorsionSide::Minus, TorsionSide::Both];
    let sides = |t: &Wrench| {
        if dot6(t, t) > 0.0 {
            &ALL[..]
        } else {
            &ALL[..1]
        }
    };
    let mut nearest: Option<(Facet, FacetType)> = None;
    for &side_a in sides(&torsion[0]) {
        for &side_b in sides(&torsion[1]) {
            for mask in 0..=255u8 {
                let ty = FacetType {
                    sides: [side_a, side_b],
                    mask,
                };
                match candidate_facet(points, torsion, ty, tolerances) {
                    CandidateFacet::NotAFacet => {}
                    CandidateFacet::Flat | CandidateFacet::OriginOutside => return None,
                    CandidateFacet::Facet(f) => {
                        if nearest.is_none_or(|(n, _)| f.offset < n.offset) {
                            nearest = Some((f, ty));
                        }
                    }
                }
            }
        }
    }
    nearest
}

/// [`epsilon_soft`] with the type of the nearest facet (`None` when ε = 0), for
/// [`epsilon_hint_bound`].
pub fn epsilon_soft_with_type(
    a: &SoftContact,
    b: &SoftContact,
    centroid: DVec3,
    length: f64,
) -> (f64, Option<FacetType>) {
    if !(length.is_finite() && length > 0.0) {
        return (0.0, None);
    }
    match nearest_facet_and_type(
        &soft_wrenches(a, b, centroid, length),
        torsion_directions(a, b, length),
    ) {
        Some((f, ty)) => (f.offset, Some(ty)),
        None => (0.0, None),
    }
}

/// An upper bound of [`epsilon_soft`] from facet types seen before (the nearest facets of
/// similar grasps): the smallest offset among the hint hyperplanes that support this pair's
/// wrench set. Each is one of the candidates [`epsilon_soft`] minimises over, computed the same
/// way, so the bound is never below it (exactly, not up to rounding); +∞ when no hint supports.
/// Nearby grasps tend to share the combinatorial type of their nearest facet, so this bound is
/// often tight where the fixed directions of [`epsilon_upper_bound`] are not.
pub fn epsilon_hint_bound(
    a: &SoftContact,
    b: &SoftContact,
    centroid: DVec3,
    length: f64,
    hints: impl IntoIterator<Item = FacetType>,
) -> f64 {
    if !(length.is_finite() && length > 0.0) {
        return 0.0;
    }
    let points = soft_wrenches(a, b, centroid, length);
    let torsion = torsion_directions(a, b, length);
    let Some(tolerances) = facet_tolerances(&points) else {
        return 0.0;
    };
    let mut best = f64::INFINITY;
    for ty in hints {
        // A hint with a side `Both` or `Minus` where this pair has no torsion is not one of its
        // candidates.
        let usable = (0..2)
            .all(|c| ty.sides[c] == TorsionSide::Plus || dot6(&torsion[c], &torsion[c]) > 0.0);
        if !usable {
            continue;
        }
        match candidate_facet(&points, torsion, ty, tolerances) {
            CandidateFacet::Facet(f) => best = best.min(f.offset),
            CandidateFacet::Flat | CandidateFacet::OriginOutside => return 0.0,
            CandidateFacet::NotAFacet => {}
        }
    }
    best
}

/// The torsion directions **t**_c = (0, γ_c·**n**_in,c / L) of the two contacts.
fn torsion_directions(a: &SoftContact, b: &SoftContact, length: f64) -> [Wrench; 2] {
    [a, b].map(|c| {
        let t = -c.normal * (c.torsion / length);
        [0.0, 0.0, 0.0, t.x, t.y, t.z]
    })
}

/// Ferrari–Canny L1 ε of the two soft contacts (see the module docs); 0 when the origin is not
/// strictly inside the grasp wrench space, and for a non-positive or non-finite `length`.
pub fn epsilon_soft(a: &SoftContact, b: &SoftContact, centroid: DVec3, length: f64) -> f64 {
    if !(length.is_finite() && length > 0.0) {
        return 0.0;
    }
    nearest_facet(
        &soft_wrenches(a, b, centroid, length),
        torsion_directions(a, b, length),
    )
    .map_or(0.0, |f| f.offset)
}

/// A cheap upper bound of [`epsilon_soft`]: the minimum of the support value
/// h(**u**) = maxᵢ **u**·**w**ᵢ over 32 fixed unit directions, clamped at 0, plus 10⁻⁹ × the largest
/// wrench norm for rounding. The directions: ±**d**, ±**e**₁, ±**e**₂ in the force block and in the
/// torque block (**d** the grasp axis, (**e**₁, **e**₂) ⊥ **d**), the four (±**e**₁, ±**e**₂)/√2 and
/// four (±**e**₂, ±**e**₁)/√2 across the two blocks, and the 12 coordinate directions ±**e**ⱼ of ℝ⁶.
/// Since the ball B(0, ε) lies in W, h(**u**) ≥ ε for every unit **u**.
pub fn epsilon_upper_bound(a: &SoftContact, b: &SoftContact, centroid: DVec3, length: f64) -> f64 {
    if !(length.is_finite() && length > 0.0) {
        return 0.0;
    }
    let w = soft_wrenches(a, b, centroid, length);
    let scale = w.iter().map(|x| dot6(x, x).sqrt()).fold(0.0, f64::max);
    if !scale.is_finite() {
        return f64::INFINITY;
    }
    let d = (b.point - a.point).try_normalize().unwrap_or(a.normal);
    let (e1, e2) = d.any_orthonormal_pair();
    let block = |f: DVec3, t: DVec3| [f.x, f.y, f.z, t.x, t.y, t.z];
    let h = |u: Wrench| {
        w.iter()
            .map(|x| dot6(&u, x))
            .fold(f64::NEG_INFINITY, f64::max)
    };
    let mut best = f64::INFINITY;
    let mut consider = |u: Wrench| best = best.min(h(u));
    for s in [1.0, -1.0] {
        for v in [d, e1, e2] {
            consider(block(s * v, DVec3::ZERO));
            consider(block(DVec3::ZERO, s * v));
        }
        for s2 in [1.0, -1.0] {
            let r = std::f64::consts::FRAC_1_SQRT_2;
            consider(block(s * r * e1, s2 * r * e2));
            consider(block(s * r * e2, s2 * r * e1));
        }
        for j in 0..6 {
            let mut u = [0.0; 6];
            u[j] = s;
            consider(u);
        }
    }
    best.max(0.0) + SIDE_REL_TOL * scale
}

#[cfg(test)]
mod tests {
    use super::*;
    use microlp::{ComparisonOp, Error, OptimizationDirection, Problem, SolveOptions};

    /// Solves `lp` (`None` when infeasible), retrying with other settings when microlp stalls
    /// on a degenerate vertex (as `tests/support/lp.rs` does).
    fn solve(lp: &Problem) -> Option<microlp::Solution> {
        let mut errors = Vec::new();
        for attempt in 0..4 {
            let mut o = SolveOptions::default();
            o.tolerances.feasibility = [1e-10, 1e-10, 3e-10, 1e-9][attempt];
            o.presolve = attempt % 2 == 0;
            match lp.solve_with(o) {
                Ok(out) => return Some(out.into_solution().expect("no integer variables")),
                Err(Error::Infeasible) => return None,
                Err(e) => errors.push(e),
            }
        }
        panic!("LP failed with every setting: {errors:?}\n{lp:?}");
    }

    use crate::test_rng::Rng;

    /// A unit vector of ℝ⁶ (rejection from the shell 0.1 < |u| < 1).
    fn dir6(rng: &mut Rng) -> Wrench {
        loop {
            let u: Wrench = std::array::from_fn(|_| rng.range(-1.0, 1.0));
            let n = dot6(&u, &u).sqrt();
            if n > 0.1 && n < 1.0 {
                return u.map(|x| x / n);
            }
        }
    }

    /// LP: is `x` in conv(`points`)? Phase-one form, always feasible: the least L1 residual
    /// Σⱼ |xⱼ − Σᵢ λᵢ wᵢⱼ| over λ ≥ 0, Σλ = 1 must vanish (≤ 10⁻¹⁰).
    fn in_hull(points: &[Wrench], x: Wrench) -> bool {
        let mut lp = Problem::new(OptimizationDirection::Minimize);
        let lambda: Vec<_> = points
            .iter()
            .map(|_| lp.add_var(0.0, (0.0, f64::INFINITY)))
            .collect();
        for j in 0..6 {
            let mut row: Vec<_> = lambda.iter().zip(points).map(|(&l, w)| (l, w[j])).collect();
            row.push((lp.add_var(1.0, (0.0, f64::INFINITY)), 1.0));
            row.push((lp.add_var(1.0, (0.0, f64::INFINITY)), -1.0));
            lp.add_constraint(row.as_slice(), ComparisonOp::Eq, x[j]);
        }
        let ones: Vec<_> = lambda.iter().map(|&l| (l, 1.0)).collect();
        lp.add_constraint(ones.as_slice(), ComparisonOp::Eq, 1.0);
        solve(&lp).expect("always feasible").objective() <= 1e-10
    }

    /// LP: the largest t with t·u ∈ conv(`points`), if any t ≥ 0.
    fn ray_length(points: &[Wrench], u: Wrench) -> Option<f64> {
        let mut lp = Problem::new(OptimizationDirection::Maximize);
        let lambda: Vec<_> = points
            .iter()
            .map(|_| lp.add_var(0.0, (0.0, f64::INFINITY)))
            .collect();
        let t = lp.add_var(1.0, (0.0, f64::INFINITY));
        for j in 0..6 {
            let mut row: Vec<_> = lambda.iter().zip(points).map(|(&l, w)| (l, w[j])).collect();
            row.push((t, -u[j]));
            lp.add_constraint(row.as_slice(), ComparisonOp::Eq, 0.0);
        }
        let ones: Vec<_> = lambda.iter().map(|&l| (l, 1.0)).collect();
        lp.add_constraint(ones.as_slice(), ComparisonOp::Eq, 1.0);
        solve(&lp).map(|sol| sol.var_value(t))
    }

    /// LP: the largest s with a combination Σλᵢ wᵢ = 0, Σλ = 1, every λᵢ ≥ s (written
    /// λᵢ = s + νᵢ, νᵢ ≥ 0, s ≥ 0), or −∞ if the origin is outside the hull. The origin is in the
    /// relative interior of the hull iff s > 0.
    fn interior_margin(points: &[Wrench]) -> f64 {
        let mut lp = Problem::new(OptimizationDirection::Maximize);
        let s = lp.add_var(1.0, (0.0, 1.0 / points.len() as f64));
        let nu: Vec<_> = points.iter().map(|_| lp.add_var(0.0, (0.0, 1.0))).collect();
        for j in 0..6 {
            let mut row: Vec<_> = nu.iter().zip(points).map(|(&l, w)| (l, w[j])).collect();
            row.push((s, points.iter().map(|w| w[j]).sum()));
            lp.add_constraint(row.as_slice(), ComparisonOp::Eq, 0.0);
        }
        let mut ones: Vec<_> = nu.iter().map(|&l| (l, 1.0)).collect();
        ones.push((s, points.len() as f64));
        lp.add_constraint(ones.as_slice(), ComparisonOp::Eq, 1.0);
        solve(&lp).map_or(f64::NEG_INFINITY, |sol| sol.var_value(s))
    }

    fn scaled(u: Wrench, t: f64) -> Wrench {
        u.map(|x| x * t)
    }

    fn scale_of(w: &[Wrench]) -> f64 {
        w.iter().map(|x| dot6(x, x).sqrt()).fold(0.0, f64::max)
    }

    fn contact(point: DVec3, normal: DVec3, friction: f64, torsion: f64) -> SoftContact {
        SoftContact {
            point,
            normal,
            friction,
            torsion,
        }
    }

    /// The LP checks of ε on one pair: (ε − δ)u ∈ W for `directions` random unit u, the ray
    /// along the nearest facet's normal u* ends at ε (so (ε + δ)u* ∉ W).
    /// `facet`, found by the structured enumeration, is the nearest facet over all 8,008
    /// subsets of the wrenches `w` (same offset to 10⁻⁹ of their scale), or both are absent.
    fn assert_same_facet(w: &[Wrench; PRIMITIVE_WRENCHES], facet: Option<Facet>, what: &str) {
        match (facet, nearest_facet_brute_force(w)) {
            (Some(f), Some(r)) => assert!(
                (f.offset - r.offset).abs() <= 1e-9 * scale_of(w),
                "{what}: {} vs {}",
                f.offset,
                r.offset
            ),
            (f, r) => assert_eq!(f.is_some(), r.is_some(), "{what}: {f:?} vs {r:?}"),
        }
    }

    fn check_against_lp(a: &SoftContact, b: &SoftContact, o: DVec3, l: f64, rng: &mut Rng) {
        let w = soft_wrenches(a, b, o, l);
        let eps = epsilon_soft(a, b, o, l);
        let facet = nearest_facet(&w, torsion_directions(a, b, l));
        assert_eq!(eps, facet.map_or(0.0, |f| f.offset));
        // The structured enumeration finds the facet of the one over all 8,008 subsets.
        assert_same_facet(&w, facet, "structured enumeration vs all subsets");
        let scale = w.iter().map(|x| dot6(x, x).sqrt()).fold(0.0, f64::max);
        let delta = 1e-6 * scale;
        if let Some(f) = facet {
            for _ in 0..40 {
                let u = dir6(rng);
                assert!(in_hull(&w, scaled(u, eps - delta)), "ε = {eps}, u = {u:?}");
            }
            assert!(!in_hull(&w, scaled(f.normal, eps + delta)), "ε = {eps}");
            let r = ray_length(&w, f.normal).expect("origin inside");
            assert!((r - eps).abs() <= 1e-7 * scale, "ray {r} vs ε {eps}");
        } else {
            assert!(
                interior_margin(&w) <= 1e-9,
                "ε = 0 but the origin is interior"
            );
        }
        assert!(epsilon_upper_bound(a, b, o, l) >= eps);
    }

    #[test]
    fn cube_closed_form() {
        // Cube [−1, 1]³, squeeze between (1, 0, 0) and (−1, 0, 0), centroid 0, L = √3.
        // Every projection vanishes, so (any choice being equivalent) take t₁ = ŷ, t₂ = ẑ at both.
        // With s = (s₁, s₂) ∈ {(±1, 0), (0, ±1)} and σ = ±1 the primitive wrenches are
        //   a: (−1, μs₁, μs₂, −σγ/L, −μs₂/L,  μs₁/L),
        //   b: ( 1, μs₁, μs₂,  σγ/L,  μs₂/L, −μs₁/L),
        // so the support function is, with A = max(|u₂ + u₆/L|, |u₃ − u₅/L|) and
        // B = max(|u₂ − u₆/L|, |u₃ + u₅/L|),
        //   h(u) = γ|u₄|/L + max(−u₁ + μA, u₁ + μB).
        // The u₄ block is separate: h ≥ (γ/L)|u₄| + ε′|u′| ≥ min(γ/L, ε′)|u|, ε′ the minimum over
        // the other five coordinates. There, for given A, B the largest |(u₂, u₃, u₅, u₆)|² is at
        // a box vertex with opposite signs: ((A − B)² + L²(A + B)²)/2. With m = (A + B)/2,
        // d = (A − B)/2 and the best u₁ = μd, h/|u| = μm / √(μ²d² + 2d² + 2L²m²), least at
        // |d| = m (B = 0): ε′ = μ / √(μ² + 2 + 2L²) = μ/√(μ² + 8), attained at
        // u* ∝ (μ/2, 1/2, 1/2, 0, −L/2, L/2) (h(u*) = μ/2, |u*| = √(μ² + 8)/2).
        // Hence ε = min(γ/√3, μ/√(μ² + 8)).
        let l = 3f64.sqrt();
        let mut rng = Rng(0x9e3779b97f4a7c15);
        for (mu, gamma, by_torsion) in [(0.5, 0.5, false), (0.8, 0.2, true), (1.5, 1.0, false)] {
            let a = contact(DVec3::X, DVec3::X, mu, gamma);
            let b = contact(-DVec3::X, -DVec3::X, mu, gamma);
            let expected = (gamma / l).min(mu / (mu * mu + 8.0).sqrt());
            assert_eq!(expected == gamma / l, by_torsion);
            let eps = epsilon_soft(&a, &b, DVec3::ZERO, l);
            assert!((eps - expected).abs() < 1e-12, "{eps} vs {expected}");
            check_against_lp(&a, &b, DVec3::ZERO, l, &mut rng);
            // The hand-derived u*: (ε + δ)u* ∉ W (when friction, not torsion, limits).
            let w = soft_wrenches(&a, &b, DVec3::ZERO, l);
            let star = [mu / 2.0, 0.5, 0.5, 0.0, -l / 2.0, l / 2.0];
            let star = scaled(star, 1.0 / dot6(&star, &star).sqrt());
            let star = if by_torsion {
                [0.0, 0.0, 0.0, 1.0, 0.0, 0.0]
            } else {
                star
            };
            assert!(!in_hull(&w, scaled(star, expected + 1e-6)));
            assert!(in_hull(&w, scaled(star, expected - 1e-6)));
            let ub = epsilon_upper_bound(&a, &b, DVec3::ZERO, l);
            assert!(ub >= eps && ub <= mu.min(gamma / l) + 1e-8, "{ub}");
        }
    }

    /// A random pair, squeeze or expand, with the axis at tangent ratio `r` × μ off each
    /// inward normal (r < cos π/4: force-closure; r > 1: not).
    fn random_pair(rng: &mut Rng, r: (f64, f64)) -> (SoftContact, SoftContact, DVec3, f64) {
        let p = rng.vec3() * 2.0;
        let axis = rng.dir3();
        let q = p + axis * rng.range(0.3, 3.0);
        let expand = rng.unit() < 0.3;
        let mu_a = rng.range(0.15, 1.2);
        let mu_b = rng.range(0.15, 1.2);
        let tilt = |rng: &mut Rng, v: DVec3, mu: f64| {
            let t = tangent_of(rng.dir3(), v).unwrap_or(v.any_orthonormal_pair().0);
            (v + rng.range(r.0, r.1) * mu * t).normalize()
        };
        // Inward normal ≈ push direction: squeeze pushes along q − p at p.
        let push = if expand { -axis } else { axis };
        let na = -tilt(rng, push, mu_a);
        let nb = -tilt(rng, -push, mu_b);
        let a = contact(p, na, mu_a, rng.range(0.01, 0.6));
        let b = contact(q, nb, mu_b, rng.range(0.01, 0.6));
        let o = (p + q) / 2.0 + rng.vec3() * 0.7;
        (a, b, o, rng.range(0.5, 3.0))
    }

    #[test]
    fn random_pairs_against_lp() {
        let mut rng = Rng(0x2545f4914f6cdd1d);
        let (mut positive, mut zero) = (0, 0);
        for case in 0..60 {
            let band = match case % 3 {
                0 => (0.0, 0.65),
                1 => (1.05, 2.0),
                _ => (0.0, 1.3),
            };
            let (a, b, o, l) = random_pair(&mut rng, band);
            let eps = epsilon_soft(&a, &b, o, l);
            match case % 3 {
                0 => assert!(eps > 0.0, "case {case}: force-closure pyramid, ε = 0"),
                1 => assert_eq!(eps, 0.0, "case {case}"),
                _ => {}
            }
            if eps > 0.0 {
                positive += 1;
            } else {
                zero += 1;
            }
            check_against_lp(&a, &b, o, l, &mut rng);
            // Swapping the contacts gives the same wrench set.
            let swapped = epsilon_soft(&b, &a, o, l);
            assert!(
                (swapped - eps).abs() <= 1e-12 * (1.0 + eps),
                "{swapped} vs {eps}"
            );
        }
        assert!(positive >= 25 && zero >= 20, "{positive} / {zero}");
    }

    #[test]
    fn zero_torsion_zero_friction_and_coincident_points() {
        let l = 3f64.sqrt();
        let a = contact(DVec3::X, DVec3::X, 0.5, 0.0);
        let b = contact(-DVec3::X, -DVec3::X, 0.5, 0.0);
        // γ = 0: no moment about the axis can be resisted, W lies in a hyperplane.
        assert_eq!(epsilon_soft(&a, &b, DVec3::ZERO, l), 0.0);
        // Also with the centroid off the axis (W full-dimensional then, origin on the boundary).
        let off = DVec3::new(0.2, 0.3, -0.1);
        assert_eq!(epsilon_soft(&a, &b, off, l), 0.0);
        // Independently: every wrench has zero moment L·τ/L·x̂ + ((o − p) × f)·x̂ about the axis.
        for w in soft_wrenches(&a, &b, off, l) {
            let (f, t) = (DVec3::new(w[0], w[1], w[2]), DVec3::new(w[3], w[4], w[5]));
            assert!((l * t + (off - DVec3::X).cross(f)).dot(DVec3::X).abs() < 1e-15);
        }
        // μ = 0: only normal forces.
        let a0 = contact(DVec3::X, DVec3::X, 0.0, 0.5);
        let b0 = contact(-DVec3::X, -DVec3::X, 0.0, 0.5);
        assert_eq!(epsilon_soft(&a0, &b0, DVec3::ZERO, l), 0.0);
        assert!(epsilon_upper_bound(&a0, &b0, DVec3::ZERO, l) < 1e-8);
        // p = q, opposite normals (a sliver): pushing along 0 is no grasp.
        let p = contact(DVec3::ZERO, DVec3::Z, 0.5, 0.3);
        let q = contact(DVec3::ZERO, -DVec3::Z, 0.5, 0.3);
        assert_eq!(epsilon_soft(&p, &q, DVec3::ZERO, l), 0.0);
        assert_eq!(epsilon_soft(&p, &q, DVec3::new(1.0, 0.0, 0.0), l), 0.0);
        // Bad lengths.
        let a = contact(DVec3::X, DVec3::X, 0.5, 0.5);
        let b = contact(-DVec3::X, -DVec3::X, 0.5, 0.5);
        for bad in [0.0, -1.0, f64::NAN, f64::INFINITY] {
            assert_eq!(epsilon_soft(&a, &b, DVec3::ZERO, bad), 0.0);
        }
        // Non-finite input.
        let nan = contact(DVec3::NAN, DVec3::X, 0.5, 0.5);
        assert_eq!(epsilon_soft(&nan, &b, DVec3::ZERO, l), 0.0);
    }

    #[test]
    fn frames_fall_back_in_order() {
        let a = contact(DVec3::ZERO, DVec3::Z, 0.5, 0.1);
        // Axis off the normal: its projection.
        let b = contact(DVec3::new(2.0, 0.0, 3.0), -DVec3::Z, 0.5, 0.1);
        let (ta, tb) = tangent_frames(&a, &b, DVec3::ZERO);
        assert!(ta.abs_diff_eq(DVec3::X, 1e-15) && tb.abs_diff_eq(-DVec3::X, 1e-15));
        // Axis along the normal: the centroid's projection.
        let b = contact(DVec3::new(0.0, 0.0, 3.0), -DVec3::Z, 0.5, 0.1);
        let (ta, tb) = tangent_frames(&a, &b, DVec3::new(0.0, 1.0, 1.0));
        assert!(ta.abs_diff_eq(DVec3::Y, 1e-15) && tb.abs_diff_eq(DVec3::Y, 1e-15));
        // Centroid on the axis too: the other normal's projection.
        let bt = contact(b.point, DVec3::new(0.6, 0.0, -0.8), 0.5, 0.1);
        let (ta, tb) = tangent_frames(&a, &bt, DVec3::new(0.0, 0.0, 1.0));
        assert!(ta.abs_diff_eq(DVec3::X, 1e-15), "{ta}");
        assert!(
            (tb.dot(bt.normal)).abs() < 1e-15 && tb.y.abs() < 1e-15,
            "{tb}"
        );
        // Everything on one line: a common frame.
        let (ta, tb) = tangent_frames(&a, &b, DVec3::new(0.0, 0.0, 1.0));
        assert_eq!(ta, tb);
        assert!(ta.dot(DVec3::Z).abs() < 1e-15);
    }

    #[test]
    fn mu_required_and_axis_offset_closed_forms() {
        let p = DVec3::ZERO;
        let q = DVec3::new(1.0, 0.0, 2.0);
        let down = -DVec3::Z; // outward at p: pushing up goes in
        let up = DVec3::Z;
        assert!((mu_required(GraspKind::Squeeze, p, down, q, up).unwrap() - 0.5).abs() < 1e-15);
        assert_eq!(mu_required(GraspKind::Expand, p, down, q, up), None);
        assert_eq!(mu_required(GraspKind::Squeeze, p, down, p, up), None);
        let d = axis_offset(p, q, DVec3::new(0.0, 1.0, 0.0));
        assert!((d - 1.0).abs() < 1e-15);
        let d = axis_offset(p, q, DVec3::new(2.0, 0.0, -1.0));
        assert!((d - 5f64.sqrt()).abs() < 1e-15);
        assert_eq!(axis_offset(p, p, DVec3::new(3.0, 4.0, 0.0)), 5.0);
        let a = contact(p, down, 0.7, 0.2);
        let b = contact(q, up, 0.7, 0.2);
        let g = grasp_quality(GraspKind::Squeeze, &a, &b, DVec3::new(0.0, 1.0, 0.0), 2.0);
        assert_eq!(g.aperture, 5f64.sqrt());
        assert_eq!(
            g.mu_required,
            mu_required(GraspKind::Squeeze, p, down, q, up)
        );
        assert_eq!(g.axis_offset, 1.0);
        assert_eq!(
            g.epsilon,
            epsilon_soft(&a, &b, DVec3::new(0.0, 1.0, 0.0), 2.0)
        );
        // 0.7·cos(π/4) ≈ 0.495 < 0.5 = mu_required, yet ε > 0: t₁ follows the axis, so a pyramid
        // edge lies in the axis's tangential direction and the pyramid is exact there.
        assert!(g.epsilon > 0.0);
    }

    #[test]
    fn torsion_carries_slightly_beyond_the_cones() {
        // Off the coplanar case, coupled torsion about two non-parallel normals balances the
        // moment of a slightly off-axis force: ε > 0 at μ just below mu_required. The LP
        // confirms the origin is interior; the Theorem 3 check says "not force-closure".
        let mut rng = Rng(0x0bad_5eed_1234_4321);
        let mut found = 0;
        for _ in 0..300 {
            let (mut a, mut b, o, l) = random_pair(&mut rng, (0.0, 1.5));
            let m = [GraspKind::Squeeze, GraspKind::Expand].map(|k| {
                let m = mu_required(k, a.point, a.normal, b.point, b.normal);
                (m.unwrap_or(f64::INFINITY), k)
            });
            let (m, kind) = if m[0].0 < m[1].0 { m[0] } else { m[1] };
            (a.friction, b.friction) = (0.999 * m, 0.999 * m);
            let eps = epsilon_soft(&a, &b, o, l);
            if eps > 1e-6 {
                found += 1;
                assert!(!crate::spatial::is_force_closure(
                    kind, a.point, a.normal, a.friction, b.point, b.normal, b.friction
                ));
                check_against_lp(&a, &b, o, l, &mut rng);
                assert!(interior_margin(&soft_wrenches(&a, &b, o, l)) > 1e-9);
            }
        }
        assert!(found >= 3, "{found}");
    }

    /// Prints the time per call; asserts only on the results.
    #[test]
    fn structured_enumeration_matches_all_subsets() {
        // Generic pairs (closing or not), and the symmetric configurations where facets contain
        // the torsion directions: normals along the axis, the centroid on it, and one contact
        // without torsion.
        let mut rng = Rng(0x0dd0_5eed_1234_5678);
        let mut checked = 0;
        for case in 0..600 {
            let (mut a, mut b, mut o, l) = random_pair(&mut rng, (0.0, 1.3));
            match case % 4 {
                1 => {
                    let axis = (b.point - a.point).normalize();
                    a.normal = axis;
                    b.normal = -axis;
                    o = a.point.lerp(b.point, rng.range(0.2, 0.8));
                }
                2 => a.torsion = 0.0,
                3 => {
                    a.torsion = 0.0;
                    b.torsion = 0.0;
                }
                _ => {}
            }
            let w = soft_wrenches(&a, &b, o, l);
            let fast = nearest_facet(&w, torsion_directions(&a, &b, l));
            assert_same_facet(&w, fast, &format!("case {case}"));
            checked += usize::from(fast.is_some());
        }
        assert!(checked > 200, "{checked}");
    }

    #[test]
    fn facet_type_hints_bound_epsilon_from_above() {
        // Hints from earlier pairs never undercut ε (exactly), and a pair's own type gives ε.
        let mut rng = Rng(0x05ee_d0ff_4ce7);
        let mut hints: Vec<FacetType> = Vec::new();
        let mut tight = 0;
        for case in 0..300 {
            let (a, b, o, l) = random_pair(&mut rng, (0.0, 0.9));
            let eps = epsilon_soft(&a, &b, o, l);
            let bound = epsilon_hint_bound(&a, &b, o, l, hints.iter().copied());
            assert!(
                bound >= eps,
                "case {case}: hint bound {bound} below ε {eps}"
            );
            tight += usize::from(bound == eps && eps > 0.0);
            let (again, ty) = epsilon_soft_with_type(&a, &b, o, l);
            assert_eq!(again, eps);
            if let Some(ty) = ty {
                assert_eq!(epsilon_hint_bound(&a, &b, o, l, [ty]), eps, "case {case}");
                hints.push(ty);
                if hints.len() > 8 {
                    hints.remove(0);
                }
            } else {
                assert_eq!(eps, 0.0);
            }
        }
        assert!(tight > 10, "{tight}");
    }
}
