//! [`PixelChannels`]: a pixel as up to four integer channels at the
//! format's own depth, for filters that average pixels.

use crate::color::{Gray8, GrayColor, Rgb565, Rgb888, RgbColor, Rgba8888};

/// A pixel format whose channels can be filtered: up to four unsigned
/// integer channels, each at the format's own depth (5, 6 and 5 bits for
/// [`Rgb565`], so an average of `Rgb565` samples is rounded once, at 5/6/5
/// bits, never through 8 bits).
///
/// Channels are filtered independently and linearly in the stored values
/// (the display-encoded values fixel shades in). For [`Rgba8888`] that
/// means straight alpha is averaged as is: exact for opaque pixels, which
/// is what the renderer's buffers hold.
pub trait PixelChannels: Copy {
    /// Channels in use, 1 to 4 (the first `COUNT` of the arrays below).
    const COUNT: usize;
    /// The largest value of each channel.
    const MAX: [u16; 4];
    /// The channels.
    fn to_channels(self) -> [u16; 4];
    /// The pixel with these channels (each at most its [`MAX`](Self::MAX)).
    fn from_channels(c: [u16; 4]) -> Self;
}

impl PixelChannels for Rgb565 {
    const COUNT: usize = 3;
    const MAX: [u16; 4] = [31, 63, 31, 0];
    #[inline]
    fn to_channels(self) -> [u16; 4] {
        [self.r() as u16, self.g() as u16, self.b() as u16, 0]
    }
    #[inline]
    fn from_channels(c: [u16; 4]) -> Self {
        Rgb565::new(c[0] as u8, c[1] as u8, c[2] as u8)
    }
}

impl PixelChannels for Rgb888 {
    const COUNT: usize = 3;
    const MAX: [u16; 4] = [255, 255, 255, 0];
    #[inline]
    fn to_channels(self) -> [u16; 4] {
        [self.r() as u16, self.g() as u16, self.b() as u16, 0]
    }
    #[inline]
    fn from_channels(c: [u16; 4]) -> Self {
        Rgb888::new(c[0] as u8, c[1] as u8, c[2] as u8)
    }
}

impl PixelChannels for Rgba8888 {
    const COUNT: usize = 4;
    const MAX: [u16; 4] = [255; 4];
    #[inline]
    fn to_channels(self) -> [u16; 4] {
        [self.r as u16, self.g as u16, self.b as u16, self.a as u16]
    }
    #[inline]
    fn from_channels(c: [u16; 4]) -> Self {
        Rgba8888::new(c[0] as u8, c[1] as u8, c[2] as u8, c[3] as u8)
    }
}

impl PixelChannels for Gray8 {
    const COUNT: usize = 1;
    const MAX: [u16; 4] = [255, 0, 0, 0];
    #[inline]
    fn to_channels(self) -> [u16; 4] {
        [self.luma() as u16, 0, 0, 0]
    }
    #[inline]
    fn from_channels(c: [u16; 4]) -> Self {
        Gray8::new(c[0] as u8)
    }
}

impl PixelChannels for u8 {
    const COUNT: usize = 1;
    const MAX: [u16; 4] = [255, 0, 0, 0];
    #[inline]
    fn to_channels(self) -> [u16; 4] {
        [self as u16, 0, 0, 0]
    }
    #[inline]
    fn from_channels(c: [u16; 4]) -> Self {
        c[0] as u8
    }
}

/// A 16-bit value, e.g. a `u16` depth buffer (for image-space effects that
/// filter depth).
impl PixelChannels for u16 {
    const COUNT: usize = 1;
    const MAX: [u16; 4] = [u16::MAX, 0, 0, 0];
    #[inline]
    fn to_channels(self) -> [u16; 4] {
        [self, 0, 0, 0]
    }
    #[inline]
    fn from_channels(c: [u16; 4]) -> Self {
        c[0]
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn round_trip<P: PixelChannels + PartialEq + core::fmt::Debug>(p: P) {
        for (c, max) in p.to_channels().iter().zip(P::MAX) {
            assert!(*c <= max, "{p:?}");
        }
        assert_eq!(P::from_channels(p.to_channels()), p);
    }

    #[test]
    fn channels_round_trip_at_native_depth() {
        round_trip(Rgb565::new(31, 17, 3));
        assert_eq!(Rgb565::new(31, 17, 3).to_channels(), [31, 17, 3, 0]);
        round_trip(Rgb888::new(1, 2, 250));
        round_trip(Rgba8888::new(9, 8, 7, 6));
        round_trip(Gray8::new(77));
        round_trip(200u8);
        round_trip(65535u16);
    }
}
