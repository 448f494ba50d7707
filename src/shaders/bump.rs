//! Bump-mapping shaders (lecture 8): per-pixel Phong lighting with the
//! interpolated normal perturbed by a height map's gradient before the
//! lighting is evaluated.
//!
//! The lighting term is the minimal one this needs — ambient, Lambert
//! diffuse and Phong specular with one directional light — written here
//! until the crate's lighting module provides it.

use crate::color::Rgba8888;
use crate::fragment::{Fragment, FragmentShader};
use crate::math::fixed_point::mul;
use crate::math::{Fx, Vec3, Vec4};
use crate::shaders::environment::{normal_and_view, EyeSpaceMesh};
use crate::texture::bump::{perturb_normal, HeightMap, TangentVertex};
use crate::texture::environment::reflect;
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

/// Phong's reflection model for one directional light (lecture 6/7):
/// `colour (ambient + diffuse max(0, n . l)) + white specular max(0, r . v)^shininess`,
/// `r` the light reflected about `n`, `v` towards the eye.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct Phong {
    /// The surface colour (ambient and diffuse reflectance).
    pub color: Rgba8888,
    /// Ambient weight, 0..=1.
    pub ambient: Fx,
    /// Diffuse weight, 0..=1.
    pub diffuse: Fx,
    /// Specular weight, 0..=1.
    pub specular: Fx,
    /// Specular exponent.
    pub shininess: u8,
}

impl Phong {
    /// The colour at unit normal `n`, unit direction `l` towards the light
    /// and unit direction `e` from the eye to the point.
    #[must_use]
    pub fn shade(&self, n: Vec3, l: Vec3, e: Vec3) -> Rgba8888 {
        let lambert = n.dot(l).max(Fx::ZERO);
        let k = self.ambient.saturating_add(mul(self.diffuse, lambert));
        let r = reflect(-l, n);
        let rv = r.dot(-e).max(Fx::ZERO);
        let spec = if lambert > Fx::ZERO { mul(self.specular, pow(rv, self.shininess)) } else { Fx::ZERO };
        let ch = |c: u8| {
            let v = ((c as i64 * k.to_bits() as i64) >> 16) + ((255 * spec.to_bits() as i64 + (1 << 15)) >> 16);
            v.clamp(0, 255) as u8
        };
        let c = self.color;
        Rgba8888::new(ch(c.r), ch(c.g), ch(c.b), c.a)
    }
}

/// `x^n` by repeated squaring (each product rounded).
fn pow(x: Fx, mut n: u8) -> Fx {
    let (mut base, mut acc) = (x, Fx::ONE);
    while n > 0 {
        if n & 1 == 1 {
            acc = mul(acc, base);
        }
        base = mul(base, base);
        n >>= 1;
    }
    acc
}

/// Bump-mapped Phong shading: the normal from [`TangentSpaceMesh`]'s
/// varyings, perturbed by the height map's gradient at `u, v`
/// ([`perturb_normal`], `strength` 0 gives the plain surface), lit by
/// [`Phong`].
#[derive(Clone, Copy, Debug)]
pub struct BumpShader<'a, F: TexelFormat> {
    /// The heights.
    pub height: HeightMap<'a, F>,
    /// The bump strength (height scale over surface length per unit `u`).
    pub strength: Fx,
    /// Unit direction towards the light, eye space.
    pub light: Vec3,
    /// The surface.
    pub material: Phong,
}

impl<F: TexelFormat> FragmentShader<12> for BumpShader<'_, F> {
    type Color = Rgba8888;

    fn shade(&self, f: &Fragment<'_, 12>) -> Option<Rgba8888> {
        let (n, e) = normal_and_view(f)?;
        let v = f.varyings;
        let n = if self.strength == Fx::ZERO {
            n
        } else {
            let t = Vec4::new(v[6], v[7], v[8], v[9]);
            perturb_normal(n, t, self.height.gradient(v[10], v[11]), self.strength)
        };
        Some(self.material.shade(n, self.light, e))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn phong_terms() {
        let f = Fx::from_num;
        let m = Phong {
            color: Rgba8888::opaque(200, 100, 0),
            ambient: f(0.1),
            diffuse: f(0.9),
            specular: f(0.5),
            shininess: 8,
        };
        // Light and eye straight on: full diffuse and full specular.
        let c = m.shade(Vec3::Z, Vec3::Z, Vec3::NEG_Z);
        assert_eq!(c, Rgba8888::opaque(255, 228, 128)); // 200 + 127.5, 100 + 127.5, 0 + 127.5
                                                        // Light behind: ambient only.
        let c = m.shade(Vec3::Z, Vec3::NEG_Z, Vec3::NEG_Z);
        assert_eq!(c, Rgba8888::opaque(20, 10, 0));
        assert_eq!(pow(f(0.5), 3), f(0.125));
        assert_eq!(pow(f(0.9), 0), Fx::ONE);
    }
}
