//! Spanning regions in the tests' own terms (does not use `fcgrasp::planar::Span`'s geometry or
//! `verify_spans`): a region is an arc-length interval along one ring, walked here from the
//! planning edges' end points alone; a dense sampler of contact pairs judges region pairs.

use fcgrasp::planar::{Edge, Polygon};
use fcgrasp::{DVec2, GraspKind};

use super::closure::{closed_force_closure, strictly_force_closure};

/// A region: ring, first planning edge (index into `polygon.edges()`), distance from its tail,
/// number of further edges covered, distance of the end from the tail of the last edge.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Arc {
    pub first: usize,
    pub start: f64,
    pub more: usize,
    pub end: f64,
}

/// The planning edges of the ring of edge `e`, in ring order, and `e`'s position among them.
pub fn ring_of(polygon: &Polygon, e: usize) -> (Vec<Edge>, usize) {
    let ring = polygon.edges()[e].ring;
    let edges: Vec<Edge> = polygon
        .edges()
        .iter()
        .filter(|x| x.ring == ring)
        .copied()
        .collect();
    let pos = edges
        .iter()
        .position(|x| x.index == e)
        .expect("edge in its ring");
    (edges, pos)
}

impl Arc {
    /// The covered planning edges, in order.
    pub fn edges(&self, polygon: &Polygon) -> Vec<Edge> {
        let (ring, pos) = ring_of(polygon, self.first);
        (0..=self.more)
            .map(|k| ring[(pos + k) % ring.len()])
            .collect()
    }

    /// Length along the perimeter.
    pub fn length(&self, polygon: &Polygon) -> f64 {
        let edges = self.edges(polygon);
        if self.more == 0 {
            return self.end - self.start;
        }
        let inner: f64 = edges[1..self.more]
            .iter()
            .map(|e| (e.head - e.tail).length())
            .sum();
        ((edges[0].head - edges[0].tail).length() - self.start) + inner + self.end
    }

    /// Samples along the region, each with the edges judging it (two at an interior vertex)
    /// and whether it lies strictly inside the region: the ends, every interior vertex and
    /// `per_edge` evenly spaced points inside each covered piece.
    pub fn samples(&self, polygon: &Polygon, per_edge: usize) -> Vec<(DVec2, Vec<Edge>, bool)> {
        let edges = self.edges(polygon);
        let at = |e: &Edge, t: f64| e.tail + (e.head - e.tail) * (t / (e.head - e.tail).length());
        let mut out = Vec::new();
        for (k, e) in edges.iter().enumerate() {
            let d = (e.head - e.tail).length();
            let a = if k == 0 { self.start } else { 0.0 };
            let b = if k == self.more { self.end } else { d };
            if k == 0 {
                out.push((at(e, a), vec![*e], false));
            } else {
                out.push((e.tail, vec![edges[k - 1], *e], true));
            }
            for s in 1..=per_edge {
                let f = s as f64 / (per_edge + 1) as f64;
                out.push((at(e, a + f * (b - a)), vec![*e], true));
            }
        }
        let last = edges[self.more];
        out.push((at(&last, self.end), vec![last], false));
        out
    }
}

/// Every sampled pair of `arcs` in the closed cones (slack `rel`·|w| + `abs`), pairs of interior
/// samples strictly inside; the first failure, described.
pub fn dense_check(
    polygon: &Polygon,
    kind: GraspKind,
    arcs: [&Arc; 2],
    per_edge: usize,
    rel: f64,
    abs: f64,
) -> Result<(), String> {
    let [a, b] = arcs.map(|arc| arc.samples(polygon, per_edge));
    for (p, ep, inside_p) in &a {
        for (q, eq, inside_q) in &b {
            for ei in ep {
                for ej in eq {
                    let ok = if *inside_p && *inside_q {
                        strictly_force_closure(kind, ei, *p, ej, *q)
                    } else {
                        closed_force_closure(kind, ei, *p, ej, *q, rel, abs)
                    };
                    if !ok {
                        return Err(format!(
                            "{kind} fails at p = {p:?} (edge {}), q = {q:?} (edge {})",
                            ei.index, ej.index
                        ));
                    }
                }
            }
        }
    }
    Ok(())
}
