//! Value noise in fixed point: a smooth pseudo-random function of a 3D
//! point for procedural textures (lecture 8, "write a function
//! F(p) -> colour").
//!
//! Every integer lattice point gets a pseudo-random value in [0, 1) from an
//! integer hash of its coordinates and a seed; between lattice points the
//! values are blended trilinearly with the smoothstep weight
//! `f(t) = t^2 (3 - 2 t)`, so the noise is continuous with a continuous
//! gradient. [`fractal`] sums octaves `noise(2^k p) / 2^k`. All arithmetic
//! is integer (0.16 fractions, `i64` products): the same bits on every
//! target.

use crate::math::{Fx, Vec3};

/// A 32-bit hash of lattice point `(x, y, z)` and `seed` (multiply and
/// xor-shift mixing; every input bit affects every output bit).
#[inline]
#[must_use]
pub const fn lattice_hash(x: i32, y: i32, z: i32, seed: u32) -> u32 {
    let mut h = seed
        ^ (x as u32).wrapping_mul(0x8DA6_B343)
        ^ (y as u32).wrapping_mul(0xD816_3841)
        ^ (z as u32).wrapping_mul(0xCB1A_B31F);
    h ^= h >> 15;
    h = h.wrapping_mul(0x2C1B_3C6D);
    h ^= h >> 12;
    h = h.wrapping_mul(0x297A_2D39);
    h ^= h >> 15;
    h
}

/// `t^2 (3 - 2 t)` for `t` in 0.16 (0..=65536), in 0.16.
#[inline(always)]
const fn smoothstep(t: i64) -> i64 {
    let t2 = (t * t) >> 16;
    (t2 * ((3 << 16) - 2 * t)) >> 16
}

/// `a + (b - a) f` in 0.16.
#[inline(always)]
const fn mix(a: i64, b: i64, f: i64) -> i64 {
    a + (((b - a) * f) >> 16)
}

/// Value noise at `p` (lattice spacing 1) in [0, 1), with `seed` choosing
/// the pattern. Coordinates wrap at +-2^15 (the [`Fx`] range), so the
/// pattern repeats every 65536 units.
#[must_use]
pub fn value_noise(p: Vec3, seed: u32) -> Fx {
    let split = |v: Fx| ((v.to_bits() >> 16), (v.to_bits() & 0xFFFF) as i64);
    let ((ix, fx), (iy, fy), (iz, fz)) = (split(p.x), split(p.y), split(p.z));
    let (wx, wy, wz) = (smoothstep(fx), smoothstep(fy), smoothstep(fz));
    let v = |dx: i32, dy: i32, dz: i32| {
        (lattice_hash(ix.wrapping_add(dx), iy.wrapping_add(dy), iz.wrapping_add(dz), seed) >> 16) as i64
    };
    let x00 = mix(v(0, 0, 0), v(1, 0, 0), wx);
    let x10 = mix(v(0, 1, 0), v(1, 1, 0), wx);
    let x01 = mix(v(0, 0, 1), v(1, 0, 1), wx);
    let x11 = mix(v(0, 1, 1), v(1, 1, 1), wx);
    let r = mix(mix(x00, x10, wy), mix(x01, x11, wy), wz);
    Fx::from_bits(r.clamp(0, 0xFFFF) as i32)
}

/// Fractal (multi-octave) value noise in [0, 1): `sum_k noise(2^k p) /
/// 2^k` for `k = 0..octaves` (1..=8, clamped), divided by the sum of the
/// amplitudes; each octave has its own seed.
#[must_use]
pub fn fractal(p: Vec3, seed: u32, octaves: u8) -> Fx {
    let n = octaves.clamp(1, 8) as u32;
    let mut sum = 0i64;
    let mut norm = 0i64;
    for k in 0..n {
        // p * 2^k, wrapping like value_noise's lattice.
        let scale = |v: Fx| Fx::from_bits(v.to_bits().wrapping_shl(k));
        let q = Vec3::new(scale(p.x), scale(p.y), scale(p.z));
        let amp = 1i64 << (8 - k);
        sum += value_noise(q, seed.wrapping_add(k.wrapping_mul(0x9E37_79B9))).to_bits() as i64 * amp;
        norm += amp;
    }
    Fx::from_bits((sum / norm) as i32)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn lattice_points_take_their_hash_and_the_noise_is_continuous() {
        for (x, y, z) in [(0, 0, 0), (3, -7, 12), (-100, 5, 1)] {
            let p = Vec3::new(Fx::from_num(x), Fx::from_num(y), Fx::from_num(z));
            assert_eq!(value_noise(p, 42).to_bits() as u32, lattice_hash(x, y, z, 42) >> 16);
        }
        // Neighbouring samples 2^-16 apart differ by at most a couple of
        // 0.16 steps (the smoothstep slope is at most 1.5 per axis).
        let mut prev = value_noise(Vec3::ZERO, 7);
        for k in 1..200_000 {
            let p = Vec3::new(Fx::from_bits(k), Fx::from_bits(k / 3), Fx::from_bits(-k / 7));
            let n = value_noise(p, 7);
            assert!((n.to_bits() - prev.to_bits()).abs() <= 6, "jump at {k}");
            prev = n;
        }
    }

    #[test]
    fn range_and_seeds() {
        let mut lo = i32::MAX;
        let mut hi = i32::MIN;
        for k in 0..5000 {
            let p = Vec3::new(Fx::from_bits(k * 977), Fx::from_bits(k * 131), Fx::from_bits(k * 17));
            let f = fractal(p, 1, 4).to_bits();
            lo = lo.min(f);
            hi = hi.max(f);
        }
        assert!(lo >= 0 && hi < 1 << 16 && hi - lo > 30_000, "{lo}..{hi}");
        let p = Vec3::new(Fx::from_num(0.5), Fx::from_num(0.25), Fx::ZERO);
        assert_ne!(value_noise(p, 1), value_noise(p, 2));
        assert_eq!(lattice_hash(1, 2, 3, 4), lattice_hash(1, 2, 3, 4));
    }
}
