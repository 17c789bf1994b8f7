//! Optimal independent regions of contact for one pair of edges: the paper's Algorithm 1, in
//! closed form, with the corrections of docs/DERIVATION.md §3 (each confirmed by the LP reference solver in
//! `tests/reference.rs`).
//!
//! # Conventions
//!
//! An edge is **e** = **t** + α**u**, 0 ≤ α ≤ d, with the material on its left; its inward normal
//! (the axis of its friction cone, the negated [`Edge::normal`]) is **n** = (−u_y, u_x). The 2-D cross product is **a** × **b** = a_x b_y − a_y b_x (> 0 iff **b**
//! is counter-clockwise of **a**). With φ = atan μ and ψ = π/2 − φ, the friction cone boundaries
//! are **u**_l = cos φ **n** − sin φ **u** and **u**_r = cos φ **n** + sin φ **u** (always the
//! material-side vectors of the *original* edge, for both grasp kinds).
//!
//! Contacts **p** on e₁ and **q** on e₂ are force-closure (two hard fingers with friction) iff
//! **q** − **p** lies strictly inside C₁ ∩ −C₂ (squeeze) or −C₁ ∩ C₂ (expand).
//!
//! # Algorithm
//!
//! 1. Criterion 1: |θ| > ψ₁ + ψ₂ with θ = ∠(**u**₁, **u**₂) (computed as atan2(|u₁×u₂|, u₁·u₂)).
//! 2. Criterion 2 and the standard configuration. O = **t**₁ + α**u**₁ = **t**₂ + β**u**₂ with
//!    α = ((**t**₂ − **t**₁) × **u**₂)/(**u**₁ × **u**₂), β = ((**t**₂ − **t**₁) × **u**₁)/(**u**₁ × **u**₂).
//!    α or β within 10⁻⁹·d of an end is snapped to that end. Criterion 2 fails when
//!    (α ≤ 0 ∧ β ≤ 0) or (α ≥ d₁ ∧ β ≥ d₂). Labels (docs/DERIVATION.md §2.2): on an edge not containing O
//!    strictly, **c** is the end nearer O and **f** the other; on an edge e_b containing O strictly,
//!    **c**_b is the tail iff **c**_a is the head of the other edge. e_P = e₁ iff **u**₁ × **u**₂ > 0.
//!    Then **u**_P = (**c**_P − **f**_P)/d_P, **u**_Q = (**f**_Q − **c**_Q)/d_Q, so **u**_P × **u**_Q ≥ 0,
//!    e_P = **f**_P + α**u**_P, e_Q = **c**_Q + β**u**_Q. If both **u**_P, **u**_Q keep the original
//!    directions the grasp is a squeeze, if both are reversed an expand; one reversed means that
//!    Criterion 2 fails (docs/DERIVATION.md §3.3: the double cone −C_P ∩ C_Q = −(C_P ∩ −C_Q) has the same boundary
//!    lines, and every formula below only intersects lines).
//! 3. Parallel edges (|**u**₁ × **u**₂| ≤ 10⁻¹²): **u**₂ = **u**₁ already failed Criterion 1. For
//!    **u**₂ = −**u**₁, h = **n**₁·(**t**₂ − **t**₁) (zero up to 16 ε times the largest coordinate
//!    magnitude): h > 0 squeeze with **f**_P = **t**₁, **c**_P = head₁,
//!    **c**_Q = **t**₂, **f**_Q = head₂; h < 0 expand with both reversed; h = 0 no grasp.
//! 4. Sec. V-A: **u**_l = −**u**_lQ if **u**_lQ × **u**_lP < 0 else **u**_lP;
//!    **u**_r = −**u**_rQ if **u**_rP × **u**_rQ < 0 else **u**_rP.
//! 5. Sec. V-B: no grasp if α_r = ((**f**_Q − **f**_P) × **u**_r)/(**u**_P × **u**_r) ≥ d_P (NO-GRASP1)
//!    or β_l = ((**f**_P − **c**_Q) × **u**_l)/(**u**_Q × **u**_l) ≤ 0 (NO-GRASP2).
//! 6. Algorithm 2 (**l**\* through **f**_Q):
//!    α_l = ((**f**_Q − **f**_P) × **u**_l)/(**u**_P × **u**_l) (1),
//!    α_r = ((**c**_Q − **f**_P) × **u**_r)/(**u**_P × **u**_r) (2).
//!    * COND-1: α_r ≤ 0 ∧ α_l ≥ d_P → s_P = [0, d_P], s_Q = [0, d_Q].
//!    * COND-3: min(d_P, α_l) − max(0, α_r) ≥ d_Q → s_P = [max(0, α_r), min(d_P, α_l)], s_Q = [0, d_Q].
//!    * COND-4B, corrected (Corrections 1 and 2, docs/DERIVATION.md §3.1). If α_l ≤ d_P (**c**_P outside the cone, Fig. 15(a);
//!      the transcription's test α_r ≤ d_P is wrong): β_r1 = ((**f**_Q − **f**_P − α_l**u**_P) × **u**_r)/((**u**_P − **u**_Q) × **u**_r) (3);
//!      valid iff α_l + β_r1 ≥ 0, then s_P = [α_l + β_r1, α_l], s_Q = [d_Q + β_r1, d_Q].
//!      Otherwise (**c**_P inside, Fig. 15(b)): β_r2 = ((**f**_Q − **c**_P) × **u**_r)/((**u**_P − **u**_Q) × **u**_r) (4);
//!      valid iff d_P + β_r2 ≥ 0 (the check the transcription omits: without it s_P leaves the
//!      edge), then s_P = [d_P + β_r2, d_P], s_Q = [d_Q + β_r2, d_Q].
//! 7. Algorithm 3 (**r**\* through **f**_P), when Algorithm 2 found nothing valid:
//!    β_r = ((**f**_P − **c**_Q) × **u**_r)/(**u**_Q × **u**_r) (5), β_l = ((**c**_P − **c**_Q) × **u**_l)/(**u**_Q × **u**_l) (6).
//!    * COND-2: min(d_Q, β_l) − max(0, β_r) ≥ d_P → s_P = [0, d_P], s_Q = [max(0, β_r), min(d_Q, β_l)].
//!    * COND-4A-1: β_r ≥ 0 (**c**_Q outside the cone; Correction 4 swaps the prose):
//!      α_l1 = ((**c**_Q − **f**_P + β_r**u**_Q) × **u**_l)/((**u**_P − **u**_Q) × **u**_l) (7),
//!      s_P = [0, α_l1], s_Q = [β_r, β_r + α_l1].
//!    * otherwise α_l2 = ((**c**_Q − **f**_P) × **u**_l)/((**u**_P − **u**_Q) × **u**_l) (8),
//!      s_P = [0, α_l2], s_Q = [0, α_l2].
//!
//! Every result is clamped to its edge against rounding, and a pair whose smaller width does not
//! exceed the caller's `min_width` is reported as no grasp.
//!
//! For parallel edges the optimum is not unique (footnote 2): any common slide of both regions
//! along the edges that keeps them on their edges leaves **q** − **p**, and so force closure and
//! both widths, unchanged. The slide is centred in its feasible range and the result marked as
//! not unique.

use glam::DVec2;

use crate::model::{GraspKind, Widths};
use crate::planar::Edge;

/// |**u**₁ × **u**₂| at or below which two edges are treated as parallel.
pub const PARALLEL_CROSS: f64 = 1e-12;

/// Relative distance (to the edge length) within which the lines' intersection O is snapped to an
/// edge end.
pub const SNAP_REL: f64 = 1e-9;

/// The optimal regions for one edge pair, as parameter intervals along each edge.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PairSolution {
    pub kind: GraspKind,
    /// `[a₀, a₁]` on the first edge and `[b₀, b₁]` on the second, each measured from that edge's
    /// tail along its direction, with a₀ ≤ a₁ and b₀ ≤ b₁.
    pub intervals: [(f64, f64); 2],
    /// False for parallel edges with a non-trivial family of optimal solutions.
    pub unique: bool,
}

impl Widths for PairSolution {
    /// Lengths of the two parameter intervals.
    fn widths(&self) -> [f64; 2] {
        self.intervals.map(|(a, b)| b - a)
    }
}

/// What one edge-pair solve found.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum PairOutcome {
    /// The optimal regions, the smaller wider than the minimum width.
    Grasp(PairSolution),
    /// Optimal regions exist, but the smaller is only `width` wide, 0 < `width` ≤ the minimum
    /// width.
    Narrow { kind: GraspKind, width: f64 },
    /// No force-closure grasp with regions of positive width.
    None,
}

impl PairOutcome {
    /// The solution, if it is wide enough.
    pub fn grasp(self) -> Option<PairSolution> {
        match self {
            PairOutcome::Grasp(s) => Some(s),
            _ => None,
        }
    }

    /// The smaller region width of a grasp or a narrow one (0 for none).
    fn width(&self) -> f64 {
        match self {
            PairOutcome::Grasp(s) => s.min_width(),
            PairOutcome::Narrow { width, .. } => *width,
            PairOutcome::None => 0.0,
        }
    }
}

/// Standard configuration of an edge pair (Definition 2).
#[derive(Clone, Copy, Debug)]
struct Standard {
    f_p: DVec2,
    c_p: DVec2,
    u_p: DVec2,
    d_p: f64,
    c_q: DVec2,
    f_q: DVec2,
    u_q: DVec2,
    d_q: f64,
    /// Whether e_P is the first edge passed in.
    p_is_first: bool,
    /// Whether **u**_P (resp. **u**_Q) is the original edge direction.
    p_forward: bool,
    q_forward: bool,
    kind: GraspKind,
    parallel: bool,
}

/// The optimal independent regions of contact of edges `e1` and `e2`, or `None` if no
/// force-closure grasp with both widths above `min_width` exists on them.
///
/// The two edges may come from any rings; they need not be disjoint: if their lines meet strictly
/// inside both, both are split at the crossing and the best of the four half-edge pairs is
/// returned (docs/DERIVATION.md §2.5).
///
/// Termination: there is no recursion and no loop with a data-dependent bound. A pair is either
/// solved in closed form, or it crosses and each of its at most four half-edge pairs is solved in
/// closed form with the crossing placed at the halves' shared ends by construction (never
/// recomputed from the rounded half edges, which could put it strictly inside both halves again
/// and split without end).
pub fn solve_edge_pair(e1: &Edge, e2: &Edge, min_width: f64) -> Option<PairSolution> {
    solve_edge_pair_outcome(e1, e2, min_width).grasp()
}

/// As [`solve_edge_pair`], but telling a grasp too narrow for `min_width` from none at all.
pub fn solve_edge_pair_outcome(e1: &Edge, e2: &Edge, min_width: f64) -> PairOutcome {
    if !criterion_1(e1, e2) {
        return PairOutcome::None;
    }
    match standard_configuration(e1, e2) {
        Configuration::Standard(std) => solve_standard(&std, e1, e2, min_width),
        Configuration::NoGrasp => PairOutcome::None,
        Configuration::Crossing { alpha, beta } => solve_crossing(e1, e2, alpha, beta, min_width),
    }
}

/// The closed form (Sections V-A to V-D) on a pair already in standard configuration.
fn solve_standard(std: &Standard, e1: &Edge, e2: &Edge, min_width: f64) -> PairOutcome {
    let (e_p, e_q) = if std.p_is_first { (e1, e2) } else { (e2, e1) };
    let Some((s_p, s_q)) = optimal_regions(std, e_p, e_q) else {
        return PairOutcome::None;
    };
    let (mut s_p, mut s_q) = (clamp(s_p, std.d_p), clamp(s_q, std.d_q));
    let width = (s_p.1 - s_p.0).min(s_q.1 - s_q.0);
    if width <= min_width {
        return if width > 0.0 {
            PairOutcome::Narrow {
                kind: std.kind,
                width,
            }
        } else {
            PairOutcome::None
        };
    }
    let mut unique = true;
    if std.parallel {
        // Slide by δ along u_P: s_P + δ, s_Q − δ (u_Q = −u_P). Feasible δ ∈ [lo, hi].
        let lo = (-s_p.0).max(s_q.1 - std.d_q);
        let hi = (std.d_p - s_p.1).min(s_q.0);
        if hi > lo {
            let delta = 0.5 * (lo + hi);
            s_p = clamp((s_p.0 + delta, s_p.1 + delta), std.d_p);
            s_q = clamp((s_q.0 - delta, s_q.1 - delta), std.d_q);
            unique = hi - lo <= min_width;
        }
    }
    // Back to parameters along each edge's own direction from its tail.
    let on_p = if std.p_forward {
        s_p
    } else {
        (std.d_p - s_p.1, std.d_p - s_p.0)
    };
    let on_q = if std.q_forward {
        s_q
    } else {
        (std.d_q - s_q.1, std.d_q - s_q.0)
    };
    let intervals = if std.p_is_first {
        [on_p, on_q]
    } else {
        [on_q, on_p]
    };
    PairOutcome::Grasp(PairSolution {
        kind: std.kind,
        intervals,
        unique,
    })
}

/// Necessary Criterion 1: |θ| > ψ₁ + ψ₂, i.e. the angle between **u**₁ and **u**₂ exceeds
/// π − φ₁ − φ₂ (the normals are within φ₁ + φ₂ of opposite).
pub fn criterion_1(e1: &Edge, e2: &Edge) -> bool {
    let theta = e1.dir.perp_dot(e2.dir).abs().atan2(e1.dir.dot(e2.dir));
    let psi = std::f64::consts::PI - e1.friction.atan() - e2.friction.atan();
    theta > psi
}

enum Configuration {
    Standard(Standard),
    NoGrasp,
    Crossing { alpha: f64, beta: f64 },
}

fn snap(x: f64, d: f64) -> f64 {
    if x.abs() <= SNAP_REL * d {
        0.0
    } else if (x - d).abs() <= SNAP_REL * d {
        d
    } else {
        x
    }
}

fn standard_configuration(e1: &Edge, e2: &Edge) -> Configuration {
    let cross = e1.dir.perp_dot(e2.dir);
    if cross.abs() <= PARALLEL_CROSS {
        return parallel_configuration(e1, e2);
    }
    let w = e2.tail - e1.tail;
    let alpha = snap(w.perp_dot(e2.dir) / cross, e1.length);
    let beta = snap(w.perp_dot(e1.dir) / cross, e2.length);
    configuration_at(e1, e2, cross, alpha, beta)
}

/// The configuration of two non-parallel edges (`cross` = **u**₁ × **u**₂) whose lines meet at
/// parameter `alpha` on `e1` and `beta` on `e2`.
fn configuration_at(e1: &Edge, e2: &Edge, cross: f64, alpha: f64, beta: f64) -> Configuration {
    if (alpha <= 0.0 && beta <= 0.0) || (alpha >= e1.length && beta >= e2.length) {
        return Configuration::NoGrasp; // Criterion 2
    }
    let inside1 = alpha > 0.0 && alpha < e1.length;
    let inside2 = beta > 0.0 && beta < e2.length;
    // c is the head iff the head is nearer O.
    let nearer_head = |x: f64, d: f64| (x - d).abs() < x.abs();
    let (c1_head, c2_head) = match (inside1, inside2) {
        (true, true) => return Configuration::Crossing { alpha, beta },
        (false, false) => (nearer_head(alpha, e1.length), nearer_head(beta, e2.length)),
        (true, false) => {
            let c2 = nearer_head(beta, e2.length);
            (!c2, c2)
        }
        (false, true) => {
            let c1 = nearer_head(alpha, e1.length);
            (c1, !c1)
        }
    };
    let p_is_first = cross > 0.0;
    let (e_p, c_p_head, e_q, c_q_head) = if p_is_first {
        (e1, c1_head, e2, c2_head)
    } else {
        (e2, c2_head, e1, c1_head)
    };
    // u_P = f_P → c_P keeps the direction iff c_P is the head; u_Q = c_Q → f_Q iff c_Q is the tail.
    let p_forward = c_p_head;
    let q_forward = !c_q_head;
    let kind = match (p_forward, q_forward) {
        (true, true) => GraspKind::Squeeze,
        (false, false) => GraspKind::Expand,
        _ => return Configuration::NoGrasp, // Criterion 2
    };
    Configuration::Standard(make_standard(
        e_p, e_q, p_is_first, p_forward, q_forward, kind, false,
    ))
}

fn parallel_configuration(e1: &Edge, e2: &Edge) -> Configuration {
    if e1.dir.dot(e2.dir) > 0.0 {
        return Configuration::NoGrasp; // same direction: Criterion 1 already excludes this
    }
    let h = e1.cone().axis.dot(e2.tail - e1.tail);
    // Collinear up to the rounding of the coordinates (not of the edge lengths: a wall 10⁻⁹
    // thick is still a wall). Pairs this close have widths μ·|h| far below any reported width.
    let magnitude = [e1.tail, e1.head, e2.tail, e2.head]
        .iter()
        .map(|p| p.abs().max_element())
        .fold(0.0, f64::max);
    let tol = 16.0 * f64::EPSILON * magnitude;
    let kind = if h > tol {
        GraspKind::Squeeze
    } else if h < -tol {
        GraspKind::Expand
    } else {
        return Configuration::NoGrasp; // collinear
    };
    let forward = kind == GraspKind::Squeeze;
    Configuration::Standard(make_standard(e1, e2, true, forward, forward, kind, true))
}

fn make_standard(
    e_p: &Edge,
    e_q: &Edge,
    p_is_first: bool,
    p_forward: bool,
    q_forward: bool,
    kind: GraspKind,
    parallel: bool,
) -> Standard {
    let (f_p, c_p) = if p_forward {
        (e_p.tail, e_p.head)
    } else {
        (e_p.head, e_p.tail)
    };
    let (c_q, f_q) = if q_forward {
        (e_q.tail, e_q.head)
    } else {
        (e_q.head, e_q.tail)
    };
    Standard {
        f_p,
        c_p,
        u_p: if p_forward { e_p.dir } else { -e_p.dir },
        d_p: e_p.length,
        c_q,
        f_q,
        u_q: if q_forward { e_q.dir } else { -e_q.dir },
        d_q: e_q.length,
        p_is_first,
        p_forward,
        q_forward,
        kind,
        parallel,
    }
}

type Interval = (f64, f64);

/// Sections V-A to V-D on a pair in standard configuration: (s_P, s_Q) measured from **f**_P along
/// **u**_P and from **c**_Q along **u**_Q.
fn optimal_regions(s: &Standard, e_p: &Edge, e_q: &Edge) -> Option<(Interval, Interval)> {
    let (cone_p, cone_q) = (e_p.cone(), e_q.cone());
    let (u_lp, u_rp, u_lq, u_rq) = (cone_p.left(), cone_p.right(), cone_q.left(), cone_q.right());
    // Sec. V-A.
    let u_l = if u_lq.perp_dot(u_lp) < 0.0 {
        -u_lq
    } else {
        u_lp
    };
    let u_r = if u_rp.perp_dot(u_rq) < 0.0 {
        -u_rq
    } else {
        u_rp
    };
    let x = |a: DVec2, b: DVec2| a.perp_dot(b);
    let (d_p, d_q) = (s.d_p, s.d_q);

    // Sec. V-B.
    let alpha_r0 = x(s.f_q - s.f_p, u_r) / x(s.u_p, u_r);
    let beta_l0 = x(s.f_p - s.c_q, u_l) / x(s.u_q, u_l);
    if alpha_r0.is_nan() || beta_l0.is_nan() || alpha_r0 >= d_p || beta_l0 <= 0.0 {
        return None; // NO-GRASP1 / NO-GRASP2
    }

    // Algorithm 2: l* through f_Q.
    let alpha_l = x(s.f_q - s.f_p, u_l) / x(s.u_p, u_l); // (1)
    let alpha_r = x(s.c_q - s.f_p, u_r) / x(s.u_p, u_r); // (2)
    if alpha_r <= 0.0 && alpha_l >= d_p {
        return Some(((0.0, d_p), (0.0, d_q))); // COND-1
    }
    let lo = alpha_r.max(0.0);
    let hi = alpha_l.min(d_p);
    if hi - lo >= d_q {
        return Some(((lo, hi), (0.0, d_q))); // COND-3
    }
    let du = s.u_p - s.u_q;
    if alpha_l <= d_p {
        let beta_r1 = x(s.f_q - s.f_p - alpha_l * s.u_p, u_r) / x(du, u_r); // (3)
        if alpha_l + beta_r1 >= 0.0 {
            return Some(((alpha_l + beta_r1, alpha_l), (d_q + beta_r1, d_q))); // COND-4B (a)
        }
    } else {
        let beta_r2 = x(s.f_q - s.c_p, u_r) / x(du, u_r); // (4)
        if d_p + beta_r2 >= 0.0 {
            return Some(((d_p + beta_r2, d_p), (d_q + beta_r2, d_q))); // COND-4B (b), E2
        }
    }

    // Algorithm 3: r* through f_P.
    let beta_r = x(s.f_p - s.c_q, u_r) / x(s.u_q, u_r); // (5)
    let beta_l = x(s.c_p - s.c_q, u_l) / x(s.u_q, u_l); // (6)
    let lo = beta_r.max(0.0);
    let hi = beta_l.min(d_q);
    if hi - lo >= d_p {
        return Some(((0.0, d_p), (lo, hi))); // COND-2
    }
    if beta_r >= 0.0 {
        let alpha_l1 = x(s.c_q - s.f_p + beta_r * s.u_q, u_l) / x(du, u_l); // (7)
        Some(((0.0, alpha_l1), (beta_r, beta_r + alpha_l1))) // COND-4A (a)
    } else {
        let alpha_l2 = x(s.c_q - s.f_p, u_l) / x(du, u_l); // (8)
        Some(((0.0, alpha_l2), (0.0, alpha_l2))) // COND-4A (b)
    }
}

fn clamp((a, b): Interval, d: f64) -> Interval {
    let a = if a.is_nan() { 0.0 } else { a.clamp(0.0, d) };
    let b = if b.is_nan() { 0.0 } else { b.clamp(0.0, d) };
    (a, b.max(a))
}

/// Edges whose lines cross inside both (impossible in a simple polygon): split both at O and keep
/// the best result (docs/DERIVATION.md §2.5).
///
/// Each half keeps its parent's exact direction, so the halves' lines are the parents' lines and
/// meet at the split point, which is an end of both halves: the half-edge pairs are configured
/// with O at those ends (`alpha`, `beta` ∈ {0, d}) and solved by the closed form directly. They
/// never cross, so this makes at most four closed-form solves and no further split.
fn solve_crossing(e1: &Edge, e2: &Edge, alpha: f64, beta: f64, min_width: f64) -> PairOutcome {
    let cross = e1.dir.perp_dot(e2.dir);
    // Each half with its offset along the parent and the parameter of O on it.
    let halves = |e: &Edge, split: f64| -> [Option<(Edge, f64, f64)>; 2] {
        let o = e.at(split);
        let half = |tail: DVec2, head: DVec2| {
            Edge::try_from_points(tail, head, e.friction).map(|h| Edge { dir: e.dir, ..h })
        };
        [
            half(e.tail, o).map(|h| (h, 0.0, h.length)),
            half(o, e.head).map(|h| (h, split, 0.0)),
        ]
    };
    let mut best: Option<PairSolution> = None;
    // The widest narrow result, reported when no half-edge pair gives a grasp.
    let mut narrow = PairOutcome::None;
    for (h1, off1, o_on_1) in halves(e1, alpha).into_iter().flatten() {
        for (h2, off2, o_on_2) in halves(e2, beta).into_iter().flatten() {
            let Configuration::Standard(std) = configuration_at(&h1, &h2, cross, o_on_1, o_on_2)
            else {
                continue;
            };
            match solve_standard(&std, &h1, &h2, min_width) {
                PairOutcome::Grasp(sol) => {
                    let shifted = PairSolution {
                        intervals: [
                            (sol.intervals[0].0 + off1, sol.intervals[0].1 + off1),
                            (sol.intervals[1].0 + off2, sol.intervals[1].1 + off2),
                        ],
                        ..sol
                    };
                    let better = best.is_none_or(|b| {
                        (shifted.min_width(), shifted.max_width()) > (b.min_width(), b.max_width())
                    });
                    if better {
                        best = Some(shifted);
                    }
                }
                n @ PairOutcome::Narrow { .. } if n.width() > narrow.width() => narrow = n,
                _ => {}
            }
        }
    }
    best.map_or(narrow, PairOutcome::Grasp)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn square_opposite_sides_give_mu_times_side() {
        // Counter-clockwise square of side 2: bottom (0,0)->(2,0), top (2,2)->(0,2).
        for mu in [0.1, 0.3, 0.5, 0.9] {
            let bottom = Edge::between((0.0, 0.0), (2.0, 0.0), mu);
            let top = Edge::between((2.0, 2.0), (0.0, 2.0), mu);
            let sol = solve_edge_pair(&bottom, &top, 1e-12).unwrap();
            assert_eq!(sol.kind, GraspKind::Squeeze);
            assert!((sol.min_width() - 2.0 * mu).abs() < 1e-12, "{sol:?}");
            assert!((sol.max_width() - 2.0 * mu).abs() < 1e-12);
            assert!(!sol.unique);
            // Centred: the regions sit in the middle of the sides.
            let (a0, a1) = sol.intervals[0];
            assert!((a0 + a1 - 2.0).abs() < 1e-12, "{sol:?}");
        }
    }

    #[test]
    fn frictionless_edges_have_no_grasp() {
        let bottom = Edge::between((0.0, 0.0), (2.0, 0.0), 0.0);
        let top = Edge::between((2.0, 2.0), (0.0, 2.0), 0.0);
        assert_eq!(solve_edge_pair(&bottom, &top, 1e-12), None);
    }

    #[test]
    fn hole_walls_give_expand() {
        // Clockwise hole: left wall runs up (0,0)->(0,2) (material on its left, x < 0), right wall
        // runs down (1,2)->(1,0) (material x > 1).
        let left = Edge::between((0.0, 0.0), (0.0, 2.0), 0.5);
        let right = Edge::between((1.0, 2.0), (1.0, 0.0), 0.5);
        let sol = solve_edge_pair(&left, &right, 1e-12).unwrap();
        assert_eq!(sol.kind, GraspKind::Expand);
        assert!((sol.min_width() - 0.5).abs() < 1e-12);
    }

    #[test]
    fn adjacent_edges_of_a_wedge_grasp_iff_the_wedge_is_narrower_than_twice_phi() {
        // 45° wedge at (1, 0): pinchable iff 2·atan μ > 45°, i.e. μ > tan 22.5° ≈ 0.4142.
        let a = |mu| Edge::between((0.0, 0.0), (1.0, 0.0), mu);
        let b = |mu| Edge::between((1.0, 0.0), (0.0, 1.0), mu);
        assert_eq!(solve_edge_pair(&a(0.40), &b(0.40), 1e-12), None);
        let sol = solve_edge_pair(&a(0.45), &b(0.45), 1e-12).unwrap();
        assert_eq!(sol.kind, GraspKind::Squeeze);
        assert!(sol.min_width() > 0.0);
    }
}
