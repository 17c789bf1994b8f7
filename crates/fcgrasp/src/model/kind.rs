//! Grasp kinds: how the two fingers load the object.

use crate::model::Point;

/// How the two fingers load the object (paper, Criterion 2 and Fig. 10).
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub enum GraspKind {
    /// The contact segment lies in front of both edges and the fingers press towards each other.
    Squeeze,
    /// The contact segment lies behind both edges and the fingers press apart (e.g. inside a
    /// hole or a slot).
    Expand,
}

impl GraspKind {
    /// The direction in which the finger at **p** pushes, its partner at **q**: **q** − **p**
    /// for a squeeze (towards the partner), **p** − **q** for an expand (away from it). The
    /// partner pushes the opposite way; the pair is force-closure iff the segment between them
    /// lies in both friction cones so oriented.
    pub fn push_direction<P: Point>(self, p: P, q: P) -> P {
        match self {
            GraspKind::Squeeze => q - p,
            GraspKind::Expand => p - q,
        }
    }

    /// `"squeeze"` or `"expand"`.
    pub fn as_str(self) -> &'static str {
        match self {
            GraspKind::Squeeze => "squeeze",
            GraspKind::Expand => "expand",
        }
    }
}

impl std::fmt::Display for GraspKind {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.as_str())
    }
}

/// Which grasp kinds to report.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub enum KindFilter {
    #[default]
    All,
    Squeeze,
    Expand,
}

impl KindFilter {
    /// Whether grasps of `kind` pass the filter.
    pub fn admits(self, kind: GraspKind) -> bool {
        match self {
            KindFilter::All => true,
            KindFilter::Squeeze => kind == GraspKind::Squeeze,
            KindFilter::Expand => kind == GraspKind::Expand,
        }
    }
}
