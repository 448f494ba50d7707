//! Inverse square root without division: fast vector normalisation for
//! per-pixel lighting.
//!
//! [`Vec3::try_normalize`] is correctly rounded but divides three times in
//! `i128`, which a Cortex-M does in software. Lighting normalises several
//! vectors per pixel (Phong shading: the interpolated normal, the light and
//! half vectors), so this module computes `1 / sqrt(s)` for a squared length
//! `s` by a table seed and Newton's iteration, using only `u64` multiplies
//! and shifts, and scales each component by it.
//!
//! For `s` (a 32.32 value, e.g. [`Vec3::length_squared_wide`]) write
//! `s = m 2^(2t)` with `2^30 <= m < 2^32` (an even shift, so the root is
//! exact). `Y = 2^46 / sqrt(m)` lies in `(2^30, 2^31]` and
//!
//! ```text
//! 1 / sqrt(s / 2^32) = Y / 2^(30 + t)
//! ```
//!
//! `Y` starts from a 192-entry table (768 bytes) indexed by the top bits of
//! `m` (midpoint seeds, relative error below 2^-8, computed at compile time
//! with [`isqrt_u64`]) and takes two Newton steps `y <- y (3 - m y^2) / 2`,
//! each squaring the relative error (times 1.5): about 2^-30 after both,
//! the same as the truncation of the 30-bit arithmetic.
//!
//! **Measured error** (test `normalize_error_is_measured`, vectors of every
//! magnitude from 2^-16 to 2^14): every component of [`normalize`] is within
//! 0.5 of a 16.16 step of the exact `v / |v|` plus 2^-28 (a correctly
//! rounded result is within 0.5), and [`normalize_and_length`]'s length
//! within 0.5 steps plus 2^-28 relative.

use super::fixed_point::{isqrt_u64, round_shift, saturate_i32, Fx};
use super::vec::Vec3;

/// Number of seeds: `m >> 24` ranges over `64..256`.
const SEED_COUNT: usize = 192;

/// `2^46 / sqrt(mid)` for the midpoint `mid` of each seed interval.
const SEEDS: [u32; SEED_COUNT] = build_seeds();

const fn build_seeds() -> [u32; SEED_COUNT] {
    let mut t = [0u32; SEED_COUNT];
    let mut i = 0;
    while i < SEED_COUNT {
        let mid = (((i as u64) + 64) << 24) + (1 << 23);
        // isqrt(mid 2^32) = sqrt(mid) 2^16, so 2^62 / it = 2^46 / sqrt(mid).
        t[i] = ((1u64 << 62) / isqrt_u64(mid << 32)) as u32;
        i += 1;
    }
    t
}

/// `1 / sqrt(s / 2^32)` for a 32.32 value `s > 0`, as `(Y, m, t)` with
/// `1/sqrt = Y / 2^(30 + t)`, `s = m 2^(2t)`, `t` in `[-15, 16]`.
#[inline]
fn rsqrt_parts(s: u64) -> Option<(u64, u64, i32)> {
    if s == 0 {
        return None;
    }
    let bits = 64 - s.leading_zeros() as i32; // 1..=64
                                              // 2t = bits - 32 or bits - 31, whichever is even.
    let two_t = (bits - 31) & !1;
    let m = if two_t >= 0 { s >> two_t } else { s << (-two_t) };
    let t = two_t / 2;
    // m in [2^30, 2^32): the seed index is m >> 24 - 64 in 0..192.
    let idx = ((m >> 24) as usize).saturating_sub(64).min(SEED_COUNT - 1);
    let mut y = SEEDS[idx] as u64;
    let m30 = m >> 2; // m / 2^32 in 0.30
    for _ in 0..2 {
        let y2 = (y * y) >> 30; // y^2 in 2.30, < 2^32
        let p = (m30 * y2) >> 30; // m y^2 in 0.30, close to 2^30
        y = (y * (3u64 << 30).saturating_sub(p)) >> 31;
    }
    Some((y, m, t))
}

/// `1 / sqrt(x)` for `x > 0`, saturating at the top of the [`Fx`] range;
/// `None` for `x <= 0`. Relative error below 2^-28 before the final rounding.
#[must_use]
pub fn inv_sqrt(x: Fx) -> Option<Fx> {
    if x.to_bits() <= 0 {
        return None;
    }
    let (y, _, t) = rsqrt_parts((x.to_bits() as u64) << 16)?;
    // Raw result = 2^16 Y / 2^(30 + t).
    Some(Fx::from_bits(saturate_i32(round_shift(y as i64, (14 + t) as u32))))
}

/// `v / |v|` by [`inv_sqrt`]'s method, or `None` for the zero vector. See the
/// module docs for the measured error (0.5 steps plus 2^-28 per component).
#[must_use]
pub fn normalize(v: Vec3) -> Option<Vec3> {
    normalize_and_length(v).map(|(n, _)| n)
}

/// `v / |v|`, or zero for the zero vector.
#[must_use]
pub fn normalize_or_zero(v: Vec3) -> Vec3 {
    normalize(v).unwrap_or(Vec3::ZERO)
}

/// `(v / |v|, |v|)` from one inverse square root (the light vector and the
/// distance of a point light), or `None` for the zero vector. The length
/// saturates at the top of the [`Fx`] range.
#[must_use]
pub fn normalize_and_length(v: Vec3) -> Option<(Vec3, Fx)> {
    let (y, m, t) = rsqrt_parts(v.length_squared_wide())?;
    let shift = (30 + t) as u32; // 15..=46
                                 // |c_raw| <= 2^31 and Y <= 2^31: the product fits an i64.
    let scale = |c: Fx| Fx::from_bits(saturate_i32(round_shift(c.to_bits() as i64 * y as i64, shift)));
    // |v| = s / sqrt(s) = m 2^(2t) Y / 2^(30 + t) / 2^32 * 2^16 (raw) = m Y 2^t / 2^46.
    let len = round_shift(((m * y) >> 1) as i64, (45 - t) as u32);
    Some((Vec3::new(scale(v.x), scale(v.y), scale(v.z)), Fx::from_bits(saturate_i32(len))))
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::vec::Vec;

    fn xorshift(s: &mut u32) -> u32 {
        *s ^= *s << 13;
        *s ^= *s >> 17;
        *s ^= *s << 5;
        *s
    }

    fn test_vectors() -> Vec<Vec3> {
        let mut s = 0x9E37_79B9u32;
        let mut out = Vec::new();
        for k in 0..4000 {
            // Magnitudes from 2^-16 to 2^14.
            let mag_bits = (k % 31) as u32;
            let mut c = || {
                let r = xorshift(&mut s) as i64;
                let lim = 1i64 << mag_bits;
                Fx::from_bits(((r % (2 * lim + 1)) - lim) as i32)
            };
            out.push(Vec3::new(c(), c(), c()));
        }
        out.extend([
            Vec3::X,
            -Vec3::Z,
            Vec3::new(Fx::MAX, Fx::MAX, Fx::MAX),
            Vec3::new(Fx::from_bits(1), Fx::ZERO, Fx::ZERO),
        ]);
        out
    }

    #[test]
    fn normalize_error_is_measured() {
        let step = 2f64.powi(-16);
        let (mut worst, mut worst_len) = (0f64, 0f64);
        for v in test_vectors() {
            let f = v.to_array().map(|c| c.to_num::<f64>());
            let len = (f[0] * f[0] + f[1] * f[1] + f[2] * f[2]).sqrt();
            let Some((n, l)) = normalize_and_length(v) else {
                assert_eq!(v, Vec3::ZERO);
                continue;
            };
            for (c, e) in n.to_array().iter().zip(f.iter()) {
                worst = worst.max((c.to_num::<f64>() - e / len).abs() / step);
            }
            if len < 32767.0 {
                worst_len = worst_len.max((l.to_num::<f64>() - len).abs() / step - len * 2f64.powi(-28) / step);
            }
        }
        std::println!("normalize: max component error {worst:.4} steps; length error {worst_len:.4} steps + 2^-28 rel");
        assert!(worst <= 0.5 + 2f64.powi(-12), "{worst}");
        assert!(worst_len <= 0.5 + 2f64.powi(-12), "{worst_len}");
    }

    #[test]
    fn scalar_inverse_square_root() {
        assert_eq!(inv_sqrt(Fx::ZERO), None);
        assert_eq!(inv_sqrt(Fx::from_num(-1)), None);
        assert_eq!(inv_sqrt(Fx::from_num(4)), Some(Fx::from_num(0.5)));
        assert_eq!(inv_sqrt(Fx::from_num(0.25)), Some(Fx::from_num(2)));
        assert_eq!(inv_sqrt(Fx::from_bits(1)), Some(Fx::from_num(256)));
        for raw in (1..i32::MAX).step_by(104_729) {
            let x = Fx::from_bits(raw);
            let e = 1.0 / x.to_num::<f64>().sqrt();
            let got = inv_sqrt(x).unwrap().to_num::<f64>();
            assert!((got - e).abs() <= 2f64.powi(-17) + e * 2f64.powi(-28), "{x}: {got} vs {e}");
        }
    }

    #[test]
    fn agrees_with_the_exact_normalisation() {
        assert_eq!(normalize(Vec3::ZERO), None);
        assert_eq!(normalize_or_zero(Vec3::ZERO), Vec3::ZERO);
        assert_eq!(normalize(Vec3::from_f32(3.0, 0.0, 4.0)), Some(Vec3::from_f32(0.6, 0.0, 0.8)));
        assert_eq!(normalize_and_length(Vec3::from_f32(0.0, -12.0, 0.0)), Some((-Vec3::Y, Fx::from_num(12))));
        let mut differ = 0;
        for v in test_vectors() {
            let (a, b) = (normalize(v), v.try_normalize());
            if let (Some(a), Some(b)) = (a, b) {
                let d = (a - b).to_array().iter().map(|c| c.to_bits().abs()).max().unwrap_or(0);
                assert!(d <= 1, "{v:?}");
                differ += (d > 0) as u32;
            }
        }
        assert!(differ < 100, "{differ} of 4004 differ from the exact normalisation by one step");
    }
}
