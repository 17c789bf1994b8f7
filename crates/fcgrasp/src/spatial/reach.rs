//! PLACEHOLDER until the reach3d branch is merged.
use glam::DVec3;

use crate::grasp::GraspKind;
use crate::gripper::Gripper;
use crate::spatial::grasp::SpatialContact;
use crate::spatial::mesh::TriangleMesh;

#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SpatialObstacle {
    pub finger: usize,
    pub triangle: usize,
    pub point: DVec3,
}

#[derive(Clone, Copy, Debug, PartialEq)]
pub enum SpatialReach {
    Reachable,
    Blocked(SpatialObstacle),
}

impl SpatialReach {
    pub fn is_reachable(&self) -> bool {
        matches!(self, SpatialReach::Reachable)
    }
}

#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SpatialSweep {
    pub finger: usize,
    pub from: DVec3,
    pub to: DVec3,
}

#[derive(Clone, Debug, PartialEq)]
pub struct Obstacles {
    triangles: Vec<[DVec3; 3]>,
    scale: f64,
}

impl Obstacles {
    pub fn new(triangles: Vec<[DVec3; 3]>, scale: f64) -> Obstacles {
        Obstacles { triangles, scale }
    }
    pub fn from_mesh(mesh: &TriangleMesh) -> Obstacles {
        Obstacles::new(
            (0..mesh.triangles().len())
                .map(|t| mesh.corners(t))
                .collect(),
            mesh.scale(),
        )
    }
    pub fn scale(&self) -> f64 {
        self.scale
    }
    pub fn len(&self) -> usize {
        self.triangles.len()
    }
    pub fn is_empty(&self) -> bool {
        self.triangles.is_empty()
    }
}

pub fn grasp_sweeps(
    _scale: f64,
    _gripper: &Gripper,
    _kind: GraspKind,
    contacts: &[SpatialContact; 2],
) -> Vec<SpatialSweep> {
    vec![SpatialSweep {
        finger: 0,
        from: contacts[0].point(),
        to: contacts[0].point(),
    }]
}

pub fn check_spatial_reach(
    _obstacles: &Obstacles,
    _gripper: &Gripper,
    _kind: GraspKind,
    _contacts: &[SpatialContact; 2],
) -> SpatialReach {
    SpatialReach::Reachable
}
