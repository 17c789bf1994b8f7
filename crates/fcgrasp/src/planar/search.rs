//! Object-level search: the best grasps over all edge pairs (paper, Sec. VI).

use std::cmp::Ordering;
use std::time::{Duration, Instant};

use rayon::prelude::*;

use crate::grasp::{ContactRegion, Grasp, GraspKind};
use crate::gripper::Gripper;
use crate::planar::aperture::trim_factor;
use crate::planar::edge_pair::{solve_edge_pair, PairSolution};
use crate::planar::quality::{grasp_quality, GraspQuality};
use crate::planar::reach::{check_reach, Reach};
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

/// The order in which grasps are ranked. Every order breaks ties by (smaller width, larger
/// width, edge indices, kind), and the top-K is exact under each, not a re-sort of another
/// order's top-K.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum Ranking {
    /// The paper's order: larger smaller-width first, then larger larger-width.
    #[default]
    Width,
    /// Larger Ferrari–Canny ε of the centre grasp first.
    Epsilon,
    /// Smaller friction coefficient required by the centre grasp first.
    MuRequired,
    /// Smaller distance from the centroid to the grasp axis first.
    AxisOffset,
}

/// Options of [`plan`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PlanOptions {
    /// How many grasps to return, best first.
    pub top_k: usize,
    pub kinds: KindFilter,
    pub method: SearchMethod,
    pub rank: Ranking,
    /// Aperture limits (regions are trimmed to them) and finger radius (for reachability).
    pub gripper: Gripper,
    /// Keep only grasps the fingers can reach.
    pub reachable_only: bool,
}

impl Default for PlanOptions {
    fn default() -> Self {
        PlanOptions {
            top_k: 10,
            kinds: KindFilter::All,
            method: SearchMethod::Pruned,
            rank: Ranking::Width,
            gripper: Gripper::default(),
            reachable_only: false,
        }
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
    /// Primary key of a non-width [`Ranking`], larger is better; 0 under [`Ranking::Width`].
    pub score: f64,
}

impl Candidate {
    /// Ranking: larger score first, then larger smaller-width, then larger larger-width, then
    /// lower edge indices, then squeeze before expand. A total order, so results do not depend on
    /// visiting order.
    pub fn rank_cmp(&self, other: &Candidate) -> Ordering {
        other
            .score
            .total_cmp(&self.score)
            .then(
                other
                    .solution
                    .min_width()
                    .total_cmp(&self.solution.min_width()),
            )
            .then(
                other
                    .solution
                    .max_width()
                    .total_cmp(&self.solution.max_width()),
            )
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
        TopK {
            k,
            items: Vec::with_capacity(k.min(1024) + 1),
        }
    }

    /// The K-th best smaller width so far, or −∞ while fewer than K are held.
    pub fn threshold(&self) -> f64 {
        if self.items.len() < self.k {
            f64::NEG_INFINITY
        } else {
            self.items
                .last()
                .map_or(f64::NEG_INFINITY, |c| c.solution.min_width())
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

    /// Whether `c` would enter the list.
    pub fn accepts(&self, c: &Candidate) -> bool {
        self.k > 0
            && self
                .kth()
                .is_none_or(|worst| c.rank_cmp(worst) == Ordering::Less)
    }

    pub fn push(&mut self, c: Candidate) {
        if !self.accepts(&c) {
            return;
        }
        if self.items.len() == self.k {
            self.items.pop();
        }
        let at = self
            .items
            .partition_point(|x| x.rank_cmp(&c) == Ordering::Less);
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

/// What every pair evaluation needs.
pub(crate) struct SearchContext<'a> {
    pub polygon: &'a Polygon,
    pub kinds: KindFilter,
    pub min_width: f64,
    pub rank: Ranking,
    pub gripper: Gripper,
    pub reachable_only: bool,
}

/// Plans the best force-closure grasps of `polygon`.
///
/// Every grasp is re-checked by [`verify_grasp`] before it is returned, and carries its quality
/// measures and reachability verdict.
pub fn plan(polygon: &Polygon, options: &PlanOptions) -> Plan {
    let start = Instant::now();
    let n = polygon.edges().len();
    let ctx = SearchContext {
        polygon,
        kinds: options.kinds,
        min_width: MIN_WIDTH_REL * polygon.scale(),
        rank: options.rank,
        gripper: options.gripper,
        reachable_only: options.reachable_only,
    };
    let (top, evaluated) = match options.method {
        SearchMethod::Exhaustive => exhaustive(&ctx, options.top_k),
        SearchMethod::Pruned => crate::planar::pruned::search(&ctx, options.top_k),
    };
    let checked: Vec<(Grasp, bool)> = top
        .into_par_iter()
        .map(|c| {
            let g = to_grasp(&ctx, &c, true);
            let ok = verify_grasp(polygon, &g).is_ok();
            (g, ok)
        })
        .collect();
    let rejected = checked.iter().filter(|(_, ok)| !ok).count();
    let grasps = checked
        .into_iter()
        .filter_map(|(g, ok)| ok.then_some(g))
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

/// Solves one pair (i < j), applies the kind filter, the aperture trim, the ranking score and,
/// for candidates that would enter `top`, the reachability filter; then offers it to `top`.
#[inline]
pub(crate) fn evaluate(ctx: &SearchContext, i: usize, j: usize, top: &mut TopK) {
    let edges = ctx.polygon.edges();
    let Some(mut solution) = solve_edge_pair(&edges[i], &edges[j], ctx.min_width) else {
        return;
    };
    if !ctx.kinds.admits(solution.kind) {
        return;
    }
    if ctx.gripper.limits_aperture() {
        let seg = |e: usize, (a, b): (f64, f64)| (edges[e].at(a), edges[e].at(b));
        let Some(lambda) = trim_factor(
            seg(i, solution.intervals[0]),
            seg(j, solution.intervals[1]),
            ctx.gripper.min_aperture,
            ctx.gripper.max_aperture,
        ) else {
            return;
        };
        if lambda < 1.0 {
            solution.intervals = solution.intervals.map(|(a, b)| {
                let (c, h) = (0.5 * (a + b), 0.5 * (b - a));
                (c - lambda * h, c + lambda * h)
            });
            if solution.min_width() <= ctx.min_width {
                return;
            }
        }
    }
    let mut candidate = Candidate {
        i,
        j,
        solution,
        score: 0.0,
    };
    if ctx.rank != Ranking::Width {
        let q = centre_quality(ctx, &candidate);
        candidate.score = match ctx.rank {
            Ranking::Width => 0.0,
            Ranking::Epsilon => q.epsilon,
            Ranking::MuRequired => -q.mu_required,
            Ranking::AxisOffset => -q.axis_offset,
        };
    }
    if !top.accepts(&candidate) {
        return;
    }
    if ctx.reachable_only
        && !check_reach(ctx.polygon, &ctx.gripper, &to_grasp(ctx, &candidate, false)).is_reachable()
    {
        return;
    }
    top.push(candidate);
}

fn centre_quality(ctx: &SearchContext, c: &Candidate) -> GraspQuality {
    let edges = ctx.polygon.edges();
    let mid = |(a, b): (f64, f64)| 0.5 * (a + b);
    let (ei, ej) = (&edges[c.i], &edges[c.j]);
    grasp_quality(
        c.solution.kind,
        ei.at(mid(c.solution.intervals[0])),
        ei,
        ej.at(mid(c.solution.intervals[1])),
        ej,
        ctx.polygon.centroid(),
        ctx.polygon.max_radius(),
    )
}

/// Every pair i < j, in parallel over i; the result is independent of the thread count because
/// the ranking is a total order.
fn exhaustive(ctx: &SearchContext, k: usize) -> (Vec<Candidate>, u64) {
    let n = ctx.polygon.edges().len();
    let top = (0..n)
        .into_par_iter()
        .fold(
            || TopK::new(k),
            |mut top, i| {
                for j in i + 1..n {
                    evaluate(ctx, i, j, &mut top);
                }
                top
            },
        )
        .reduce(|| TopK::new(k), TopK::merge);
    let pairs = (n as u64) * (n as u64).saturating_sub(1) / 2;
    (top.into_sorted(), pairs)
}

/// Turns a solved pair into world-space contact regions in the input's terms, with quality
/// measures and (when `with_reach`) the reachability verdict.
pub(crate) fn to_grasp(ctx: &SearchContext, c: &Candidate, with_reach: bool) -> Grasp {
    let polygon = ctx.polygon;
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
    let mut grasp = Grasp {
        kind: c.solution.kind,
        contacts: [
            region(c.i, c.solution.intervals[0]),
            region(c.j, c.solution.intervals[1]),
        ],
        unique: c.solution.unique,
        quality: centre_quality(ctx, c),
        reach: Reach::Reachable,
    };
    if with_reach {
        grasp.reach = check_reach(polygon, &ctx.gripper, &grasp);
    }
    grasp
}
