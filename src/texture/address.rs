//! Texture addressing (lecture 8, "what happens outside [0, 1]?"): how an
//! integer texel index outside `0..size` is brought back into the texture,
//! per axis.
//!
//! The modes act on integer texel indices `i` (for nearest sampling
//! `i = floor(u * size)`, for bilinear each of the two neighbours), as in
//! OpenGL:
//!
//! | mode | texel |
//! |---|---|
//! | [`Repeat`](AddressMode::Repeat) | `i mod size` |
//! | [`ClampToEdge`](AddressMode::ClampToEdge) | `clamp(i, 0, size - 1)` |
//! | [`MirroredRepeat`](AddressMode::MirroredRepeat) | `m = i mod 2 size`; `m` if `m < size`, else `2 size - 1 - m` |
//! | [`ClampToBorder`](AddressMode::ClampToBorder) | `i` inside, else the border colour |
//!
//! For a power-of-two size the two `mod`s are masks; [`Axis`] picks that
//! fast path once per texture, and [`AddressMode::resolve_pow2`] is proven
//! equal to [`AddressMode::resolve`] by the tests.

use super::MAX_TEXTURE_SIZE;

/// What a texel index outside the texture maps to (one per axis).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub enum AddressMode {
    /// Tile the texture: `i mod size` (the default).
    #[default]
    Repeat,
    /// Repeat the edge texel.
    ClampToEdge,
    /// Tile with every other copy mirrored, so tiles meet without seams.
    MirroredRepeat,
    /// Outside the texture, the sampler's border colour.
    ClampToBorder,
}

impl AddressMode {
    /// The texel `i` maps to on an axis of `size` texels (1 ..=
    /// [`MAX_TEXTURE_SIZE`]), or `None` for the border colour. The general
    /// path, for any size; `size` 0 is treated as 1.
    #[inline]
    #[must_use]
    pub fn resolve(self, i: i32, size: u32) -> Option<u32> {
        let n = size.clamp(1, MAX_TEXTURE_SIZE) as i32;
        match self {
            Self::Repeat => Some(i.rem_euclid(n) as u32),
            Self::ClampToEdge => Some(i.clamp(0, n - 1) as u32),
            Self::MirroredRepeat => {
                let m = i.rem_euclid(2 * n);
                Some(if m < n { m } else { 2 * n - 1 - m } as u32)
            }
            Self::ClampToBorder => (0..n).contains(&i).then_some(i as u32),
        }
    }

    /// [`resolve`](Self::resolve) for `size = 2^log2` (log2 at most 12),
    /// with masks instead of remainders.
    #[inline(always)]
    #[must_use]
    pub fn resolve_pow2(self, i: i32, log2: u32) -> Option<u32> {
        let n = 1i32 << log2.min(12);
        match self {
            Self::Repeat => Some((i & (n - 1)) as u32),
            Self::ClampToEdge => Some(i.clamp(0, n - 1) as u32),
            Self::MirroredRepeat => {
                let m = i & (2 * n - 1);
                Some(if m < n { m } else { 2 * n - 1 - m } as u32)
            }
            Self::ClampToBorder => ((i as u32) < n as u32).then_some(i as u32),
        }
    }
}

/// One axis of a texture: its size and, for a power of two, its log2 (the
/// fast path).
///
/// # Guarantees
/// `1 <= size <= MAX_TEXTURE_SIZE`; `log2` is `Some(k)` exactly when
/// `size == 2^k`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct Axis {
    size: u32,
    log2: Option<u32>,
}

impl Axis {
    /// An axis of `size` texels, clamped to 1 ..= [`MAX_TEXTURE_SIZE`].
    #[must_use]
    pub const fn new(size: u32) -> Self {
        let size = if size == 0 {
            1
        } else if size > MAX_TEXTURE_SIZE {
            MAX_TEXTURE_SIZE
        } else {
            size
        };
        let log2 = if size.is_power_of_two() { Some(size.trailing_zeros()) } else { None };
        Self { size, log2 }
    }

    /// The same axis without the power-of-two fast path (to compare the
    /// two paths).
    #[must_use]
    pub const fn general(self) -> Self {
        Self { size: self.size, log2: None }
    }

    /// Texels on this axis.
    #[inline(always)]
    #[must_use]
    pub const fn size(self) -> u32 {
        self.size
    }

    /// `log2(size)` when the size is a power of two.
    #[inline(always)]
    #[must_use]
    pub const fn log2(self) -> Option<u32> {
        self.log2
    }

    /// The texel `i` maps to under `mode`, through the fast path when there
    /// is one; `None` for the border colour.
    #[inline(always)]
    #[must_use]
    pub fn resolve(self, mode: AddressMode, i: i32) -> Option<u32> {
        match self.log2 {
            Some(k) => mode.resolve_pow2(i, k),
            None => mode.resolve(i, self.size),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn power_of_two_fast_path_equals_general_path() {
        let modes =
            [AddressMode::Repeat, AddressMode::ClampToEdge, AddressMode::MirroredRepeat, AddressMode::ClampToBorder];
        let mut s = 0x9E37_79B9u32;
        for k in 0..=12 {
            let size = 1u32 << k;
            let axis = Axis::new(size);
            assert_eq!(axis.log2(), Some(k));
            assert_eq!(axis.general().log2(), None);
            for m in modes {
                let around = (-3 * size as i32 - 2..=3 * size as i32 + 2).step_by(1 + (size as usize >> 6));
                for i in around.chain([i32::MIN / 16, -(1 << 27), 1 << 27]) {
                    assert_eq!(m.resolve_pow2(i, k), m.resolve(i, size), "{m:?} i={i} size={size}");
                    assert_eq!(axis.resolve(m, i), axis.general().resolve(m, i));
                }
                for _ in 0..2000 {
                    s ^= s << 13;
                    s ^= s >> 17;
                    s ^= s << 5;
                    let i = (s as i32) >> 4;
                    assert_eq!(m.resolve_pow2(i, k), m.resolve(i, size), "{m:?} i={i} size={size}");
                }
            }
        }
        assert_eq!(Axis::new(96).log2(), None);
        assert_eq!(Axis::new(0).size(), 1);
        assert_eq!(Axis::new(1 << 20).size(), MAX_TEXTURE_SIZE);
    }
}
