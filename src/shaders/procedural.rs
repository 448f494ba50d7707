//! Procedural-texture shaders (lecture 8, "F(p) -> colour"): a solid
//! texture evaluated at the interpolated object-space point of every
//! fragment.

use super::texture::LitColor;
use crate::color::Rgba8888;
use crate::fragment::{Fragment, FragmentShader};
use crate::geometry::MeshVertex;
use crate::math::fixed_point::mul;
use crate::math::{fx, Fx, Mat4, PreparedMat4, Vec3};
use crate::texture::procedural::Procedural;
use crate::texture::Combine;
use crate::vertex::{ClipVertex, VertexShader};

/// A vertex shader for solid textures: the object-space position in
/// varyings 0..3 and a Lambert intensity `0.15 + 0.85 max(0, (M n) . L)`
/// in varying 3.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct SolidMesh {
    /// Model-view-projection transform, prepared for every vertex.
    pub mvp: PreparedMat4,
    /// Normals to the light's space (a rotation), prepared.
    pub normal: PreparedMat4,
    /// Unit direction towards the light, in the light's space.
    pub light: Vec3,
}

impl SolidMesh {
    /// The shader for clip transform `mvp`, normal transform `normal` and
    /// unit light direction `light`.
    #[must_use]
    pub fn new(mvp: Mat4, normal: Mat4, light: Vec3) -> Self {
        Self { mvp: PreparedMat4::new(mvp), normal: PreparedMat4::new(normal), light }
    }
}

impl VertexShader<4> for SolidMesh {
    type Input = MeshVertex;

    fn shade(&self, v: &MeshVertex) -> ClipVertex<4> {
        let d = self.normal.transform_vector(v.normal).dot(self.light).max(Fx::ZERO);
        let i = fx(0.15).saturating_add(mul(fx(0.85), d));
        let p = v.position;
        ClipVertex::new(self.mvp.transform_point(p), [p.x, p.y, p.z, i])
    }
}

/// Colours every fragment with `texture` at the point in varyings
/// `point..point + 3`, combined with the lit colour.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct ProceduralShader<P> {
    /// The texture function.
    pub texture: P,
    /// The varying holding the point's x (y and z follow).
    pub point: usize,
    /// Where the lit colour comes from.
    pub lit: LitColor,
    /// How texture and lit colour combine.
    pub combine: Combine,
}

impl<P> ProceduralShader<P> {
    /// `texture` at varyings 0..3 modulated by the intensity in varying 3
    /// (the layout of [`SolidMesh`]).
    #[must_use]
    pub const fn new(texture: P) -> Self {
        Self { texture, point: 0, lit: LitColor::Intensity(3), combine: Combine::Modulate }
    }
}

impl<P: Procedural, const N: usize> FragmentShader<N> for ProceduralShader<P> {
    type Color = Rgba8888;

    #[inline]
    fn shade(&self, f: &Fragment<'_, N>) -> Option<Rgba8888> {
        let v = |i: usize| f.varyings.get(i).copied();
        let i = self.point;
        let p = Vec3::new(v(i)?, v(i.saturating_add(1))?, v(i.saturating_add(2))?);
        Some(self.combine.apply(self.texture.color(p), self.lit.at(f)))
    }
}
