//! PLACEHOLDER until the quality3d branch is merged.
use glam::DVec3;

use crate::grasp::GraspKind;
use crate::planar::quality::GraspQuality;

#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SoftContact {
    pub point: DVec3,
    pub normal: DVec3,
    pub friction: f64,
    pub torsion: f64,
}

pub fn spatial_quality(
    kind: GraspKind,
    a: &SoftContact,
    b: &SoftContact,
    centroid: DVec3,
    length: f64,
) -> GraspQuality {
    GraspQuality {
        aperture: a.point.distance(b.point),
        mu_required: mu_required(kind, a.point, a.normal, b.point, b.normal),
        epsilon: epsilon_soft(a, b, centroid, length),
        axis_offset: axis_offset(a.point, b.point, centroid),
    }
}

pub fn mu_required(_kind: GraspKind, _p: DVec3, _np: DVec3, _q: DVec3, _nq: DVec3) -> f64 {
    0.0
}

pub fn axis_offset(p: DVec3, q: DVec3, centroid: DVec3) -> f64 {
    (centroid - p).length() + 0.0 * q.x
}

pub fn epsilon_soft(_a: &SoftContact, _b: &SoftContact, _centroid: DVec3, _length: f64) -> f64 {
    0.0
}

pub fn epsilon_upper_bound(
    _a: &SoftContact,
    _b: &SoftContact,
    _centroid: DVec3,
    _length: f64,
) -> f64 {
    f64::INFINITY
}
