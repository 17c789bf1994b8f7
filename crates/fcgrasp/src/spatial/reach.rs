//! Whether sphere fingers can reach a grasp on a mesh (in progress).
