//! [`DoubleBuffer`]: two colour buffers taking turns (lecture 4's display stage).

use super::{ColorBuffer, DepthFormat, Framebuffer, PixelRect};
use crate::band::{band_framebuffer, Bands};
use crate::Error;

/// Double buffering (lecture 4, "display format: double buffer vs. single
/// buffer"): two colour buffers in caller memory, one drawn into (the
/// *back* buffer) while the other (the *front* buffer) is presented, so the
/// display never shows a half-drawn frame.
///
/// The handoff is explicit and checked by the borrow checker:
///
/// 1. [`DoubleBuffer::split`] lends the back buffer for drawing, as a
///    [`ColorBuffer`] covering a frame (or one band of it), together with
///    the front buffer as a read-only [`FrontBuffer`] — the finished
///    frame, to send to the display meanwhile (for example a DMA transfer
///    started before drawing and waited for after);
/// 2. [`DoubleBuffer::swap`] makes the finished back buffer the front one;
///    the old front buffer becomes the next back buffer (its contents are
///    the frame before: clear or redraw it).
///
/// [`DoubleBuffer::render_bands`] does the same band by band for small
/// RAM: two band buffers, each band presented while the next is drawn.
/// Presenting goes through embedded-graphics
/// ([`FrontBuffer::present`], which is `ColorBuffer::present`).
///
/// ```
/// use fixel::prelude::*;
/// use fixel::target::DoubleBuffer;
///
/// let frame = PixelRect::new(0, 0, 8, 4).unwrap();
/// let (mut a, mut b) = ([Rgb565::BLACK; 32], [Rgb565::BLACK; 32]);
/// let mut chain = DoubleBuffer::new(&mut a, &mut b);
/// for k in 0..3u8 {
///     let (mut back, front) = chain.split(frame).unwrap();
///     // Frame k - 1 is on show while frame k is drawn.
///     assert_eq!(front.map(|f| f.as_slice()[0].r()), k.checked_sub(1));
///     back.clear(Rgb565::new(k, 0, 0));
///     chain.swap();
/// }
/// ```
#[derive(Debug)]
pub struct DoubleBuffer<'a, C> {
    buffers: [&'a mut [C]; 2],
    /// Which of `buffers` is drawn into.
    back: usize,
    /// The rectangle last lent as the back buffer.
    back_rect: Option<PixelRect>,
    /// What the front buffer holds (`None` before the first swap).
    front_rect: Option<PixelRect>,
}

/// The presented buffer of a [`DoubleBuffer`]: the pixels of the frame or
/// band last swapped to the front, readable but not drawable.
#[derive(Debug)]
pub struct FrontBuffer<'b, C> {
    pixels: &'b [C],
    rect: PixelRect,
}

impl<'b, C: Copy> FrontBuffer<'b, C> {
    /// The frame pixels it holds.
    #[must_use]
    pub fn rect(&self) -> PixelRect {
        self.rect
    }

    /// The pixels, row by row (`rect` width per row).
    #[must_use]
    pub fn as_slice(&self) -> &'b [C] {
        self.pixels
    }

    /// Row `y` (frame coordinates), or `None` outside.
    #[must_use]
    pub fn row(&self, y: i32) -> Option<&'b [C]> {
        if y < self.rect.y0() || y >= self.rect.y1() {
            return None;
        }
        let w = self.rect.width() as usize;
        let start = (y - self.rect.y0()) as usize * w;
        self.pixels.get(start..start + w)
    }
}

#[cfg(feature = "embedded-graphics")]
impl<C: Copy> FrontBuffer<'_, C> {
    /// Sends the pixels to `display` at their frame position, as
    /// [`ColorBuffer::present`] does (one `fill_contiguous`, colours
    /// converted with [`FromColor`](crate::color::FromColor)).
    pub fn present<T>(&self, display: &mut T) -> Result<(), T::Error>
    where
        T: embedded_graphics_core::draw_target::DrawTarget,
        T::Color: crate::color::FromColor<C>,
    {
        let pixels = (self.rect.y0()..self.rect.y1()).flat_map(|y| self.row(y).unwrap_or(&[]).iter().copied());
        display.fill_contiguous(&self.rect.to_rectangle(), pixels.map(crate::color::FromColor::from_color))
    }
}

impl<'a, C: Copy> DoubleBuffer<'a, C> {
    /// Two buffers; `a` is the first back buffer. Each must hold the
    /// pixels of every rectangle it is lent for (checked then).
    pub fn new(a: &'a mut [C], b: &'a mut [C]) -> Self {
        Self { buffers: [a, b], back: 0, back_rect: None, front_rect: None }
    }

    /// The back buffer as a colour buffer covering `rect` (a frame, or a
    /// band of one), and the front buffer (`None` before the first
    /// [`swap`](Self::swap)). [`Error::BufferSize`] when the back buffer
    /// is smaller than `rect`, [`Error::InvalidDimensions`] when `rect` is
    /// empty.
    pub fn split(&mut self, rect: PixelRect) -> Result<(ColorBuffer<'_, C>, Option<FrontBuffer<'_, C>>), Error> {
        let (back, front) = self.slices(rect)?;
        Ok((ColorBuffer::new(back, rect.width(), rect.height())?.with_origin(rect.x0(), rect.y0())?, front))
    }

    /// The back slice (exactly `rect`'s pixels) and the front buffer.
    fn slices(&mut self, rect: PixelRect) -> Result<(&mut [C], Option<FrontBuffer<'_, C>>), Error> {
        let n = rect.width() as usize * rect.height() as usize;
        if n == 0 {
            return Err(Error::InvalidDimensions);
        }
        let [a, b] = &mut self.buffers;
        let (back, front) = if self.back == 0 { (a, b) } else { (b, a) };
        let available = back.len();
        let back = back.get_mut(..n).ok_or(Error::BufferSize { expected: n, actual: available })?;
        self.back_rect = Some(rect);
        let front = self.front_rect.and_then(|r| {
            let m = r.width() as usize * r.height() as usize;
            Some(FrontBuffer { pixels: front.get(..m)?, rect: r })
        });
        Ok((back, front))
    }

    /// The front buffer: the frame or band last swapped (`None` before the
    /// first swap).
    #[must_use]
    pub fn front(&self) -> Option<FrontBuffer<'_, C>> {
        let r = self.front_rect?;
        let m = r.width() as usize * r.height() as usize;
        Some(FrontBuffer { pixels: self.buffers[1 - self.back].get(..m)?, rect: r })
    }

    /// Hands the back buffer over: what was last lent by
    /// [`split`](Self::split) becomes the front buffer, and the old front
    /// buffer becomes the back buffer.
    pub fn swap(&mut self) {
        self.front_rect = self.back_rect.take();
        self.back = 1 - self.back;
    }

    /// Renders `frame` in bands of `band_height` rows through the two
    /// buffers (each needs `frame width x band_height` pixels; `depth` as
    /// many): for each band, top to bottom, the band before is handed to
    /// `present`, then this band is cleared (colour to `clear`, depth to
    /// the far plane) and given to `draw` — e.g. one
    /// [`DisplayList::rasterize`](crate::band::DisplayList::rasterize) call.
    /// The last band is presented at the end. Returns the number of bands.
    ///
    /// A presenter that only starts a transfer (DMA) must wait for the
    /// previous one before starting the next, and for its last one before
    /// this returns: a band's buffer is drawn again two bands later, after
    /// the next `present` call. A synchronous presenter — an
    /// embedded-graphics `DrawTarget` — needs nothing.
    ///
    /// Errors: [`Error::InvalidDimensions`] for a zero band height, the
    /// buffer size errors, and whatever `draw` and `present` return.
    pub fn render_bands<D, E>(
        &mut self,
        frame: PixelRect,
        band_height: u32,
        depth: &mut [D],
        clear: C,
        mut draw: impl FnMut(&mut Framebuffer<'_, C, D>) -> Result<(), E>,
        mut present: impl FnMut(&FrontBuffer<'_, C>) -> Result<(), E>,
    ) -> Result<u32, E>
    where
        D: DepthFormat,
        E: From<Error>,
    {
        self.front_rect = None;
        let bands = Bands::new(frame, band_height)?;
        let count = bands.band_count();
        for band in bands {
            let (back, front) = self.slices(band)?;
            if let Some(f) = front {
                present(&f)?;
            }
            let mut fb = band_framebuffer(back, &mut *depth, band)?;
            fb.clear(clear);
            draw(&mut fb)?;
            self.swap();
        }
        if let Some(f) = self.front() {
            present(&f)?;
        }
        Ok(count)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::vec::Vec;

    #[test]
    fn buffers_alternate_and_sizes_are_checked() {
        let (mut a, mut b) = ([0u8; 6], [0u8; 4]);
        let mut db = DoubleBuffer::new(&mut a, &mut b);
        let r = PixelRect::new(0, 0, 3, 2).unwrap();
        assert!(db.front().is_none());
        {
            let (mut back, front) = db.split(r).unwrap();
            assert!(front.is_none());
            back.clear(1);
        }
        db.swap();
        assert_eq!(db.front().unwrap().as_slice(), &[1; 6]);
        // The second buffer is too small for 3 x 2.
        assert_eq!(db.split(r).err(), Some(Error::BufferSize { expected: 6, actual: 4 }));
        let small = PixelRect::new(0, 5, 2, 7).unwrap();
        {
            let (mut back, front) = db.split(small).unwrap();
            assert_eq!(front.unwrap().row(1), Some(&[1u8, 1, 1][..]));
            assert_eq!(back.rect(), small);
            back.clear(2);
        }
        db.swap();
        let f = db.front().unwrap();
        assert_eq!((f.rect(), f.row(6), f.row(7)), (small, Some(&[2u8, 2][..]), None));
        let (back, _) = db.split(small).unwrap();
        assert_eq!(back.as_slice(), &[1; 4]); // the stale frame before
    }

    #[test]
    fn bands_are_presented_in_order_one_behind() {
        let frame = PixelRect::new(0, 0, 4, 10).unwrap();
        let (mut a, mut b, mut depth) = ([0u8; 16], [0u8; 16], [0u16; 16]);
        let mut db = DoubleBuffer::new(&mut a, &mut b);
        let mut log = Vec::new();
        let drawn = core::cell::Cell::new(0u8);
        let n = db
            .render_bands(
                frame,
                4,
                &mut depth,
                0,
                |fb| {
                    drawn.set(drawn.get() + 1);
                    fb.color.clear(drawn.get());
                    Ok::<(), Error>(())
                },
                |front| {
                    log.push((front.rect().y0(), front.rect().y1(), front.as_slice()[0], drawn.get()));
                    Ok(())
                },
            )
            .unwrap();
        assert_eq!(n, 3);
        // Band k is presented just before band k + 1 is drawn (`drawn`
        // counts the bands drawn so far), the last one at the end.
        assert_eq!(log, [(0, 4, 1, 1), (4, 8, 2, 2), (8, 10, 3, 3)]);
    }
}
