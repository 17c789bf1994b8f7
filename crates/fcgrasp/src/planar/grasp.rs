//! Grasp value types.

use glam::DVec2;

use crate::model::impl_region;
use crate::planar::Obstacle;

/// One independent region of contact: a segment of one planning edge such that, together with
/// any point of the partner region, the contact pair is force-closure.
///
/// The region is closed here because it is the limit of the optimal open regions: its end points
/// lie on the boundary of the grasp generating cone, every interior point is strictly
/// force-closure.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct ContactRegion {
    /// Ring of the edge (0 = outer, r ≥ 1 = hole r − 1).
    pub ring: usize,
    /// Planning edge index in [`Polygon::edges`](crate::planar::Polygon::edges).
    pub edge: usize,
    /// Input edge (within `ring`) that contains `start`.
    pub input_edge: usize,
    /// First end point, in the input ring's direction.
    pub start: DVec2,
    /// Second end point, in the input ring's direction.
    pub end: DVec2,
    /// Friction coefficient of the edge.
    pub friction: f64,
}

impl_region!(ContactRegion, DVec2, Obstacle);

/// A two-finger force-closure grasp on a polygon: two independent regions of contact, on the
/// edge with the smaller planning index first.
pub type Grasp = crate::model::Grasp<ContactRegion>;
