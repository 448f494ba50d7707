//! [`WindowVertex`]: a vertex after the divide, in snapped window coordinates.

use crate::math::fixed_point::{SubPixel, SUBPIXEL_BITS};
use crate::math::{Fx, Reciprocal};
use crate::target::Depth;

/// A vertex in window coordinates, the input of triangle setup.
///
/// `x` and `y` are [`SubPixel`]s (pixels times 256, origin top-left, y down;
/// pixel `(i, j)` has its centre at `(256 i + 128, 256 j + 128)`), `depth` the
/// window depth and `inv_w` the reciprocal of clip `w`, used for
/// perspective-correct interpolation. Build one directly to draw 2D or
/// pre-projected geometry through the rasterizer without the vertex stage.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct WindowVertex<const N: usize> {
    /// Window x in sub-pixels.
    pub x: SubPixel,
    /// Window y in sub-pixels (down).
    pub y: SubPixel,
    /// Window depth.
    pub depth: Depth,
    /// `1 / w` of the clip-space vertex.
    pub inv_w: Reciprocal,
    /// The varyings, unchanged from clip space.
    pub varyings: [Fx; N],
}

impl<const N: usize> WindowVertex<N> {
    /// A vertex with `w = 1` (no perspective) at sub-pixel position `(x, y)`.
    #[must_use]
    pub const fn new(x: SubPixel, y: SubPixel, depth: Depth, varyings: [Fx; N]) -> Self {
        Self { x, y, depth, inv_w: Reciprocal::ONE, varyings }
    }

    /// A vertex at pixel position `(x, y)` given in [`Fx`] pixels, snapped to
    /// the sub-pixel grid (round to nearest, ties to even), with `w = 1`.
    #[must_use]
    pub fn from_pixels(x: Fx, y: Fx, depth: Depth, varyings: [Fx; N]) -> Self {
        let snap = |v: Fx| {
            crate::math::fixed_point::round_shift_half_even_i128(v.to_bits() as i128, 16 - SUBPIXEL_BITS) as SubPixel
        };
        Self::new(snap(x), snap(y), depth, varyings)
    }

    /// The same vertex with clip `w` set (for perspective-correct
    /// interpolation); `w <= 0` is treated as the smallest positive value.
    #[must_use]
    pub fn with_w(mut self, w: Fx) -> Self {
        let bits = w.to_bits().max(1) as u64;
        self.inv_w = Reciprocal::of(bits).unwrap_or(Reciprocal::ONE);
        self
    }
}
