//! The JSON documents of a plan, for programs: [`plan_json`] of a polygon's plan
//! ([`planar`]), [`mesh_plan_json`] of a mesh's ([`spatial`]). Their field names are a contract
//! other tools read; both have the same shape:
//!
//! ```json
//! {"grasps": [{"kind": "squeeze", "min_width": …, "max_width": …,
//!              "aperture": …, "mu_required": …, "epsilon": …, "axis_offset": …,
//!              "unique": false, "reachable": true, "obstacle": null,
//!              "contacts": [{…}, {…}]}, …],
//!  "stats": {…},
//!  "notes": ["…"]}
//! ```
//!
//! Write them with [`crate::json_text`] (pretty, number lists on one line).

pub(crate) mod planar;
pub(crate) mod spatial;

use std::fmt::Display;
use std::time::Duration;

use fcgrasp::{Grasp, GraspQuality, Reach, Region};
use serde::Serialize;

pub use planar::plan_json;
pub use spatial::mesh_plan_json;

/// The document of a plan: its grasps `G`, best first, the search's stats `S` and the notes
/// about the input.
#[derive(Debug, Serialize)]
pub struct PlanJson<G, S> {
    pub grasps: Vec<G>,
    pub stats: S,
    pub notes: Vec<String>,
}

/// One grasp: its kind, the widths of its two regions, the quality of its centre grasp,
/// whether the fingers reach it (else the obstacle `O`) and its two contact regions `C`.
#[derive(Debug, Serialize)]
pub struct GraspJson<O, C> {
    pub kind: &'static str,
    pub min_width: f64,
    pub max_width: f64,
    #[serde(flatten)]
    pub quality: QualityJson,
    pub unique: bool,
    pub reachable: bool,
    /// `None` (JSON `null`) when reachable.
    pub obstacle: Option<O>,
    pub contacts: [C; 2],
}

/// The quality measures of a grasp's centre contacts, polygon or mesh.
#[derive(Debug, Serialize)]
pub struct QualityJson {
    pub aperture: f64,
    /// `None` (JSON `null`) for +∞.
    pub mu_required: Option<f64>,
    pub epsilon: f64,
    pub axis_offset: f64,
}

impl From<&GraspQuality> for QualityJson {
    fn from(q: &GraspQuality) -> QualityJson {
        QualityJson {
            aperture: q.aperture,
            mu_required: q.mu_required,
            epsilon: q.epsilon,
            axis_offset: q.axis_offset,
        }
    }
}

impl<'a, R, O, C> From<&'a Grasp<R>> for GraspJson<O, C>
where
    R: Region,
    O: From<&'a R::Obstacle>,
    C: From<&'a R>,
{
    /// The document of a grasp of either dimension, from the documents of its obstacle and its
    /// contacts.
    fn from(g: &'a Grasp<R>) -> Self {
        let obstacle = match &g.reach {
            Reach::Reachable => None,
            Reach::Blocked(o) => Some(O::from(o)),
        };
        GraspJson {
            kind: g.kind.as_str(),
            min_width: g.min_width(),
            max_width: g.max_width(),
            quality: QualityJson::from(&g.quality),
            unique: g.unique,
            reachable: obstacle.is_none(),
            obstacle,
            contacts: g.contacts.each_ref().map(C::from),
        }
    }
}

/// A plan document from the grasps of either dimension, the stats and the notes.
pub(crate) fn document<'a, R, O, C, S>(
    grasps: &'a [Grasp<R>],
    stats: S,
    notes: &[impl Display],
) -> PlanJson<GraspJson<O, C>, S>
where
    R: Region,
    O: From<&'a R::Obstacle>,
    C: From<&'a R>,
{
    PlanJson {
        grasps: grasps.iter().map(GraspJson::from).collect(),
        stats,
        notes: notes.iter().map(ToString::to_string).collect(),
    }
}

/// A duration in milliseconds.
pub(crate) fn millis(d: Duration) -> f64 {
    d.as_secs_f64() * 1e3
}
