//! Spatial planner on a ~50,000-triangle closed scan-like mesh (a noisy UV sphere): pruned vs
//! exhaustive search, side by side, with the same result checked.
//!
//! ```text
//! cargo bench -p fcgrasp --bench spatial            # 50k triangles, pruned and exhaustive
//! cargo bench -p fcgrasp --bench spatial -- --quick # pruned only (and a 5k-triangle exhaustive check)
//! ```

use std::time::Instant;

use fcgrasp::spatial::shapes::noisy_sphere;
use fcgrasp::spatial::{plan_faces, FaceOptions, FaceSet, MeshFriction, MeshOptions, SpatialPlanOptions, TriangleMesh};
use fcgrasp::{KindFilter, SearchMethod};

fn run(label: &str, rings: usize, segments: usize, exhaustive: bool) {
    let t0 = Instant::now();
    let raw = noisy_sphere(1.0, rings, segments, 0.002, 42);
    let n_tri = raw.1.len();
    let mesh = TriangleMesh::try_new(raw.0, raw.1, MeshOptions::default()).expect("closed mesh");
    let faces = FaceSet::build(&mesh, &FaceOptions { friction: MeshFriction::Uniform(0.5), ..FaceOptions::default() })
        .expect("faces");
    let prep = t0.elapsed();
    let options = |method| SpatialPlanOptions { top_k: 10, kinds: KindFilter::All, method };
    let pruned = plan_faces(&faces, &options(SearchMethod::Pruned));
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
    let widths: Vec<String> = pruned.grasps.iter().map(|g| format!("{:.4}/{:.4}", g.min_width(), g.max_width())).collect();
    println!("  top widths (min/max): {}", widths.join(" "));
    if exhaustive {
        let full = plan_faces(&faces, &options(SearchMethod::Exhaustive));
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
    run("sphere 5k", 50, 51, true);
    // 2·158·(159 − 1) ≈ 50k triangles.
    run("sphere 50k", 159, 158, !quick);
}
