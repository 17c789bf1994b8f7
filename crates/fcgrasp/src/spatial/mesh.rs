//! Validated triangle meshes: welding, manifold checks, shells and outward orientation.
//!
//! # Conventions
//!
//! Triangle `t = [a, b, c]` has edges (a, b), (b, c), (c, a); edge k runs from corner k to corner
//! k + 1. Its outward normal is **n** = (**b** − **a**) × (**c** − **a**) / |…| (counter-clockwise seen
//! from outside). Triangle indices are always the input indices: no triangle is ever dropped or
//! reordered, only its corners may be renumbered (welding) or swapped (orientation).
//!
//! A *shell* is a connected component of triangles, connected through shared edges. A closed
//! shell has every edge shared by exactly two triangles that traverse it in opposite directions.
//! Its signed volume V = Σ **a**·(**b** × **c**)/6 (taken about a point of the shell, for accuracy)
//! is positive iff the triangles face outward; a shell with V < 0 is flipped and
//! [`MeshNote::Flipped`] says so. Each shell is oriented on its own (a cavity shell nested in
//! another is not recognised as such).

use glam::DVec3;
use thiserror::Error;

use crate::geom::weld;

/// Largest accepted coordinate magnitude of a mesh vertex. The spatial pipeline forms products of
/// up to four coordinate differences (squared areas, cone tests on cross products), which stay
/// finite and exact to rounding below 10³⁰⁸: (2·10⁶⁰)⁴ is far below it, with room for the
/// constant factors. Larger coordinates give [`MeshError::CoordinateOutOfRange`].
pub const MAX_COORDINATE: f64 = 1e60;

/// Smallest accepted mesh size (the larger side of the bounding box of the referenced vertices):
/// products of up to four coordinate differences stay normal floating-point numbers
/// ((10⁻⁶⁰)⁴ = 10⁻²⁴⁰ ≫ 2.2·10⁻³⁰⁸). Smaller meshes give [`MeshError::TooSmall`].
pub const MIN_SCALE: f64 = 1e-60;

/// Options of [`TriangleMesh::try_new`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct MeshOptions {
    /// Vertices closer than this fraction of the bounding-box diagonal are welded.
    pub weld_rel: f64,
    /// Accept open and non-manifold meshes; normals are then used as given (no flipping) and
    /// every shell is marked open.
    pub allow_open: bool,
}

impl Default for MeshOptions {
    fn default() -> Self {
        MeshOptions {
            weld_rel: 1e-9,
            allow_open: false,
        }
    }
}

/// Why a mesh was rejected. Triangle and vertex numbers are those of the input.
#[derive(Clone, Debug, PartialEq, Error)]
#[non_exhaustive]
pub enum MeshError {
    /// No vertices or no triangles.
    #[error("the mesh is empty ({vertices} vertices, {triangles} triangles)")]
    Empty { vertices: usize, triangles: usize },
    /// A coordinate is NaN or infinite.
    #[error("vertex {vertex}: coordinate is not finite")]
    NonFinite { vertex: usize },
    /// A coordinate's magnitude exceeds [`MAX_COORDINATE`], where products in the planner would
    /// overflow.
    #[error("vertex {vertex}: coordinate {value:e} is out of the supported range (|x| ≤ 1e60)")]
    CoordinateOutOfRange { vertex: usize, value: f64 },
    /// The larger side of the bounding box is smaller than [`MIN_SCALE`], where products of
    /// coordinate differences underflow.
    #[error(
        "the mesh is too small to plan reliably (size {size:.3e}; rescale it to at least 1e-60)"
    )]
    TooSmall { size: f64 },
    /// A triangle refers to a vertex that does not exist.
    #[error("triangle {triangle}: vertex index {index} is out of range (the mesh has {vertices} vertices)")]
    IndexOutOfRange {
        triangle: usize,
        index: usize,
        vertices: usize,
    },
    /// A triangle has zero area (repeated or collinear corners, after welding).
    #[error("triangle {triangle}: zero area (corners {corners:?} are repeated or collinear after welding)")]
    DegenerateTriangle {
        triangle: usize,
        corners: [usize; 3],
    },
    /// An edge belongs to only one triangle: the mesh has a hole or a boundary.
    #[error("triangle {triangle}: edge {edge:?} has no neighbour (the mesh is open; {count} open edges in all)")]
    OpenEdge {
        triangle: usize,
        edge: [usize; 2],
        count: usize,
    },
    /// An edge belongs to more than two triangles.
    #[error("edge {edge:?} is shared by {count} triangles ({first} and {second}, …): the mesh is not manifold")]
    NonManifoldEdge {
        edge: [usize; 2],
        count: usize,
        first: usize,
        second: usize,
    },
    /// Two neighbours traverse their shared edge in the same direction.
    #[error("triangles {triangle} and {neighbour} traverse their shared edge {edge:?} in the same direction (inconsistent orientation)")]
    InconsistentOrientation {
        triangle: usize,
        neighbour: usize,
        edge: [usize; 2],
    },
    /// A closed shell encloses no volume.
    #[error("shell {shell} (from triangle {first_triangle}) encloses no volume")]
    FlatShell { shell: usize, first_triangle: usize },
}

/// Something the mesh builder changed or noticed without rejecting the mesh.
#[derive(Clone, Debug, PartialEq)]
pub enum MeshNote {
    /// Duplicate vertices were merged.
    Welded { before: usize, after: usize },
    /// The triangles of a closed shell faced inward and were flipped (by signed volume).
    Flipped { shell: usize },
    /// A shell is open or non-manifold (only with `allow_open`); its normals are as given.
    Open {
        shell: usize,
        open_edges: usize,
        non_manifold_edges: usize,
    },
}

impl std::fmt::Display for MeshNote {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            MeshNote::Welded { before, after } => write!(f, "welded {before} vertices into {after}"),
            MeshNote::Flipped { shell } => {
                write!(f, "shell {shell}: triangles faced inward (negative signed volume); flipped outward")
            }
            MeshNote::Open { shell, open_edges, non_manifold_edges } => write!(
                f,
                "shell {shell}: open ({open_edges} open edges, {non_manifold_edges} non-manifold); normals used as given"
            ),
        }
    }
}

/// A connected component of a mesh.
#[derive(Clone, Debug, PartialEq)]
pub struct Shell {
    /// Input triangle indices, ascending.
    pub triangles: Vec<usize>,
    /// Closed, manifold and consistently oriented.
    pub closed: bool,
    /// Whether the builder flipped it outward.
    pub flipped: bool,
    /// Signed volume after orientation (positive for closed shells; meaningless when open).
    pub volume: f64,
}

/// A validated triangle mesh: welded, with every triangle of positive area, split into shells,
/// closed shells oriented outward.
#[derive(Clone, Debug, PartialEq)]
pub struct TriangleMesh {
    positions: Vec<DVec3>,
    triangles: Vec<[usize; 3]>,
    /// `neighbours[t][k]`: the triangle across edge k of t, if exactly one.
    neighbours: Vec<[Option<usize>; 3]>,
    shells: Vec<Shell>,
    triangle_shell: Vec<usize>,
    notes: Vec<MeshNote>,
    scale: f64,
}

/// One directed use of an undirected edge.
#[derive(Clone, Copy)]
struct EdgeUse {
    key: (usize, usize),
    triangle: usize,
    corner: u8,
    forward: bool,
}

impl TriangleMesh {
    /// Validates a mesh. See [`MeshError`] for what is rejected and [`MeshNote`] for what is
    /// changed.
    pub fn try_new(
        positions: Vec<DVec3>,
        triangles: Vec<[usize; 3]>,
        options: MeshOptions,
    ) -> Result<TriangleMesh, MeshError> {
        if positions.is_empty() || triangles.is_empty() {
            return Err(MeshError::Empty {
                vertices: positions.len(),
                triangles: triangles.len(),
            });
        }
        if let Some(vertex) = positions.iter().position(|p| !p.is_finite()) {
            return Err(MeshError::NonFinite { vertex });
        }
        for (triangle, t) in triangles.iter().enumerate() {
            if let Some(&index) = t.iter().find(|&&i| i >= positions.len()) {
                return Err(MeshError::IndexOutOfRange {
                    triangle,
                    index,
                    vertices: positions.len(),
                });
            }
        }
        // Scale: bounding-box diagonal of the referenced vertices.
        let (mut lo, mut hi) = (DVec3::splat(f64::INFINITY), DVec3::splat(f64::NEG_INFINITY));
        for t in &triangles {
            for &i in t {
                lo = lo.min(positions[i]);
                hi = hi.max(positions[i]);
            }
        }
        if let Some((vertex, value)) = positions.iter().enumerate().find_map(|(v, p)| {
            p.to_array()
                .into_iter()
                .find(|c| c.abs() > MAX_COORDINATE)
                .map(|c| (v, c))
        }) {
            return Err(MeshError::CoordinateOutOfRange { vertex, value });
        }
        // The larger side, not the diagonal: squaring would underflow first.
        let size = (hi - lo).max_element();
        if size > 0.0 && size < MIN_SCALE {
            return Err(MeshError::TooSmall { size });
        }
        let scale = (hi - lo).length();
        let welded = weld(&positions, options.weld_rel * scale);
        let mut notes = Vec::new();
        if welded.positions.len() < positions.len() {
            notes.push(MeshNote::Welded {
                before: positions.len(),
                after: welded.positions.len(),
            });
        }
        let positions = welded.positions;
        let mut tris: Vec<[usize; 3]> = triangles
            .iter()
            .map(|t| t.map(|i| welded.remap[i]))
            .collect();
        for (triangle, t) in tris.iter().enumerate() {
            if is_degenerate(positions[t[0]], positions[t[1]], positions[t[2]])
                || t[0] == t[1]
                || t[1] == t[2]
                || t[0] == t[2]
            {
                return Err(MeshError::DegenerateTriangle {
                    triangle,
                    corners: triangles[triangle],
                });
            }
        }

        // Edge uses, grouped by undirected edge.
        let mut uses: Vec<EdgeUse> = Vec::with_capacity(3 * tris.len());
        for (triangle, t) in tris.iter().enumerate() {
            for corner in 0..3 {
                let (a, b) = (t[corner], t[(corner + 1) % 3]);
                uses.push(EdgeUse {
                    key: (a.min(b), a.max(b)),
                    triangle,
                    corner: corner as u8,
                    forward: a < b,
                });
            }
        }
        uses.sort_unstable_by_key(|u| (u.key, u.triangle, u.corner));
        let mut neighbours = vec![[None; 3]; tris.len()];
        let mut open_edges: Vec<(usize, [usize; 2])> = Vec::new();
        let mut non_manifold: Vec<([usize; 2], usize, usize, usize)> = Vec::new();
        let mut inconsistent: Vec<(usize, usize, [usize; 2])> = Vec::new();
        // Union-find over triangles for shells.
        let mut parent: Vec<usize> = (0..tris.len()).collect();
        let mut start = 0;
        while start < uses.len() {
            let mut end = start + 1;
            while end < uses.len() && uses[end].key == uses[start].key {
                end += 1;
            }
            let group = &uses[start..end];
            let edge = [group[0].key.0, group[0].key.1];
            match group.len() {
                1 => open_edges.push((group[0].triangle, edge)),
                2 => {
                    let (u, v) = (group[0], group[1]);
                    if u.forward == v.forward {
                        inconsistent.push((
                            u.triangle.min(v.triangle),
                            u.triangle.max(v.triangle),
                            edge,
                        ));
                    }
                    neighbours[u.triangle][u.corner as usize] = Some(v.triangle);
                    neighbours[v.triangle][v.corner as usize] = Some(u.triangle);
                    union(&mut parent, u.triangle, v.triangle);
                }
                n => {
                    non_manifold.push((edge, n, group[0].triangle, group[1].triangle));
                    if options.allow_open {
                        for w in group.windows(2) {
                            union(&mut parent, w[0].triangle, w[1].triangle);
                        }
                    }
                }
            }
            start = end;
        }
        if !options.allow_open {
            if let Some(&(edge, count, first, second)) = non_manifold.first() {
                return Err(MeshError::NonManifoldEdge {
                    edge,
                    count,
                    first,
                    second,
                });
            }
            if let Some(&(triangle, edge)) = open_edges.iter().min_by_key(|e| e.0) {
                return Err(MeshError::OpenEdge {
                    triangle,
                    edge,
                    count: open_edges.len(),
                });
            }
            if let Some(&(triangle, neighbour, edge)) = inconsistent.iter().min() {
                return Err(MeshError::InconsistentOrientation {
                    triangle,
                    neighbour,
                    edge,
                });
            }
        }

        // Shells, numbered by their lowest triangle.
        let mut shell_of_root = vec![usize::MAX; tris.len()];
        let mut shells: Vec<Shell> = Vec::new();
        let mut triangle_shell = vec![0; tris.len()];
        for (t, shell_of_t) in triangle_shell.iter_mut().enumerate() {
            let r = find(&mut parent, t);
            if shell_of_root[r] == usize::MAX {
                shell_of_root[r] = shells.len();
                shells.push(Shell {
                    triangles: Vec::new(),
                    closed: true,
                    flipped: false,
                    volume: 0.0,
                });
            }
            let s = shell_of_root[r];
            shells[s].triangles.push(t);
            *shell_of_t = s;
        }
        if options.allow_open {
            let mut open_count = vec![0usize; shells.len()];
            let mut nm_count = vec![0usize; shells.len()];
            for &(t, _) in &open_edges {
                open_count[triangle_shell[t]] += 1;
            }
            for &(_, _, t, _) in &non_manifold {
                nm_count[triangle_shell[t]] += 1;
            }
            for &(t, _, _) in &inconsistent {
                nm_count[triangle_shell[t]] += 1;
            }
            for (s, shell) in shells.iter_mut().enumerate() {
                if open_count[s] + nm_count[s] > 0 {
                    shell.closed = false;
                    notes.push(MeshNote::Open {
                        shell: s,
                        open_edges: open_count[s],
                        non_manifold_edges: nm_count[s],
                    });
                }
            }
        }
        for (s, shell) in shells.iter_mut().enumerate() {
            let origin = positions[tris[shell.triangles[0]][0]];
            let volume: f64 = shell
                .triangles
                .iter()
                .map(|&t| {
                    let [a, b, c] = tris[t].map(|i| positions[i] - origin);
                    a.dot(b.cross(c)) / 6.0
                })
                .sum();
            shell.volume = volume;
            if !shell.closed {
                continue;
            }
            if volume.abs() <= 1e-12 * scale * scale * scale {
                return Err(MeshError::FlatShell {
                    shell: s,
                    first_triangle: shell.triangles[0],
                });
            }
            if volume < 0.0 {
                shell.flipped = true;
                shell.volume = -volume;
                for &t in &shell.triangles {
                    tris[t].swap(1, 2);
                    // Edge k = (c_k, c_{k+1}): after swapping corners 1 and 2, old edge 0 (a,b) is
                    // new edge 2 (b,a), old edge 2 (c,a) is new edge 0 (a,c), edge 1 stays.
                    let [n0, n1, n2] = neighbours[t];
                    neighbours[t] = [n2, n1, n0];
                }
                notes.push(MeshNote::Flipped { shell: s });
            }
        }
        Ok(TriangleMesh {
            positions,
            triangles: tris,
            neighbours,
            shells,
            triangle_shell,
            notes,
            scale,
        })
    }

    /// Welded vertex positions.
    pub fn positions(&self) -> &[DVec3] {
        &self.positions
    }

    /// Triangles (indices into [`positions`](Self::positions)), in input order, oriented outward.
    pub fn triangles(&self) -> &[[usize; 3]] {
        &self.triangles
    }

    /// The triangle across edge k (corner k → corner k + 1) of triangle `t`, if the edge has
    /// exactly one other triangle.
    pub fn neighbours(&self, t: usize) -> [Option<usize>; 3] {
        self.neighbours[t]
    }

    pub fn shells(&self) -> &[Shell] {
        &self.shells
    }

    /// Shell of triangle `t`.
    pub fn shell_of(&self, t: usize) -> usize {
        self.triangle_shell[t]
    }

    pub fn notes(&self) -> &[MeshNote] {
        &self.notes
    }

    /// Bounding-box diagonal: the length scale of every relative tolerance.
    pub fn scale(&self) -> f64 {
        self.scale
    }

    /// Corner positions of triangle `t`.
    pub fn corners(&self, t: usize) -> [DVec3; 3] {
        self.triangles[t].map(|i| self.positions[i])
    }

    /// Outward unit normal of triangle `t`.
    pub fn normal(&self, t: usize) -> DVec3 {
        let [a, b, c] = self.corners(t);
        (b - a).cross(c - a).normalize()
    }

    /// Area of triangle `t`.
    pub fn area(&self, t: usize) -> f64 {
        let [a, b, c] = self.corners(t);
        0.5 * (b - a).cross(c - a).length()
    }
}

fn find(parent: &mut [usize], mut x: usize) -> usize {
    while parent[x] != x {
        parent[x] = parent[parent[x]];
        x = parent[x];
    }
    x
}

fn union(parent: &mut [usize], a: usize, b: usize) {
    let (ra, rb) = (find(parent, a), find(parent, b));
    if ra != rb {
        let (lo, hi) = (ra.min(rb), ra.max(rb));
        parent[hi] = lo;
    }
}

/// Exact test: the three points are collinear iff all three coordinate projections are
/// (Shewchuk's `orient2d`, exact).
fn is_degenerate(a: DVec3, b: DVec3, c: DVec3) -> bool {
    let o = |p: (f64, f64), q: (f64, f64), r: (f64, f64)| {
        robust::orient2d(
            robust::Coord { x: p.0, y: p.1 },
            robust::Coord { x: q.0, y: q.1 },
            robust::Coord { x: r.0, y: r.1 },
        )
    };
    o((a.x, a.y), (b.x, b.y), (c.x, c.y)) == 0.0
        && o((a.y, a.z), (b.y, b.z), (c.y, c.z)) == 0.0
        && o((a.z, a.x), (b.z, b.x), (c.z, c.x)) == 0.0
}

#[cfg(test)]
pub(crate) mod tests {
    use super::*;

    /// Unit cube [0,1]³, 12 outward triangles.
    pub(crate) fn cube() -> (Vec<DVec3>, Vec<[usize; 3]>) {
        crate::spatial::shapes::cuboid(DVec3::ONE)
    }

    #[test]
    fn cube_is_closed_and_outward() {
        let (p, t) = cube();
        let m = TriangleMesh::try_new(p, t, MeshOptions::default()).unwrap();
        assert_eq!(m.shells().len(), 1);
        assert!(m.shells()[0].closed);
        assert!((m.shells()[0].volume - 1.0).abs() < 1e-12);
        assert!(m.notes().is_empty());
        assert!((m.normal(0) - DVec3::new(0.0, 0.0, -1.0)).length() < 1e-12);
        for t in 0..12 {
            assert!(m.neighbours(t).iter().all(Option::is_some));
        }
    }

    #[test]
    fn inverted_cube_is_flipped_with_a_note() {
        let (p, mut t) = cube();
        for tri in &mut t {
            tri.swap(0, 1);
        }
        let m = TriangleMesh::try_new(p, t, MeshOptions::default()).unwrap();
        assert_eq!(m.notes(), &[MeshNote::Flipped { shell: 0 }]);
        assert!((m.normal(0) - DVec3::new(0.0, 0.0, -1.0)).length() < 1e-12);
        // Neighbour table still matches edges after the flip.
        for t in 0..12 {
            for k in 0..3 {
                let n = m.neighbours(t)[k].unwrap();
                let (a, b) = (m.triangles()[t][k], m.triangles()[t][(k + 1) % 3]);
                assert!(m.triangles()[n].contains(&a) && m.triangles()[n].contains(&b));
            }
        }
    }

    #[test]
    fn split_vertices_are_welded() {
        let (p, t) = cube();
        // Every triangle gets its own three corners, as in STL.
        let mut pos = Vec::new();
        let mut tris = Vec::new();
        for tri in &t {
            let base = pos.len();
            pos.extend(tri.map(|i| p[i] + DVec3::splat(1e-12)));
            tris.push([base, base + 1, base + 2]);
        }
        let m = TriangleMesh::try_new(pos, tris, MeshOptions::default()).unwrap();
        assert_eq!(m.positions().len(), 8);
        assert_eq!(
            m.notes(),
            &[MeshNote::Welded {
                before: 36,
                after: 8
            }]
        );
        assert!(m.shells()[0].closed);
    }

    #[test]
    fn error_paths() {
        let (p, t) = cube();
        let o = MeshOptions::default();
        assert!(matches!(
            TriangleMesh::try_new(vec![], vec![], o),
            Err(MeshError::Empty { .. })
        ));
        // Open: drop one triangle.
        let open: Vec<_> = t[1..].to_vec();
        match TriangleMesh::try_new(p.clone(), open.clone(), o) {
            Err(MeshError::OpenEdge { count, .. }) => assert_eq!(count, 3),
            other => panic!("{other:?}"),
        }
        let m = TriangleMesh::try_new(
            p.clone(),
            open,
            MeshOptions {
                allow_open: true,
                ..o
            },
        )
        .unwrap();
        assert!(!m.shells()[0].closed);
        assert!(matches!(
            m.notes()[0],
            MeshNote::Open {
                shell: 0,
                open_edges: 3,
                ..
            }
        ));
        // Non-manifold: a fin triangle on an existing edge.
        let mut pp = p.clone();
        pp.push(DVec3::new(0.5, -1.0, 0.5));
        let mut fin = t.clone();
        fin.push([0, 1, 8]);
        assert!(matches!(
            TriangleMesh::try_new(pp, fin, o),
            Err(MeshError::NonManifoldEdge { count: 3, .. })
        ));
        // Inconsistent: one triangle reversed.
        let mut bad = t.clone();
        bad[5].swap(0, 1);
        assert!(matches!(
            TriangleMesh::try_new(p.clone(), bad, o),
            Err(MeshError::InconsistentOrientation { .. })
        ));
        // Index, non-finite, degenerate.
        let mut idx = t.clone();
        idx[3][1] = 99;
        assert_eq!(
            TriangleMesh::try_new(p.clone(), idx, o),
            Err(MeshError::IndexOutOfRange {
                triangle: 3,
                index: 99,
                vertices: 8
            })
        );
        let mut nan = p.clone();
        nan[2].y = f64::NAN;
        assert_eq!(
            TriangleMesh::try_new(nan, t.clone(), o),
            Err(MeshError::NonFinite { vertex: 2 })
        );
        let mut degen = t.clone();
        degen[4] = [0, 0, 1];
        assert!(matches!(
            TriangleMesh::try_new(p, degen, o),
            Err(MeshError::DegenerateTriangle { triangle: 4, .. })
        ));
    }

    #[test]
    fn two_cubes_are_two_shells() {
        let (p, t) = cube();
        let mut pos = p.clone();
        pos.extend(p.iter().map(|v| *v + DVec3::new(3.0, 0.0, 0.0)));
        let mut tris = t.clone();
        tris.extend(t.iter().map(|tri| tri.map(|i| i + 8)));
        let m = TriangleMesh::try_new(pos, tris, MeshOptions::default()).unwrap();
        assert_eq!(m.shells().len(), 2);
        assert_eq!(m.shell_of(13), 1);
        assert_eq!(m.shells()[1].triangles, (12..24).collect::<Vec<_>>());
    }
}
