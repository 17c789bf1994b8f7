//! The closed form and the planner against an independent LP reference solver
//! (`support::lp`), on random edge pairs and on random non-convex polygons with holes.
//!
//! Run: `cargo test -p fcgrasp --test reference`.

mod support;

use fcgrasp::geom::Orientation;
use fcgrasp::planar::solve_edge_pair;
use fcgrasp::planar::{plan, Edge, PlanOptions, Polygon};
use fcgrasp::Region;
use fcgrasp::Widths;
use fcgrasp::MIN_WIDTH_REL;
use fcgrasp::{DVec2, GraspKind, KindFilter, SearchMethod};
use proptest::prelude::*;
use proptest::test_runner::{Config, TestCaseError};

use support::closure::{check_grasp, check_intervals};
use support::lp::{reference_pair, reference_segments, KindOptimum};
use support::plans::every_grasp;
use support::shapes::polygon_spec;

// ---------------------------------------------------------------------------------------------
// The reference itself, on cases with known answers.

fn v(x: f64, y: f64) -> DVec2 {
    DVec2::new(x, y)
}

#[test]
fn reference_square_sides_give_mu_times_side() {
    for (side, mu) in [(1.0, 0.5), (3.0, 0.2), (0.01, 0.9), (2.0, 1.0)] {
        // Counter-clockwise square: bottom (0,0)→(s,0), top (s,s)→(0,s).
        let r = reference_segments(
            v(0.0, 0.0),
            v(side, 0.0),
            mu,
            v(side, side),
            v(0.0, side),
            mu,
        );
        let sq = r.squeeze.expect("squeeze grasp");
        assert!(
            (sq.min_width - mu * side).abs() < 1e-12 * side.max(1.0),
            "{side} {mu} {sq:?}"
        );
        assert!(
            (sq.max_width - mu * side).abs() < 1e-12 * side.max(1.0),
            "{side} {mu} {sq:?}"
        );
        assert!(r.expand.is_none() || r.expand.unwrap().min_width < 1e-12);
    }
}

#[test]
fn reference_hole_walls_give_expand_only() {
    // A clockwise hole 1 wide: left wall up (material at x < 0), right wall down (x > 1).
    let r = reference_segments(v(0.0, 0.0), v(0.0, 2.0), 0.5, v(1.0, 2.0), v(1.0, 0.0), 0.5);
    let ex = r.expand.expect("expand grasp");
    assert!((ex.min_width - 0.5).abs() < 1e-12, "{ex:?}");
    assert!(r.squeeze.is_none_or(|s| s.min_width < 1e-12), "{r:?}");
}

#[test]
fn reference_wedge_threshold() {
    // Adjacent edges of a 60° wedge at the origin: pinchable iff 2·atan μ > 60°, μ > tan 30°.
    let a = v(1.0, 0.0);
    let b = v(0.0, 0.0);
    let c = v(0.5, 0.75f64.sqrt());
    // The triangle (b, a, c) is counter-clockwise, so its edges are b→a, a→c, c→b (material on
    // the left); c→b and b→a meet at b with the 60° angle.
    let below = reference_segments(c, b, 0.55, b, a, 0.55)
        .best()
        .map_or(0.0, |k| k.min_width);
    let above = reference_segments(c, b, 0.6, b, a, 0.6)
        .best()
        .map_or(0.0, |k| k.min_width);
    assert!(below < 1e-12, "{below}");
    assert!(above > 1e-3, "{above}");
}

#[test]
fn reference_frictionless_and_collinear_have_no_grasp() {
    let r = reference_segments(v(0.0, 0.0), v(1.0, 0.0), 0.0, v(1.0, 1.0), v(0.0, 1.0), 0.0);
    assert!(r.best().is_none_or(|k| k.min_width < 1e-12), "{r:?}");
    let r = reference_segments(v(0.0, 0.0), v(1.0, 0.0), 0.8, v(3.0, 0.0), v(2.0, 0.0), 0.8);
    assert!(r.best().is_none_or(|k| k.min_width < 1e-12), "{r:?}");
}

// ---------------------------------------------------------------------------------------------
// Edge pairs: closed form against the LP.

/// Scale of a pair: the diagonal of the bounding box of its four end points.
fn pair_scale(e1: &Edge, e2: &Edge) -> f64 {
    let lo = e1.tail.min(e1.head).min(e2.tail).min(e2.head);
    let hi = e1.tail.max(e1.head).max(e2.tail).max(e2.head);
    (hi - lo).length()
}

/// Existence within this band above the reporting threshold may go either way.
const BAND_REL: f64 = 3e-9;
/// Width agreement, relative to the pair's (or object's) scale.
const WIDTH_REL: f64 = 1e-9;

/// Compares `solve_edge_pair` with the LP on one pair; returns the branch taken, for statistics.
///
/// For crossing pairs (`crossing`), both kinds may exist; the closed form returns the better, so
/// it is compared with the LP's best over both kinds.
fn compare_pair(
    e1: &Edge,
    e2: &Edge,
    crossing: bool,
) -> Result<Option<(GraspKind, TheoremCase)>, TestCaseError> {
    let scale = pair_scale(e1, e2);
    let tol = MIN_WIDTH_REL * scale;
    let closed = solve_edge_pair(e1, e2, tol);
    let reference = reference_pair(e1, e2);
    let exists = |k: Option<KindOptimum>| k.filter(|k| k.min_width > tol);
    // A non-crossing pair admits at most one kind (docs/DERIVATION.md §3.3).
    if let (false, Some(a), Some(b)) = (
        crossing,
        exists(reference.squeeze),
        exists(reference.expand),
    ) {
        prop_assert!(
            a.min_width.min(b.min_width) <= tol + BAND_REL * scale,
            "both kinds exist on a non-crossing pair: {a:?} {b:?}"
        );
    }
    let best = reference.best().filter(|k| k.min_width > tol);
    match (closed, best) {
        (None, None) => Ok(None),
        (Some(c), None) => {
            let s = reference.best().map_or(0.0, |k| k.min_width);
            prop_assert!(
                c.min_width() <= tol + BAND_REL * scale && s >= -BAND_REL * scale,
                "closed form finds {c:?}, LP finds none (s* = {s:e}), scale {scale:e}"
            );
            Ok(None)
        }
        (None, Some(r)) => {
            prop_assert!(
                r.min_width <= tol + BAND_REL * scale,
                "LP finds {r:?}, closed form none; scale {scale:e}"
            );
            Ok(None)
        }
        (Some(c), Some(best)) => {
            let r = if crossing {
                // The kind returned must be (one of) the best; compare with its own optimum.
                let own = reference.get(c.kind);
                prop_assert!(
                    own.is_some_and(|o| o.min_width >= best.min_width - WIDTH_REL * scale),
                    "crossing pair: closed form returns {c:?}, LP best {best:?}, LP {reference:?}"
                );
                own.unwrap()
            } else {
                prop_assert_eq!(
                    c.kind,
                    best.kind,
                    "kinds differ: closed {:?}, LP {:?}",
                    c,
                    best
                );
                best
            };
            let (dmin, dmax) = width_errors((c.min_width(), c.max_width()), &r);
            prop_assert!(
                dmin <= WIDTH_REL * scale && dmax <= WIDTH_REL * scale,
                "widths differ: closed ({:e}, {:e}) {c:?}, LP ({:e}, {:e}) {r:?}; diff ({dmin:e}, {dmax:e}), scale {scale:e}",
                c.min_width(),
                c.max_width(),
                r.min_width,
                r.max_width
            );
            // The LP's own regions are force-closure too (the corner model is sound); its
            // solutions meet constraints to an absolute 1e-10 in a unit frame, hence the slack,
            // and only clearly interior samples are tested strictly.
            if r.min_width > 1e-6 * scale {
                let lp_regions =
                    check_intervals(r.kind, e1, e2, r.intervals, 1e-9 * scale, 1e-9 * scale);
                prop_assert!(
                    lp_regions.is_ok(),
                    "LP regions {r:?} fail: {}",
                    lp_regions.unwrap_err()
                );
            }
            let regions = check_intervals(c.kind, e1, e2, c.intervals, 1e-9 * scale, 0.0);
            prop_assert!(
                regions.is_ok(),
                "closed-form regions {c:?} fail: {}",
                regions.unwrap_err()
            );
            // Which case of Theorem 2 the optimum is: both edges whole (1), one whole (2, 3),
            // neither (4a, 4b).
            let whole = |(x0, x1): (f64, f64), e: &Edge| x1 - x0 >= e.length * (1.0 - 1e-12);
            let case = match (whole(c.intervals[0], e1), whole(c.intervals[1], e2)) {
                (true, true) => TheoremCase::Both,
                (false, false) => TheoremCase::Neither,
                _ => TheoremCase::One,
            };
            Ok(Some((c.kind, case)))
        }
    }
}

/// Whether the segments cross properly or overlap along a piece of positive length (touching
/// at a point, as in T-junctions and shared vertices, is allowed).
fn segments_cross(a: DVec2, b: DVec2, c: DVec2, d: DVec2) -> bool {
    let sign = |x: Orientation| match x {
        Orientation::CounterClockwise => 1,
        Orientation::Clockwise => -1,
        Orientation::Collinear => 0,
    };
    let o = |p, q, r| sign(Orientation::of(p, q, r));
    let (o1, o2, o3, o4) = (o(a, b, c), o(a, b, d), o(c, d, a), o(c, d, b));
    if o1 * o2 < 0 && o3 * o4 < 0 {
        return true;
    }
    if o1 == 0 && o2 == 0 {
        let u = b - a;
        let (t0, t1) = ((c - a).dot(u), (d - a).dot(u));
        return t0.max(t1) > 0.0 && t0.min(t1) < u.length_squared();
    }
    false
}

#[derive(Clone, Debug)]
struct PairCase {
    e1: (DVec2, DVec2, f64),
    e2: (DVec2, DVec2, f64),
}

impl PairCase {
    /// The two edges if they cross properly (not a polygon's edges, but within the contract of
    /// `solve_edge_pair`, which splits them at the crossing).
    fn crossing_edges(&self) -> Option<(Edge, Edge)> {
        let (t1, h1, m1) = self.e1;
        let (t2, h2, m2) = self.e2;
        let sign = |a, b, c| Orientation::of(a, b, c);
        let proper = sign(t1, h1, t2) != sign(t1, h1, h2)
            && sign(t2, h2, t1) != sign(t2, h2, h1)
            && [
                sign(t1, h1, t2),
                sign(t1, h1, h2),
                sign(t2, h2, t1),
                sign(t2, h2, h1),
            ]
            .iter()
            .all(|&o| o != Orientation::Collinear);
        if !proper {
            return None;
        }
        Some((
            Edge::try_from_points(t1, h1, m1)?,
            Edge::try_from_points(t2, h2, m2)?,
        ))
    }

    fn edges(&self) -> Option<(Edge, Edge)> {
        let (t1, h1, m1) = self.e1;
        let (t2, h2, m2) = self.e2;
        if segments_cross(t1, h1, t2, h2) {
            return None;
        }
        Some((
            Edge::try_from_points(t1, h1, m1)?,
            Edge::try_from_points(t2, h2, m2)?,
        ))
    }
}

/// Friction per edge: mostly 0.05–1.2, with the ends of that range and a tail of high friction
/// (up to 5) where the cones overlap widely.
fn mu() -> impl Strategy<Value = f64> {
    prop_oneof![12 => 0.05f64..1.2, 1 => Just(0.05), 1 => Just(1.2), 2 => 1.2f64..5.0]
}

fn point() -> impl Strategy<Value = DVec2> {
    (-1.0f64..1.0, -1.0f64..1.0).prop_map(|(x, y)| v(x, y))
}

/// A placement: scale 10^[−3, 3], rotation, translation up to 10 × scale.
fn placement() -> impl Strategy<Value = (f64, f64, DVec2)> {
    (-3.0f64..3.0, 0.0f64..std::f64::consts::TAU, point()).prop_map(|(l, r, t)| {
        let s = 10f64.powf(l);
        (s, r, t * 10.0 * s)
    })
}

fn place((s, r, t): (f64, f64, DVec2), p: DVec2) -> DVec2 {
    t + s * DVec2::from_angle(r).rotate(p)
}

fn oriented(a: DVec2, b: DVec2, flip: bool) -> (DVec2, DVec2) {
    if flip {
        (b, a)
    } else {
        (a, b)
    }
}

/// |Δ smaller width| and |Δ larger width| of (smaller, larger) widths against an LP optimum.
fn width_errors((min_width, max_width): (f64, f64), r: &KindOptimum) -> (f64, f64) {
    (
        (min_width - r.min_width).abs(),
        (max_width - r.max_width).abs(),
    )
}

/// The pair of edges a→b (friction m1) and c→d (friction m2), moved by `pl`.
fn placed_pair(pl: (f64, f64, DVec2), [a, b, c, d]: [DVec2; 4], (m1, m2): (f64, f64)) -> PairCase {
    PairCase {
        e1: (place(pl, a), place(pl, b), m1),
        e2: (place(pl, c), place(pl, d), m2),
    }
}

/// Two random segments.
fn generic_pair() -> impl Strategy<Value = PairCase> {
    (point(), point(), mu(), point(), point(), mu(), placement())
        .prop_map(|(a, b, m1, c, d, m2, pl)| placed_pair(pl, [a, b, c, d], (m1, m2)))
}

/// A unit-size segment and one 10⁻⁴ to 1 times as long, somewhere near it.
fn lopsided_pair() -> impl Strategy<Value = PairCase> {
    let short = (0.0f64..std::f64::consts::TAU, -4.0f64..0.0);
    (point(), point(), mu(), point(), short, mu(), placement()).prop_map(
        |(a, b, m1, c, (angle, log_len), m2, pl)| {
            let d = c + 10f64.powf(log_len) * DVec2::from_angle(angle);
            placed_pair(pl, [a, b, c, d], (m1, m2))
        },
    )
}

/// Anti-parallel (or, when `same`, parallel) pairs rotated by `tilt` (0 for exactly parallel).
fn parallel_pair() -> impl Strategy<Value = PairCase> {
    (
        0.05f64..1.0,
        0.05f64..1.0,
        -1.0f64..1.0,
        prop_oneof![0.01f64..1.0, -1.0f64..-0.01, Just(0.5), Just(-0.5)],
        prop_oneof![
            6 => Just(0.0),
            1 => Just(5e-13),
            1 => Just(-3e-12),
            1 => Just(1e-11),
            1 => Just(1e-10),
            1 => Just(-1e-9),
            1 => Just(3e-7),
            1 => Just(-1e-5),
            1 => Just(1e-3)
        ],
        any::<bool>(),
        prop_oneof![5 => Just(false), 1 => Just(true)],
        mu(),
        mu(),
        placement(),
    )
        .prop_map(|(l1, l2, shift, h, tilt, flip, same, m1, m2, pl)| {
            // e1 along +x from (0, 0); e2 at height h, running −x (anti-parallel) or +x.
            let (a, b) = (v(0.0, 0.0), v(l1, 0.0));
            let mid = v(shift, h);
            let half = DVec2::from_angle(tilt).rotate(v(0.5 * l2, 0.0));
            let (c, d) = if same {
                (mid - half, mid + half)
            } else {
                (mid + half, mid - half)
            };
            let (a, b) = oriented(a, b, flip);
            let (c, d) = oriented(c, d, flip);
            placed_pair(pl, [a, b, c, d], (m1, m2))
        })
}

/// Consecutive edges a→b→c of a ring (shared vertex b), in either order and direction.
fn adjacent_pair() -> impl Strategy<Value = PairCase> {
    let (ring, order) = ((point(), point(), point()), (any::<bool>(), any::<bool>()));
    (ring, order, mu(), mu(), placement()).prop_map(|((a, b, c), (swap, flip), m1, m2, pl)| {
        let (a, b, c) = (place(pl, a), place(pl, b), place(pl, c));
        let (first, second) = if flip {
            ((c, b), (b, a))
        } else {
            ((a, b), (b, c))
        };
        let (e1, e2) = ((first.0, first.1, m1), (second.0, second.1, m2));
        if swap {
            PairCase { e1: e2, e2: e1 }
        } else {
            PairCase { e1, e2 }
        }
    })
}

/// T-like pairs: one end of e2 on (or a hair off) the interior of e1.
fn t_pair() -> impl Strategy<Value = PairCase> {
    // Where the foot sits along e1: inside, or within a hair of an end (either side of it),
    // around the 1e-9 relative distance at which the closed form snaps O to the end.
    let near_end = prop_oneof![
        Just(1e-11),
        Just(-1e-11),
        Just(5e-10),
        Just(-5e-10),
        Just(1e-9),
        Just(-1e-9),
        Just(2e-9),
        Just(-2e-9),
        Just(1e-7),
        Just(-1e-7),
        Just(1e-5)
    ];
    let foot = prop_oneof![
        3 => 0.02f64..0.98,
        1 => near_end.clone(),
        1 => near_end.prop_map(|d| 1.0 - d)
    ];
    (
        0.1f64..1.0,
        foot,
        prop_oneof![Just(0.0), Just(1e-12), Just(1e-9), Just(1e-6), Just(1e-3)],
        0.0f64..std::f64::consts::PI,
        0.1f64..1.0,
        any::<bool>(),
        any::<bool>(),
        any::<bool>(),
        mu(),
        mu(),
        placement(),
    )
        .prop_map(|(l1, t, gap, angle, l2, side, flip1, flip2, m1, m2, pl)| {
            let sgn = if side { 1.0 } else { -1.0 };
            let (a, b) = (v(0.0, 0.0), v(l1, 0.0));
            let x = v(t * l1, sgn * gap);
            let y = x + l2 * v(angle.cos(), sgn * angle.sin().max(1e-3));
            let (a, b) = oriented(a, b, flip1);
            let (c, d) = oriented(x, y, flip2);
            PairCase {
                e1: (place(pl, a), place(pl, b), m1),
                e2: (place(pl, c), place(pl, d), m2),
            }
        })
}

/// `cases` test cases, times the factor in `FCGRASP_TEST_SCALE` (default 1) for deeper runs.
fn config(cases: u32) -> Config {
    let factor: f64 = std::env::var("FCGRASP_TEST_SCALE")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(1.0);
    Config {
        cases: ((cases as f64) * factor).max(1.0) as u32,
        failure_persistence: None,
        ..Config::default()
    }
}

/// Counts of the outcomes of one property run.
#[derive(Debug, Default)]
struct Outcomes {
    skipped_crossing: usize,
    none: usize,
    squeeze: usize,
    expand: usize,
    /// Grasps by case of Theorem 2: both regions whole edges, one, neither.
    both_whole: usize,
    one_whole: usize,
    neither_whole: usize,
}

#[derive(Clone, Copy, Debug)]
/// How many of the two regions are whole edges (Theorem 2).
enum TheoremCase {
    Both,
    One,
    Neither,
}

/// Runs `compare_pair` on `cases` pairs from `strategy` and returns what happened.
fn run_pairs(name: &str, strategy: impl Strategy<Value = PairCase>, cases: u32) -> Outcomes {
    run_pairs_of(name, strategy, cases, false)
}

/// As [`run_pairs`]; with `crossing`, only the crossing pairs are compared (the others skipped).
fn run_pairs_of(
    name: &str,
    strategy: impl Strategy<Value = PairCase>,
    cases: u32,
    crossing: bool,
) -> Outcomes {
    use std::cell::RefCell;
    let outcomes = RefCell::new(Outcomes::default());
    let mut runner = proptest::test_runner::TestRunner::new(config(cases));
    let result = runner.run(&strategy, |case| {
        let edges = if crossing {
            case.crossing_edges()
        } else {
            case.edges()
        };
        let Some((e1, e2)) = edges else {
            outcomes.borrow_mut().skipped_crossing += 1;
            return Ok(());
        };
        let kind = compare_pair(&e1, &e2, crossing)?;
        let mut o = outcomes.borrow_mut();
        match kind {
            None => o.none += 1,
            Some((kind, case)) => {
                match kind {
                    GraspKind::Squeeze => o.squeeze += 1,
                    GraspKind::Expand => o.expand += 1,
                }
                match case {
                    TheoremCase::Both => o.both_whole += 1,
                    TheoremCase::One => o.one_whole += 1,
                    TheoremCase::Neither => o.neither_whole += 1,
                }
            }
        }
        Ok(())
    });
    if let Err(e) = result {
        panic!("{name}: {e}");
    }
    let o = outcomes.into_inner();
    eprintln!("{name}: {o:?}");
    o
}

#[test]
fn closed_form_matches_lp_on_generic_pairs() {
    let o = run_pairs("generic", generic_pair(), 20000);
    // The sample must exercise both kinds, the no-grasp branches and every case of Theorem 2.
    assert!(
        o.squeeze > 1500 && o.expand > 1500 && o.none > 1500,
        "{o:?}"
    );
    assert!(
        o.both_whole > 30 && o.one_whole > 150 && o.neither_whole > 2000,
        "{o:?}"
    );
}

#[test]
fn closed_form_matches_lp_on_pairs_of_very_different_lengths() {
    let o = run_pairs("lopsided", lopsided_pair(), 5000);
    assert!(o.squeeze > 500 && o.expand > 500 && o.none > 500, "{o:?}");
    // A short edge often fits whole into the cone: cases (1), (2) and (3) of Theorem 2.
    assert!(o.both_whole > 20 && o.one_whole > 300, "{o:?}");
}

#[test]
fn closed_form_matches_lp_on_parallel_and_near_parallel_pairs() {
    let o = run_pairs("parallel", parallel_pair(), 6000);
    assert!(o.squeeze > 300 && o.expand > 300 && o.none > 100, "{o:?}");
}

#[test]
fn closed_form_matches_lp_on_adjacent_pairs() {
    let o = run_pairs("adjacent", adjacent_pair(), 6000);
    assert!(o.squeeze > 200 && o.none > 200, "{o:?}");
}

#[test]
fn closed_form_matches_lp_on_t_like_pairs() {
    let o = run_pairs("t-like", t_pair(), 8000);
    assert!(o.squeeze > 200 && o.expand > 200 && o.none > 200, "{o:?}");
}

// ---------------------------------------------------------------------------------------------
// Whole polygons: the planner (both search methods) against the LP over every edge pair.

/// The LP's optimum for every edge pair i < j and kind with s* > 0.
struct PolygonReference {
    /// (i, j, optimum) for every pair and kind the LP finds a region pair of positive width on.
    entries: Vec<(usize, usize, KindOptimum)>,
}

impl PolygonReference {
    fn new(polygon: &Polygon) -> PolygonReference {
        let edges = polygon.edges();
        let mut entries = Vec::new();
        for i in 0..edges.len() {
            for j in i + 1..edges.len() {
                let r = reference_pair(&edges[i], &edges[j]);
                for k in [r.squeeze, r.expand].into_iter().flatten() {
                    if k.min_width > 0.0 {
                        entries.push((i, j, k));
                    }
                }
            }
        }
        PolygonReference { entries }
    }

    fn find(&self, i: usize, j: usize, kind: GraspKind) -> Option<KindOptimum> {
        self.entries
            .iter()
            .find(|(a, b, k)| (*a, *b, k.kind) == (i, j, kind))
            .map(|e| e.2)
    }
}

/// Checks one plan against the reference: completeness per pair and kind, widths, ranking,
/// force closure of every returned region pair by the independent check.
fn check_plan(
    polygon: &Polygon,
    reference: &PolygonReference,
    method: SearchMethod,
) -> Result<usize, TestCaseError> {
    let scale = polygon.scale();
    let tol = MIN_WIDTH_REL * scale;
    let edges = polygon.edges();
    let n = edges.len();
    let options = every_grasp(n, method);
    let result = plan(polygon, &options);
    prop_assert_eq!(
        result.stats.rejected_by_verification,
        0,
        "{:?}: verification rejected grasps",
        method
    );
    // Correctness: each grasp is force-closure by the independent check and matches the LP.
    for g in &result.grasps {
        let [c0, c1] = g.contacts;
        prop_assert!(
            c0.edge < c1.edge,
            "contacts not in planning-index order: {g:?}"
        );
        let (ei, ej) = (&edges[c0.edge], &edges[c1.edge]);
        prop_assert_eq!((c0.ring, c1.ring), (ei.ring, ej.ring));
        prop_assert_eq!((c0.friction, c1.friction), (ei.friction, ej.friction));
        let regions = check_grasp(g, edges, 1e-9 * scale);
        prop_assert!(
            regions.is_ok(),
            "{method:?}: grasp {g:?} fails the independent check: {}",
            regions.unwrap_err()
        );
        match reference.find(c0.edge, c1.edge, g.kind) {
            Some(r) => {
                let (dmin, dmax) = width_errors((g.min_width(), g.max_width()), &r);
                prop_assert!(
                    dmin <= WIDTH_REL * scale && dmax <= WIDTH_REL * scale,
                    "{method:?}: pair ({}, {}) widths ({:e}, {:e}) vs LP ({:e}, {:e}), scale {scale:e}",
                    c0.edge,
                    c1.edge,
                    g.min_width(),
                    g.max_width(),
                    r.min_width,
                    r.max_width
                );
            }
            None => prop_assert!(
                g.min_width() <= tol + BAND_REL * scale,
                "{method:?}: grasp {g:?} on a pair and kind where the LP finds nothing"
            ),
        }
    }
    // Completeness: every pair and kind with s* > tol (clear of the band) is reported.
    for &(i, j, r) in &reference.entries {
        let found = result
            .grasps
            .iter()
            .any(|g| (g.contacts[0].edge, g.contacts[1].edge, g.kind) == (i, j, r.kind));
        if r.min_width > tol + BAND_REL * scale {
            prop_assert!(
                found,
                "{method:?}: misses pair ({i}, {j}) {r:?}; scale {scale:e}"
            );
        }
    }
    // Ranking: the k-th smaller width equals the LP's k-th largest smaller width.
    let mut lp_mins: Vec<f64> = reference
        .entries
        .iter()
        .map(|e| e.2.min_width)
        .filter(|&w| w > tol)
        .collect();
    lp_mins.sort_by(|a, b| b.total_cmp(a));
    let planner_mins: Vec<f64> = result.grasps.iter().map(|g| g.min_width()).collect();
    for w in planner_mins.windows(2) {
        prop_assert!(
            w[0] >= w[1],
            "{method:?}: grasps not ranked by smaller width: {planner_mins:?}"
        );
    }
    for (k, (a, b)) in planner_mins.iter().zip(&lp_mins).enumerate() {
        prop_assert!(
            (a - b).abs() <= WIDTH_REL * scale,
            "{method:?}: rank {k}: {a:e} vs LP {b:e}"
        );
    }
    if let Some(best) = result.grasps.first() {
        // The best grasp's larger width is the best among the LP's near-ties at the top.
        let top = lp_mins[0];
        let max_at_top = reference
            .entries
            .iter()
            .filter(|e| e.2.min_width >= top - WIDTH_REL * scale)
            .map(|e| e.2.max_width)
            .fold(f64::NEG_INFINITY, f64::max);
        prop_assert!(
            best.max_width() <= max_at_top + WIDTH_REL * scale,
            "{method:?}: best {best:?} vs LP {max_at_top:e}"
        );
    } else {
        prop_assert!(
            lp_mins.iter().all(|&w| w <= tol + BAND_REL * scale),
            "{method:?}: no grasp, LP finds {lp_mins:?}"
        );
    }
    Ok(result.grasps.len())
}

/// Each contact names the input ring and input edge (as given, before normalisation) its start
/// lies on, runs in that input edge's direction, and carries that edge's friction.
fn check_input_terms(
    polygon: &Polygon,
    rings: &[Vec<DVec2>],
    friction: &dyn Fn(usize, usize) -> f64,
    grasps: &[fcgrasp::planar::Grasp],
) -> Result<(), TestCaseError> {
    let tol = 1e-9 * polygon.scale();
    for g in grasps {
        for c in &g.contacts {
            let ring = &rings[c.ring];
            prop_assert!(c.input_edge < ring.len(), "{c:?}");
            let (a, b) = (ring[c.input_edge], ring[(c.input_edge + 1) % ring.len()]);
            let e = Edge::try_from_points(a, b, 0.0).unwrap();
            let d = support::closure::distance_to_edge(&e, c.start);
            prop_assert!(
                d <= tol,
                "start of {c:?} is {d:e} off input edge {} ({a:?} → {b:?})",
                c.input_edge
            );
            if c.width() > tol {
                prop_assert!(
                    (c.end - c.start).dot(b - a) > 0.0,
                    "{c:?} runs against input edge {a:?} → {b:?}"
                );
            }
            prop_assert_eq!(c.friction, friction(c.ring, c.input_edge), "{:?}", c);
        }
    }
    Ok(())
}

#[test]
fn planner_matches_lp_on_random_polygons_with_holes() {
    use std::cell::Cell;
    let (polygons, grasps, edges) = (Cell::new(0usize), Cell::new(0usize), Cell::new(0usize));
    let (with_holes, expands) = (Cell::new(0usize), Cell::new(0usize));
    let mut runner = proptest::test_runner::TestRunner::new(config(256));
    let result = runner.run(&polygon_spec(20), |spec| {
        let polygon = spec.polygon();
        let reference = PolygonReference::new(&polygon);
        let found = check_plan(&polygon, &reference, SearchMethod::Exhaustive)?;
        check_plan(&polygon, &reference, SearchMethod::Pruned)?;
        // Small K (where the pruned search actually prunes) and kind filters: both methods
        // return the same ranked grasps, the first K of the full ranking, with the LP's widths.
        let n = polygon.edges().len();
        let full = plan(
            &polygon,
            &PlanOptions {
                top_k: n * n,
                method: SearchMethod::Exhaustive,
                ..PlanOptions::default()
            },
        );
        let input = spec.input_rings(|p| p);
        let friction = |r: usize, k: usize| match spec.uniform {
            Some(mu) => mu,
            None => {
                std::iter::once(&spec.outer)
                    .chain(&spec.holes)
                    .nth(r)
                    .unwrap()
                    .friction[k]
            }
        };
        check_input_terms(&polygon, &input, &friction, &full.grasps)?;
        for kinds in [KindFilter::All, KindFilter::Squeeze, KindFilter::Expand] {
            let admitted: Vec<_> = full
                .grasps
                .iter()
                .filter(|g| kinds.admits(g.kind))
                .copied()
                .collect();
            let mut lp: Vec<f64> = reference
                .entries
                .iter()
                .filter(|e| {
                    kinds.admits(e.2.kind) && e.2.min_width > MIN_WIDTH_REL * polygon.scale()
                })
                .map(|e| e.2.min_width)
                .collect();
            lp.sort_by(|a, b| b.total_cmp(a));
            for top_k in [1, 3, 10] {
                let opts = PlanOptions {
                    top_k,
                    kinds,
                    ..PlanOptions::default()
                };
                let a = plan(
                    &polygon,
                    &PlanOptions {
                        method: SearchMethod::Exhaustive,
                        ..opts
                    },
                )
                .grasps;
                let b = plan(
                    &polygon,
                    &PlanOptions {
                        method: SearchMethod::Pruned,
                        ..opts
                    },
                )
                .grasps;
                prop_assert_eq!(&a, &b, "top {} of {:?}", top_k, kinds);
                let expected = &admitted[..admitted.len().min(top_k)];
                prop_assert_eq!(a.as_slice(), expected, "top {} of {:?}", top_k, kinds);
                for (k, g) in a.iter().enumerate() {
                    prop_assert!(kinds.admits(g.kind));
                    if let Some(w) = lp.get(k) {
                        prop_assert!(
                            (g.min_width() - w).abs() <= WIDTH_REL * polygon.scale(),
                            "top {top_k} of {kinds:?}, rank {k}"
                        );
                    }
                }
            }
        }
        polygons.set(polygons.get() + 1);
        with_holes.set(with_holes.get() + usize::from(polygon.rings().len() > 1));
        expands.set(
            expands.get()
                + reference
                    .entries
                    .iter()
                    .filter(|e| e.2.kind == GraspKind::Expand)
                    .count(),
        );
        grasps.set(grasps.get() + found);
        edges.set(edges.get() + polygon.edges().len());
        Ok(())
    });
    if let Err(e) = result {
        panic!("{e}");
    }
    eprintln!(
        "polygons: {} ({} with holes), planning edges: {}, grasps compared: {}, LP expand optima: {}",
        polygons.get(),
        with_holes.get(),
        edges.get(),
        grasps.get(),
        expands.get()
    );
    assert!(
        grasps.get() > 2000 && with_holes.get() > 100 && expands.get() > 200,
        "too small a sample"
    );
}

#[test]
fn closed_form_matches_lp_on_crossing_pairs() {
    // Crossing segments cannot come from a valid polygon, but `solve_edge_pair` accepts them. The
    // corner LP needs no splitting: a region straddling the other edge's line would put the
    // fingers' segment on both sides of that edge, so the LP never returns one.
    let o = run_pairs_of("crossing", generic_pair(), 12000, true);
    assert!(o.squeeze > 200 && o.expand > 200 && o.none > 200, "{o:?}");
}
