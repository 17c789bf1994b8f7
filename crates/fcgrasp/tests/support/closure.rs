//! Independent force-closure check of contact pairs and region pairs (test code; does not use
//! `fcgrasp::planar::verify_grasp` or `fcgrasp::planar::FrictionCone`).
//!
//! Two hard fingers with Coulomb friction at **p** (edge i) and **q** (edge j) are force-closure
//! iff the segment **pq** lies strictly inside both friction cones: for a squeeze
//! **w** = **q** − **p** satisfies μ_i (**n**_i·**w**) − |**u**_i·**w**| > 0 and the same for −**w**
//! on edge j; for an expand the signs of **w** are swapped.

use fcgrasp::planar::{Edge, Grasp};
use fcgrasp::{DVec2, GraspKind};

fn unit(e: &Edge) -> (DVec2, DVec2) {
    let u = (e.head - e.tail) / (e.head - e.tail).length();
    (u, DVec2::new(-u.y, u.x))
}

/// μ (**n**·**v**) − |**u**·**v**|, and **n**·**v**.
fn cone_margin(e: &Edge, v: DVec2) -> (f64, f64) {
    let (u, n) = unit(e);
    (e.friction * n.dot(v) - u.dot(v).abs(), n.dot(v))
}

fn direction(kind: GraspKind, p: DVec2, q: DVec2) -> DVec2 {
    match kind {
        GraspKind::Squeeze => q - p,
        GraspKind::Expand => p - q,
    }
}

/// Strict force closure of contacts **p** on `ei` and **q** on `ej`.
pub fn strictly_force_closure(kind: GraspKind, ei: &Edge, p: DVec2, ej: &Edge, q: DVec2) -> bool {
    let w = direction(kind, p, q);
    let (mi, ni) = cone_margin(ei, w);
    let (mj, nj) = cone_margin(ej, -w);
    w.length() > 0.0 && mi > 0.0 && mj > 0.0 && ni > 0.0 && nj > 0.0
}

/// Force closure in the closed cones, with slack `rel`·|**w**| plus the rounding of the
/// coordinates themselves (64 ε·max(|**p**|, |**q**|, |tails|)): end points computed in floating
/// point sit on the cone boundary only up to the spacing of f64 at their magnitude, which matters
/// when |**w**| is tiny (thin walls, narrow slots) or the object is far from the origin; plus
/// `abs`.
pub fn closed_force_closure(
    kind: GraspKind,
    ei: &Edge,
    p: DVec2,
    ej: &Edge,
    q: DVec2,
    rel: f64,
    abs: f64,
) -> bool {
    let w = direction(kind, p, q);
    let magnitude = [p, q, ei.tail, ej.tail]
        .iter()
        .map(|x| x.abs().max_element())
        .fold(0.0, f64::max);
    let slack = rel * w.length() + 64.0 * f64::EPSILON * magnitude + abs;
    let (mi, ni) = cone_margin(ei, w);
    let (mj, nj) = cone_margin(ej, -w);
    w.length() > 0.0 && mi >= -slack && mj >= -slack && ni >= -slack && nj >= -slack
}

/// Distance of **x** from the segment of `e`.
pub fn distance_to_edge(e: &Edge, x: DVec2) -> f64 {
    let d = e.head - e.tail;
    let t = ((x - e.tail).dot(d) / d.length_squared()).clamp(0.0, 1.0);
    (e.tail + t * d - x).length()
}

/// Checks that the regions [p0, p1] ⊂ `ei` and [q0, q1] ⊂ `ej` are independent regions of contact:
/// end points on their edges (within `tol`), end-point pairs force-closure in the closed cones
/// (relative slack 1e-9), and every pair of sample points with at least one interior sample
/// strictly force-closure. Returns a description of the first failure.
pub fn check_regions(
    kind: GraspKind,
    ei: &Edge,
    p: (DVec2, DVec2),
    ej: &Edge,
    q: (DVec2, DVec2),
    tol: f64,
) -> Result<(), String> {
    check_regions_with(kind, ei, p, ej, q, tol, 0.0)
}

/// [`check_regions`] for the two regions of grasp `g` on their planning edges `edges`; a
/// reported grasp also has a positive ε and a finite required friction.
pub fn check_grasp(g: &Grasp, edges: &[Edge], tol: f64) -> Result<(), String> {
    let q = &g.quality;
    if !(q.epsilon > 0.0 && q.mu_required.is_some()) {
        return Err(format!("force-closure grasp with quality {q:?}"));
    }
    let [c0, c1] = &g.contacts;
    check_regions(
        g.kind,
        &edges[c0.edge],
        (c0.start, c0.end),
        &edges[c1.edge],
        (c1.start, c1.end),
        tol,
    )
}

/// [`check_regions_with`] for regions given as intervals along `ei` and `ej` (from each tail).
pub fn check_intervals(
    kind: GraspKind,
    ei: &Edge,
    ej: &Edge,
    [(a0, a1), (b0, b1)]: [(f64, f64); 2],
    tol: f64,
    boundary_abs: f64,
) -> Result<(), String> {
    let (p, q) = ((ei.at(a0), ei.at(a1)), (ej.at(b0), ej.at(b1)));
    check_regions_with(kind, ei, p, ej, q, tol, boundary_abs)
}

/// [`check_regions`] with an extra absolute slack `boundary_abs` for the closed end-point checks
/// (for region pairs computed by a solver with an absolute feasibility tolerance).
pub fn check_regions_with(
    kind: GraspKind,
    ei: &Edge,
    (p0, p1): (DVec2, DVec2),
    ej: &Edge,
    (q0, q1): (DVec2, DVec2),
    tol: f64,
    boundary_abs: f64,
) -> Result<(), String> {
    for (k, (e, x)) in [(ei, p0), (ei, p1), (ej, q0), (ej, q1)]
        .into_iter()
        .enumerate()
    {
        let d = distance_to_edge(e, x);
        if d > tol {
            return Err(format!("end point {k} ({x:?}) is {d:e} off its edge"));
        }
    }
    const FRACTIONS: [f64; 7] = [0.0, 0.01, 0.25, 0.5, 0.75, 0.99, 1.0];
    let is_end = |f: f64| f == 0.0 || f == 1.0;
    for &fp in &FRACTIONS {
        for &fq in &FRACTIONS {
            let p = p0.lerp(p1, fp);
            let q = q0.lerp(q1, fq);
            let ok = if is_end(fp) && is_end(fq) {
                closed_force_closure(kind, ei, p, ej, q, 1e-9, boundary_abs)
            } else {
                strictly_force_closure(kind, ei, p, ej, q)
            };
            if !ok {
                let w = direction(kind, p, q);
                return Err(format!(
                    "{kind} not force-closure at fractions ({fp}, {fq}): p = {p:?}, q = {q:?}, \
                     margins {:?} / {:?}",
                    cone_margin(ei, w),
                    cone_margin(ej, -w)
                ));
            }
        }
    }
    Ok(())
}
