//! Sphere-finger reachability on meshes: known verdicts on slotted prisms and boxes, and every
//! sweep of every planned grasp on several meshes against a brute-force sampled reference
//! (dense points along the centre path, point–triangle distances to every triangle, computed
//! by projection onto the plane here, not by the library's Voronoi-region code).

use fcgrasp::spatial::shapes::{
    convex_hull, cuboid, extrude, extrude_frame, noisy_sphere, transform, RawMesh,
};
use fcgrasp::spatial::{check_reach, grasp_sweeps, Obstacles, Reach, Sweep};
use fcgrasp::spatial::{
    plan, ContactRegion, FaceOptions, FaceSet, Grasp, MeshOptions, PlanOptions, TriangleMesh,
};
use fcgrasp::Region;
use fcgrasp::{GraspKind, Gripper};
use glam::{DMat3, DVec2, DVec3};

fn pts(p: &[[f64; 2]]) -> Vec<DVec2> {
    p.iter().map(|&[x, y]| DVec2::new(x, y)).collect()
}

fn mesh_and_grasps(raw: &RawMesh, mu: f64, top_k: usize) -> (TriangleMesh, Vec<Grasp>) {
    let mesh = TriangleMesh::try_new(raw.0.clone(), raw.1.clone(), MeshOptions::default()).unwrap();
    let faces = FaceSet::build(&mesh, &FaceOptions::uniform(mu)).unwrap();
    let plan = plan(
        &faces,
        &PlanOptions {
            top_k,
            ..PlanOptions::default()
        },
    );
    assert_eq!(plan.stats.rejected_by_verification, 0);
    (mesh, plan.grasps)
}

fn fingers(r: f64) -> Gripper {
    Gripper::try_with_finger_radius(r).unwrap()
}

/// `check_reach`, and for a blocked verdict the brute-force check that the reported
/// triangle comes within r of a sweep of that finger (the faces here are exactly planar, so the
/// checked sweeps are those of `grasp_sweeps`).
fn reach(obstacles: &Obstacles, r: f64, g: &Grasp) -> Reach {
    let verdict = check_reach(obstacles, &fingers(r), g.kind, &g.contacts);
    if let Reach::Blocked(o) = verdict {
        let tri = obstacles.triangles()[o.triangle];
        let near = grasp_sweeps(obstacles.scale(), &fingers(r), g.kind, &g.contacts)
            .iter()
            .filter(|s| s.finger == o.finger)
            .map(|s| sampled_clearance(s, tri))
            .fold(f64::INFINITY, f64::min);
        assert!(
            near < r + 1e-11 * obstacles.scale(),
            "{o:?} is {near} from the paths, r = {r}"
        );
        assert!(point_triangle_distance(o.point, tri) < 1e-9 * obstacles.scale());
    }
    verdict
}

/// Distance from `p` to the triangle, independently of the library: the foot of the
/// perpendicular on the plane if it lies inside (all three edge cross products agree with the
/// normal), else the nearest of the three edges.
fn point_triangle_distance(p: DVec3, [a, b, c]: [DVec3; 3]) -> f64 {
    let n = (b - a).cross(c - a).normalize();
    let foot = p - n.dot(p - a) * n;
    let inside = [(a, b), (b, c), (c, a)]
        .iter()
        .all(|&(u, v)| (v - u).cross(foot - u).dot(n) >= 0.0);
    if inside {
        return n.dot(p - a).abs();
    }
    [(a, b), (b, c), (c, a)]
        .iter()
        .map(|&(u, v)| {
            let t = ((p - u).dot(v - u) / (v - u).length_squared()).clamp(0.0, 1.0);
            p.distance(u + t * (v - u))
        })
        .fold(f64::INFINITY, f64::min)
}

/// Samples per sweep of the reference.
const SAMPLES: usize = 2000;

/// Clearance of the sweep to the triangle: the smallest distance over `SAMPLES + 1` evenly
/// spaced centre positions, refined by golden-section search between the neighbours of the
/// best sample (the distance to a convex set is convex along a line, so its minimum lies
/// there).
fn sampled_clearance(sweep: &Sweep, tri: [DVec3; 3]) -> f64 {
    let at = |t: f64| point_triangle_distance(sweep.from.lerp(sweep.to, t), tri);
    let (best, mut min) = (0..=SAMPLES)
        .map(|i| (i, at(i as f64 / SAMPLES as f64)))
        .fold((0, f64::INFINITY), |a, b| if b.1 < a.1 { b } else { a });
    let step = 1.0 / SAMPLES as f64;
    let (mut lo, mut hi) = ((best as f64 - 1.0) * step, (best as f64 + 1.0) * step);
    let (lo0, hi0) = (lo.max(0.0), hi.min(1.0));
    lo = lo0;
    hi = hi0;
    let g = 0.5 * (5f64.sqrt() - 1.0);
    for _ in 0..80 {
        let (x1, x2) = (hi - g * (hi - lo), lo + g * (hi - lo));
        let (f1, f2) = (at(x1), at(x2));
        min = min.min(f1).min(f2);
        if f1 < f2 {
            hi = x2;
        } else {
            lo = x1;
        }
    }
    min
}

/// The prism over a C: [0, 3]² with the slot [1, 3] × [1, 2] (width 1, open towards +x and
/// through in z), height `h`.
fn c_prism(h: f64) -> RawMesh {
    extrude(
        &pts(&[
            [0.0, 0.0],
            [3.0, 0.0],
            [3.0, 1.0],
            [1.0, 1.0],
            [1.0, 2.0],
            [3.0, 2.0],
            [3.0, 3.0],
            [0.0, 3.0],
        ]),
        h,
    )
}

/// The face a contact lies on, for the C prism of height `h`.
#[derive(Clone, Copy, Debug, PartialEq)]
enum CFace {
    /// A face on the bounding box of the prism (the object lies on one side of its plane).
    Outer,
    /// Slot wall y = 1 or y = 2 (normal ±y, inside the slot).
    SlotWall,
    /// Slot bottom x = 1.
    SlotBottom,
}

fn c_face(c: &ContactRegion, h: f64) -> CFace {
    let p = c.midpoint();
    let near = |a: f64, b: f64| (a - b).abs() < 1e-9;
    if (near(c.normal.y.abs(), 1.0) && (near(p.y, 1.0) || near(p.y, 2.0))) && p.x > 1.0 {
        CFace::SlotWall
    } else if near(c.normal.x, 1.0) && near(p.x, 1.0) {
        CFace::SlotBottom
    } else {
        let on_box = near(p.x, 0.0)
            || near(p.x, 3.0)
            || near(p.y, 0.0)
            || near(p.y, 3.0)
            || near(p.z, 0.0)
            || near(p.z, h);
        assert!(on_box, "unexpected face {c:?}");
        CFace::Outer
    }
}

#[test]
fn c_prism_slot_grasps_need_a_finger_that_fits() {
    let h = 2.0;
    let (mesh, grasps) = mesh_and_grasps(&c_prism(h), 0.5, 1000);
    let obstacles = Obstacles::from_mesh(&mesh);
    let (mut outer, mut slot_squeeze, mut slot_expand, mut bottom) = (0, 0, 0, 0);
    for g in &grasps {
        let faces = g.contacts.each_ref().map(|c| c_face(c, h));
        match (g.kind, faces) {
            (GraspKind::Squeeze, [CFace::Outer, CFace::Outer]) => {
                // The object lies on the inner side of both contact planes and the fingers
                // close from outside: free for any finger size.
                outer += 1;
                for r in [0.0, 0.1, 0.3, 0.6, 2.0] {
                    assert_eq!(reach(&obstacles, r, g), Reach::Reachable, "r = {r}: {g:?}");
                }
            }
            (
                GraspKind::Squeeze,
                [CFace::SlotWall, CFace::Outer] | [CFace::Outer, CFace::SlotWall],
            ) => {
                // Closing across the slot from outside passes through the opposite arm.
                slot_squeeze += 1;
                let k = if faces[0] == CFace::SlotWall { 0 } else { 1 };
                let wall_y = g.contacts[k].midpoint().y;
                for r in [0.0, 0.1, 0.3, 0.6] {
                    let Reach::Blocked(o) = reach(&obstacles, r, g) else {
                        panic!("r = {r}: squeeze across the slot reached {g:?}")
                    };
                    // The finger on the slot wall, first stopped by the other arm (across the
                    // slot from its wall; the finger's far side at r = 0.6).
                    assert_eq!(o.finger, k, "r = {r}: {o:?}");
                    let beyond = if wall_y < 1.5 {
                        o.point.y >= 2.0 - 1e-9
                    } else {
                        o.point.y <= 1.0 + 1e-9
                    };
                    assert!(beyond, "r = {r}: {o:?} for the wall y = {wall_y}");
                }
            }
            (GraspKind::Expand, [CFace::SlotWall, CFace::SlotWall]) => {
                // Fingers start at the axis midpoint in the slot (width 1) and move apart.
                slot_expand += 1;
                for r in [0.0, 0.1, 0.3, 0.45] {
                    assert_eq!(reach(&obstacles, r, g), Reach::Reachable, "r = {r}: {g:?}");
                }
                for r in [0.55, 0.6, 1.0] {
                    let Reach::Blocked(o) = reach(&obstacles, r, g) else {
                        panic!("r = {r}: a sphere wider than the slot fitted in it: {g:?}")
                    };
                    // Hits a slot wall.
                    assert!(
                        (o.point.y - 1.0).abs() < 1e-9 || (o.point.y - 2.0).abs() < 1e-9,
                        "{o:?}"
                    );
                }
            }
            (
                GraspKind::Squeeze,
                [CFace::SlotBottom, CFace::Outer] | [CFace::Outer, CFace::SlotBottom],
            ) => {
                // One finger comes in through the slot mouth: point fingers pass, a sphere wider
                // than the slot does not.
                bottom += 1;
                assert_eq!(reach(&obstacles, 0.0, g), Reach::Reachable, "{g:?}");
                assert!(!reach(&obstacles, 0.6, g).is_reachable(), "{g:?}");
            }
            other => panic!("unclassified grasp {other:?}: {g:?}"),
        }
        // Whatever the class: a sphere that cannot fit the slot never reaches a slot wall.
        if faces.contains(&CFace::SlotWall) {
            assert!(!reach(&obstacles, 0.6, g).is_reachable());
        }
    }
    assert!(
        outer > 0 && slot_squeeze > 0 && slot_expand > 0 && bottom > 0,
        "{outer} {slot_squeeze} {slot_expand} {bottom}"
    );
}

/// A U-shaped prism: block [0, 2 + w] × [0, 4] × [0, 3] with the slot [1, 1 + w] × [1, 4] open
/// towards +y (and through in z).
fn u_prism(w: f64) -> RawMesh {
    extrude(
        &pts(&[
            [0.0, 0.0],
            [2.0 + w, 0.0],
            [2.0 + w, 4.0],
            [1.0 + w, 4.0],
            [1.0 + w, 1.0],
            [1.0, 1.0],
            [1.0, 4.0],
            [0.0, 4.0],
        ]),
        3.0,
    )
}

#[test]
fn u_slot_expand_grasps_fit_fingers_narrower_than_the_slot() {
    for w in [0.6, 1.0, 1.5] {
        let (mesh, grasps) = mesh_and_grasps(&u_prism(w), 0.5, 1000);
        let obstacles = Obstacles::from_mesh(&mesh);
        let in_slot: Vec<_> = grasps
            .iter()
            .filter(|g| {
                g.kind == GraspKind::Expand
                    && g.contacts.iter().all(|c| {
                        let x = c.midpoint().x;
                        c.normal.x.abs() > 0.999
                            && ((x - 1.0).abs() < 1e-9 || (x - 1.0 - w).abs() < 1e-9)
                    })
            })
            .collect();
        assert!(!in_slot.is_empty(), "w = {w}");
        for g in in_slot {
            // The regions stay clear of the slot floor y = 1 by more than the radii used.
            let floor = g
                .contacts
                .iter()
                .flat_map(|c| c.ends())
                .map(|p| p.y - 1.0)
                .fold(f64::INFINITY, f64::min);
            assert!(floor > 0.6 * w, "w = {w}: {g:?}");
            for f in [0.0, 0.5, 0.9, 0.99] {
                let r = f * 0.5 * w;
                assert_eq!(
                    reach(&obstacles, r, g),
                    Reach::Reachable,
                    "w = {w}, r = {r}"
                );
            }
            for f in [1.01, 1.1, 1.5] {
                let r = f * 0.5 * w;
                assert!(!reach(&obstacles, r, g).is_reachable(), "w = {w}, r = {r}");
            }
        }
    }
}

#[test]
fn cube_is_reachable_from_outside_also_at_a_corner() {
    let rot = DMat3::from_axis_angle(DVec3::new(0.3, -0.5, 0.8).normalize(), 0.7);
    let raw = transform(
        &cuboid(DVec3::new(1.0, 2.0, 1.5)),
        rot,
        DVec3::new(4.0, -1.0, 2.0),
    );
    for mu in [0.3, 0.5, 1.2] {
        let (mesh, grasps) = mesh_and_grasps(&raw, mu, 100);
        assert!(!grasps.is_empty());
        let obstacles = Obstacles::from_mesh(&mesh);
        for g in &grasps {
            for r in [0.0, 0.01, 0.2, 1.0] {
                assert_eq!(
                    reach(&obstacles, r, g),
                    Reach::Reachable,
                    "μ = {mu}, r = {r}"
                );
            }
        }
    }
    // Regions ending on cube corners: across the cube's body diagonal, bottom to top face.
    let (mesh, _) = mesh_and_grasps(&cuboid(DVec3::ONE), 0.5, 1);
    let obstacles = Obstacles::from_mesh(&mesh);
    let bottom = ContactRegion {
        shell: 0,
        face: 0,
        piece: 0,
        triangles: vec![0, 1],
        start: DVec3::ZERO,
        end: DVec3::new(0.5, 0.5, 0.0),
        normal: DVec3::NEG_Z,
        friction: 0.5,
    };
    let top = ContactRegion {
        start: DVec3::new(0.5, 0.5, 1.0),
        end: DVec3::ONE,
        normal: DVec3::Z,
        triangles: vec![2, 3],
        ..bottom.clone()
    };
    let contacts = [bottom, top];
    for r in [0.0, 0.05, 0.5] {
        assert_eq!(
            check_reach(&obstacles, &fingers(r), GraspKind::Squeeze, &contacts),
            Reach::Reachable,
            "r = {r}"
        );
    }
}

/// Counts of the sampled-reference comparison.
#[derive(Default, Debug)]
struct Tally {
    sweeps: usize,
    blocked: usize,
    /// Sampled clearance within rounding (10⁻¹¹·scale) of r: no verdict.
    close: usize,
}

fn compare_sweep(name: &str, obstacles: &Obstacles, sweep: &Sweep, r: f64, tally: &mut Tally) {
    let scale = obstacles.scale();
    let tris = obstacles.triangles();
    let clearance: Vec<f64> = tris.iter().map(|t| sampled_clearance(sweep, *t)).collect();
    let min = clearance.iter().copied().fold(f64::INFINITY, f64::min);
    // Rounding of both computations, far below the δ = 10⁻⁹·scale margin of the sweep ends.
    let slack = 1e-11 * scale;
    let exact = obstacles.sweep_obstacle(sweep, r);
    tally.sweeps += 1;
    if let Some(o) = exact {
        tally.blocked += 1;
        // The reported triangle does come within r of the path, and the point is on it.
        assert!(
            clearance[o.triangle] - slack < r,
            "{name}: obstacle {o:?} is {} away, r = {r}",
            clearance[o.triangle]
        );
        assert!(point_triangle_distance(o.point, tris[o.triangle]) < 1e-9 * scale);
    }
    if min < r - slack {
        assert!(
            exact.is_some(),
            "{name}: sampled clearance {min} < r = {r} but free: {sweep:?}"
        );
    } else if min - slack >= r {
        assert!(
            exact.is_none(),
            "{name}: sampled clearance {min} ≥ r = {r} but blocked {exact:?}"
        );
    } else {
        tally.close += 1;
    }
}

fn compare_with_sampled(
    name: &str,
    raw: &RawMesh,
    radii: &[f64],
    grasp_tally: &mut Tally,
    random_tally: &mut Tally,
) {
    let (mesh, grasps) = mesh_and_grasps(raw, 0.5, 20);
    let obstacles = Obstacles::from_mesh(&mesh);
    let scale = mesh.scale();
    for g in &grasps {
        for &f in radii {
            let gripper = fingers(f * scale);
            for sweep in grasp_sweeps(scale, &gripper, g.kind, &g.contacts) {
                compare_sweep(name, &obstacles, &sweep, f * scale, grasp_tally);
            }
        }
    }
    // Random short sweeps about the object, also of zero length.
    let (lo, hi) = mesh
        .positions()
        .iter()
        .fold((DVec3::INFINITY, DVec3::NEG_INFINITY), |(l, h), p| {
            (l.min(*p), h.max(*p))
        });
    let mut s = (mesh.triangles().len() as u64).wrapping_mul(0x9E3779B97F4A7C15) | 1;
    let mut rnd = move || {
        s ^= s << 13;
        s ^= s >> 7;
        s ^= s << 17;
        (s >> 11) as f64 / (1u64 << 53) as f64
    };
    for k in 0..60 {
        let mut point = || {
            let u = DVec3::new(rnd(), rnd(), rnd()) * 1.4 - 0.2;
            lo + u * (hi - lo)
        };
        let from = point();
        let to = if k % 10 == 0 {
            from
        } else {
            from.lerp(point(), 0.3)
        };
        let r = radii[k % radii.len()] * scale;
        let sweep = Sweep {
            finger: 0,
            from,
            to,
        };
        compare_sweep(name, &obstacles, &sweep, r, random_tally);
    }
}

#[test]
fn every_sweep_agrees_with_a_sampled_reference() {
    let sq = |h: f64| pts(&[[-h, -h], [h, -h], [h, h], [-h, h]]);
    let rot = |s: f64| {
        DMat3::from_axis_angle(DVec3::new(s.sin(), 0.4 + s.cos(), 0.6).normalize(), 0.5 + s)
    };
    let mut meshes: Vec<(String, RawMesh)> = vec![
        ("cube".into(), cuboid(DVec3::ONE)),
        ("frame".into(), extrude_frame(&sq(2.0), &sq(0.5), 1.0)),
        ("C prism".into(), c_prism(2.0)),
        ("U prism".into(), u_prism(1.0)),
        ("noisy sphere".into(), noisy_sphere(1.0, 7, 9, 0.05, 5)),
    ];
    for seed in 0..4u64 {
        let mut s = seed.wrapping_mul(0x9E3779B97F4A7C15) | 1;
        let mut rnd = move || {
            s ^= s << 13;
            s ^= s >> 7;
            s ^= s << 17;
            (s >> 11) as f64 / (1u64 << 53) as f64 * 2.0 - 1.0
        };
        let p: Vec<DVec3> = (0..14)
            .map(|_| DVec3::new(2.0 * rnd(), rnd(), 1.5 * rnd()))
            .collect();
        meshes.push((format!("hull {seed}"), convex_hull(&p).unwrap()));
    }
    let rotated: Vec<(String, RawMesh)> = meshes
        .iter()
        .enumerate()
        .map(|(k, (n, m))| {
            (
                format!("{n} rotated"),
                transform(m, rot(k as f64), DVec3::new(1.0, -2.0, 0.5)),
            )
        })
        .collect();
    meshes.extend(rotated);
    let (mut grasp_tally, mut random_tally) = (Tally::default(), Tally::default());
    for (name, raw) in &meshes {
        compare_with_sampled(
            name,
            raw,
            &[0.005, 0.04, 0.12, 0.3],
            &mut grasp_tally,
            &mut random_tally,
        );
    }
    println!("sampled reference, grasp sweeps: {grasp_tally:?}; random sweeps: {random_tally:?}");
    for (what, tally) in [("grasp", grasp_tally), ("random", random_tally)] {
        assert!(tally.sweeps > 900, "{what}: {tally:?}");
        assert!(
            tally.blocked >= 100 && tally.sweeps - tally.blocked >= 100,
            "{what}: too few blocked or free sweeps to test: {tally:?}"
        );
        assert!(
            tally.close * 100 <= tally.sweeps,
            "{what}: too many undecided: {tally:?}"
        );
    }
}

#[test]
fn other_shells_are_obstacles_too() {
    // Cube A = [0, 1]³ and cube B = [1.5, 2.5] × [0, 1]²: closing on A's x-faces from outside
    // runs into B; A's other grasps are free.
    let a = cuboid(DVec3::ONE);
    let b = transform(&a, DMat3::IDENTITY, DVec3::new(1.5, 0.0, 0.0));
    let mut positions = a.0.clone();
    positions.extend(&b.0);
    let mut triangles = a.1.clone();
    triangles.extend(b.1.iter().map(|t| t.map(|i| i + 8)));
    let (mesh, grasps) = mesh_and_grasps(&(positions, triangles), 0.5, 100);
    assert_eq!(mesh.shells().len(), 2);
    let obstacles = Obstacles::from_mesh(&mesh);
    let on_a: Vec<_> = grasps
        .iter()
        .filter(|g| g.shell() == mesh.shell_of(0))
        .collect();
    assert_eq!(on_a.len(), 3);
    for g in on_a {
        let across_x = g.contacts[0].normal.x.abs() > 0.99;
        for r in [0.0, 0.1] {
            match reach(&obstacles, r, g) {
                Reach::Blocked(o) => {
                    assert!(across_x, "r = {r}: {g:?} blocked by {o:?}");
                    assert!(o.triangle >= 12, "blocked by cube B, not {o:?}");
                    assert!(
                        g.contacts[o.finger].midpoint().x > 0.5,
                        "the finger on x = 1"
                    );
                }
                Reach::Reachable => assert!(!across_x, "r = {r}: {g:?} reached through B"),
            }
        }
    }
}
