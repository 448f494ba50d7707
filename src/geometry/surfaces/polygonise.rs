//! Polygonisation (lecture 13): a patch sampled on a grid of parameters and
//! triangulated, with normals, into caller memory.

use super::patch::Patch;
use crate::geometry::curves::step_param;
use crate::geometry::mesh::VertexIndex;
use crate::geometry::mesh_writer::{MeshSize, MeshWriter};
use crate::geometry::MeshVertex;
use crate::math::{Vec2, Vec3};
use crate::Error;

/// The most room [`polygonise`] needs for a `cols x rows` grid:
/// `(cols + 1)(rows + 1)` vertices and `2 cols rows` triangles (saturating).
#[must_use]
pub const fn polygonised_size(cols: usize, rows: usize) -> MeshSize {
    MeshSize {
        vertices: cols.saturating_add(1).saturating_mul(rows.saturating_add(1)),
        triangles: cols.saturating_mul(rows).saturating_mul(2),
    }
}

/// Samples `patch` at `mu = c / cols`, `nu = r / rows` and writes the grid
/// as a triangle mesh; returns what this call wrote.
///
/// Vertex `(r, c)` (row-major, `(cols + 1)` per row) has the patch's point,
/// unit normal ([`Patch::normal`], zero where there is none) and
/// `uv = (mu, nu)`. Each grid cell with corners `a = (r, c)`,
/// `b = (r, c + 1)`, `c = (r + 1, c)`, `d = (r + 1, c + 1)` gives the
/// triangles `(a, b, c)` and `(b, d, c)`, counter-clockwise seen from the
/// side `dP/dmu x dP/dnu` points to. Triangles with two coincident corners
/// (where an edge of the patch collapses to a point, like a sphere's poles)
/// are left out. Zero `cols` or `rows` is [`Error::InvalidDimensions`].
pub fn polygonise<I: VertexIndex>(
    patch: &impl Patch,
    cols: usize,
    rows: usize,
    out: &mut MeshWriter<'_, I>,
) -> Result<MeshSize, Error> {
    if cols == 0 || rows == 0 {
        return Err(Error::InvalidDimensions);
    }
    let before = out.size();
    let base = before.vertices;
    for r in 0..=rows {
        let nu = step_param(r, rows);
        for c in 0..=cols {
            let mu = step_param(c, cols);
            let position = patch.point(mu, nu);
            let normal = patch.normal(mu, nu).unwrap_or(Vec3::ZERO);
            out.push_vertex(MeshVertex { position, normal, uv: Vec2::new(mu, nu) })?;
        }
    }
    let w = cols + 1;
    let pos = |out: &MeshWriter<'_, I>, k: usize| out.vertex(k).map(|v| v.position);
    for r in 0..rows {
        for c in 0..cols {
            let a = base + r * w + c;
            let (b, cc, d) = (a + 1, a + w, a + w + 1);
            for t in [[a, b, cc], [b, d, cc]] {
                let [p, q, s] = t.map(|k| pos(out, k));
                if p != q && q != s && p != s {
                    out.push_triangle(t)?;
                }
            }
        }
    }
    let after = out.size();
    Ok(MeshSize { vertices: after.vertices - before.vertices, triangles: after.triangles - before.triangles })
}
