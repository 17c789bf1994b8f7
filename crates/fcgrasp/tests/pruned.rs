//! The pruned search returns exactly the exhaustive search's ranked top-K, ties included, for any
//! thread count.

use fcgrasp::planar::{plan, Friction, Plan, PlanOptions, Polygon};
use fcgrasp::{DVec2, Gripper, KindFilter, Ranking, SearchMethod};
use proptest::prelude::*;

fn run(poly: &Polygon, k: usize, kinds: KindFilter, method: SearchMethod, threads: usize) -> Plan {
    run_with(
        poly,
        PlanOptions {
            top_k: k,
            kinds,
            method,
            ..PlanOptions::default()
        },
        threads,
    )
}

fn run_with(poly: &Polygon, options: PlanOptions, threads: usize) -> Plan {
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(threads)
        .build()
        .unwrap();
    pool.install(|| plan(poly, &options))
}

/// Asserts grasp-for-grasp equality (kind, edges, widths to 1e-12 relative, region ends).
fn assert_same(poly: &Polygon, a: &Plan, b: &Plan) {
    assert_eq!(a.grasps.len(), b.grasps.len(), "different counts");
    let tol = 1e-12 * poly.scale();
    for (x, y) in a.grasps.iter().zip(&b.grasps) {
        assert_eq!(x.kind, y.kind);
        assert_eq!(
            [x.contacts[0].edge, x.contacts[1].edge],
            [y.contacts[0].edge, y.contacts[1].edge]
        );
        assert!((x.min_width() - y.min_width()).abs() <= tol);
        assert!((x.max_width() - y.max_width()).abs() <= tol);
        for c in 0..2 {
            assert!((x.contacts[c].start - y.contacts[c].start).length() <= tol);
            assert!((x.contacts[c].end - y.contacts[c].end).length() <= tol);
        }
    }
    assert_eq!(a.stats.rejected_by_verification, 0);
    assert_eq!(b.stats.rejected_by_verification, 0);
}

fn check_all(poly: &Polygon, ks: &[usize]) {
    for &k in ks {
        for kinds in [KindFilter::All, KindFilter::Expand] {
            let reference = run(poly, k, kinds, SearchMethod::Exhaustive, 2);
            let one = run(poly, k, kinds, SearchMethod::Pruned, 1);
            let two = run(poly, k, kinds, SearchMethod::Pruned, 2);
            assert_same(poly, &reference, &one);
            assert_same(poly, &reference, &two);
            // Deterministic work too, whatever the thread count.
            assert_eq!(one.stats.pairs_evaluated, two.stats.pairs_evaluated);
            assert!(one.stats.pairs_evaluated <= reference.stats.pairs_evaluated);
        }
    }
}

/// A star-shaped ring around `centre` with the given radii (one vertex per radius).
fn star_ring(centre: DVec2, radii: &[f64], phase: f64) -> Vec<DVec2> {
    let n = radii.len();
    (0..n)
        .map(|i| {
            let t = phase + std::f64::consts::TAU * i as f64 / n as f64;
            centre + radii[i] * DVec2::new(t.cos(), t.sin())
        })
        .collect()
}

prop_compose! {
    /// Non-convex star polygon (radii 0.6..1.0) with up to three small holes inside radius 0.5,
    /// per-edge friction (some exactly zero) and random ring orientations.
    fn random_polygon()(
        outer_radii in prop::collection::vec(0.6f64..1.0, 6..40),
        holes in prop::collection::vec((prop::collection::vec(0.5f64..1.0, 3..10), 0.0f64..1.0), 0..3),
        mus in prop::collection::vec(prop_oneof![Just(0.0), 0.05f64..1.2], 120),
        reverse in prop::collection::vec(any::<bool>(), 4),
        uniform in any::<bool>(),
        phase in 0.0f64..6.3,
    ) -> Polygon {
        let mut outer = star_ring(DVec2::ZERO, &outer_radii, phase);
        if reverse[0] { outer.reverse(); }
        // Holes sit in disjoint sectors of the disk of radius 0.5, each of radius ≤ 0.12.
        let mut hole_rings = Vec::new();
        for (h, (radii, spin)) in holes.iter().enumerate() {
            let a = std::f64::consts::TAU * h as f64 / 3.0;
            let centre = 0.3 * DVec2::new(a.cos(), a.sin());
            let scaled: Vec<f64> = radii.iter().map(|r| 0.12 * r).collect();
            let mut ring = star_ring(centre, &scaled, *spin);
            if reverse[1 + h] { ring.reverse(); }
            hole_rings.push(ring);
        }
        let friction = if uniform {
            Friction::Uniform(mus[0].max(0.3))
        } else {
            let mut it = mus.iter().copied().cycle();
            Friction::PerEdge {
                outer: outer.iter().map(|_| it.next().unwrap()).collect(),
                holes: hole_rings.iter().map(|r| r.iter().map(|_| it.next().unwrap()).collect()).collect(),
            }
        };
        Polygon::try_new(outer, hole_rings, friction).expect("generated polygons are valid")
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(256))]

    #[test]
    fn pruned_equals_exhaustive_on_random_polygons(poly in random_polygon()) {
        check_all(&poly, &[1, 5, 50]);
    }

    /// Under every ranking and with gripper limits, the pruned search is still exact.
    #[test]
    fn pruned_equals_exhaustive_under_rankings_and_gripper_limits(
        poly in random_polygon(),
        rank in prop_oneof![Just(Ranking::Width), Just(Ranking::Epsilon), Just(Ranking::MuRequired), Just(Ranking::AxisOffset)],
        max_ap in prop::option::of(0.5f64..2.5),
        min_ap in prop::option::of(0.0f64..0.5),
        radius in prop_oneof![Just(0.0), 0.0f64..0.1],
        reachable_only in any::<bool>(),
        k in prop_oneof![Just(1usize), Just(5), Just(50)],
    ) {
        let gripper = Gripper::try_new(max_ap, min_ap, Some(radius)).unwrap();
        let opts = PlanOptions { top_k: k, rank, gripper, reachable_only, ..PlanOptions::default() };
        let reference = run_with(&poly, PlanOptions { method: SearchMethod::Exhaustive, ..opts }, 2);
        let one = run_with(&poly, opts, 1);
        let two = run_with(&poly, opts, 2);
        prop_assert_eq!(&reference.grasps, &one.grasps);
        prop_assert_eq!(&reference.grasps, &two.grasps);
        prop_assert_eq!(one.stats.pairs_evaluated, two.stats.pairs_evaluated);
        prop_assert_eq!(reference.stats.rejected_by_verification, 0);
    }
}

#[test]
fn regular_polygon_all_edges_equal() {
    let radii = vec![1.0; 64];
    let poly = Polygon::try_new(
        star_ring(DVec2::ZERO, &radii, 0.1),
        vec![],
        Friction::Uniform(0.4),
    )
    .unwrap();
    check_all(&poly, &[1, 5, 50]);
    // Many ties: the opposite-edge pairs of a regular 64-gon all have the same widths.
    let top = run(&poly, 5, KindFilter::All, SearchMethod::Pruned, 2);
    let w = top.grasps[0].min_width();
    assert!(top.grasps.iter().all(|g| (g.min_width() - w).abs() < 1e-12));
}

#[test]
fn comb_with_many_parallel_teeth() {
    // Base bar 0 ≤ y ≤ 1, teeth of width 1 and height 4 every 2 units.
    let teeth = 12;
    let w = 2.0 * teeth as f64 - 1.0;
    let mut outer = vec![DVec2::new(0.0, 0.0), DVec2::new(w, 0.0)];
    for t in (0..teeth).rev() {
        let x = 2.0 * t as f64;
        outer.push(DVec2::new(x + 1.0, 5.0));
        outer.push(DVec2::new(x, 5.0));
        if t > 0 {
            outer.push(DVec2::new(x, 1.0));
            outer.push(DVec2::new(x - 1.0, 1.0));
        }
    }
    let poly = Polygon::try_new(outer, vec![], Friction::Uniform(0.5)).unwrap();
    check_all(&poly, &[1, 5, 50]);
}

#[test]
fn k_zero_and_tiny_polygons() {
    let tri = Polygon::try_from_arrays(&[[0.0, 0.0], [1.0, 0.0], [0.0, 1.0]], &[], 0.5).unwrap();
    assert!(run(&tri, 0, KindFilter::All, SearchMethod::Pruned, 1)
        .grasps
        .is_empty());
    check_all(&tri, &[1, 5]);
}

#[test]
fn a_time_limit_that_has_passed_returns_an_incomplete_plan() {
    let blob = fcgrasp::planar::shapes::NoisyBlob::new(500, 4)
        .generate()
        .unwrap()
        .to_polygon(0.5)
        .unwrap();
    for method in [SearchMethod::Exhaustive, SearchMethod::Pruned] {
        let with = |time_limit| {
            plan(
                &blob,
                &PlanOptions {
                    method,
                    time_limit,
                    ..PlanOptions::default()
                },
            )
        };
        let stopped = with(Some(std::time::Duration::ZERO));
        assert!(!stopped.stats.complete, "{method:?}");
        if method == SearchMethod::Pruned {
            assert_eq!(stopped.stats.pairs_evaluated, 0);
        }
        assert!(stopped.grasps.is_empty(), "{method:?}");
        let (full, unlimited) = (with(Some(std::time::Duration::from_secs(3600))), with(None));
        assert!(full.stats.complete && unlimited.stats.complete);
        assert_eq!(full.grasps, unlimited.grasps);
    }
}
