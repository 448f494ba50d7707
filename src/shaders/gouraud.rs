//! Gouraud shading (lecture 6, "Smooth Shading"): the illumination model is
//! evaluated at each vertex and the colours are interpolated across the
//! triangle. Fast, but a highlight that falls between vertices is missed
//! (test `shading_golden::flat_gouraud_phong`).

use super::{LitObject, VertexRgba};
use crate::geometry::MeshVertex;
use crate::pipeline::Pipeline;
use crate::raster::{Interpolation, RasterState};
use crate::vertex::{ClipVertex, VertexShader};

/// Lights each vertex: varyings 0..4 are its colour (red, green, blue,
/// alpha in `[0, 1]`, fog applied), for [`VertexRgba`].
#[derive(Clone, Copy, Debug)]
pub struct GouraudVertex<'a, const L: usize>(pub LitObject<'a, L>);

impl<const L: usize> VertexShader<4> for GouraudVertex<'_, L> {
    type Input = MeshVertex;

    fn shade(&self, v: &MeshVertex) -> ClipVertex<4> {
        let o = &self.0;
        let p = o.model.transform_point3(v.position);
        let n = o.normals.transform_normalized(v.normal);
        ClipVertex::new(o.mvp.transform_point(v.position), o.shade(p, n))
    }
}

/// The Gouraud pair, with `state`'s interpolation set to perspective-correct.
#[must_use]
pub fn pipeline<const L: usize>(o: LitObject<'_, L>, state: RasterState) -> Pipeline<GouraudVertex<'_, L>, VertexRgba> {
    Pipeline::new(GouraudVertex(o), VertexRgba).with_state(state.with_interpolation(Interpolation::Perspective))
}
