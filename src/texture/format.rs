//! Texel formats: how a texture's slice stores its texels, and how one
//! texel decodes to [`Rgba8888`] for filtering.
//!
//! Two families, one trait:
//!
//! - [`Typed<C>`]: a slice of colour values (`&[Rgb565]`, `&[Rgb888]`,
//!   `&[Rgba8888]`, `&[Gray8]`), one per texel — what a `static` array
//!   built with `const fn`s gives, in flash on a device.
//! - byte formats ([`Rgb565Le`], [`Rgb888Bytes`], [`Rgba8888Bytes`],
//!   [`Gray8Bytes`], [`Indexed8`]): a `&[u8]` such as `include_bytes!`
//!   gives, read in place.
//!
//! Every texel is decoded to 8-bit straight-alpha [`Rgba8888`] with the
//! crate's rounding conversions ([`FromColor`]); formats without alpha
//! decode opaque.

use crate::color::{FromColor, Gray8, Rgb565, Rgba8888};
use core::fmt::Debug;
use core::marker::PhantomData;
use embedded_graphics_core::pixelcolor::raw::RawU16;

/// How a texture stores texels in a slice of [`Element`](Self::Element)s.
///
/// Texel `k` occupies elements `k * ELEMENTS .. (k + 1) * ELEMENTS`.
/// Implement it for a custom storage layout; decoding must not panic (the
/// texture guarantees the index is in range, but return
/// [`Rgba8888::TRANSPARENT`] rather than index out of bounds).
pub trait TexelFormat: Copy + Debug + PartialEq {
    /// The slice element type.
    type Element: Copy + Debug + PartialEq;
    /// Elements per texel (at least 1).
    const ELEMENTS: usize;

    /// Decodes texel number `index` of `data`.
    fn decode(&self, data: &[Self::Element], index: usize) -> Rgba8888;
}

/// A [`TexelFormat`] that can also be written, so mip levels can be built
/// in the same format as their base.
pub trait EncodeTexel: TexelFormat {
    /// Stores `color` as texel number `index` of `data` (rounding each
    /// channel to nearest); an index out of range writes nothing.
    fn encode(&self, color: Rgba8888, data: &mut [Self::Element], index: usize);
}

/// Texels as a slice of colour values of type `C` ([`Rgb565`], [`Rgb888`](crate::color::Rgb888),
/// [`Rgba8888`] or [`Gray8`]), one element per texel.
pub struct Typed<C>(PhantomData<C>);

impl<C> Typed<C> {
    /// The format.
    #[must_use]
    pub const fn new() -> Self {
        Self(PhantomData)
    }
}

impl<C> Clone for Typed<C> {
    fn clone(&self) -> Self {
        *self
    }
}
impl<C> Copy for Typed<C> {}
impl<C> Default for Typed<C> {
    fn default() -> Self {
        Self::new()
    }
}
/// Every `Typed<C>` is the same format.
impl<C> PartialEq for Typed<C> {
    fn eq(&self, _: &Self) -> bool {
        true
    }
}
impl<C> Debug for Typed<C> {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        write!(f, "Typed<{}>", core::any::type_name::<C>())
    }
}

impl<C: Copy + Debug + PartialEq> TexelFormat for Typed<C>
where
    Rgba8888: FromColor<C>,
{
    type Element = C;
    const ELEMENTS: usize = 1;

    #[inline(always)]
    fn decode(&self, data: &[C], index: usize) -> Rgba8888 {
        data.get(index).map_or(Rgba8888::TRANSPARENT, |&c| Rgba8888::from_color(c))
    }
}

impl<C: Copy + Debug + PartialEq + FromColor<Rgba8888>> EncodeTexel for Typed<C>
where
    Rgba8888: FromColor<C>,
{
    #[inline]
    fn encode(&self, color: Rgba8888, data: &mut [C], index: usize) {
        if let Some(t) = data.get_mut(index) {
            *t = C::from_color(color);
        }
    }
}

/// The `N` bytes of texel `index`, or `None` past the end (no overflow).
#[inline(always)]
fn texel_bytes<const N: usize>(data: &[u8], index: usize) -> Option<&[u8; N]> {
    let start = index.checked_mul(N)?;
    data.get(start..start.checked_add(N)?)?.try_into().ok()
}

/// Declares a byte format: a unit struct, its element count and its
/// decode/encode between the texel's bytes and [`Rgba8888`].
macro_rules! byte_format {
    ($(#[$m:meta])* $name:ident, $n:literal, |$b:ident| $decode:expr, |$c:ident| $encode:expr) => {
        $(#[$m])*
        #[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
        pub struct $name;

        impl TexelFormat for $name {
            type Element = u8;
            const ELEMENTS: usize = $n;

            #[inline(always)]
            fn decode(&self, data: &[u8], index: usize) -> Rgba8888 {
                match texel_bytes::<$n>(data, index) {
                    Some($b) => $decode,
                    None => Rgba8888::TRANSPARENT,
                }
            }
        }

        impl EncodeTexel for $name {
            #[inline]
            fn encode(&self, $c: Rgba8888, data: &mut [u8], index: usize) {
                let start = index.saturating_mul($n);
                if let Some(t) = data.get_mut(start..start.saturating_add($n)) {
                    if t.len() == $n {
                        t.copy_from_slice(&$encode);
                    }
                }
            }
        }
    };
}

byte_format!(
    /// [`Rgb565`] texels as two bytes each, little-endian (`0bRRRRRGGG_GGGBBBBB`
    /// as a `u16`, low byte first).
    Rgb565Le,
    2,
    |b| Rgba8888::from_color(Rgb565::from(RawU16::new(u16::from_le_bytes([b[0], b[1]])))),
    |c| {
        let raw: RawU16 = Rgb565::from_color(c).into();
        embedded_graphics_core::pixelcolor::raw::RawData::into_inner(raw).to_le_bytes()
    }
);

byte_format!(
    /// [`Rgb888`](crate::color::Rgb888) texels as three bytes each: red, green, blue.
    Rgb888Bytes,
    3,
    |b| Rgba8888::opaque(b[0], b[1], b[2]),
    |c| [c.r, c.g, c.b]
);

byte_format!(
    /// [`Rgba8888`] texels as four bytes each: red, green, blue, straight
    /// alpha.
    Rgba8888Bytes,
    4,
    |b| Rgba8888::new(b[0], b[1], b[2], b[3]),
    |c| [c.r, c.g, c.b, c.a]
);

byte_format!(
    /// [`Gray8`] texels as one byte each (decoded to equal red, green and
    /// blue; encoded as BT.601 luma).
    Gray8Bytes,
    1,
    |b| Rgba8888::opaque(b[0], b[0], b[0]),
    |c| [crate::color::GrayColor::luma(&Gray8::from_color(c))]
);

/// Palette texels: one byte per texel indexing a palette of up to 256
/// colours (with alpha). An index past the palette's end decodes as
/// [`Rgba8888::TRANSPARENT`]. Not encodable (mip levels of an indexed
/// texture are built in a direct format, or supplied).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct Indexed8<'p> {
    /// The colours the indices select.
    pub palette: &'p [Rgba8888],
}

impl<'p> Indexed8<'p> {
    /// The format for `palette`.
    #[must_use]
    pub const fn new(palette: &'p [Rgba8888]) -> Self {
        Self { palette }
    }
}

impl TexelFormat for Indexed8<'_> {
    type Element = u8;
    const ELEMENTS: usize = 1;

    #[inline(always)]
    fn decode(&self, data: &[u8], index: usize) -> Rgba8888 {
        data.get(index).and_then(|&i| self.palette.get(i as usize)).copied().unwrap_or(Rgba8888::TRANSPARENT)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::color::{Rgb888, RgbColor};

    #[test]
    fn every_format_decodes_and_round_trips() {
        let c = Rgba8888::new(200, 100, 50, 25);
        let mut b2 = [0u8; 4];
        Rgb565Le.encode(c, &mut b2, 1);
        let back = Rgb565Le.decode(&b2, 1);
        assert_eq!(back, Rgba8888::from_color(Rgb565::from_color(c)));
        assert_eq!(b2[..2], [0, 0]);
        // round(200 * 31/255, 100 * 63/255, 50 * 31/255) = (24, 25, 6)
        // = 0b11000_011001_00110 = 0xC326, low byte first.
        assert_eq!(Rgb565::from_color(c), Rgb565::new(24, 25, 6));
        assert_eq!(b2[2..], [0x26, 0xC3]);

        let mut b3 = [0u8; 3];
        Rgb888Bytes.encode(c, &mut b3, 0);
        assert_eq!((b3, Rgb888Bytes.decode(&b3, 0)), ([200, 100, 50], Rgba8888::opaque(200, 100, 50)));
        let mut b4 = [0u8; 8];
        Rgba8888Bytes.encode(c, &mut b4, 1);
        assert_eq!(Rgba8888Bytes.decode(&b4, 1), c);
        let mut g = [0u8; 1];
        Gray8Bytes.encode(Rgba8888::opaque(255, 0, 0), &mut g, 0);
        assert_eq!(g, [76]);
        assert_eq!(Gray8Bytes.decode(&g, 0), Rgba8888::opaque(76, 76, 76));

        let typed = [Rgb888::new(1, 2, 3), Rgb888::RED];
        assert_eq!(Typed::<Rgb888>::new().decode(&typed, 1), Rgba8888::opaque(255, 0, 0));
        let pal = [Rgba8888::WHITE, Rgba8888::new(1, 2, 3, 4)];
        let idx = [1u8, 0, 7];
        let f = Indexed8::new(&pal);
        assert_eq!([f.decode(&idx, 0), f.decode(&idx, 1), f.decode(&idx, 2)], [pal[1], pal[0], Rgba8888::TRANSPARENT]);
    }

    #[test]
    fn out_of_range_is_transparent_not_a_panic() {
        assert_eq!(Rgb888Bytes.decode(&[1, 2], 0), Rgba8888::TRANSPARENT);
        assert_eq!(Typed::<Gray8>::new().decode(&[], 0), Rgba8888::TRANSPARENT);
        assert_eq!(Rgba8888Bytes.decode(&[0; 8], usize::MAX / 2), Rgba8888::TRANSPARENT);
        let mut b = [0u8; 2];
        Rgb565Le.encode(Rgba8888::WHITE, &mut b, 5);
        assert_eq!(b, [0, 0]);
    }
}
