//! Object-level search: the best grasps over all edge pairs (paper, Sec. VI).

use std::cmp::Ordering;
use std::time::{Duration, Instant};

use rayon::prelude::*;

use crate::grasp::{ContactRegion, Grasp, GraspKind};
use crate::planar::edge_pair::{solve_edge_pair, PairSolution};
use crate::polygon::Polygon;
use crate::verify::verify_grasp;

/// Regions narrower than this fraction of the object's scale are not reported: such a grasp
/// exists only in exact arithmetic (e.g. at a single vertex).
pub const MIN_WIDTH_REL: f64 = 1e-10;

/// Which grasp kinds to report.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum KindFilter {
    #[default]
    All,
    Squeeze,
    Expand,
}

impl KindFilter {
    /// Whether grasps of `kind` pass the filter.
    pub fn admits(self, kind: GraspKind) -> bool {
        match self {
            KindFilter::All => true,
            KindFilter::Squeeze => kind == GraspKind::Squeeze,
            KindFilter::Expand => kind == GraspKind::Expand,
        }
    }
}

/// How edge pairs are enumerated. Both return the same ranked grasps.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum SearchMethod {
    /// Exact branch and bound over edge pairs.
    #[default]
    Pruned,
    /// Every edge pair (the reference).
    Exhaustive,
}

/// Options of [`plan`].
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct PlanOptions {
    /// How many grasps to return, best first.
    pub top_k: usize,
    pub kinds: KindFilter,
    pub method: SearchMethod,
}

impl Default for PlanOptions {
    fn default() -> Self {
        PlanOptions { top_k: 10, kinds: KindFilter::All, method: SearchMethod::Pruned }
    }
}

/// Counters of one search.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct SearchStats {
    /// Planning edges (after merging collinear runs).
    pub edges: usize,
    /// Unordered pairs of planning edges: n(n − 1)/2.
    pub edge_pairs: u64,
    /// Pairs on which the closed form was evaluated.
    pub pairs_evaluated: u64,
    /// Grasps dropped because the independent check rejected them (a bug if ever non-zero).
    pub rejected_by_verification: usize,
    /// Wall-clock time of the search.
    pub elapsed: Duration,
}

/// The result of [`plan`].
#[derive(Clone, Debug, PartialEq)]
pub struct Plan {
    /// Best first, at most `top_k`.
    pub grasps: Vec<Grasp>,
    pub stats: SearchStats,
}

/// A solved edge pair, with the edge indices that break ties.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Candidate {
    pub i: usize,
    pub j: usize,
    pub solution: PairSolution,
}

impl Candidate {
    /// Ranking: larger smaller-width first, then larger larger-width, then lower edge indices,
    /// then squeeze before expand. A total order, so results do not depend on visiting order.
    pub fn rank_cmp(&self, other: &Candidate) -> Ordering {
        other
            .solution
            .min_width()
            .total_cmp(&self.solution.min_width())
            .then(other.solution.max_width().total_cmp(&self.solution.max_width()))
            .then(self.i.cmp(&other.i))
            .then(self.j.cmp(&other.j))
            .then(self.solution.kind.cmp(&other.solution.kind))
    }
}

/// The best `k` candidates seen so far, kept sorted best first.
#[derive(Clone, Debug)]
pub(crate) struct TopK {
    k: usize,
    items: Vec<Candidate>,
}

impl TopK {
    pub fn new(k: usize) -> TopK {
        TopK { k, items: Vec::with_capacity(k.min(1024) + 1) }
    }

    /// The K-th best smaller width so far, or −∞ while fewer than K are held.
    pub fn threshold(&self) -> f64 {
        if self.items.len() < self.k {
            f64::NEG_INFINITY
        } else {
            self.items.last().map_or(f64::NEG_INFINITY, |c| c.solution.min_width())
        }
    }

    /// The K-th best candidate, once K are held.
    pub fn kth(&self) -> Option<&Candidate> {
        if self.items.len() < self.k {
            None
        } else {
            self.items.last()
        }
    }

    pub fn push(&mut self, c: Candidate) {
        if self.k == 0 {
            return;
        }
        if self.items.len() == self.k {
            let worst = self.items.last().expect("k > 0");
            if c.rank_cmp(worst) != Ordering::Less {
                return;
            }
            self.items.pop();
        }
        let at = self.items.partition_point(|x| x.rank_cmp(&c) == Ordering::Less);
        self.items.insert(at, c);
    }

    pub fn merge(mut self, other: TopK) -> TopK {
        for c in other.items {
            self.push(c);
        }
        self
    }

    pub fn into_sorted(self) -> Vec<Candidate> {
        self.items
    }
}

/// Plans the best force-closure grasps of `polygon`.
///
/// Every grasp is re-checked by [`verify_grasp`] before it is returned.
pub fn plan(polygon: &Polygon, options: &PlanOptions) -> Plan {
    let start = Instant::now();
    let n = polygon.edges().len();
    let min_width = MIN_WIDTH_REL * polygon.scale();
    // Ask for a few extra so that a (never expected) verification rejection cannot shorten the list.
    let want = options.top_k;
    let (top, evaluated) = match options.method {
        SearchMethod::Exhaustive => exhaustive(polygon, want, options.kinds, min_width),
        SearchMethod::Pruned => crate::planar::pruned::search(polygon, want, options.kinds, min_width),
    };
    let mut rejected = 0;
    let grasps = top
        .into_iter()
        .map(|c| to_grasp(polygon, &c))
        .filter(|g| {
            let ok = verify_grasp(polygon, g).is_ok();
            rejected += usize::from(!ok);
            ok
        })
        .collect();
    Plan {
        grasps,
        stats: SearchStats {
            edges: n,
            edge_pairs: (n as u64) * (n as u64).saturating_sub(1) / 2,
            pairs_evaluated: evaluated,
            rejected_by_verification: rejected,
            elapsed: start.elapsed(),
        },
    }
}

/// Solves one pair and offers it to `top` if it passes the kind filter.
#[inline]
pub(crate) fn evaluate(polygon: &Polygon, i: usize, j: usize, kinds: KindFilter, min_width: f64, top: &mut TopK) {
    let edges = polygon.edges();
    if let Some(solution) = solve_edge_pair(&edges[i], &edges[j], min_width) {
        if kinds.admits(solution.kind) {
            top.push(Candidate { i, j, solution });
        }
    }
}

/// Every pair i < j, in parallel over i; the result is independent of the thread count because
/// the ranking is a total order.
fn exhaustive(polygon: &Polygon, k: usize, kinds: KindFilter, min_width: f64) -> (Vec<Candidate>, u64) {
    let n = polygon.edges().len();
    let top = (0..n)
        .into_par_iter()
        .fold(
            || TopK::new(k),
            |mut top, i| {
                for j in i + 1..n {
                    evaluate(polygon, i, j, kinds, min_width, &mut top);
                }
                top
            },
        )
        .reduce(|| TopK::new(k), TopK::merge);
    let pairs = (n as u64) * (n as u64).saturating_sub(1) / 2;
    (top.into_sorted(), pairs)
}

/// Turns a solved pair into world-space contact regions in the input's terms.
pub(crate) fn to_grasp(polygon: &Polygon, c: &Candidate) -> Grasp {
    let edges = polygon.edges();
    let region = |edge_index: usize, (a, b): (f64, f64)| {
        let edge = &edges[edge_index];
        let reversed = polygon.rings()[edge.ring].was_reversed();
        // Input direction is the normalised one unless the ring was reversed.
        let (s, e) = if reversed { (b, a) } else { (a, b) };
        ContactRegion {
            ring: edge.ring,
            edge: edge_index,
            input_edge: polygon.input_edge_at(edge, s, reversed),
            start: edge.at(s),
            end: edge.at(e),
            friction: edge.friction,
        }
    };
    Grasp {
        kind: c.solution.kind,
        contacts: [region(c.i, c.solution.intervals[0]), region(c.j, c.solution.intervals[1])],
        unique: c.solution.unique,
    }
}
