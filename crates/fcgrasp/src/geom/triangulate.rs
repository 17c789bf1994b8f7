//! Triangulation of simple polygons.

use glam::DVec2;

/// Triangles of a simple counter-clockwise polygon by ear clipping (O(n³), for small inputs).
pub fn ear_clip(ring: &[DVec2]) -> Vec<[usize; 3]> {
    let mut idx: Vec<usize> = (0..ring.len()).collect();
    let mut out = Vec::new();
    while idx.len() > 3 {
        let m = idx.len();
        let ear = (0..m).find(|&k| {
            let (a, b, c) = (
                ring[idx[(k + m - 1) % m]],
                ring[idx[k]],
                ring[idx[(k + 1) % m]],
            );
            (b - a).perp_dot(c - b) > 0.0
                && idx.iter().all(|&v| {
                    let q = ring[v];
                    q == a
                        || q == b
                        || q == c
                        || !((b - a).perp_dot(q - a) >= 0.0
                            && (c - b).perp_dot(q - b) >= 0.0
                            && (a - c).perp_dot(q - c) >= 0.0)
                })
        });
        let Some(k) = ear else { break };
        out.push([idx[(k + m - 1) % m], idx[k], idx[(k + 1) % m]]);
        idx.remove(k);
    }
    if idx.len() == 3 {
        out.push([idx[0], idx[1], idx[2]]);
    }
    out
}
