//! Numbers of model files converted to [`Fx`] with integers only.
//!
//! Text numbers ([`parse_decimal`]) are decimal with an optional exponent,
//! as STL writers print them (`0.167500E+02`, lecture 4's TEATEST listing)
//! and OBJ writers print them (`-1.25`, `3`, `.5e-1`). Binary STL stores
//! IEEE 754 single-precision bits, converted by [`fx_from_f32_bits`] by
//! taking the bit fields apart. Both round exactly: the result is the
//! [`Fx`] nearest to the exact value of the input, ties to even, for inputs
//! of any length.
//!
//! Why exact rounding needs only 17 decimals: the midpoints between two
//! neighbouring [`Fx`] values are multiples of `2^-17`, which have at most 17
//! digits after the decimal point. The input truncated to 17 decimals
//! (`N * 10^-17`) and a "sticky" flag for any non-zero digit beyond decide
//! the rounding exactly: the input lies strictly between two multiples of
//! `10^-17`, so it is on the same side of every midpoint as `N` itself,
//! unless it equals `N` (no sticky digit).

use crate::math::Fx;

/// Why a number could not be converted.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum NumberError {
    /// The text is not a decimal number.
    Syntax,
    /// The value is outside the [`Fx`] range [-32768, 32768).
    OutOfRange,
    /// A binary float is NaN or infinite.
    NotFinite,
}

/// Decimals kept exactly (see the module docs).
const KEPT_DECIMALS: i64 = 17;

/// Largest decimal exponent a non-zero digit may have: `10^5 > 32768`.
const MAX_DIGIT_POWER: i64 = 4;

/// `10^k` for `k = 0..=22`.
const POW10: [u128; 23] = {
    let mut t = [1u128; 23];
    let mut k = 1;
    while k < 23 {
        t[k] = t[k - 1] * 10;
        k += 1;
    }
    t
};

/// Exponents beyond this magnitude are clamped (they already make every
/// digit either too large or far below the kept decimals).
const EXPONENT_CLAMP: i64 = 1_000_000;

/// Parses a decimal number: an optional sign, digits with an optional
/// decimal point (at least one digit), and an optional exponent `e` or `E`
/// with an optional sign and at least one digit. The whole slice must be the
/// number.
///
/// The result is rounded to the nearest [`Fx`] (ties to even); values
/// outside [-32768, 32768) after rounding give [`NumberError::OutOfRange`].
/// Runs in time linear in the length of the text and never panics.
///
/// ```
/// use fixel::geometry::load::number::parse_decimal;
/// use fixel::math::Fx;
/// assert_eq!(parse_decimal(b"0.167500E+02"), Ok(Fx::from_num(16.75)));
/// assert_eq!(parse_decimal(b"-.5e-1"), Ok(Fx::from_bits(-3277))); // -0.05 * 65536 = -3276.8
/// assert!(parse_decimal(b"1e5").is_err());
/// ```
pub fn parse_decimal(text: &[u8]) -> Result<Fx, NumberError> {
    let (negative, rest) = match text.split_first() {
        Some((b'-', r)) => (true, r),
        Some((b'+', r)) => (false, r),
        _ => (false, text),
    };
    // Mantissa: digits, '.', digits.
    let mantissa_len = rest.iter().position(|&c| !(c.is_ascii_digit() || c == b'.')).unwrap_or(rest.len());
    let (mantissa, tail) = rest.split_at(mantissa_len);
    let points = mantissa.iter().filter(|&&c| c == b'.').count();
    let digit_count = mantissa.len() - points;
    if points > 1 || digit_count == 0 {
        return Err(NumberError::Syntax);
    }
    let exponent = match tail.split_first() {
        None => 0,
        Some((b'e' | b'E', e)) => parse_exponent(e)?,
        Some(_) => return Err(NumberError::Syntax),
    };
    let int_len = mantissa.iter().position(|&c| c == b'.').unwrap_or(mantissa.len()) as i64;
    // Digit k (0-based, '.' skipped) has the value d * 10^(int_len - 1 - k + exponent).
    let mut n: u128 = 0;
    let mut sticky = false;
    let mut power = int_len - 1 + exponent;
    for &c in mantissa.iter().filter(|&&c| c != b'.') {
        let d = (c - b'0') as u128;
        if d != 0 {
            if power > MAX_DIGIT_POWER {
                return Err(NumberError::OutOfRange);
            }
            if power >= -KEPT_DECIMALS {
                n += d * POW10[(power + KEPT_DECIMALS) as usize];
            } else {
                sticky = true;
            }
        }
        power -= 1;
    }
    // n < 10^22 < 2^74, so n << 16 fits easily.
    let scale = POW10[KEPT_DECIMALS as usize];
    let scaled = n << 16;
    let (q, r) = (scaled / scale, scaled % scale);
    let up = match (2 * r).cmp(&scale) {
        core::cmp::Ordering::Greater => true,
        core::cmp::Ordering::Equal => sticky || q & 1 == 1,
        core::cmp::Ordering::Less => false,
    };
    signed_bits(q + up as u128, negative)
}

/// The exponent digits after `e`: optional sign, at least one digit.
fn parse_exponent(e: &[u8]) -> Result<i64, NumberError> {
    let (negative, digits) = match e.split_first() {
        Some((b'-', r)) => (true, r),
        Some((b'+', r)) => (false, r),
        _ => (false, e),
    };
    if digits.is_empty() || !digits.iter().all(u8::is_ascii_digit) {
        return Err(NumberError::Syntax);
    }
    let mut v: i64 = 0;
    for &c in digits {
        v = (v * 10 + (c - b'0') as i64).min(EXPONENT_CLAMP);
    }
    Ok(if negative { -v } else { v })
}

/// Applies the sign to a rounded magnitude in raw 16.16 units, checking the
/// [`Fx`] range.
fn signed_bits(magnitude: u128, negative: bool) -> Result<Fx, NumberError> {
    if negative {
        if magnitude > 1 << 31 {
            return Err(NumberError::OutOfRange);
        }
        Ok(Fx::from_bits((-(magnitude as i64)) as i32))
    } else {
        if magnitude > i32::MAX as u128 {
            return Err(NumberError::OutOfRange);
        }
        Ok(Fx::from_bits(magnitude as i32))
    }
}

/// Converts the bits of an IEEE 754 single-precision float (as stored in
/// binary STL, little-endian there) to the nearest [`Fx`], ties to even,
/// without any floating-point operation.
///
/// NaN and infinities give [`NumberError::NotFinite`], values outside
/// [-32768, 32768) after rounding [`NumberError::OutOfRange`].
///
/// ```
/// use fixel::geometry::load::number::fx_from_f32_bits;
/// use fixel::math::Fx;
/// assert_eq!(fx_from_f32_bits(16.75f32.to_bits()), Ok(Fx::from_num(16.75)));
/// assert!(fx_from_f32_bits(f32::NAN.to_bits()).is_err());
/// ```
pub fn fx_from_f32_bits(bits: u32) -> Result<Fx, NumberError> {
    let negative = bits >> 31 == 1;
    let exponent = ((bits >> 23) & 0xff) as i32;
    let fraction = (bits & 0x7f_ffff) as u128;
    if exponent == 0xff {
        return Err(NumberError::NotFinite);
    }
    // value = m * 2^e exactly.
    let (m, e) = if exponent == 0 { (fraction, -149) } else { (fraction | 1 << 23, exponent - 150) };
    // Raw 16.16 bits = m * 2^(e + 16), rounded.
    let shift = e + 16;
    let magnitude = if shift >= 0 {
        if shift > 40 {
            return Err(NumberError::OutOfRange);
        }
        m << shift
    } else {
        let s = (-shift) as u32;
        if s > 30 {
            0 // m < 2^24, so m * 2^-s < 1/4 rounds to zero
        } else {
            let q = m >> s;
            let r = m & ((1 << s) - 1);
            let half = 1u128 << (s - 1);
            q + (r > half || (r == half && q & 1 == 1)) as u128
        }
    };
    signed_bits(magnitude, negative)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn reference(v: f64) -> Fx {
        // f64 has 53 bits: exact enough for short decimal inputs here.
        Fx::from_bits((v * 65536.0).round_ties_even() as i32)
    }

    #[test]
    fn teatest_numbers() {
        assert_eq!(parse_decimal(b"0.167500E+02"), Ok(Fx::from_num(16.75)));
        assert_eq!(parse_decimal(b"0.505000E+02"), Ok(Fx::from_num(50.5)));
        assert_eq!(parse_decimal(b"0.000000E+00"), Ok(Fx::ZERO));
        assert_eq!(parse_decimal(b"0.986544E+00"), Ok(reference(0.986544)));
        assert_eq!(parse_decimal(b"0.221480E+01"), Ok(reference(2.2148)));
        assert_eq!(parse_decimal(b"-0.164599e2"), Ok(reference(-16.4599)));
    }

    #[test]
    fn exact_ties_and_sticky_digits() {
        // 2^-17 = 0.00000762939453125 is exactly half a step: ties to even (0).
        assert_eq!(parse_decimal(b"0.00000762939453125"), Ok(Fx::ZERO));
        // A digit far beyond 17 decimals breaks the tie upwards.
        assert_eq!(parse_decimal(b"0.0000076293945312500000000001"), Ok(Fx::from_bits(1)));
        // 3 * 2^-17 ties to even (2 steps).
        assert_eq!(parse_decimal(b"0.00002288818359375"), Ok(Fx::from_bits(2)));
        assert_eq!(parse_decimal(b"-0.00002288818359375"), Ok(Fx::from_bits(-2)));
        // Long inputs and huge exponents stay exact and bounded.
        assert_eq!(parse_decimal(b"000000000000000000000000001.5"), Ok(Fx::from_num(1.5)));
        assert_eq!(parse_decimal(b"1e-999999999999"), Ok(Fx::ZERO));
        assert_eq!(parse_decimal(b"0e999999999999"), Ok(Fx::ZERO));
        assert_eq!(parse_decimal(b"1e999999999999"), Err(NumberError::OutOfRange));
    }

    #[test]
    fn range_and_syntax() {
        assert_eq!(parse_decimal(b"-32768"), Ok(Fx::MIN));
        assert_eq!(parse_decimal(b"32768"), Err(NumberError::OutOfRange));
        assert_eq!(parse_decimal(b"32767.99999"), Ok(Fx::MAX)); // rounds to the top step
        assert_eq!(parse_decimal(b"32767.999999"), Err(NumberError::OutOfRange)); // rounds to 32768
        for bad in [&b""[..], b"-", b".", b"1.2.3", b"1e", b"1e+", b"e5", b"1x", b"nan", b"1,5", b"--1"] {
            assert_eq!(parse_decimal(bad), Err(NumberError::Syntax), "{:?}", core::str::from_utf8(bad));
        }
        assert_eq!(parse_decimal(b"5."), Ok(Fx::from_num(5)));
        assert_eq!(parse_decimal(b"+.25"), Ok(Fx::from_num(0.25)));
    }

    #[test]
    fn binary_floats() {
        for v in [0.0f32, -0.0, 1.0, -1.0, 0.1, 16.75, -32768.0, 1e-9, 3.0e-5, 12345.678, 7.629_394_5e-6] {
            assert_eq!(fx_from_f32_bits(v.to_bits()), Ok(reference(v as f64)), "{v}");
        }
        assert_eq!(fx_from_f32_bits(32768.0f32.to_bits()), Err(NumberError::OutOfRange));
        assert_eq!(fx_from_f32_bits(f32::INFINITY.to_bits()), Err(NumberError::NotFinite));
        assert_eq!(fx_from_f32_bits(f32::MIN_POSITIVE.to_bits() >> 3), Ok(Fx::ZERO)); // subnormal
        assert_eq!(fx_from_f32_bits(f32::MAX.to_bits()), Err(NumberError::OutOfRange));
    }
}
