//! The exact optimum of spanning regions (issue 11): an LP per pair of edge runs, and a search
//! over runs (`docs/DERIVATION.md` §9).
//!
//! For a run of edges on each side (the region starts on the run's first edge and ends on its
//! last), the variables are the start α₀ and end α₁ on side A and β₀, β₁ on side B, each a
//! distance from its edge's tail. The certificate of [`verify_spans`] is linear in them: a pair
//! of two vertices is a constant, a pair of a variable end and a vertex bounds that variable, and
//! only the four end pairs couple two variables (16 rows). Stage 1 maximises z ≤ both perimeter
//! lengths; stage 2 the larger length at the smaller one. [`maximize`] solves it in the unit frame.
//!
//! Feasibility only shrinks when a run grows (a valid region on a longer run, cut at the old last
//! vertex, is valid on the shorter one), so for fixed first edges the feasible run lengths form a
//! staircase, which the search walks. A run can only include edges that pass Criterion 1 with
//! every edge of the partner run: a region's normals turn by at most about φ_a + φ_b.

use std::time::{Duration, Instant};

use glam::DVec2;
use rayon::prelude::*;

use crate::model::{resolve_min_width, GraspKind, RankKey, Ranked, TopK};
use crate::planar::simplex::maximize;
use crate::planar::span::ring_edges;
use crate::planar::{criterion_1, verify_spans, Edge, Polygon, Span};
use crate::{PlanOptions, MIN_WIDTH_REL};

/// A grasp on two spanning regions, the lower first edge first.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SpanGrasp {
    pub kind: GraspKind,
    pub spans: [Span; 2],
    /// Perimeter lengths of the two regions.
    pub widths: [f64; 2],
}

impl SpanGrasp {
    /// The smaller perimeter length.
    pub fn min_width(&self) -> f64 {
        self.widths[0].min(self.widths[1])
    }
    /// The larger perimeter length.
    pub fn max_width(&self) -> f64 {
        self.widths[0].max(self.widths[1])
    }
}

impl Ranked for SpanGrasp {
    fn rank_key(&self) -> RankKey {
        RankKey {
            score: 0.0,
            min_width: self.min_width(),
            max_width: self.max_width(),
            first: self.spans[0].first,
            second: self.spans[1].first,
            kind: self.kind,
        }
    }
}

/// Counters of [`plan_spans`].
#[derive(Clone, Copy, Debug, Default)]
pub struct SpanStats {
    /// Planning edges.
    pub edges: usize,
    /// LPs solved (one per run pair and kind tried).
    pub runs_evaluated: u64,
    /// Grasps the certificate rejected (a bug if ever non-zero).
    pub rejected_by_verification: usize,
    pub elapsed: Duration,
}

/// The result of [`plan_spans`]: the best spanning grasps under the width order.
#[derive(Clone, Debug)]
pub struct SpanPlan {
    pub grasps: Vec<SpanGrasp>,
    pub stats: SpanStats,
}

/// A run: the planning edges from `first`, `more` further ones along the ring.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Run {
    pub first: usize,
    pub more: usize,
}

/// Ring geometry of the runs.
struct Rings<'a> {
    edges: &'a [Edge],
    /// For each edge, the range of its ring's edges.
    ring: Vec<std::ops::Range<usize>>,
}

impl<'a> Rings<'a> {
    fn new(polygon: &'a Polygon) -> Rings<'a> {
        let ranges: Vec<_> = (0..polygon.rings().len())
            .map(|r| ring_edges(polygon, r))
            .collect();
        Rings {
            edges: polygon.edges(),
            ring: polygon
                .edges()
                .iter()
                .map(|e| ranges[e.ring].clone())
                .collect(),
        }
    }

    /// The edge `k` steps after `e` along its ring.
    fn step(&self, e: usize, k: usize) -> usize {
        let r = &self.ring[e];
        r.start + (e - r.start + k) % r.len()
    }

    fn run_edges(&self, run: Run) -> impl Iterator<Item = usize> + '_ {
        (0..=run.more).map(move |k| self.step(run.first, k))
    }
}

/// A region point in the LP: `base` + x[var]·`dir`, or fixed; with its judging edges.
struct LpPoint {
    base: DVec2,
    var: Option<(usize, DVec2)>,
    edges: [usize; 2],
}

/// The optimum of `kind` on `runs`, `None` when infeasible.
fn solve_runs(rings: &Rings, kind: GraspKind, runs: [Run; 2], scale: f64) -> Option<SpanGrasp> {
    let edges = rings.edges;
    let origin = edges[runs[0].first].tail;
    let local = |x: DVec2| (x - origin) / scale;
    // Variables 0, 1: start and end on side A; 2, 3 on side B; 4: z.
    let mut lo = [0.0f64; 4];
    let mut hi = [0.0f64; 4];
    let mut points: [Vec<LpPoint>; 2] = [Vec::new(), Vec::new()];
    let mut constant = [0.0f64; 2];
    for (s, &run) in runs.iter().enumerate() {
        let list: Vec<usize> = rings.run_edges(run).collect();
        let (first, last) = (list[0], list[run.more]);
        hi[2 * s] = edges[first].length / scale;
        hi[2 * s + 1] = edges[last].length / scale;
        points[s].push(LpPoint {
            base: local(edges[first].tail),
            var: Some((2 * s, edges[first].dir)),
            edges: [first; 2],
        });
        for w in list.windows(2) {
            points[s].push(LpPoint {
                base: local(edges[w[1]].tail),
                var: None,
                edges: [w[0], w[1]],
            });
        }
        points[s].push(LpPoint {
            base: local(edges[last].tail),
            var: Some((2 * s + 1, edges[last].dir)),
            edges: [last; 2],
        });
        constant[s] = list[..run.more]
            .iter()
            .map(|&e| edges[e].length / scale)
            .sum();
    }
    let sigma = match kind {
        GraspKind::Squeeze => 1.0,
        GraspKind::Expand => -1.0,
    };
    // Two-variable rows (a over the 4 variables, b).
    let mut rows: Vec<([f64; 4], f64)> = Vec::new();
    for x in &points[0] {
        for y in &points[1] {
            let judged = x.edges.iter().map(|&e| (e, sigma));
            let judged = judged.chain(y.edges.iter().map(|&e| (e, -sigma)));
            for (e, sign) in judged {
                let cone = edges[e].cone();
                let h = (1.0 + cone.mu * cone.mu).sqrt();
                for g in [
                    (cone.tangent - cone.mu * cone.axis) / h,
                    (-cone.tangent - cone.mu * cone.axis) / h,
                ] {
                    // sign·g·(y − x) ≤ 0.
                    let mut a = [0.0f64; 4];
                    if let Some((v, u)) = y.var {
                        a[v] += sign * g.dot(u);
                    }
                    if let Some((v, u)) = x.var {
                        a[v] -= sign * g.dot(u);
                    }
                    let b = -sign * g.dot(y.base - x.base);
                    let used: Vec<usize> = (0..4).filter(|&k| a[k] != 0.0).collect();
                    match used.as_slice() {
                        [] if b < -1e-12 => return None,
                        [] => {}
                        [k] if a[*k] > 0.0 => hi[*k] = hi[*k].min(b / a[*k]),
                        [k] => lo[*k] = lo[*k].max(b / a[*k]),
                        _ => rows.push((a, b)),
                    }
                }
            }
        }
    }
    if (0..4).any(|k| lo[k] > hi[k] + 1e-12) {
        return None;
    }
    let hi = std::array::from_fn::<f64, 4, _>(|k| hi[k].max(lo[k]));
    // Shifted variables x' = x − lo ≥ 0; widths Lₛ = constantₛ − x₂ₛ + x₂ₛ₊₁.
    let width_row = |s: usize| {
        let mut a = [0.0f64; 5];
        a[2 * s] = 1.0;
        a[2 * s + 1] = -1.0;
        a
    };
    let mut base: Vec<(Vec<f64>, f64)> = Vec::new();
    let push = |base: &mut Vec<(Vec<f64>, f64)>, a: [f64; 5], b: f64| {
        let shift: f64 = (0..4).map(|k| a[k] * lo[k]).sum();
        base.push((a.to_vec(), b - shift));
    };
    for (a, b) in &rows {
        push(&mut base, [a[0], a[1], a[2], a[3], 0.0], *b);
    }
    for k in 0..4 {
        let mut a = [0.0; 5];
        a[k] = 1.0;
        push(&mut base, a, hi[k]);
    }
    for (s, run) in runs.iter().enumerate() {
        if run.more == 0 {
            push(&mut base, width_row(s), 0.0);
        }
    }
    // Stage 1: z ≤ Lₛ ⇔ z + x₂ₛ − x₂ₛ₊₁ ≤ constantₛ.
    let mut stage1 = base.clone();
    for (s, &c) in constant.iter().enumerate() {
        let mut a = width_row(s);
        a[4] = 1.0;
        push(&mut stage1, a, c);
    }
    let x = maximize(&[0.0, 0.0, 0.0, 0.0, 1.0], &stage1)?;
    let z = x[4].max(0.0);
    let width =
        |x: &[f64], s: usize| constant[s] - (x[2 * s] + lo[2 * s]) + (x[2 * s + 1] + lo[2 * s + 1]);
    // Stage 2: both lengths ≥ z (less a rounding margin), each maximised in turn.
    let mut best: Option<(f64, Vec<f64>)> = None;
    for side in 0..2 {
        let mut stage2 = base.clone();
        for (s, &c) in constant.iter().enumerate() {
            push(&mut stage2, width_row(s), c - z * (1.0 - 1e-12));
        }
        let mut c = [0.0f64; 5];
        c[2 * side] = -1.0;
        c[2 * side + 1] = 1.0;
        if let Some(x) = maximize(&c, &stage2) {
            let w = width(&x, side);
            if best.as_ref().is_none_or(|(bw, _)| w > *bw) {
                best = Some((w, x));
            }
        }
    }
    let x = best.map_or(x, |(_, x)| x);
    let value = |k: usize| ((x[k] + lo[k]).clamp(lo[k], hi[k])) * scale;
    let spans = [0, 1].map(|s| {
        let last = rings.step(runs[s].first, runs[s].more);
        Span {
            first: runs[s].first,
            start: value(2 * s),
            last,
            end: value(2 * s + 1),
        }
    });
    let widths = [0, 1].map(|s| width(&x, s) * scale);
    Some(SpanGrasp {
        kind,
        spans,
        widths,
    })
}

/// The optimum of `kind` on one pair of runs (regions starting on `runs[s].first` and ending on
/// the edge `runs[s].more` steps further along its ring), `None` when no closed force-closure
/// pair of regions exists there. The regions are not verified.
pub fn solve_span_runs(polygon: &Polygon, kind: GraspKind, runs: [Run; 2]) -> Option<SpanGrasp> {
    solve_runs(&Rings::new(polygon), kind, runs, polygon.scale())
}

/// Whether edge `e` may join a run whose partner covers `partner`: friction, Criterion 1 against
/// every partner edge, and not covered by the partner.
fn may_join(rings: &Rings, e: usize, partner: Run) -> bool {
    let edges = rings.edges;
    edges[e].friction > 0.0
        && rings
            .run_edges(partner)
            .all(|p| p != e && criterion_1(&edges[e], &edges[p]))
}

/// Whether `g` beats `x` among the runs from one pair of first edges: smaller widths closer than
/// [`MIN_WIDTH_REL`] × scale count as equal (they are the same binding constraint, rounded), and
/// the larger width decides.
fn better_run(g: &SpanGrasp, x: &SpanGrasp, scale: f64) -> bool {
    let tie = MIN_WIDTH_REL * scale;
    g.min_width() > x.min_width() + tie
        || (g.min_width() >= x.min_width() - tie && g.max_width() > x.max_width())
}

/// The best grasp of `kind` with regions starting on edges `a` and `b`: the staircase of
/// feasible run lengths, walked with one LP per run pair.
fn best_from(
    rings: &Rings,
    kind: GraspKind,
    a: usize,
    b: usize,
    scale: f64,
    count: &mut u64,
) -> Option<SpanGrasp> {
    let ring_len = |e: usize| rings.ring[e].len();
    let mut best: Option<SpanGrasp> = None;
    let mut mb_cap = ring_len(b) - 1;
    for ma in 0..ring_len(a) {
        let run_a = Run { first: a, more: ma };
        let new_a = rings.step(a, ma);
        if !may_join(rings, new_a, Run { first: b, more: 0 }) {
            break;
        }
        let mut feasible_any = false;
        for mb in 0..=mb_cap {
            let run_b = Run { first: b, more: mb };
            // Every A edge against the new B edge (A's new edge was checked against B's first).
            let new_b = rings.step(b, mb);
            if !may_join(rings, new_b, run_a)
                || !rings.run_edges(run_b).all(|e| may_join(rings, e, run_a))
            {
                mb_cap = mb.saturating_sub(1);
                break;
            }
            *count += 1;
            match solve_runs(rings, kind, [run_a, run_b], scale) {
                Some(g) => {
                    feasible_any = true;
                    if best.is_none_or(|x| better_run(&g, &x, scale)) {
                        best = Some(g);
                    }
                }
                None => {
                    if mb == 0 {
                        break;
                    }
                    mb_cap = mb - 1;
                    break;
                }
            }
        }
        if !feasible_any {
            break;
        }
    }
    best
}

/// The best grasps on spanning regions, ranked by (smaller, larger) perimeter length; every run
/// pair whose first edges pass Criterion 1 is tried. Every grasp is re-checked by
/// [`verify_spans`]. Uses `top_k`, `kinds`, `min_width` and `threads` of `options`.
pub fn plan_spans(polygon: &Polygon, options: &PlanOptions) -> SpanPlan {
    options.install(|| {
        let start = Instant::now();
        let rings = Rings::new(polygon);
        let edges = polygon.edges();
        let n = edges.len();
        let scale = polygon.scale();
        let min_width = resolve_min_width(options.min_width, scale);
        let kinds: Vec<GraspKind> = [GraspKind::Squeeze, GraspKind::Expand]
            .into_iter()
            .filter(|&k| options.kinds.admits(k))
            .collect();
        let k = options.top_k;
        let (top, count) = (0..n)
            .into_par_iter()
            .fold(
                || (TopK::new(k), 0u64),
                |(mut top, mut count), a| {
                    for b in a + 1..n {
                        if edges[a].friction == 0.0
                            || edges[b].friction == 0.0
                            || !criterion_1(&edges[a], &edges[b])
                        {
                            continue;
                        }
                        for &kind in &kinds {
                            if let Some(g) = best_from(&rings, kind, a, b, scale, &mut count) {
                                if g.min_width() > min_width && top.accepts(&g) {
                                    top.push(g);
                                }
                            }
                        }
                    }
                    (top, count)
                },
            )
            .reduce(|| (TopK::new(k), 0), |(a, x), (b, y)| (a.merge(b), x + y));
        let all: Vec<SpanGrasp> = top.into_sorted();
        let total = all.len();
        let grasps: Vec<SpanGrasp> = all
            .into_iter()
            .filter(|g| verify_spans(polygon, g.kind, [&g.spans[0], &g.spans[1]]).is_ok())
            .collect();
        SpanPlan {
            stats: SpanStats {
                edges: n,
                runs_evaluated: count,
                rejected_by_verification: total - grasps.len(),
                elapsed: start.elapsed(),
            },
            grasps,
        }
    })
}
