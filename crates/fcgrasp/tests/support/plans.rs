//! Options shared by the tests that plan.

use fcgrasp::{PlanOptions, SearchMethod};

/// Options that report every grasp of a polygon with `n` planning edges (at most one per edge
/// pair and kind, so n² is enough), searched by `method`.
pub fn every_grasp(n: usize, method: SearchMethod) -> PlanOptions {
    PlanOptions {
        top_k: n * n,
        method,
        ..PlanOptions::default()
    }
}
