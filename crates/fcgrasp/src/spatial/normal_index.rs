//! An index of unit normals on the sphere, for "normals within an angle of a direction" queries.
//!
//! Buckets form a latitude–longitude grid: colatitude θ = acos z ∈ [0, π] in `ROWS` bands,
//! azimuth ψ = atan2(y, x) in `COLS` sectors. A query cap of angular radius ρ around a
//! direction at colatitude θ_d visits the bands meeting [θ_d − ρ, θ_d + ρ] and, unless the cap
//! contains a pole, the sectors within Δψ = asin(sin ρ / sin θ_d) of its azimuth (the largest
//! azimuth difference of any point of the cap). Bucket entries are kept in the caller's order.

use glam::DVec3;
use std::f64::consts::{PI, TAU};

const ROWS: usize = 24;
const COLS: usize = 48;

/// Unit vectors bucketed on the sphere.
#[derive(Clone, Debug)]
pub struct NormalIndex {
    buckets: Vec<Vec<usize>>,
}

fn polar(d: DVec3) -> (f64, f64) {
    (d.z.clamp(-1.0, 1.0).acos(), d.y.atan2(d.x))
}

fn cell(theta: f64, psi: f64) -> (usize, usize) {
    let r = ((theta / PI * ROWS as f64) as usize).min(ROWS - 1);
    let c = (((psi + PI) / TAU * COLS as f64) as usize).min(COLS - 1);
    (r, c)
}

impl NormalIndex {
    /// Indexes `normals` (unit vectors), visiting them in the order given by `order` (each
    /// bucket lists its entries in that order).
    pub fn new(normals: &[DVec3], order: &[usize]) -> NormalIndex {
        let mut buckets = vec![Vec::new(); ROWS * COLS];
        for &i in order {
            let (t, p) = polar(normals[i]);
            let (r, c) = cell(t, p);
            buckets[r * COLS + c].push(i);
        }
        NormalIndex { buckets }
    }

    /// The buckets that may hold a normal within angle `radius` of the unit vector `dir` (the
    /// unsorted reference of [`buckets_near_sorted`](Self::buckets_near_sorted), for the tests).
    #[cfg(test)]
    pub fn buckets_near(&self, dir: DVec3, radius: f64) -> impl Iterator<Item = &[usize]> {
        let (theta, psi) = polar(dir);
        let lo = theta - radius;
        let hi = theta + radius;
        let r0 = if lo <= 0.0 { 0 } else { cell(lo, 0.0).0 };
        let r1 = if hi >= PI { ROWS - 1 } else { cell(hi, 0.0).0 };
        let all_cols = lo <= 0.0 || hi >= PI || {
            let s = radius.sin() / theta.sin();
            s >= 1.0 || s.asin() >= PI
        };
        let (c0, span) = if all_cols {
            (0, COLS)
        } else {
            let dpsi = (radius.sin() / theta.sin()).asin();
            let width = TAU / COLS as f64;
            let first = ((psi - dpsi + PI) / width).floor() as i64;
            let last = ((psi + dpsi + PI) / width).floor() as i64;
            (
                first.rem_euclid(COLS as i64) as usize,
                ((last - first + 1) as usize).min(COLS),
            )
        };
        (r0..=r1).flat_map(move |r| {
            (0..span).map(move |k| self.buckets[r * COLS + (c0 + k) % COLS].as_slice())
        })
    }
}

impl NormalIndex {
    /// The non-empty buckets that may hold a normal within angle `radius` of the unit vector
    /// `dir`, nearest bucket centre first (ties in grid order), so that a search meets its best partners early.
    pub fn buckets_near_sorted(&self, dir: DVec3, radius: f64) -> Vec<&[usize]> {
        let (theta, psi) = polar(dir);
        let mut cells: Vec<(f64, usize)> = Vec::new();
        let (r0, r1, c0, span) = window(theta, psi, radius);
        for r in r0..=r1 {
            for k in 0..span {
                let c = (c0 + k) % COLS;
                let idx = r * COLS + c;
                if self.buckets[idx].is_empty() {
                    continue;
                }
                let t = (r as f64 + 0.5) * PI / ROWS as f64;
                let p = (c as f64 + 0.5) * TAU / COLS as f64 - PI;
                let centre = DVec3::new(t.sin() * p.cos(), t.sin() * p.sin(), t.cos());
                cells.push((-centre.dot(dir), idx));
            }
        }
        cells.sort_by(|a, b| a.0.total_cmp(&b.0).then(a.1.cmp(&b.1)));
        cells
            .into_iter()
            .map(|(_, i)| self.buckets[i].as_slice())
            .collect()
    }
}

/// Rows r0..=r1 and `span` columns from c0 (wrapping) covering the cap.
fn window(theta: f64, psi: f64, radius: f64) -> (usize, usize, usize, usize) {
    let lo = theta - radius;
    let hi = theta + radius;
    let r0 = if lo <= 0.0 { 0 } else { cell(lo, 0.0).0 };
    let r1 = if hi >= PI { ROWS - 1 } else { cell(hi, 0.0).0 };
    let s = if lo <= 0.0 || hi >= PI {
        2.0
    } else {
        radius.sin() / theta.sin()
    };
    if s >= 1.0 {
        return (r0, r1, 0, COLS);
    }
    let dpsi = s.asin();
    let width = TAU / COLS as f64;
    let first = ((psi - dpsi + PI) / width).floor() as i64;
    let last = ((psi + dpsi + PI) / width).floor() as i64;
    (
        r0,
        r1,
        first.rem_euclid(COLS as i64) as usize,
        ((last - first + 1) as usize).min(COLS),
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn queries_find_every_normal_within_the_radius() {
        // Deterministic spread of directions.
        let normals: Vec<DVec3> = (0..2000)
            .map(|i| {
                let f = i as f64 + 0.5;
                let z = 1.0 - 2.0 * f / 2000.0;
                let r = (1.0 - z * z).sqrt();
                let a = f * 2.399963229728653;
                DVec3::new(r * a.cos(), r * a.sin(), z)
            })
            .collect();
        let order: Vec<usize> = (0..normals.len()).collect();
        let index = NormalIndex::new(&normals, &order);
        for (q, radius) in [
            (7usize, 0.3),
            (1000, 0.9),
            (1999, 0.2),
            (0, 1.2),
            (555, 0.05),
        ] {
            let dir = normals[q];
            let mut found: Vec<usize> =
                index.buckets_near(dir, radius).flatten().copied().collect();
            found.sort_unstable();
            for (i, n) in normals.iter().enumerate() {
                if n.dot(dir) >= radius.cos() {
                    assert!(found.binary_search(&i).is_ok(), "missed {i} for query {q}");
                }
            }
            assert!(found.len() < normals.len() || radius > 1.0);
        }
    }
}
