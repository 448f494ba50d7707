//! Remainders by a constant without a division on cores that lack a long
//! multiply.
//!
//! A compiler turns `i % D` for a constant `D` into a multiply by a
//! reciprocal, but it needs the high word of a 32 x 32-bit product. Where
//! the core has none (`fixel_no_long_multiply`: ARMv6-M, see `build.rs`)
//! it calls the library's division instead, about 100 instructions on a
//! Cortex-M0. For `i < 2^15` a 32-bit product is enough.

/// The reciprocal of `D` for dividends below 2^15: `floor(i / D)` is
/// `(i MUL) >> SHIFT` with `SHIFT = 15 + ceil(log2 D)` and
/// `MUL = ceil(2^SHIFT / D)`.
///
/// Exact by Granlund and Montgomery's bound (1994, theorem 4.2):
/// `MUL D - 2^SHIFT < D <= 2^ceil(log2 D)`. `MUL <= 2^16`, so `i MUL < 2^31`
/// never overflows.
struct SmallReciprocal<const D: usize>;

impl<const D: usize> SmallReciprocal<D> {
    /// `15 + ceil(log2 D)`, for `1 <= D <= 2^15` (other `D` are clamped
    /// into that range, so that the constant is defined; they never take
    /// the multiply).
    const SHIFT: u32 = 15 + Self::DIVISOR.next_power_of_two().trailing_zeros();
    /// `ceil(2^SHIFT / D)`.
    const MUL: u32 = (1u64 << Self::SHIFT).div_ceil(Self::DIVISOR as u64) as u32;
    /// `D` clamped into `[1, 2^15]`.
    const DIVISOR: usize = if D == 0 {
        1
    } else if D > SMALL {
        SMALL
    } else {
        D
    };
}

/// Dividends below this take the multiply.
const SMALL: usize = 1 << 15;

/// `i % D`, for `D >= 1`. With `fixel_no_long_multiply` and `i`, `D` at
/// most 2^15 by [`rem_by_multiply`]; otherwise the `%` operator.
#[inline(always)]
#[must_use]
pub(crate) const fn rem<const D: usize>(i: usize) -> usize {
    #[cfg(fixel_no_long_multiply)]
    if i < SMALL && D <= SMALL {
        return rem_by_multiply::<D>(i);
    }
    i % D
}

/// `i % D` as `i - D floor(i MUL / 2^SHIFT)` ([`SmallReciprocal`]), for
/// `i < 2^15` and `1 <= D <= 2^15`.
#[inline(always)]
#[must_use]
#[cfg_attr(not(any(fixel_no_long_multiply, test)), allow(dead_code))]
const fn rem_by_multiply<const D: usize>(i: usize) -> usize {
    let q = ((i as u32) * SmallReciprocal::<D>::MUL) >> SmallReciprocal::<D>::SHIFT;
    i - q as usize * D
}

#[cfg(test)]
mod tests {
    use super::*;

    fn every_small_dividend<const D: usize>() {
        for i in 0..SMALL {
            if D <= SMALL {
                assert_eq!(rem_by_multiply::<D>(i), i % D, "{i} % {D}");
            }
            assert_eq!(rem::<D>(i), i % D, "{i} % {D}");
        }
        for i in [SMALL, SMALL + 1, usize::MAX, usize::MAX - 1, u32::MAX as usize] {
            assert_eq!(rem::<D>(i), i % D, "{i} % {D}");
        }
    }

    #[test]
    fn equals_the_remainder_for_every_small_dividend() {
        // Powers of two, their neighbours, the firmware's cache sizes
        // (12, 40) and the largest divisor the multiply takes.
        every_small_dividend::<1>();
        every_small_dividend::<2>();
        every_small_dividend::<3>();
        every_small_dividend::<7>();
        every_small_dividend::<12>();
        every_small_dividend::<31>();
        every_small_dividend::<32>();
        every_small_dividend::<33>();
        every_small_dividend::<40>();
        every_small_dividend::<41>();
        every_small_dividend::<1000>();
        every_small_dividend::<4095>();
        every_small_dividend::<16_385>();
        every_small_dividend::<32_767>();
        every_small_dividend::<32_768>();
        // Above it, the operator.
        every_small_dividend::<32_769>();
        every_small_dividend::<100_000>();
    }

    #[test]
    fn the_multiplier_and_shift_are_the_documented_ones() {
        assert_eq!((SmallReciprocal::<40>::SHIFT, SmallReciprocal::<40>::MUL), (21, 52_429));
        assert_eq!((SmallReciprocal::<1>::SHIFT, SmallReciprocal::<1>::MUL), (15, 1 << 15));
        assert_eq!((SmallReciprocal::<32_767>::SHIFT, SmallReciprocal::<32_767>::MUL), (30, 32_770));
        // The largest multipliers sit just above a power of two (below 2^16).
        assert_eq!((SmallReciprocal::<16_385>::SHIFT, SmallReciprocal::<16_385>::MUL), (30, 65_533));
        assert_eq!((SmallReciprocal::<32_768>::SHIFT, SmallReciprocal::<32_768>::MUL), (30, 1 << 15));
    }
}
