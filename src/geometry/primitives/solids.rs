//! Cylinder and cone: [`Lathe`] sides closed by [`Lathe`] disks.

use super::lathe::Lathe;
use crate::geometry::mesh::VertexIndex;
use crate::geometry::mesh_writer::{MeshSize, MeshWriter};
use crate::geometry::surfaces::{polygonise, polygonised_size};
use crate::math::Fx;
use crate::Error;

/// The patches of a closed solid of revolution and their grid sizes:
/// side (`slices x 1`), then the caps (`slices x 1` each, fans).
fn parts(bottom_radius: Fx, top_radius: Fx, height: Fx) -> [Lathe; 3] {
    let half = Fx::from_bits(height.to_bits() >> 1);
    let (top, bottom) = (half, Fx::ZERO - (height - half));
    [
        Lathe { rho: (top_radius, bottom_radius), y: (top, bottom) },
        Lathe { rho: (Fx::ZERO, top_radius), y: (top, top) },
        Lathe { rho: (bottom_radius, Fx::ZERO), y: (bottom, bottom) },
    ]
}

/// Writes a closed solid of revolution; caps of zero radius are left out.
fn solid<I: VertexIndex>(
    bottom_radius: Fx,
    top_radius: Fx,
    height: Fx,
    slices: usize,
    out: &mut MeshWriter<'_, I>,
) -> Result<MeshSize, Error> {
    let mut total = MeshSize::default();
    for (k, part) in parts(bottom_radius, top_radius, height).iter().enumerate() {
        let cap_radius = if k == 1 { top_radius } else { bottom_radius };
        if k > 0 && cap_radius == Fx::ZERO {
            continue;
        }
        total = total.plus(polygonise(part, slices, 1, out)?);
    }
    Ok(total)
}

/// The room [`cylinder`] or [`cone`] needs: three `slices x 1` grids.
#[must_use]
pub const fn solid_size(slices: usize) -> MeshSize {
    let g = polygonised_size(slices, 1);
    g.plus(g).plus(g)
}

/// A closed cylinder about the y axis from `y = -height/2` to `height/2`:
/// a side of `slices` quads and two caps of `slices` triangles.
pub fn cylinder<I: VertexIndex>(
    radius: Fx,
    height: Fx,
    slices: usize,
    out: &mut MeshWriter<'_, I>,
) -> Result<MeshSize, Error> {
    solid(radius, radius, height, slices, out)
}

/// A closed cone about the y axis, apex at `y = height/2`, base of
/// `radius` at `y = -height/2`: `slices` side triangles and a base cap.
pub fn cone<I: VertexIndex>(
    radius: Fx,
    height: Fx,
    slices: usize,
    out: &mut MeshWriter<'_, I>,
) -> Result<MeshSize, Error> {
    solid(radius, Fx::ZERO, height, slices, out)
}
