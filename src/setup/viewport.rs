//! The perspective divide and viewport transform (lecture 4, "vertex
//! post-processing"): clip space to snapped window coordinates.

use super::WindowVertex;
use crate::math::fixed_point::{round_shift, round_shift_half_even, SUBPIXEL_BITS};
use crate::math::wide_mul::saturating_mul_u32;
use crate::math::Reciprocal;
use crate::target::{Depth, PixelRect};
use crate::vertex::ClipVertex;

/// Fractional bits of NDC coordinates in the divide.
const NDC_BITS: u32 = 40;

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
        let w = v.position.w.to_bits().max(crate::math::wide::widen(crate::clip::W_MIN).to_bits());
        // w = 1 (every orthographic or 2D draw) takes a copy in which the
        // products by 1/w are shifts; the general copy is unchanged.
        if w == 1 << 32 {
            self.project_as::<true, N>(v, w)
        } else {
            self.project_as::<false, N>(v, w)
        }
    }

    /// [`project`](Self::project) for a `w` (clamped to `W_MIN`) that is 1
    /// when `UNIT`. Dividing by 1 is exact, so each `UNIT` form equals the
    /// reciprocal's product for `w = 1` (tested): `x 2^40` saturated, and
    /// the depths `round((z + w) / 2)` and `z`.
    #[inline(always)]
    fn project_as<const UNIT: bool, const N: usize>(&self, v: &ClipVertex<N>, w: i64) -> WindowVertex<N> {
        let p = v.position;
        let r = Reciprocal::of(w as u64).unwrap_or(Reciprocal::ONE);
        // width/2 and height/2 in sub-pixels: at most 4096 * 128 (a
        // PixelRect is at most MAX_TARGET_SIZE wide), so a u32.
        let half_w = self.rect.width() * (1 << (SUBPIXEL_BITS - 1));
        let half_h = self.rect.height() * (1 << (SUBPIXEL_BITS - 1));
        // x_ndc = x / w with 40 fractional bits (x and w are both 32.32),
        // then x_ndc * width/2 in sub-pixels (saturating), rounded half to
        // even.
        let snap = |c: i64, half: u32| {
            let ndc = if UNIT { saturating_shl(c, NDC_BITS - 32) } else { r.mul_floor(c, NDC_BITS) };
            round_shift_half_even(saturating_mul_u32(ndc, half), NDC_BITS)
        };
        let dx = snap(p.x.to_bits(), half_w);
        let dy = snap(p.y.to_bits(), half_h);
        let cx = ((self.rect.x0() as i64) << SUBPIXEL_BITS) + half_w as i64;
        let cy = ((self.rect.y0() as i64) << SUBPIXEL_BITS) + half_h as i64;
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
            varyings: v.varyings,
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
                let (v, general) = (vp.project(&cv), vp.project_as::<false, 0>(&cv, 1 << 32));
                assert_eq!((v.x, v.y, v.depth, v.inv_w), (general.x, general.y, general.depth, general.inv_w));
            }
        }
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
