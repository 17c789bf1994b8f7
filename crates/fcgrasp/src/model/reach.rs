//! The verdict of a finger-approach check, in either dimension.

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
