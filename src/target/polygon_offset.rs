//! [`PolygonOffset`]: the depth bias of `glPolygonOffset`.

use crate::math::wide::div_shift_round;
use crate::math::Fx;
use crate::setup::WindowVertex;
use crate::target::Depth;

/// Polygon offset (OpenGL's `glPolygonOffset`): a depth bias per primitive
/// so that coplanar geometry drawn twice — a decal on a wall, the
/// wireframe of a solid model — resolves the same way at every pixel
/// instead of "fighting" (an interleaved pattern decided by rounding).
///
/// # The bias and its units
/// Every vertex depth of a primitive moves by the same
/// `o = m * factor + r * units`, in window depth (`[0, 1]`, 0 near;
/// positive `o` pushes the primitive away from the viewer):
///
/// - `m` is the primitive's maximum depth slope in window depth per pixel:
///   for a triangle `max(|dz/dx|, |dz/dy|)` of its depth plane (exact,
///   from the snapped vertices), for a line `|z_b - z_a| / steps` along its
///   Bresenham walk (`steps` = pixels between the end pixels), for a point 0;
/// - `r = 2^-16` is one step of a 16-bit depth buffer: `units = 1.0` moves
///   depth by one `u16` value, or 65536 `u32` values (use fractions of a
///   unit, down to `2^-16`, for fine offsets in a `u32` buffer).
///
/// `o` is rounded once to the nearest `2^-32` (a [`Depth`] step) and added
/// to the three vertex depths at triangle setup — so the depth plane, and
/// every pixel of it, moves by exactly `o` — with each vertex clamped to
/// `[0, 1]` (OpenGL clamps per fragment; the two agree unless a vertex is
/// pushed past the near or far plane).
///
/// Typical use: `PolygonOffset::new(fx(1.0), fx(1.0))` on the filled
/// surface and no offset on its wireframe (OpenGL's usual "hidden-line"
/// recipe), or a negative offset on the lines.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub struct PolygonOffset {
    /// Multiplies the depth slope `m` (any [`Fx`]; 1.0 is typical).
    pub factor: Fx,
    /// Multiplies `r = 2^-16`, one step of a 16-bit depth buffer.
    pub units: Fx,
}

/// `|bias|` is kept at most 2^33 (twice the depth range): enough to move any
/// depth to either end, far from overflowing `i64`.
const MAX_BIAS: i128 = 1 << 33;

impl PolygonOffset {
    /// No offset (the default).
    pub const NONE: Self = Self { factor: Fx::ZERO, units: Fx::ZERO };

    /// `glPolygonOffset(factor, units)`.
    #[must_use]
    pub const fn new(factor: Fx, units: Fx) -> Self {
        Self { factor, units }
    }

    /// Whether this is no offset at all.
    #[inline]
    #[must_use]
    pub fn is_none(&self) -> bool {
        self.factor == Fx::ZERO && self.units == Fx::ZERO
    }

    /// `m * factor + r * units` in units of `2^-32` of window depth for a
    /// primitive of depth slope `num / den` (raw depth per pixel).
    fn bias(&self, num: i128, den: i128) -> i64 {
        let slope = if self.factor == Fx::ZERO || num == 0 {
            0
        } else {
            // m * factor = (num / den) * factor_bits / 2^16, rounded once.
            div_shift_round(num.saturating_mul(self.factor.to_bits() as i128), den.saturating_mul(1 << 16), 0)
                .unwrap_or(0)
        };
        // r * units = 2^16 * units_bits / 2^16 = units_bits.
        let o = slope.clamp(-MAX_BIAS, MAX_BIAS) + self.units.to_bits() as i128;
        o.clamp(-MAX_BIAS, MAX_BIAS) as i64
    }

    /// The bias of the triangle `v` in units of `2^-32` (0 for a degenerate
    /// triangle, which draws nothing anyway).
    ///
    /// With `d_k = v_k - v_0`, `dz/dx = (z_1 y_2 - z_2 y_1) / A` and
    /// `dz/dy = (x_1 z_2 - x_2 z_1) / A` (all differences, `A` twice the
    /// signed area) in sub-pixel units, times 256 per pixel.
    #[must_use]
    pub fn triangle_bias<const N: usize>(&self, v: &[WindowVertex<N>; 3]) -> i64 {
        let d = |k: usize| {
            (
                v[k].x as i128 - v[0].x as i128,
                v[k].y as i128 - v[0].y as i128,
                v[k].depth.0 as i128 - v[0].depth.0 as i128,
            )
        };
        let ((x1, y1, z1), (x2, y2, z2)) = (d(1), d(2));
        let area2 = (x1 * y2 - x2 * y1).abs();
        if area2 == 0 {
            return 0;
        }
        let nx = (z1 * y2 - z2 * y1).abs();
        let ny = (x1 * z2 - x2 * z1).abs();
        self.bias(nx.max(ny) << crate::math::fixed_point::SUBPIXEL_BITS, area2)
    }

    /// The bias of the line `a`–`b` in units of `2^-32`.
    #[must_use]
    pub fn line_bias<const N: usize>(&self, a: &WindowVertex<N>, b: &WindowVertex<N>) -> i64 {
        let s = crate::math::fixed_point::SUBPIXEL_BITS;
        let px = |v: i32| (v >> s) as i128;
        let steps = (px(b.x) - px(a.x)).abs().max((px(b.y) - px(a.y)).abs()).max(1);
        self.bias((b.depth.0 as i128 - a.depth.0 as i128).abs(), steps)
    }

    /// The bias of a point (`r * units` only) in units of `2^-32`.
    #[must_use]
    pub fn point_bias(&self) -> i64 {
        self.bias(0, 1)
    }

    /// `depth + bias`, clamped to `[0, 1]`.
    #[must_use]
    pub fn shift(depth: Depth, bias: i64) -> Depth {
        Depth((depth.0 as i64).saturating_add(bias).clamp(0, u32::MAX as i64) as u32)
    }

    /// Offsets the depths of the triangle `v` (nothing without an offset:
    /// then this is one comparison).
    #[inline]
    pub fn offset_triangle<const N: usize>(&self, v: &mut [WindowVertex<N>; 3]) {
        if !self.is_none() {
            let o = self.triangle_bias(v);
            for p in v {
                p.depth = Self::shift(p.depth, o);
            }
        }
    }

    /// The line with its depths offset (unchanged without an offset).
    #[must_use]
    pub fn offset_line<const N: usize>(
        &self,
        mut a: WindowVertex<N>,
        mut b: WindowVertex<N>,
    ) -> (WindowVertex<N>, WindowVertex<N>) {
        if !self.is_none() {
            let o = self.line_bias(&a, &b);
            a.depth = Self::shift(a.depth, o);
            b.depth = Self::shift(b.depth, o);
        }
        (a, b)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn wv(x: i32, y: i32, z: u32) -> WindowVertex<0> {
        WindowVertex::new(x, y, Depth(z), [])
    }

    #[test]
    fn slope_of_a_plane_and_of_a_line() {
        // Depth rises by 1000 per pixel in x and 300 per pixel in y.
        let t = [wv(0, 0, 50_000), wv(10 * 256, 0, 60_000), wv(0, 10 * 256, 53_000)];
        let f = |factor: f32, units: f32| PolygonOffset::new(crate::math::fx(factor), crate::math::fx(units));
        assert_eq!(f(1.0, 0.0).triangle_bias(&t), 1000);
        assert_eq!(f(2.5, 0.0).triangle_bias(&t), 2500);
        assert_eq!(f(-1.0, 0.0).triangle_bias(&t), -1000);
        assert_eq!(f(0.0, 1.0).triangle_bias(&t), 65536);
        assert_eq!(f(1.0, 1.0).triangle_bias(&t), 1000 + 65536);
        assert_eq!(f(0.0, -0.5).point_bias(), -32768);
        // Winding does not change the magnitude.
        assert_eq!(f(1.0, 0.0).triangle_bias(&[t[0], t[2], t[1]]), 1000);
        // A line over 8 pixels (the major axis) rising by 4000: 500 per step.
        let (a, b) = (wv(128, 128, 0), wv(8 * 256 + 128, 3 * 256 + 128, 4000));
        assert_eq!(f(1.0, 0.0).line_bias(&a, &b), 500);
        assert_eq!(f(1.0, 2.0).line_bias(&b, &a), 500 + 131072);
        // Degenerate and clamped.
        assert_eq!(f(1.0, 1.0).triangle_bias(&[t[0], t[0], t[1]]), 0);
        let mut moved = [wv(0, 0, u32::MAX - 5), wv(256, 0, 0), wv(0, 256, 7)];
        f(0.0, 1.0).offset_triangle(&mut moved);
        assert_eq!(moved.map(|v| v.depth.0), [u32::MAX, 65536, 65543]);
        let mut same = t;
        PolygonOffset::NONE.offset_triangle(&mut same);
        assert_eq!(same, t);
        let steep = f(32767.0, 0.0).triangle_bias(&[wv(0, 0, 0), wv(1, 0, u32::MAX), wv(0, 1, 0)]);
        assert_eq!(steep, 1 << 33);
    }
}
