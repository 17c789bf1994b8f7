//! Grasp value types.

use glam::DVec2;

use crate::model::{GraspKind, GraspQuality};
use crate::planar::Reach;

/// One independent region of contact: a segment of one planning edge such that, together with
/// any point of the partner region, the contact pair is force-closure.
///
/// The region is closed here because it is the limit of the optimal open regions: its end points
/// lie on the boundary of the grasp generating cone, every interior point is strictly
/// force-closure.
#[derive(Clone, Copy, Debug, PartialEq)]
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

impl ContactRegion {
    /// Width of the region: how far the fingertip may slip along the edge.
    pub fn width(&self) -> f64 {
        (self.end - self.start).length()
    }

    /// Centre of the region: the contact point of the grasp the regions define.
    pub fn midpoint(&self) -> DVec2 {
        (self.start + self.end) * 0.5
    }
}

/// A two-finger force-closure grasp on a polygon: two independent regions of contact.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Grasp {
    pub kind: GraspKind,
    /// The regions, on the edge with the smaller planning index first.
    pub contacts: [ContactRegion; 2],
    /// False when other region pairs with the same widths exist (parallel edges, footnote 2 of
    /// the paper); the reported pair is then the centred one.
    pub unique: bool,
    /// Quality measures of the centre grasp.
    pub quality: GraspQuality,
    /// Whether the fingers can reach the contacts (see [`check_reach`](crate::planar::check_reach)).
    pub reach: Reach,
}

impl Grasp {
    /// The smaller region width (first ranking key).
    pub fn min_width(&self) -> f64 {
        self.contacts[0].width().min(self.contacts[1].width())
    }

    /// The larger region width (second ranking key).
    pub fn max_width(&self) -> f64 {
        self.contacts[0].width().max(self.contacts[1].width())
    }

    /// The contact points of the grasp the regions define (their midpoints).
    pub fn points(&self) -> [DVec2; 2] {
        [self.contacts[0].midpoint(), self.contacts[1].midpoint()]
    }
}
