//! The finger-approach check's sweeps and verdict, in either dimension.

use crate::model::{GraspKind, Gripper, Point};

/// Whether the fingers reach the contacts, or the first obstacle `O` that blocks one of them
/// ([`planar::Obstacle`](crate::planar::Obstacle): an edge; [`spatial::Obstacle`](crate::spatial::Obstacle):
/// a triangle).
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub enum Reach<O> {
    Reachable,
    Blocked(O),
}

impl<O> Reach<O> {
    pub fn is_reachable(&self) -> bool {
        matches!(self, Reach::Reachable)
    }
}

/// A straight sweep of finger `finger`'s centre from `from` to `to` (`P` is `DVec2` or
/// `DVec3`).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Sweep<P> {
    pub finger: usize,
    pub from: P,
    pub to: P,
}

/// The centre path of finger `finger` (radius r) touching a surface with outward unit normal
/// **n** at **c**, with the partner contact at `partner`: it ends at **c** + r**n** less δ along
/// the path, δ = 10⁻⁹·`scale`. A squeeze closes along the grasp axis from the open gripper
/// (`max_aperture`, or 2·`scale`, apart); an expand opens from the contacts' midpoint.
pub(crate) fn finger_sweep<P: Point>(
    scale: f64,
    gripper: &Gripper,
    kind: GraspKind,
    finger: usize,
    normal: P,
    c: P,
    partner: P,
) -> Sweep<P> {
    let lift = 1e-9 * scale;
    let end = c + normal * gripper.finger_radius();
    let mid = (c + partner) * 0.5;
    let (from, dir) = match kind {
        // With the contacts exactly 2r apart the path is empty: it still points the way the
        // finger moves, into the material (−n), so that the δ stop stays off the surface.
        GraspKind::Expand => (mid, (end - mid).try_normalize().unwrap_or(-normal)),
        GraspKind::Squeeze => {
            let axis = partner - c;
            let a = axis.try_normalize().unwrap_or(-normal);
            let open = gripper.max_aperture().unwrap_or(2.0 * scale);
            let travel = (0.5 * open - 0.5 * axis.length()).max(0.0);
            (end - a * (travel + lift), a)
        }
    };
    // Stop a hair (δ) short of the contact along the path, so that touching there, also at a
    // corner or edge where neighbouring elements pass through the contact, is not a collision.
    Sweep {
        finger,
        from,
        to: end - dir * lift,
    }
}
