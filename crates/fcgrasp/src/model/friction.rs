//! The supported range of friction coefficients, shared by polygons and meshes.

/// Largest accepted friction coefficient μ (docs/DERIVATION.md §8). Up to it the cone half-angle
/// φ = atan μ stays at least 10⁻⁶ below π/2, so the two boundary rays of a cone, the cone
/// margins μ(**n**·**w**) − |**u**·**w**| and the effective planar friction of the mesh planner
/// (which squares μ) are all far from rounding, and every answer is exact. Beyond it, e.g. at
/// μ = 10¹⁶, the cones become indistinguishable from half-planes in f64 and grasps were lost;
/// larger coefficients are rejected instead. No physical contact comes near: rubber on rubber is
/// about 1.
pub const MAX_FRICTION: f64 = 1e6;

/// What is wrong with a friction coefficient, if anything.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum FrictionProblem {
    /// Negative, NaN or infinite.
    Invalid,
    /// Finite but above [`MAX_FRICTION`].
    TooLarge,
}

/// Checks one friction coefficient against the supported range 0 ≤ μ ≤ [`MAX_FRICTION`].
pub(crate) fn check_friction(mu: f64) -> Result<(), FrictionProblem> {
    if !(mu.is_finite() && mu >= 0.0) {
        Err(FrictionProblem::Invalid)
    } else if mu > MAX_FRICTION {
        Err(FrictionProblem::TooLarge)
    } else {
        Ok(())
    }
}
