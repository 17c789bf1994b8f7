//! Slightly noisy input (issue 10, item 1): cubes, L-plates, rectangles and L-shaped polygons with
//! every coordinate perturbed by up to 10⁻⁸ … 10⁻⁶. Nearly parallel and nearly overlapping face
//! pairs then meet in the planar closed form; every plan must complete (a stack overflow aborts the
//! test binary) and every reported grasp must pass the library's verifier and the tests' own
//! independent check.
//!
//! Run: `cargo test -p fcgrasp --test noisy`.

mod support;

use fcgrasp::planar::{self, Polygon};
use fcgrasp::spatial::shapes::{cuboid, extrude, l_outline, RawMesh};
use fcgrasp::spatial::{self, FaceOptions, FaceSet, MeshFriction, MeshOptions, TriangleMesh};
use fcgrasp::{DVec2, Grasp, Plan, PlanOptions, Region, SearchMethod};
use glam::DVec3;

use support::closure::check_grasp;
use support::rng::Rng;

/// The OBJ cube of issue 10 (vertices 7 and 8 moved by a few 10⁻⁹), which overflowed the stack
/// at μ = 5, as the issue gives it.
const ISSUE_CUBE: &str = "\
v 0 0 0
v 1 0 0
v 1 1 0
v 0 1 0
v 0 0 1
v 1 0 1
v 1.000000006 1.0000000078062 1
v 3.5e-09 1.000000003 0.9999999931431135
f 1 3 2
f 1 4 3
f 5 6 7
f 5 7 8
f 1 2 6
f 1 6 5
f 2 3 7
f 2 7 6
f 3 4 8
f 3 8 7
f 4 1 5
f 4 5 8
";

/// [`ISSUE_CUBE`]'s vertices and triangles (its `v` and `f` lines, indices from 1).
fn issue_cube() -> RawMesh {
    let (mut vertices, mut triangles) = (Vec::new(), Vec::new());
    for line in ISSUE_CUBE.lines() {
        let (tag, rest) = line.split_once(' ').expect("a tagged line");
        let numbers: Vec<f64> = rest.split(' ').map(|x| x.parse().unwrap()).collect();
        match tag {
            "v" => vertices.push(DVec3::from_slice(&numbers)),
            _ => triangles.push([0, 1, 2].map(|k| numbers[k] as usize - 1)),
        }
    }
    (vertices, triangles)
}

/// Plans with `plan` under both methods (top 20); asserts that nothing was rejected
/// (`rejected` reads the stats) and that `check` accepts every grasp. Returns [pruned,
/// exhaustive].
fn both_methods<R: Region + std::fmt::Debug, S>(
    plan: impl Fn(&PlanOptions) -> Plan<R, S>,
    rejected: impl Fn(&S) -> usize,
    check: impl Fn(&Grasp<R>) -> Result<(), String>,
    what: &str,
) -> [Plan<R, S>; 2] {
    let plans = [SearchMethod::Pruned, SearchMethod::Exhaustive].map(|method| {
        plan(&PlanOptions {
            top_k: 20,
            method,
            ..PlanOptions::default()
        })
    });
    for result in &plans {
        assert_eq!(rejected(&result.stats), 0, "{what}");
        for g in &result.grasps {
            check(g).unwrap_or_else(|e| panic!("{what}: {e} {g:?}"));
        }
    }
    plans
}

/// Plans `raw` with uniform friction `mu` under both methods; asserts that both agree, that
/// nothing was rejected and that every grasp verifies. Returns the number of grasps.
fn plan_mesh_checked(raw: &RawMesh, mu: f64, what: &str) -> usize {
    let mesh = TriangleMesh::try_new(raw.0.clone(), raw.1.clone(), MeshOptions::default())
        .unwrap_or_else(|e| panic!("{what}: {e}"));
    let friction = MeshFriction::Uniform(mu);
    let faces = FaceSet::build(
        &mesh,
        &FaceOptions {
            friction,
            ..FaceOptions::default()
        },
    )
    .unwrap_or_else(|e| panic!("{what}: {e}"));
    let [pruned, exhaustive] = both_methods(
        |o| spatial::plan(&faces, o),
        |s| s.rejected_by_verification,
        |g| spatial::verify_grasp(&faces, g).map_err(|e| format!("{e:?}")),
        what,
    );
    let widths = |p: &spatial::Plan| -> Vec<(f64, f64)> {
        p.grasps
            .iter()
            .map(|g| (g.min_width(), g.max_width()))
            .collect()
    };
    assert_eq!(widths(&pruned), widths(&exhaustive), "{what}");
    pruned.grasps.len()
}

/// Plans `poly` under both methods, every grasp verified by the library and by the independent
/// sampled check. Returns the number of grasps.
fn plan_polygon_checked(poly: &Polygon, what: &str) -> usize {
    let [pruned, exhaustive] = both_methods(
        |o| planar::plan(poly, o),
        |s| s.rejected_by_verification,
        |g| {
            planar::verify_grasp(poly, g).map_err(|e| format!("{e:?}"))?;
            check_grasp(g, poly.edges(), 1e-9 * poly.scale())
        },
        what,
    );
    assert_eq!(pruned.grasps, exhaustive.grasps, "{what}");
    pruned.grasps.len()
}

/// Noise amplitude log-uniform in [10⁻⁸, 10⁻⁶].
fn amplitude(rng: &mut Rng) -> f64 {
    10f64.powf(rng.range(-8.0, -6.0))
}

fn jitter3(raw: &RawMesh, rng: &mut Rng) -> RawMesh {
    let a = amplitude(rng);
    (
        raw.0.iter().map(|p| *p + a * rng.vec3()).collect(),
        raw.1.clone(),
    )
}

fn jitter2(ring: &[DVec2], rng: &mut Rng) -> Vec<DVec2> {
    let a = amplitude(rng);
    ring.iter()
        .map(|p| *p + a * DVec2::new(rng.range(-1.0, 1.0), rng.range(-1.0, 1.0)))
        .collect()
}

#[test]
fn the_issue_cube_plans_and_verifies() {
    for mu in [0.5, 1.0, 5.0] {
        let n = plan_mesh_checked(&issue_cube(), mu, &format!("issue cube, μ = {mu}"));
        // The three pairs of opposite faces at least (adjacent faces join for μ > 1).
        assert!(n >= 3, "μ = {mu}: {n} grasps");
    }
}

#[test]
fn noisy_cubes_and_l_plates_plan_and_verify() {
    let shapes = [
        ("cube", cuboid(DVec3::ONE)),
        ("L-plate", extrude(&l_outline(), 0.5)),
    ];
    let mut rng = Rng(0x005e_ed0f_c0be);
    for seed in 0..300 {
        for (name, raw) in &shapes {
            let mu = [0.5, 1.0, 2.0, 5.0][seed % 4];
            let noisy = jitter3(raw, &mut rng);
            let n = plan_mesh_checked(&noisy, mu, &format!("{name} {seed}, μ = {mu}"));
            // Opposite faces still give grasps: noise of 10⁻⁶ cannot remove them.
            assert!(n >= 3, "{name} {seed}, μ = {mu}: {n} grasps");
        }
    }
}

#[test]
fn noisy_rectangles_and_l_polygons_plan_and_verify() {
    let rect = [[0.0, 0.0], [4.0, 0.0], [4.0, 2.0], [0.0, 2.0]].map(|[x, y]| DVec2::new(x, y));
    let shapes: [(&str, &[DVec2]); 2] = [("rectangle", &rect), ("L", &l_outline())];
    let mut rng = Rng(0x0b5e_55ed);
    for seed in 0..300 {
        for (name, ring) in shapes {
            let mu = [0.5, 1.0, 2.0, 5.0][seed % 4];
            let noisy = jitter2(ring, &mut rng);
            let poly = Polygon::try_new(noisy, vec![], planar::Friction::Uniform(mu))
                .unwrap_or_else(|e| panic!("{name} {seed}: {e}"));
            let n = plan_polygon_checked(&poly, &format!("{name} {seed}, μ = {mu}"));
            assert!(n >= 2, "{name} {seed}, μ = {mu}: {n} grasps");
        }
    }
}
