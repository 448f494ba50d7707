//! Mipmaps (lecture 9, "the fewer the samples, the bigger the local area
//! where averaging is done"): a chain of ever smaller copies of a texture,
//! each the box-filtered average of the base, in caller memory.
//!
//! Level `k` of a `W x H` base is `max(1, W >> k) x max(1, H >> k)`
//! texels, down to `1 x 1`: [`level_count`] levels in all. Texel `(x, y)`
//! of level `k` (size `w x h`) is the average of the base texels in columns
//! `x W / w .. (x + 1) W / w` and rows `y H / h .. (y + 1) H / h` (integer
//! division): a box filter over exactly the base area the texel covers —
//! for power-of-two sizes the `2^k x 2^k` block — so every base texel
//! counts once per level. Each channel (alpha too, straight) is the exact
//! sum divided by the texel count and rounded to nearest once: no level
//! inherits the rounding of another.

use super::format::{EncodeTexel, TexelFormat};
use super::view::Texture;
use crate::color::Rgba8888;
use crate::target::element_count;
use crate::Error;

/// The most levels a chain can have: a 4096-texel side has 13.
pub const MAX_LEVELS: usize = 13;

/// Levels of a full chain for a `width x height` base (including the base):
/// `floor(log2(max(width, height))) + 1`; 1 for a 1 x 1 texture.
#[must_use]
pub const fn level_count(width: u32, height: u32) -> u32 {
    let m = if width > height { width } else { height };
    if m == 0 {
        1
    } else {
        32 - m.leading_zeros()
    }
}

/// The size of level `k` of a `width x height` base: `max(1, size >> k)`.
#[must_use]
pub const fn level_size(width: u32, height: u32, k: u32) -> (u32, u32) {
    const fn halve(v: u32, k: u32) -> u32 {
        if k >= 32 || v >> k == 0 {
            1
        } else {
            v >> k
        }
    }
    (halve(width, k), halve(height, k))
}

/// Texels in levels `1..` of a full chain (what [`build_levels`] writes
/// and [`MipChain::new`] reads, level after level, each row-major with no
/// padding), at most `usize::MAX`. Multiply by the format's `ELEMENTS` for
/// the slice length.
#[must_use]
pub const fn levels_len(width: u32, height: u32) -> usize {
    let mut n: usize = 0;
    let mut k = 1;
    while k < level_count(width, height) {
        let (w, h) = level_size(width, height, k);
        n = n.saturating_add(element_count(w, h));
        k += 1;
    }
    n
}

/// Builds levels `1..` of `base`'s chain into `out`, in `base`'s format
/// (see the [module docs](self) for the filter and its rounding).
///
/// `out` needs at least `levels_len(w, h) * F::ELEMENTS` elements, else
/// [`Error::BufferSize`]. Cost: one decode per base texel per level.
pub fn build_levels<F: EncodeTexel>(base: &Texture<'_, F>, out: &mut [F::Element]) -> Result<(), Error> {
    let (bw, bh) = (base.width(), base.height());
    let needed = levels_len(bw, bh) * F::ELEMENTS;
    if out.len() < needed {
        return Err(Error::BufferSize { expected: needed, actual: out.len() });
    }
    let mut at = 0usize;
    for k in 1..level_count(bw, bh) {
        let (w, h) = level_size(bw, bh, k);
        for y in 0..h {
            let (y0, y1) = (y * bh / h, (y + 1) * bh / h);
            for x in 0..w {
                let (x0, x1) = (x * bw / w, (x + 1) * bw / w);
                let mut sum = [0u64; 4];
                for ty in y0..y1 {
                    for tx in x0..x1 {
                        let c = base.fetch(tx, ty);
                        for (s, v) in sum.iter_mut().zip([c.r, c.g, c.b, c.a]) {
                            *s += v as u64;
                        }
                    }
                }
                // At least one texel: x1 > x0 because w <= bw.
                let n = ((x1 - x0) as u64 * (y1 - y0) as u64).max(1);
                let avg = sum.map(|s| ((s + n / 2) / n) as u8);
                base.format().encode(Rgba8888::new(avg[0], avg[1], avg[2], avg[3]), out, at);
                at += 1;
            }
        }
    }
    Ok(())
}

/// [`build_levels`] into a new vector (with the `alloc` feature).
#[cfg(feature = "alloc")]
pub fn build_levels_vec<F: EncodeTexel>(base: &Texture<'_, F>) -> alloc::vec::Vec<F::Element>
where
    F::Element: Default,
{
    let mut out = alloc::vec![F::Element::default(); levels_len(base.width(), base.height()) * F::ELEMENTS];
    // The vector has exactly the length build_levels needs.
    let _ = build_levels(base, &mut out);
    out
}

/// A texture with its mip levels: level 0 is the base, each next level
/// half the size (see the [module docs](self)).
///
/// A chain of one level is a plain texture (no mipmapping).
#[derive(Clone, Debug, PartialEq)]
pub struct MipChain<'a, F: TexelFormat> {
    levels: heapless::Vec<Texture<'a, F>, MAX_LEVELS>,
}

impl<'a, F: TexelFormat> MipChain<'a, F> {
    /// A chain with only the base level.
    #[must_use]
    pub fn single(base: Texture<'a, F>) -> Self {
        let mut levels = heapless::Vec::new();
        let _ = levels.push(base); // capacity is at least 1
        Self { levels }
    }

    /// The full chain of `base` with levels `1..` read from `levels`, packed
    /// as [`build_levels`] writes them (built at run time, or stored in
    /// flash next to the base).
    ///
    /// Errors: [`Error::BufferSize`] when `levels` is shorter than
    /// `levels_len(w, h) * F::ELEMENTS`.
    pub fn new(base: Texture<'a, F>, levels: &'a [F::Element]) -> Result<Self, Error> {
        let (bw, bh) = (base.width(), base.height());
        let needed = levels_len(bw, bh) * F::ELEMENTS;
        if levels.len() < needed {
            return Err(Error::BufferSize { expected: needed, actual: levels.len() });
        }
        let format = *base.format();
        let mut chain = Self::single(base);
        let mut rest = levels;
        for k in 1..level_count(bw, bh) {
            let (w, h) = level_size(bw, bh, k);
            let (this, next) = rest.split_at((w * h) as usize * F::ELEMENTS);
            let _ = chain.levels.push(Texture::with_format(this, format, w, h)?); // at most 13 levels
            rest = next;
        }
        Ok(chain)
    }

    /// The number of levels (1 ..= [`MAX_LEVELS`]).
    #[must_use]
    pub fn len(&self) -> usize {
        self.levels.len()
    }

    /// Always false: a chain has at least its base.
    #[must_use]
    pub fn is_empty(&self) -> bool {
        self.levels.is_empty()
    }

    /// The base level.
    #[inline(always)]
    #[must_use]
    pub fn base(&self) -> &Texture<'a, F> {
        &self.levels[0]
    }

    /// Level `k`, clamped to the last level.
    #[inline(always)]
    #[must_use]
    pub fn level(&self, k: usize) -> &Texture<'a, F> {
        &self.levels[k.min(self.levels.len() - 1)]
    }

    /// Every level with the power-of-two fast path switched off (see
    /// [`Texture::without_pow2_path`]).
    #[must_use]
    pub fn without_pow2_path(mut self) -> Self {
        for t in &mut self.levels {
            *t = t.without_pow2_path();
        }
        self
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::texture::format::Typed;

    #[test]
    fn level_sizes() {
        assert_eq!(level_count(1, 1), 1);
        assert_eq!(level_count(256, 256), 9);
        assert_eq!(level_count(256, 16), 9);
        assert_eq!(level_count(5, 3), 3);
        assert_eq!(level_size(256, 16, 5), (8, 1));
        assert_eq!(level_size(5, 3, 1), (2, 1));
        assert_eq!(levels_len(4, 4), 4 + 1);
        assert_eq!(levels_len(256, 256), (65536 - 1) / 3);
        assert_eq!(levels_len(8, 2), 4 + 2 + 1);
    }

    #[cfg(feature = "alloc")]
    #[test]
    fn the_alloc_builder_equals_the_slice_builder() {
        let d: std::vec::Vec<Rgba8888> = (0..48u32).map(|k| Rgba8888::new(k as u8 * 5, 7, 9, 255)).collect();
        let base = Texture::from_colors(&d, 8, 6).unwrap();
        let mut out = std::vec![Rgba8888::TRANSPARENT; levels_len(8, 6)];
        build_levels(&base, &mut out).unwrap();
        assert_eq!(build_levels_vec(&base), out);
    }

    #[test]
    fn odd_sizes_cover_every_base_texel_once() {
        // 5 x 3 base with one "hot" texel: each level keeps its exact share.
        let mut d = [Rgba8888::new(0, 0, 0, 255); 15];
        d[2 * 5 + 4] = Rgba8888::new(200, 0, 0, 255); // (4, 2)
        let base = Texture::from_colors(&d, 5, 3).unwrap();
        let mut out = [Rgba8888::TRANSPARENT; 3];
        build_levels(&base, &mut out).unwrap();
        // Level 1 is 2 x 1: columns 0..2 and 2..5, all rows.
        assert_eq!(out[0], Rgba8888::new(0, 0, 0, 255));
        assert_eq!(out[1].r, (200 + 4) / 9); // 200 / 9 = 22.2
        assert_eq!(out[2].r, (200 + 7) / 15); // 13.3
        let chain = MipChain::new(base, &out).unwrap();
        assert_eq!((chain.len(), chain.level(2).width(), chain.level(9).height()), (3, 1, 1));
        let short = [Rgba8888::TRANSPARENT; 2];
        assert_eq!(
            MipChain::<Typed<Rgba8888>>::new(base, &short).err(),
            Some(Error::BufferSize { expected: 3, actual: 2 })
        );
    }
}
