//! [`Bands`]: a frame cut into horizontal bands, and band framebuffers over
//! one small caller buffer.

use crate::target::{ColorBuffer, DepthBuffer, DepthFormat, Framebuffer, PixelRect};
use crate::Error;

/// The bands of a frame: rectangles of the full frame width and `height`
/// rows, top to bottom; the last one may be shorter.
///
/// ```
/// use fixel::band::Bands;
/// use fixel::target::PixelRect;
///
/// let bands = Bands::new(PixelRect::new(0, 0, 160, 120).unwrap(), 50).unwrap();
/// let rows: Vec<(i32, i32)> = bands.map(|b| (b.y0(), b.y1())).collect();
/// assert_eq!(rows, [(0, 50), (50, 100), (100, 120)]);
/// ```
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Bands {
    frame: PixelRect,
    height: u32,
    next: i32,
}

impl Bands {
    /// The bands of `frame`, `height` rows each; [`Error::InvalidDimensions`]
    /// for a zero height or an empty frame.
    pub fn new(frame: PixelRect, height: u32) -> Result<Self, Error> {
        if height == 0 || frame.is_empty() {
            return Err(Error::InvalidDimensions);
        }
        Ok(Self { frame, height: height.min(frame.height()), next: frame.y0() })
    }

    /// Rows per band (at most the frame height).
    #[must_use]
    pub fn height(&self) -> u32 {
        self.height
    }

    /// How many bands the frame has.
    #[must_use]
    pub fn band_count(&self) -> u32 {
        self.frame.height().div_ceil(self.height)
    }
}

impl Iterator for Bands {
    type Item = PixelRect;

    fn next(&mut self) -> Option<PixelRect> {
        if self.next >= self.frame.y1() {
            return None;
        }
        let y1 = self.frame.y1().min(self.next + self.height as i32);
        let band = PixelRect::new(self.frame.x0(), self.next, self.frame.x1(), y1).ok()?;
        self.next = y1;
        Some(band)
    }
}

/// A framebuffer for the pixels of `band` (frame coordinates) over the
/// starts of `color` and `depth`, which need at least `band` width x height
/// elements each ([`Error::BufferSize`] otherwise).
///
/// RAM per band: `width x height x (size_of::<C>() + size_of::<D>())`, e.g.
/// 1280 bytes per row of a 320-pixel-wide Rgb565 frame with `u16` depth.
pub fn band_framebuffer<'a, C: Copy, D: DepthFormat>(
    color: &'a mut [C],
    depth: &'a mut [D],
    band: PixelRect,
) -> Result<Framebuffer<'a, C, D>, Error> {
    let (w, h) = (band.width(), band.height());
    let n = w as usize * h as usize;
    let available = color.len().min(depth.len());
    let (Some(color), Some(depth)) = (color.get_mut(..n), depth.get_mut(..n)) else {
        return Err(Error::BufferSize { expected: n, actual: available });
    };
    let color = ColorBuffer::new(color, w, h)?.with_origin(band.x0(), band.y0())?;
    let depth = DepthBuffer::new(depth, w, h)?.with_origin(band.x0(), band.y0())?;
    Framebuffer::new(color, depth)
}
