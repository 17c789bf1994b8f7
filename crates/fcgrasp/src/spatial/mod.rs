//! Spatial (polyhedral) grasp planning: the paper's Section VII on triangle meshes.

pub mod convex;
pub mod face;
pub mod mesh;
pub mod shapes;
pub mod weld;

pub use face::{
    ConvexPiece, FaceError, FaceOptions, FaceSet, MeshFriction, PlanarFace, PlaneFrame,
};
pub use mesh::{MeshError, MeshNote, MeshOptions, Shell, TriangleMesh};
