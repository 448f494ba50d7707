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
#[inline(always)]
#[must_use]
pub fn bilinear(c: [Rgba8888; 4], a: u32, b: u32) -> Rgba8888 {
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
