//! 2D drawing (lecture 1): `SetPixel` and `DrawLine` on a colour buffer in
//! pixel coordinates, and drawing in world coordinates through a window
//! ([`WorldCanvas`]).
//!
//! These write colours directly (no depth, no shading); for lines with depth
//! and varyings use [`Pipeline::draw_lines`](crate::pipeline::Pipeline::draw_lines)
//! or [`raster::draw_line`](crate::raster::draw_line), which use the same
//! Bresenham walk.

mod world;

pub use world::{clip_line, WorldCanvas};

use crate::raster::LinePixels;
use crate::target::Surface;

impl<T: Copy> Surface<'_, T> {
    /// `SetPixel(x, y, colour)`: writes one pixel; `false` (nothing written)
    /// outside the surface.
    pub fn set_pixel(&mut self, x: i32, y: i32, value: T) -> bool {
        self.set(x, y, value)
    }

    /// `DrawLine(xs, ys, xf, yf)`: Bresenham from `(x0, y0)` to `(x1, y1)`,
    /// both end pixels included; pixels outside the surface are skipped.
    /// Returns the number written.
    pub fn draw_line(&mut self, x0: i32, y0: i32, x1: i32, y1: i32, value: T) -> u32 {
        self.draw_pixels(LinePixels::new(x0, y0, x1, y1), value)
    }

    /// A connected line through `points`; each join is drawn once (no gap,
    /// no doubled pixel), the last point included. With `closed` the last
    /// point joins the first. Returns the number of pixels written.
    pub fn draw_polyline(&mut self, points: &[(i32, i32)], closed: bool, value: T) -> u32 {
        let mut n = 0;
        let segments = if closed && points.len() > 1 { points.len() } else { points.len().saturating_sub(1) };
        for k in 0..segments {
            let (a, b) = (points[k], points[(k + 1) % points.len()]);
            let last = !closed && k + 1 == segments;
            let line = LinePixels::new(a.0, a.1, b.0, b.1);
            n += self.draw_pixels(if last { line } else { line.without_last() }, value);
        }
        if points.len() == 1 && self.set(points[0].0, points[0].1, value) {
            n += 1;
        }
        n
    }

    fn draw_pixels(&mut self, pixels: LinePixels, value: T) -> u32 {
        // Walk only the part of the line whose major coordinate lies on the
        // surface (at most its width or height in pixels, for any
        // endpoints), testing the minor coordinate per pixel.
        let r = self.rect();
        let mut n = 0;
        for (x, y) in pixels.within(&r) {
            if r.contains(x, y) && self.set(x, y, value) {
                n += 1;
            }
        }
        n
    }
}

#[cfg(test)]
mod tests {
    use crate::raster::LinePixels;
    use crate::target::Surface;

    /// Lines from far off the surface write exactly the pixels of the full
    /// walk that fall on it, and one across the whole `i32` range returns
    /// at once.
    #[test]
    fn far_lines_write_the_pixels_of_the_full_walk() {
        let mut rnd = crate::test_rng::xorshift(0xCA_5E);
        for _ in 0..2000 {
            let r = |rnd: &mut dyn FnMut(u32) -> u32| rnd(4001) as i32 - 2000;
            let (x0, y0, x1, y1) = (r(&mut rnd), r(&mut rnd) / 40, r(&mut rnd), r(&mut rnd) / 40);
            let (mut d, mut want) = ([0u8; 30 * 20], [0u8; 30 * 20]);
            let mut s = Surface::new(&mut d, 30, 20).unwrap();
            let n = s.draw_line(x0, y0, x1, y1, 1);
            let mut m = 0;
            for (x, y) in LinePixels::new(x0, y0, x1, y1) {
                if (0..30).contains(&x) && (0..20).contains(&y) {
                    want[(y * 30 + x) as usize] = 1;
                    m += 1;
                }
            }
            assert_eq!((n, d), (m, want), "{x0} {y0} {x1} {y1}");
        }
        let mut d = [0u8; 8 * 5];
        let mut s = Surface::new(&mut d, 8, 5).unwrap();
        assert_eq!(s.draw_line(i32::MIN, 2, i32::MAX, 2, 1), 8);
        assert_eq!(s.draw_line(3, i32::MIN, 3, i32::MAX, 1), 5);
    }

    #[test]
    fn lines_and_polylines_on_a_surface() {
        let mut d = [b'.'; 8 * 5];
        let mut s = Surface::new(&mut d, 8, 5).unwrap();
        assert_eq!(s.draw_line(0, 0, 7, 3, b'#'), 8);
        assert_eq!(s.draw_line(-5, 4, 20, 4, b'-'), 8); // clipped to the surface
        assert!(s.set_pixel(7, 0, b'o') && !s.set_pixel(8, 0, b'o'));
        let rows: std::vec::Vec<&[u8]> = d.chunks(8).collect();
        assert_eq!(rows, [&b"##.....o"[..], b"..##....", b"....##..", b"......##", b"--------"]);
        let mut d = [0u8; 10 * 10];
        let mut s = Surface::new(&mut d, 10, 10).unwrap();
        let square = [(1, 1), (8, 1), (8, 8), (1, 8)];
        assert_eq!(s.draw_polyline(&square, true, 1), 28); // 4 * 7: corners once
        assert!(d.iter().all(|&v| v <= 1));
    }
}
