//! The planner fuzzer (`examples/fuzz_planners.rs`, and a bounded run in `tests/fuzz_planners.rs`): both
//! planners on random and perturbed valid inputs under random options, checking that nothing
//! panics, every grasp verifies and the pruned search equals the exhaustive one.

use std::time::{Duration, Instant};

use fcgrasp::planar::shapes::NoisyBlob;
use fcgrasp::planar::{self, Polygon};
use fcgrasp::spatial::shapes::{convex_hull, cuboid, extrude, l_outline, RawMesh};
use fcgrasp::spatial::{self, FaceOptions, FaceSet, MeshFriction, MeshOptions, TriangleMesh};
use fcgrasp::{
    DVec2, DVec3, Grasp, Gripper, KindFilter, Plan, PlanOptions, Ranking, Region, SearchMethod,
};

use super::rng::Rng;

/// What a run found.
#[derive(Debug, Default)]
pub struct Report {
    pub planar: usize,
    pub spatial: usize,
    pub grasps: usize,
    pub failures: Vec<String>,
    pub slowest: (Duration, String),
}

fn options(rng: &mut Rng, scale: f64) -> PlanOptions {
    let pick = |rng: &mut Rng, n: usize| (rng.unit() * n as f64) as usize;
    let kinds = [KindFilter::All, KindFilter::Squeeze, KindFilter::Expand][pick(rng, 3)];
    let rank = [
        Ranking::Width,
        Ranking::Epsilon,
        Ranking::MuRequired,
        Ranking::AxisOffset,
    ][pick(rng, 4)];
    let limit = |rng: &mut Rng, f: f64| (rng.unit() < 0.3).then(|| f * scale * rng.unit());
    let (max, min) = (limit(rng, 1.5), limit(rng, 0.3));
    let min = min.filter(|m| max.is_none_or(|x| *m <= x));
    let gripper = Gripper::try_new(max, min, limit(rng, 0.05)).unwrap_or_default();
    PlanOptions {
        top_k: 1 + pick(rng, 12),
        kinds,
        rank,
        gripper,
        reachable_only: rng.unit() < 0.3,
        ..PlanOptions::default()
    }
}

/// A random polygon: a noisy blob with holes, perturbed and scaled.
fn polygon(rng: &mut Rng) -> Option<Polygon> {
    let edges = 8 + (rng.unit() * 120.0) as usize;
    let holes = (rng.unit() * 3.0) as usize;
    let shape = NoisyBlob::new(edges, rng.0)
        .with_holes(holes, 6)
        .generate()?;
    let noise = 10f64.powf(rng.range(-12.0, -3.0));
    let scale = 10f64.powf(rng.range(-8.0, 11.0));
    let mu = rng.range(0.0, 1.5);
    let mut jitter =
        |p: DVec2| scale * (p + noise * DVec2::new(rng.range(-1.0, 1.0), rng.range(-1.0, 1.0)));
    let outer: Vec<DVec2> = shape.outer.iter().map(|&p| jitter(p)).collect();
    let holes: Vec<Vec<DVec2>> = shape
        .holes
        .iter()
        .map(|h| h.iter().map(|&p| jitter(p)).collect())
        .collect();
    Polygon::try_new(outer, holes, planar::Friction::Uniform(mu)).ok()
}

/// A random mesh: a generated shape or a hull, perturbed, rotated and scaled.
fn mesh(rng: &mut Rng) -> Option<(RawMesh, f64)> {
    let raw = match (rng.unit() * 4.0) as usize {
        0 => cuboid(DVec3::new(
            rng.range(0.2, 3.0),
            rng.range(0.2, 3.0),
            rng.range(0.2, 3.0),
        )),
        1 => extrude(&l_outline(), rng.range(0.2, 2.0)),
        2 => super::mesh::c_prism(rng.range(0.3, 2.0)),
        _ => {
            let n = 5 + (rng.unit() * 20.0) as usize;
            let pts: Vec<DVec3> = (0..n).map(|_| rng.vec3()).collect();
            convex_hull(&pts)?
        }
    };
    let noise = 10f64.powf(rng.range(-12.0, -3.0));
    let scale = 10f64.powf(rng.range(-6.0, 9.0));
    let rot = rng.rotation();
    let positions = raw
        .0
        .iter()
        .map(|&p| scale * (rot * (p + noise * rng.vec3())))
        .collect();
    Some(((positions, raw.1), scale))
}

/// Both methods agree (`plan` runs one), no grasp was rejected (`rejected` of the stats) and
/// every grasp verifies (`verify`); the number of grasps.
fn check_both<R: Region, S>(
    options: &PlanOptions,
    plan: impl Fn(&PlanOptions) -> Plan<R, S>,
    rejected: impl Fn(&S) -> usize,
    verify: impl Fn(&Grasp<R>) -> Result<(), String>,
) -> Result<usize, String>
where
    Grasp<R>: PartialEq,
{
    let pruned = plan(options);
    let exhaustive = plan(&PlanOptions {
        method: SearchMethod::Exhaustive,
        ..*options
    });
    if pruned.grasps != exhaustive.grasps {
        let widths = |p: &Plan<R, S>| p.grasps.iter().map(|g| g.min_width()).collect::<Vec<_>>();
        return Err(format!(
            "pruned ≠ exhaustive under {options:?}: widths {:?} vs {:?}",
            widths(&pruned),
            widths(&exhaustive)
        ));
    }
    pruned.grasps.iter().try_for_each(&verify)?;
    match rejected(&pruned.stats) {
        0 => Ok(pruned.grasps.len()),
        n => Err(format!("{n} grasps rejected")),
    }
}

/// Plans and checks the input of `input_seed`: a polygon for `dim` 0, a mesh for 1. The number
/// of grasps checked (0 for an input the library rejects), or what failed.
pub fn check_input(input_seed: u64, dim: usize) -> Result<usize, String> {
    let mut rng = Rng(input_seed);
    if dim == 0 {
        let Some(poly) = polygon(&mut rng) else {
            return Ok(0);
        };
        let options = options(&mut rng, poly.scale());
        let verify =
            |g: &planar::Grasp| planar::verify_grasp(&poly, g).map_err(|e| format!("{e:?}"));
        check_both(
            &options,
            |o| planar::plan(&poly, o),
            |s| s.rejected_by_verification,
            verify,
        )
    } else {
        let Some((raw, scale)) = mesh(&mut rng) else {
            return Ok(0);
        };
        let Ok(mesh) = TriangleMesh::try_new(raw.0, raw.1, MeshOptions::default()) else {
            return Ok(0);
        };
        let face_options = FaceOptions {
            friction: MeshFriction::Uniform(rng.range(0.1, 2.0)),
            ..FaceOptions::default()
        };
        let Ok(faces) = FaceSet::build(&mesh, &face_options) else {
            return Ok(0);
        };
        let options = options(&mut rng, scale);
        let verify =
            |g: &spatial::Grasp| spatial::verify_grasp(&faces, g).map_err(|e| format!("{e:?}"));
        let plan = |o: &PlanOptions| spatial::plan(&faces, o);
        check_both(&options, plan, |s| s.rejected_by_verification, verify)
    }
}

/// Runs `inputs` inputs per planner from `seed`; a panic is caught and reported as a failure
/// naming the input's seed.
pub fn run(inputs: usize, seed: u64) -> Report {
    let mut report = Report::default();
    for k in 0..inputs {
        let input_seed = ((seed << 32) ^ k as u64).wrapping_mul(0x9E37_79B9_7F4A_7C15) | 1;
        for dim in 0..2 {
            let start = Instant::now();
            let outcome = std::panic::catch_unwind(|| check_input(input_seed, dim));
            let what = format!("{} input, seed {input_seed:#x}", ["planar", "spatial"][dim]);
            let took = start.elapsed();
            if took > report.slowest.0 {
                report.slowest = (took, what.clone());
            }
            match outcome {
                Ok(Ok(n)) => report.grasps += n,
                Ok(Err(e)) => report.failures.push(format!("{what}: {e}")),
                Err(_) => report.failures.push(format!("{what}: panic")),
            }
            if dim == 0 {
                report.planar += 1;
            } else {
                report.spatial += 1;
            }
        }
    }
    report
}
