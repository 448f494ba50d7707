//! The benchmark's many-small scene: 20,000 equilateral triangles of area
//! 10 px², one flat colour, no culling, placed by a xorshift32 generator.
//!
//! Per triangle, in this order: `cx = f W`, `cy = f H` (pixels, y down),
//! `theta = 2 pi f`, `z = 1.8 f - 0.9`, where each `f = (x >> 8) / 2^24`
//! takes the next state of `x ^= x << 13; x ^= x >> 17; x ^= x << 5` from
//! seed `0x12345678`. Vertex `k` sits at `(cx + r cos(theta + 2 pi k / 3),
//! cy - r sin(theta + 2 pi k / 3))` with circumradius
//! `r = sqrt(40 / (3 sqrt 3))` and goes to clip space as
//! `(2 px / W - 1, 1 - 2 py / H, z, 1)`.
//!
//! # Integer generation, and why the counts differ from the notes
//! The notes' fragment counts (119,446 at 320x240, 171,611 at 640x480) come
//! from evaluating this in `f32`, whose rounding of `cx`, `r cos(..)` and
//! the clip coordinates decides which pixel centres on the tiny triangles'
//! edges are inside. Here every step is exact integer or 32.32 fixed-point
//! arithmetic (`f W` exactly, the angle by fixel's table-free
//! [`sin_cos_of_wide`], the other two vertices by rotating the first by
//! ±120°, rounding to nearest), so the host, a Cortex-M0 without FPU and a
//! Cortex-M4F compute the same bits. The triangles are the notes'
//! triangles to within about 2^-20 pixel, but a different rounding moves a
//! few edge pixels: with a `u16` or `u32` depth buffer fixel counts 119,449
//! fragments at 320x240 (notes: 119,446), 171,607 at 640x480 (171,611) and
//! 55,911 at 160x120; without depth test 198,944 pixels are covered at
//! 320x240, 10 per triangle on average as the area says (checked by
//! tests/band_scenes.rs).

use crate::math::trig::sin_cos_of_wide;
use crate::math::{DVec4, Fx64};
use crate::vertex::ClipVertex;

/// Triangles in the scene.
pub const TRIANGLES: usize = 20_000;
/// The generator's seed.
pub const SEED: u32 = 0x1234_5678;
/// The triangles' colour `(0x1A, 0x80, 0xFF)`.
pub const COLOR: embedded_graphics_core::pixelcolor::Rgb888 =
    embedded_graphics_core::pixelcolor::Rgb888::new(0x1A, 0x80, 0xFF);

/// `r = sqrt(40 / (3 sqrt 3)) = 2.77452763...` pixels, 32.32.
const RADIUS: i64 = 11_916_505_448;
/// `2 pi`, 32.32.
const TWO_PI: i64 = 26_986_075_409;
/// `cos 120° = -1/2` and `sin 120° = sqrt(3) / 2`, 32.32.
const COS_120: i64 = -(1 << 31);
const SIN_120: i64 = 3_719_550_787;
/// `1.8` and `0.9`, 32.32.
const Z_SCALE: i64 = 7_730_941_133;
const Z_OFFSET: i64 = 3_865_470_566;

/// `a b` for 32.32 values, rounded to nearest (the low 64 bits of
/// `(a b + 2^31) >> 32`): on ARMv6-M from 32-bit halves ([`mul_in_halves`],
/// the same value), elsewhere in `i128`.
fn mul(a: i64, b: i64) -> i64 {
    if cfg!(fixel_no_long_multiply) {
        mul_in_halves(a, b)
    } else {
        ((a as i128 * b as i128 + (1 << 31)) >> 32) as i64
    }
}

/// [`mul`] from 32-bit halves `a = ah 2^32 + al`, `b = bh 2^32 + bl` (`al`,
/// `bl` unsigned): `a b = ah bh 2^64 + (ah bl + al bh) 2^32 + al bl`, so
/// `floor((a b + 2^31) / 2^32) = ah bh 2^32 + ah bl + al bh + floor((al bl +
/// 2^31) / 2^32)`, whose low 64 bits need only the low word of `ah bh`; each
/// product fits its type. On the Cortex-M0, without a long multiply, the
/// `i128` products were about a fifth of the generator (in the firmware
/// 2.66 G instructions a frame, 2.18 G this way); on the Cortex-M4 LLVM's
/// `i128` product by the generator's constants is shorter (this way
/// +10.7 %).
fn mul_in_halves(a: i64, b: i64) -> i64 {
    let (ah, al) = ((a >> 32) as i32, a as u32);
    let (bh, bl) = ((b >> 32) as i32, b as u32);
    let low = ((al as u64 * bl as u64 + (1 << 31)) >> 32) as i64;
    let high = (ah.wrapping_mul(bh) as i64) << 32;
    let mixed = |h: i32, l: u32| h as i64 * l as i64;
    high.wrapping_add(mixed(ah, bl)).wrapping_add(mixed(bh, al)).wrapping_add(low)
}

/// The scene's triangles, in generation order, as clip vertices for a
/// `width x height` frame.
#[derive(Clone, Debug)]
pub struct Triangles {
    state: u32,
    left: usize,
    width: u32,
    height: u32,
}

impl Triangles {
    /// The 20,000 triangles of the scene for a `width x height` frame.
    #[must_use]
    pub const fn new(width: u32, height: u32) -> Self {
        Self {
            state: SEED,
            left: TRIANGLES,
            width: if width == 0 { 1 } else { width },
            height: if height == 0 { 1 } else { height },
        }
    }

    /// The next `f`, as its 24 fractional bits.
    fn next_f(&mut self) -> i64 {
        let mut x = self.state;
        x ^= x << 13;
        x ^= x >> 17;
        x ^= x << 5;
        self.state = x;
        (x >> 8) as i64
    }

    /// Window pixels (32.32) to a clip vertex: `(2 px / W - 1, 1 - 2 py / H, z, 1)`.
    fn clip(&self, px: i64, py: i64, z: i64) -> ClipVertex<0> {
        // Exact quotients rounded to nearest; |2 px| < 2^45 for frames up
        // to 4096 pixels, so nothing overflows.
        let div = |n: i64, d: i64| floor_div_small(2 * n + d, 2 * d);
        let x = div(2 * px, self.width as i64) - (1 << 32);
        let y = (1 << 32) - div(2 * py, self.height as i64);
        let b = Fx64::from_bits;
        ClipVertex::new(DVec4::new(b(x), b(y), b(z), Fx64::ONE), [])
    }
}

/// `floor(n / d)` for `d > 0`, in 16-bit digits when `n` is in [0, 2^48)
/// and `d < 2^16` (three 32-bit divisions: one instruction each on a
/// Cortex-M3 and up, where a 64-bit division is a library call of some
/// hundred instructions); otherwise by `i64` division.
fn floor_div_small(n: i64, d: i64) -> i64 {
    if !(0..1 << 48).contains(&n) || !(1..1 << 16).contains(&d) {
        return n.div_euclid(d.max(1));
    }
    let (n, d) = (n as u64, d as u32);
    let (mut q, mut r) = (0u64, 0u32);
    for shift in [32, 16, 0] {
        // r < d < 2^16, so the partial dividend fits 32 bits.
        let partial = (r << 16) | ((n >> shift) & 0xFFFF) as u32;
        q = (q << 16) | (partial / d) as u64;
        r = partial % d;
    }
    q as i64
}

impl Triangles {
    /// Writes the next triangle into `out`, or returns `false` when all have
    /// been generated: the same vertices as [`next`](Iterator::next), built
    /// in place (a caller filling a batch of vertices saves the copy of the
    /// returned array, a library `memcpy` per triangle on a Cortex-M).
    #[inline]
    pub fn next_into(&mut self, out: &mut [ClipVertex<0>; 3]) -> bool {
        if self.left == 0 {
            return false;
        }
        self.left -= 1;
        // f has 24 fractional bits; f W in 32.32 is exact.
        let cx = self.next_f() * self.width as i64 * (1 << 8);
        let cy = self.next_f() * self.height as i64 * (1 << 8);
        let theta = (self.next_f() * TWO_PI + (1 << 23)) >> 24;
        let z = ((self.next_f() * Z_SCALE + (1 << 23)) >> 24) - Z_OFFSET;
        let (s, c) = sin_cos_of_wide(Fx64::from_bits(theta));
        let (mut s, mut c) = (s.to_bits(), c.to_bits());
        for v in out {
            *v = self.clip(cx + mul(RADIUS, c), cy - mul(RADIUS, s), z);
            // Rotate by 120 degrees: the next vertex.
            (c, s) = (mul(c, COS_120) - mul(s, SIN_120), mul(s, COS_120) + mul(c, SIN_120));
        }
        true
    }
}

impl Iterator for Triangles {
    type Item = [ClipVertex<0>; 3];

    fn next(&mut self) -> Option<Self::Item> {
        let mut out = [ClipVertex::new(DVec4::ZERO, []); 3];
        self.next_into(&mut out).then_some(out)
    }

    fn size_hint(&self) -> (usize, Option<usize>) {
        (self.left, Some(self.left))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn products_in_halves_equal_i128_products() {
        let wide = |a: i64, b: i64| ((a as i128 * b as i128 + (1 << 31)) >> 32) as i64;
        let edges = [0, 1, -1, 1 << 31, -(1 << 31), (1 << 32) - 1, 1 << 32, i64::MAX, i64::MIN, RADIUS, SIN_120];
        for &a in &edges {
            for &b in &edges {
                assert_eq!(mul_in_halves(a, b), wide(a, b), "{a} * {b}");
            }
        }
        let mut rnd = crate::test_rng::xorshift(0x4F6C_DD1D);
        for k in 0..100_000 {
            let x = (rnd(u32::MAX) as u64) << 32 | rnd(u32::MAX) as u64;
            let a = (x as i64) >> (k % 40);
            let b = (x.rotate_left(29) as i64) >> (k % 37);
            assert_eq!(mul_in_halves(a, b), wide(a, b), "{a} * {b}");
            assert_eq!(mul(a, b), wide(a, b));
        }
    }

    #[test]
    fn small_divisions_equal_i64_floor_division() {
        let mut x = 0x9e37_79b9_7f4a_7c15u64;
        for k in 0..20_000 {
            x ^= x << 13;
            x ^= x >> 7;
            x ^= x << 17;
            let n = match k % 4 {
                0 => (x >> 16) as i64,
                1 => (x >> (k % 60)) as i64,
                2 => -((x >> 20) as i64),
                _ => x as i64,
            };
            let d = [1, 2, 241, 321, 8192, 65535, 65536, 1 << 40][k % 8];
            assert_eq!(floor_div_small(n, d), n.div_euclid(d), "{n} / {d}");
        }
        for n in [0, 1, (1 << 48) - 1, 1 << 48, -1] {
            assert_eq!(floor_div_small(n, 640), n.div_euclid(640), "{n}");
        }
    }

    #[test]
    fn generator_follows_the_notes() {
        // First xorshift32 state from the seed, by hand: x ^= x << 13 ...
        let mut x = SEED;
        x ^= x << 13;
        x ^= x >> 17;
        x ^= x << 5;
        let mut t = Triangles::new(320, 240);
        assert_eq!(t.next_f(), (x >> 8) as i64);
        assert_eq!(Triangles::new(320, 240).count(), TRIANGLES);
        // Every triangle is equilateral with circumradius r, centred in the frame.
        for tri in Triangles::new(320, 240).take(200) {
            let p = tri
                .map(|v| ((v.position.x.to_num::<f64>() + 1.0) * 160.0, (1.0 - v.position.y.to_num::<f64>()) * 120.0));
            let (cx, cy) = ((p[0].0 + p[1].0 + p[2].0) / 3.0, (p[0].1 + p[1].1 + p[2].1) / 3.0);
            assert!((0.0..320.0).contains(&cx) && (0.0..240.0).contains(&cy));
            for (x, y) in p {
                let d = ((x - cx).powi(2) + (y - cy).powi(2)).sqrt();
                assert!((d - 2.774_527_633_5).abs() < 1e-6, "{d}");
            }
            let z = tri[0].position.z.to_num::<f64>();
            assert!((-0.9..0.9).contains(&z) && tri.iter().all(|v| v.position.z == tri[0].position.z));
        }
    }
}
