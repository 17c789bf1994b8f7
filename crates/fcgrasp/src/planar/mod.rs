//! Planar (polygon) grasp planning.

pub mod aperture;
pub mod edge_pair;
pub(crate) mod pruned;
pub mod quality;
pub mod reach;
pub mod search;

pub use edge_pair::{criterion_1, solve_edge_pair, PairSolution};
pub use quality::GraspQuality;
pub use reach::{Obstacle, Reach};
pub use search::{
    plan, KindFilter, Plan, PlanOptions, Ranking, SearchMethod, SearchStats, MIN_WIDTH_REL,
};
