//! Spatial (polyhedral) grasp planning: the paper's Section VII on triangle meshes.
//!
//! Two soft-finger contacts at **p** and **q** are force-closure iff the segment **pq** lies
//! strictly inside both friction cones (Theorem 3). The planner returns, for the best pairs of
//! planar face pieces, one *segment* on each face such that every choice of one fingertip
//! position on each segment is force-closure, ranked by the smaller segment width, then the
//! larger (Definition 3).
//!
//! Pipeline:
//!
//! 1. [`TriangleMesh::try_new`]: welding (hash grid, tolerance relative to the bounding-box
//!    diagonal), degenerate triangles (exact predicate), open / non-manifold / inconsistently
//!    oriented edges (typed [`MeshError`]s with triangle and edge), shells (edge-connected
//!    components), outward orientation by signed volume per closed shell ([`MeshNote::Flipped`]).
//!    `allow_open` accepts open meshes with their normals as given.
//! 2. [`FaceSet::build`]: coplanar triangles merged into planar faces, each split into convex
//!    pieces (Hertel–Mehlhorn style merging of its triangles).
//! 3. [`solve_piece_pair`]: the 3-D necessary criteria, then the paper's construction (project
//!    one face onto the other's plane along the rotation's direction, intersect, longest chord,
//!    map back) and the planar closed form on the two chords, which are coplanar, so that the
//!    planar solve is *exact* for them; see [`face_pair`] for what is exact and what is not.
//! 4. [`plan_faces`]: exhaustive or pruned search (normal-sphere index, diameter bound against
//!    the K-th best), deterministic ranking, every grasp re-checked by [`verify_spatial_grasp`].
//! 5. The gripper ([`SpatialPlanOptions::gripper`]): regions trimmed to the aperture range
//!    ([`crate::aperture`]), sphere fingers swept against the mesh's triangles ([`reach`]), the
//!    quality measures of soft fingers ([`quality`]: μ required, Ferrari–Canny ε in six
//!    dimensions, axis offset from the shell's volume centroid, [`mass`]), and exact top-K under
//!    every [`Ranking`](crate::Ranking).
//! 6. Pictures: [`view_mesh`] / [`view_grasp`] (orthographic 2-D data for an SVG writer) and
//!    [`scene()`] (coloured triangles for a PLY writer).
//!
//! ```
//! use fcgrasp::spatial::{shapes, FaceOptions, FaceSet, MeshFriction, MeshOptions, TriangleMesh};
//! use fcgrasp::spatial::{plan_faces, verify_spatial_grasp, SpatialPlanOptions};
//! use fcgrasp::GraspKind;
//! use glam::DVec3;
//!
//! // A unit cube, friction 0.5: opposite faces, the fingers may slip by μ · 1 along a diagonal.
//! let (positions, triangles) = shapes::cuboid(DVec3::ONE);
//! let mesh = TriangleMesh::try_new(positions, triangles, MeshOptions::default())?;
//! let faces = FaceSet::build(&mesh, &FaceOptions { friction: MeshFriction::Uniform(0.5), ..FaceOptions::default() })?;
//! let plan = plan_faces(&faces, &SpatialPlanOptions::default());
//! assert_eq!(plan.grasps.len(), 3);
//! let best = &plan.grasps[0];
//! assert_eq!(best.kind, GraspKind::Squeeze);
//! assert!((best.min_width() - 0.5).abs() < 1e-12);
//! assert_eq!(verify_spatial_grasp(&faces, best), Ok(()));
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```

pub mod cone;
pub mod convex;
pub mod distance;
pub mod face;
pub mod face_pair;
pub mod grasp;
pub mod mass;
pub mod mesh;
pub mod normal_index;
pub mod quality;
pub mod reach;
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
pub use mass::ShellMass;
pub use mesh::{MeshError, MeshNote, MeshOptions, Shell, TriangleMesh};
pub use scene::{scene, Scene};
pub use search::{
    plan_faces, plan_mesh, SpatialPlan, SpatialPlanOptions, SpatialStats, DEFAULT_TORSION,
};
pub use verify::{verify_spatial_grasp, SpatialVerificationFailure};
pub use view::{view_grasp, view_mesh, GraspView, MeshView, OrthoView, ViewTriangle};
