//! Exact branch-and-bound search over edge pairs.
//!
//! PLACEHOLDER: enumerates every pair until the pruning is implemented.

use crate::planar::search::{evaluate, Candidate, KindFilter, TopK};
use crate::polygon::Polygon;

/// Same result as the exhaustive search.
pub(crate) fn search(polygon: &Polygon, k: usize, kinds: KindFilter, min_width: f64) -> (Vec<Candidate>, u64) {
    let n = polygon.edges().len();
    let mut top = TopK::new(k);
    let mut evaluated = 0;
    for i in 0..n {
        for j in i + 1..n {
            evaluate(polygon, i, j, kinds, min_width, &mut top);
            evaluated += 1;
        }
    }
    (top.into_sorted(), evaluated)
}
