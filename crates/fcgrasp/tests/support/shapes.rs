//! Random polygons for property tests: non-convex star-shaped outer rings with up to three
//! star-shaped holes, mixed per-edge friction, either input orientation, any placement.

use std::f64::consts::PI;

use fcgrasp::planar::{Friction, Polygon};
use fcgrasp::DVec2;
use proptest::prelude::*;

/// A star-shaped ring around the origin: vertex k at angle 2π(k + jitter_k)/n and radius r_k.
#[derive(Clone, Debug)]
pub struct StarRing {
    /// Angular jitter per vertex, in (−0.2, 0.2) of the nominal spacing (keeps every gap < π).
    pub jitter: Vec<f64>,
    /// Radius per vertex, relative to the ring's size.
    pub radius: Vec<f64>,
    /// Reverse the vertex order on input.
    pub reversed: bool,
    /// Friction per input edge (used unless the spec has uniform friction).
    pub friction: Vec<f64>,
}

impl StarRing {
    pub fn points(&self, centre: DVec2, size: f64) -> Vec<DVec2> {
        let n = self.radius.len();
        (0..n)
            .map(|k| {
                let t = 2.0 * PI * (k as f64 + self.jitter[k]) / n as f64;
                centre + size * self.radius[k] * DVec2::new(t.cos(), t.sin())
            })
            .collect()
    }
}

#[derive(Clone, Debug)]
pub struct PolygonSpec {
    pub outer: StarRing,
    pub holes: Vec<StarRing>,
    /// Size of each hole relative to the space available to it, in (0.3, 1).
    pub hole_size: f64,
    /// Rotation of the hole layout.
    pub hole_phase: f64,
    /// `Some(μ)` for uniform friction.
    pub uniform: Option<f64>,
    pub rotation: f64,
    pub scale: f64,
    pub translation: DVec2,
}

fn friction_value() -> impl Strategy<Value = f64> {
    prop_oneof![1 => Just(0.0), 1 => 0.05f64..0.3, 4 => 0.0f64..1.2]
}

fn star_ring(
    n: std::ops::RangeInclusive<usize>,
    radius: std::ops::Range<f64>,
) -> impl Strategy<Value = StarRing> {
    n.prop_flat_map(move |n| {
        (
            prop::collection::vec(-0.2f64..0.2, n),
            prop::collection::vec(radius.clone(), n),
            any::<bool>(),
            prop::collection::vec(friction_value(), n),
        )
            .prop_map(|(jitter, radius, reversed, friction)| StarRing {
                jitter,
                radius,
                reversed,
                friction,
            })
    })
}

pub fn polygon_spec(max_outer: usize) -> impl Strategy<Value = PolygonSpec> {
    (
        star_ring(3..=max_outer, 0.3..1.0),
        prop::collection::vec(star_ring(3..=7, 0.4..1.0), 0..=3),
        0.3f64..1.0,
        0.0f64..(2.0 * PI),
        prop_oneof![2 => Just(None), 1 => (0.0f64..1.2).prop_map(Some)],
        0.0f64..(2.0 * PI),
        -3.0f64..3.0,
        (-100.0f64..100.0, -100.0f64..100.0),
    )
        .prop_map(
            |(outer, holes, hole_size, hole_phase, uniform, rotation, log_scale, (tx, ty))| {
                let scale = 10f64.powf(log_scale);
                PolygonSpec {
                    outer,
                    holes,
                    hole_size,
                    hole_phase,
                    uniform,
                    rotation,
                    scale,
                    translation: DVec2::new(tx, ty) * scale,
                }
            },
        )
}

impl PolygonSpec {
    /// The rings in world coordinates (before reversal): outer first.
    pub fn rings(&self) -> Vec<Vec<DVec2>> {
        let outer = self.outer.points(DVec2::ZERO, 1.0);
        // Radius of a disk around the origin inside the outer ring.
        let n = outer.len();
        let rho = (0..n)
            .map(|k| {
                let (a, b) = (outer[k], outer[(k + 1) % n]);
                a.perp_dot(b).abs() / (b - a).length()
            })
            .fold(f64::INFINITY, f64::min);
        let h = self.holes.len();
        let mut rings = vec![outer];
        for (k, hole) in self.holes.iter().enumerate() {
            // Holes in disjoint disks of radius r around points at 0.5ρ, inside the disk ρ.
            let (centre, r) = if h == 1 {
                (0.5 * rho * DVec2::from_angle(self.hole_phase), 0.48 * rho)
            } else {
                let t = self.hole_phase + 2.0 * PI * k as f64 / h as f64;
                (
                    0.5 * rho * DVec2::from_angle(t),
                    0.48 * rho * (PI / h as f64).sin(),
                )
            };
            rings.push(hole.points(centre, r * self.hole_size));
        }
        let rot = DVec2::from_angle(self.rotation);
        rings
            .into_iter()
            .map(|ring| {
                ring.into_iter()
                    .map(|p| self.translation + self.scale * rot.rotate(p))
                    .collect()
            })
            .collect()
    }

    pub fn polygon(&self) -> Polygon {
        self.polygon_mapped(|p| p)
    }

    /// The rings exactly as passed to `Polygon::try_new` (outer first, each possibly reversed),
    /// every vertex mapped by `map`.
    pub fn input_rings(&self, map: impl Fn(DVec2) -> DVec2) -> Vec<Vec<DVec2>> {
        let specs: Vec<&StarRing> = std::iter::once(&self.outer).chain(&self.holes).collect();
        self.rings()
            .into_iter()
            .zip(&specs)
            .map(|(ring, spec)| {
                let mut ring: Vec<DVec2> = ring.into_iter().map(&map).collect();
                if spec.reversed {
                    ring.reverse();
                }
                ring
            })
            .collect()
    }

    /// The polygon with every input vertex mapped by `map` (e.g. a rigid motion or a mirror),
    /// keeping each input edge's friction.
    pub fn polygon_mapped(&self, map: impl Fn(DVec2) -> DVec2) -> Polygon {
        let mut rings = self.input_rings(map);
        let mut friction: Vec<Vec<f64>> = std::iter::once(&self.outer)
            .chain(&self.holes)
            .map(|r| r.friction.clone())
            .collect();
        let friction = match self.uniform {
            Some(mu) => Friction::Uniform(mu),
            None => Friction::PerEdge {
                outer: friction.remove(0),
                holes: friction,
            },
        };
        let outer = rings.remove(0);
        Polygon::try_new(outer, rings, friction)
            .unwrap_or_else(|e| panic!("generated polygon rejected: {e}\n{self:#?}"))
    }
}
