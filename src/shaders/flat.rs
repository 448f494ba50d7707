//! Flat shading (lecture 6): one shade per polygon.
//!
//! The notes take the shade at the polygon's centre with its face normal.
//! fixel's vertex shaders see one vertex at a time, so flat shading here is
//! the provoking-vertex form of OpenGL and Direct3D: every vertex is lit as
//! in [`gouraud`](super::gouraud), and the rasterizer fills each triangle
//! with the colour of its provoking vertex
//! ([`ProvokingVertex`](crate::raster::ProvokingVertex), the last by
//! default; [`Interpolation::Flat`]). With smooth vertex normals (a sphere)
//! the shade is the one at that corner; to get the notes' face-normal look
//! exactly, give the provoking vertex of each triangle its face normal (a
//! mesh with unshared vertices per face).

use super::{GouraudVertex, LitObject, VertexRgba};
use crate::pipeline::Pipeline;
use crate::raster::{Interpolation, RasterState};

/// The flat pair: [`GouraudVertex`] with `state`'s interpolation set to
/// [`Interpolation::Flat`] (the provoking vertex stays as `state` says).
#[must_use]
pub fn pipeline<const L: usize>(o: LitObject<'_, L>, state: RasterState) -> Pipeline<GouraudVertex<'_, L>, VertexRgba> {
    Pipeline::new(GouraudVertex(o), VertexRgba).with_state(state.with_interpolation(Interpolation::Flat))
}
