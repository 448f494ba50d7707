//! Points (lecture 5, `GL_POINTS`): a square of `size x size` pixels around
//! each vertex, shaded and tested through the same fragment stage as lines
//! and triangles.
//!
//! The pixels are OpenGL's aliased points: for an odd size the square is
//! centred on the pixel containing the window position, for an even size
//! on the pixel corner nearest to it, so a point of size `s` covers exactly
//! `s x s` pixels wherever it lies. Every fragment gets the vertex's depth
//! and varyings and is front facing; fragments of points have no
//! derivatives.

use super::{clip_rect, RasterState};
use crate::color::Merge;
use crate::fragment::FragmentShader;
use crate::math::fixed_point::{SUBPIXEL_BITS, SUBPIXEL_HALF};
use crate::setup::WindowVertex;
use crate::target::{DepthFormat, Framebuffer, PixelRect};

/// The largest point size (sizes are clamped to `1..=MAX_POINT_SIZE`, as
/// OpenGL clamps to its supported range).
pub const MAX_POINT_SIZE: u32 = 64;

/// The pixels of a point, row by row.
///
/// ```
/// use fixel::raster::PointPixels;
/// // Size 3 at (10.5, 4.2) px: the pixel containing it, (10, 4), and its
/// // neighbours. Size 2 at the same place: the corner (11, 4) is nearest.
/// let p = PointPixels::new(10 * 256 + 128, 4 * 256 + 51, 3);
/// assert_eq!((p.first(), p.size()), ((9, 3), 3));
/// let q = PointPixels::new(10 * 256 + 128, 4 * 256 + 51, 2);
/// assert_eq!((q.first(), q.count()), ((10, 3), 4));
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct PointPixels {
    x0: i32,
    y0: i32,
    size: u32,
    k: u32,
}

impl PointPixels {
    /// The pixels of a point of side `size` (clamped to
    /// `1..=`[`MAX_POINT_SIZE`]) at sub-pixel window position `(x, y)`.
    #[must_use]
    pub fn new(x: i32, y: i32, size: u32) -> Self {
        let size = size.clamp(1, MAX_POINT_SIZE);
        // Odd: floor(x) - s/2; even: floor(x + 1/2) - s/2 (OpenGL's x_f).
        let bias = if size.is_multiple_of(2) { SUBPIXEL_HALF as i64 } else { 0 };
        let first = |v: i32| (((v as i64 + bias) >> SUBPIXEL_BITS) - (size / 2) as i64) as i32;
        Self { x0: first(x), y0: first(y), size, k: 0 }
    }

    /// The top-left pixel.
    #[must_use]
    pub fn first(&self) -> (i32, i32) {
        (self.x0, self.y0)
    }

    /// The side in pixels (after clamping).
    #[must_use]
    pub fn size(&self) -> u32 {
        self.size
    }

    /// The square as a rectangle, if it lies within the supported
    /// coordinate range.
    #[must_use]
    pub fn rect(&self) -> Option<PixelRect> {
        PixelRect::from_origin_size(self.x0, self.y0, self.size, self.size).ok()
    }
}

impl Iterator for PointPixels {
    type Item = (i32, i32);

    fn next(&mut self) -> Option<(i32, i32)> {
        if self.k >= self.size * self.size {
            return None;
        }
        let (i, j) = (self.k % self.size, self.k / self.size);
        self.k += 1;
        Some((self.x0.wrapping_add(i as i32), self.y0.wrapping_add(j as i32)))
    }
}

/// Draws a point of side `size` at `v` with the pixels of `clip`; returns
/// the number of fragments written.
pub(crate) fn draw<const N: usize, C, D, FS>(
    fb: &mut Framebuffer<'_, C, D>,
    v: &WindowVertex<N>,
    size: u32,
    clip: &PixelRect,
    shader: &FS,
    state: &RasterState,
) -> u32
where
    C: Copy + Merge<FS::Color>,
    D: DepthFormat,
    FS: FragmentShader<N>,
{
    let Some(square) = PointPixels::new(v.x, v.y, size).rect() else { return 0 };
    let r = square.intersect(clip);
    let depth = crate::target::PolygonOffset::shift(v.depth, state.polygon_offset.point_bias());
    let mut written = 0;
    for y in r.y0()..r.y1() {
        for x in r.x0()..r.x1() {
            if super::fragment_ops::put(fb, x, y, depth, v.varyings, shader, state) {
                written += 1;
            }
        }
    }
    written
}

/// Draws a point of side `size` pixels (clamped to `1..=`[`MAX_POINT_SIZE`])
/// centred at a window vertex; returns the number of fragments written.
/// The depth test, stencil, scissor and polygon offset (its `units` part)
/// follow `state`.
pub fn draw_point<const N: usize, C, D, FS>(
    fb: &mut Framebuffer<'_, C, D>,
    v: &WindowVertex<N>,
    size: u32,
    shader: &FS,
    state: &RasterState,
) -> u32
where
    C: Copy + Merge<FS::Color>,
    D: DepthFormat,
    FS: FragmentShader<N>,
{
    let clip = clip_rect(fb, state);
    draw(fb, &super::prepared(shader, *v), size, &clip, shader, state)
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::vec::Vec;

    #[test]
    fn odd_sizes_centre_on_the_pixel_even_sizes_on_the_corner() {
        let at = |x: f32, y: f32, s: u32| {
            let p = PointPixels::new((x * 256.0) as i32, (y * 256.0) as i32, s);
            let v: Vec<_> = p.collect();
            (p.first(), v.len())
        };
        assert_eq!(at(5.9, 5.1, 1), ((5, 5), 1));
        assert_eq!(at(5.9, 5.1, 3), ((4, 4), 9));
        assert_eq!(at(5.9, 5.1, 2), ((5, 4), 4)); // nearest corner (6, 5)
        assert_eq!(at(5.4, 5.6, 4), ((3, 4), 16)); // nearest corner (5, 6)
        assert_eq!(at(-0.5, -0.5, 1), ((-1, -1), 1));
        assert_eq!(at(0.0, 0.0, 0), ((0, 0), 1)); // clamped to 1
        assert_eq!(PointPixels::new(0, 0, 1000).size(), MAX_POINT_SIZE);
        let all: Vec<_> = PointPixels::new(256, 256, 2).collect();
        assert_eq!(all, [(0, 0), (1, 0), (0, 1), (1, 1)]);
    }
}
