//! Environment-mapping shaders (lecture 8): reflections from a map at
//! infinity indexed by the reflected view direction, computed per pixel
//! from the interpolated eye-space normal and position.

use crate::color::Rgba8888;
use crate::fragment::{Fragment, FragmentShader};
use crate::geometry::MeshVertex;
use crate::math::{Fx, Mat4, PreparedMat4, Vec3};
use crate::texture::combine::Combine;
use crate::texture::environment::{reflect, EnvironmentMap};
use crate::vertex::{ClipVertex, VertexShader};

/// A vertex shader passing the eye-space normal (varyings 0..3) and
/// position (varyings 3..6) on, for per-pixel reflection and lighting.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct EyeSpaceMesh {
    /// Model-view-projection transform (positions to clip space).
    pub mvp: PreparedMat4,
    /// Model-view transform (positions to eye space).
    pub model_view: PreparedMat4,
    /// Normals to eye space: the inverse transpose of the model-view's
    /// linear part (its rotation when it is rigid). Normals need not stay
    /// unit length; the fragment shaders normalise.
    pub normal: PreparedMat4,
}

impl EyeSpaceMesh {
    /// For `projection * model_view`, with normals transformed by `normal`.
    #[must_use]
    pub fn new(projection: &Mat4, model_view: Mat4, normal: Mat4) -> Self {
        Self {
            mvp: PreparedMat4::new(*projection * model_view),
            model_view: PreparedMat4::new(model_view),
            normal: PreparedMat4::new(normal),
        }
    }

    /// Eye-space normal and position of a vertex.
    #[must_use]
    pub fn eye(&self, v: &MeshVertex) -> (Vec3, Vec3) {
        (self.normal.transform_vector(v.normal), self.model_view.transform_point3(v.position))
    }
}

impl VertexShader<6> for EyeSpaceMesh {
    type Input = MeshVertex;

    fn shade(&self, v: &MeshVertex) -> ClipVertex<6> {
        let (n, p) = self.eye(v);
        ClipVertex::new(self.mvp.transform_point(v.position), [n.x, n.y, n.z, p.x, p.y, p.z])
    }
}

/// A mirror: the environment seen along the reflection of the view ray
/// (`r = e - 2 (n . e) n`, `e` the unit direction from the eye through
/// the point, `n` the unit normal, both from [`EyeSpaceMesh`]'s varyings),
/// modulated by `tint`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct EnvironmentShader<M> {
    /// The environment.
    pub map: M,
    /// Multiplies the reflection (white: a perfect mirror).
    pub tint: Rgba8888,
}

impl<M> EnvironmentShader<M> {
    /// A perfect mirror of `map`.
    #[must_use]
    pub const fn new(map: M) -> Self {
        Self { map, tint: Rgba8888::WHITE }
    }
}

/// The unit normal and unit eye-to-point direction from varyings 0..6.
#[inline]
pub(crate) fn normal_and_view<const N: usize>(f: &Fragment<'_, N>) -> Option<(Vec3, Vec3)> {
    let v = |i: usize| f.varyings.get(i).copied().unwrap_or(Fx::ZERO);
    let n = Vec3::new(v(0), v(1), v(2)).try_normalize()?;
    let e = Vec3::new(v(3), v(4), v(5)).try_normalize().unwrap_or(Vec3::NEG_Z);
    Some((n, e))
}

impl<M: EnvironmentMap, const N: usize> FragmentShader<N> for EnvironmentShader<M> {
    type Color = Rgba8888;

    fn shade(&self, f: &Fragment<'_, N>) -> Option<Rgba8888> {
        let (n, e) = normal_and_view(f)?;
        Some(Combine::Modulate.apply(self.map.lookup(reflect(e, n)), self.tint))
    }
}
