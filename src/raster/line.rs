//! Lines (lecture 1, `DrawLine`): Bresenham's algorithm with exact integer
//! endpoints, and depth-tested, shaded lines through the fragment stage.

use super::RasterState;
use crate::color::Merge;
use crate::fragment::FragmentShader;
use crate::math::fixed_point::{saturate_i32, SUBPIXEL_BITS};
use crate::math::Fx;
use crate::setup::WindowVertex;
use crate::target::{Depth, DepthFormat, Framebuffer, PixelRect};

/// The pixels of the line from `(x0, y0)` to `(x1, y1)` by Bresenham's
/// algorithm: one pixel per step along the major axis, the minor coordinate
/// chosen by an integer error term (no division, no rounding drift).
///
/// Both endpoints are included unless built with
/// [`without_last`](Self::without_last), which is how polylines join
/// without a gap or a doubled pixel: each segment omits its last pixel,
/// which is the first pixel of the next.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct LinePixels {
    x: i32,
    y: i32,
    dx: i64,
    dy: i64,
    sx: i32,
    sy: i32,
    err: i64,
    remaining: u32,
}

impl LinePixels {
    /// All pixels from `(x0, y0)` to `(x1, y1)`, both included.
    #[must_use]
    pub fn new(x0: i32, y0: i32, x1: i32, y1: i32) -> Self {
        let dx = (x1 as i64 - x0 as i64).abs();
        let dy = -(y1 as i64 - y0 as i64).abs();
        Self {
            x: x0,
            y: y0,
            dx,
            dy,
            sx: if x1 >= x0 { 1 } else { -1 },
            sy: if y1 >= y0 { 1 } else { -1 },
            err: dx + dy,
            remaining: (dx.max(-dy) + 1).min(u32::MAX as i64) as u32,
        }
    }

    /// The same line without its last pixel.
    #[must_use]
    pub fn without_last(mut self) -> Self {
        self.remaining = self.remaining.saturating_sub(1);
        self
    }

    /// Number of pixels left.
    #[must_use]
    pub fn len(&self) -> u32 {
        self.remaining
    }

    /// Whether no pixel is left.
    #[must_use]
    pub fn is_empty(&self) -> bool {
        self.remaining == 0
    }

    /// Whether x is the major axis (`|dx| >= |dy|`), the coordinate that
    /// moves on every pixel.
    #[must_use]
    pub fn is_x_major(&self) -> bool {
        self.dx >= -self.dy
    }

    /// The pixels left whose major coordinate (x when `|dx| >= |dy|`, else
    /// y) lies within `lo..=hi`: the same pixels in the same order, from the
    /// first such pixel to the last, found in constant time. Every pixel
    /// inside a rectangle whose major range is `lo..=hi` is among them, so
    /// a line across the whole `i32` range walks at most `hi - lo + 1`
    /// pixels, not `2^32`.
    #[must_use]
    pub fn within_major(mut self, lo: i32, hi: i32) -> Self {
        let x_major = self.is_x_major();
        let (at, step) = if x_major { (self.x, self.sx) } else { (self.y, self.sy) };
        // The major coordinate moves by `step` every pixel: pixel k (from
        // this one) has it at `at + step k`.
        let (first, last) = if step > 0 {
            (lo as i64 - at as i64, hi as i64 - at as i64)
        } else {
            (at as i64 - hi as i64, at as i64 - lo as i64)
        };
        let first = first.max(0);
        let last = last.min(self.remaining as i64 - 1);
        if first > last {
            self.remaining = 0;
            return self;
        }
        self.advance(first as u64);
        self.remaining = (last - first + 1) as u32;
        self
    }

    /// [`within_major`](Self::within_major) of `rect`'s columns (x major)
    /// or rows: the pixels left that can lie in `rect`.
    #[must_use]
    pub fn within(self, rect: &PixelRect) -> Self {
        let (lo, end) = if self.is_x_major() { (rect.x0(), rect.x1()) } else { (rect.y0(), rect.y1()) };
        self.within_major(lo, end.saturating_sub(1))
    }

    /// Advances `k` pixels at once (`k` below the pixels left). With
    /// `a = |d major|`, `b = |d minor|` and `E` the error term, the minor
    /// coordinate steps at pixel `i` exactly when
    /// `2 b i >= 2 E' + (2 m_i - 1) a` (`m_i` steps so far, `E'` the error
    /// in the major form: `E` when x is major, `-E` when y is), so
    /// `m_k = floor((2 b k + c) / (2 a))` with `c = 3a - 2b - 2E'`, which
    /// lies in `[0, 2a)` for every error a walk reaches (tested against
    /// stepping).
    fn advance(&mut self, k: u64) {
        if k == 0 {
            return;
        }
        let x_major = self.is_x_major();
        let (a, b) = if x_major { (self.dx, -self.dy) } else { (-self.dy, self.dx) };
        let e = if x_major { self.err } else { -self.err };
        let (a, b, e, k) = (a as i128, b as i128, e as i128, k as i128);
        // a >= 1 here: a line of one pixel has nothing to skip.
        let m = (2 * b * k + 3 * a - 2 * b - 2 * e).div_euclid(2 * a);
        // E' after k pixels: k minor-axis decrements of b, m increments of a.
        let e = e - k * b + m * a;
        let (kk, mm) = (k as i64, m as i64);
        let (major, minor) = if x_major { (&mut self.x, &mut self.y) } else { (&mut self.y, &mut self.x) };
        let (smaj, smin) = if x_major { (self.sx, self.sy) } else { (self.sy, self.sx) };
        *major = (*major as i64 + smaj as i64 * kk) as i32;
        *minor = (*minor as i64 + smin as i64 * mm) as i32;
        self.err = if x_major { e as i64 } else { -e as i64 };
        self.remaining -= k as u32;
    }
}

impl Iterator for LinePixels {
    type Item = (i32, i32);

    fn next(&mut self) -> Option<(i32, i32)> {
        if self.remaining == 0 {
            return None;
        }
        self.remaining -= 1;
        let p = (self.x, self.y);
        let e2 = 2 * self.err;
        if e2 >= self.dy {
            self.err += self.dy;
            self.x = self.x.wrapping_add(self.sx);
        }
        if e2 <= self.dx {
            self.err += self.dx;
            self.y = self.y.wrapping_add(self.sy);
        }
        Some(p)
    }
}

/// Draws a shaded line between two window vertices: Bresenham between the
/// pixels containing the endpoints, depth and varyings interpolated linearly
/// along the line, the depth test and fragment shader as for triangles.
/// Returns the number of fragments written.
pub(crate) fn draw<const N: usize, C, D, FS>(
    fb: &mut Framebuffer<'_, C, D>,
    a: &WindowVertex<N>,
    b: &WindowVertex<N>,
    include_last: bool,
    clip: &PixelRect,
    shader: &FS,
    state: &RasterState,
) -> u32
where
    C: Copy + Merge<FS::Color>,
    D: DepthFormat,
    FS: FragmentShader<N>,
{
    let (x0, y0, x1, y1) = (a.x >> SUBPIXEL_BITS, a.y >> SUBPIXEL_BITS, b.x >> SUBPIXEL_BITS, b.y >> SUBPIXEL_BITS);
    let mut pixels = LinePixels::new(x0, y0, x1, y1);
    let steps = (pixels.len() as i64 - 1).max(1);
    if !include_last {
        pixels = pixels.without_last();
    }
    // Attribute accumulators with 24 fractional bits (raw values below 2^32
    // keep them below 2^56), stepped once per pixel.
    const F: u32 = 24;
    let lerp = |p: i64, q: i64| (p << F, ((q - p) << F) / steps);
    let (mut z, dz) = lerp(a.depth.0 as i64, b.depth.0 as i64);
    let mut acc = [(0i64, 0i64); N];
    for (i, e) in acc.iter_mut().enumerate() {
        *e = lerp(a.varyings[i].to_bits() as i64, b.varyings[i].to_bits() as i64);
    }
    let mut written = 0;
    for (x, y) in pixels {
        if clip.contains(x, y) {
            let depth = Depth(((z + (1 << (F - 1))) >> F).clamp(0, u32::MAX as i64) as u32);
            let varyings = match state.interpolation {
                super::Interpolation::Flat => b.varyings,
                _ => acc.map(|(v, _)| Fx::from_bits(saturate_i32((v + (1 << (F - 1))) >> F))),
            };
            if super::fragment_ops::put(fb, x, y, depth, varyings, shader, state) {
                written += 1;
            }
        }
        z += dz;
        for e in acc.iter_mut() {
            e.0 += e.1;
        }
    }
    written
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::vec::Vec;

    #[test]
    fn octants_and_endpoints() {
        let l: Vec<_> = LinePixels::new(0, 0, 5, 2).collect();
        assert_eq!(l, [(0, 0), (1, 0), (2, 1), (3, 1), (4, 2), (5, 2)]);
        let steep: Vec<_> = LinePixels::new(0, 0, 1, 4).collect();
        assert_eq!(steep.len(), 5);
        assert_eq!((steep[0], steep[4]), ((0, 0), (1, 4)));
        for (x1, y1) in [(7, 3), (-7, 3), (7, -3), (-7, -3), (3, 7), (-3, 7), (3, -7), (-3, -7), (0, 5), (5, 0), (0, 0)]
        {
            let p: Vec<_> = LinePixels::new(0, 0, x1, y1).collect();
            assert_eq!(p.first(), Some(&(0, 0)));
            assert_eq!(p.last(), Some(&(x1, y1)));
            assert_eq!(p.len() as i32, x1.abs().max(y1.abs()) + 1);
            // 8-connected: consecutive pixels touch.
            for w in p.windows(2) {
                assert!((w[0].0 - w[1].0).abs() <= 1 && (w[0].1 - w[1].1).abs() <= 1);
            }
        }
    }

    /// `within_major` keeps exactly the pixels whose major coordinate is
    /// in range, in order, from any point of a walk: every octant, lines
    /// with and without their last pixel, started after `j` steps.
    #[test]
    fn within_major_skips_exactly() {
        let mut rnd = crate::test_rng::xorshift(0x11E5_0001);
        for case in 0..20_000 {
            let r = |rnd: &mut dyn FnMut(u32) -> u32, m: u32| rnd(2 * m + 1) as i32 - m as i32;
            let m = [3, 40, 1000][case % 3];
            let (x0, y0, x1, y1) = (r(&mut rnd, m), r(&mut rnd, m), r(&mut rnd, m), r(&mut rnd, m));
            let mut line = LinePixels::new(x0, y0, x1, y1);
            if rnd(2) == 0 {
                line = line.without_last();
            }
            for _ in 0..rnd(line.len() + 1) {
                line.next();
            }
            let (lo, hi) = (r(&mut rnd, m), r(&mut rnd, m));
            let x_major = (x1 - x0).abs() >= (y1 - y0).abs();
            let major = |p: &(i32, i32)| if x_major { p.0 } else { p.1 };
            let want: Vec<_> = line.filter(|p| (lo..=hi).contains(&major(p))).collect();
            let got: Vec<_> = line.within_major(lo, hi).collect();
            assert_eq!(got, want, "{x0} {y0} {x1} {y1} [{lo}, {hi}]");
        }
    }

    /// Across the whole `i32` range: the pixels near the origin, found
    /// without walking the rest (the test would take seconds otherwise).
    #[test]
    fn within_major_of_huge_lines() {
        for (x0, y0, x1, y1) in
            [(i32::MIN, -3, i32::MAX, 5), (5, i32::MAX, -7, i32::MIN + 1), (i32::MAX, i32::MAX, i32::MIN, i32::MIN)]
        {
            let line = LinePixels::new(x0, y0, x1, y1);
            let near: Vec<_> = line.within_major(-2, 2).collect();
            assert_eq!(near.len(), 5, "{near:?}");
            for w in near.windows(2) {
                assert!((w[0].0 - w[1].0).abs() <= 1 && (w[0].1 - w[1].1).abs() <= 1, "{near:?}");
            }
        }
        // A diagonal through the origin passes through it.
        let d: Vec<_> =
            LinePixels::new(-1_000_000_000, -1_000_000_000, 1_000_000_000, 1_000_000_000).within_major(0, 0).collect();
        assert_eq!(d, [(0, 0)]);
    }

    #[test]
    fn polyline_joins_have_no_gap_or_double_pixel() {
        let pts = [(0, 0), (9, 4), (3, 12), (-5, 2), (0, 0)];
        let mut all = Vec::new();
        for w in pts.windows(2) {
            all.extend(LinePixels::new(w[0].0, w[0].1, w[1].0, w[1].1).without_last());
        }
        let mut sorted = all.clone();
        sorted.sort();
        sorted.dedup();
        assert_eq!(sorted.len(), all.len(), "a pixel was drawn twice");
        for p in pts {
            assert!(all.contains(&p), "join {p:?} missing");
        }
    }
}
