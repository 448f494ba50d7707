//! [`EdgeFunction`]: the implicit line equation of a triangle edge, in exact
//! integers, with the top-left fill rule.

use crate::math::fixed_point::SubPixel;

/// The edge function of the directed edge `a -> b` (lecture 9, "edge
/// equations"), in sub-pixel units (y down):
///
/// `E(p) = (b.x - a.x)(p.y - a.y) - (b.y - a.y)(p.x - a.x) = A p.x + B p.y + C`
///
/// with `A = a.y - b.y`, `B = b.x - a.x`. For a triangle `v0, v1, v2` with
/// positive area `E_01(v2) > 0` every interior point is positive for all
/// three edges, and `E / area` is the barycentric coordinate of the opposite
/// vertex. With snapped coordinates below 2^22 in magnitude, `A` and `B` fit
/// in 24 bits and `E` in 47, so `i64` is exact.
///
/// # Top-left rule
/// A pixel centre exactly on an edge (`E = 0`) belongs to the triangle only
/// if the edge is a *left* edge (`A > 0`: the interior lies to its right) or
/// a *top* edge (`A = 0, B > 0`: horizontal, interior below). The rule is
/// applied by a bias: `bias = 0` for top and left edges, `-1` otherwise, and a
/// centre is covered when `E + bias >= 0` for all three edges. Two triangles
/// sharing an edge see it with opposite directions, so exactly one of them
/// owns each centre on it: no gaps, no double hits.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct EdgeFunction {
    /// Coefficient of x: `a.y - b.y`.
    pub a: i64,
    /// Coefficient of y: `b.x - a.x`.
    pub b: i64,
    /// Constant term: `-(A a.x + B a.y)`.
    pub c: i64,
    /// The top-left bias: 0 for top and left edges, -1 otherwise.
    pub bias: i64,
}

impl EdgeFunction {
    /// The edge function of `from -> to` (sub-pixel coordinates).
    #[inline]
    #[must_use]
    pub fn new(from: (SubPixel, SubPixel), to: (SubPixel, SubPixel)) -> Self {
        let (ax, ay) = (from.0 as i64, from.1 as i64);
        let (bx, by) = (to.0 as i64, to.1 as i64);
        let a = ay - by;
        let b = bx - ax;
        let c = -(a * ax + b * ay);
        Self { a, b, c, bias: top_left_bias(a, b) }
    }

    /// [`new`](Self::new) for coordinates below 2^29 in magnitude (a
    /// set-up triangle's are below 2^22). On 32-bit targets the differences
    /// are taken in `i32`, so each product is 32 x 32 -> 64-bit, one `smull`
    /// on a Cortex-M where `new`'s are 64 x 64 (measured on the M4: 1.4 % of
    /// the Gouraud sphere's frame, 2 % of many-small's); on 64-bit targets,
    /// where both are one multiply, `new` itself (the narrow form measured
    /// 0.1 % slower there).
    #[inline]
    #[must_use]
    pub(crate) fn new_in_range(from: (SubPixel, SubPixel), to: (SubPixel, SubPixel)) -> Self {
        if cfg!(target_pointer_width = "64") {
            Self::new(from, to)
        } else {
            Self::narrow(from, to)
        }
    }

    /// [`new_in_range`](Self::new_in_range)'s 32-bit form: equal to `new`
    /// for coordinates below 2^29 in magnitude (tested).
    #[inline]
    fn narrow(from: (SubPixel, SubPixel), to: (SubPixel, SubPixel)) -> Self {
        // Wrapping: outside the documented range the value is wrong but
        // nothing panics.
        let a = from.1.wrapping_sub(to.1);
        let b = to.0.wrapping_sub(from.0);
        let mul = crate::math::wide_mul::widening_mul;
        let c = -(mul(a, from.0) + mul(b, from.1));
        Self { a: a as i64, b: b as i64, c, bias: top_left_bias(a as i64, b as i64) }
    }

    /// `E(x, y)` at a sub-pixel position, without the bias: exact while the
    /// true value fits an `i64`, e.g. for an edge between points within
    /// `+-2^29` (every sub-pixel position of a frame) at such a point, where
    /// `|A x|, |B y|, |C| < 2^59`; beyond, the value wraps around `i64` (no
    /// panic).
    #[inline]
    #[must_use]
    pub fn eval(&self, x: i64, y: i64) -> i64 {
        self.a.wrapping_mul(x).wrapping_add(self.b.wrapping_mul(y)).wrapping_add(self.c)
    }

    /// Whether the sub-pixel position `(x, y)` is covered by this edge's
    /// half-plane under the top-left rule: `E + bias >= 0` (for `E` as
    /// [`eval`](Self::eval) has it).
    #[inline]
    #[must_use]
    pub fn covers(&self, x: i64, y: i64) -> bool {
        self.eval(x, y).wrapping_add(self.bias) >= 0
    }

    /// Whether this is a top or left edge.
    #[inline]
    #[must_use]
    pub fn is_top_left(&self) -> bool {
        self.bias == 0
    }
}

/// The top-left rule's bias of an edge with coefficients `a`, `b`: 0 for a
/// left (`A > 0`) or top (`A = 0, B > 0`) edge, else -1. On 64-bit targets
/// without a branch: a small triangle's edges take either side at random,
/// which the processor mispredicts (host, alternating profile loops,
/// many-small at 320x240: -8 % Rgb565 + u16, -9 % Rgba8888 + u32 in time);
/// on the Cortex-M4 the branch-free form measured +1.1 % instructions there
/// (gouraud-mesh +0.6 %).
#[inline(always)]
fn top_left_bias(a: i64, b: i64) -> i64 {
    let top_left =
        if cfg!(target_pointer_width = "64") { (a > 0) | ((a == 0) & (b > 0)) } else { a > 0 || (a == 0 && b > 0) };
    if top_left {
        0
    } else {
        -1
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn top_left_classification() {
        // Oriented (positive area, y down) triangle: (0,0) (10,0) (0,10).
        let top = EdgeFunction::new((0, 0), (10, 0));
        let diagonal = EdgeFunction::new((10, 0), (0, 10));
        let left = EdgeFunction::new((0, 10), (0, 0));
        assert!(top.is_top_left() && left.is_top_left() && !diagonal.is_top_left());
        // A bottom edge is not top-left.
        assert!(!EdgeFunction::new((10, 10), (0, 10)).is_top_left());
        // Interior is positive for every edge; area = E_01(v2).
        for e in [top, diagonal, left] {
            assert!(e.eval(2, 2) > 0);
        }
        assert_eq!(top.eval(0, 10), 100);
        // On the left edge: covered; on the diagonal: not.
        assert!(left.covers(0, 5) && !diagonal.covers(5, 5));
    }

    proptest::proptest! {
        /// Within its range the narrow form is the edge function.
        #[test]
        fn in_range_equals_new(
            p in proptest::array::uniform4(proptest::prop_oneof![
                -(1i32 << 29) + 1..(1i32 << 29),
                -(1i32 << 12)..(1i32 << 12),
                proptest::strategy::Just((1i32 << 29) - 1),
                proptest::strategy::Just(-(1i32 << 29) + 1),
            ]),
        ) {
            let (from, to) = ((p[0], p[1]), (p[2], p[3]));
            proptest::prop_assert_eq!(EdgeFunction::narrow(from, to), EdgeFunction::new(from, to));
            proptest::prop_assert_eq!(EdgeFunction::new_in_range(from, to), EdgeFunction::new(from, to));
        }
    }
}
