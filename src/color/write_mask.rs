//! [`ColorMask`]: which colour channels fragment merging may change
//! (OpenGL's `glColorMask`; lecture 4, "fragment merging").
//!
//! The fragment is merged (blended) first, then every channel the mask
//! disables is taken back from the stored pixel. With every channel
//! disabled a draw still runs the stencil and depth tests and writes depth
//! and stencil, which is how a mirror or portal shape is drawn into the
//! stencil buffer alone.

use super::{Gray8, GrayColor, Rgb565, Rgb888, RgbColor, Rgba8888};

/// The colour channels a draw may write; the rest keep the stored value.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct ColorMask {
    /// Red may change.
    pub red: bool,
    /// Green may change.
    pub green: bool,
    /// Blue may change.
    pub blue: bool,
    /// Alpha may change (formats without alpha ignore it).
    pub alpha: bool,
}

impl Default for ColorMask {
    /// Every channel writable.
    fn default() -> Self {
        Self::ALL
    }
}

impl ColorMask {
    /// Every channel writable (the default).
    pub const ALL: Self = Self::new(true, true, true, true);
    /// No channel writable: depth and stencil only.
    pub const NONE: Self = Self::new(false, false, false, false);

    /// A mask from its four flags.
    #[must_use]
    pub const fn new(red: bool, green: bool, blue: bool, alpha: bool) -> Self {
        Self { red, green, blue, alpha }
    }

    /// Whether every channel is writable.
    #[must_use]
    pub const fn is_all(&self) -> bool {
        self.red && self.green && self.blue && self.alpha
    }

    /// Whether any colour channel (red, green or blue) is writable.
    #[must_use]
    pub const fn any_rgb(&self) -> bool {
        self.red || self.green || self.blue
    }

    /// `new` where the channel is writable, else `old`.
    #[inline]
    const fn pick<T: Copy>(flag: bool, old: T, new: T) -> T {
        if flag {
            new
        } else {
            old
        }
    }
}

/// A pixel format whose channels a [`ColorMask`] selects: `new` with the
/// channels `mask` disables taken from `old`.
pub(crate) trait SelectChannels: Copy {
    fn select(old: Self, new: Self, mask: ColorMask) -> Self;

    /// [`Merge::select`](super::Merge::select): the embedded-graphics
    /// colours are integers inside, which the default chooses by a
    /// conditional move.
    #[inline(always)]
    fn select_whole(keep_new: bool, new: Self, old: Self) -> Self {
        core::hint::select_unpredictable(keep_new, new, old)
    }
}

impl SelectChannels for Rgb565 {
    #[inline]
    fn select(old: Self, new: Self, m: ColorMask) -> Self {
        let p = ColorMask::pick;
        Rgb565::new(p(m.red, old.r(), new.r()), p(m.green, old.g(), new.g()), p(m.blue, old.b(), new.b()))
    }
}

impl SelectChannels for Rgb888 {
    #[inline]
    fn select(old: Self, new: Self, m: ColorMask) -> Self {
        let p = ColorMask::pick;
        Rgb888::new(p(m.red, old.r(), new.r()), p(m.green, old.g(), new.g()), p(m.blue, old.b(), new.b()))
    }
}

impl SelectChannels for Rgba8888 {
    #[inline]
    fn select(old: Self, new: Self, m: ColorMask) -> Self {
        let p = ColorMask::pick;
        Rgba8888::new(
            p(m.red, old.r, new.r),
            p(m.green, old.g, new.g),
            p(m.blue, old.b, new.b),
            p(m.alpha, old.a, new.a),
        )
    }

    /// Through the colour's bits: chosen as a struct of four bytes the
    /// choice was a branch.
    #[inline(always)]
    fn select_whole(keep_new: bool, new: Self, old: Self) -> Self {
        let bits = |c: Self| u32::from_ne_bytes([c.r, c.g, c.b, c.a]);
        let [r, g, b, a] = core::hint::select_unpredictable(keep_new, bits(new), bits(old)).to_ne_bytes();
        Self { r, g, b, a }
    }
}

/// Grey has one channel, luminance, written when any of red, green and
/// blue is.
impl SelectChannels for Gray8 {
    #[inline]
    fn select(old: Self, new: Self, m: ColorMask) -> Self {
        Gray8::new(ColorMask::pick(m.any_rgb(), old.luma(), new.luma()))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn channels_come_from_the_right_pixel() {
        let (old, new) = (Rgba8888::new(1, 2, 3, 4), Rgba8888::new(10, 20, 30, 40));
        assert_eq!(Rgba8888::select(old, new, ColorMask::ALL), new);
        assert_eq!(Rgba8888::select(old, new, ColorMask::NONE), old);
        assert_eq!(Rgba8888::select(old, new, ColorMask::new(true, false, true, false)), Rgba8888::new(10, 2, 30, 4));
        let (o, n) = (Rgb565::new(31, 0, 31), Rgb565::new(0, 63, 0));
        assert_eq!(Rgb565::select(o, n, ColorMask::new(false, true, false, true)), Rgb565::new(31, 63, 31));
        let (o, n) = (Rgb888::new(5, 6, 7), Rgb888::new(50, 60, 70));
        assert_eq!(Rgb888::select(o, n, ColorMask::new(false, false, true, true)), Rgb888::new(5, 6, 70));
        assert_eq!(
            Gray8::select(Gray8::new(3), Gray8::new(9), ColorMask::new(false, false, false, true)),
            Gray8::new(3)
        );
        assert_eq!(
            Gray8::select(Gray8::new(3), Gray8::new(9), ColorMask::new(false, true, false, false)),
            Gray8::new(9)
        );
        assert!(ColorMask::default().is_all() && !ColorMask::NONE.any_rgb());
    }
}
