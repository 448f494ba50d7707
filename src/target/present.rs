//! Presenting a finished colour buffer, or a band of a frame, to any
//! embedded-graphics display.

use super::ColorBuffer;
use crate::color::FromColor;
use embedded_graphics_core::draw_target::DrawTarget;

impl<C: Copy> ColorBuffer<'_, C> {
    /// Sends every pixel to `display` at the buffer's frame position (a band
    /// goes to its rows), converting each with [`FromColor`] (rounding to
    /// nearest; the identity when the display stores `C`).
    ///
    /// One `fill_contiguous` call over the buffer's rectangle, which display
    /// drivers turn into one address window and one pixel stream.
    ///
    /// ```
    /// use embedded_graphics::mock_display::MockDisplay;
    /// use fixel::prelude::*;
    ///
    /// let mut pixels = [Rgb888::new(255, 0, 0); 4 * 2];
    /// let band = ColorBuffer::new(&mut pixels, 4, 2).unwrap().with_origin(0, 3).unwrap();
    /// let mut display = MockDisplay::<Rgb565>::new();
    /// band.present(&mut display).unwrap();
    /// display.assert_pattern(&["    ", "    ", "    ", "RRRR", "RRRR"]);
    /// ```
    pub fn present<T>(&self, display: &mut T) -> Result<(), T::Error>
    where
        T: DrawTarget,
        T::Color: FromColor<C>,
    {
        self.present_with(display, T::Color::from_color)
    }

    /// Like [`present`](Self::present) with a caller-chosen conversion, for
    /// display colour types fixel does not convert to (e.g. `BinaryColor`).
    pub fn present_with<T, F>(&self, display: &mut T, convert: F) -> Result<(), T::Error>
    where
        T: DrawTarget,
        F: FnMut(C) -> T::Color,
    {
        let r = self.rect();
        let pixels = (r.y0()..r.y1()).flat_map(|y| self.row(y).unwrap_or(&[]).iter().copied()).map(convert);
        display.fill_contiguous(&r.to_rectangle(), pixels)
    }
}
