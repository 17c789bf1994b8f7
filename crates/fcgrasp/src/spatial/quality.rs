//! Quality measures of a two-soft-finger grasp on a mesh (in progress).
