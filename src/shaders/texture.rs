//! Texture-mapping shaders (lecture 8): a vertex shader that passes a
//! mesh's `u, v` on, and a fragment shader that samples a texture at the
//! interpolated `u, v` and combines the texel with the lit colour.

use crate::color::{unorm8, Rgba8888};
use crate::fragment::{Fragment, FragmentShader, ShaderRun};
use crate::geometry::MeshVertex;
use crate::math::{Fx, Mat4, PreparedMat4, Vec4};
use crate::texture::combine::modulate_grey;
use crate::texture::lod::{fragment_lod, LodMode};
use crate::texture::sampler::sample_masked;
use crate::texture::{Combine, Filter, MipChain, Sampler, TexelFormat};
use crate::vertex::{ClipVertex, VertexShader};

/// Whether [`TextureShader`] runs its usual layouts through span loops of
/// their own (`UsualLayout`): always on 64-bit targets; on 32-bit ones only
/// with the `texture-fast-paths` feature, as the extra loops cost flash
/// (measured in the Cortex-M4 firmware: 86 KB more for its textured image,
/// 54 KB more than the lit layouts alone, [`LIT_LAYOUTS`]; the micro:bit's
/// textured image no longer fits its 256 KiB).
const USUAL_LAYOUTS: bool = cfg!(any(target_pointer_width = "64", feature = "texture-fast-paths"));

/// Whether, without [`USUAL_LAYOUTS`], the two lit layouts (`texel(u, v)
/// I`, nearest or bilinear) still run as `UsualLayout` shaders, in the span
/// loops of perspective-correct varyings only ([`ShaderRun::COMMON`]): on
/// every 32-bit target but ARMv6-M (`fixel_no_long_multiply`, which the
/// build script sets for `thumbv6m` alone: ARMv7-M and up, and also ARMv8-M
/// Baseline, which lacks the long multiply too), as ARMv6-M parts have the
/// least flash. Measured in the Cortex-M4 firmware in one piece:
/// textured-nearest -6.2 %, bilinear -7.0 % for 32 KB of flash (on the M0
/// -1.3 to -1.8 % for 61 KB, so it stays off there).
const LIT_LAYOUTS: bool = cfg!(not(fixel_no_long_multiply));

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
        self.of_varyings(&f.varyings)
    }

    /// The colour for a fragment's varyings `v` (missing ones read as zero).
    #[inline(always)]
    #[must_use]
    pub fn of_varyings<const N: usize>(self, v: &[Fx; N]) -> Rgba8888 {
        let ch = |i: usize| channel(v, i);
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

/// Varying `i` of `v` as an 8-bit channel, 0..=1 to 0..=255 (missing
/// varyings read as zero).
#[inline(always)]
fn channel<const N: usize>(v: &[Fx; N], i: usize) -> u8 {
    v.get(i).map_or(0, |v| unorm8(*v))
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
        // variants known here, so neither match is left in the pixel loop
        // (and the grey product, two channels in one multiply).
        if let (Combine::Modulate, LitColor::Intensity(i)) = (self.combine, self.lit) {
            return Some(modulate_grey(t, channel(&f.varyings, i)));
        }
        if self.is_unlit() {
            return Some(t);
        }
        Some(self.combined(t, f.varyings))
    }

    /// On 64-bit targets the usual layouts, `u, v` in varyings 0, 1 with no
    /// level of detail and a texture repeating over powers of two, lit
    /// (`texel(u, v) I`, [`Combine::Modulate`] by
    /// [`LitColor::Intensity(2)`](LitColor::Intensity)) or unlit (the texel
    /// as it is: [`Combine::Replace`], or Modulate by [`LitColor::White`]),
    /// run as a `UsualLayout` shader: varyings read at constant indices, so
    /// a span loop keeps them in registers, and the filter known. Every
    /// other configuration runs as it is, and so does every one on 32-bit
    /// targets unless the `texture-fast-paths` feature asks for them (see
    /// `USUAL_LAYOUTS`).
    ///
    /// Without the feature, every 32-bit target but ARMv6-M still runs the
    /// two lit layouts so, in the span loops of perspective-correct
    /// varyings only (see `LIT_LAYOUTS`).
    #[inline(always)]
    fn specialized<R: ShaderRun<N, Rgba8888>>(&self, run: R) -> R::Output {
        if !(USUAL_LAYOUTS || LIT_LAYOUTS && R::COMMON) {
            return run.run(self);
        }
        let lit = N >= 3 && (self.combine, self.lit) == (Combine::Modulate, LitColor::Intensity(2));
        let unlit = USUAL_LAYOUTS && N >= 2 && self.is_unlit();
        let usual = self.uv == 0 && (lit || unlit) && !self.sampler.needs_lod();
        match self.sampler.repeat_masks(self.texture.base()) {
            Some(masks) if usual => match (self.sampler.mag, lit) {
                (Filter::Nearest, true) => run.run(&UsualLayout::<F, false, true> { shader: self, masks }),
                (Filter::Linear, true) => run.run(&UsualLayout::<F, true, true> { shader: self, masks }),
                // `unlit` implies USUAL_LAYOUTS; the constant guards keep the
                // unlit loops out of the build without it.
                (Filter::Nearest, false) if USUAL_LAYOUTS => {
                    run.run(&UsualLayout::<F, false, false> { shader: self, masks })
                }
                (Filter::Linear, false) if USUAL_LAYOUTS => {
                    run.run(&UsualLayout::<F, true, false> { shader: self, masks })
                }
                _ => run.run(self),
            },
            _ => run.run(self),
        }
    }
}

impl<F: TexelFormat> TextureShader<'_, F> {
    /// Whether the colour is the texel as it is: [`Combine::Replace`], or
    /// Modulate by [`LitColor::White`] (white modulates exactly to it).
    #[inline(always)]
    fn is_unlit(&self) -> bool {
        matches!((self.combine, self.lit), (Combine::Replace, _) | (Combine::Modulate, LitColor::White))
    }

    /// `combine(texel, lit colour)` for any combination, out of line: one
    /// copy per shader type rather than one in every span loop. It takes
    /// the varyings, not the fragment: a reference to the fragment made
    /// every pixel store it for this call (measured on the Cortex-M4
    /// textured sphere, which never makes it: 0.3 % more instructions).
    #[inline(never)]
    fn combined<const N: usize>(&self, t: Rgba8888, varyings: [Fx; N]) -> Rgba8888 {
        self.combine.apply(t, self.lit.of_varyings(&varyings))
    }
}

/// A [`TextureShader`] that [`specialized`](FragmentShader::specialized)
/// found in one of its usual layouts: the same colour, the texel at `u, v`
/// from varyings 0, 1, sampled by [`sample_masked`] with the filter fixed
/// at compile time (`LINEAR`: bilinear, else nearest), times `I` from
/// varying 2 when `lit`, else as it is.
#[derive(Clone, Copy, Debug)]
struct UsualLayout<'s, 'a, F: TexelFormat, const LINEAR: bool, const LIT: bool> {
    shader: &'s TextureShader<'a, F>,
    /// The texture's repeat masks ([`Sampler::repeat_masks`]).
    masks: (u32, u32),
}

impl<F: TexelFormat, const LINEAR: bool, const LIT: bool, const N: usize> FragmentShader<N>
    for UsualLayout<'_, '_, F, LINEAR, LIT>
{
    type Color = Rgba8888;

    #[inline(always)]
    fn shade(&self, f: &Fragment<'_, N>) -> Option<Rgba8888> {
        let (&u, &v) = (f.varyings.first()?, f.varyings.get(1)?);
        let filter = if LINEAR { Filter::Linear } else { Filter::Nearest };
        let t = sample_masked(self.shader.texture.base(), filter, u, v, self.masks);
        Some(if LIT { modulate_grey(t, channel(&f.varyings, 2)) } else { t })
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

    /// Shades every fragment with the shader `specialized` runs, and names
    /// its type; a common computation ([`ShaderRun::COMMON`]) when `COMMON`.
    struct ShadeAll<'f, const N: usize, const COMMON: bool>(&'f [Fragment<'static, N>]);

    impl<const N: usize, const COMMON: bool> ShaderRun<N, Rgba8888> for ShadeAll<'_, N, COMMON> {
        type Output = (&'static str, std::vec::Vec<Option<Rgba8888>>);
        const COMMON: bool = COMMON;
        fn run<S: FragmentShader<N, Color = Rgba8888>>(self, shader: &S) -> Self::Output {
            (core::any::type_name::<S>(), self.0.iter().map(|f| shader.shade(f)).collect())
        }
    }

    /// Which usual layout a test case is, if any.
    #[derive(Clone, Copy, Debug, PartialEq, Eq)]
    enum Layout {
        Lit,
        Unlit,
        Neither,
    }

    /// Whether `specialized` runs layout `l` as a `UsualLayout` for a
    /// computation that is common or not.
    fn chosen(l: Layout, common: bool) -> bool {
        match l {
            Layout::Lit => USUAL_LAYOUTS || LIT_LAYOUTS && common,
            Layout::Unlit => USUAL_LAYOUTS,
            Layout::Neither => false,
        }
    }

    /// `count` fragments of `N` varyings, mostly in [-2, 2], some anywhere
    /// (intensities in and out of [0, 1]).
    fn fragments<const N: usize>(count: usize, mut s: u32) -> std::vec::Vec<Fragment<'static, N>> {
        let mut rnd = move || {
            s ^= s << 13;
            s ^= s >> 17;
            s ^= s << 5;
            s
        };
        (0..count)
            .map(|k| {
                let v = [0; N].map(|_| Fx::from_bits((rnd() as i32) >> if k % 7 == 0 { 0 } else { 14 }));
                Fragment::new(0, 0, Depth::NEAR, true, v)
            })
            .collect()
    }

    /// Runs each shader through `specialized` on `fragments`, as a common
    /// computation and as another: every colour must be `shade`'s, and the
    /// specialised type must be chosen exactly where [`chosen`] says.
    /// Returns how many were, for common computations.
    fn check_specialized<F: TexelFormat, const N: usize>(
        fragments: &[Fragment<'static, N>],
        cases: std::vec::Vec<(TextureShader<'_, F>, Layout)>,
    ) -> u32 {
        let mut specialised = 0;
        for (shader, layout) in cases {
            for common in [true, false] {
                let (name, colors) = if common {
                    shader.specialized(ShadeAll::<N, true>(fragments))
                } else {
                    shader.specialized(ShadeAll::<N, false>(fragments))
                };
                let is_specialised = name.contains("UsualLayout");
                assert_eq!(is_specialised, chosen(layout, common), "{name} {layout:?} {common}");
                specialised += (is_specialised && common) as u32;
                for (f, c) in fragments.iter().zip(colors) {
                    assert_eq!(c, shader.shade(f), "{name} {:?}", f.varyings);
                }
            }
        }
        specialised
    }

    /// The specialised shader gives `shade`'s colour for every fragment, and
    /// is chosen exactly for the usual lit and unlit layouts on 64-bit
    /// targets (and with the feature), for the lit ones in common
    /// computations on other cores with a long multiply.
    #[test]
    fn specialized_shades_as_the_shader() {
        let texels: std::vec::Vec<Rgba8888> = (0..64 * 32u32)
            .map(|i| Rgba8888::new((i * 7) as u8, (i >> 3) as u8, (i * 13) as u8, (i >> 1) as u8))
            .collect();
        let pow2 = MipChain::single(Texture::from_colors(&texels, 64, 32).unwrap());
        let other = MipChain::single(Texture::from_colors(&texels[..48 * 32], 48, 32).unwrap());
        let unlit = TextureShader::new(pow2.clone(), Sampler::NEAREST);
        let usual = unlit.clone().with_lit(LitColor::Intensity(2));
        let replace = usual.clone().with_combine(Combine::Replace);
        fn bilinear<'a, F: TexelFormat>(s: &TextureShader<'a, F>) -> TextureShader<'a, F> {
            TextureShader { sampler: Sampler::BILINEAR, ..s.clone() }
        }
        use Layout::{Lit, Neither, Unlit};
        let cases = std::vec![
            (usual.clone(), Lit),
            (usual.clone().with_combine(Combine::Modulate).with_uv(0), Lit),
            (bilinear(&usual), Lit),
            (unlit.clone(), Unlit),
            (replace.clone(), Unlit),
            (bilinear(&replace), Unlit),
            (TextureShader { texture: other, ..usual.clone() }, Neither),
            (usual.clone().with_lit(LitColor::Intensity(1)), Neither),
            (usual.clone().with_lit(LitColor::Rgb(0)), Neither),
            (usual.clone().with_uv(1), Neither),
            (replace.clone().with_uv(1), Neither),
            (usual.clone().with_combine(Combine::Decal), Neither),
            (unlit.clone().with_combine(Combine::Decal), Neither),
            (TextureShader { sampler: Sampler::TRILINEAR, ..usual.clone() }, Neither),
            (TextureShader { sampler: Sampler::TRILINEAR, ..replace.clone() }, Neither),
            (
                TextureShader {
                    sampler: Sampler::NEAREST.with_address(AddressMode::ClampToEdge, AddressMode::Repeat),
                    ..usual.clone()
                },
                Neither,
            ),
        ];
        let specialised = check_specialized(&fragments::<3>(3000, 0x2545_F491), cases);
        let expected = if USUAL_LAYOUTS {
            6
        } else if LIT_LAYOUTS {
            3
        } else {
            0
        };
        assert_eq!(specialised, expected);
        // With only `u, v`: unlit layouts only (the lit one has no varying 2).
        let cases = std::vec![(unlit.clone(), Unlit), (bilinear(&replace), Unlit), (usual.clone(), Neither)];
        let specialised = check_specialized(&fragments::<2>(3000, 0x1B87_3593), cases);
        assert_eq!(specialised, if USUAL_LAYOUTS { 2 } else { 0 });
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
