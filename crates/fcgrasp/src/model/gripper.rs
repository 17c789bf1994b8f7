//! A two-finger gripper: aperture limits and finger size.

use thiserror::Error;

/// Limits of a two-finger gripper, valid by construction ([`Gripper::try_new`]). `None` means
/// unconstrained; the default is point fingers with no aperture limit.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(try_from = "GripperFields"))]
pub struct Gripper {
    max_aperture: Option<f64>,
    min_aperture: Option<f64>,
    finger_radius: f64,
}

/// The unchecked fields of a [`Gripper`], as serialized.
#[cfg(feature = "serde")]
#[derive(serde::Deserialize)]
struct GripperFields {
    max_aperture: Option<f64>,
    min_aperture: Option<f64>,
    finger_radius: f64,
}

#[cfg(feature = "serde")]
impl TryFrom<GripperFields> for Gripper {
    type Error = GripperError;
    fn try_from(f: GripperFields) -> Result<Gripper, GripperError> {
        Gripper::try_new(f.max_aperture, f.min_aperture, Some(f.finger_radius))
    }
}

/// Why gripper limits were rejected.
#[derive(Clone, Debug, PartialEq, Error)]
#[non_exhaustive]
pub enum GripperError {
    /// A limit is negative, NaN or infinite.
    #[error("{field} must be a finite non-negative number, got {value}")]
    Invalid { field: &'static str, value: f64 },
    /// `min_aperture > max_aperture`.
    #[error("min_aperture {min} exceeds max_aperture {max}")]
    EmptyApertureRange { min: f64, max: f64 },
}

impl Gripper {
    /// Validated limits.
    pub fn try_new(
        max_aperture: Option<f64>,
        min_aperture: Option<f64>,
        finger_radius: Option<f64>,
    ) -> Result<Gripper, GripperError> {
        let check = |field: &'static str, v: Option<f64>| match v {
            Some(value) if !(value.is_finite() && value >= 0.0) => {
                Err(GripperError::Invalid { field, value })
            }
            _ => Ok(()),
        };
        check("max_aperture", max_aperture)?;
        check("min_aperture", min_aperture)?;
        check("finger_radius", finger_radius)?;
        if let (Some(min), Some(max)) = (min_aperture, max_aperture) {
            if min > max {
                return Err(GripperError::EmptyApertureRange { min, max });
            }
        }
        Ok(Gripper {
            max_aperture,
            min_aperture,
            finger_radius: finger_radius.unwrap_or(0.0),
        })
    }

    /// Point fingers, or disk / sphere fingertips of radius `r` with no aperture limit.
    pub fn try_with_finger_radius(r: f64) -> Result<Gripper, GripperError> {
        Gripper::try_new(None, None, Some(r))
    }

    /// Largest distance between the two contact points.
    pub fn max_aperture(&self) -> Option<f64> {
        self.max_aperture
    }

    /// Smallest distance between the two contact points.
    pub fn min_aperture(&self) -> Option<f64> {
        self.min_aperture
    }

    /// Radius of the disk (2-D) or sphere (3-D) fingertips; 0 models point fingers.
    pub fn finger_radius(&self) -> f64 {
        self.finger_radius
    }

    /// Whether the aperture limits constrain anything.
    pub fn limits_aperture(&self) -> bool {
        self.max_aperture.is_some() || self.min_aperture.is_some_and(|w| w > 0.0)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn validation() {
        assert!(Gripper::try_new(Some(2.0), Some(1.0), Some(0.1)).is_ok());
        assert_eq!(
            Gripper::try_new(Some(1.0), Some(2.0), None),
            Err(GripperError::EmptyApertureRange { min: 2.0, max: 1.0 })
        );
        assert!(matches!(
            Gripper::try_new(None, None, Some(-1.0)),
            Err(GripperError::Invalid {
                field: "finger_radius",
                ..
            })
        ));
        assert!(matches!(
            Gripper::try_new(Some(f64::NAN), None, None),
            Err(GripperError::Invalid { .. })
        ));
        assert!(!Gripper::default().limits_aperture());
    }
}
