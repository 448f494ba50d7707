//! The perspective divide and viewport transform (lecture 4, "vertex
//! post-processing"): clip space to snapped window coordinates.

use super::WindowVertex;
use crate::math::fixed_point::{round_shift, round_shift_half_even, within_magnitude, SUBPIXEL_BITS};
use crate::math::wide_mul::{mul_shift_in_range, saturating_mul_u32};
use crate::math::{DVec4, Reciprocal};
use crate::target::{Depth, PixelRect};
use crate::vertex::ClipVertex;

/// Fractional bits of NDC coordinates in the divide.
const NDC_BITS: u32 = 40;

/// The reciprocal of `w = 1` (raw `2^32`): `2^32 / 2^64`.
const UNIT_W: Reciprocal = match Reciprocal::from_parts(1 << 32, 64) {
    Some(r) => r,
    None => Reciprocal::ONE,
};

/// `v 2^k` saturated to `i64`, for `k < 63`.
fn saturating_shl(v: i64, k: u32) -> i64 {
    let limit = 1i64 << (63 - k);
    if v >= limit {
        i64::MAX
    } else if v < -limit {
        i64::MIN
    } else {
        v << k
    }
}

/// The depth range convention of clip space.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub enum ClipSpace {
    /// OpenGL: `-w <= z <= w`, window depth `z_w = (z/w + 1) / 2`.
    #[default]
    NegOneToOne,
    /// Direct3D / Vulkan: `0 <= z <= w`, window depth `z_w = z/w`.
    ZeroToOne,
}

/// The viewport: the window rectangle NDC `[-1, 1]^2` maps onto, and the
/// clip-space depth convention.
///
/// `x_w = x0 + (x_ndc + 1) width / 2`, `y_w = y0 + (1 - y_ndc) height / 2`
/// (NDC y up, window y down), snapped to 1/256 pixel rounding to nearest
/// with ties to even.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct Viewport {
    /// The window rectangle.
    pub rect: PixelRect,
    /// The clip-space depth convention.
    pub clip_space: ClipSpace,
}

impl Viewport {
    /// A viewport over `rect` with OpenGL clip space.
    #[must_use]
    pub const fn new(rect: PixelRect) -> Self {
        Self { rect, clip_space: ClipSpace::NegOneToOne }
    }

    /// Divides by `w` and maps to the window; `w` must be positive (clipping
    /// guarantees `w >= W_MIN`), other values are treated as `W_MIN`.
    #[inline(never)]
    #[must_use]
    pub fn project<const N: usize>(&self, v: &ClipVertex<N>) -> WindowVertex<N> {
        let WindowVertex { x, y, depth, inv_w, .. } = self.project_position(&v.position);
        WindowVertex { x, y, depth, inv_w, varyings: v.varyings }
    }

    /// [`project`](Self::project) into `out` (a vertex cache's slot),
    /// returning the window position `(x, y)` too. Returned by value and
    /// copied into the slot, or read back at once, the vertex was loaded in
    /// wider loads than its stores: a store-forwarding stall on the host.
    /// Used on 64-bit targets only (on 32-bit ones it would be a second
    /// copy of the divide in flash).
    #[inline(never)]
    #[cfg_attr(not(target_pointer_width = "64"), allow(dead_code))]
    pub(crate) fn project_into<const N: usize>(&self, v: &ClipVertex<N>, out: &mut WindowVertex<N>) -> (i32, i32) {
        let WindowVertex { x, y, depth, inv_w, .. } = self.project_position(&v.position);
        *out = WindowVertex { x, y, depth, inv_w, varyings: v.varyings };
        (x, y)
    }

    /// [`project`](Self::project) for the position alone. Inline in each
    /// `project` (measured: one out-of-line copy for every varying count
    /// saved 2.3 KB of the M0's flash, but cost the M4's whole-frame
    /// many-small 1.2 % and made LLVM split the whole-frame M4 firmware
    /// differently, 16 KB larger).
    #[inline(always)]
    fn project_position(&self, p: &DVec4) -> WindowVertex<0> {
        // w = 1 (every orthographic or 2D draw; W_MIN < 1, so it is its own
        // clamp) takes the copy without saturation near the screen, or one in
        // which the products by 1/w are shifts; the general copy is
        // unchanged.
        let w = p.w.to_bits();
        if w == 1 << 32 {
            return self.project_unit_near(p).unwrap_or_else(|| self.project_as::<true>(p, w, UNIT_W));
        }
        let w = w.max(crate::math::wide::widen(crate::clip::W_MIN).to_bits());
        let r = Reciprocal::of(w as u64).unwrap_or(Reciprocal::ONE);
        self.project_near(p, w, r).unwrap_or_else(|| self.project_as::<false>(p, w, r))
    }

    /// Half the rectangle's width and height in sub-pixels: at most
    /// 4096 * 128 (a [`PixelRect`] is at most `MAX_TARGET_SIZE` wide).
    #[inline(always)]
    fn half_size(&self) -> (u32, u32) {
        (self.rect.width() * (1 << (SUBPIXEL_BITS - 1)), self.rect.height() * (1 << (SUBPIXEL_BITS - 1)))
    }

    /// The rectangle's centre in sub-pixels, `x0 2^8 + half`: below 2^23 in
    /// magnitude for rectangles within +-2^14 pixels.
    #[inline(always)]
    fn centre(&self) -> (i64, i64) {
        let (half_w, half_h) = self.half_size();
        (
            ((self.rect.x0() as i64) << SUBPIXEL_BITS) + half_w as i64,
            ((self.rect.y0() as i64) << SUBPIXEL_BITS) + half_h as i64,
        )
    }

    /// The window vertex `(centre x + dx, centre y - dy)` for snapped
    /// offsets `|dx|, |dy| <= 2^22` (the near forms', which need no clamp:
    /// the [`centre`](Self::centre) is below 2^23), depth clamped to
    /// `[0, 2^32)`.
    #[inline(always)]
    fn near_window(&self, (dx, dy): (i64, i64), depth: i64, inv_w: Reciprocal) -> WindowVertex<0> {
        let (cx, cy) = self.centre();
        WindowVertex {
            x: (cx + dx) as i32,
            y: (cy - dy) as i32,
            depth: Depth(depth.clamp(0, u32::MAX as i64) as u32),
            inv_w,
            varyings: [],
        }
    }

    /// [`project_as`](Self::project_as) for a `w` (clamped, `r = 1/w`) that
    /// is not a power of two (the mantissa `m` below 2^32) nor above 2^59,
    /// and `x, y, z` within NDC +-8 (`|c| <= 8 w`: every vertex on or near
    /// the screen), `None` for others. With `1/w`'s relative error below
    /// 2^-30, `x_ndc = floor(x m / 2^(shift - 40))` is then within
    /// `8 (1 + 2^-30) 2^40 + 1 < 2^43.01` in magnitude and its
    /// product by `half <= 2^19` below 2^63: neither saturates, so both are
    /// single products. The snap is at most 2^22 in magnitude, so the
    /// window coordinates never reach the clamp (see
    /// [`near_window`](Self::near_window); tested equal).
    #[inline(always)]
    fn project_near(&self, p: &DVec4, w: i64, r: Reciprocal) -> Option<WindowVertex<0>> {
        let (x, y, z) = (p.x.to_bits(), p.y.to_bits(), p.z.to_bits());
        // -8w <= c <= 8w, one comparison (8w < 2^62 for the w that pass).
        let w8 = w << 3;
        let near = |c: i64| within_magnitude(c, w8);
        let m = r.mantissa();
        if m >> 32 != 0 || w >> 59 != 0 || !(near(x) & near(y) & near(z)) {
            return None;
        }
        // shift is 95 - (leading zeros of w) in [52, 95] for w >= W_MIN.
        let s = r.shift() - NDC_BITS;
        let (half_w, half_h) = self.half_size();
        let snap =
            |c: i64, half: u32| round_shift_half_even(mul_shift_in_range(c, m as u32, s) * half as i64, NDC_BITS);
        // round(v / 2^k) = (floor(v / 2^(k - 1)) + 1) >> 1, ties up as in
        // `mul_round`: the depths (z + w) / w 2^31 and z / w 2^32, whose
        // doubles are below 2^36 for |z| <= 8 w (and z + w cannot
        // overflow for w < 2^59).
        let round = |c: i64, k: u32| (mul_shift_in_range(c, m as u32, r.shift() - k - 1) + 1) >> 1;
        let depth = match self.clip_space {
            ClipSpace::NegOneToOne => round(z + w, 31),
            ClipSpace::ZeroToOne => round(z, 32),
        };
        Some(self.near_window((snap(x, half_w), snap(y, half_h)), depth, r))
    }

    /// [`project_as`](Self::project_as) for `w = 1` (raw `2^32`) and `x, y,
    /// z` within NDC [-8, 8) (raw `-2^35 <= x, y, z < 2^35`: every vertex of
    /// a 2D or orthographic draw on or near the screen), `None` for others.
    /// There `x 2^8` cannot saturate, nor its product by `half < 2^20`,
    /// whose low 8 bits are zero, so the snap
    /// `round_half_even(x 2^8 half / 2^40)` is `round_half_even(x half /
    /// 2^32)`: one 32 x 64-bit product whose high word is the quotient, at
    /// most 2^22 in magnitude, so the window coordinates never reach
    /// `project_as`'s clamp at +-2^30 (see [`near_window`](Self::near_window);
    /// tested equal).
    #[inline(always)]
    fn project_unit_near(&self, p: &DVec4) -> Option<WindowVertex<0>> {
        let (x, y, z) = (p.x.to_bits(), p.y.to_bits(), p.z.to_bits());
        // -2^35 <= c < 2^35 exactly when c + 2^35 lies in [0, 2^36).
        let near = |c: i64| (c as u64).wrapping_add(1 << 35) < 1 << 36;
        if p.w.to_bits() != 1 << 32 || !(near(x) & near(y) & near(z)) {
            return None;
        }
        let (half_w, half_h) = self.half_size();
        let snap = |c: i64, half: u32| round_shift_half_even(c * half as i64, 32);
        // round((z + w) / 2) (ties up) without overflow, or z.
        let depth = match self.clip_space {
            ClipSpace::NegOneToOne => (z + (1 << 32) + 1) >> 1,
            ClipSpace::ZeroToOne => z,
        };
        Some(self.near_window((snap(x, half_w), snap(y, half_h)), depth, UNIT_W))
    }

    /// [`project`](Self::project) for a `w` (clamped to `W_MIN`) that is 1
    /// when `UNIT`, with `r = 1/w`. Dividing by 1 is exact, so each `UNIT` form equals the
    /// reciprocal's product for `w = 1` (tested): `x 2^40` saturated, and
    /// the depths `round((z + w) / 2)` and `z`.
    #[inline(always)]
    fn project_as<const UNIT: bool>(&self, p: &DVec4, w: i64, r: Reciprocal) -> WindowVertex<0> {
        let (half_w, half_h) = self.half_size();
        // x_ndc = x / w with 40 fractional bits (x and w are both 32.32),
        // then x_ndc * width/2 in sub-pixels (saturating), rounded half to
        // even.
        let snap = |c: i64, half: u32| {
            let ndc = if UNIT { saturating_shl(c, NDC_BITS - 32) } else { r.mul_floor(c, NDC_BITS) };
            round_shift_half_even(saturating_mul_u32(ndc, half), NDC_BITS)
        };
        let dx = snap(p.x.to_bits(), half_w);
        let dy = snap(p.y.to_bits(), half_h);
        let (cx, cy) = self.centre();
        let clamp = |v: i64| v.clamp(i32::MIN as i64 / 2, i32::MAX as i64 / 2) as i32;
        let z = p.z.to_bits();
        let depth = match (self.clip_space, UNIT) {
            (ClipSpace::NegOneToOne, true) => round_shift(z.saturating_add(w), 1),
            (ClipSpace::NegOneToOne, false) => r.mul_round(z.saturating_add(w), 31),
            (ClipSpace::ZeroToOne, true) => z,
            (ClipSpace::ZeroToOne, false) => r.mul_round(z, 32),
        };
        WindowVertex {
            x: clamp(cx + dx),
            y: clamp(cy - dy),
            depth: Depth(depth.clamp(0, u32::MAX as i64) as u32),
            inv_w: r,
            varyings: [],
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::math::Vec4;

    #[test]
    fn ndc_corners_and_centre() {
        let vp = Viewport::new(PixelRect::new(0, 0, 320, 240).unwrap());
        let at =
            |x: f32, y: f32, z: f32, w: f32| vp.project(&ClipVertex::<0>::from_vec4(Vec4::from_f32(x, y, z, w), []));
        let c = at(0.0, 0.0, 0.0, 1.0);
        assert_eq!((c.x, c.y, c.depth), (160 * 256, 120 * 256, Depth(1 << 31)));
        let tl = at(-2.0, 2.0, -2.0, 2.0); // NDC (-1, 1, -1)
        assert_eq!((tl.x, tl.y, tl.depth), (0, 0, Depth::NEAR));
        let br = at(3.0, -3.0, 3.0, 3.0); // NDC (1, -1, 1)
        assert_eq!((br.x, br.y, br.depth), (320 * 256, 240 * 256, Depth::FAR));
        let mut zo = vp;
        zo.clip_space = ClipSpace::ZeroToOne;
        let v = zo.project(&ClipVertex::<0>::from_vec4(Vec4::from_f32(0.0, 0.0, 0.5, 1.0), []));
        assert_eq!(v.depth, Depth(1 << 31));
    }

    #[test]
    fn unit_w_equals_the_reciprocal_products() {
        // The w = 1 forms against the reciprocal's products they replace,
        // from small to saturating coordinates.
        let r = Reciprocal::of(1 << 32).unwrap();
        let mut x = 0x2545_F491_4F6C_DD1Du64;
        let edges =
            [0, 1, -1, 1 << 32, -(1 << 32), (1 << 55) - 1, 1 << 55, -(1 << 55), -(1 << 55) - 1, i64::MAX, i64::MIN];
        for n in 0..60_000 {
            x ^= x << 13;
            x ^= x >> 7;
            x ^= x << 17;
            let c = if n < edges.len() { edges[n] } else { x as i64 >> (x % 60) };
            assert_eq!(saturating_shl(c, NDC_BITS - 32), r.mul_floor(c, NDC_BITS), "{c}");
            assert_eq!(round_shift(c, 1), r.mul_round(c, 31), "{c}");
            assert_eq!(c, r.mul_round(c, 32), "{c}");
        }
        // And whole projections with and without the shortcut.
        for space in [ClipSpace::NegOneToOne, ClipSpace::ZeroToOne] {
            let vp = Viewport { rect: PixelRect::new(-7, 3, 313, 243).unwrap(), clip_space: space };
            let coords = (0..2000i64).map(|k| (k * 0x9E37_79B9) % (3 << 32)).chain(edges);
            for c in coords {
                let p = crate::math::DVec4::new(
                    crate::math::Fx64::from_bits(c),
                    crate::math::Fx64::from_bits(-(c / 3)),
                    crate::math::Fx64::from_bits(c / 5),
                    crate::math::Fx64::from_bits(1 << 32),
                );
                let cv = ClipVertex::<0>::new(p, []);
                let (v, general) =
                    (vp.project(&cv), vp.project_as::<false>(&cv.position, 1 << 32, Reciprocal::of(1 << 32).unwrap()));
                assert_eq!((v.x, v.y, v.depth, v.inv_w), (general.x, general.y, general.depth, general.inv_w));
            }
        }
    }

    #[test]
    fn near_unit_projection_equals_the_unit_one() {
        // Rectangles at the coordinate limits and of the largest size, and
        // coordinates at the edges of the near range, on rounding ties
        // (multiples of 2^31 / half) and at random.
        let mut x = 0x9E37_79B9_7F4A_7C15u64;
        let mut next = || {
            x ^= x << 13;
            x ^= x >> 7;
            x ^= x << 17;
            x
        };
        let m = crate::math::fixed_point::MAX_WINDOW_COORD;
        let sizes = [(1, 1), (320, 240), (4096, 4096), (4095, 1), (7, 4093)];
        let near = (1i64 << 35) - 1;
        let edges = [0, 1, -1, near, -near, near + 1, -near - 1, -near - 2, 1 << 32, -(1 << 32), i64::MAX, i64::MIN];
        for k in 0..200_000 {
            let (w, h) = sizes[k % sizes.len()];
            let corners = [(-m, -m), (m - w, m - h), (0, 0), (-7, 3)];
            let (x0, y0) = if k % 3 == 0 {
                corners[(k / 3) % corners.len()]
            } else {
                ((next() % (2 * m - w) as u64) as i32 - m, (next() % (2 * m - h) as u64) as i32 - m)
            };
            let rect = PixelRect::new(x0, y0, x0 + w, y0 + h).unwrap();
            let space = if k % 2 == 0 { ClipSpace::NegOneToOne } else { ClipSpace::ZeroToOne };
            let vp = Viewport { rect, clip_space: space };
            let half = (w as i64) << 7;
            let mut coord = |n: usize| match (k / 7 + n) % 4 {
                0 => edges[(k + n) % edges.len()],
                // A tie of the snap: c half = (2q + 1) 2^31.
                1 => ((((next() % 1024) as i64 - 512) * 2 + 1) << 31) / half,
                2 => (next() as i64) >> (next() % 64),
                _ => ((next() as i64) >> 28) % (1 << 36),
            };
            let (cx, cy, cz) = (coord(0), coord(1), coord(2));
            let b = crate::math::Fx64::from_bits;
            let cv = ClipVertex::<0>::new(crate::math::DVec4::new(b(cx), b(cy), b(cz), b(1 << 32)), []);
            let unit = vp.project_as::<true>(&cv.position, 1 << 32, UNIT_W);
            let expected = (unit.x, unit.y, unit.depth, unit.inv_w);
            let is_near = |c: i64| (-(1 << 35)..1 << 35).contains(&c);
            match vp.project_unit_near(&cv.position) {
                Some(v) => {
                    assert!(is_near(cx) && is_near(cy) && is_near(cz), "{cx} {cy} {cz}");
                    assert_eq!((v.x, v.y, v.depth, v.inv_w), expected, "{rect:?} {cx} {cy} {cz}");
                }
                None => assert!(!(is_near(cx) && is_near(cy) && is_near(cz)), "{cx} {cy} {cz}"),
            }
            let p = vp.project(&cv);
            assert_eq!((p.x, p.y, p.depth, p.inv_w), expected);
            // Any other w takes the general path.
            for w in [(1 << 32) + 1, (1 << 32) - 1, 1 << 33, 0] {
                let cv = ClipVertex::<0>::new(crate::math::DVec4::new(b(cx), b(cy), b(cz), b(w)), []);
                assert!(vp.project_unit_near(&cv.position).is_none());
            }
        }
        assert_eq!(UNIT_W, Reciprocal::of(1 << 32).unwrap());
    }

    #[test]
    fn near_projection_equals_the_general_one() {
        // w from below W_MIN to i64::MAX (powers of two, which the near form
        // leaves to the general one, included), coordinates at the edges of
        // the near range (|c| / 8 = w) and beyond, in both clip spaces and
        // over rectangles at the limits.
        let mut x = 0x5851_F42D_4C95_7F2Du64;
        let mut next = || {
            x ^= x << 13;
            x ^= x >> 7;
            x ^= x << 17;
            x
        };
        let m = crate::math::fixed_point::MAX_WINDOW_COORD;
        let rects = [(-m, -m, 4096, 4096), (m - 4096, m - 4096, 4096, 4096), (0, 0, 320, 240), (-7, 3, 1, 4095)];
        let w_min = crate::math::wide::widen(crate::clip::W_MIN).to_bits();
        let b = crate::math::Fx64::from_bits;
        let mut near_taken = 0;
        for k in 0..300_000 {
            let (x0, y0, w, h) = rects[k % rects.len()];
            let rect = PixelRect::new(x0, y0, x0 + w, y0 + h).unwrap();
            let space = if k % 2 == 0 { ClipSpace::NegOneToOne } else { ClipSpace::ZeroToOne };
            let vp = Viewport { rect, clip_space: space };
            let r = next();
            let cw = match k % 6 {
                0 => [w_min - 1, w_min, w_min + 1, 1 << 33, (1 << 59) - 1, 1 << 59, i64::MAX, 0][(k / 6) % 8],
                1 => (r >> (r % 64)) as i64,
                2 => (2_684_354_560 + (r % (1 << 30))) as i64, // w near 0.6 .. 0.9
                _ => (r % (1 << 40)) as i64 + (1 << 32),
            };
            let wc = cw.max(w_min);
            let edge = (wc as i128 * 8).min(i64::MAX as i128) as i64;
            // Each coordinate independently: mostly within +-w (depths inside
            // [0, 1], on rounding ties too), else at the edges.
            let mut coord = || {
                let r = next();
                let sign = if r & 1 == 0 { 1 } else { -1 };
                sign * match (r >> 1) % 8 {
                    0 => edge,
                    1 => edge.saturating_add(1),
                    2 => (r >> 4) as i64 % edge.max(1),
                    3 => (r >> (r % 64)) as i64 >> 1,
                    4 => edge - ((r >> 4) % 64) as i64,
                    _ => (r >> 4) as i64 % wc.max(1),
                }
            };
            let (cx, cy, cz) = (coord(), coord(), coord());
            let cv = ClipVertex::<0>::new(crate::math::DVec4::new(b(cx), b(cy), b(cz), b(cw)), []);
            let general = vp.project_as::<false>(&cv.position, wc, Reciprocal::of(wc as u64).unwrap());
            let expected = (general.x, general.y, general.depth, general.inv_w);
            let rc = Reciprocal::of(wc as u64).unwrap();
            let near = |c: i64| c.unsigned_abs() <= edge as u64;
            let is_near = near(cx) && near(cy) && near(cz) && wc < 1 << 59 && rc.mantissa() < 1 << 32;
            let v = vp.project_near(&cv.position, wc, rc);
            assert_eq!(v.is_some(), is_near, "{cx} {cy} {cz} {cw}");
            if let Some(v) = v {
                near_taken += 1;
                assert_eq!((v.x, v.y, v.depth, v.inv_w), expected, "{rect:?} {space:?} {cx} {cy} {cz} {cw}");
            }
            if wc != 1 << 32 {
                let p = vp.project(&cv);
                assert_eq!((p.x, p.y, p.depth, p.inv_w), expected, "{rect:?} {space:?} {cx} {cy} {cz} {cw}");
            }
        }
        // Most cases are near ones.
        assert!(near_taken > 50_000, "{near_taken}");
    }

    #[test]
    fn snapping_rounds_half_to_even() {
        // A 1-pixel-wide viewport: x_ndc * 128 sub-pixels. x_ndc = 1/256
        // gives 0.5 sub-pixel, which rounds to 0; 3/256 gives 1.5 -> 2.
        let vp = Viewport::new(PixelRect::new(0, 0, 1, 1).unwrap());
        let at = |x: f32| vp.project(&ClipVertex::<0>::from_vec4(Vec4::from_f32(x, 0.0, 0.0, 1.0), [])).x;
        assert_eq!(at(1.0 / 256.0), 128);
        assert_eq!(at(3.0 / 256.0), 130);
        assert_eq!(at(-1.0 / 256.0), 128);
        assert_eq!(at(-3.0 / 256.0), 126);
    }
}
