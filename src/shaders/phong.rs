//! Phong shading (lecture 6, "Interpolation of the 3D normals"): positions
//! and normals are interpolated across the triangle, the normal is
//! renormalised (`n = a / |a|`, by [`inv_sqrt`](crate::math::inv_sqrt)) and
//! the illumination model is evaluated at every pixel, in 3D as the notes
//! require for specular reflection.

use super::LitObject;
use crate::color::Rgba8888;
use crate::fragment::{Fragment, FragmentShader};
use crate::geometry::MeshVertex;
use crate::math::inv_sqrt::normalize;
use crate::math::Vec3;
use crate::pipeline::Pipeline;
use crate::raster::{Interpolation, RasterState};
use crate::vertex::{ClipVertex, VertexShader};

/// Varyings 0..3: world position; 3..6: world normal (unnormalised after
/// interpolation).
#[derive(Clone, Copy, Debug)]
pub struct PhongVertex<'a, const L: usize>(pub LitObject<'a, L>);

impl<const L: usize> VertexShader<6> for PhongVertex<'_, L> {
    type Input = MeshVertex;

    fn shade(&self, v: &MeshVertex) -> ClipVertex<6> {
        let o = &self.0;
        let p = o.model.transform_point3(v.position);
        let n = o.normals.transform_normalized(v.normal);
        ClipVertex::new(o.mvp.transform_point(v.position), [p.x, p.y, p.z, n.x, n.y, n.z])
    }
}

/// Lights each pixel from [`PhongVertex`]'s varyings. Back-facing fragments
/// (drawn when culling is off) are lit with the normal reversed, so both
/// sides of a surface shade (two-sided lighting).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PhongFragment<'a, const L: usize>(pub LitObject<'a, L>);

impl<const L: usize> FragmentShader<6> for PhongFragment<'_, L> {
    type Color = Rgba8888;

    fn shade(&self, f: &Fragment<'_, 6>) -> Option<Rgba8888> {
        let [px, py, pz, nx, ny, nz] = f.varyings;
        let n = normalize(Vec3::new(nx, ny, nz)).unwrap_or(Vec3::ZERO);
        let n = if f.front_facing { n } else { -n };
        Some(self.0.shade_rgba(Vec3::new(px, py, pz), n))
    }
}

/// The Phong pair, with `state`'s interpolation set to perspective-correct.
#[must_use]
pub fn pipeline<const L: usize>(
    o: LitObject<'_, L>,
    state: RasterState,
) -> Pipeline<PhongVertex<'_, L>, PhongFragment<'_, L>> {
    Pipeline::new(PhongVertex(o), PhongFragment(o)).with_state(state.with_interpolation(Interpolation::Perspective))
}
