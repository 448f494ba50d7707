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
