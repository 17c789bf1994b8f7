//! Spatial planner on a ~50,000-triangle closed scan-like mesh (a noisy UV sphere): pruned vs
//! exhaustive search, side by side, with the same result checked.
//!
//! ```text
//! cargo bench -p fcgrasp --bench spatial            # 50k triangles, pruned and exhaustive
//! cargo bench -p fcgrasp --bench spatial -- --quick # exhaustive only on the 5k meshes
//! FCGRASP_BENCH_CASE="scan sphere 50k" cargo bench -p fcgrasp --bench spatial   # one case
//! ```

//!
//! Results on the 2-core development machine, shared with other jobs (so ±2×), top 10, μ = 0.5;
//! pruned and exhaustive always returned identical grasps. Before the position pruning of the
//! spatial search (full run):
//!
//! ```text
//! uv sphere 5k:    pruned 0.40 s (438,942 of 12.5 M pairs evaluated), exhaustive 5.0 s, 12.7×
//! scan sphere 5k:  pruned 0.013 s (5,116 pairs),                     exhaustive 5.5 s, 418×
//! scan sphere 50k: mesh + faces 0.09 s, pruned 0.21 s (77,809 of 1.24 G pairs),
//!                  exhaustive 633 s (run at nice 19), 2,789×
//! uv sphere 50k:   pruned 8.7 s (6.7 M pairs): the worst case, every piece alike
//! ```
//!
//! After it (`-- --quick`): scan 5k 0.017 s (exhaustive 4.9 s), uv 5k 0.37 s (exhaustive 4.0 s),
//! scan 50k 0.09 s, uv 50k 1.6 s (3.1 M pairs). See `docs/BENCHMARKS.md` for the CLI timings,
//! reading the file included.

use std::time::Instant;

use fcgrasp::spatial::shapes::scan_like_sphere;
use fcgrasp::spatial::{
    plan, FaceOptions, FaceSet, MeshFriction, MeshOptions, PlanOptions, TriangleMesh,
};
use fcgrasp::SearchMethod;

fn run(label: &str, rings: usize, segments: usize, jitter: f64, exhaustive: bool) {
    let t0 = Instant::now();
    let raw = scan_like_sphere(1.0, rings, segments, 0.002, jitter, 42);
    let n_tri = raw.1.len();
    let mesh = TriangleMesh::try_new(raw.0, raw.1, MeshOptions::default()).expect("closed mesh");
    let friction = MeshFriction::Uniform(0.5);
    let face_options = FaceOptions {
        friction,
        ..FaceOptions::default()
    };
    let faces = FaceSet::build(&mesh, &face_options).expect("faces");
    let prep = t0.elapsed();
    // The top 10 of both kinds (the default filter).
    let options = |method| PlanOptions {
        top_k: 10,
        method,
        ..PlanOptions::default()
    };
    let pruned = plan(&faces, &options(SearchMethod::Pruned));
    println!(
        "{label}: {n_tri} triangles, {} faces, {} pieces; mesh + faces {:.3} s",
        faces.faces.len(),
        faces.pieces.len(),
        prep.as_secs_f64()
    );
    println!(
        "  pruned:     {:8.3} s  ({} of {} piece pairs evaluated, {} segment pairs), best min width {:.6}",
        pruned.stats.elapsed.as_secs_f64(),
        pruned.stats.pairs_evaluated,
        pruned.stats.piece_pairs,
        pruned.stats.segment_pairs,
        pruned.grasps.first().map_or(0.0, |g| g.min_width())
    );
    let widths: Vec<String> = pruned
        .grasps
        .iter()
        .map(|g| format!("{:.4}/{:.4}", g.min_width(), g.max_width()))
        .collect();
    println!("  top widths (min/max): {}", widths.join(" "));
    if exhaustive {
        let full = plan(&faces, &options(SearchMethod::Exhaustive));
        println!(
            "  exhaustive: {:8.3} s  ({} piece pairs evaluated), same result: {}, speed-up {:.1}×",
            full.stats.elapsed.as_secs_f64(),
            full.stats.pairs_evaluated,
            full.grasps == pruned.grasps,
            full.stats.elapsed.as_secs_f64() / pruned.stats.elapsed.as_secs_f64()
        );
        assert_eq!(full.grasps, pruned.grasps, "pruned and exhaustive differ");
    }
}

fn main() {
    let quick = std::env::args().any(|a| a == "--quick");
    let only: Option<String> = std::env::var("FCGRASP_BENCH_CASE").ok();
    let want = |name: &str| only.as_deref().is_none_or(|o| name.contains(o));
    // 2·segments·(rings − 1) triangles. "uv": a regular UV grid (every piece about the same
    // size: the worst case for the diameter bound); "scan": vertices jittered along the sphere
    // by up to 0.45 of the spacing, so that triangle sizes vary as in a scan.
    for (name, rings, segments, jitter, full) in [
        ("uv sphere 5k", 50, 51, 0.0, true),
        ("scan sphere 5k", 50, 51, 0.45, true),
        ("scan sphere 50k", 159, 158, 0.45, !quick),
        ("uv sphere 50k", 159, 158, 0.0, !quick),
    ] {
        if want(name) {
            run(name, rings, segments, jitter, full);
        }
    }
}
