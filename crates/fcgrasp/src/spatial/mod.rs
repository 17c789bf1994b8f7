//! Spatial (polyhedral) grasp planning: the paper's Section VII on triangle meshes.

pub mod cone;
pub mod convex;
pub mod face;
pub mod face_pair;
pub mod grasp;
pub mod mesh;
pub mod normal_index;
pub mod scene;
pub mod search;
pub mod shapes;
pub mod verify;
pub mod view;
pub mod weld;

pub use cone::SpatialCone;
pub use face::{
    ConvexPiece, FaceError, FaceOptions, FaceSet, MeshFriction, PlanarFace, PlaneFrame,
};
pub use face_pair::{criterion_1, solve_piece_pair, solve_segment_pair, PieceGrasp};
pub use grasp::{SpatialContact, SpatialGrasp};
pub use mesh::{MeshError, MeshNote, MeshOptions, Shell, TriangleMesh};
pub use scene::{scene, Scene};
pub use search::{plan_faces, plan_mesh, SpatialPlan, SpatialPlanOptions, SpatialStats};
pub use verify::{verify_spatial_grasp, SpatialVerificationFailure};
pub use view::{view_grasp, view_mesh, GraspView, MeshView, OrthoView, ViewTriangle};
