//! Bump-mapping shaders (lecture 8): per-pixel Phong lighting with the
//! interpolated normal perturbed by a height map's gradient before the
//! lighting is evaluated.
//!
//! The lighting is the crate's illumination model
//! ([`Lights::illuminate`], lecture 6) evaluated in eye space.

use crate::color::{unorm8, Rgba8888};
use crate::fragment::{Fragment, FragmentShader};
use crate::lighting::{Lights, Material};
use crate::math::{Fx, Vec3, Vec4};
use crate::shaders::environment::{normal_and_view, EyeSpaceMesh};
use crate::texture::bump::{perturb_normal, HeightMap, TangentVertex};
use crate::texture::TexelFormat;
use crate::vertex::{ClipVertex, VertexShader};

/// A vertex shader for bump mapping: [`EyeSpaceMesh`]'s eye-space normal
/// (varyings 0..3) and position (3..6), then the eye-space tangent (6..9,
/// transformed like the normal: exact for rigid and uniformly scaled
/// transforms), its handedness (9) and `u, v` (10, 11).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct TangentSpaceMesh(pub EyeSpaceMesh);

impl VertexShader<12> for TangentSpaceMesh {
    type Input = TangentVertex;

    fn shade(&self, v: &TangentVertex) -> ClipVertex<12> {
        let (n, p) = self.0.eye(&v.vertex);
        let t = self.0.normal.transform_vector(v.tangent.truncate());
        let uv = v.vertex.uv;
        ClipVertex::new(
            self.0.mvp.transform_point(v.vertex.position),
            [n.x, n.y, n.z, p.x, p.y, p.z, t.x, t.y, t.z, v.tangent.w, uv.x, uv.y],
        )
    }
}

/// Bump-mapped Phong shading: the normal from [`TangentSpaceMesh`]'s
/// varyings, perturbed by the height map's gradient at `u, v`
/// ([`perturb_normal`], `strength` 0 gives the plain surface), lit by
/// `lights` (eye space: the eye at the origin) with `material`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BumpShader<'a, F: TexelFormat, const L: usize> {
    /// The heights.
    pub height: HeightMap<'a, F>,
    /// The bump strength (height scale over surface length per unit `u`).
    pub strength: Fx,
    /// The lights, in eye space.
    pub lights: &'a Lights<L>,
    /// The surface.
    pub material: Material,
}

impl<F: TexelFormat, const L: usize> FragmentShader<12> for BumpShader<'_, F, L> {
    type Color = Rgba8888;

    fn shade(&self, f: &Fragment<'_, 12>) -> Option<Rgba8888> {
        let (n, _) = normal_and_view(f)?;
        let v = f.varyings;
        let n = if self.strength == Fx::ZERO {
            n
        } else {
            let t = Vec4::new(v[6], v[7], v[8], v[9]);
            perturb_normal(n, t, self.height.gradient(v[10], v[11]), self.strength)
        };
        let p = Vec3::new(v[3], v[4], v[5]);
        let c = self.lights.illuminate(&self.material, p, n, Vec3::ZERO).clamp_unit();
        let a = self.material.alpha.clamp(Fx::ZERO, Fx::ONE);
        Some(Rgba8888::new(unorm8(c.r), unorm8(c.g), unorm8(c.b), unorm8(a)))
    }
}
