//! embedded-graphics drawing into a colour buffer: text, shapes and images
//! over (or under) a 3D frame.

use super::{ColorBuffer, PixelRect};
use core::convert::Infallible;
use embedded_graphics_core::draw_target::DrawTarget;
use embedded_graphics_core::geometry::Dimensions;
use embedded_graphics_core::pixelcolor::PixelColor;
use embedded_graphics_core::primitives::Rectangle;
use embedded_graphics_core::Pixel;

/// The buffer's frame rectangle: `(0, 0)` and its size for a whole frame,
/// the band's rows for a band.
///
/// (This is [`Dimensions`] rather than `OriginDimensions`, whose blanket
/// implementation would put every band at the origin.)
impl<C: PixelColor> Dimensions for ColorBuffer<'_, C> {
    fn bounding_box(&self) -> Rectangle {
        self.rect().to_rectangle()
    }
}

/// embedded-graphics draws into the buffer in frame coordinates; pixels
/// outside it are discarded without an error, so a HUD drawn into each band
/// of a frame ends up whole. Solid and contiguous fills write row slices.
///
/// ```
/// use embedded_graphics::mono_font::{ascii::FONT_6X10, MonoTextStyle};
/// use embedded_graphics::prelude::*;
/// use embedded_graphics::text::Text;
/// use fixel::prelude::*;
///
/// let mut pixels = [Rgb565::BLACK; 64 * 16];
/// let mut buffer = ColorBuffer::new(&mut pixels, 64, 16).unwrap();
/// Text::new("fps 60", Point::new(1, 10), MonoTextStyle::new(&FONT_6X10, Rgb565::WHITE))
///     .draw(&mut buffer)
///     .unwrap();
/// assert!(buffer.as_slice().contains(&Rgb565::WHITE));
/// ```
impl<C: PixelColor> DrawTarget for ColorBuffer<'_, C> {
    type Color = C;
    type Error = Infallible;

    fn draw_iter<I>(&mut self, pixels: I) -> Result<(), Infallible>
    where
        I: IntoIterator<Item = Pixel<C>>,
    {
        for Pixel(p, c) in pixels {
            self.set(p.x, p.y, c);
        }
        Ok(())
    }

    fn fill_contiguous<I>(&mut self, area: &Rectangle, colors: I) -> Result<(), Infallible>
    where
        I: IntoIterator<Item = C>,
    {
        let clip = visible_part(self.rect(), area);
        if clip.is_empty() {
            return Ok(());
        }
        // Colours run row by row over all of `area`; skip the parts outside.
        // (Offsets in i64: `area` may start far outside the i32 range of
        // the buffer; an area whose colour count overflows usize is skipped.)
        let width = area.size.width as usize;
        let offset = |a: i32, b: i32| usize::try_from(a as i64 - b as i64).ok();
        let (Some(skip_left), Some(rows_above)) =
            (offset(clip.x0(), area.top_left.x), offset(clip.y0(), area.top_left.y))
        else {
            return Ok(());
        };
        let keep = clip.width() as usize;
        let mut colors = colors.into_iter();
        if rows_above > 0 {
            let Some(skip) = rows_above.checked_mul(width) else { return Ok(()) };
            if colors.nth(skip - 1).is_none() {
                return Ok(());
            }
        }
        let x0 = (clip.x0() - self.rect().x0()) as usize;
        for y in clip.y0()..clip.y1() {
            let mut row = colors.by_ref().take(width).skip(skip_left);
            if let Some(dst) = self.row_mut(y).and_then(|r| r.get_mut(x0..x0 + keep)) {
                for (d, c) in dst.iter_mut().zip(row.by_ref()) {
                    *d = c;
                }
            }
            row.for_each(drop);
        }
        Ok(())
    }

    fn fill_solid(&mut self, area: &Rectangle, color: C) -> Result<(), Infallible> {
        self.fill_rect(&visible_part(self.rect(), area), color);
        Ok(())
    }

    fn clear(&mut self, color: C) -> Result<(), Infallible> {
        ColorBuffer::clear(self, color);
        Ok(())
    }
}

/// The part of `area` inside `rect`, possibly empty. Computed in `i64`:
/// embedded-graphics' own `intersection` panics for rectangles reaching
/// past `i32::MAX`.
fn visible_part(rect: PixelRect, area: &Rectangle) -> PixelRect {
    let (ax, ay) = (area.top_left.x as i64, area.top_left.y as i64);
    let x0 = ax.max(rect.x0() as i64);
    let y0 = ay.max(rect.y0() as i64);
    let x1 = (ax + area.size.width as i64).min(rect.x1() as i64).max(x0);
    let y1 = (ay + area.size.height as i64).min(rect.y1() as i64).max(y0);
    // Inside `rect` (or empty at its edge), so within PixelRect's range.
    let empty = PixelRect::new(rect.x0(), rect.y0(), rect.x0(), rect.y0()).unwrap_or_default();
    if x0 >= x1 || y0 >= y1 {
        return empty;
    }
    PixelRect::new(x0 as i32, y0 as i32, x1 as i32, y1 as i32).unwrap_or(empty)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::color::Rgb565;
    use embedded_graphics_core::geometry::{Point, Size};
    use embedded_graphics_core::pixelcolor::RgbColor;

    fn numbers(n: u16) -> impl Iterator<Item = Rgb565> {
        (0..n).map(|k| Rgb565::new((k % 32) as u8, (k / 32) as u8, 0))
    }

    #[test]
    fn contiguous_fills_are_clipped_like_pixel_by_pixel_drawing() {
        for (x, y, w, h) in [(-3, -2, 9, 7), (2, 1, 3, 2), (5, 6, 4, 4), (-10, 0, 3, 3), (0, 9, 2, 2)] {
            let area = Rectangle::new(Point::new(x, y), Size::new(w, h));
            let mut a = [Rgb565::BLACK; 48];
            let mut b = [Rgb565::BLACK; 48];
            let mut fa = ColorBuffer::new(&mut a, 8, 6).unwrap().with_origin(0, 3).unwrap();
            fa.fill_contiguous(&area, numbers((w * h) as u16)).unwrap();
            let mut fb = ColorBuffer::new(&mut b, 8, 6).unwrap().with_origin(0, 3).unwrap();
            let points = (0..h as i32).flat_map(|j| (0..w as i32).map(move |i| Point::new(x + i, y + j)));
            fb.draw_iter(points.zip(numbers((w * h) as u16)).map(|(p, c)| Pixel(p, c))).unwrap();
            assert_eq!(a, b, "{area:?}");
        }
    }

    #[test]
    fn solid_fill_and_bounds() {
        let mut d = [Rgb565::BLACK; 12];
        let mut s = ColorBuffer::new(&mut d, 4, 3).unwrap().with_origin(10, 20).unwrap();
        assert_eq!(s.bounding_box(), Rectangle::new(Point::new(10, 20), Size::new(4, 3)));
        s.fill_solid(&Rectangle::new(Point::new(12, 0), Size::new(100, 21)), Rgb565::RED).unwrap();
        s.fill_solid(&Rectangle::new(Point::new(i32::MIN, i32::MIN), Size::new(u32::MAX, u32::MAX)), Rgb565::RED)
            .unwrap();
        assert!(d.iter().all(|&p| p == Rgb565::RED));
    }
}
