//! The Utah teapot, built from its 32 bicubic Bezier patches
//! ([`teapot_data`](super::teapot_data), public domain) at a chosen
//! tessellation.

use super::teapot_data::{PATCHES, PATCH_COUNT, POINTS};
use crate::geometry::mesh::VertexIndex;
use crate::geometry::mesh_writer::{MeshSize, MeshWriter};
use crate::geometry::surfaces::{polygonise, polygonised_size, BezierPatch};
use crate::math::Vec3;
use crate::Error;

/// Patch `k` (0..32) as a [`BezierPatch`].
///
/// The data lists each patch as four rows running down the profile, each
/// row running clockwise around the z axis (seen from above); the patch's
/// `mu` runs along the rows and `nu` down the profile, which puts
/// `dP/dmu x dP/dnu` (and so the triangles' front faces) outside.
#[must_use]
pub fn patch(k: usize) -> Option<BezierPatch> {
    let idx = PATCHES.get(k)?;
    let mut control = [[Vec3::ZERO; 4]; 4];
    for (i, row) in control.iter_mut().enumerate() {
        for (j, p) in row.iter_mut().enumerate() {
            *p = *POINTS.get(idx[4 * j + i] as usize)?;
        }
    }
    Some(BezierPatch::new(control))
}

/// The room [`teapot`] needs at `n x n` quads per patch.
#[must_use]
pub const fn teapot_size(n: usize) -> MeshSize {
    let p = polygonised_size(n, n);
    MeshSize { vertices: p.vertices.saturating_mul(PATCH_COUNT), triangles: p.triangles.saturating_mul(PATCH_COUNT) }
}

/// Writes the teapot (z up, about 6.4 x 4 x 3.15) with every patch
/// polygonised into `n x n` quads; triangles at collapsed patch edges (the
/// lid knob, the bottom centre) are left out.
pub fn teapot<I: VertexIndex>(n: usize, out: &mut MeshWriter<'_, I>) -> Result<MeshSize, Error> {
    let mut total = MeshSize::default();
    for k in 0..PATCH_COUNT {
        let p = patch(k).ok_or(Error::IndexOutOfBounds { index: k, len: PATCH_COUNT })?;
        total = total.plus(polygonise(&p, n, n, out)?);
    }
    Ok(total)
}
