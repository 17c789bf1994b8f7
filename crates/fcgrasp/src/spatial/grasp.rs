//! Grasp value types of the spatial planner. Plain data, ready to serialise.

use glam::DVec3;

use crate::model::impl_region;
use crate::spatial::Obstacle;

/// One independent region of contact on a mesh face: a segment such that, with any point of
/// the partner region, the two soft-finger contacts are force-closure (Theorem 3).
#[derive(Clone, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct ContactRegion {
    pub shell: usize,
    /// Planar face index in [`FaceSet::faces`](crate::spatial::FaceSet::faces).
    pub face: usize,
    /// Convex piece index in [`FaceSet::pieces`](crate::spatial::FaceSet::pieces).
    pub piece: usize,
    /// Input triangle indices of the face.
    pub triangles: Vec<usize>,
    /// First end point of the region (on the face's fitted plane).
    pub start: DVec3,
    /// Second end point of the region.
    pub end: DVec3,
    /// Outward unit normal of the face.
    pub normal: DVec3,
    pub friction: f64,
}

impl_region!(ContactRegion, DVec3, Obstacle);

/// A two-finger force-closure grasp on a mesh: two independent regions of contact (soft
/// fingers, Theorem 3), on the convex piece with the lower index first. The shell of the grasp
/// is that of its contacts, `contacts[0].shell`.
pub type Grasp = crate::model::Grasp<ContactRegion>;

impl Grasp {
    /// The shell both contacts lie on.
    pub fn shell(&self) -> usize {
        self.contacts[0].shell
    }
}
