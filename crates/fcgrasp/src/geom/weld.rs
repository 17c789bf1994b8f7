//! Welding of duplicate vertices with a hash grid.
//!
//! Files often split one surface vertex into several copies (at UV or normal seams, or because
//! STL stores every triangle's corners separately). Two vertices are merged when they lie within
//! `tol` of each other, where `tol` is relative to the bounding-box diagonal. The grid has cells
//! of side `tol`, so every vertex within `tol` of a point lies in one of the 27 cells around it:
//! the cost is linear in the number of vertices, never quadratic.
//!
//! The merge is greedy in input order: a vertex joins the first kept representative within
//! `tol`, else it becomes a representative itself. This is deterministic, and chains of vertices
//! each within `tol` of the next are not merged transitively beyond one step.

use std::collections::HashMap;

use glam::DVec3;

/// The result of welding: kept positions and, for each input vertex, its kept index.
#[derive(Clone, Debug, PartialEq)]
pub struct Weld {
    /// Representatives, in order of first occurrence.
    pub positions: Vec<DVec3>,
    /// `remap[v]` is the representative of input vertex `v`.
    pub remap: Vec<usize>,
}

/// Welds `points` with absolute tolerance `tol` (≥ 0; 0 merges only identical positions).
pub fn weld(points: &[DVec3], tol: f64) -> Weld {
    let mut positions = Vec::with_capacity(points.len());
    let mut remap = Vec::with_capacity(points.len());
    if tol <= 0.0 || !tol.is_finite() {
        let mut exact: HashMap<[u64; 3], usize> = HashMap::with_capacity(points.len());
        for p in points {
            // -0.0 and 0.0 are the same point.
            let key = [p.x + 0.0, p.y + 0.0, p.z + 0.0].map(f64::to_bits);
            let id = *exact.entry(key).or_insert_with(|| {
                positions.push(*p);
                positions.len() - 1
            });
            remap.push(id);
        }
        return Weld { positions, remap };
    }
    let inv = 1.0 / tol;
    let cell = |p: DVec3| -> [i64; 3] { [p.x, p.y, p.z].map(|c| (c * inv).floor() as i64) };
    let mut grid: HashMap<[i64; 3], Vec<usize>> = HashMap::with_capacity(points.len());
    let tol2 = tol * tol;
    for p in points {
        let c = cell(*p);
        let mut found: Option<usize> = None;
        for dx in -1..=1 {
            for dy in -1..=1 {
                for dz in -1..=1 {
                    let Some(ids) = grid.get(&[c[0] + dx, c[1] + dy, c[2] + dz]) else {
                        continue;
                    };
                    for &id in ids {
                        if positions[id].distance_squared(*p) <= tol2
                            && found.is_none_or(|f| id < f)
                        {
                            found = Some(id);
                        }
                    }
                }
            }
        }
        let id = match found {
            Some(id) => id,
            None => {
                positions.push(*p);
                let id = positions.len() - 1;
                grid.entry(c).or_default().push(id);
                id
            }
        };
        remap.push(id);
    }
    Weld { positions, remap }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn merges_copies_within_tolerance_only() {
        let pts = [
            DVec3::new(0.0, 0.0, 0.0),
            DVec3::new(1.0, 0.0, 0.0),
            DVec3::new(1e-10, 0.0, -1e-10),
            DVec3::new(1.0, 2e-6, 0.0),
            DVec3::new(-0.0, 0.0, 0.0),
        ];
        let w = weld(&pts, 1e-9);
        assert_eq!(w.remap, vec![0, 1, 0, 2, 0]);
        assert_eq!(w.positions.len(), 3);
        let exact = weld(&pts, 0.0);
        assert_eq!(exact.remap, vec![0, 1, 2, 3, 0]);
    }

    #[test]
    fn neighbours_across_cell_boundaries_are_found() {
        // Two points straddling a grid line, 0.9 tol apart.
        let tol = 0.1;
        let pts = [DVec3::new(0.0999, 0.5, 0.5), DVec3::new(0.1008, 0.5, 0.5)];
        assert_eq!(weld(&pts, tol).remap, vec![0, 0]);
    }
}
