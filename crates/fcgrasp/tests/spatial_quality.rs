//! Soft-finger grasp quality on meshes (`fcgrasp::spatial::quality`) through its public API:
//! invariance of ε under rigid motions, mirroring, scaling and swapping the contacts;
//! `mu_required` against the independent Theorem 3 check `spatial::verify::is_force_closure`;
//! the upper bound; degenerate pairs. The LP checks of ε itself are the unit tests of the module.
//!
//! Run: `cargo test -p fcgrasp --test grasp_quality`.

use fcgrasp::spatial::is_force_closure;
use fcgrasp::spatial::quality::{
    axis_offset, epsilon_soft, epsilon_upper_bound, grasp_quality, mu_required, SoftContact,
};
use fcgrasp::GraspKind;
use glam::{DMat3, DVec3};

mod support;
use support::rng::Rng;

/// A pair input: contacts, centroid, length.
#[derive(Clone, Copy, Debug)]
struct Pair {
    a: SoftContact,
    b: SoftContact,
    o: DVec3,
    l: f64,
}

impl Pair {
    fn epsilon(&self) -> f64 {
        epsilon_soft(&self.a, &self.b, self.o, self.l)
    }
    fn swapped(&self) -> Pair {
        Pair {
            a: self.b,
            b: self.a,
            ..*self
        }
    }
    /// x ↦ m x + t on points, m n / |m n| on normals (m orthogonal or a scaled rotation), γ and
    /// L scaled by `s`.
    fn moved(&self, m: DMat3, t: DVec3, s: f64) -> Pair {
        let c = |c: SoftContact| SoftContact {
            point: m * c.point + t,
            normal: (m * c.normal).normalize(),
            torsion: c.torsion * s,
            ..c
        };
        Pair {
            a: c(self.a),
            b: c(self.b),
            o: m * self.o + t,
            l: self.l * s,
        }
    }
}

/// A random squeeze or expand pair whose inward normals are `r`·μ (tangent ratio) off the axis.
fn random_pair(rng: &mut Rng, r: (f64, f64)) -> (GraspKind, Pair) {
    random_pair_in(rng, r, false)
}

/// As [`random_pair`]; if `coplanar`, both normals and the centroid lie in one plane with the
/// axis.
fn random_pair_in(rng: &mut Rng, r: (f64, f64), coplanar: bool) -> (GraspKind, Pair) {
    let p = rng.vec3() * 3.0;
    let axis = rng.dir3();
    let q = p + axis * rng.range(0.2, 4.0);
    let kind = if rng.unit() < 0.3 {
        GraspKind::Expand
    } else {
        GraspKind::Squeeze
    };
    let push = match kind {
        GraspKind::Squeeze => axis,
        GraspKind::Expand => -axis,
    };
    let mu = [rng.range(0.1, 1.3), rng.range(0.1, 1.3)];
    let side = rng.dir3().cross(axis).normalize();
    let mut tilt = |v: DVec3, mu: f64| {
        let t = if coplanar {
            side * rng.range(-1.0, 1.0).signum()
        } else {
            (rng.dir3().cross(v)).normalize()
        };
        (v + rng.range(r.0, r.1) * mu * t).normalize()
    };
    let na = -tilt(push, mu[0]);
    let nb = -tilt(-push, mu[1]);
    let a = SoftContact {
        point: p,
        normal: na,
        friction: mu[0],
        torsion: rng.range(0.01, 0.8),
    };
    let b = SoftContact {
        point: q,
        normal: nb,
        friction: mu[1],
        torsion: rng.range(0.01, 0.8),
    };
    let o = if coplanar {
        (p + q) / 2.0 + rng.range(-1.0, 1.0) * axis + rng.range(-1.0, 1.0) * side
    } else {
        (p + q) / 2.0 + rng.vec3()
    };
    (
        kind,
        Pair {
            a,
            b,
            o,
            l: rng.range(0.3, 4.0),
        },
    )
}

fn assert_close(x: f64, y: f64, what: &str) {
    assert!(
        (x - y).abs() <= 1e-9 * (1.0 + x.abs().max(y.abs())),
        "{what}: {x} vs {y}"
    );
}

/// The symmetric cube pair: every tangent-frame projection vanishes (the common fallback).
fn cube_pair() -> Pair {
    let c = |s: f64| SoftContact {
        point: s * DVec3::X,
        normal: s * DVec3::X,
        friction: 0.6,
        torsion: 0.9,
    };
    Pair {
        a: c(1.0),
        b: c(-1.0),
        o: DVec3::ZERO,
        l: 3f64.sqrt(),
    }
}

#[test]
fn epsilon_is_invariant_under_rigid_motions_mirroring_scaling_and_swaps() {
    let mut rng = Rng(0xdead_beef_cafe_f00d);
    let mut positive = 0;
    let mut pairs: Vec<Pair> = (0..40)
        .map(|_| random_pair(&mut rng, (0.0, 0.9)).1)
        .collect();
    pairs.push(cube_pair());
    // Axis along a's normal but not b's, centroid off the axis: the second projection at a.
    let mut tilted = cube_pair();
    tilted.b.normal = DVec3::new(-0.9, 0.3, 0.1).normalize();
    tilted.o = DVec3::new(0.1, 0.2, -0.3);
    pairs.push(tilted);
    // …and centroid on the axis: the third (b's normal) at a.
    tilted.o = DVec3::new(0.3, 0.0, 0.0);
    pairs.push(tilted);
    for (k, pair) in pairs.iter().enumerate() {
        let eps = pair.epsilon();
        positive += usize::from(eps > 0.0);
        assert_close(pair.swapped().epsilon(), eps, &format!("pair {k} swapped"));
        for _ in 0..4 {
            let (m, t) = (rng.rotation(), rng.vec3() * 10.0);
            assert_close(
                pair.moved(m, t, 1.0).epsilon(),
                eps,
                &format!("pair {k} moved"),
            );
            let mirror = m * DMat3::from_diagonal(DVec3::new(1.0, 1.0, -1.0));
            assert_close(pair.moved(mirror, t, 1.0).epsilon(), eps, "mirrored");
            let s = rng.range(0.01, 100.0);
            assert_close(pair.moved(m * s, t, s).epsilon(), eps, "scaled");
            let moved = pair.moved(m, t, 1.0).swapped();
            assert_close(moved.epsilon(), eps, "moved and swapped");
        }
    }
    assert!(positive >= 30, "{positive}");
}

/// At μ = (1 ± 10⁻³)·mu_required on both contacts: force closure by the independent check, and
/// ε. Returns ε at (1 + 10⁻³, 1 − 10⁻³)·mu_required.
fn around_threshold(k: usize, kind: GraspKind, mut pair: Pair) -> (f64, f64) {
    let (a, b) = (pair.a, pair.b);
    let m = mu_required(kind, a.point, a.normal, b.point, b.normal)
        .unwrap_or_else(|| panic!("pair {k}: no friction suffices"));
    assert!(m.is_finite() && m > 0.0, "pair {k}: {m}");
    let other = match kind {
        GraspKind::Squeeze => GraspKind::Expand,
        GraspKind::Expand => GraspKind::Squeeze,
    };
    assert_eq!(
        mu_required(other, a.point, a.normal, b.point, b.normal),
        None
    );
    let mut eps = [0.0; 2];
    for (i, (factor, closes)) in [(1.0 + 1e-3, true), (1.0 - 1e-3, false)]
        .into_iter()
        .enumerate()
    {
        let mu = m * factor;
        pair.a.friction = mu;
        pair.b.friction = mu;
        let fc = is_force_closure(kind, a.point, a.normal, mu, b.point, b.normal, mu);
        assert_eq!(fc, closes, "pair {k}, μ = {factor}·mu_required");
        eps[i] = pair.epsilon();
        // Wider pyramids (μ·cos(π/4) > mu_required) contain the narrower ones: larger ε.
        let wide = |c: SoftContact| SoftContact {
            friction: m / std::f64::consts::FRAC_1_SQRT_2 * (1.0 + 1e-3),
            ..c
        };
        let eps_wide = epsilon_soft(&wide(pair.a), &wide(pair.b), pair.o, pair.l);
        assert!(eps_wide > 0.0 && eps_wide >= eps[i], "pair {k}");
    }
    (eps[0], eps[1])
}

/// The pyramid lies in the cone, and t₁ follows the axis, so a pyramid edge lies in the axis's
/// tangential direction: ε > 0 as soon as μ > mu_required (not only for μ·cos(π/4) > mu_required).
/// Below it, ε = 0 exactly when the normals, the axis and the centroid are coplanar (the planar
/// separating wrench has its moment ⊥ both normals, so torsion cannot help). Out of that plane,
/// torsional friction can resist a little beyond the cones (Theorem 3's "only if" ignores
/// |τₙ| ≤ γ·fₙ coupled moments): ε is then small but may be positive.
#[test]
fn mu_required_is_the_force_closure_threshold() {
    let mut rng = Rng(0x0123_4567_89ab_cdef);
    for k in 0..40 {
        let (kind, pair) = random_pair_in(&mut rng, (0.0, 1.5), true);
        let (above, below) = around_threshold(k, kind, pair);
        assert!(above > 0.0, "coplanar pair {k}");
        assert_eq!(below, 0.0, "coplanar pair {k}");
    }
    let mut beyond = 0;
    for k in 0..40 {
        let (kind, pair) = random_pair(&mut rng, (0.0, 1.5));
        let (above, below) = around_threshold(k, kind, pair);
        assert!(above > 0.0, "pair {k}");
        assert!(below < above, "pair {k}: {below} vs {above}");
        beyond += usize::from(below > 0.0);
    }
    println!("{beyond} of 40 general pairs have ε > 0 just below mu_required");
}

#[test]
fn upper_bound_is_never_below_epsilon() {
    let mut rng = Rng(0x5555_aaaa_3333_cccc);
    let mut tight = 0.0f64;
    for _ in 0..200 {
        let (_, pair) = random_pair(&mut rng, (0.0, 1.3));
        let eps = pair.epsilon();
        let ub = epsilon_upper_bound(&pair.a, &pair.b, pair.o, pair.l);
        assert!(ub >= eps, "{ub} < {eps}");
        if eps > 0.0 {
            tight = tight.max(eps / ub);
        }
    }
    // Not vacuous: the bound comes within a factor 2 of ε on some pairs.
    assert!(tight > 0.5, "{tight}");
    let cube = cube_pair();
    let ub = epsilon_upper_bound(&cube.a, &cube.b, cube.o, cube.l);
    assert!(ub >= cube.epsilon());
}

#[test]
fn degenerate_pairs_have_zero_epsilon() {
    let mut rng = Rng(0x7777_1111_9999_2222);
    for _ in 0..20 {
        let (kind, pair) = random_pair(&mut rng, (0.0, 0.6));
        assert!(pair.epsilon() > 0.0);
        // γ = 0 at both contacts: no moment about the axis.
        let mut no_torsion = pair;
        no_torsion.a.torsion = 0.0;
        no_torsion.b.torsion = 0.0;
        assert_eq!(no_torsion.epsilon(), 0.0);
        // γ = 0 at one contact only still resists the axial moment.
        let mut one = pair;
        one.a.torsion = 0.0;
        assert!(one.epsilon() > 0.0);
        // μ = 0 at either contact.
        let mut frictionless = pair;
        frictionless.b.friction = 0.0;
        assert_eq!(frictionless.epsilon(), 0.0);
        // p = q.
        let mut coincident = pair;
        coincident.b.point = pair.a.point;
        assert_eq!(coincident.epsilon(), 0.0);
        let (a, b) = (coincident.a, coincident.b);
        assert_eq!(
            mu_required(kind, a.point, a.normal, b.point, b.normal),
            None
        );
        assert_eq!(
            axis_offset(a.point, a.point, pair.o),
            (pair.o - a.point).length()
        );
        // Normals reversed: the axis points out of the material, no force closure.
        let mut reversed = pair;
        reversed.a.normal = -pair.a.normal;
        assert_eq!(reversed.epsilon(), 0.0);
        let q = grasp_quality(kind, &reversed.a, &reversed.b, pair.o, pair.l);
        assert_eq!((q.epsilon, q.mu_required), (0.0, None));
        assert!(!is_force_closure(
            kind,
            reversed.a.point,
            reversed.a.normal,
            reversed.a.friction,
            reversed.b.point,
            reversed.b.normal,
            reversed.b.friction
        ));
    }
}

#[test]
fn quality_of_a_cube_grasp() {
    let cube = cube_pair();
    let q = grasp_quality(GraspKind::Squeeze, &cube.a, &cube.b, cube.o, cube.l);
    assert_eq!(q.aperture, 2.0);
    assert_eq!(q.mu_required, Some(0.0));
    assert_eq!(q.axis_offset, 0.0);
    // ε = min(γ/√3, μ/√(μ² + 8)) (derived in the unit test `cube_closed_form`).
    let expected = (0.9 / 3f64.sqrt()).min(0.6 / (0.36f64 + 8.0).sqrt());
    assert!((q.epsilon - expected).abs() < 1e-12, "{}", q.epsilon);
    let e = grasp_quality(GraspKind::Expand, &cube.a, &cube.b, cube.o, cube.l);
    assert_eq!(e.mu_required, None);
}
