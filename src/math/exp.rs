//! Exponentials and logarithms of unit-interval values in integers: `e^-x`
//! for fog (lecture 15), `x^p` for gamma tables (lecture 4).
//!
//! Values in `[0, 1]` are carried as unsigned 0.32 fractions ("Q32": raw
//! `v 2^32`, so 1.0 is `2^32`, stored in a `u64`).
//!
//! - [`exp2_neg_q32`]: `2^-y` for `y >= 0`. The integer part of `y` is a
//!   shift; the 32 fractional bits `b_i` select factors
//!   `2^(-2^-i)`, multiplied together. The factors are computed at compile
//!   time by repeated integer square roots of 1/2 (each within 2 units of
//!   2^-32 of the exact value), so no constant is typed in. Error: below
//!   2^-28 relative (at most 32 rounded products).
//! - [`neg_log2_q32`]: `-log2 x` by the bit-by-bit squaring method (shift `x`
//!   into `[1, 2)`, square, a result bit is 1 when the square reaches 2).
//!   Error below 2^-28.
//! - [`exp_neg`]: `e^-x` for an [`Fx`] `x`, as `2^-(x log2 e)`.
//!   **Measured error** (test `exp_neg_error_is_measured`, every 16th raw
//!   value of `[0, 24]`): at most 0.5002 of a 16.16 step (0.50018 measured): the result is
//!   the correctly rounded value except within 2^-12 of a tie.
//!
//! Everything is `const fn`, so lookup tables built from these functions
//! can live in flash.

use super::fixed_point::{saturate_i32, Fx};

/// 1.0 in Q32.
pub const Q32_ONE: u64 = 1 << 32;

/// Fractional bits of `y` that [`exp2_neg_q32`] uses.
const EXP2_BITS: usize = 32;

/// `2^(-2^-(i+1))` in Q32 for `i` in `0..EXP2_BITS`.
const EXP2_FACTORS: [u64; EXP2_BITS] = build_exp2_factors();

const fn build_exp2_factors() -> [u64; EXP2_BITS] {
    let mut t = [0u64; EXP2_BITS];
    // 2^-1/2 = sqrt(1/2); each next factor is the square root of the last.
    let mut c = 1u64 << 31;
    let mut i = 0;
    while i < EXP2_BITS {
        c = super::fixed_point::isqrt_u64(c << 32);
        t[i] = c;
        i += 1;
    }
    t
}

/// `log2(e)` in 2.32 (`round(2^32 / ln 2)`).
const LOG2_E_Q32: u64 = 6_196_328_019;

/// `a b` for Q32 values below 2^32 (and `b <= 2^32`), rounded.
#[inline]
const fn mul_q32(a: u64, b: u64) -> u64 {
    // a < 2^32 and b <= 2^32 keep the product below 2^64.
    (a * b + (1 << 31)) >> 32
}

/// `2^-y` in Q32 for `y >= 0` given in 32.32 (raw `y 2^32`); see the module
/// docs. `y = 0` gives exactly 1.0 (`2^32`); `y >= 33` gives 0.
#[must_use]
pub const fn exp2_neg_q32(y: u64) -> u64 {
    let n = y >> 32;
    if n >= 33 {
        return 0;
    }
    let frac = y as u32;
    if frac == 0 {
        return Q32_ONE >> n;
    }
    let mut r = Q32_ONE - 1; // within 2^-32 of 1; keeps every product below 2^64
    let mut i = 0;
    while i < EXP2_BITS {
        if frac & (1 << (31 - i)) != 0 {
            r = mul_q32(r, EXP2_FACTORS[i]);
        }
        i += 1;
    }
    // r < 2^32 here: shift by n rounding to nearest.
    if n == 0 {
        r
    } else {
        (r + (1 << (n - 1))) >> n
    }
}

/// `-log2(x)` in 32.32 for `x` in `(0, 1]` given in Q32 (raw `x 2^32`,
/// `1 <= x <= 2^32`); `None` for `x = 0` or `x > 1`. The result lies in
/// `[0, 32]`.
#[must_use]
pub const fn neg_log2_q32(x: u64) -> Option<u64> {
    if x == 0 || x > Q32_ONE {
        return None;
    }
    // x = 2^-k z with z in [1, 2) as 2.62 (raw z 2^62).
    let k = x.leading_zeros() as u64 - 31; // x >= 2^(31 - lz): k = lz - 31
    let mut z = x << (x.leading_zeros() - 1); // 1.xxx at bit 62
    let mut frac = 0u64;
    let mut i = 0;
    // log2 z = sum of bits found by squaring.
    while i < 32 {
        let sq = ((z as u128 * z as u128) >> 62) as u64; // z^2 in 2.62, < 2^64
        frac <<= 1;
        if sq >= 2 << 62 {
            frac |= 1;
            z = sq >> 1;
        } else {
            z = sq;
        }
        i += 1;
    }
    // log2 x = log2 z - k, with log2 z = frac / 2^32 in [0, 1).
    if frac == 0 {
        Some(k << 32)
    } else {
        Some((k << 32) - frac)
    }
}

/// `x^p` in Q32 for `x` in `[0, 1]` (Q32) and a positive exponent `p` given
/// as `num / den` (e.g. `5 / 12` for sRGB's `1/2.4`). `x = 0` gives 0;
/// `p = 0` gives 1.
#[must_use]
pub const fn pow_q32(x: u64, num: u64, den: u64) -> u64 {
    if num == 0 || den == 0 {
        return Q32_ONE;
    }
    match neg_log2_q32(x) {
        None => 0,
        Some(l) => {
            // y = p (-log2 x), at most 32 * 2^32 * num / den.
            let y = (l as u128 * num as u128 / den as u128) as u64;
            exp2_neg_q32(y)
        }
    }
}

/// `e^-x` for `x >= 0`, within 0.5002 steps of the exact value (see
/// the module docs); negative `x` gives 1.
#[must_use]
pub const fn exp_neg(x: Fx) -> Fx {
    let b = x.to_bits();
    if b <= 0 {
        return Fx::ONE;
    }
    // y = x log2 e in 32.32: x raw (16.16) times 2.32 gives 48 fraction bits.
    let y = ((b as u128 * LOG2_E_Q32 as u128 + (1 << 15)) >> 16) as u64;
    let q = exp2_neg_q32(y);
    Fx::from_bits(saturate_i32(((q + (1 << 15)) >> 16) as i64))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn factors_match_the_exact_powers() {
        for (i, &c) in EXP2_FACTORS.iter().enumerate() {
            let exact = 2f64.powf(-(2f64.powi(-(i as i32 + 1)))) * 2f64.powi(32);
            assert!((c as f64 - exact).abs() <= 2.0, "{i}: {c} vs {exact}");
        }
    }

    #[test]
    fn exp2_and_log2_are_accurate() {
        assert_eq!(exp2_neg_q32(0), Q32_ONE);
        assert_eq!(exp2_neg_q32(1 << 32), 1 << 31);
        assert_eq!(exp2_neg_q32(40 << 32), 0);
        assert_eq!(neg_log2_q32(Q32_ONE), Some(0));
        assert_eq!(neg_log2_q32(1 << 30), Some(2 << 32));
        assert_eq!(neg_log2_q32(0), None);
        assert_eq!(neg_log2_q32(Q32_ONE + 1), None);
        let mut worst = (0f64, 0f64);
        for k in 1..20_000u64 {
            let y = k * 0x0001_3579_BDF1 % (30 << 32);
            let e = 2f64.powf(-(y as f64) / 2f64.powi(32));
            let got = exp2_neg_q32(y) as f64 / 2f64.powi(32);
            worst.0 = worst.0.max(((got - e).abs() - 2f64.powi(-32)) / e);
            let x = (k * 0x0000_8765_4321) % Q32_ONE + 1;
            let l = -(x as f64 / 2f64.powi(32)).log2();
            let got = neg_log2_q32(x).unwrap() as f64 / 2f64.powi(32);
            worst.1 = worst.1.max((got - l).abs());
        }
        assert!(worst.0 < 2f64.powi(-27), "exp2 relative error {}", worst.0);
        assert!(worst.1 < 2f64.powi(-28), "log2 error {}", worst.1);
    }

    #[test]
    fn exp_neg_error_is_measured() {
        let mut worst = 0f64;
        for raw in (0..=24 << 16).step_by(16) {
            let x = Fx::from_bits(raw);
            let e = (-x.to_num::<f64>()).exp();
            worst = worst.max((exp_neg(x).to_num::<f64>() - e).abs() * 65536.0);
        }
        std::println!("exp_neg: max error {worst:.5} steps");
        assert!(worst <= 0.5002, "{worst}");
        assert_eq!(exp_neg(Fx::from_num(-3)), Fx::ONE);
        assert_eq!(exp_neg(Fx::MAX), Fx::ZERO);
    }

    #[test]
    fn powers_for_gamma() {
        assert_eq!(pow_q32(0, 5, 12), 0);
        assert_eq!(pow_q32(Q32_ONE, 5, 12), Q32_ONE);
        assert_eq!(pow_q32(1 << 30, 1, 2), 1 << 31); // sqrt(1/4) = 1/2
        for k in 1..=255u64 {
            let x = (k << 32) / 255;
            let e = (x as f64 / 2f64.powi(32)).powf(1.0 / 2.2);
            let got = pow_q32(x, 10, 22) as f64 / 2f64.powi(32);
            assert!((got - e).abs() < 2f64.powi(-26), "{k}");
        }
    }
}
