//! [`Hemicube`]: form factors by projecting the scene onto the five faces
//! of a hemicube with fixel's own z-buffer rasterizer (lecture 14, "the
//! hemicube method", "projection would require z-buffering", "sum the
//! pixels per patch").

use super::{DeltaFormFactors, Patch};
use crate::math::{fx_int, Angle, Fx, Mat4, Vec3};
use crate::pipeline::Pipeline;
use crate::primitive::Topology;
use crate::raster::RasterState;
use crate::raytrace::sampling::perpendicular;
use crate::setup::CullMode;
use crate::shaders::SolidColor;
use crate::target::{ColorBuffer, DepthBuffer, Framebuffer, PixelRect};
use crate::vertex::{ClipVertex, VertexShader};
use crate::Error;

/// Transforms patch corners by one matrix (no varyings: the fragment
/// colour is the patch id).
#[derive(Clone, Copy, Debug)]
pub struct PatchTransform(pub Mat4);

impl VertexShader<0> for PatchTransform {
    type Input = Vec3;

    fn shade(&self, p: &Vec3) -> ClipVertex<0> {
        ClipVertex::new(self.0.transform_point(*p), [])
    }
}

/// A hemicube: the delta form factor tables and caller memory for one face
/// image of patch ids (`u32`, 0 for nothing) and its depth buffer, each
/// `(2 HALF)^2` elements.
///
/// For patch `i` it places the hemicube at the patch centre, renders every
/// other patch `j` (two triangles, back faces culled, id `j + 1` as the
/// fragment colour into a `ColorBuffer<u32>`, nearest kept by a
/// `DepthBuffer<u32>`) onto the top face (a 90-degree perspective view
/// along the normal) and the upper halves of the four side faces (90-degree
/// views along the tangents, with a viewport twice the buffer's height so
/// that only the half above the base plane is rasterized), and adds each
/// pixel's delta form factor to its patch: `F_ij` for every `j` at once.
#[derive(Debug)]
pub struct Hemicube<'a, const HALF: usize> {
    deltas: &'a DeltaFormFactors<HALF>,
    ids: &'a mut [u32],
    depth: &'a mut [u32],
    near: Fx,
    far: Fx,
}

impl<'a, const HALF: usize> Hemicube<'a, HALF> {
    /// A hemicube over `ids` and `depth` (each `(2 HALF)^2` elements) whose
    /// views clip at `near` and `far` (scene units; `near` well below the
    /// patch spacing, e.g. 1/256 of it). Errors: [`Error::BufferSize`] for
    /// wrong buffer lengths, [`Error::InvalidProjection`] for bad planes.
    pub fn new(
        deltas: &'a DeltaFormFactors<HALF>,
        ids: &'a mut [u32],
        depth: &'a mut [u32],
        near: Fx,
        far: Fx,
    ) -> Result<Self, Error> {
        let n = 4 * HALF * HALF;
        for len in [ids.len(), depth.len()] {
            if len != n {
                return Err(Error::BufferSize { expected: n, actual: len });
            }
        }
        if near <= Fx::ZERO || far <= near {
            return Err(Error::InvalidProjection);
        }
        Ok(Self { deltas, ids, depth, near, far })
    }

    /// Writes `F_ij` for every `j` into `row` (0.32 fractions, `row[i] = 0`).
    /// Errors: [`Error::BufferSize`] unless `row.len() == patches.len()`,
    /// [`Error::IndexOutOfBounds`] for `i` past the end, [`Error::OutOfRange`]
    /// for more than `2^32 - 1` patches, and projection errors.
    pub fn form_factors(&mut self, patches: &[Patch], i: usize, row: &mut [u32]) -> Result<(), Error> {
        if row.len() != patches.len() {
            return Err(Error::BufferSize { expected: patches.len(), actual: row.len() });
        }
        if u32::try_from(patches.len()).map_or(true, |n| n == u32::MAX) {
            return Err(Error::OutOfRange);
        }
        let p = patches.get(i).ok_or(Error::IndexOutOfBounds { index: i, len: patches.len() })?;
        let c = p.centre();
        let n = p.normal;
        let t1 = perpendicular(n);
        let t2 = n.cross(t1);
        let proj = Mat4::try_perspective_rh_gl(Angle::from_degrees(fx_int(90)), Fx::ONE, self.near, self.far)?;
        let faces = [(n, t1, true), (t1, n, false), (-t1, n, false), (t2, n, false), (-t2, n, false)];
        row.fill(0);
        for (dir, up, top) in faces {
            let view = Mat4::try_look_at_rh(c, c + dir, up).ok_or(Error::SingularMatrix)?;
            self.render_face(patches, i, &(proj * view), top)?;
            self.accumulate(row, top);
        }
        Ok(())
    }

    fn render_face(&mut self, patches: &[Patch], skip: usize, vp: &Mat4, top: bool) -> Result<(), Error> {
        let r = 2 * HALF;
        let rows = if top { r } else { HALF };
        let ids = &mut self.ids[..r * rows];
        let depth = &mut self.depth[..r * rows];
        let mut fb = Framebuffer::new(
            ColorBuffer::new(ids, r as u32, rows as u32)?,
            DepthBuffer::new(depth, r as u32, rows as u32)?,
        )?;
        fb.clear(0);
        let state = RasterState::new().with_cull(CullMode::Back);
        let viewport = PixelRect::new(0, 0, r as i32, r as i32)?;
        for (j, q) in patches.iter().enumerate() {
            if j == skip {
                continue;
            }
            let pipe =
                Pipeline::new(PatchTransform(*vp), SolidColor(j as u32 + 1)).with_state(state).with_viewport(viewport);
            pipe.draw_indexed(&mut fb, &q.corners, &[0u8, 1, 2, 0, 2, 3], Topology::TriangleList)?;
        }
        Ok(())
    }

    fn accumulate(&self, row: &mut [u32], top: bool) {
        let r = 2 * HALF;
        let rows = if top { r } else { HALF };
        let fold = |p: usize| if p < HALF { HALF - 1 - p } else { p - HALF };
        for y in 0..rows {
            for x in 0..r {
                let id = self.ids[y * r + x] as usize;
                if id == 0 {
                    continue;
                }
                let d = if top { self.deltas.top[fold(x)][fold(y)] } else { self.deltas.side[fold(x)][HALF - 1 - y] };
                if let Some(f) = row.get_mut(id - 1) {
                    *f = f.saturating_add(d);
                }
            }
        }
    }
}
