//! Polygon validation throughput: `Polygon::try_new` (normalisation, validation and edge
//! merging) on large generated shapes.
//!
//! Run with `cargo bench -p fcgrasp --bench validate`.

use std::time::Duration;

use criterion::{criterion_group, criterion_main, BatchSize, BenchmarkId, Criterion, Throughput};
use fcgrasp::planar::shapes::{comb, star, NoisyBlob, Shape};
use fcgrasp::planar::{Friction, Polygon};

fn try_new(shape: Shape) -> Polygon {
    Polygon::try_new(shape.outer, shape.holes, Friction::Uniform(0.5))
        .expect("generated shapes are valid")
}

fn bench_family(c: &mut Criterion, group_name: &str, shapes: Vec<(usize, Shape)>) {
    let mut group = c.benchmark_group(group_name);
    group
        .sample_size(10)
        .warm_up_time(Duration::from_millis(300))
        .measurement_time(Duration::from_secs(3));
    for (edges, shape) in shapes {
        // Validity is checked once outside the timing loop, so a failure names the shape.
        try_new(shape.clone());
        group.throughput(Throughput::Elements(edges as u64));
        group.bench_with_input(BenchmarkId::from_parameter(edges), &shape, |b, shape| {
            b.iter_batched(|| shape.clone(), try_new, BatchSize::LargeInput)
        });
    }
    group.finish();
}

fn blobs(c: &mut Criterion) {
    let shapes = [1_000, 10_000, 100_000, 1_000_000]
        .into_iter()
        .map(|n| (n, NoisyBlob::new(n, 1).generate().expect("n ≥ 3")))
        .collect();
    bench_family(c, "try_new/noisy_blob", shapes);
}

fn blobs_with_holes(c: &mut Criterion) {
    // 10⁵ outer edges and 1000 holes of 100 edges: 2 × 10⁵ edges in 1001 rings.
    let blob = NoisyBlob::new(100_000, 2)
        .with_holes(1_000, 100)
        .generate()
        .expect("valid parameters");
    bench_family(
        c,
        "try_new/noisy_blob_1000_holes",
        vec![(blob.edge_count(), blob)],
    );
}

fn degenerate_families(c: &mut Criterion) {
    let teeth = comb(25_000).expect("teeth > 0");
    bench_family(c, "try_new/comb", vec![(100_000, teeth.clone())]);
    bench_family(
        c,
        "try_new/comb_sideways",
        vec![(100_000, teeth.transposed())],
    );
    bench_family(
        c,
        "try_new/star",
        vec![(100_000, star(50_000, 0.5, 1.0).expect("valid radii"))],
    );
}

fn rejected(c: &mut Criterion) {
    // A 10⁵-edge blob with vertex 0 moved beyond the far side: its edges cross the contour, and
    // finding the first offending pair in input order takes a binary search of sweeps.
    let mut blob = NoisyBlob::new(100_000, 3).generate().expect("n ≥ 3");
    blob.outer[0] = -1.5 * blob.outer[0];
    let mut group = c.benchmark_group("try_new/rejected_noisy_blob");
    group
        .sample_size(10)
        .warm_up_time(Duration::from_millis(300))
        .measurement_time(Duration::from_secs(3));
    let Err(err) = Polygon::try_new(blob.outer.clone(), vec![], Friction::Uniform(0.5)) else {
        panic!("the bent blob must be rejected");
    };
    eprintln!("rejected blob: {err}");
    group.bench_function("100000", |b| {
        b.iter_batched(
            || blob.clone(),
            |s| Polygon::try_new(s.outer, s.holes, Friction::Uniform(0.5)).err(),
            BatchSize::LargeInput,
        )
    });
    group.finish();
}

criterion_group!(
    benches,
    blobs,
    blobs_with_holes,
    degenerate_families,
    rejected
);
criterion_main!(benches);
