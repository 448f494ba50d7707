//! Texture filters: nearest and bilinear reconstruction within a level,
//! and the blend between two mip levels (lecture 9, "anti-aliasing
//! textures": return an average of the texture around the point).
//!
//! Texel `i` covers `[i, i + 1)` in texel space and has its centre at
//! `i + 0.5`. With `s = u * size`:
//!
//! - nearest takes texel `floor(s)`;
//! - bilinear takes `i0 = floor(s - 0.5)` and `i0 + 1` with weights
//!   `1 - a` and `a`, `a = frac(s - 0.5)`, on each axis (each neighbour
//!   through the addressing mode), and blends the four texels with weights
//!   `(1 - a)(1 - b), a (1 - b), (1 - a) b, a b`.
//!
//! Weights have [`WEIGHT_BITS`] = 8 fractional bits (`a` in 0..=255 out of
//! 256, truncated from the 16 of [`Fx`]); the four products sum to exactly
//! 2^16 and each channel is rounded once, to nearest.

use super::address::Axis;
use crate::color::Rgba8888;
use crate::math::wide_mul::widening_mul;
use crate::math::Fx;

/// Fractional bits of filter weights.
pub const WEIGHT_BITS: u32 = 8;

/// One weight unit: a weight of 1.0.
pub const WEIGHT_ONE: u32 = 1 << WEIGHT_BITS;

/// How texels are reconstructed within one mip level.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub enum Filter {
    /// The texel containing the sample point.
    #[default]
    Nearest,
    /// Bilinear: the four texels whose centres surround the point, weighted
    /// by distance.
    Linear,
}

/// How mip levels are used when the texture is minified.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub enum MipFilter {
    /// Always the base level (no mipmapping: minified textures alias).
    #[default]
    None,
    /// The level nearest to the level of detail.
    Nearest,
    /// The two levels around the level of detail, blended linearly
    /// (trilinear filtering with [`Filter::Linear`]).
    Linear,
}

/// `floor(u * size)`: the texel of nearest sampling. `|u| < 2^15` and
/// `size <= 2^12` keep the result within +-2^27.
#[inline(always)]
#[must_use]
pub fn nearest_texel(u: Fx, size: u32) -> i32 {
    ((u.to_bits() as i64 * size as i64) >> 16) as i32
}

/// `(i0, a)`: the lower neighbour `floor(u * size - 0.5)` and the weight
/// of the upper one, in 1/256.
#[inline(always)]
#[must_use]
pub fn linear_texels(u: Fx, size: u32) -> (i32, u32) {
    linear_split(u.to_bits() as i64 * size as i64)
}

/// [`linear_texels`] of the product `s = u size` (16.16).
#[inline(always)]
fn linear_split(s: i64) -> (i32, u32) {
    let s = s - (1 << 15);
    ((s >> 16) as i32, ((s >> (16 - WEIGHT_BITS)) as u32) & (WEIGHT_ONE - 1))
}

/// `u` times the size of `axis`, which is at most [`MAX_TEXTURE_SIZE`]
/// and so fits an `i32`: an `i32` product, one `smull` on a Cortex-M4
/// where the `u32` size's mixed-sign `i64` product is three multiplies
/// (measured: textured-nearest -0.8 %, bilinear -0.6 %).
///
/// [`MAX_TEXTURE_SIZE`]: super::MAX_TEXTURE_SIZE
#[inline(always)]
fn scaled_on(u: Fx, axis: Axis) -> i64 {
    widening_mul(u.to_bits(), axis.size() as i32)
}

/// [`nearest_texel`] on `axis` (the same value, in `i32` products).
#[inline(always)]
pub(crate) fn nearest_texel_on(u: Fx, axis: Axis) -> i32 {
    (scaled_on(u, axis) >> 16) as i32
}

/// [`linear_texels`] on `axis` (the same value, in `i32` products).
#[inline(always)]
pub(crate) fn linear_texels_on(u: Fx, axis: Axis) -> (i32, u32) {
    linear_split(scaled_on(u, axis))
}

/// The bilinear blend of `[c00, c10, c01, c11]` (`c10` is the right
/// neighbour, `c01` the one below) with weights `a` (x) and `b` (y) in
/// 1/256: each channel `round(sum w_ij c_ij / 2^16)` with
/// `w = (256 - a)(256 - b), a (256 - b), (256 - a) b, a b` (summing to
/// 2^16), rounded once.
/// Weights above 256 count as 256.
#[inline(always)]
#[must_use]
pub fn bilinear(c: [Rgba8888; 4], a: u32, b: u32) -> Rgba8888 {
    #[cfg(target_pointer_width = "64")]
    return bilinear_in_lanes(c, a, b);
    #[cfg(not(target_pointer_width = "64"))]
    return bilinear_per_channel(c, a, b);
}

/// [`bilinear`] one channel at a time: sixteen products.
#[inline(always)]
#[cfg_attr(target_pointer_width = "64", allow(dead_code))]
fn bilinear_per_channel(c: [Rgba8888; 4], a: u32, b: u32) -> Rgba8888 {
    let (a, b) = (a.min(WEIGHT_ONE), b.min(WEIGHT_ONE));
    let (ia, ib) = (WEIGHT_ONE - a, WEIGHT_ONE - b);
    let w = [ia * ib, a * ib, ia * b, a * b];
    let ch = |k: usize| -> u8 {
        let mut s = 1u32 << 15;
        for (t, w) in c.iter().zip(w) {
            s += w * [t.r, t.g, t.b, t.a][k] as u32;
        }
        (s >> 16) as u8
    };
    Rgba8888::new(ch(0), ch(1), ch(2), ch(3))
}

/// [`bilinear`] with the four channels in the lanes of a `u64`, for
/// 64-bit targets: the same sum `sum w_ij c_ij = (256 - b) top + b bottom`
/// with `top = (256 - a) c00 + a c10` (and `bottom` likewise), the rows in
/// 16-bit lanes (each at most 256 * 255 < 2^16, so no carry crosses a
/// lane) and the columns in 32-bit ones (below 2^24): eight products.
#[inline(always)]
#[cfg_attr(not(target_pointer_width = "64"), allow(dead_code))]
fn bilinear_in_lanes(c: [Rgba8888; 4], a: u32, b: u32) -> Rgba8888 {
    // Red, blue, green, alpha in lanes 0..4: the texel's bytes 0 and 2,
    // then 1 and 3 (two masks and shifts).
    let lanes = |t: Rgba8888| t.r as u64 | (t.b as u64) << 16 | (t.g as u64) << 32 | (t.a as u64) << 48;
    let (a, b) = (a.min(WEIGHT_ONE) as u64, b.min(WEIGHT_ONE) as u64);
    let (ia, ib) = (WEIGHT_ONE as u64 - a, WEIGHT_ONE as u64 - b);
    let top = ia * lanes(c[0]) + a * lanes(c[1]);
    let bottom = ia * lanes(c[2]) + a * lanes(c[3]);
    // Lanes 0 and 2 (red, green), or 1 and 3 (blue, alpha), widened to 32
    // bits, blended and rounded.
    const EVEN: u64 = 0x0000_FFFF_0000_FFFF;
    let column = |shift: u32| ib * ((top >> shift) & EVEN) + b * ((bottom >> shift) & EVEN) + (1 << 15 | 1 << 47);
    let (rg, ba) = (column(0), column(16));
    Rgba8888::new((rg >> 16) as u8, (rg >> 48) as u8, (ba >> 16) as u8, (ba >> 48) as u8)
}

/// `c0 (1 - t) + c1 t` with `t` in 1/256, each channel rounded to nearest
/// (the blend between two mip levels).
#[inline(always)]
#[must_use]
pub fn lerp(c0: Rgba8888, c1: Rgba8888, t: u32) -> Rgba8888 {
    let t = t.min(WEIGHT_ONE);
    let ch = |x: u8, y: u8| ((x as u32 * (WEIGHT_ONE - t) + y as u32 * t + (WEIGHT_ONE / 2)) >> WEIGHT_BITS) as u8;
    Rgba8888::new(ch(c0.r, c1.r), ch(c0.g, c1.g), ch(c0.b, c1.b), ch(c0.a, c1.a))
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The lane form of the blend equals the per-channel one for every
    /// pair of weights (and weights past 256), on random and extreme texels.
    #[test]
    fn bilinear_in_lanes_equals_per_channel() {
        let mut rnd = crate::test_rng::xorshift(0x6C8E_9CF5);
        let color = |v: u32| Rgba8888::new(v as u8, (v >> 8) as u8, (v >> 16) as u8, (v >> 24) as u8);
        let extremes = [[0u32; 4], [u32::MAX; 4], [u32::MAX, 0, 0, u32::MAX], [0, u32::MAX, u32::MAX, 0]];
        let weights = (0..=257u32).flat_map(|a| (0..=257u32).map(move |b| (a, b))).chain([(u32::MAX, 1000)]);
        for (a, b) in weights {
            for c in extremes.into_iter().chain((0..4).map(|_| [0; 4].map(|_| rnd(u32::MAX)))) {
                let c = c.map(color);
                assert_eq!(bilinear_in_lanes(c, a, b), bilinear_per_channel(c, a, b), "{c:?} {a} {b}");
            }
        }
    }

    #[test]
    fn texel_coordinates_on_an_axis_are_the_general_ones() {
        // Every axis size, each with u at the ends of the Fx range, around
        // 0 and 1, and random.
        let mut rnd = crate::test_rng::xorshift(0xA815_0001);
        let edges = [i32::MIN, i32::MIN + 1, -(1 << 16), -1, 0, 1, 1 << 15, (1 << 16) - 1, 1 << 16, i32::MAX];
        for size in 1..=super::super::MAX_TEXTURE_SIZE {
            let axis = Axis::new(size);
            for k in 0..30 {
                let u = Fx::from_bits(if k < edges.len() { edges[k] } else { rnd(u32::MAX) as i32 >> rnd(24) });
                assert_eq!(nearest_texel_on(u, axis), nearest_texel(u, size), "{u} {size}");
                assert_eq!(linear_texels_on(u, axis), linear_texels(u, size), "{u} {size}");
            }
        }
    }

    #[test]
    fn texel_coordinates() {
        let f = Fx::from_num;
        assert_eq!(nearest_texel(f(0.999), 4), 3);
        assert_eq!(nearest_texel(f(-0.001), 4), -1);
        assert_eq!(nearest_texel(f(1.0), 256), 256);
        // Centre of texel 1 of 4 (s = 1.5): exactly on texel 1, weight 0.
        assert_eq!(linear_texels(f(0.375), 4), (1, 0));
        // Between centres 1 and 2 (s = 2.0): half and half.
        assert_eq!(linear_texels(f(0.5), 4), (1, 128));
        assert_eq!(linear_texels(f(0.0), 4), (-1, 128));
        assert_eq!(linear_texels(f(-0.25), 2), (-1, 0));
    }

    #[test]
    fn blends_round_to_nearest() {
        let (k, w) = (Rgba8888::new(0, 0, 0, 0), Rgba8888::new(255, 255, 255, 255));
        assert_eq!(bilinear([k, w, k, w], 128, 77), Rgba8888::new(128, 128, 128, 128));
        assert_eq!(bilinear([w, k, k, k], 0, 0), w);
        assert_eq!(bilinear([k, w, w, w], 255, 255), Rgba8888::new(255, 255, 255, 255));
        assert_eq!(bilinear([k, Rgba8888::new(3, 0, 0, 0), k, k], 128, 0).r, 2); // 1.5 rounds up
        assert_eq!(lerp(k, w, 64), Rgba8888::new(64, 64, 64, 64)); // 63.75
        assert_eq!(lerp(k, w, 300), w);
    }
}
