//! Widening products without 128-bit multiplies on 32-bit targets.
//!
//! Matrix rows and reciprocal products need more than 64 bits in between
//! (a 32.32 entry times a 16.16 coordinate has 48 fractional bits and up to
//! 96 significant ones). On a 64-bit host `i128` arithmetic is a few
//! instructions; on a Cortex-M it is not, so there the same exact values are
//! computed from 32-bit halves with 32x32->64-bit products (`smull`,
//! `umull`). Both forms are exact, so they agree bit for bit; the tests run
//! the 32-bit form on the host against the `i128` one.

use super::fixed_point::round_shift_i128;
use super::wide::saturate_i64;

/// `sum(a[i] * b[i])` over four terms, divided by 2^16 and rounded to
/// nearest (ties towards +inf), saturated to `i64`.
#[inline]
#[must_use]
pub(crate) fn dot4_shr16(a: [i64; 4], b: [i32; 4]) -> i64 {
    #[cfg(target_pointer_width = "64")]
    {
        dot4_shr16_i128(a, b)
    }
    #[cfg(not(target_pointer_width = "64"))]
    {
        dot4_shr16_halves(a, b)
    }
}

/// The reference: exact in `i128`.
#[inline]
pub(crate) fn dot4_shr16_i128(a: [i64; 4], b: [i32; 4]) -> i64 {
    let mut acc = 0i128;
    for k in 0..4 {
        acc += a[k] as i128 * b[k] as i128;
    }
    saturate_i64(round_shift_i128(acc, 16))
}

/// The same from 32-bit halves: `a = ah 2^32 + al` gives
/// `sum a b = 2^32 sum(ah b) + sum(al b)`; the low products (below 2^63
/// each) are split at bit 16 so their sums cannot overflow.
#[inline]
#[cfg_attr(target_pointer_width = "64", allow(dead_code))]
pub(crate) fn dot4_shr16_halves(a: [i64; 4], b: [i32; 4]) -> i64 {
    let mut high = 0i64; // sum ah b, each term below 2^62 in magnitude
    let mut mid = 0i64; // sum (al b) >> 16
    let mut low = 0i64; // sum (al b) & 0xFFFF
    let mut overflow = false;
    for k in 0..4 {
        let ah = (a[k] >> 32) as i32;
        let (h, o) = high.overflowing_add(ah as i64 * b[k] as i64);
        high = h;
        overflow |= o;
        let p = (a[k] as u32 as i64) * b[k] as i64; // |p| < 2^63
        mid += p >> 16;
        low += p & 0xFFFF;
    }
    if overflow {
        return dot4_shr16_i128(a, b);
    }
    // 2^32 high + 2^16 mid + low, + 2^15, >> 16.
    let v = ((high as i128) << 16) + mid as i128 + ((low + (1 << 15)) >> 16) as i128;
    saturate_i64(v)
}

/// `floor(y m / 2^s)` (or rounded to nearest, ties towards +inf, when
/// `round`), saturated to `i64`, for `0 < m <= 2^32` and any shift `s`
/// (negative: a left shift).
#[inline]
#[must_use]
pub(crate) fn mul_shift(y: i64, m: u64, s: i32, round: bool) -> i64 {
    #[cfg(target_pointer_width = "64")]
    {
        mul_shift_i128(y, m, s, round)
    }
    #[cfg(not(target_pointer_width = "64"))]
    {
        mul_shift_halves(y, m, s, round)
    }
}

/// The reference: exact in `i128`.
#[inline]
pub(crate) fn mul_shift_i128(y: i64, m: u64, s: i32, round: bool) -> i64 {
    let p = y as i128 * m as i128;
    if s >= 32 && m <= 1 << 32 {
        // |p| < 2^95, so p >> 32 (and any further shift) fits an i64: no
        // saturation. The rounding bias 2^(s-1) cannot overflow either.
        let p = if round { p + (1i128 << (s - 1)) } else { p };
        return (p >> s.min(127)) as i64;
    }
    let v = if s > 0 {
        let s = s as u32;
        if round {
            round_shift_i128(p, s)
        } else {
            p >> s
        }
    } else if s > -64 {
        let s = (-s) as u32;
        if p.unsigned_abs() >> (126 - s) != 0 {
            if p < 0 {
                i128::MIN
            } else {
                i128::MAX
            }
        } else {
            p << s
        }
    } else if p == 0 {
        0
    } else if p < 0 {
        i128::MIN
    } else {
        i128::MAX
    };
    saturate_i64(v)
}

/// The same from 32-bit halves for the common case `32 <= s <= 95`:
/// `y m = 2^32 A + B` with `A = (y >> 32) m` and `B = (y mod 2^32) m`,
/// then `floor((2^32 A + B) / 2^s) = (A + (B >> 32)) >> (s - 32)`.
#[inline]
#[cfg_attr(target_pointer_width = "64", allow(dead_code))]
pub(crate) fn mul_shift_halves(y: i64, m: u64, s: i32, round: bool) -> i64 {
    if !(32..=95).contains(&s) || m > 1 << 32 || m == 0 {
        return mul_shift_i128(y, m, s, round);
    }
    let k = (s - 32) as u32;
    if m == 1 << 32 {
        // y m / 2^s = y / 2^k.
        return if round { super::fixed_point::round_shift(y, k) } else { y >> k.min(63) };
    }
    let mu = m as u32 as i64;
    let a = (y >> 32) * mu; // |A| < 2^63 - 2^32
    let b = (y as u32 as u64) * mu as u64;
    if !round {
        // A + (B >> 32) < 2^63 cannot overflow.
        let c = a + (b >> 32) as i64;
        return if k >= 64 { c >> 63 } else { c >> k };
    }
    // + 2^(s-1) for rounding; the sum may need 64 bits plus a sign.
    let c = ((a as i128) << 32) + b as i128 + (1i128 << (s - 1));
    saturate_i64(c >> s)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn rng(s: &mut u64) -> u64 {
        *s ^= *s << 13;
        *s ^= *s >> 7;
        *s ^= *s << 17;
        *s
    }

    #[test]
    fn halves_equal_i128() {
        let mut s = 0x1234_5678_9ABC_DEF1u64;
        let edge = [0, 1, -1, i64::MAX, i64::MIN, 1 << 32, -(1 << 32), (1 << 32) - 1];
        for n in 0..200_000i32 {
            let pick = |s: &mut u64| -> i64 {
                let r = rng(s);
                match r % 4 {
                    0 => edge[(r >> 8) as usize % edge.len()],
                    1 => (r as i64) >> (r >> 58),
                    _ => r as i64 >> 20,
                }
            };
            let a = [pick(&mut s), pick(&mut s), pick(&mut s), pick(&mut s)];
            let b = [rng(&mut s) as i32, (rng(&mut s) as i32) >> 8, i32::MIN, n.wrapping_mul(77)];
            assert_eq!(dot4_shr16_halves(a, b), dot4_shr16_i128(a, b), "{a:?} {b:?}");
            let y = pick(&mut s);
            let m = match rng(&mut s) % 3 {
                0 => 1 << 32,
                1 => (1 << 31) | (rng(&mut s) >> 33),
                _ => rng(&mut s) >> 32 | 1,
            };
            let sh = (rng(&mut s) % 110) as i32 - 10;
            for round in [false, true] {
                assert_eq!(mul_shift_halves(y, m, sh, round), mul_shift_i128(y, m, sh, round), "{y} {m} {sh} {round}");
            }
        }
    }
}
