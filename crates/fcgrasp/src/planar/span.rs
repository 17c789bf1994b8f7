//! Regions that span edges: an arc-length interval along one ring, which may contain vertices
//! (issue 11, `docs/DERIVATION.md` §9).
//!
//! A [`Span`] runs along its ring in the normalised (material-left) direction, from `start` on
//! the planning edge `first` to `end` on the planning edge `last`, covering every planning edge
//! between them. A contact exactly at a vertex inside the span must be force-closure with the
//! cones of *both* edges that meet there; a contact at an end uses the cone of its end edge only.
//!
//! # The certificate
//!
//! [`verify_spans`] decides whether two spans are independent regions of contact of a kind.
//! Parametrise the spans by arc length s and t. In one *cell* (an edge i of the first span and
//! an edge j of the second) the pairs (s, t) whose difference lies in the closed cones
//! C_i ∩ −C_j form a convex set, because the cone inequalities are linear in (s, t). So the piece
//! of the rectangle [s₀, s₁] × [t₀, t₁] in that cell holds in the closed cones iff its four
//! corners do. The corners of all pieces are the pairs of *span points* (both ends and the
//! interior vertices), each judged by the cones of the edges incident to it within its span.
//!
//! Strictness in the open rectangle follows from convexity as well. Within a cell the margin of
//! cone i is the minimum of two affine functions of (s, t) whose s-coefficients are ±1 (times
//! the scale), so it cannot vanish on an open set; a concave function that is ≥ 0 on a convex
//! set and vanishes at an interior point vanishes everywhere, so it is > 0 inside. The same holds
//! on the segments s = (vertex) of the open rectangle for the cone of the partner's edge; only
//! the cone *at the vertex* can have slope 0 there (the partner's edge lying along that cone's
//! boundary ray), so it is checked strictly at the middle of every piece of the partner span.
//! Frictionless edges have cones without interior and cannot belong to a span of positive length.

use glam::DVec2;

use crate::model::GraspKind;
use crate::planar::verify::{closed_with_rounding, max_abs, rounding_slack};
use crate::planar::{Edge, Polygon, VerificationFailure, BOUNDARY_REL_TOL};

/// A contact region along one ring: from `start` (distance from the tail of planning edge
/// `first`) to `end` (distance from the tail of planning edge `last`), in the ring's normalised
/// direction, over every planning edge from `first` to `last` (cyclically within the ring).
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct Span {
    /// Planning edge of the start.
    pub first: usize,
    /// Distance of the start from the tail of `first`.
    pub start: f64,
    /// Planning edge of the end (equal to `first` for a region on one edge).
    pub last: usize,
    /// Distance of the end from the tail of `last`.
    pub end: f64,
}

/// The planning edges of ring `ring`: a contiguous block of [`Polygon::edges`], in ring order.
pub fn ring_edges(polygon: &Polygon, ring: usize) -> std::ops::Range<usize> {
    let edges = polygon.edges();
    let lo = edges.partition_point(|e| e.ring < ring);
    let hi = edges.partition_point(|e| e.ring <= ring);
    lo..hi
}

/// A point of a span with the edges incident to it within the span (one or two).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SpanPoint {
    pub at: DVec2,
    /// Edges whose cones judge a contact here: `[e, e]` at an end or inside an edge, the edge
    /// before and the edge after at an interior vertex.
    pub edges: [usize; 2],
}

impl Span {
    /// A span on one edge, from `a` to `b` (distances from the tail).
    pub fn on_edge(edge: usize, a: f64, b: f64) -> Span {
        Span {
            first: edge,
            start: a,
            last: edge,
            end: b,
        }
    }

    /// The planning edges the span covers, in ring order; empty when `first` and `last` are not
    /// edges of one ring.
    pub fn edges(&self, polygon: &Polygon) -> Vec<usize> {
        let all = polygon.edges();
        let (Some(f), Some(l)) = (all.get(self.first), all.get(self.last)) else {
            return Vec::new();
        };
        if f.ring != l.ring {
            return Vec::new();
        }
        let range = ring_edges(polygon, f.ring);
        let m = range.len();
        let steps = (self.last + m - self.first) % m;
        (0..=steps)
            .map(|k| range.start + (self.first - range.start + k) % m)
            .collect()
    }

    /// The ring of the span.
    pub fn ring(&self, polygon: &Polygon) -> usize {
        polygon.edges()[self.first].ring
    }

    /// The span's points in order: the start, the interior vertices, the end; each with the
    /// edges incident to it within the span.
    pub fn points(&self, polygon: &Polygon) -> Vec<SpanPoint> {
        let all = polygon.edges();
        let edges = self.edges(polygon);
        let mut out = Vec::with_capacity(edges.len() + 1);
        out.push(SpanPoint {
            at: all[self.first].at(self.start),
            edges: [self.first; 2],
        });
        for w in edges.windows(2) {
            out.push(SpanPoint {
                at: all[w[1]].tail,
                edges: [w[0], w[1]],
            });
        }
        out.push(SpanPoint {
            at: all[self.last].at(self.end),
            edges: [self.last; 2],
        });
        out
    }

    /// The polyline along the boundary from start to end, interior vertices included.
    pub fn path(&self, polygon: &Polygon) -> Vec<DVec2> {
        self.points(polygon).iter().map(|p| p.at).collect()
    }

    /// Length along the perimeter.
    pub fn length(&self, polygon: &Polygon) -> f64 {
        let all = polygon.edges();
        if self.first == self.last {
            return self.end - self.start;
        }
        let inner: f64 = self.edges(polygon)[1..]
            .iter()
            .take_while(|&&e| e != self.last)
            .map(|&e| all[e].length)
            .sum();
        (all[self.first].length - self.start) + inner + self.end
    }

    /// The point halfway along the perimeter, with its edge and its distance from that edge's
    /// tail.
    pub fn middle(&self, polygon: &Polygon) -> (usize, f64, DVec2) {
        let all = polygon.edges();
        let mut left = 0.5 * self.length(polygon);
        let mut from = self.start;
        for e in self.edges(polygon) {
            let to = if e == self.last {
                self.end
            } else {
                all[e].length
            };
            if left <= to - from || e == self.last {
                let t = (from + left).min(to);
                return (e, t, all[e].at(t));
            }
            left -= to - from;
            from = 0.0;
        }
        unreachable!("a span covers at least one edge")
    }

    /// The smallest friction coefficient over the span's edges.
    pub fn friction(&self, polygon: &Polygon) -> f64 {
        self.edges(polygon)
            .iter()
            .map(|&e| polygon.edges()[e].friction)
            .fold(f64::INFINITY, f64::min)
    }
}

/// Whether the span is well formed on `polygon`: both edges of one ring, the ends on their edges
/// (within `tol`), in order on a single edge, no edge covered twice, and no frictionless edge in
/// a span of positive length.
fn well_formed(polygon: &Polygon, span: &Span, tol: f64) -> bool {
    let all = polygon.edges();
    let edges = span.edges(polygon);
    let on = |e: &Edge, t: f64| t >= -tol && t <= e.length + tol;
    !edges.is_empty()
        && on(&all[span.first], span.start)
        && on(&all[span.last], span.end)
        && (span.first != span.last || span.start <= span.end + tol)
        && (span.length(polygon) <= tol || edges.iter().all(|&e| all[e].friction > 0.0))
}

/// Exact check that `spans` are independent regions of contact of `kind` on `polygon`
/// (module docs): every pair of span points in the closed cones of their incident edges (with the
/// verifier's slack), and strictly inside where the open rectangle needs it.
pub fn verify_spans(
    polygon: &Polygon,
    kind: GraspKind,
    spans: [&Span; 2],
) -> Result<(), VerificationFailure> {
    let all = polygon.edges();
    let points = spans.map(|s| s.points(polygon));
    let mut magnitude = 0.0f64;
    for (c, span) in spans.iter().enumerate() {
        let edges = span.edges(polygon);
        let ends: Vec<DVec2> = edges
            .iter()
            .flat_map(|&e| [all[e].tail, all[e].head])
            .collect();
        let tol = 1e-9 * polygon.scale() + rounding_slack(max_abs(&ends));
        if !well_formed(polygon, span, tol) {
            return Err(VerificationFailure::OffEdge { contact: c });
        }
        magnitude = magnitude.max(max_abs(&ends));
    }
    let cone = |e: usize| all[e].cone();
    // Closed: every pair of span points, every pair of incident cones.
    for (i, x) in points[0].iter().enumerate() {
        for (j, y) in points[1].iter().enumerate() {
            let w = kind.push_direction(x.at, y.at);
            for ex in x.edges {
                for ey in y.edges {
                    let cones = [&cone(ex), &cone(ey)];
                    if !closed_with_rounding(w, cones, BOUNDARY_REL_TOL, magnitude) {
                        return Err(VerificationFailure::NotForceClosure { i, j });
                    }
                }
            }
        }
    }
    // Strict: the middle pair, and every interior vertex against the middle of every piece of
    // the partner span (the cone at the vertex may have slope 0 along that piece).
    // Strict: the middle pair, and every interior vertex against the middle of every piece of
    // the partner span (the cone at the vertex may have slope 0 along that piece). `v` is the
    // push direction seen from `x`: it must lie strictly in x's cones, −v in the partner's.
    let strict = |x: &[usize; 2], v: DVec2, partner: usize| {
        x.iter().all(|&e| cone(e).contains_strictly(v)) && cone(partner).contains_strictly(-v)
    };
    let mids = spans.map(|s| s.middle(polygon));
    if !strict(
        &[mids[0].0; 2],
        kind.push_direction(mids[0].2, mids[1].2),
        mids[1].0,
    ) {
        return Err(VerificationFailure::NotForceClosure {
            i: usize::MAX,
            j: usize::MAX,
        });
    }
    for c in 0..2 {
        let (own, other) = (&points[c], &points[1 - c]);
        for (i, x) in own.iter().enumerate().take(own.len() - 1).skip(1) {
            for (j, piece) in other.windows(2).enumerate() {
                let y = piece[0].at.midpoint(piece[1].at);
                let v = match c {
                    0 => kind.push_direction(x.at, y),
                    _ => -kind.push_direction(y, x.at),
                };
                if !strict(&x.edges, v, piece[0].edges[1]) {
                    let (i, j) = if c == 0 { (i, j) } else { (j, i) };
                    return Err(VerificationFailure::NotForceClosure { i, j });
                }
            }
        }
    }
    Ok(())
}
