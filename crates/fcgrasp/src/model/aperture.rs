//! Trimming a pair of independent regions to the gripper's aperture range.
//!
//! Regions I = [**p**₀, **p**₁] and J = [**q**₀, **q**₁] (segments in the plane or in space) allow
//! every contact pair (**p**, **q**) ∈ I × J. Their distance |**q** − **p**| is convex on I × J, so
//! its maximum is at one of the four corner pairs; its minimum is the segment–segment distance.
//!
//! **Construction (conservative).** Both regions are scaled about their centres **c**_I, **c**_J by
//! the same factor λ ∈ [0, 1]: corners **c** ± λ**h** with half-extents **h**_I, **h**_J. With
//! **m** = **c**_J − **c**_I the corner differences are **m** + λ**v** for
//! **v** ∈ {±(**h**_J − **h**_I), ±(**h**_J + **h**_I)}, and |**m** + λ**v**|² ≤ W² holds for
//! λ ≤ (−**m**·**v** + √((**m**·**v**)² − |**v**|²(|**m**|² − W²)))/|**v**|², so the largest λ meeting
//! the upper bound is a closed form. The segment distance is non-increasing in λ (the scaled
//! regions are nested), so the largest λ meeting the lower bound w is found by bisection. A pair
//! whose centre pair already violates a bound (λ = 0 infeasible) is dropped.
//!
//! A sub-box of a force-closure box is force-closure (for polygons and, by Theorem 3, for soft
//! fingers on meshes alike), so trimmed regions stay independent regions of contact; every
//! allowed pair meets both bounds. The result is *conservative*: a constrained pair with larger
//! widths that is not a centred sub-box of the unconstrained optimum may exist, and a pair whose
//! unconstrained centre grasp violates the bounds is dropped even when another of its
//! force-closure pairs would meet them.

use glam::{DVec2, DVec3};

use crate::geom::segment_distance_3d;

/// A region as its two end points, in space (planar regions have z = 0).
pub type Segment3 = [DVec3; 2];

/// The largest λ ∈ (0, 1] such that scaling both regions about their centres by λ keeps every
/// contact pair within `[min_aperture, max_aperture]`, or `None` if even the centre pair violates
/// a bound.
pub fn trim_factor(
    i: Segment3,
    j: Segment3,
    min_aperture: Option<f64>,
    max_aperture: Option<f64>,
) -> Option<f64> {
    let (ci, hi) = ((i[0] + i[1]) * 0.5, (i[1] - i[0]) * 0.5);
    let (cj, hj) = ((j[0] + j[1]) * 0.5, (j[1] - j[0]) * 0.5);
    let m = cj - ci;
    let mut lambda: f64 = 1.0;
    if let Some(w_max) = max_aperture {
        if m.length_squared() > w_max * w_max {
            return None;
        }
        for v in [hj - hi, hi - hj, hj + hi, -hj - hi] {
            let vv = v.length_squared();
            if vv == 0.0 {
                continue;
            }
            let mv = m.dot(v);
            let disc = (mv * mv - vv * (m.length_squared() - w_max * w_max)).max(0.0);
            lambda = lambda.min((-mv + disc.sqrt()) / vv);
        }
    }
    if let Some(w_min) = min_aperture.filter(|&w| w > 0.0) {
        let gap = |l: f64| segment_distance_3d(ci - l * hi, ci + l * hi, cj - l * hj, cj + l * hj);
        if gap(0.0) < w_min {
            return None;
        }
        if gap(lambda) < w_min {
            let (mut lo, mut up) = (0.0, lambda);
            for _ in 0..60 {
                let mid = 0.5 * (lo + up);
                if gap(mid) >= w_min {
                    lo = mid;
                } else {
                    up = mid;
                }
            }
            lambda = lo;
        }
    }
    (lambda > 0.0).then_some(lambda)
}

/// The regions scaled about their centres by [`trim_factor`].
#[cfg(test)]
pub fn trim_to_aperture(
    i: Segment3,
    j: Segment3,
    min_aperture: Option<f64>,
    max_aperture: Option<f64>,
) -> Option<(Segment3, Segment3)> {
    let l = trim_factor(i, j, min_aperture, max_aperture)?;
    Some((scale_about_centre(i, l), scale_about_centre(j, l)))
}

/// The segment scaled by `lambda` about its centre.
pub fn scale_about_centre([a, b]: Segment3, lambda: f64) -> Segment3 {
    let (c, h) = ((a + b) * 0.5, (b - a) * 0.5);
    [c - lambda * h, c + lambda * h]
}

/// A planar region as its two end points.
pub type Segment2 = (DVec2, DVec2);

fn lift((a, b): Segment2) -> Segment3 {
    [a.extend(0.0), b.extend(0.0)]
}

/// [`trim_factor`] of two planar regions (lifted to the plane z = 0).
pub fn trim_factor_2d(
    i: Segment2,
    j: Segment2,
    min_aperture: Option<f64>,
    max_aperture: Option<f64>,
) -> Option<f64> {
    trim_factor(lift(i), lift(j), min_aperture, max_aperture)
}

/// [`trim_to_aperture`] of two planar regions.
#[cfg(test)]
pub fn trim_to_aperture_2d(
    i: Segment2,
    j: Segment2,
    min_aperture: Option<f64>,
    max_aperture: Option<f64>,
) -> Option<(Segment2, Segment2)> {
    let (a, b) = trim_to_aperture(lift(i), lift(j), min_aperture, max_aperture)?;
    let drop = |[p, q]: Segment3| (p.truncate(), q.truncate());
    Some((drop(a), drop(b)))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn v(x: f64, y: f64, z: f64) -> DVec3 {
        DVec3::new(x, y, z)
    }

    fn corner_distances(a: Segment3, b: Segment3) -> impl Iterator<Item = f64> {
        a.into_iter()
            .flat_map(move |p| b.map(move |q| (q - p).length()))
    }

    #[test]
    fn max_aperture_trims_corners_to_the_bound() {
        // Regions across a gap of 1, each of width 2, aligned: corner distance √(1 + 4) at λ = 1.
        let i = [v(-1.0, 0.0, 0.0), v(1.0, 0.0, 0.0)];
        let j = [v(1.0, 1.0, 0.0), v(-1.0, 1.0, 0.0)];
        let (a, b) = trim_to_aperture(i, j, None, Some(2.0)).unwrap();
        let worst = corner_distances(a, b).fold(0.0, f64::max);
        assert!((worst - 2.0).abs() < 1e-12, "{worst}");
        assert!(trim_to_aperture(i, j, None, Some(0.99)).is_none());
        assert_eq!(trim_to_aperture(i, j, None, Some(10.0)), Some((i, j)));
    }

    #[test]
    fn min_aperture_keeps_every_pair_apart() {
        let i = [v(0.0, 0.0, 0.0), v(4.0, 0.0, 0.0)];
        let j = [v(0.0, 1.0, 0.0), v(4.0, 3.0, 0.0)]; // gap grows along the regions
        let (a, b) = trim_to_aperture(i, j, Some(1.5), None).unwrap();
        assert!(segment_distance_3d(a[0], a[1], b[0], b[1]) >= 1.5 - 1e-12);
        assert!(trim_to_aperture(i, j, Some(5.0), None).is_none());
    }

    #[test]
    fn skew_regions_in_space() {
        // Crossed regions on opposite faces of a slab of thickness 1 (as on a cube's faces):
        // the closest pair is the crossing (distance 1), the farthest the corners (√(1 + 2)).
        let i = [v(-1.0, 0.0, 0.0), v(1.0, 0.0, 0.0)];
        let j = [v(0.0, -1.0, 1.0), v(0.0, 1.0, 1.0)];
        let full = trim_factor(i, j, Some(1.0), Some(3f64.sqrt())).unwrap();
        assert!((full - 1.0).abs() < 1e-12, "{full}");
        let (a, b) = trim_to_aperture(i, j, None, Some(1.5)).unwrap();
        let worst = corner_distances(a, b).fold(0.0, f64::max);
        assert!((worst - 1.5).abs() < 1e-12, "{worst}");
        assert!(trim_factor(i, j, Some(1.0 + 1e-9), None).is_none());
        // Degenerate: zero-length regions are points; only the centre distance matters.
        let p = [v(0.0, 0.0, 0.0); 2];
        let q = [v(0.0, 0.0, 2.0); 2];
        assert_eq!(trim_factor(p, q, Some(1.0), Some(3.0)), Some(1.0));
        assert_eq!(trim_factor(p, q, None, Some(1.0)), None);
    }

    #[test]
    fn planar_regions_are_trimmed_in_their_plane() {
        let v = DVec2::new;
        let i = (v(0.0, 0.0), v(4.0, 0.0));
        let j = (v(0.0, 1.0), v(4.0, 3.0));
        let (a, b) = trim_to_aperture_2d(i, j, Some(1.5), Some(4.0)).unwrap();
        assert!(crate::geom::segment_distance(a.0, a.1, b.0, b.1) >= 1.5 - 1e-12);
        for p in [a.0, a.1] {
            for q in [b.0, b.1] {
                assert!((q - p).length() <= 4.0 + 1e-12);
            }
        }
    }
}
