//! Quality measures of a grasp, the same for polygons and meshes.

/// Quality measures of the centre grasp.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct GraspQuality {
    /// Distance between the two contact points.
    pub aperture: f64,
    /// Smallest common friction coefficient at which the centre pair is force-closure:
    /// max(|**u**ᵢ·**w**| / **n**ᵢ·**w**, |**u**ⱼ·**w**| / −**n**ⱼ·**w**). Lower is more robust.
    /// `None` when no friction suffices (the axis does not point into the material at both
    /// contacts), which a reported grasp never has.
    pub mu_required: Option<f64>,
    /// Ferrari–Canny L1 measure ε (see `planar::quality::epsilon_l1` and
    /// `spatial::quality::epsilon_soft`): the radius of the largest ball about the origin in the
    /// grasp wrench space. It is the measure's value, not a flag: 0 exactly when the origin is not
    /// strictly inside (the pair is not force-closure), and > 0 for every reported grasp.
    pub epsilon: f64,
    /// Distance from the area centroid to the grasp axis. Smaller means less torque under gravity.
    pub axis_offset: f64,
}
