//! Texture-mapping shaders (lecture 8): a vertex shader that passes a
//! mesh's `u, v` on, and a fragment shader that samples a texture at the
//! interpolated `u, v` and combines the texel with the lit colour.

use crate::color::{unorm8, Rgba8888};
use crate::fragment::{Fragment, FragmentShader};
use crate::geometry::MeshVertex;
use crate::math::{Fx, Mat4, PreparedMat4, Vec4};
use crate::texture::lod::{fragment_lod, LodMode};
use crate::texture::{Combine, MipChain, Sampler, TexelFormat};
use crate::vertex::{ClipVertex, VertexShader};

/// Where the lit colour a texel is combined with comes from.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub enum LitColor {
    /// Opaque white (modulate then leaves the texel as it is).
    #[default]
    White,
    /// A grey level in varying `i`, 0..=1 (e.g. a Gouraud intensity).
    Intensity(usize),
    /// Red, green, blue in varyings `i, i+1, i+2`, 0..=1, opaque.
    Rgb(usize),
    /// Red, green, blue, alpha in varyings `i..i+4`, 0..=1.
    Rgba(usize),
}

impl LitColor {
    /// The colour at a fragment (missing varyings read as zero).
    #[inline(always)]
    #[must_use]
    pub fn at<const N: usize>(self, f: &Fragment<'_, N>) -> Rgba8888 {
        let ch = |i: usize| f.varyings.get(i).map_or(0, |v| unorm8(*v));
        let next = |i: usize, k: usize| i.saturating_add(k);
        match self {
            Self::White => Rgba8888::WHITE,
            Self::Intensity(i) => {
                let g = ch(i);
                Rgba8888::opaque(g, g, g)
            }
            Self::Rgb(i) => Rgba8888::opaque(ch(i), ch(next(i, 1)), ch(next(i, 2))),
            Self::Rgba(i) => Rgba8888::new(ch(i), ch(next(i, 1)), ch(next(i, 2)), ch(next(i, 3))),
        }
    }
}

/// Samples a texture at the `u, v` in varyings `uv, uv + 1` and combines
/// the texel with the lit colour; the output's alpha (texel alpha with
/// [`Combine::Replace`] or [`Combine::Modulate`]) is ready for blending.
///
/// The level of detail is computed only when the sampler needs it
/// ([`Sampler::needs_lod`]), from per-pixel or per-triangle derivatives as
/// `lod` says; fragments without derivatives (lines) use level 0.
#[derive(Clone, Debug, PartialEq)]
pub struct TextureShader<'a, F: TexelFormat> {
    /// The texture and its mip levels.
    pub texture: MipChain<'a, F>,
    /// Addressing, filters, level-of-detail rules.
    pub sampler: Sampler,
    /// How the texel and the lit colour combine.
    pub combine: Combine,
    /// The varying holding `u` (`v` follows it).
    pub uv: usize,
    /// Where the lit colour comes from.
    pub lit: LitColor,
    /// Per-pixel or per-triangle level of detail.
    pub lod: LodMode,
}

impl<'a, F: TexelFormat> TextureShader<'a, F> {
    /// Samples `texture` with `sampler` at varyings 0 and 1, modulated by
    /// white (the texel as it is), per-pixel level of detail.
    #[must_use]
    pub fn new(texture: MipChain<'a, F>, sampler: Sampler) -> Self {
        Self { texture, sampler, combine: Combine::Modulate, uv: 0, lit: LitColor::White, lod: LodMode::PerPixel }
    }

    /// With `u, v` in varyings `i, i + 1`.
    #[must_use]
    pub fn with_uv(mut self, i: usize) -> Self {
        self.uv = i;
        self
    }

    /// With the lit colour from `lit`.
    #[must_use]
    pub fn with_lit(mut self, lit: LitColor) -> Self {
        self.lit = lit;
        self
    }

    /// With a combination mode.
    #[must_use]
    pub fn with_combine(mut self, combine: Combine) -> Self {
        self.combine = combine;
        self
    }

    /// With a level-of-detail mode.
    #[must_use]
    pub fn with_lod(mut self, lod: LodMode) -> Self {
        self.lod = lod;
        self
    }

    /// The texel at a fragment (before combining).
    #[inline(always)]
    #[must_use]
    pub fn texel<const N: usize>(&self, f: &Fragment<'_, N>) -> Option<Rgba8888> {
        let (&u, &v) = (f.varyings.get(self.uv)?, f.varyings.get(self.uv.saturating_add(1))?);
        if !self.sampler.needs_lod() {
            return Some(self.sampler.sample_level(self.texture.base(), self.sampler.mag, u, v));
        }
        let base = self.texture.base();
        let lod = fragment_lod(f, self.uv, base.width(), base.height(), self.lod).unwrap_or(Fx::ZERO);
        Some(self.sampler.sample(&self.texture, u, v, lod))
    }
}

impl<F: TexelFormat, const N: usize> FragmentShader<N> for TextureShader<'_, F> {
    type Color = Rgba8888;

    #[inline(always)]
    fn shade(&self, f: &Fragment<'_, N>) -> Option<Rgba8888> {
        let t = self.texel(f)?;
        // The usual lit texture, `texel * I`: the same combination with both
        // variants known here, so neither match is left in the pixel loop.
        if let (Combine::Modulate, LitColor::Intensity(i)) = (self.combine, self.lit) {
            return Some(Combine::Modulate.apply(t, LitColor::Intensity(i).at(f)));
        }
        Some(self.combined(t, f))
    }
}

impl<F: TexelFormat> TextureShader<'_, F> {
    /// `combine(texel, lit colour)` for any combination, out of line: one
    /// copy per shader type rather than one in every span loop.
    #[inline(never)]
    fn combined<const N: usize>(&self, t: Rgba8888, f: &Fragment<'_, N>) -> Rgba8888 {
        self.combine.apply(t, self.lit.at(f))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::target::Depth;
    use crate::texture::{AddressMode, Texture};

    /// `shade` equals the general `combine.apply(texel, lit.at(f))` for
    /// every combination, including the modulated-intensity path.
    #[test]
    fn shade_equals_the_general_combination() {
        let texels: std::vec::Vec<Rgba8888> =
            (0..32 * 16u32).map(|i| Rgba8888::new(i as u8, (i >> 2) as u8, (i * 5) as u8, (i * 3) as u8)).collect();
        let texture = MipChain::single(Texture::from_colors(&texels, 32, 16).unwrap());
        let mut s = 0x9E37_79B9u32;
        let mut rnd = move || {
            s ^= s << 13;
            s ^= s >> 17;
            s ^= s << 5;
            s
        };
        let lits =
            [LitColor::White, LitColor::Intensity(2), LitColor::Rgb(1), LitColor::Rgba(0), LitColor::Intensity(7)];
        for combine in [Combine::Replace, Combine::Modulate, Combine::Decal] {
            for lit in lits {
                for sampler in [Sampler::NEAREST, Sampler::BILINEAR] {
                    let sampler = sampler.with_address(AddressMode::Repeat, AddressMode::MirroredRepeat);
                    let shader = TextureShader::new(texture.clone(), sampler).with_combine(combine).with_lit(lit);
                    for _ in 0..500 {
                        let v = [0; 4].map(|_| Fx::from_bits((rnd() as i32) >> (rnd() % 20)));
                        let f = Fragment::new(0, 0, Depth::NEAR, true, v);
                        let general = shader.texel(&f).map(|t| combine.apply(t, lit.at(&f)));
                        assert_eq!(shader.shade(&f), general, "{combine:?} {lit:?} {v:?}");
                    }
                }
            }
        }
    }
}

/// A vertex shader for textured meshes: `mvp * position` and the vertex's
/// `u, v` as varyings 0 and 1.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct TexturedMesh {
    /// Model-view-projection transform, prepared for every vertex.
    pub mvp: PreparedMat4,
}

impl TexturedMesh {
    /// The shader for the model-view-projection transform `mvp`.
    #[must_use]
    pub fn new(mvp: Mat4) -> Self {
        Self { mvp: PreparedMat4::new(mvp) }
    }
}

impl VertexShader<2> for TexturedMesh {
    type Input = MeshVertex;

    #[inline]
    fn shade(&self, v: &MeshVertex) -> ClipVertex<2> {
        let p = v.position;
        ClipVertex::new(self.mvp.mul_vec4(Vec4::new(p.x, p.y, p.z, Fx::ONE)), [v.uv.x, v.uv.y])
    }
}
