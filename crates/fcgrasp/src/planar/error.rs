//! Validation errors for polygon input.
//!
//! Rings are numbered as in the input: ring 0 is the outer ring, ring r ≥ 1 is hole r − 1.
//! Vertices and edges are numbered as in the input ring (edge k runs from vertex k to vertex
//! k + 1, wrapping around), before repeated vertices are dropped.

use thiserror::Error;

/// Why a polygon was rejected.
#[derive(Clone, Debug, PartialEq, Error)]
#[non_exhaustive]
pub enum PolygonError {
    /// A ring has fewer than three distinct vertices.
    #[error("ring {ring}: {count} distinct vertices, at least 3 are needed")]
    TooFewVertices { ring: usize, count: usize },
    /// A coordinate is NaN or infinite.
    #[error("ring {ring}, vertex {vertex}: coordinate is not finite")]
    NonFiniteCoordinate { ring: usize, vertex: usize },
    /// A ring encloses no area (all of its vertices are collinear).
    #[error("ring {ring}: zero area (all vertices are collinear)")]
    ZeroArea { ring: usize },
    /// Two edges of the same ring intersect other than at a shared vertex of consecutive edges.
    #[error("ring {ring}: edge {edge_a} and edge {edge_b} intersect (the ring is not simple)")]
    SelfIntersection {
        ring: usize,
        edge_a: usize,
        edge_b: usize,
    },
    /// Two rings touch or cross.
    #[error("ring {ring_a} edge {edge_a} and ring {ring_b} edge {edge_b} intersect (rings must be disjoint)")]
    RingsIntersect {
        ring_a: usize,
        edge_a: usize,
        ring_b: usize,
        edge_b: usize,
    },
    /// A hole does not lie inside the outer ring.
    #[error("ring {ring}: the hole lies outside the outer ring")]
    HoleOutside { ring: usize },
    /// A hole lies inside another hole.
    #[error("ring {ring}: the hole lies inside hole ring {container}")]
    HoleInsideHole { ring: usize, container: usize },
    /// A coordinate's magnitude exceeds [`MAX_COORDINATE`](crate::planar::MAX_COORDINATE), where
    /// the exact predicates' products would overflow.
    #[error("ring {ring}, vertex {vertex}: coordinate {value:e} is out of the supported range (|x| ≤ 1e120)")]
    CoordinateOutOfRange {
        ring: usize,
        vertex: usize,
        value: f64,
    },
    /// The larger side of the outer ring's bounding box is smaller than
    /// [`MIN_SCALE`](crate::planar::MIN_SCALE), where products of coordinate differences underflow.
    #[error(
        "the object is too small to plan reliably (size {size:.3e}; rescale it to at least 1e-120)"
    )]
    TooSmall { size: f64 },
    /// The single friction coefficient is negative, NaN or infinite.
    #[error("friction coefficient {value} must be finite and non-negative")]
    InvalidUniformFriction { value: f64 },
    /// The single friction coefficient exceeds [`MAX_FRICTION`](crate::MAX_FRICTION).
    #[error("friction coefficient {value:e} is out of the supported range (μ ≤ 1e6)")]
    UniformFrictionOutOfRange { value: f64 },
    /// A per-edge friction coefficient exceeds [`MAX_FRICTION`](crate::MAX_FRICTION).
    #[error("ring {ring}, edge {edge}: friction coefficient {value:e} is out of the supported range (μ ≤ 1e6)")]
    FrictionOutOfRange {
        ring: usize,
        edge: usize,
        value: f64,
    },
    /// A per-edge friction coefficient is negative, NaN or infinite.
    #[error(
        "ring {ring}, edge {edge}: friction coefficient {value} must be finite and non-negative"
    )]
    InvalidFriction {
        ring: usize,
        edge: usize,
        value: f64,
    },
    /// A per-edge friction list does not have one entry per edge of its ring.
    #[error("ring {ring}: {found} friction coefficients for {expected} edges")]
    FrictionCountMismatch {
        ring: usize,
        expected: usize,
        found: usize,
    },
    /// The per-edge friction lists do not match the holes one to one.
    #[error("friction is given for {found} holes, but the polygon has {expected}")]
    FrictionHoleCountMismatch { expected: usize, found: usize },
}
