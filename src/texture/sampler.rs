//! [`Sampler`]: addressing, filters and level-of-detail rules, applied to a
//! [`Texture`] or a [`MipChain`].
//!
//! Level selection follows OpenGL: `lambda' = clamp(lambda + bias,
//! min_lod, max_lod)`; `lambda' <= 0` is magnification (the `mag` filter on
//! the base level), otherwise minification with the `min` filter on
//!
//! - the base level ([`MipFilter::None`]),
//! - level `d = ceil(lambda' + 1/2) - 1` (the nearest, ties down;
//!   [`MipFilter::Nearest`]),
//! - levels `floor(lambda')` and the next, blended by `frac(lambda')`
//!   ([`MipFilter::Linear`]; trilinear with [`Filter::Linear`]),
//!
//! every level index clamped to the last level of the chain.

use super::address::AddressMode;
use super::filter::{bilinear, lerp, linear_texels_on, nearest_texel_on, Filter, MipFilter, WEIGHT_BITS};
use super::format::TexelFormat;
use super::mipmap::MipChain;
use super::view::Texture;
use crate::color::Rgba8888;
use crate::math::Fx;

/// How a texture is sampled: addressing per axis, the border colour,
/// magnification, minification and mip filters, and the level-of-detail
/// bias and clamp.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
#[non_exhaustive]
pub struct Sampler {
    /// Addressing of `u` (across).
    pub address_u: AddressMode,
    /// Addressing of `v` (down).
    pub address_v: AddressMode,
    /// The colour outside the texture under [`AddressMode::ClampToBorder`].
    pub border: Rgba8888,
    /// The filter when a texel covers more than a pixel (`lambda <= 0`).
    pub mag: Filter,
    /// The filter within a level when a pixel covers more than a texel.
    pub min: Filter,
    /// How mip levels are chosen when minifying.
    pub mip: MipFilter,
    /// Added to the level of detail before clamping (positive: blurrier).
    pub lod_bias: Fx,
    /// The smallest level of detail used.
    pub min_lod: Fx,
    /// The largest level of detail used.
    pub max_lod: Fx,
}

impl Default for Sampler {
    fn default() -> Self {
        Self::NEAREST
    }
}

impl Sampler {
    /// Nearest texel, repeat, no mipmaps (the benchmark's textured-nearest).
    pub const NEAREST: Self = Self {
        address_u: AddressMode::Repeat,
        address_v: AddressMode::Repeat,
        border: Rgba8888::TRANSPARENT,
        mag: Filter::Nearest,
        min: Filter::Nearest,
        mip: MipFilter::None,
        lod_bias: Fx::ZERO,
        min_lod: Fx::from_bits(-1000 << 16),
        max_lod: Fx::from_bits(1000 << 16),
    };
    /// Bilinear, repeat, no mipmaps (the benchmark's textured-bilinear).
    pub const BILINEAR: Self = Self { mag: Filter::Linear, min: Filter::Linear, ..Self::NEAREST };
    /// Bilinear within the nearest mip level (`GL_LINEAR_MIPMAP_NEAREST`).
    pub const NEAREST_MIP: Self = Self { mip: MipFilter::Nearest, ..Self::BILINEAR };
    /// Trilinear: bilinear in the two nearest levels, blended
    /// (`GL_LINEAR_MIPMAP_LINEAR`).
    pub const TRILINEAR: Self = Self { mip: MipFilter::Linear, ..Self::BILINEAR };

    /// [`Sampler::NEAREST`].
    #[must_use]
    pub const fn new() -> Self {
        Self::NEAREST
    }

    /// With addressing modes for `u` and `v`.
    #[must_use]
    pub const fn with_address(mut self, u: AddressMode, v: AddressMode) -> Self {
        self.address_u = u;
        self.address_v = v;
        self
    }

    /// With a border colour.
    #[must_use]
    pub const fn with_border(mut self, border: Rgba8888) -> Self {
        self.border = border;
        self
    }

    /// With magnification and minification filters.
    #[must_use]
    pub const fn with_filters(mut self, mag: Filter, min: Filter) -> Self {
        self.mag = mag;
        self.min = min;
        self
    }

    /// With a mip filter.
    #[must_use]
    pub const fn with_mip(mut self, mip: MipFilter) -> Self {
        self.mip = mip;
        self
    }

    /// With a level-of-detail bias.
    #[must_use]
    pub const fn with_lod_bias(mut self, bias: Fx) -> Self {
        self.lod_bias = bias;
        self
    }

    /// With the level of detail clamped to `min ..= max`.
    #[must_use]
    pub const fn with_lod_clamp(mut self, min: Fx, max: Fx) -> Self {
        self.min_lod = min;
        self.max_lod = max;
        self
    }

    /// Whether the result depends on the level of detail (so a shader must
    /// compute it): mipmapping, or different mag and min filters.
    #[inline(always)]
    #[must_use]
    pub fn needs_lod(&self) -> bool {
        self.mip != MipFilter::None || self.mag != self.min
    }

    /// Samples one level with `filter` at texture coordinates `(u, v)`.
    #[inline(always)]
    #[must_use]
    pub fn sample_level<F: TexelFormat>(&self, t: &Texture<'_, F>, filter: Filter, u: Fx, v: Fx) -> Rgba8888 {
        if let Some(masks) = self.repeat_masks(t) {
            return sample_masked(t, filter, u, v, masks);
        }
        self.sample_addressed(t, filter, u, v)
    }

    /// [`sample_level`](Self::sample_level) through the addressing modes,
    /// out of line: one copy per texel format rather than one in every
    /// span loop beside the masked path (12 KB of the M4's textured image).
    #[inline(never)]
    fn sample_addressed<F: TexelFormat>(&self, t: &Texture<'_, F>, filter: Filter, u: Fx, v: Fx) -> Rgba8888 {
        match filter {
            Filter::Nearest => self.nearest(t, u, v),
            Filter::Linear => self.bilinear(t, u, v),
        }
    }

    /// `(2^a - 1, 2^b - 1)` for a `2^a x 2^b` texture addressed with
    /// [`AddressMode::Repeat`] on both axes, where `i mod 2^a = i & (2^a - 1)`
    /// in two's complement: the case [`sample_masked`] serves.
    #[inline(always)]
    pub(crate) fn repeat_masks<F: TexelFormat>(&self, t: &Texture<'_, F>) -> Option<(u32, u32)> {
        match (self.address_u, self.address_v, t.axis_u().log2(), t.axis_v().log2()) {
            (AddressMode::Repeat, AddressMode::Repeat, Some(a), Some(b)) => Some(((1 << a) - 1, (1 << b) - 1)),
            _ => None,
        }
    }

    /// Samples the chain at `(u, v)` with level of detail `lod` (see the
    /// [module docs](self) for the level selection; pass
    /// [`Fx::ZERO`] when there are no derivatives).
    #[must_use]
    pub fn sample<F: TexelFormat>(&self, chain: &MipChain<'_, F>, u: Fx, v: Fx, lod: Fx) -> Rgba8888 {
        let l = lod.saturating_add(self.lod_bias).max(self.min_lod).min(self.max_lod);
        if l <= Fx::ZERO {
            return self.sample_level(chain.base(), self.mag, u, v);
        }
        let bits = l.to_bits();
        match self.mip {
            MipFilter::None => self.sample_level(chain.base(), self.min, u, v),
            MipFilter::Nearest => {
                let d = if bits <= 1 << 15 { 0 } else { bits.saturating_add((1 << 15) - 1) >> 16 };
                self.sample_level(chain.level(d as usize), self.min, u, v)
            }
            MipFilter::Linear => {
                let d = (bits >> 16) as usize;
                let t = ((bits >> (16 - WEIGHT_BITS)) & ((1 << WEIGHT_BITS) - 1)) as u32;
                let c0 = self.sample_level(chain.level(d), self.min, u, v);
                if t == 0 || d + 1 >= chain.len() {
                    return c0;
                }
                lerp(c0, self.sample_level(chain.level(d + 1), self.min, u, v), t)
            }
        }
    }

    #[inline(always)]
    fn nearest<F: TexelFormat>(&self, t: &Texture<'_, F>, u: Fx, v: Fx) -> Rgba8888 {
        let (au, av) = (t.axis_u(), t.axis_v());
        let x = au.resolve(self.address_u, nearest_texel_on(u, au));
        let y = av.resolve(self.address_v, nearest_texel_on(v, av));
        match (x, y) {
            (Some(x), Some(y)) => t.fetch(x, y),
            _ => self.border,
        }
    }

    #[inline(always)]
    fn bilinear<F: TexelFormat>(&self, t: &Texture<'_, F>, u: Fx, v: Fx) -> Rgba8888 {
        let (texels, a, b) = self.bilinear_taps(t, u, v);
        bilinear(texels, a, b)
    }

    /// The four texels of a bilinear sample `[c00, c10, c01, c11]`, each
    /// through the addressing modes (or the border colour), and the weights
    /// `a`, `b` of the right and lower neighbours in 1/256 (see
    /// [`filter`](super::filter)), for filters that weigh them differently.
    #[inline(always)]
    #[must_use]
    pub fn bilinear_taps<F: TexelFormat>(&self, t: &Texture<'_, F>, u: Fx, v: Fx) -> ([Rgba8888; 4], u32, u32) {
        let (au, av) = (t.axis_u(), t.axis_v());
        let (i0, a) = linear_texels_on(u, au);
        let (j0, b) = linear_texels_on(v, av);
        let (x0, x1) = (au.resolve(self.address_u, i0), au.resolve(self.address_u, i0 + 1));
        let (y0, y1) = (av.resolve(self.address_v, j0), av.resolve(self.address_v, j0 + 1));
        let at = |x: Option<u32>, y: Option<u32>| match (x, y) {
            (Some(x), Some(y)) => t.fetch(x, y),
            _ => self.border,
        };
        ([at(x0, y0), at(x1, y0), at(x0, y1), at(x1, y1)], a, b)
    }
}

/// [`Sampler::sample_level`] with both axes repeating over powers of two
/// (`masks` from [`Sampler::repeat_masks`]): the same texels, addressed by
/// masks, so the pixel loop holds no addressing-mode or border choice.
#[inline(always)]
pub(crate) fn sample_masked<F: TexelFormat>(
    t: &Texture<'_, F>,
    filter: Filter,
    u: Fx,
    v: Fx,
    (mu, mv): (u32, u32),
) -> Rgba8888 {
    let (w, h) = (t.axis_u(), t.axis_v());
    match filter {
        Filter::Nearest => t.fetch(nearest_texel_on(u, w) as u32 & mu, nearest_texel_on(v, h) as u32 & mv),
        Filter::Linear => {
            let (i0, a) = linear_texels_on(u, w);
            let (j0, b) = linear_texels_on(v, h);
            let (x0, x1) = (i0 as u32 & mu, (i0 as u32).wrapping_add(1) & mu);
            let (y0, y1) = (j0 as u32 & mv, (j0 as u32).wrapping_add(1) & mv);
            bilinear([t.fetch(x0, y0), t.fetch(x1, y0), t.fetch(x0, y1), t.fetch(x1, y1)], a, b)
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::texture::mipmap::build_levels;

    #[test]
    fn pow2_fast_path_samples_like_the_general_path() {
        let texels: std::vec::Vec<Rgba8888> =
            (0..64 * 32u32).map(|i| Rgba8888::new(i as u8, (i >> 3) as u8, (i * 7) as u8, (i >> 4) as u8)).collect();
        let base = Texture::from_colors(&texels, 64, 32).unwrap();
        let mut levels = std::vec![Rgba8888::TRANSPARENT; crate::texture::mipmap::levels_len(64, 32)];
        build_levels(&base, &mut levels).unwrap();
        let fast = MipChain::new(base, &levels).unwrap();
        let slow = fast.clone().without_pow2_path();
        assert!(fast.base().is_pow2() && !slow.base().is_pow2());
        let modes =
            [AddressMode::Repeat, AddressMode::ClampToEdge, AddressMode::MirroredRepeat, AddressMode::ClampToBorder];
        let mut s = 0x1234_5678u32;
        let mut rnd = move || {
            s ^= s << 13;
            s ^= s >> 17;
            s ^= s << 5;
            s
        };
        for mu in modes {
            for mv in modes {
                for sampler in [Sampler::NEAREST, Sampler::BILINEAR, Sampler::NEAREST_MIP, Sampler::TRILINEAR] {
                    let sampler = sampler.with_address(mu, mv).with_border(Rgba8888::new(9, 8, 7, 6));
                    for _ in 0..300 {
                        // Mostly |u| < 2^3, sometimes up to the whole range.
                        let u = Fx::from_bits((rnd() as i32) >> (12 - rnd() % 13));
                        let v = Fx::from_bits((rnd() as i32) >> (12 - rnd() % 13));
                        let lod = Fx::from_bits((rnd() as i32) >> 12);
                        assert_eq!(sampler.sample(&fast, u, v, lod), sampler.sample(&slow, u, v, lod));
                    }
                }
            }
        }
    }
}
