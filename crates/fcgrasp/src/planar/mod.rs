//! Planar (polygon) grasp planning.

pub mod edge_pair;
pub(crate) mod pruned;
pub mod search;

pub use edge_pair::{criterion_1, solve_edge_pair, PairSolution};
pub use search::{plan, KindFilter, Plan, PlanOptions, SearchMethod, SearchStats, MIN_WIDTH_REL};
