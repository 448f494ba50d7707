//! [`Rgba8888`]: 8-bit red, green, blue and straight (non-premultiplied) alpha.

use embedded_graphics_core::pixelcolor::raw::RawU32;
use embedded_graphics_core::pixelcolor::PixelColor;

/// A colour with 8-bit red, green, blue and alpha channels.
///
/// Alpha is straight (not premultiplied) unless a blend mode says otherwise;
/// 255 is opaque. As raw data it is `0xRRGGBBAA`.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub struct Rgba8888 {
    /// Red, 0..=255.
    pub r: u8,
    /// Green, 0..=255.
    pub g: u8,
    /// Blue, 0..=255.
    pub b: u8,
    /// Alpha, 0 (transparent) ..= 255 (opaque).
    pub a: u8,
}

impl Rgba8888 {
    /// Opaque black.
    pub const BLACK: Self = Self::new(0, 0, 0, 255);
    /// Opaque white.
    pub const WHITE: Self = Self::new(255, 255, 255, 255);
    /// Fully transparent black.
    pub const TRANSPARENT: Self = Self::new(0, 0, 0, 0);

    /// Builds a colour from its channels.
    #[must_use]
    pub const fn new(r: u8, g: u8, b: u8, a: u8) -> Self {
        Self { r, g, b, a }
    }

    /// Builds an opaque colour.
    #[must_use]
    pub const fn opaque(r: u8, g: u8, b: u8) -> Self {
        Self::new(r, g, b, 255)
    }
}

impl PixelColor for Rgba8888 {
    type Raw = RawU32;
}

impl From<RawU32> for Rgba8888 {
    fn from(raw: RawU32) -> Self {
        let [r, g, b, a] = embedded_graphics_core::pixelcolor::raw::RawData::into_inner(raw).to_be_bytes();
        Self { r, g, b, a }
    }
}

impl From<Rgba8888> for RawU32 {
    fn from(c: Rgba8888) -> Self {
        RawU32::new(u32::from_be_bytes([c.r, c.g, c.b, c.a]))
    }
}
