//! [`SampleBuffers`]: the colour and depth samples of a multisampled or
//! supersampled frame (or band), one framebuffer per sample position.

use super::{DepthFormat, Framebuffer, PixelRect};
use crate::Error;

/// Most sample positions a [`SampleBuffers`] holds (a 4 x 4 supersampling
/// grid).
pub const MAX_SAMPLES: usize = 16;

/// `count` sample planes over the pixels of `rect`: plane `s` is an ordinary
/// [`Framebuffer`] holding sample `s` of every pixel, so each plane can be
/// drawn into by the ordinary rasterizer (supersampling) or all of them
/// together by the multisample rasterizer.
///
/// Colour and depth come from two caller slices, plane after plane
/// (plane-major): sample `s` of pixel `(x, y)` is element
/// `s * w * h + (y - y0) * w + (x - x0)`. Only the first `count * w * h`
/// elements are used, so one scratch buffer serves bands of any height up
/// to its size.
///
/// RAM: `count * w * h * (size_of::<C>() + size_of::<D>())` bytes, e.g.
/// 1.2 MB for four samples of a 320 x 240 Rgb565 frame with `u16` depth, or
/// 80 KB for a 16-row band of it.
#[derive(Debug)]
pub struct SampleBuffers<'a, C, D = u16> {
    planes: heapless::Vec<Framebuffer<'a, C, D>, MAX_SAMPLES>,
    rect: PixelRect,
}

/// Checks the sample count and the slice length; the plane size.
fn plane_len(rect: &PixelRect, count: usize, available: usize) -> Result<usize, Error> {
    if count == 0 || count > MAX_SAMPLES || rect.is_empty() {
        return Err(Error::InvalidDimensions);
    }
    let n = rect.width() as usize * rect.height() as usize;
    if available < n * count {
        return Err(Error::BufferSize { expected: n * count, actual: available });
    }
    Ok(n)
}

fn plane<'a, T: Copy>(data: &'a mut [T], rect: &PixelRect) -> Result<super::Surface<'a, T>, Error> {
    super::Surface::new(data, rect.width(), rect.height())?.with_origin(rect.x0(), rect.y0())
}

impl<'a, C: Copy, D: DepthFormat> SampleBuffers<'a, C, D> {
    /// `count` (1 to [`MAX_SAMPLES`]) colour and depth planes for `rect`.
    ///
    /// Errors: [`Error::InvalidDimensions`] for a sample count outside
    /// `1..=MAX_SAMPLES` or an empty rectangle, [`Error::BufferSize`] when
    /// a slice has fewer than `count * w * h` elements.
    pub fn new(color: &'a mut [C], depth: &'a mut [D], rect: PixelRect, count: usize) -> Result<Self, Error> {
        let n = plane_len(&rect, count, color.len().min(depth.len()))?;
        let mut planes = heapless::Vec::new();
        for (c, d) in color.chunks_exact_mut(n).zip(depth.chunks_exact_mut(n)).take(count) {
            let fb = Framebuffer::new(plane(c, &rect)?, plane(d, &rect)?)?;
            // At most MAX_SAMPLES planes (checked above).
            let _ = planes.push(fb);
        }
        Ok(Self { planes, rect })
    }

    /// Clears every colour sample to `color` and every depth sample to the
    /// far plane.
    pub fn clear(&mut self, color: C) {
        for p in &mut self.planes {
            p.clear(color);
        }
    }
}

impl<'a, C: Copy> SampleBuffers<'a, C, u16> {
    /// `count` colour planes with no depth (draw order decides visibility).
    /// Errors as [`new`](SampleBuffers::new).
    pub fn color_only(color: &'a mut [C], rect: PixelRect, count: usize) -> Result<Self, Error> {
        let n = plane_len(&rect, count, color.len())?;
        let mut planes = heapless::Vec::new();
        for c in color.chunks_exact_mut(n).take(count) {
            let _ = planes.push(Framebuffer::color_only(plane(c, &rect)?));
        }
        Ok(Self { planes, rect })
    }
}

impl<'a, C, D> SampleBuffers<'a, C, D> {
    /// The frame pixels the samples belong to.
    #[must_use]
    pub fn rect(&self) -> PixelRect {
        self.rect
    }

    /// Samples per pixel.
    #[must_use]
    pub fn count(&self) -> usize {
        self.planes.len()
    }

    /// The planes: `planes()[s]` holds sample `s` of every pixel.
    #[must_use]
    pub fn planes(&self) -> &[Framebuffer<'a, C, D>] {
        &self.planes
    }

    /// The planes, for drawing.
    pub fn planes_mut(&mut self) -> &mut [Framebuffer<'a, C, D>] {
        &mut self.planes
    }
}

impl<C: Copy, D> SampleBuffers<'_, C, D> {
    /// Colour sample `s` of pixel `(x, y)`, or `None` outside.
    #[must_use]
    pub fn sample(&self, s: usize, x: i32, y: i32) -> Option<C> {
        self.planes.get(s)?.color.get(x, y)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn planes_over_one_slice() {
        let rect = PixelRect::new(10, 20, 13, 22).unwrap();
        let (mut c, mut d) = ([0u8; 4 * 6 + 5], [0u16; 4 * 6]);
        {
            let mut s = SampleBuffers::new(&mut c, &mut d, rect, 4).unwrap();
            assert_eq!((s.count(), s.rect()), (4, rect));
            s.clear(1);
            assert!(s.planes_mut()[2].color.set(12, 21, 9));
            assert_eq!(s.sample(2, 12, 21), Some(9));
            assert_eq!(s.sample(1, 12, 21), Some(1));
            assert_eq!(s.sample(4, 12, 21), None);
            assert_eq!(s.planes()[3].depth().and_then(|z| z.get(10, 20)), Some(u16::MAX));
        }
        // Plane-major: sample 2 of the last pixel is element 2 * 6 + 5.
        assert_eq!(c[17], 9);
        assert_eq!(c[24..], [0; 5]); // beyond 4 planes: untouched
        let (mut c, mut d) = ([0u8; 23], [0u16; 24]);
        let short = SampleBuffers::new(&mut c, &mut d, rect, 4);
        assert_eq!(short.err(), Some(Error::BufferSize { expected: 24, actual: 23 }));
        assert_eq!(SampleBuffers::color_only(&mut [0u8; 200], rect, 17).err(), Some(Error::InvalidDimensions));
        assert_eq!(SampleBuffers::color_only(&mut [0u8; 200], rect, 0).err(), Some(Error::InvalidDimensions));
    }
}
