//! Exhaustive all-pairs search (the paper's Sec. VI) against the pruned search, on noisy blobs.
//!
//! `cargo bench -p fcgrasp --bench planar`. Throughput is reported in edge pairs per second of
//! the exhaustive search (n(n − 1)/2 pairs per run).

use std::time::Duration;

use criterion::{criterion_group, criterion_main, BenchmarkId, Criterion, Throughput};
use fcgrasp::planar::shapes::NoisyBlob;
use fcgrasp::planar::{plan, PlanOptions};
use fcgrasp::SearchMethod;

fn exhaustive_vs_pruned(c: &mut Criterion) {
    let mut group = c.benchmark_group("planar");
    group
        .sample_size(10)
        .warm_up_time(Duration::from_millis(500))
        .measurement_time(Duration::from_secs(5));
    for n in [100usize, 1_000, 10_000] {
        let poly = NoisyBlob::new(n, 1)
            .generate()
            .unwrap()
            .to_polygon(0.5)
            .unwrap();
        let pairs = (n * (n - 1) / 2) as u64;
        group.throughput(Throughput::Elements(pairs));
        for (name, method) in [
            ("exhaustive", SearchMethod::Exhaustive),
            ("pruned", SearchMethod::Pruned),
        ] {
            let options = PlanOptions {
                top_k: 10,
                method,
                ..PlanOptions::default()
            };
            group.bench_with_input(BenchmarkId::new(name, n), &poly, |b, poly| {
                b.iter(|| plan(poly, &options))
            });
        }
    }
    group.finish();
}

criterion_group!(benches, exhaustive_vs_pruned);
criterion_main!(benches);
