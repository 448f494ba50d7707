//! The fixed-point number formats fixel computes with.
//!
//! Everything that runs per vertex or per pixel is integer arithmetic on the
//! formats named here. Each format is stated once, with its range and step:
//!
//! | name | layout | range | step | used for |
//! |---|---|---|---|---|
//! | [`Fx`] | signed 16.16 in `i32` | [-32768, 32768) | 2^-16 ≈ 1.5e-5 | model, world, eye and clip coordinates, matrix entries, varyings |
//! | [`SubPixel`] | signed 24.8 in `i32` | ±[`MAX_WINDOW_COORD`] px | 1/256 px | snapped window coordinates |
//! | [`Depth`](crate::target::Depth) | unsigned 0.32 in `u32` | [0, 1] | 2^-32 | window depth z_w |
//!
//! Products of two [`Fx`] values are formed in `i64` (32.32) and accumulated
//! there before a single narrowing step, so a dot product or a matrix row
//! loses at most half a step. Every narrowing shift in the crate rounds to
//! nearest with ties towards +infinity (`floor(v + 1/2)`), except where a
//! function documents otherwise (snapping uses ties-to-even, as the
//! rasterization rules ask). Results that do not fit saturate; nothing wraps
//! silently and nothing panics.

use crate::Error;

/// The crate's scalar: a signed 16.16 fixed-point number.
///
/// Range [-32768, 32768), step 2^-16. This is [`fixed::types::I16F16`], so all
/// of `fixed`'s conversions and formatting are available; arithmetic inside
/// fixel uses the saturating, wide-intermediate helpers of this module rather
/// than the operators, which panic on overflow in debug builds.
pub type Fx = fixed::types::I16F16;

/// Number of fractional bits of [`Fx`].
pub const FX_FRAC_BITS: u32 = 16;

/// The raw value of 1.0 in [`Fx`].
pub const FX_ONE_BITS: i32 = 1 << FX_FRAC_BITS;

/// Sub-pixel precision of window coordinates: 8 fractional bits.
///
/// Every other sub-pixel constant derives from this one shift.
pub const SUBPIXEL_BITS: u32 = 8;

/// One pixel in [`SubPixel`] units (256).
pub const SUBPIXEL_ONE: i32 = 1 << SUBPIXEL_BITS;

/// Half a pixel in [`SubPixel`] units (128): the offset of a pixel centre.
pub const SUBPIXEL_HALF: i32 = SUBPIXEL_ONE / 2;

/// Largest magnitude of a window coordinate, in pixels (16384).
///
/// Snapped coordinates satisfy `|x|, |y| < MAX_WINDOW_COORD * 256 = 2^22`, so
/// edge differences fit in 23 bits and an edge function (a product of two
/// differences) in 46 bits: the rasterizer's `i64` arithmetic never overflows.
/// The pipeline's guard band keeps clipped geometry inside this range for any
/// viewport of at most [`MAX_TARGET_SIZE`](crate::MAX_TARGET_SIZE) pixels.
pub const MAX_WINDOW_COORD: i32 = 1 << 14;

/// A window coordinate in 24.8 fixed point: pixels times 256.
///
/// Pixel `(i, j)` has its centre at `(256 i + 128, 256 j + 128)`.
pub type SubPixel = i32;

/// Builds an [`Fx`] from its raw 16.16 bits.
#[inline]
#[must_use]
pub const fn fx_bits(bits: i32) -> Fx {
    Fx::from_bits(bits)
}

/// Builds an [`Fx`] from an integer, saturating at the ends of the range.
#[inline]
#[must_use]
pub const fn fx_int(v: i32) -> Fx {
    let bits = (v as i64) << FX_FRAC_BITS;
    Fx::from_bits(saturate_i32(bits))
}

/// Converts an `f32` to [`Fx`] at the API edge: rounds to nearest, saturates
/// out-of-range values and maps NaN to zero (a documented outcome, never a
/// panic). Use [`try_fx`] to reject such values instead.
#[inline]
#[must_use]
pub fn fx(v: f32) -> Fx {
    if v.is_nan() {
        return Fx::ZERO;
    }
    Fx::saturating_from_num(v)
}

/// Converts an `f32` to [`Fx`], returning [`Error::NotFinite`] for NaN and
/// infinities and [`Error::OutOfRange`] for values outside [-32768, 32768).
pub fn try_fx(v: f32) -> Result<Fx, Error> {
    if !v.is_finite() {
        return Err(Error::NotFinite);
    }
    Fx::checked_from_num(v).ok_or(Error::OutOfRange)
}

/// Clamps an `i64` into the `i32` range.
#[inline]
#[must_use]
pub const fn saturate_i32(v: i64) -> i32 {
    // In range exactly when the low word, sign-extended, is `v`: on a 32-bit
    // core one comparison of the high word with the low word's sign, where
    // two 64-bit comparisons take twice the instructions.
    let low = v as i32;
    if low as i64 == v {
        low
    } else if v < 0 {
        i32::MIN
    } else {
        i32::MAX
    }
}

/// Whether `-a <= v <= a`, for `0 <= a <= 2^62`, as the one unsigned
/// comparison `v + a <= 2a` (modulo 2^64): a `v` below the range wraps to
/// at least `2^63 + a > 2a`, one above it gives `2a < v + a < 2^64` without
/// wrapping. For other `a` the answer is unspecified (but computed without
/// panics).
#[inline(always)]
#[must_use]
pub(crate) const fn within_magnitude(v: i64, a: i64) -> bool {
    v.wrapping_add(a) as u64 <= (a as u64).wrapping_shl(1)
}

/// `min(a, b)` in a `const fn`.
#[inline(always)]
const fn min_u32(a: u32, b: u32) -> u32 {
    if a < b {
        a
    } else {
        b
    }
}

/// `v / 2^shift` rounded to nearest, ties towards +infinity.
#[inline]
#[must_use]
pub const fn round_shift(v: i64, shift: u32) -> i64 {
    if shift == 0 {
        return v;
    }
    // floor((t + 1) / 2) for t = v >> (shift - 1), without overflow; from
    // shift 64 on every quotient rounds to 0, as t in {-1, 0} gives.
    let t = v >> min_u32(shift - 1, 63);
    (t >> 1) + (t & 1)
}

/// `v / 2^s` rounded to nearest, ties to even, for any `s` (the `i64` form
/// of [`round_shift_half_even_i128`], straight-line for `1 <= s <= 62`,
/// the others through it). With `q = floor(v / 2^s)`
/// and `r = v mod 2^s` the result is `q + 1` exactly when the sum
/// `r + 2^(s-1) - 1 + (q mod 2)` reaches `2^s` (`r > 2^(s-1)`, or
/// `r = 2^(s-1)` with `q` odd); that sum is below `2^(s+1)`, so its `>> s`
/// is the carry: straight-line code, no compare chain.
#[inline]
#[must_use]
pub const fn round_shift_half_even(v: i64, s: u32) -> i64 {
    if s == 0 || s > 62 {
        return round_shift_half_even_i128(v as i128, s) as i64;
    }
    let q = v >> s;
    let r = v & ((1i64 << s) - 1);
    q + ((r + (1i64 << (s - 1)) - 1 + (q & 1)) >> s)
}

/// `v / 2^shift` rounded to nearest, ties towards +infinity, for `i128`.
#[inline]
#[must_use]
pub const fn round_shift_i128(v: i128, shift: u32) -> i128 {
    if shift == 0 {
        return v;
    }
    // As in `round_shift`: from shift 128 on the quotient rounds to 0.
    let t = v >> min_u32(shift - 1, 127);
    (t >> 1) + (t & 1)
}

/// `v / 2^shift` rounded to nearest, ties to even (used for snapping).
#[inline]
#[must_use]
pub const fn round_shift_half_even_i128(v: i128, shift: u32) -> i128 {
    if shift == 0 {
        return v;
    }
    if shift >= 128 {
        // |v| / 2^shift <= 1/2, a tie only for i128::MIN / 2^128: rounds to 0.
        return 0;
    }
    let q = v >> shift;
    let rem = v - (q << shift);
    let half = 1i128 << (shift - 1);
    if rem > half || (rem == half && (q & 1) == 1) {
        q + 1
    } else {
        q
    }
}

/// The product of two [`Fx`] values, rounded and saturated.
#[inline]
#[must_use]
pub const fn mul(a: Fx, b: Fx) -> Fx {
    let p = super::wide_mul::widening_mul(a.to_bits(), b.to_bits());
    Fx::from_bits(saturate_i32(round_shift(p, FX_FRAC_BITS)))
}

/// `a / b` rounded to nearest and saturated; `None` when `b` is zero.
#[inline]
#[must_use]
pub fn checked_div(a: Fx, b: Fx) -> Option<Fx> {
    let d = b.to_bits() as i64;
    if d == 0 {
        return None;
    }
    let n = (a.to_bits() as i64) << FX_FRAC_BITS;
    // Round half away from zero on the magnitude, then restore the sign.
    let neg = (n < 0) != (d < 0);
    let (n, d) = (n.unsigned_abs(), d.unsigned_abs());
    let q = ((n + d / 2) / d) as i64;
    Some(Fx::from_bits(saturate_i32(if neg { -q } else { q })))
}

/// Saturating sum of two [`Fx`] values.
#[inline]
#[must_use]
pub fn add(a: Fx, b: Fx) -> Fx {
    a.saturating_add(b)
}

/// Saturating difference of two [`Fx`] values.
#[inline]
#[must_use]
pub fn sub(a: Fx, b: Fx) -> Fx {
    a.saturating_sub(b)
}

/// Narrows a 32.32 wide accumulator (a sum of `Fx * Fx` products) to [`Fx`].
#[inline]
#[must_use]
pub fn from_wide(acc: i64) -> Fx {
    Fx::from_bits(saturate_i32(round_shift(acc, FX_FRAC_BITS)))
}

/// `a + t (b - a)` for `t` in [0, 1] given as a 0.32 fraction, rounded.
#[inline]
#[must_use]
pub(crate) fn lerp_q32(a: i32, b: i32, t: u32) -> i32 {
    let d = b as i64 - a as i64;
    let off = round_shift_i128(d as i128 * t as i128, 32) as i64;
    saturate_i32(a as i64 + off)
}

/// Integer square root: `floor(sqrt(v))`.
#[must_use]
pub const fn isqrt_u64(v: u64) -> u64 {
    if v < 2 {
        return v;
    }
    // Bit-by-bit method: exact, deterministic, no division.
    let mut rem = v;
    let mut root = 0u64;
    let mut bit = 1u64 << ((63 - v.leading_zeros()) & !1);
    while bit != 0 {
        if rem >= root + bit {
            rem -= root + bit;
            root = (root >> 1) + bit;
        } else {
            root >>= 1;
        }
        bit >>= 2;
    }
    root
}

/// Square root of a non-negative [`Fx`] (floor of the exact root, within one
/// step); negative inputs give zero.
#[must_use]
pub fn sqrt(v: Fx) -> Fx {
    let b = v.to_bits();
    if b <= 0 {
        return Fx::ZERO;
    }
    Fx::from_bits(isqrt_u64((b as u64) << FX_FRAC_BITS) as i32)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn saturate_i32_clamps_exactly_at_the_bounds() {
        let m = i32::MAX as i64;
        for (v, want) in [
            (0, 0),
            (-1, -1),
            (m, i32::MAX),
            (m + 1, i32::MAX),
            (-m - 1, i32::MIN),
            (-m - 2, i32::MIN),
            (1 << 32, i32::MAX),
            ((1 << 32) - 1, i32::MAX),
            (-(1 << 32), i32::MIN),
            (-(1 << 32) + 5, i32::MIN),
            (i64::MAX, i32::MAX),
            (i64::MIN, i32::MIN),
        ] {
            assert_eq!(saturate_i32(v), want, "{v}");
            assert_eq!(saturate_i32(v), v.clamp(i32::MIN as i64, m) as i32, "{v}");
        }
    }

    #[test]
    fn within_magnitude_is_the_closed_range() {
        let mut x = 0x9E37_79B9_7F4A_7C15u64;
        for n in 0..200_000 {
            x ^= x << 13;
            x ^= x >> 7;
            x ^= x << 17;
            let a = match n % 3 {
                0 => (x >> (2 + x % 62)) as i64,
                1 => (1 << 62) - (x % 3) as i64,
                _ => (x % 4) as i64,
            };
            let v = match (x >> 60) % 4 {
                0 => a + ((x >> 8) % 5) as i64 - 2,
                1 => -a + ((x >> 8) % 5) as i64 - 2,
                2 => [i64::MIN, i64::MAX, 0, -1][((x >> 8) % 4) as usize],
                _ => x as i64,
            };
            assert_eq!(within_magnitude(v, a), (-a..=a).contains(&v), "{v} {a}");
        }
    }

    #[test]
    fn round_shift_half_even_equals_the_i128_form() {
        let mut x = 0x9E37_79B9_7F4A_7C15u64;
        for s in [1, 2, 8, 31, 32, 40, 62] {
            let edges = [0, 1, -1, i64::MAX, i64::MIN, i64::MAX - 1, i64::MIN + 1];
            let ties = [-3i64, -2, -1, 0, 1, 2, 3].map(|q| (q << s) + (1 << (s - 1)));
            for v in edges.into_iter().chain(ties).chain(ties.map(|t| t + 1)).chain(ties.map(|t| t - 1)) {
                assert_eq!(round_shift_half_even(v, s) as i128, round_shift_half_even_i128(v as i128, s), "{v} {s}");
            }
            for _ in 0..20_000 {
                x ^= x << 13;
                x ^= x >> 7;
                x ^= x << 17;
                let v = x as i64 >> (x % 40);
                assert_eq!(round_shift_half_even(v, s) as i128, round_shift_half_even_i128(v as i128, s), "{v} {s}");
            }
        }
    }

    /// Every shift is defined: past the width each quotient rounds to 0
    /// (the f64-free reference: the i128 form for the i64 functions, and
    /// `|v| / 2^s <= 1/2` beyond), and shift 0 is the value itself.
    #[test]
    fn rounding_shifts_take_any_shift() {
        for v in [0, 1, -1, 3, -3, i64::MAX, i64::MIN, 1 << 62, -(1 << 62), (1 << 62) + 1] {
            for s in 0..200u32 {
                let wide = v as i128;
                let want_even = if s < 128 { round_shift_half_even_i128(wide, s) } else { 0 };
                assert_eq!(round_shift_half_even(v, s) as i128, want_even, "{v} {s}");
                assert_eq!(round_shift(v, s) as i128, round_shift_i128(wide, s), "{v} {s}");
                if s >= 64 {
                    assert_eq!(round_shift(v, s), 0, "{v} {s}");
                    assert_eq!(round_shift_half_even(v, s), 0, "{v} {s}");
                }
            }
            assert_eq!(round_shift_half_even(v, 0), v);
        }
        for v in [i128::MIN, i128::MAX, 1, -1] {
            for s in 128..200 {
                assert_eq!(round_shift_i128(v, s), 0, "{v} {s}");
                assert_eq!(round_shift_half_even_i128(v, s), 0, "{v} {s}");
            }
        }
        // s = 63: v / 2^63 in [-1, 1), ties (+-1/2) to even.
        assert_eq!(round_shift_half_even(i64::MIN, 63), -1);
        assert_eq!(round_shift_half_even(-(1 << 62), 63), 0);
        assert_eq!(round_shift_half_even(1 << 62, 63), 0);
        assert_eq!(round_shift_half_even((1 << 62) + 1, 63), 1);
        assert_eq!(round_shift_half_even(i64::MAX, 63), 1);
    }

    #[test]
    fn rounding_shifts() {
        assert_eq!(round_shift(3, 1), 2); // 1.5 -> 2
        assert_eq!(round_shift(-3, 1), -1); // -1.5 -> -1 (towards +inf)
        assert_eq!(round_shift(5, 2), 1); // 1.25 -> 1
        assert_eq!(round_shift_half_even_i128(3, 1), 2); // 1.5 -> 2
        assert_eq!(round_shift_half_even_i128(5, 1), 2); // 2.5 -> 2
        assert_eq!(round_shift_half_even_i128(-3, 1), -2); // -1.5 -> -2
        assert_eq!(round_shift_half_even_i128(-5, 1), -2); // -2.5 -> -2
        assert_eq!(round_shift_half_even_i128(7, 2), 2); // 1.75 -> 2
    }

    #[test]
    fn float_edge_conversions() {
        assert_eq!(fx(f32::NAN), Fx::ZERO);
        assert_eq!(fx(1e9), Fx::MAX);
        assert_eq!(fx(-1e9), Fx::MIN);
        assert_eq!(fx(0.5), Fx::from_bits(1 << 15));
        assert_eq!(try_fx(f32::NAN), Err(Error::NotFinite));
        assert_eq!(try_fx(f32::INFINITY), Err(Error::NotFinite));
        assert_eq!(try_fx(40000.0), Err(Error::OutOfRange));
        assert_eq!(try_fx(-2.25), Ok(Fx::from_num(-2.25)));
    }

    #[test]
    fn integer_sqrt_is_exact_floor() {
        for v in (0u64..5000).chain([u64::MAX, u64::MAX - 1, 1 << 62, (1 << 32) - 1]) {
            let r = isqrt_u64(v);
            assert!(r.checked_mul(r).is_some_and(|s| s <= v), "{v}");
            assert!((r + 1).checked_mul(r + 1).is_none_or(|s| s > v), "{v}");
        }
        assert_eq!(sqrt(fx_int(4)), fx_int(2));
        assert_eq!(sqrt(fx_int(-4)), Fx::ZERO);
        assert_eq!(sqrt(Fx::from_num(2.25)), Fx::from_num(1.5));
    }

    #[test]
    fn products_and_quotients_saturate() {
        assert_eq!(mul(fx_int(300), fx_int(300)), Fx::MAX);
        assert_eq!(mul(fx_int(-300), fx_int(300)), Fx::MIN);
        assert_eq!(mul(Fx::from_num(1.5), Fx::from_num(-2)), Fx::from_num(-3));
        assert_eq!(checked_div(fx_int(1), Fx::ZERO), None);
        assert_eq!(checked_div(fx_int(1), fx_int(4)), Some(Fx::from_num(0.25)));
        assert_eq!(checked_div(fx_int(-1), fx_int(3)), Some(Fx::from_bits(-21845)));
        assert_eq!(checked_div(fx_int(30000), Fx::from_num(0.001)), Some(Fx::MAX));
        assert_eq!(lerp_q32(0, 100, 1 << 31), 50);
        assert_eq!(lerp_q32(-100, 100, u32::MAX), 100);
    }
}
