//! Quality measures of a grasp, the same for polygons and meshes.

/// Quality measures of the centre grasp.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct GraspQuality {
    /// Distance between the two contact points.
    pub aperture: f64,
    /// Smallest common friction coefficient at which the centre pair is force-closure:
    /// max(|**u**ᵢ·**w**| / **n**ᵢ·**w**, |**u**ⱼ·**w**| / −**n**ⱼ·**w**). Lower is more robust.
    pub mu_required: f64,
    /// Ferrari–Canny L1 measure ε (see `planar::quality::epsilon_l1` and `spatial::quality::epsilon_soft`).
    pub epsilon: f64,
    /// Distance from the area centroid to the grasp axis. Smaller means less torque under gravity.
    pub axis_offset: f64,
}
