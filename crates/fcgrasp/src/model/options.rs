//! Options shared by the planar and spatial searches.

/// Regions narrower than this fraction of the object's scale are not reported: such a grasp
/// exists only in exact arithmetic (e.g. at a single vertex).
pub const MIN_WIDTH_REL: f64 = 1e-10;

/// How edge pairs are enumerated. Both return the same ranked grasps.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub enum SearchMethod {
    /// Exact branch and bound over edge pairs.
    #[default]
    Pruned,
    /// Every edge pair (the reference).
    Exhaustive,
}
