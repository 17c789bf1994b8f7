//! Noisy blobs: star-shaped closed curves with radial noise, optionally with holes.

use std::f64::consts::TAU;

use glam::DVec2;

use super::{polar_ring, Shape, SplitMix64};

/// A noisy blob: a tessellated closed curve like a scanned object's contour.
///
/// The outer ring has vertices at angles θₖ = 2π (k + δₖ) / N, k = 0 … N − 1, with angular
/// jitter |δₖ| ≤ 0.3 (so the angles increase strictly), and radii
///
/// rₖ = e(θₖ) · (1 + Σₕ₌₂⁵ aₕ cos(h θₖ + φₕ)) + ν ℓ uₖ,
///
/// where e is an ellipse of unit semi-major axis and random aspect ratio in [0.6, 1] and
/// orientation, aₕ ∈ [0, 0.25 / h] and φₕ are random, uₖ is uniform in [−1, 1] and
/// ℓ = 2π / N is the mean edge length of the unit circle, capped so that ν ℓ ≤ 0.2.
/// Every radius is at least 0.6 · 0.68 − 0.2 > 0, so the ring is star-shaped about the origin
/// with strictly increasing angles, hence simple.
///
/// Holes are noisy circles (radius noise ±20 %) centred on a square grid inside the disk that
/// the outer ring provably contains (90 % of the smallest distance from the origin to an outer
/// edge), each within its own grid cell, so they are disjoint from each other and the outer
/// ring.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct NoisyBlob {
    /// Edges of the outer ring, at least 3.
    pub edges: usize,
    /// Number of holes.
    pub holes: usize,
    /// Edges of each hole, at least 3 when there are holes.
    pub hole_edges: usize,
    /// Radial noise amplitude ν in mean edge lengths (finite, non-negative).
    pub noise: f64,
    /// Seed of the [`SplitMix64`] generator.
    pub seed: u64,
}

impl NoisyBlob {
    /// A blob of `edges` edges without holes, noise ν = 1.
    pub fn new(edges: usize, seed: u64) -> NoisyBlob {
        NoisyBlob {
            edges,
            holes: 0,
            hole_edges: 0,
            noise: 1.0,
            seed,
        }
    }

    /// The same blob with `holes` holes of `hole_edges` edges each.
    pub fn with_holes(self, holes: usize, hole_edges: usize) -> NoisyBlob {
        NoisyBlob {
            holes,
            hole_edges,
            ..self
        }
    }

    /// The same blob with radial noise amplitude `noise` (in mean edge lengths).
    pub fn with_noise(self, noise: f64) -> NoisyBlob {
        NoisyBlob { noise, ..self }
    }

    /// The vertex lists, or `None` when a count is below 3 or the noise is negative or not
    /// finite.
    pub fn generate(&self) -> Option<Shape> {
        if self.edges < 3 || (self.holes > 0 && self.hole_edges < 3) {
            return None;
        }
        if !(self.noise.is_finite() && self.noise >= 0.0) {
            return None;
        }
        let mut rng = SplitMix64::new(self.seed);
        let n = self.edges;

        let aspect = rng.range(0.6, 1.0);
        let tilt = rng.range(0.0, TAU);
        let harmonics: Vec<(f64, f64, f64)> = (2..=5)
            .map(|h| {
                (
                    h as f64,
                    rng.range(0.0, 0.25 / h as f64),
                    rng.range(0.0, TAU),
                )
            })
            .collect();
        let jitter = (self.noise * TAU / n as f64).min(0.2);

        let angles: Vec<f64> = (0..n)
            .map(|k| TAU * (k as f64 + rng.range(-0.3, 0.3)) / n as f64)
            .collect();
        let outer = polar_ring(
            n,
            DVec2::ZERO,
            |k| angles[k],
            |k| {
                let t = angles[k];
                let (s, c) = (t - tilt).sin_cos();
                let ellipse = aspect / ((aspect * c).powi(2) + s * s).sqrt();
                let wave: f64 = harmonics
                    .iter()
                    .map(|&(h, a, phi)| a * (h * t + phi).cos())
                    .sum();
                ellipse * (1.0 + wave) + jitter * rng.range(-1.0, 1.0)
            },
        );

        let holes = if self.holes == 0 {
            Vec::new()
        } else {
            self.holes(&outer, &mut rng)
        };
        Some(Shape { outer, holes })
    }

    /// Clockwise noisy circles on a grid inside the disk the outer ring contains.
    fn holes(&self, outer: &[DVec2], rng: &mut SplitMix64) -> Vec<Vec<DVec2>> {
        let n = outer.len();
        let inscribed = (0..n)
            .map(|k| distance_to_origin(outer[k], outer[(k + 1) % n]))
            .fold(f64::INFINITY, f64::min);
        let disk = 0.9 * inscribed;
        // Smallest grid of g × g cells of side 2·disk/g with enough cells entirely inside.
        let centres_for = |g: usize| {
            let side = 2.0 * disk / g as f64;
            (0..g * g)
                .map(move |c| {
                    let (i, j) = (c % g, c / g);
                    DVec2::new(
                        -disk + side * (i as f64 + 0.5),
                        -disk + side * (j as f64 + 0.5),
                    )
                })
                .filter(move |c| c.length() + 0.5 * side * std::f64::consts::SQRT_2 <= disk)
        };
        let mut g = 1;
        while centres_for(g).count() < self.holes {
            g += 1;
        }
        let side = 2.0 * disk / g as f64;
        let m = self.hole_edges;
        centres_for(g)
            .take(self.holes)
            .map(|centre| {
                let radius = 0.3 * side;
                let offsets: Vec<f64> = (0..m).map(|_| rng.range(-0.3, 0.3)).collect();
                // Decreasing angles: clockwise, the material on the left.
                polar_ring(
                    m,
                    centre,
                    |k| -TAU * (k as f64 + offsets[k]) / m as f64,
                    |_| radius * (1.0 + rng.range(-0.2, 0.2)),
                )
            })
            .collect()
    }
}

/// Distance from the origin to the segment pq.
fn distance_to_origin(p: DVec2, q: DVec2) -> f64 {
    let d = q - p;
    let t = (-p.dot(d) / d.length_squared()).clamp(0.0, 1.0);
    (p + t * d).length()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn blobs_are_valid_for_several_seeds_and_sizes() {
        for seed in 0..6 {
            for &n in &[3, 4, 7, 100, 2_000] {
                let blob = NoisyBlob::new(n, seed).generate().unwrap();
                let poly = blob
                    .to_polygon(0.4)
                    .unwrap_or_else(|e| panic!("seed {seed}, n {n}: {e}"));
                assert_eq!(poly.rings()[0].len(), n);
                assert!(
                    poly.notes().is_empty(),
                    "generated counter-clockwise without repeats"
                );
                assert!(poly.area() > 0.0);
            }
        }
    }

    #[test]
    fn blobs_with_holes_are_valid() {
        for seed in 0..5 {
            for &(n, h, m) in &[(3, 1, 3), (50, 4, 5), (500, 30, 12), (3_000, 200, 8)] {
                let blob = NoisyBlob::new(n, seed).with_holes(h, m).generate().unwrap();
                assert_eq!(blob.holes.len(), h);
                assert_eq!(blob.edge_count(), n + h * m);
                let poly = blob
                    .to_polygon(0.4)
                    .unwrap_or_else(|e| panic!("seed {seed}, {n}/{h}/{m}: {e}"));
                assert_eq!(poly.rings().len(), h + 1);
                assert!(poly.notes().is_empty(), "holes are generated clockwise");
            }
        }
    }

    #[test]
    fn heavy_noise_is_still_valid() {
        for seed in 0..4 {
            let blob = NoisyBlob::new(5_000, seed)
                .with_noise(50.0)
                .generate()
                .unwrap();
            blob.to_polygon(0.4).unwrap();
        }
    }

    #[test]
    fn deterministic_in_the_seed() {
        let a = NoisyBlob::new(300, 9).with_holes(3, 10).generate().unwrap();
        let b = NoisyBlob::new(300, 9).with_holes(3, 10).generate().unwrap();
        let c = NoisyBlob::new(300, 10)
            .with_holes(3, 10)
            .generate()
            .unwrap();
        assert_eq!(a, b);
        assert_ne!(a.outer, c.outer);
    }

    #[test]
    fn rejects_degenerate_parameters() {
        assert_eq!(NoisyBlob::new(2, 0).generate(), None);
        assert_eq!(NoisyBlob::new(10, 0).with_holes(1, 2).generate(), None);
        assert_eq!(NoisyBlob::new(10, 0).with_noise(-1.0).generate(), None);
        assert_eq!(NoisyBlob::new(10, 0).with_noise(f64::NAN).generate(), None);
        assert!(NoisyBlob::new(10, 0).with_holes(0, 0).generate().is_some());
    }
}
