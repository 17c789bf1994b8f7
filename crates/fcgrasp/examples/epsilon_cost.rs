//! Cost of one soft-finger ε ([`fcgrasp::spatial::quality::epsilon_soft`]) on random
//! force-closure contact pairs: the best of five rounds over 200 pairs, per call.
//!
//! ```text
//! cargo run --release -p fcgrasp --example epsilon_cost
//! ```

use std::time::{Duration, Instant};

use fcgrasp::spatial::quality::{epsilon_soft, SoftContact};
use glam::DVec3;

/// The project's deterministic test generator, so that every run times the same pairs.
#[path = "../src/test_rng.rs"]
mod test_rng;
use test_rng::Rng;

fn main() {
    let mut rng = Rng(0x1234_5678_9abc_def1);
    // Squeeze pairs whose inward normals lie within a third of their friction cone of the axis:
    // force-closure, so that ε is positive and the full facet enumeration runs.
    let pairs: Vec<(SoftContact, SoftContact, DVec3)> = (0..200)
        .map(|_| {
            let p = rng.dir3() * 2.0;
            let axis = rng.dir3();
            let q = p + axis * (0.3 + 2.7 * rng.unit());
            let mu = 0.15 + rng.unit();
            let tilt = |rng: &mut Rng, v: DVec3| (v + 0.3 * mu * rng.dir3().cross(v)).normalize();
            let contact = |point, inward: DVec3| SoftContact {
                point,
                normal: -inward,
                friction: mu,
                torsion: 0.1,
            };
            let (na, nb) = (tilt(&mut rng, axis), tilt(&mut rng, -axis));
            let centroid = (p + q) / 2.0 + rng.dir3() * 0.3;
            (contact(p, na), contact(q, nb), centroid)
        })
        .collect();
    let length = 3.0;
    let mut best = Duration::MAX;
    let mut positive = 0;
    for _ in 0..5 {
        let start = Instant::now();
        positive = pairs
            .iter()
            .filter(|(a, b, o)| epsilon_soft(a, b, *o, length) > 0.0)
            .count();
        best = best.min(start.elapsed() / pairs.len() as u32);
    }
    println!(
        "epsilon_soft: {best:?} per call (best of 5 rounds over {} pairs, {positive} with ε > 0)",
        pairs.len()
    );
}
