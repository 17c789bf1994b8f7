//! The words that the pictures' legends and the text reports share.

use fcgrasp::planar::PlanOptions;
use fcgrasp::{Gripper, Ranking};
use fcgrasp_io::fmt_num;

/// The sentence printed when the search finds nothing.
pub const NO_GRASP: &str = "no force-closure grasp exists for this object with the given friction";

/// The sentence printed when the search finds nothing: [`NO_GRASP`], and when gripper limits
/// or the reachable-only filter applied, that they did.
pub fn no_grasp_sentence(options: &PlanOptions) -> String {
    no_grasp_within(&options.gripper, options.reachable_only)
}

/// [`NO_GRASP`], and when the gripper's aperture limits or `reachable_only` applied, that
/// they did.
pub fn no_grasp_within(g: &Gripper, reachable_only: bool) -> String {
    if g.limits_aperture() || reachable_only {
        format!("{NO_GRASP} within the gripper's limits")
    } else {
        NO_GRASP.to_string()
    }
}

/// The order of the report, for the title line.
pub fn ranking_name(rank: Ranking) -> &'static str {
    match rank {
        Ranking::Width => "region widths",
        Ranking::Epsilon => "largest ε",
        Ranking::MuRequired => "least μ required",
        Ranking::AxisOffset => "smallest axis offset",
    }
}

/// The gripper, for people: `finger radius 0.4, aperture ≤ 5`; `None` for the default.
pub fn gripper_summary(g: &Gripper) -> Option<String> {
    let mut parts = Vec::new();
    if g.finger_radius() > 0.0 {
        parts.push(format!("finger radius {}", fmt_num(g.finger_radius())));
    } else {
        parts.push("point fingers".to_string());
    }
    match (g.min_aperture().filter(|&w| w > 0.0), g.max_aperture()) {
        (Some(w), Some(big)) => parts.push(format!("aperture {} to {}", fmt_num(w), fmt_num(big))),
        (Some(w), None) => parts.push(format!("aperture ≥ {}", fmt_num(w))),
        (None, Some(big)) => parts.push(format!("aperture ≤ {}", fmt_num(big))),
        (None, None) => {}
    }
    (*g != Gripper::default()).then(|| parts.join(", "))
}

/// `first` or `second`: a finger (0 or 1, the grasp's contact rows) for people.
pub fn finger_name(finger: usize) -> &'static str {
    if finger == 0 {
        "first"
    } else {
        "second"
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn gripper_summaries() {
        assert_eq!(gripper_summary(&Gripper::default()), None);
        let points = Gripper::try_new(None, Some(1.0), None).unwrap();
        assert_eq!(
            gripper_summary(&points).as_deref(),
            Some("point fingers, aperture ≥ 1")
        );
        let g = Gripper::try_new(Some(5.0), Some(0.5), Some(0.25)).unwrap();
        assert_eq!(
            gripper_summary(&g).as_deref(),
            Some("finger radius 0.25, aperture 0.5 to 5")
        );
        assert_eq!(
            no_grasp_within(&g, false),
            format!("{NO_GRASP} within the gripper's limits")
        );
    }
}
