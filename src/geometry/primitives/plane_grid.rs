//! [`PlaneGrid`]: a flat rectangle in the xz plane, facing +y.

use crate::geometry::curves::affine::{mul, narrow, param};
use crate::geometry::mesh::VertexIndex;
use crate::geometry::mesh_writer::{MeshSize, MeshWriter};
use crate::geometry::surfaces::{polygonise, polygonised_size, Patch};
use crate::math::wide::widen;
use crate::math::{DVec3, Fx, Fx64, Vec3};
use crate::Error;

/// `P(mu, nu) = (width (mu - 1/2), 0, depth (1/2 - nu))`, centred on the
/// origin, normal +y.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct PlaneGrid {
    /// Extent along x.
    pub width: Fx,
    /// Extent along z.
    pub depth: Fx,
}

impl Patch for PlaneGrid {
    fn point(&self, mu: Fx, nu: Fx) -> Vec3 {
        let half = Fx64::from_bits(1 << 31);
        let (w, d) = (widen(self.width), widen(self.depth));
        narrow(DVec3::new(mul(w, param(mu) - half), Fx64::ZERO, mul(d, half - param(nu))))
    }

    fn partials(&self, _: Fx, _: Fx) -> (Vec3, Vec3) {
        (Vec3::new(self.width, Fx::ZERO, Fx::ZERO), Vec3::new(Fx::ZERO, Fx::ZERO, -self.depth))
    }

    fn normal(&self, _: Fx, _: Fx) -> Option<Vec3> {
        Some(Vec3::Y)
    }
}

/// The room [`plane_grid`] needs.
#[must_use]
pub const fn plane_grid_size(cols: usize, rows: usize) -> MeshSize {
    polygonised_size(cols, rows)
}

/// A `cols x rows` grid of quads over a `width x depth` rectangle.
pub fn plane_grid<I: VertexIndex>(
    width: Fx,
    depth: Fx,
    cols: usize,
    rows: usize,
    out: &mut MeshWriter<'_, I>,
) -> Result<MeshSize, Error> {
    polygonise(&PlaneGrid { width, depth }, cols, rows, out)
}
