//! [`Texture`]: a read-only view of texels in caller memory (lecture 8,
//! "raster images (texels)").

use super::address::Axis;
use super::format::{TexelFormat, Typed};
use super::MAX_TEXTURE_SIZE;
use crate::color::{FromColor, Rgba8888};
use crate::Error;

/// A `width x height` texture over a caller-supplied slice, in any
/// [`TexelFormat`].
///
/// Nothing is copied: the slice may be a `static` in flash, `include_bytes!`
/// data, or a buffer the caller filled. Texel `(x, y)` (x to the right, row
/// `y` down from the first row) is element texel `y * stride + x`. Texture
/// coordinates map to texels as `x = u * width`, `y = v * height` (so `v = 0`
/// is the slice's first row).
///
/// # Guarantees
/// `1 <= width, height <= MAX_TEXTURE_SIZE`, `stride >= width`, and the
/// slice holds every texel, so [`fetch`](Self::fetch) of an in-range texel
/// always reads stored data.
///
/// # Example
/// ```
/// use fixel::prelude::*;
/// use fixel::texture::Texture;
///
/// static TEXELS: [Rgb565; 4] = [Rgb565::BLACK, Rgb565::WHITE, Rgb565::WHITE, Rgb565::BLACK];
/// let t = Texture::from_colors(&TEXELS, 2, 2).unwrap(); // no copy: reads the static
/// assert_eq!(t.texel(1, 0), Some(Rgba8888::WHITE));
/// assert!(t.is_pow2());
/// ```
#[derive(Clone, Copy, Debug)]
pub struct Texture<'a, F: TexelFormat> {
    data: &'a [F::Element],
    format: F,
    width: Axis,
    height: Axis,
    stride: usize,
}

/// Two views are equal when they have the same format and layout and view
/// equal texels (the same memory compares in O(1): how a display list
/// recognises a draw with the same texture).
impl<F: TexelFormat> PartialEq for Texture<'_, F> {
    fn eq(&self, other: &Self) -> bool {
        self.format == other.format
            && self.width == other.width
            && self.height == other.height
            && self.stride == other.stride
            && (core::ptr::eq(self.data, other.data) || self.data == other.data)
    }
}

impl<'a, C: Copy + core::fmt::Debug + PartialEq> Texture<'a, Typed<C>>
where
    Rgba8888: FromColor<C>,
{
    /// A texture over a slice of exactly `width * height` colours.
    ///
    /// Errors as [`with_format`](Self::with_format).
    pub fn from_colors(data: &'a [C], width: u32, height: u32) -> Result<Self, Error> {
        Self::with_format(data, Typed::new(), width, height)
    }
}

impl<'a, F: TexelFormat> Texture<'a, F> {
    /// A texture over exactly `width * height` texels of `format`
    /// (`width * height * F::ELEMENTS` elements).
    ///
    /// Errors: [`Error::InvalidDimensions`] for a zero size or one above
    /// [`MAX_TEXTURE_SIZE`], [`Error::BufferSize`] when the slice length is
    /// not exactly what the size needs.
    pub fn with_format(data: &'a [F::Element], format: F, width: u32, height: u32) -> Result<Self, Error> {
        check_dims(width, height, width as usize)?;
        let expected = (width as usize * height as usize).checked_mul(F::ELEMENTS).ok_or(Error::InvalidDimensions)?;
        if data.len() != expected {
            return Err(Error::BufferSize { expected, actual: data.len() });
        }
        Self::with_stride(data, format, width, height, width as usize)
    }

    /// A texture whose rows are `stride` texels apart (`stride >= width`),
    /// e.g. a sub-rectangle of an atlas; the slice needs at least
    /// `(stride * (height - 1) + width) * F::ELEMENTS` elements.
    pub fn with_stride(
        data: &'a [F::Element],
        format: F,
        width: u32,
        height: u32,
        stride: usize,
    ) -> Result<Self, Error> {
        check_dims(width, height, stride)?;
        let expected = stride
            .checked_mul(height as usize - 1)
            .and_then(|n| n.checked_add(width as usize))
            .and_then(|n| n.checked_mul(F::ELEMENTS))
            .ok_or(Error::InvalidDimensions)?;
        if data.len() < expected {
            return Err(Error::BufferSize { expected, actual: data.len() });
        }
        Ok(Self { data, format, width: Axis::new(width), height: Axis::new(height), stride })
    }

    /// Width in texels.
    #[inline(always)]
    #[must_use]
    pub fn width(&self) -> u32 {
        self.width.size()
    }

    /// Height in texels.
    #[inline(always)]
    #[must_use]
    pub fn height(&self) -> u32 {
        self.height.size()
    }

    /// Texels between the starts of two rows.
    #[must_use]
    pub fn stride(&self) -> usize {
        self.stride
    }

    /// Whether both sizes are powers of two (addressing uses masks).
    #[must_use]
    pub fn is_pow2(&self) -> bool {
        self.width.log2().is_some() && self.height.log2().is_some()
    }

    /// The storage format.
    #[must_use]
    pub fn format(&self) -> &F {
        &self.format
    }

    /// The texel slice.
    #[must_use]
    pub fn data(&self) -> &'a [F::Element] {
        self.data
    }

    /// The horizontal axis (size and power-of-two fast path).
    #[inline(always)]
    #[must_use]
    pub fn axis_u(&self) -> Axis {
        self.width
    }

    /// The vertical axis.
    #[inline(always)]
    #[must_use]
    pub fn axis_v(&self) -> Axis {
        self.height
    }

    /// The same texture with the power-of-two fast path switched off, so
    /// both paths can be compared (sampling results are identical).
    #[must_use]
    pub fn without_pow2_path(mut self) -> Self {
        self.width = self.width.general();
        self.height = self.height.general();
        self
    }

    /// Texel `(x, y)` decoded, or `None` outside the texture.
    #[must_use]
    pub fn texel(&self, x: u32, y: u32) -> Option<Rgba8888> {
        (x < self.width() && y < self.height()).then(|| self.fetch(x, y))
    }

    /// Texel `(x, y)` decoded; `x < width` and `y < height` (as addressing
    /// guarantees), otherwise whatever is stored there or transparent
    /// black — never a panic.
    #[inline(always)]
    #[must_use]
    pub fn fetch(&self, x: u32, y: u32) -> Rgba8888 {
        self.format.decode(self.data, y as usize * self.stride + x as usize)
    }
}

fn check_dims(width: u32, height: u32, stride: usize) -> Result<(), Error> {
    if width == 0 || height == 0 || width > MAX_TEXTURE_SIZE || height > MAX_TEXTURE_SIZE || stride < width as usize {
        return Err(Error::InvalidDimensions);
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::color::{Gray8, Rgb888};
    use crate::texture::format::{Gray8Bytes, Rgb888Bytes};

    #[test]
    fn views_are_equal_by_layout_and_texels() {
        let (a, mut b) = ([Gray8::new(7); 12], [Gray8::new(7); 12]);
        let ta = Texture::from_colors(&a, 4, 3).unwrap();
        assert_eq!(ta, ta);
        assert_eq!(ta, Texture::from_colors(&b, 4, 3).unwrap());
        assert_ne!(ta, Texture::from_colors(&a, 3, 4).unwrap());
        b[5] = Gray8::new(8);
        assert_ne!(ta, Texture::from_colors(&b, 4, 3).unwrap());
    }

    #[test]
    fn sizes_are_checked() {
        let d = [Gray8::new(0); 12];
        assert!(Texture::from_colors(&d, 4, 3).is_ok());
        assert_eq!(Texture::from_colors(&d, 4, 4).err(), Some(Error::BufferSize { expected: 16, actual: 12 }));
        assert_eq!(Texture::from_colors(&d, 0, 4).err(), Some(Error::InvalidDimensions));
        assert_eq!(Texture::from_colors(&d[..0], 5000, 1).err(), Some(Error::InvalidDimensions));
        assert_eq!(Texture::with_stride(&d, Typed::new(), 4, 3, 3).err(), Some(Error::InvalidDimensions));
        assert!(Texture::with_stride(&d, Typed::new(), 3, 2, 5).is_ok());
        assert_eq!(
            Texture::with_stride(&d, Typed::new(), 3, 3, 5).err(),
            Some(Error::BufferSize { expected: 13, actual: 12 })
        );
        let b = [0u8; 12];
        assert!(Texture::with_format(&b, Rgb888Bytes, 2, 2).is_ok());
        assert_eq!(
            Texture::with_format(&b, Rgb888Bytes, 2, 3).err(),
            Some(Error::BufferSize { expected: 18, actual: 12 })
        );
    }

    #[test]
    fn texels_by_row_and_stride() {
        let d = [10u8, 11, 12, 99, 20, 21, 22, 99];
        let t = Texture::with_stride(&d, Gray8Bytes, 3, 2, 4).unwrap();
        assert_eq!(t.texel(2, 1), Some(Rgba8888::opaque(22, 22, 22)));
        assert_eq!(t.texel(3, 0), None);
        assert_eq!(t.texel(0, 2), None);
        assert!(!t.is_pow2());
        let c = [Rgb888::new(1, 2, 3); 8];
        let t = Texture::from_colors(&c, 4, 2).unwrap();
        assert!(t.is_pow2() && !t.without_pow2_path().is_pow2());
    }
}
