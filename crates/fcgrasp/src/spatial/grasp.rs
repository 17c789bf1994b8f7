//! Grasp value types of the spatial planner. Plain data, ready to serialise.

use glam::DVec3;

use crate::model::GraspKind;
use crate::model::GraspQuality;
use crate::spatial::Reach;

/// One independent region of contact on a mesh face: a segment such that, with any point of
/// the partner region, the two soft-finger contacts are force-closure (Theorem 3).
#[derive(Clone, Debug, PartialEq)]
pub struct ContactRegion {
    pub shell: usize,
    /// Planar face index in [`FaceSet::faces`](crate::spatial::FaceSet::faces).
    pub face: usize,
    /// Convex piece index in [`FaceSet::pieces`](crate::spatial::FaceSet::pieces).
    pub piece: usize,
    /// Input triangle indices of the face.
    pub triangles: Vec<usize>,
    /// End points of the region (on the face's fitted plane).
    pub region: [DVec3; 2],
    /// Outward unit normal of the face.
    pub normal: DVec3,
    pub friction: f64,
}

impl ContactRegion {
    /// Length of the region: how far the fingertip may slip.
    pub fn width(&self) -> f64 {
        self.region[0].distance(self.region[1])
    }

    /// Midpoint: the contact point of the grasp the regions define.
    pub fn point(&self) -> DVec3 {
        0.5 * (self.region[0] + self.region[1])
    }
}

/// A two-finger force-closure grasp on a mesh: two independent regions of contact.
#[derive(Clone, Debug, PartialEq)]
pub struct Grasp {
    pub kind: GraspKind,
    /// On the piece with the lower index first.
    pub contacts: [ContactRegion; 2],
    /// False when other region pairs of the same widths exist on these segments (parallel
    /// segments: the regions may slide together).
    pub unique: bool,
    /// Quality measures of the centre grasp (soft fingers; see [`crate::spatial::quality`]).
    pub quality: GraspQuality,
    /// Whether sphere fingers can reach the contacts (see [`check_reach`](crate::spatial::check_reach)).
    pub reach: Reach,
}

impl Grasp {
    pub fn shell(&self) -> usize {
        self.contacts[0].shell
    }

    pub fn min_width(&self) -> f64 {
        self.contacts[0].width().min(self.contacts[1].width())
    }

    pub fn max_width(&self) -> f64 {
        self.contacts[0].width().max(self.contacts[1].width())
    }

    /// The contact points (region midpoints); the grasp axis joins them.
    pub fn points(&self) -> [DVec3; 2] {
        [self.contacts[0].point(), self.contacts[1].point()]
    }
}
