//! Widening products without 128-bit multiplies on 32-bit targets.
//!
//! Matrix rows and reciprocal products need more than 64 bits in between
//! (a 32.32 entry times a 16.16 coordinate has 48 fractional bits and up to
//! 96 significant ones). On a 64-bit host `i128` arithmetic is a few
//! instructions; on a Cortex-M it is not, so there the same exact values are
//! computed from 32-bit halves with 32x32->64-bit products (`smull`,
//! `umull`). Both forms are exact, so they agree bit for bit; the tests run
//! the 32-bit form on the host against the `i128` one.

use super::fixed_point::{round_shift, round_shift_i128};
use super::mat4::Mat4;
use super::wide::saturate_i64;

/// The first `R` rows of `M * b`: row `i` is `sum_k m[i][k] * b[k]`
/// divided by 2^16 and rounded to nearest (ties towards +inf), saturated to
/// `i64` (a 32.32 matrix times a 16.16 vector gives 32.32).
#[inline(always)]
#[must_use]
pub(crate) fn mat_vec_shr16<const R: usize>(m: &Mat4, b: [i32; 4]) -> [i64; R] {
    #[cfg(target_pointer_width = "64")]
    {
        mat_vec_shr16_i128(m, b)
    }
    #[cfg(not(target_pointer_width = "64"))]
    {
        mat_vec_shr16_smlal(m, b)
    }
}

/// Row `i` of `m` (taken modulo 4) as raw 32.32 bits.
#[inline(always)]
fn row_bits(m: &Mat4, i: usize) -> [i64; 4] {
    [m.get(i, 0).to_bits(), m.get(i, 1).to_bits(), m.get(i, 2).to_bits(), m.get(i, 3).to_bits()]
}

/// The reference for [`mat_vec_shr16`]: each row exact in `i128`.
#[cfg_attr(not(target_pointer_width = "64"), allow(dead_code))]
pub(crate) fn mat_vec_shr16_i128<const R: usize>(m: &Mat4, b: [i32; 4]) -> [i64; R] {
    core::array::from_fn(|i| dot4_shr16_i128(row_bits(m, i), b))
}

/// [`mat_vec_shr16`] from 32x32->64-bit multiply-accumulates (`smlal`):
/// every row by [`dot4_shr16_smlal`], with one branch at the end to the
/// exact [`dot4_shr16_halves`] when some input is out of its range.
#[inline(always)]
#[cfg_attr(target_pointer_width = "64", allow(dead_code))]
pub(crate) fn mat_vec_shr16_smlal<const R: usize>(m: &Mat4, b: [i32; 4]) -> [i64; R] {
    // Bit 31 of `v + c` is clear exactly when `v` is in [-c, 2^31 - c).
    let mut out_of_range = 0u32;
    for bk in b {
        out_of_range |= bk.wrapping_add((1 << 30) - 1) as u32;
    }
    let rows = core::array::from_fn(|i| {
        let (v, o) = dot4_shr16_smlal(row_bits(m, i), b);
        out_of_range |= o;
        v
    });
    if out_of_range >> 31 != 0 {
        return mat_vec_shr16_halves(m, b);
    }
    rows
}

/// Whether every entry of `m` has its integer part in [-2^30, 2^30): the
/// matrix half of [`dot4_shr16_smlal`]'s range, checked once for a
/// [`PreparedMat4`](super::PreparedMat4).
#[must_use]
#[cfg_attr(target_pointer_width = "64", allow(dead_code))]
pub(crate) fn entries_narrow(m: &Mat4) -> bool {
    let mut out_of_range = 0u32;
    for i in 0..4 {
        for a in row_bits(m, i) {
            out_of_range |= ((a >> 32) as i32).wrapping_add(1 << 30) as u32;
        }
    }
    out_of_range >> 31 == 0
}

/// A matrix's rows with every entry in [`split_entry`]'s form: what a
/// [`PreparedMat4`](super::PreparedMat4) keeps for its products on 32-bit
/// targets.
#[cfg_attr(target_pointer_width = "64", allow(dead_code))]
pub(crate) type SplitRows = [[i64; 4]; 4];

/// `a = 2^32 hi + lo` as `2^32 ah + al`, with `al` the low word read as
/// signed (in [-2^31, 2^31)) and `ah = hi + [lo >= 2^31]` (wrapping), in
/// one `i64` whose high word is `ah` and low word `al`: the two factors of
/// [`dot4_split_shr16`]. Equal to `a` but for that high word.
#[inline(always)]
#[must_use]
pub(crate) const fn split_entry(a: i64) -> i64 {
    a.wrapping_add((((a as u32) >> 31) as i64) << 32)
}

/// The rows of `m` in [`split_entry`]'s form.
#[must_use]
#[cfg_attr(target_pointer_width = "64", allow(dead_code))]
pub(crate) const fn split_rows(m: &Mat4) -> SplitRows {
    let mut rows = [[0i64; 4]; 4];
    let mut i = 0;
    while i < 4 {
        let mut k = 0;
        while k < 4 {
            rows[i][k] = split_entry(m.get(i, k).to_bits());
            k += 1;
        }
        i += 1;
    }
    rows
}

/// [`mat_vec_shr16`] on 32-bit targets for a matrix whose entries are known
/// to be narrow ([`entries_narrow`]), with its rows `split` ([`split_rows`]):
/// the rows of [`dot4_split_shr16`] from the split entries without their
/// matrix checks when `narrow`, else [`mat_vec_shr16_smlal`]. Without the checks in the
/// rows the M4 spends about 170 instructions fewer per vertex of the lit
/// sphere (two transforms), and with the entries split once, not per
/// product, 13 fewer.
#[inline(always)]
#[cfg_attr(target_pointer_width = "64", allow(dead_code))]
pub(crate) fn mat_vec_shr16_narrow_smlal<const R: usize>(
    m: &Mat4,
    split: &SplitRows,
    narrow: bool,
    b: [i32; 4],
) -> [i64; R] {
    let mut out_of_range = 0u32;
    for bk in b {
        out_of_range |= bk.wrapping_add((1 << 30) - 1) as u32;
    }
    if !narrow || out_of_range >> 31 != 0 {
        return mat_vec_shr16_smlal(m, b);
    }
    core::array::from_fn(|i| dot4_split_shr16(split[i], b))
}

/// [`mat_vec_shr16`] by [`dot4_shr16_halves`], for inputs outside the range
/// of [`dot4_shr16_smlal`] (kept out of line: it is never needed by
/// ordinary matrices and coordinates).
#[cold]
#[inline(never)]
#[cfg_attr(target_pointer_width = "64", allow(dead_code))]
fn mat_vec_shr16_halves<const R: usize>(m: &Mat4, b: [i32; 4]) -> [i64; R] {
    core::array::from_fn(|i| dot4_shr16_halves(row_bits(m, i), b))
}

/// [`dot4_shr16_i128`] from 32x32->64-bit multiply-accumulates, and bit 31
/// of the second value set when an input is out of range. The result is
/// exact whenever every `a[k]` has its integer part (`a[k] >> 32`) in
/// [-2^30, 2^30) and every `b[k]` lies in [-2^30 + 1, 2^30] (16.16
/// coordinates up to 16384; the caller checks `b`); otherwise it is
/// meaningless (but computed without overflow panics).
///
/// Each `a = 2^32 ah + al` with `al` the low word read as signed (in
/// [-2^31, 2^31); `ah` is the high word plus bit 31 of the low one), so
/// `sum a b = 2^32 H + L` with `H = sum ah b` (`|ah b| <= 2^60`) and
/// `L = sum al b` (`|al b| <= 2^61`, the four summing within `i64`). The
/// rounded quotient is `2^16 H + Lr` with `Lr = round(L / 2^16)`, formed as
/// `2^16 (H + (Lr >> 16)) + (Lr mod 2^16)` so that its range check is one
/// comparison.
#[inline(always)]
#[cfg_attr(target_pointer_width = "64", allow(dead_code))]
pub(crate) fn dot4_shr16_smlal(a: [i64; 4], b: [i32; 4]) -> (i64, u32) {
    let mut out_of_range = 0u32;
    for ak in a {
        out_of_range |= ((ak >> 32) as i32).wrapping_add(1 << 30) as u32;
    }
    (dot4_split_shr16(a.map(split_entry), b), out_of_range)
}

/// [`dot4_shr16_smlal`]'s value for entries already in [`split_entry`]'s
/// form, `s[k] = 2^32 ah + al`: `high = sum ah b` and `low = sum al b`,
/// each product one 32x32->64-bit multiply-accumulate. Exact for entries
/// whose integer part lies in [-2^30, 2^30) and `b` in
/// [-2^30 + 1, 2^30], as there.
#[inline(always)]
#[cfg_attr(target_pointer_width = "64", allow(dead_code))]
pub(crate) fn dot4_split_shr16(s: [i64; 4], b: [i32; 4]) -> i64 {
    let mut high = 0i64;
    let mut low = 0i64;
    for k in 0..4 {
        let (ah, al) = ((s[k] >> 32) as i32, s[k] as i32);
        // Both products are exact and the sums in range for in-range
        // inputs (wrapping only so that others cannot panic).
        high = high.wrapping_add(widening_mul(ah, b[k]));
        low = low.wrapping_add(widening_mul(al, b[k]));
    }
    // In range, |low| <= 2^63 - 2^33 (+ 2^15 cannot overflow) and
    // |high| <= 2^62.
    let low = low.wrapping_add(1 << 15) >> 16;
    let high = high.wrapping_add(low >> 16);
    if high >= 1 << 47 {
        i64::MAX
    } else if high < -(1 << 47) {
        i64::MIN
    } else {
        (high << 16) | (low & 0xFFFF)
    }
}

/// `a b`, exact. Where the core has no 32 x 32 -> 64-bit multiply
/// (`fixel_no_long_multiply`: ARMv6-M, see `build.rs`) by
/// [`widening_mul_by_halves`] inline, where `a as i64 * b as i64` is a
/// call of the library's 64 x 64-bit multiply (measured over the uses in
/// the vertex and setup paths: the Cortex-M0's gouraud-mesh frame 8.9 %
/// fewer instructions, for 9.9 KB more .text); elsewhere that product
/// (one `SMULL`).
#[inline(always)]
#[must_use]
pub(crate) const fn widening_mul(a: i32, b: i32) -> i64 {
    #[cfg(fixel_no_long_multiply)]
    return widening_mul_by_halves(a, b);
    #[cfg(not(fixel_no_long_multiply))]
    return a as i64 * b as i64;
}

/// `a b` from the four 16 x 16-bit products of the operands' halves, the
/// high half signed and the low one unsigned: with `a = 2^16 a1 + a0` and
/// `b = 2^16 b1 + b0` (`a1, b1` in [-2^15, 2^15), `a0, b0` in [0, 2^16)),
/// `a b = 2^32 a1 b1 + 2^16 (a1 b0 + a0 b1) + a0 b0`, where `a1 b1`,
/// `a1 b0` and `a0 b1` fit an `i32` and `a0 b0` a `u32`: no sign
/// corrections (with unsigned high halves they took a quarter of the
/// Cortex-M0's vertex shading).
#[inline(always)]
#[must_use]
#[cfg_attr(not(any(fixel_no_long_multiply, test)), allow(dead_code))]
pub(crate) const fn widening_mul_by_halves(a: i32, b: i32) -> i64 {
    let (a1, a0, b1, b0) = (a >> 16, a & 0xFFFF, b >> 16, b & 0xFFFF);
    // |a1 b0|, |a0 b1| < 2^31: the middle sum has 33 bits.
    let mid = (a1 * b0) as i64 + (a0 * b1) as i64;
    (((a1 * b1) as i64) << 32) + (mid << 16) + (a0 as u32 * b0 as u32) as i64
}

/// `y s` (wrapping) for a small factor, `|s| <= 2^15`. Where the core has
/// no 32 x 32 -> 64-bit multiply (`fixel_no_long_multiply`) by
/// [`mul_small_by_halves`] inline, three 32-bit products where
/// `y.wrapping_mul(s)` would call the library's 64 x 64-bit multiply;
/// elsewhere that product.
#[inline(always)]
#[must_use]
pub(crate) const fn mul_small(y: i64, s: i32) -> i64 {
    #[cfg(fixel_no_long_multiply)]
    return mul_small_by_halves(y, s);
    #[cfg(not(fixel_no_long_multiply))]
    return y.wrapping_mul(s as i64);
}

/// `y s` modulo 2^64 from 32-bit products, for `|s| <= 2^15`: with
/// `y = 2^32 y1 + 2^16 y01 + y00` (`y01`, `y00` the low word's 16-bit
/// halves), `y s = 2^32 (y1 s) + 2^16 (y01 s) + y00 s`, and `|y01 s|`,
/// `|y00 s| < 2^31` fit an `i32`.
#[inline(always)]
#[must_use]
#[cfg_attr(not(any(fixel_no_long_multiply, test)), allow(dead_code))]
pub(crate) const fn mul_small_by_halves(y: i64, s: i32) -> i64 {
    let high = ((y >> 32) as i32).wrapping_mul(s) as i64;
    let (y01, y00) = (((y as u32) >> 16) as i32, (y as u32 & 0xFFFF) as i32);
    (high << 32).wrapping_add(((y01 * s) as i64) << 16).wrapping_add((y00 * s) as i64)
}

/// The reference: exact in `i128`.
#[inline]
pub(crate) fn dot4_shr16_i128(a: [i64; 4], b: [i32; 4]) -> i64 {
    let mut acc = 0i128;
    for k in 0..4 {
        acc += a[k] as i128 * b[k] as i128;
    }
    // |acc| < 2^97, so adding the half cannot overflow, and the floor of
    // (acc + 2^15) / 2^16 rounds half up as round_shift_i128 does, in one
    // 128-bit shift. That is for 64-bit targets, where this is the product;
    // 32-bit ones inline it only as a fallback, and their vertex shaders
    // measured 13 instructions longer with it (Cortex-M4).
    if cfg!(target_pointer_width = "64") {
        saturate_i64((acc + (1 << 15)) >> 16)
    } else {
        saturate_i64(round_shift_i128(acc, 16))
    }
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
    if (0..32).contains(&s) && m < 1 << 32 && y as i32 as i64 == y {
        return mul_shift_i32(y as i32, m as u32, s as u32, round);
    }
    #[cfg(target_pointer_width = "64")]
    {
        mul_shift_i128(y, m, s, round)
    }
    #[cfg(not(target_pointer_width = "64"))]
    {
        mul_shift_halves(y, m, s, round)
    }
}

/// [`mul_shift`] for an `i32` multiplicand, `m < 2^32` and `s < 32`:
/// `|y m| < 2^63` and the rounding bias `2^(s-1) <= 2^30` both fit an
/// `i64`, and the result needs no saturation. The small products of
/// per-triangle setup (a small triangle's edge coefficients over its area)
/// take it: one 32 x 32-bit multiply and a shift, without the wide product
/// and saturation.
#[inline]
fn mul_shift_i32(y: i32, m: u32, s: u32, round: bool) -> i64 {
    let p = y as i64 * m as i64;
    if round && s > 0 {
        (p + (1 << (s - 1))) >> s
    } else {
        p >> s
    }
}

/// The reference: exact in `i128`.
#[inline]
pub(crate) fn mul_shift_i128(y: i64, m: u64, s: i32, round: bool) -> i64 {
    let p = y as i128 * m as i128;
    if s >= 32 && m <= 1 << 32 {
        // |p| < 2^95, so p >> 32 (and any further shift) fits an i64: no
        // saturation. The rounding bias 2^(s-1) cannot overflow either.
        // From s = 127 on every quotient is 0 (or -1 rounding down from a
        // negative p): shifting by 127 with the bias 2^126 gives them.
        let s = s.min(127);
        let p = if round { p + (1i128 << (s - 1)) } else { p };
        return (p >> s) as i64;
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

/// The same from 32-bit halves for `0 <= s <= 95` (anything else takes
/// the `i128` form): `y m = 2^32 A + B` with `A = (y >> 32) m` and
/// `B = (y mod 2^32) m` (plus the rounding bias `2^(s-1)` when `s <= 32`).
/// For `s >= 32`, `floor(y m / 2^s) = (A + (B >> 32)) >> (s - 32)`; for
/// `s < 32` it is `c 2^(32-s) + ((B mod 2^32) >> s)` with
/// `c = A + (B >> 32)`, whose second term is below `2^(32-s)`, so the
/// result fits exactly when `c` is within `+-2^(31+s)` and saturates
/// otherwise.
#[inline]
#[cfg_attr(target_pointer_width = "64", allow(dead_code))]
pub(crate) fn mul_shift_halves(y: i64, m: u64, s: i32, round: bool) -> i64 {
    if !(0..=95).contains(&s) || m > 1 << 32 || m == 0 {
        return mul_shift_i128(y, m, s, round);
    }
    let s = s as u32;
    if m == 1 << 32 {
        // y m / 2^s = y 2^(32 - s).
        if s >= 32 {
            let k = s - 32;
            return if round { round_shift(y, k) } else { y >> k.min(63) };
        }
        let k = 32 - s;
        let v = y << k;
        return if v >> k == y {
            v
        } else if y < 0 {
            i64::MIN
        } else {
            i64::MAX
        };
    }
    let mu = m as u32;
    let a = ((y >> 32) as i32 as i64) * mu as i64; // |A| < 2^63 - 2^31
    let b = (y as u32 as u64) * mu as u64; // B <= (2^32 - 1)^2
    if s <= 32 {
        // B + 2^31 still fits a u64.
        let b = if round && s > 0 { b + (1 << (s - 1)) } else { b };
        let c = a + (b >> 32) as i64; // fits: |A| + 2^32 < 2^63
        if s == 32 {
            return c;
        }
        let k = 32 - s; // 1..=32
        let limit = 1i64 << (63 - k);
        return if c >= limit {
            i64::MAX
        } else if c < -limit {
            i64::MIN
        } else {
            (c << k) | ((b as u32) >> s) as i64
        };
    }
    // s - 32 in 1..=63; with rounding, 2^(s-1) adds 2^(s-33) to c, applied
    // as the bit below the cut (c + 2^(s-33) itself might overflow).
    let k = s - 32;
    let c = a + (b >> 32) as i64;
    if round {
        (c >> k) + ((c >> (k - 1)) & 1)
    } else {
        c >> k
    }
}

/// `y m` saturated to `i64`, for `m < 2^32`, without a 64x64-bit multiply
/// on 32-bit targets.
#[inline]
#[must_use]
pub(crate) fn saturating_mul_u32(y: i64, m: u32) -> i64 {
    #[cfg(target_pointer_width = "64")]
    {
        y.saturating_mul(m as i64)
    }
    #[cfg(not(target_pointer_width = "64"))]
    {
        saturating_mul_u32_halves(y, m)
    }
}

/// [`saturating_mul_u32`] from 32-bit halves: `y m = 2^32 A + B` with
/// `A = (y >> 32) m` (`|A| < 2^63`) and `B = (y mod 2^32) m < 2^64`; the
/// product fits an `i64` exactly when `c = A + (B >> 32)` is within
/// `[-2^31, 2^31)`, and is then `2^32 c + (B mod 2^32)`. Two 32x32-bit
/// products and one range check, inline (the general
/// [`mul_shift_halves`] is a call with checks on `s` and `m`).
#[inline]
#[cfg_attr(target_pointer_width = "64", allow(dead_code))]
pub(crate) fn saturating_mul_u32_halves(y: i64, m: u32) -> i64 {
    let a = ((y >> 32) as i32 as i64) * m as i64;
    let b = (y as u32 as u64) * m as u64;
    // |A| <= 2^31 (2^32 - 1) and B >> 32 < 2^32: no overflow.
    let c = a + (b >> 32) as i64;
    if (-(1 << 31)..1 << 31).contains(&c) {
        (c << 32) | (b as u32 as i64)
    } else if y < 0 {
        i64::MIN
    } else {
        i64::MAX
    }
}

/// `floor(y m / 2^s)` for `m < 2^32` and `s < 64` whose value the caller
/// knows to lie within `+-2^62` (then equal to [`mul_shift`], without its
/// saturation and its checks on `s` and `m`); outside that range the value
/// is meaningless, but computed without overflow panics.
///
/// From 32-bit halves on 32-bit targets, as in [`mul_shift_halves`]:
/// `y m = 2^32 A + B`, `c = A + (B >> 32)`; for `s < 32` the quotient is
/// `c 2^(32 - s) + ((B mod 2^32) >> s)` (the second term below `2^(32 - s)`,
/// so an or), for `s >= 32` it is `c >> (s - 32)`.
#[inline(always)]
#[must_use]
pub(crate) fn mul_shift_in_range(y: i64, m: u32, s: u32) -> i64 {
    #[cfg(target_pointer_width = "64")]
    {
        ((y as i128 * m as i128) >> (s & 63)) as i64
    }
    #[cfg(not(target_pointer_width = "64"))]
    {
        mul_shift_in_range_halves(y, m, s)
    }
}

/// [`mul_shift_in_range`] from 32-bit halves (tested on the host too).
#[inline(always)]
#[cfg_attr(target_pointer_width = "64", allow(dead_code))]
pub(crate) fn mul_shift_in_range_halves(y: i64, m: u32, s: u32) -> i64 {
    let a = ((y >> 32) as i32 as i64).wrapping_mul(m as i64);
    let b = (y as u32 as u64) * m as u64;
    let c = a.wrapping_add((b >> 32) as i64);
    if s < 32 {
        c.wrapping_shl(32 - s) | ((b as u32) >> s) as i64
    } else {
        c >> ((s - 32) & 63)
    }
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
    fn widening_mul_by_halves_is_the_exact_product() {
        let check = |a: i32, b: i32| {
            assert_eq!(widening_mul_by_halves(a, b), a as i64 * b as i64, "{a} * {b}");
            assert_eq!(widening_mul(a, b), a as i64 * b as i64, "{a} * {b}");
        };
        // Every carry of the halves: the words' extremes and the 16-bit
        // boundaries, with both signs.
        let mut edges = std::vec![0i32, i32::MAX, i32::MIN, i32::MIN + 1, i32::MAX - 1];
        for k in [15, 16, 17, 31] {
            for d in [-1i64, 0, 1] {
                for sign in [1i64, -1] {
                    edges.push((sign * ((1i64 << k) + d)).clamp(i32::MIN as i64, i32::MAX as i64) as i32);
                }
            }
        }
        for &a in &edges {
            for &b in &edges {
                check(a, b);
            }
        }
        let mut s = 0x5EED_0F4A_1F00_u64;
        for _ in 0..200_000 {
            let r = rng(&mut s);
            // Magnitudes of every bit length.
            check((r as i32) >> ((r >> 32) % 32), ((r >> 16) as i32) >> ((r >> 40) % 32));
        }
    }

    #[test]
    fn small_products_by_halves_equal_the_wrapping_product() {
        let check = |y: i64, s: i32| {
            assert_eq!(mul_small_by_halves(y, s), y.wrapping_mul(s as i64), "{y} * {s}");
            assert_eq!(mul_small(y, s), y.wrapping_mul(s as i64), "{y} * {s}");
        };
        let ys =
            [0, 1, -1, i64::MAX, i64::MIN, 1 << 49, -(1 << 49), (1 << 32) - 1, 1 << 32, 0xFFFF, 0x1_0000, -0x1_0000];
        let ss = [0, 1, -1, 1 << 15, -(1 << 15), (1 << 15) - 1, -(1 << 15) + 1, 4096, -4100, 7];
        for y in ys {
            for s in ss {
                check(y, s);
            }
        }
        let mut x = 0x0BAD_CAFE_1234_5678u64;
        for _ in 0..200_000 {
            let r = rng(&mut x);
            let s = ((rng(&mut x) as i32) >> 16).clamp(-(1 << 15), 1 << 15);
            check((r as i64) >> (r % 64), s >> (r % 16));
        }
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
    /// Entries around the edges of the fast path's ranges, and typical ones.
    fn entry(r: u64) -> i64 {
        let hi: [i64; 9] =
            [0, -1, 1, 1 << 30, (1 << 30) - 1, -(1 << 30), -(1 << 30) - 1, i32::MAX as i64, i32::MIN as i64];
        let lo: [u32; 6] = [0, 1, u32::MAX, 1 << 31, (1 << 31) - 1, r as u32];
        match r % 5 {
            0 => (hi[(r >> 8) as usize % hi.len()] << 32) | lo[(r >> 16) as usize % lo.len()] as i64,
            1 => r as i64,
            2 => (r as i64) >> (r >> 58),
            _ => (r as i64) >> 28, // |entry| < 2^4: what matrices hold
        }
    }

    fn coordinate(r: u64) -> i32 {
        let edge = [0, 1, -1, 1 << 30, (1 << 30) + 1, -(1 << 30), -(1 << 30) + 1, i32::MIN, i32::MAX, 1 << 16];
        match r % 4 {
            0 => edge[(r >> 8) as usize % edge.len()],
            1 => r as i32,
            _ => (r as i32) >> 8, // |b| < 2^23: up to 128 units
        }
    }

    fn matrix(a: [[i64; 4]; 4]) -> Mat4 {
        Mat4::from_rows_wide(a.map(|r| r.map(Fx64::from_bits)))
    }

    use super::super::wide::Fx64;

    #[test]
    fn smlal_rows_equal_i128() {
        let mut s = 0x0DDB_1A5E_5BAD_5EEDu64;
        let mut fast = 0;
        for _ in 0..100_000 {
            let a: [[i64; 4]; 4] = core::array::from_fn(|_| core::array::from_fn(|_| entry(rng(&mut s))));
            let b: [i32; 4] = core::array::from_fn(|_| coordinate(rng(&mut s)));
            let m = matrix(a);
            assert_eq!(mat_vec_shr16_smlal::<4>(&m, b), mat_vec_shr16_i128::<4>(&m, b), "{a:?} {b:?}");
            assert_eq!(mat_vec_shr16_smlal::<3>(&m, b), mat_vec_shr16_i128::<3>(&m, b), "{a:?} {b:?}");
            // The prepared form: entries split once, range checked once.
            let prepared = mat_vec_shr16_narrow_smlal::<4>(&m, &split_rows(&m), entries_narrow(&m), b);
            assert_eq!(prepared, mat_vec_shr16_i128::<4>(&m, b), "{a:?} {b:?}");
            // Where the fast path claims its range, it must be exact itself.
            let b_ok = b.iter().all(|&v| (-(1 << 30) + 1..=1 << 30).contains(&v));
            for row in a {
                let (v, o) = dot4_shr16_smlal(row, b);
                let a_ok = row.iter().all(|&e| (-(1 << 30)..1 << 30).contains(&(e >> 32)));
                assert_eq!(o >> 31 == 0, a_ok, "{row:?}");
                if a_ok && b_ok {
                    fast += 1;
                    assert_eq!(v, dot4_shr16_i128(row, b), "{row:?} {b:?}");
                }
            }
        }
        assert!(fast > 20_000, "fast path taken {fast} times");
    }

    #[test]
    fn smlal_extremes_of_the_fast_range() {
        // Every product at its largest, both signs: the sums just fit.
        let top = ((1i64 << 30) - 1) << 32 | 0x7FFF_FFFF; // ah = 2^30 - 1, al = 2^31 - 1
        let bottom = -(1i64 << 62) | 0x8000_0000; // ah = -2^30 + 1, al = -2^31
        let low_min = -(1i64 << 62); // ah = -2^30, al = 0
        for e in [top, bottom, low_min, (1 << 62) - 1, -(1 << 62) + (1 << 31)] {
            for bk in [1 << 30, -(1 << 30) + 1, 1, -1, 0] {
                for signs in 0..16u32 {
                    let a: [i64; 4] = core::array::from_fn(|k| if signs >> k & 1 == 1 { e } else { top });
                    let (v, o) = dot4_shr16_smlal(a, [bk; 4]);
                    assert_eq!(o >> 31, 0);
                    assert_eq!(v, dot4_shr16_i128(a, [bk; 4]), "{a:?} {bk}");
                }
            }
        }
    }

    #[test]
    fn mul_shift_edges() {
        let ys = [
            0,
            1,
            -1,
            i64::MAX,
            i64::MIN,
            1 << 32,
            -(1 << 32),
            (1 << 32) - 1,
            1 << 62,
            -(1 << 62),
            12345 << 20,
            i32::MAX as i64,
            i32::MIN as i64,
            i32::MAX as i64 + 1,
            i32::MIN as i64 - 1,
        ];
        let ms = [1u64, 2, 3, 1 << 31, (1 << 31) + 1, (1 << 32) - 1, 1 << 32, 0xDEAD_BEEF];
        for y in ys {
            for m in ms {
                for s in -70..=100 {
                    for round in [false, true] {
                        let reference = mul_shift_i128(y, m, s, round);
                        assert_eq!(mul_shift_halves(y, m, s, round), reference, "{y} {m} {s} {round}");
                        assert_eq!(mul_shift(y, m, s, round), reference, "{y} {m} {s} {round}");
                        if let (true, Ok(y), Ok(m)) = ((0..32).contains(&s), i32::try_from(y), u32::try_from(m)) {
                            assert_eq!(mul_shift_i32(y, m, s as u32, round), reference, "{y} {m} {s} {round}");
                        }
                    }
                }
                if m < 1 << 32 {
                    assert_eq!(mul_shift_halves(y, m, 0, false), y.saturating_mul(m as i64), "{y} {m}");
                    assert_eq!(saturating_mul_u32(y, m as u32), y.saturating_mul(m as i64), "{y} {m}");
                    let halves = saturating_mul_u32_halves(y, m as u32);
                    assert_eq!(halves, y.saturating_mul(m as i64), "{y} {m}");
                }
            }
        }
    }

    /// Shifts past every bit of the product: 0, or -1 rounding a negative
    /// product down, and no overflow of the rounding bias (s >= 128).
    #[test]
    fn shifts_past_the_product() {
        // |y m| < 2^96: from s = 97 on the quotient is below 1/2.
        for s in [97, 126, 127, 128, 129, 200, i32::MAX] {
            for (y, m) in [(1i64, 1u64), (-1, 1), (i64::MAX, 1 << 32), (i64::MIN, 1 << 32), (0, 3)] {
                let floor = if y < 0 { -1 } else { 0 };
                assert_eq!(mul_shift_i128(y, m, s, false), floor, "{y} {m} {s}");
                assert_eq!(mul_shift_halves(y, m, s, false), floor, "{y} {m} {s}");
                assert_eq!(mul_shift_i128(y, m, s, true), 0, "{y} {m} {s}");
                assert_eq!(mul_shift(y, m, s, true), 0, "{y} {m} {s}");
            }
        }
    }

    #[test]
    fn in_range_products_equal_the_saturating_ones() {
        // Every shift below 64, multipliers up to 2^32 - 1 and multiplicands
        // whose quotient lies within +-2^62 (at its ends too), against
        // mul_shift, on both forms.
        let mut x = 0x2545_F491_4F6C_DD1Du64;
        let ms = [1u32, 2, 3, 1 << 31, (1 << 31) + 1, u32::MAX, 0xDEAD_BEEF];
        for n in 0..400_000u32 {
            let s = n % 64;
            let m = if n % 3 == 0 { ms[(n / 3) as usize % ms.len()] } else { rng(&mut x) as u32 | 1 };
            // |y| below 2^(62 + s) / m, so the quotient is within 2^62.
            let limit = ((1i128 << (62 + s)) / m as i128).min(i64::MAX as i128) as i64;
            let r = rng(&mut x);
            let y = match n % 5 {
                0 => limit,
                1 => -limit,
                2 => (r % limit as u64) as i64 * if r >> 63 == 1 { -1 } else { 1 },
                _ => ((r as i64) >> (r % 64)).clamp(-limit, limit),
            };
            let reference = mul_shift_i128(y, m as u64, s as i32, false);
            assert!(reference.unsigned_abs() <= 1 << 62, "{y} {m} {s}");
            assert_eq!(mul_shift_in_range(y, m, s), reference, "{y} {m} {s}");
            assert_eq!(mul_shift_in_range_halves(y, m, s), reference, "{y} {m} {s}");
        }
        // Outside the range: no panic.
        for y in [i64::MAX, i64::MIN] {
            for s in 0..64 {
                let _ = (mul_shift_in_range(y, u32::MAX, s), mul_shift_in_range_halves(y, u32::MAX, s));
            }
        }
    }

    proptest::proptest! {
        #[test]
        fn smlal_rows_equal_i128_prop(
            a in proptest::array::uniform4(proptest::array::uniform4(proptest::prop_oneof![
                proptest::num::i64::ANY,
                -(1i64 << 62)..(1i64 << 62),
                -(1i64 << 36)..(1i64 << 36),
            ])),
            b in proptest::array::uniform4(proptest::prop_oneof![
                proptest::num::i32::ANY,
                -(1i32 << 30)..=(1i32 << 30),
                -(1i32 << 24)..(1i32 << 24),
            ]),
        ) {
            let m = matrix(a);
            proptest::prop_assert_eq!(mat_vec_shr16_smlal::<4>(&m, b), mat_vec_shr16_i128::<4>(&m, b));
            // The prepared form, its entries checked once.
            let (narrow, split) = (entries_narrow(&m), split_rows(&m));
            proptest::prop_assert_eq!(
                mat_vec_shr16_narrow_smlal::<4>(&m, &split, narrow, b),
                mat_vec_shr16_i128::<4>(&m, b)
            );
            proptest::prop_assert_eq!(
                mat_vec_shr16_narrow_smlal::<3>(&m, &split, narrow, b),
                mat_vec_shr16_i128::<3>(&m, b)
            );
        }

        #[test]
        fn mul_shift_halves_equal_i128_prop(
            y in proptest::num::i64::ANY,
            m in 1u64..=(1u64 << 32),
            s in -70i32..100,
            round in proptest::bool::ANY,
        ) {
            proptest::prop_assert_eq!(mul_shift_halves(y, m, s, round), mul_shift_i128(y, m, s, round));
            proptest::prop_assert_eq!(mul_shift(y, m, s, round), mul_shift_i128(y, m, s, round));
        }

        #[test]
        fn mul_shift_i32_equals_i128_prop(
            y in proptest::num::i32::ANY,
            m in 1u32..,
            s in 0u32..32,
            round in proptest::bool::ANY,
        ) {
            proptest::prop_assert_eq!(mul_shift_i32(y, m, s, round), mul_shift_i128(y as i64, m as u64, s as i32, round));
        }

        #[test]
        fn saturating_mul_u32_halves_equals_saturating_mul(y in proptest::num::i64::ANY, m in proptest::num::u32::ANY) {
            proptest::prop_assert_eq!(saturating_mul_u32_halves(y, m), y.saturating_mul(m as i64));
            // Around the products that just fit and just overflow.
            if m > 0 {
                for edge in [i64::MAX / m as i64, i64::MIN / m as i64] {
                    for y in [edge - 1, edge, edge + 1] {
                        proptest::prop_assert_eq!(saturating_mul_u32_halves(y, m), y.saturating_mul(m as i64));
                    }
                }
            }
        }
    }
}
