//! Spatial (polyhedral) grasp planning: the paper's Section VII on triangle meshes.

pub mod mesh;
pub mod weld;

pub use mesh::{MeshError, MeshNote, MeshOptions, Shell, TriangleMesh};
