//! [`Surface`]: a 2D array of pixels (colours or depths) in caller memory.

use super::PixelRect;
use crate::{Error, MAX_TARGET_SIZE};

/// A `width x height` grid of `T` over a caller-supplied slice, placed at a
/// position in the frame.
///
/// Row `y` of the grid starts at `y * stride`. A surface usually covers the
/// whole frame from `(0, 0)`; a band or tile of a larger frame sets its
/// origin with [`with_origin`](Self::with_origin), and everything that writes
/// to it uses frame coordinates, so the same draw calls fill a whole frame or
/// one band of it.
///
/// Colour buffers ([`ColorBuffer`]) and depth buffers ([`DepthBuffer`]) are
/// both surfaces. Nothing here panics: wrong sizes are errors, accesses
/// outside the surface are ignored or return `None`.
#[derive(Debug)]
pub struct Surface<'a, T> {
    data: &'a mut [T],
    stride: usize,
    rect: PixelRect,
}

/// A colour buffer: a [`Surface`] of an embedded-graphics colour type such as
/// `Rgb565`, or fixel's [`Rgba8888`](crate::color::Rgba8888).
pub type ColorBuffer<'a, C> = Surface<'a, C>;

/// A depth buffer: a [`Surface`] of `u16` or `u32` depths (see
/// [`DepthFormat`](super::DepthFormat)).
pub type DepthBuffer<'a, D> = Surface<'a, D>;

/// `width * height` elements, saturated at `usize::MAX` where the product
/// overflows `usize` (16- and 32-bit targets): no slice is that long, so a
/// buffer length compared with it is refused.
#[inline]
#[must_use]
pub(crate) const fn element_count(width: u32, height: u32) -> usize {
    (width as usize).saturating_mul(height as usize)
}

impl<'a, T: Copy> Surface<'a, T> {
    /// A surface of exactly `width * height` elements.
    ///
    /// Errors: [`Error::InvalidDimensions`] for a zero size or one above
    /// [`MAX_TARGET_SIZE`], [`Error::BufferSize`] when the slice length is not
    /// `width * height`.
    pub fn new(data: &'a mut [T], width: u32, height: u32) -> Result<Self, Error> {
        let expected = element_count(width, height);
        if data.len() != expected {
            check_dims(width, height, width as usize)?;
            return Err(Error::BufferSize { expected, actual: data.len() });
        }
        Self::with_stride(data, width, height, width as usize)
    }

    /// A surface whose rows are `stride` elements apart (`stride >= width`);
    /// the slice needs at least `stride * (height - 1) + width` elements
    /// ([`Error::BufferSize`] otherwise, with `expected` `usize::MAX` when
    /// that count overflows `usize`).
    pub fn with_stride(data: &'a mut [T], width: u32, height: u32, stride: usize) -> Result<Self, Error> {
        check_dims(width, height, stride)?;
        // `height >= 1` (checked); a stride whose rows overflow `usize`
        // needs more elements than any slice holds.
        let expected =
            stride.checked_mul(height as usize - 1).and_then(|n| n.checked_add(width as usize)).unwrap_or(usize::MAX);
        if data.len() < expected {
            return Err(Error::BufferSize { expected, actual: data.len() });
        }
        Ok(Self { data, stride, rect: PixelRect::from_origin_size(0, 0, width, height)? })
    }

    /// Places the surface with its top-left pixel at frame position `(x, y)`,
    /// e.g. a band of rows `y..y + height` of a taller frame.
    pub fn with_origin(mut self, x: i32, y: i32) -> Result<Self, Error> {
        self.rect = PixelRect::from_origin_size(x, y, self.rect.width(), self.rect.height())?;
        Ok(self)
    }

    /// Width in pixels.
    #[must_use]
    pub fn width(&self) -> u32 {
        self.rect.width()
    }

    /// Height in pixels.
    #[must_use]
    pub fn height(&self) -> u32 {
        self.rect.height()
    }

    /// Elements between the starts of two rows.
    #[must_use]
    pub fn stride(&self) -> usize {
        self.stride
    }

    /// The frame pixels this surface covers.
    #[must_use]
    pub fn rect(&self) -> PixelRect {
        self.rect
    }

    /// Sets every pixel to `value`.
    pub fn clear(&mut self, value: T) {
        self.fill_runs(|run| fill_blocks(run, value));
    }

    /// Calls `fill` on the surface's pixels: one run where the rows lie
    /// back to back, else each row.
    #[inline]
    pub(crate) fn fill_runs(&mut self, mut fill: impl FnMut(&mut [T])) {
        let w = self.width() as usize;
        if self.stride == w {
            // Rows back to back: one run over the whole surface.
            let n = w * self.height() as usize;
            if let Some(all) = self.data.get_mut(..n) {
                fill(all);
            }
            return;
        }
        for y in 0..self.height() as usize {
            let start = y * self.stride;
            if let Some(row) = self.data.get_mut(start..start + w) {
                fill(row);
            }
        }
    }

    /// Sets the pixels of `rect` (frame coordinates, clipped to the surface).
    pub fn fill_rect(&mut self, rect: &PixelRect, value: T) {
        let r = rect.intersect(&self.rect);
        let a = (r.x0() - self.rect.x0()) as usize;
        let b = (r.x1() - self.rect.x0()) as usize;
        for y in r.y0()..r.y1() {
            if let Some(row) = self.row_span_mut(y, a, b) {
                row.fill(value);
            }
        }
    }

    /// The pixel at frame position `(x, y)`, or `None` outside the surface.
    #[must_use]
    pub fn get(&self, x: i32, y: i32) -> Option<T> {
        self.index(x, y).map(|i| self.data[i])
    }

    /// Writes the pixel at frame position `(x, y)`; returns `false` (and
    /// writes nothing) outside the surface.
    pub fn set(&mut self, x: i32, y: i32, value: T) -> bool {
        match self.index(x, y) {
            Some(i) => {
                self.data[i] = value;
                true
            }
            None => false,
        }
    }

    /// The pixel at frame position `(x, y)` for writing, or `None` outside.
    pub fn get_mut(&mut self, x: i32, y: i32) -> Option<&mut T> {
        self.index(x, y).map(|i| &mut self.data[i])
    }

    /// Row `y` (frame coordinates), `width` elements, or `None` outside.
    #[must_use]
    pub fn row(&self, y: i32) -> Option<&[T]> {
        let start = self.row_start(y)?;
        self.data.get(start..start + self.width() as usize)
    }

    /// Row `y` (frame coordinates) for writing, or `None` outside.
    pub fn row_mut(&mut self, y: i32) -> Option<&mut [T]> {
        let start = self.row_start(y)?;
        let w = self.width() as usize;
        self.data.get_mut(start..start + w)
    }

    /// Elements `a..b` of row `y` (counted from the row's first element)
    /// for writing, or `None` outside the row: `row_mut(y)?.get_mut(a..b)`
    /// with one range check on the whole slice instead of two (a span
    /// start's bounds checks, for every attachment).
    #[inline]
    pub(crate) fn row_span_mut(&mut self, y: i32, a: usize, b: usize) -> Option<&mut [T]> {
        let start = self.row_start(y)?;
        if a > b || b > self.width() as usize {
            return None;
        }
        // start + a <= start + b <= stride (height - 1) + width <= len: no
        // overflow.
        self.data.get_mut(start + a..start + b)
    }

    /// `len` elements from column `a` of row `y` (counted from the row's
    /// first element) for writing, with only the slice's bounds checked:
    /// for `y` inside the surface and `a + len <= width` the same run as
    /// [`row_span_mut`](Self::row_span_mut) of `a..a + len`; otherwise
    /// `None` or some other run of the slice, never out of bounds. For span
    /// loops whose spans lie inside the surface by construction: a span
    /// start's range checks were six compares per attachment.
    #[inline(always)]
    pub(crate) fn run_mut(&mut self, y: i32, a: usize, len: usize) -> Option<&mut [T]> {
        let row = y.wrapping_sub(self.rect.y0()) as u32 as usize;
        let start = row.wrapping_mul(self.stride).wrapping_add(a);
        self.data.get_mut(start..)?.get_mut(..len)
    }

    /// The underlying slice.
    #[must_use]
    pub fn as_slice(&self) -> &[T] {
        self.data
    }

    /// The underlying slice, mutably.
    pub fn as_mut_slice(&mut self) -> &mut [T] {
        self.data
    }

    /// Gives the slice back.
    #[must_use]
    pub fn into_inner(self) -> &'a mut [T] {
        self.data
    }

    fn row_start(&self, y: i32) -> Option<usize> {
        if y < self.rect.y0() || y >= self.rect.y1() {
            return None;
        }
        Some((y - self.rect.y0()) as usize * self.stride)
    }

    fn index(&self, x: i32, y: i32) -> Option<usize> {
        if !self.rect.contains(x, y) {
            return None;
        }
        Some((y - self.rect.y0()) as usize * self.stride + (x - self.rect.x0()) as usize)
    }
}

/// `run.fill(value)`, written 16 elements at a time: for 16-bit pixels on
/// a core with unaligned word stores (thumbv7em), LLVM merges each pair of
/// a block into one 32-bit store, where `fill` stored every pixel alone
/// (the M4's whole-frame Rgb565 clear: 61.5 K instructions with `fill`,
/// 16.3 K in pairs, 10.2 K in blocks of 16).
#[inline(always)]
fn fill_blocks<T: Copy>(run: &mut [T], value: T) {
    let mut blocks = run.chunks_exact_mut(16);
    for b in &mut blocks {
        b.iter_mut().for_each(|p| *p = value);
    }
    for p in blocks.into_remainder() {
        *p = value;
    }
}

fn check_dims(width: u32, height: u32, stride: usize) -> Result<(), Error> {
    if width == 0 || height == 0 || width > MAX_TARGET_SIZE || height > MAX_TARGET_SIZE || stride < width as usize {
        return Err(Error::InvalidDimensions);
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn row_spans_are_the_rows_sub_slices() {
        // With a stride beyond the width and an origin, every row inside and
        // around the surface and every pair of offsets up to past the width
        // (including a > b and usize::MAX): the same memory, or None.
        let mut d: [u16; 23] = core::array::from_fn(|i| i as u16);
        let mut s = Surface::with_stride(&mut d, 5, 4, 6).unwrap().with_origin(3, -2).unwrap();
        let offsets = [0, 1, 2, 4, 5, 6, 7, usize::MAX - 1, usize::MAX];
        for y in -5..5 {
            for a in offsets {
                for b in offsets {
                    let expected = s.row_mut(y).and_then(|r| r.get_mut(a..b)).map(|r| (r.as_ptr() as usize, r.len()));
                    let got = s.row_span_mut(y, a, b).map(|r| (r.as_ptr() as usize, r.len()));
                    assert_eq!(got, expected, "y = {y}, a = {a}, b = {b}");
                }
            }
        }
    }

    #[test]
    fn runs_are_the_row_spans_inside_and_in_bounds_outside() {
        // Inside the surface `run_mut(y, a, len)` is `row_span_mut(y, a, a +
        // len)`; for any other row or offsets (past the width, around
        // usize::MAX, rows above and below) it never panics, and what it
        // returns lies inside the slice.
        let mut d: [u16; 23] = core::array::from_fn(|i| i as u16);
        let (base, end) = (d.as_ptr() as usize, d.as_ptr() as usize + 2 * d.len());
        let mut s = Surface::with_stride(&mut d, 5, 4, 6).unwrap().with_origin(3, -2).unwrap();
        let offsets = [0, 1, 2, 4, 5, 6, 7, 20, usize::MAX - 1, usize::MAX];
        for y in [i32::MIN, -1000, -5, -4, -3, -2, -1, 0, 1, 2, 3, 1000, i32::MAX] {
            for a in offsets {
                for len in offsets {
                    let got = s.run_mut(y, a, len).map(|r| (r.as_ptr() as usize, r.len()));
                    let inside = (-2..2).contains(&y) && a.checked_add(len).is_some_and(|b| b <= 5);
                    if inside {
                        let expected = s.row_span_mut(y, a, a + len).map(|r| (r.as_ptr() as usize, r.len()));
                        assert_eq!(got, expected, "y = {y}, a = {a}, len = {len}");
                    } else if let Some((p, n)) = got {
                        assert!(p >= base && p + 2 * n <= end, "y = {y}, a = {a}, len = {len}");
                    }
                }
            }
        }
    }

    #[test]
    fn sizes_are_checked() {
        let mut d = [0u8; 12];
        assert!(Surface::new(&mut d, 4, 3).is_ok());
        assert_eq!(Surface::new(&mut d, 4, 4).err(), Some(Error::BufferSize { expected: 16, actual: 12 }));
        assert_eq!(Surface::new(&mut d, 0, 4).err(), Some(Error::InvalidDimensions));
        assert_eq!(Surface::new(&mut d[..0], 5000, 1).err(), Some(Error::InvalidDimensions));
        assert_eq!(Surface::with_stride(&mut d, 4, 3, 3).err(), Some(Error::InvalidDimensions));
        assert!(Surface::with_stride(&mut d, 3, 2, 5).is_ok());
        assert_eq!(Surface::with_stride(&mut d, 3, 3, 5).err(), Some(Error::BufferSize { expected: 13, actual: 12 }));
    }

    #[test]
    fn access_in_frame_coordinates() {
        let mut d = [0u8; 12];
        let mut s = Surface::with_stride(&mut d, 3, 2, 5).unwrap().with_origin(10, 20).unwrap();
        assert!(s.set(12, 21, 7));
        assert!(!s.set(13, 21, 7));
        assert!(!s.set(9, 20, 7));
        assert_eq!(s.get(12, 21), Some(7));
        assert_eq!(s.get(0, 0), None);
        s.clear(1);
        s.fill_rect(&PixelRect::new(11, 0, 100, 21).unwrap(), 2);
        assert_eq!(s.row(20), Some(&[1, 2, 2][..]));
        assert_eq!(s.row(21), Some(&[1, 1, 1][..]));
        assert_eq!(s.row(22), None);
        assert_eq!(d, [1, 2, 2, 0, 0, 1, 1, 1, 0, 0, 0, 0]);
    }

    /// `clear` (blocks of 16) and the depth clear's `fill_runs`, with
    /// `DepthFormat::fill` (the host's `fill`) and with the bare-metal
    /// targets' `fill_words`, set every pixel of contiguous and strided
    /// surfaces of widths around the block size, and nothing between rows.
    #[test]
    fn clears_set_every_pixel_and_nothing_else() {
        use crate::target::DepthFormat;
        for w in 1..40u32 {
            for (h, pad) in [(1u32, 0usize), (3, 0), (3, 1), (2, 17)] {
                let stride = w as usize + pad;
                let n = stride * (h as usize - 1) + w as usize;
                let expect = |v: u16| {
                    let mut e = [7u16; 200];
                    for y in 0..h as usize {
                        e[y * stride..y * stride + w as usize].fill(v);
                    }
                    e
                };
                let mut d = [7u16; 200];
                Surface::with_stride(&mut d[..n], w, h, stride).unwrap().clear(0x2104);
                assert_eq!(d, expect(0x2104), "width {w}, height {h}, stride {stride}");
                let mut d = [7u16; 200];
                Surface::with_stride(&mut d[..n], w, h, stride).unwrap().fill_runs(|r| u16::fill(r, u16::FAR));
                assert_eq!(d, expect(u16::FAR), "depth: width {w}, height {h}, stride {stride}");
                let mut d = [7u16; 200];
                let words = |r: &mut [u16]| crate::target::word_fill::fill_words(r, u16::FAR);
                Surface::with_stride(&mut d[..n], w, h, stride).unwrap().fill_runs(words);
                assert_eq!(d, expect(u16::FAR), "words: width {w}, height {h}, stride {stride}");
            }
        }
    }
}
