//! # fcgrasp
//!
//! Exact two-finger force-closure grasps of polygons, after Ponce-style *independent regions of
//! contact* as constructed in closed form by "Fast Construction of Force-Closure Grasps"
//! (IEEE Trans. Robotics and Automation 12(4), 1996), with the transcription's errors corrected.
//!
//! Given a polygon (non-convex, with holes, friction per edge) the planner returns, for the best
//! edge pairs, one segment on each edge such that *every* choice of one fingertip position in
//! each segment is force-closure, with the segments as wide as possible (the smaller width first,
//! then the larger).
//!
//! ```
//! use fcgrasp::{plan, PlanOptions, Polygon, GraspKind};
//!
//! // A 2 × 1 rectangle with friction 0.5.
//! let rect = Polygon::try_from_arrays(&[[0.0, 0.0], [2.0, 0.0], [2.0, 1.0], [0.0, 1.0]], &[], 0.5)?;
//! let result = plan(&rect, &PlanOptions::default());
//! let best = &result.grasps[0];
//! assert_eq!(best.kind, GraspKind::Squeeze);
//! // End to end, the fingers may sit anywhere on the short sides: μ · 2 ≥ 1.
//! assert!((best.min_width() - 1.0).abs() < 1e-12);
//! // Across the long sides they may slip by μ · h = 0.5 · 1.
//! assert!((result.grasps[1].min_width() - 0.5).abs() < 1e-12);
//! # Ok::<(), fcgrasp::PolygonError>(())
//! ```

pub mod aperture;
pub mod edge;
pub mod error;
pub mod friction;
pub mod grasp;
pub mod gripper;
pub mod orientation;
pub mod planar;
pub mod polygon;
pub mod segment;
pub mod shapes;
pub mod spatial;
pub(crate) mod validate;
pub mod verify;

pub use edge::Edge;
pub use error::PolygonError;
pub use friction::FrictionCone;
pub use glam::DVec2;
pub use grasp::{ContactRegion, Grasp, GraspKind};
pub use gripper::{Gripper, GripperError};
pub use orientation::Orientation;
pub use planar::{
    plan, GraspQuality, KindFilter, Plan, PlanOptions, Ranking, Reach, SearchMethod, SearchStats,
};
pub use polygon::{Friction, Polygon, PolygonNote, Ring};
