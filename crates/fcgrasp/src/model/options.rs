//! Options shared by the planar and spatial searches.

/// Regions narrower than this fraction of the object's scale are not reported: such a grasp
/// exists only in exact arithmetic (e.g. at a single vertex).
pub const MIN_WIDTH_REL: f64 = 1e-10;

/// The minimum region width of a search: `min_width` when it is given, finite and ≥ 0 (a
/// negative or NaN value counts as 0 and ∞ as ∞, it is never an error), else
/// [`MIN_WIDTH_REL`] × `scale`.
pub(crate) fn resolve_min_width(min_width: Option<f64>, scale: f64) -> f64 {
    match min_width {
        Some(w) if w >= 0.0 => w,
        Some(_) => 0.0,
        None => MIN_WIDTH_REL * scale,
    }
}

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
