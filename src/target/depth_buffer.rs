//! Window depth values and the formats a depth buffer stores.

/// Window depth `z_w` in [0, 1] as unsigned 0.32 fixed point:
/// `0` is the near plane, `u32::MAX` the far plane.
///
/// The pipeline computes it from clip space as `z_w = (z/w + 1) / 2` (OpenGL
/// clip space) or `z_w = z/w` (zero-to-one clip space), and the rasterizer
/// interpolates it linearly in screen space.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub struct Depth(pub u32);

impl Depth {
    /// The near plane, 0.
    pub const NEAR: Self = Self(0);
    /// The far plane, 1 (the default clear value).
    pub const FAR: Self = Self(u32::MAX);

    /// Depth from a unit interval [`Fx`](crate::math::Fx) value (clamped to [0, 1]).
    #[must_use]
    pub fn from_unorm(v: crate::math::Fx) -> Self {
        let b = v.to_bits().clamp(0, 1 << 16) as u64;
        Self(((b << 16) - (b >> 16)) as u32)
    }
}

/// A depth buffer element type: `u16` (the top 16 bits of [`Depth`]) or
/// `u32` (all 32).
pub trait DepthFormat: Copy + Ord + core::fmt::Debug + 'static {
    /// The stored value of the far plane (the clear value).
    const FAR: Self;
    /// Bits of precision; formats of 16 bits or fewer are interpolated
    /// with a 32-bit depth accumulator, wider ones with a 64-bit one.
    const BITS: u32 = 32;
    /// Converts a window depth to the stored precision (truncating).
    fn from_depth(d: Depth) -> Self;
    /// Converts a stored value back to a window depth.
    fn to_depth(self) -> Depth;
    /// Sets every element of `run` to `value`: the depth buffer's clear
    /// ([`Framebuffer::clear`](super::Framebuffer::clear)), which relies on
    /// exactly that. The default is `run.fill(value)`.
    #[inline]
    fn fill(run: &mut [Self], value: Self) {
        run.fill(value);
    }
}

impl DepthFormat for u16 {
    const FAR: Self = u16::MAX;
    const BITS: u32 = 16;
    #[inline(always)]
    fn from_depth(d: Depth) -> Self {
        (d.0 >> 16) as u16
    }
    #[inline(always)]
    fn to_depth(self) -> Depth {
        Depth(((self as u32) << 16) | self as u32)
    }
    #[inline]
    fn fill(run: &mut [Self], value: Self) {
        super::word_fill::clear_depths(run, value);
    }
}

impl DepthFormat for u32 {
    const FAR: Self = u32::MAX;
    #[inline(always)]
    fn from_depth(d: Depth) -> Self {
        d.0
    }
    #[inline(always)]
    fn to_depth(self) -> Depth {
        Depth(self)
    }
    #[inline]
    fn fill(run: &mut [Self], value: Self) {
        super::word_fill::clear_depths(run, value);
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::math::Fx;

    #[test]
    fn formats_round_trip_the_ends() {
        assert_eq!(u16::from_depth(Depth::FAR), u16::FAR);
        assert_eq!(u16::FAR.to_depth(), Depth::FAR);
        assert_eq!(u16::from_depth(Depth::NEAR), 0);
        assert_eq!(u32::from_depth(Depth(12345)), 12345);
        assert_eq!(Depth::from_unorm(Fx::ONE), Depth::FAR);
        assert_eq!(Depth::from_unorm(Fx::ZERO), Depth::NEAR);
        assert_eq!(Depth::from_unorm(Fx::from_num(0.5)), Depth(0x8000_0000));
    }
}
