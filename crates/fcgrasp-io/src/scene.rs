//! PLY export of a coloured scene.

use std::io::Write;

use fcgrasp::spatial::Scene;

/// Writes a coloured scene (see [`fcgrasp::spatial::scene`]) as ASCII PLY with per-vertex
/// colours, which MeshLab, Blender and CloudCompare display directly.
pub fn write_scene_ply(out: &mut impl Write, scene: &Scene) -> std::io::Result<()> {
    writeln!(
        out,
        "ply\nformat ascii 1.0\ncomment fcgrasp: mesh with grasps marked"
    )?;
    writeln!(out, "element vertex {}", scene.positions.len())?;
    writeln!(
        out,
        "property double x\nproperty double y\nproperty double z"
    )?;
    writeln!(
        out,
        "property uchar red\nproperty uchar green\nproperty uchar blue"
    )?;
    writeln!(
        out,
        "element face {}\nproperty list uchar int vertex_indices\nend_header",
        scene.triangles.len()
    )?;
    for (p, c) in scene.positions.iter().zip(&scene.colors) {
        writeln!(out, "{} {} {} {} {} {}", p.x, p.y, p.z, c[0], c[1], c[2])?;
    }
    for t in &scene.triangles {
        writeln!(out, "3 {} {} {}", t[0], t[1], t[2])?;
    }
    Ok(())
}
