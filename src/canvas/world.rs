//! Drawing in world coordinates (lecture 1): `SetWindow` maps a world window
//! onto the buffer by `X_v = A X_w + B`, `Y_v = C Y_w + D`, and lines are
//! clipped to the window before they are drawn.

use crate::math::fixed_point::saturate_i32;
use crate::math::{fx_int, Fx, Normalisation, Vec2, Window};
use crate::target::{PixelRect, Surface};
use crate::Error;

/// Clips the segment `p -> q` to `window` (Cohen–Sutherland: outcodes per
/// endpoint, then cut at one boundary at a time); `None` when no part is
/// inside. Cuts are computed in 64-bit and rounded once.
#[must_use]
pub fn clip_line(window: &Window, mut p: Vec2, mut q: Vec2) -> Option<(Vec2, Vec2)> {
    let (x0, x1) = (window.min.x.min(window.max.x), window.min.x.max(window.max.x));
    let (y0, y1) = (window.min.y.min(window.max.y), window.min.y.max(window.max.y));
    let code = |v: Vec2| -> u8 {
        (v.x < x0) as u8 | ((v.x > x1) as u8) << 1 | ((v.y < y0) as u8) << 2 | ((v.y > y1) as u8) << 3
    };
    // Each pass moves one endpoint onto a boundary; four passes suffice.
    for _ in 0..8 {
        let (cp, cq) = (code(p), code(q));
        if cp | cq == 0 {
            return Some((p, q));
        }
        if cp & cq != 0 {
            return None;
        }
        let (c, out_is_p) = if cp != 0 { (cp, true) } else { (cq, false) };
        let (a, b) = if out_is_p { (q, p) } else { (p, q) };
        // Point on the line a -> b at a boundary coordinate.
        let at = |num: i64, den: i64, from: Fx, to: Fx| -> Fx {
            let d = to.to_bits() as i64 - from.to_bits() as i64;
            Fx::from_bits(saturate_i32(from.to_bits() as i64 + ((d as i128 * num as i128) / den as i128) as i64))
        };
        let cut = if c & 1 != 0 || c & 2 != 0 {
            let xb = if c & 1 != 0 { x0 } else { x1 };
            let (num, den) = (xb.to_bits() as i64 - a.x.to_bits() as i64, b.x.to_bits() as i64 - a.x.to_bits() as i64);
            Vec2::new(xb, at(num, den, a.y, b.y))
        } else {
            let yb = if c & 4 != 0 { y0 } else { y1 };
            let (num, den) = (yb.to_bits() as i64 - a.y.to_bits() as i64, b.y.to_bits() as i64 - a.y.to_bits() as i64);
            Vec2::new(at(num, den, a.x, b.x), yb)
        };
        if out_is_p {
            p = cut;
        } else {
            q = cut;
        }
    }
    None
}

/// A colour buffer seen through a world window (`SetWindow`): lines given in
/// world coordinates are clipped to the window and drawn with Bresenham into
/// the viewport, the pixel rectangle the window maps onto (lecture 1:
/// "ask the operating system for the pixel addresses of the corners of the
/// area we are using").
///
/// World `y` points up; the window's bottom edge maps to the viewport's last
/// pixel row and its top edge to its first row, its left and right edges to
/// the first and last columns.
#[derive(Debug)]
pub struct WorldCanvas<'s, 'a, T> {
    surface: &'s mut Surface<'a, T>,
    window: Window,
    map: Normalisation,
}

impl<'s, 'a, T: Copy> WorldCanvas<'s, 'a, T> {
    /// `SetWindow(x_min, y_min, x_max, y_max)` over the whole surface.
    ///
    /// Errors: [`Error::DegenerateWindow`] for a window of zero width or
    /// height.
    pub fn new(surface: &'s mut Surface<'a, T>, window: Window) -> Result<Self, Error> {
        let r = surface.rect();
        Self::with_viewport(surface, window, r)
    }

    /// `SetWindow` onto the pixels of `viewport` (frame coordinates).
    ///
    /// Errors: [`Error::DegenerateWindow`] for a window of zero width or
    /// height, [`Error::InvalidRect`] for an empty viewport.
    pub fn with_viewport(surface: &'s mut Surface<'a, T>, window: Window, viewport: PixelRect) -> Result<Self, Error> {
        if viewport.is_empty() {
            return Err(Error::InvalidRect);
        }
        let r = viewport;
        let device = Window::new(fx_int(r.x0()), fx_int(r.y1() - 1), fx_int(r.x1() - 1), fx_int(r.y0()));
        let map = Normalisation::try_new(window, device)?;
        Ok(Self { surface, window, map })
    }

    /// The normalisation `X_v = A X_w + B`, `Y_v = C Y_w + D` in use.
    #[must_use]
    pub fn normalisation(&self) -> &Normalisation {
        &self.map
    }

    /// Maps a world point to the pixel it falls in (rounded to the nearest
    /// pixel centre).
    #[must_use]
    pub fn to_pixel(&self, p: Vec2) -> (i32, i32) {
        let v = self.map.apply(p);
        // In i64: a point mapped to the top of the 16.16 range rounds up
        // without overflow.
        let r = |f: Fx| ((f.to_bits() as i64 + (1 << 15)) >> 16) as i32;
        (r(v.x), r(v.y))
    }

    /// The world window.
    #[must_use]
    pub fn window(&self) -> &Window {
        &self.window
    }

    /// `DrawLine(xs, ys, xf, yf)` in world coordinates, clipped to the
    /// window; returns the number of pixels written.
    pub fn draw_line(&mut self, from: Vec2, to: Vec2, value: T) -> u32 {
        match clip_line(&self.window, from, to) {
            Some((a, b)) => {
                let (a, b) = (self.to_pixel(a), self.to_pixel(b));
                self.surface.draw_line(a.0, a.1, b.0, b.1, value)
            }
            None => 0,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn v(x: i32, y: i32) -> Vec2 {
        Vec2::new(fx_int(x), fx_int(y))
    }

    #[test]
    fn the_notes_window_example() {
        // SetWindow(30, 10, 70, 50); DrawLine(40, 3, 90, 30); DrawLine(50, 60, 60, 40).
        let w = Window::new(fx_int(30), fx_int(10), fx_int(70), fx_int(50));
        let (a, b) = clip_line(&w, v(40, 3), v(90, 30)).unwrap();
        // Enters through the bottom edge y = 10 at x = 40 + 50 * 7/27, leaves
        // through the right edge x = 70 at y = 3 + 27 * 30/50.
        assert!((a.x.to_num::<f64>() - (40.0 + 50.0 * 7.0 / 27.0)).abs() < 1e-4 && a.y == fx_int(10));
        assert!(b.x == fx_int(70) && (b.y.to_num::<f64>() - 19.2).abs() < 1e-4);
        let (a, b) = clip_line(&w, v(50, 60), v(60, 40)).unwrap();
        assert_eq!((a, b), (v(55, 50), v(60, 40)));
        assert_eq!(clip_line(&w, v(0, 0), v(10, 100)), None);
        assert_eq!(clip_line(&w, v(35, 20), v(65, 45)), Some((v(35, 20), v(65, 45))));
    }

    #[test]
    fn world_canvas_maps_window_corners_to_pixel_corners() {
        let mut d = [0u8; 41 * 41];
        let mut s = Surface::new(&mut d, 41, 41).unwrap();
        let mut c = WorldCanvas::new(&mut s, Window::new(fx_int(30), fx_int(10), fx_int(70), fx_int(50))).unwrap();
        assert_eq!(c.to_pixel(v(30, 10)), (0, 40));
        assert_eq!(c.to_pixel(v(70, 50)), (40, 0));
        assert_eq!(c.draw_line(v(0, 30), v(100, 30), 1), 41); // clipped horizontal line
        assert_eq!(c.draw_line(v(0, 0), v(10, 100), 1), 0);
    }

    /// A point far outside a small window maps to the top of the 16.16
    /// range (saturated), whose rounding does not overflow.
    #[test]
    fn far_points_map_without_overflow() {
        let mut d = [0u8; 16];
        let mut s = Surface::new(&mut d, 4, 4).unwrap();
        let c = WorldCanvas::new(&mut s, Window::new(fx_int(0), fx_int(0), fx_int(1), fx_int(1))).unwrap();
        assert_eq!(c.to_pixel(v(30_000, 0)), (1 << 15, 3));
        assert_eq!(c.to_pixel(v(-30_000, 30_000)), (-(1 << 15), -(1 << 15)));
    }
}
