//! A normalised integer reciprocal: one division, reused by many products.
//!
//! The perspective divide (one per vertex), triangle setup (one per
//! triangle) and perspective-correct interpolation (one per pixel) all need
//! `y / x` for several `y` and one `x`. [`Reciprocal`] computes `1 / x` once
//! as a 32-bit mantissa with an exponent, like a tiny float made of
//! integers, so each quotient becomes one widening multiply and a shift.
//!
//! For `x` with `s` leading zeros, `x` is normalised to `d`, its top 32
//! significant bits (`2^31 <= d < 2^32`), and
//!
//! ```text
//! m = floor(2^63 / d),  1/x ≈ m / 2^(95 - s),   2^31 <= m <= 2^32
//! ```
//!
//! The relative error is below 2^-30 (truncating `x` to 32 bits and the floor
//! each contribute at most 2^-31); powers of two are exact. The result is a
//! pure function of `x`, the same on every target.
//!
//! 64-bit targets divide (on x86-64 one `div` of a 64-bit dividend by a
//! 32-bit divisor). 32-bit targets use no division instruction (a Cortex-M0
//! has none, and a 64-bit division by a library call is slow): `m` starts
//! from a 256-entry table indexed by the 8 bits after `d`'s leading one (9
//! correct bits), takes two Newton–Raphson steps `X <- X (2 - D X)` in 1.31
//! fixed point with 32x32-bit products (about 30 correct bits), and is then
//! corrected to the exact floor by the sign of the remainder `2^63 - m d`,
//! computed modulo 2^64.

/// `1 / x` as `mantissa / 2^shift`; see the [module docs](self).
///
/// Eight bytes, 4-aligned: the mantissa in [2^31, 2^32] is kept as
/// `mantissa - 1`, which fits a `u32` (a `u64` made every vertex that holds
/// one 8-aligned and 8 bytes larger on a 32-bit core).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Reciprocal {
    mantissa_minus_one: u32,
    shift: u32,
}

impl Reciprocal {
    /// The reciprocal of 1.
    pub const ONE: Self = Self::new(1 << 32, 32);

    /// Not a reciprocal (shift 0, outside every valid one's [32, 95]): a
    /// crate-internal "empty" marker that no public constructor produces.
    pub(crate) const UNSET: Self = Self { mantissa_minus_one: 0, shift: 0 };

    /// From a mantissa in [2^31, 2^32] and a shift in [32, 95] (the
    /// callers' ranges, not checked).
    #[inline(always)]
    const fn new(mantissa: u64, shift: u32) -> Self {
        Self { mantissa_minus_one: (mantissa - 1) as u32, shift }
    }

    /// Whether this is [`UNSET`](Self::UNSET).
    #[inline(always)]
    pub(crate) const fn is_unset(self) -> bool {
        self.shift == 0
    }

    /// The reciprocal of a positive integer; `None` for zero.
    #[inline]
    #[must_use]
    pub fn of(x: u64) -> Option<Self> {
        if x == 0 {
            return None;
        }
        let s = x.leading_zeros();
        if !DIVIDES && x & (x - 1) == 0 {
            // A power of two: 1/x = 2^32 / 2^(95 - s), exactly what the
            // general path computes (d = 2^31, floor(2^63 / d) = 2^32), taken
            // past the iteration (every pixel of an orthographic draw has a
            // power of two here); one division computes it as fast.
            return Some(Self::new(1 << 32, 95 - s));
        }
        let d = ((x << s) >> 32) as u32;
        Some(Self::new(recip_normalised(d), 95 - s))
    }

    /// [`of`](Self::of) for a 32-bit `x`: the same value, without 64-bit
    /// shifts and counts (several instructions fewer on a 32-bit core).
    ///
    /// Kept beside `of` rather than sharing a helper with it: the shared
    /// form measured 16 % slower on the host's textured frames.
    #[inline]
    #[must_use]
    pub fn of_u32(x: u32) -> Option<Self> {
        if x == 0 {
            return None;
        }
        // As a u64, x has s + 32 leading zeros.
        let s = x.leading_zeros();
        if !DIVIDES && x & (x - 1) == 0 {
            return Some(Self::new(1 << 32, 63 - s));
        }
        Some(Self::new(recip_normalised(x << s), 63 - s))
    }

    /// The [`mantissa`](Self::mantissa) and [`shift`](Self::shift) of
    /// [`of_u32`](Self::of_u32)`(max(x, 1))`, without the compact form (and
    /// without `of_u32`'s shortcut for powers of two, whose value the
    /// general path computes too): for the per-pixel divide of
    /// perspective-correct interpolation, where the form's `- 1` and `+ 1`
    /// were on the chain each pixel waits for (64-bit targets), and for its
    /// proven pixels on 32-bit ones (`PerspectiveVaryings::in_range`).
    #[inline(always)]
    #[cfg_attr(not(any(target_pointer_width = "64", fixel_narrow_long_multiply)), allow(dead_code))]
    pub(crate) fn parts_of_u32(x: u32) -> (u64, u32) {
        let x = x.max(1);
        let s = x.leading_zeros();
        (recip_normalised(x << s), 63 - s)
    }

    /// Rebuilds a reciprocal from its [`mantissa`](Self::mantissa) and
    /// [`shift`](Self::shift) (e.g. after storing them compactly); `None`
    /// unless `mantissa` is in [2^31, 2^32] and `shift` in [32, 95], the
    /// ranges [`of`](Self::of) produces.
    #[must_use]
    pub const fn from_parts(mantissa: u64, shift: u32) -> Option<Self> {
        if mantissa < 1 << 31 || mantissa > 1 << 32 || shift < 32 || shift > 95 {
            return None;
        }
        Some(Self::new(mantissa, shift))
    }

    /// The mantissa `m`, in [2^31, 2^32] (2^31 only for `x` just below a
    /// power of two, e.g. `u64::MAX`).
    #[inline]
    #[must_use]
    pub const fn mantissa(self) -> u64 {
        self.mantissa_minus_one as u64 + 1
    }

    /// The exponent: `1/x ≈ mantissa / 2^shift`, with `shift` in [32, 95].
    #[inline]
    #[must_use]
    pub const fn shift(self) -> u32 {
        self.shift
    }

    /// `y / x` scaled by `2^extra`, rounded towards negative infinity.
    ///
    /// Saturates to the `i64` range.
    #[inline]
    #[must_use]
    pub fn mul_floor(self, y: i64, extra: u32) -> i64 {
        super::wide_mul::mul_shift(y, self.mantissa(), self.shift_less(extra), false)
    }

    /// `y / x` scaled by `2^extra`, rounded to nearest (ties towards +inf).
    ///
    /// Saturates to the `i64` range.
    #[inline]
    #[must_use]
    pub fn mul_round(self, y: i64, extra: u32) -> i64 {
        super::wide_mul::mul_shift(y, self.mantissa(), self.shift_less(extra), true)
    }

    /// `shift - extra` as `mul_shift`'s `i32` shift, clamped at `i32::MIN`
    /// (reached only for `extra` above 2^31, where every nonzero product
    /// saturates either way).
    #[inline(always)]
    fn shift_less(self, extra: u32) -> i32 {
        (self.shift as i64 - extra as i64).max(i32::MIN as i64) as i32
    }
}

/// Initial estimates `round(2^25 / (513 + 2k))`: `2^15 / D` for `D` in the
/// middle of the `k`-th of 256 intervals of [0.5, 1).
static ESTIMATE: [u16; 256] = {
    let mut t = [0u16; 256];
    let mut k = 0;
    while k < 256 {
        t[k] = ((1u32 << 26) / (513 + 2 * k as u32)).div_ceil(2) as u16;
        k += 1;
    }
    t
};

/// Whether [`recip_normalised`] divides (64-bit targets): then powers of
/// two take the general path, as fast as their shortcut and the same
/// value.
const DIVIDES: bool = cfg!(target_pointer_width = "64");

/// `floor(2^63 / d)` for `2^31 <= d < 2^32`.
///
/// On 64-bit targets the hardware divider is faster than the iteration:
/// on x86-64 one `div` of the 64-bit `2^63` by the 32-bit `d`
/// (`div_2_63_by`), elsewhere Rust's `u64 / u64`; on others
/// [`recip_newton`] computes the same value without dividing. They are
/// proven equal (see the tests).
#[inline]
fn recip_normalised(d: u32) -> u64 {
    #[cfg(target_arch = "x86_64")]
    {
        div_2_63_by(d)
    }
    #[cfg(all(target_pointer_width = "64", not(target_arch = "x86_64")))]
    {
        // `d` has bit 31 set; or-ing it in tells the compiler `d != 0`.
        (1u64 << 63) / (d | 1 << 31) as u64
    }
    #[cfg(not(target_pointer_width = "64"))]
    {
        recip_newton(d)
    }
}

/// [`recip_normalised`] on x86-64 by one `div` of the 64-bit `2^63` by
/// the 32-bit `d`, which Rust cannot express (its `u64 / u64` is the full
/// 64-bit `div`, 3 cycles longer and slower in throughput here). Measured
/// on the host's 320×240 Rgb565 frames (alternating `--profile` loops,
/// minimum of 10-14 rounds): in the per-pixel divide (with
/// [`Reciprocal::parts_of_u32`]) textured-nearest 0.456 → 0.442 ms (−3 %)
/// and bilinear 0.685 → 0.655 ms (−4 %); in the vertices' and triangles'
/// reciprocals the Gouraud sphere 0.196 → 0.194 ms (−1 %, every function
/// 64-byte aligned in both builds, so that layout does not decide).
#[cfg(target_arch = "x86_64")]
#[inline(always)]
#[allow(unsafe_code)]
fn div_2_63_by(d: u32) -> u64 {
    let d = d | 1 << 31;
    if d == 1 << 31 {
        // The one quotient of 2^32, which `div` could not return.
        return 1 << 32;
    }
    let q: u32;
    // SAFETY: `div r32` divides edx:eax = 2^63 by `d` and faults only for a
    // zero divisor or a quotient of 2^32 or more; here 2^31 < d < 2^32, so
    // the quotient lies in (2^31, 2^32). It reads and writes only the
    // registers named (and the flags, which `asm!` assumes clobbered).
    unsafe {
        core::arch::asm!(
            "div {d:e}",
            d = in(reg) d,
            inout("eax") 0u32 => q,
            inout("edx") 1u32 << 31 => _,
            options(pure, nomem, nostack),
        );
    }
    q as u64
}

/// `floor(2^63 / d)` for `2^31 <= d < 2^32`, without dividing.
#[inline]
#[cfg_attr(target_pointer_width = "64", allow(dead_code))]
fn recip_newton(d: u32) -> u64 {
    // D = d / 2^32 in [0.5, 1) held as 1.31: dq = d >> 1, so D' = dq / 2^31
    // is in [0.5, 1) too. X ~ 1/D in 1.31, in 32 bits throughout: the
    // estimate is below 2, and a step X (2 - D' X) is at most 1/D' <= 2,
    // equal only for X = 2. So every product is one 32 x 32 -> 64-bit
    // multiply (`umull` on ARMv7-M, where 64-bit operands took two more
    // multiplies each).
    let dq = d >> 1;
    let mut x = (ESTIMATE[((d >> 23) & 0xFF) as usize] as u32) << 16;
    for _ in 0..2 {
        // D X in 1.31, near 2^31 (and above 2^30: D', X >= 1/2 and 1).
        let dx = ((dq as u64 * x as u64) >> 31) as u32;
        let e = 0u32.wrapping_sub(dx); // 2 - D X = 2^32 - dx
        x = ((x as u64 * e as u64) >> 31) as u32;
    }
    // m = 2^63 / d = 2^31 / D, which is X in 1.31.
    let mut m = x as u64;
    // Exact floor: r = 2^63 - m d is small, so its value modulo 2^64 read as
    // i64 is the true remainder. At most a few steps either way.
    let mut r = (1u64 << 63).wrapping_sub(m.wrapping_mul(d as u64)) as i64;
    while r < 0 {
        m -= 1;
        r += d as i64;
    }
    while r >= d as i64 {
        m += 1;
        r -= d as i64;
    }
    m
}

#[cfg(test)]
mod tests {
    use super::*;

    fn check(x: u64) {
        let r = Reciprocal::of(x).unwrap();
        let approx = r.mantissa() as f64 / 2f64.powi(r.shift as i32);
        let exact = 1.0 / x as f64;
        assert!(((approx - exact) / exact).abs() < 2f64.powi(-30), "x = {x}: {approx} vs {exact}");
    }

    #[test]
    fn relative_error_below_2_pow_minus_30() {
        for x in 1..20_000u64 {
            check(x);
        }
        let mut s = 0x9E37_79B9_7F4A_7C15u64;
        for _ in 0..20_000 {
            s ^= s << 13;
            s ^= s >> 7;
            s ^= s << 17;
            check((s >> (s % 60)).max(1));
        }
        check(u64::MAX);
    }

    /// Both ends of the `u32` range, every power of two and its
    /// neighbours, and random values of every bit length.
    fn test_u32s() -> impl Iterator<Item = u32> {
        let powers = (0..32).flat_map(|k| [-1i64, 0, 1].map(|d| ((1i64 << k) + d).clamp(0, u32::MAX as i64) as u32));
        let mut s = 0x2545_F491u32;
        let random = (0..200_000).map(move |_| {
            s ^= s << 13;
            s ^= s >> 17;
            s ^= s << 5;
            s >> (s % 32)
        });
        (0..70_000).chain(u32::MAX - 70_000..=u32::MAX).chain(powers).chain(random)
    }

    #[test]
    fn of_u32_equals_of() {
        for x in test_u32s() {
            assert_eq!(Reciprocal::of_u32(x), Reciprocal::of(x as u64), "x = {x}");
        }
    }

    /// `parts_of_u32` is `of_u32`'s mantissa and shift (0 taken as 1).
    #[test]
    fn parts_of_u32_equal_of_u32() {
        for x in test_u32s() {
            let r = Reciprocal::of_u32(x.max(1)).unwrap();
            assert_eq!(Reciprocal::parts_of_u32(x), (r.mantissa(), r.shift()), "x = {x}");
        }
    }

    #[test]
    fn newton_raphson_equals_the_exact_floor() {
        let check = |d: u32| {
            assert_eq!(recip_newton(d), (1u64 << 63) / d as u64, "d = {d:#x}");
            assert_eq!(recip_normalised(d), recip_newton(d));
        };
        for k in 0..(1u32 << 16) {
            check((1 << 31) + k);
            check(u32::MAX - k);
            check((1u32 << 31) | (k << 15));
            check((1u32 << 31) | (k << 15) | 0x7FFF);
        }
        let mut s = 0x2545_F491u32;
        for _ in 0..1_000_000 {
            s ^= s << 13;
            s ^= s >> 17;
            s ^= s << 5;
            check(s | (1 << 31));
        }
    }

    #[test]
    fn powers_of_two_are_exact() {
        // Whether or not the path for them runs (it does not when dividing):
        // mantissa 2^32, shift 32 + k.
        for k in 0..64 {
            assert_eq!(Reciprocal::of(1 << k), Some(Reciprocal::new(1 << 32, 32 + k)), "2^{k}");
        }
        for k in 0..63 {
            let r = Reciprocal::of(1 << k).unwrap();
            assert_eq!(r.mul_floor(1 << 62, 0), 1 << (62 - k));
            assert_eq!(r.mul_floor(-(1 << 40), 0), -(1i64 << 40) >> k);
        }
        assert_eq!(Reciprocal::of(1).unwrap(), Reciprocal::ONE);
        assert_eq!(Reciprocal::of(0), None);
    }

    #[test]
    fn parts_round_trip_and_are_checked() {
        for x in [1u64, 3, 1000, u32::MAX as u64 + 7, u64::MAX] {
            let r = Reciprocal::of(x).unwrap();
            assert_eq!(Reciprocal::from_parts(r.mantissa(), r.shift()), Some(r));
        }
        assert_eq!(Reciprocal::from_parts((1 << 31) - 1, 40), None);
        assert_eq!(Reciprocal::of(u64::MAX).unwrap().mantissa(), 1 << 31);
        assert_eq!(Reciprocal::from_parts((1 << 32) + 1, 40), None);
        assert_eq!(Reciprocal::from_parts(1 << 32, 31), None);
        assert_eq!(Reciprocal::from_parts(1 << 32, 96), None);
    }

    #[test]
    fn both_ends_of_the_mantissa_fit_the_compact_form() {
        // 2^32 (powers of two) and 2^31 (just below one) are the extremes
        // `mantissa - 1` must hold in a u32.
        for x in [1u64, 2, 1 << 40, u64::MAX, (1 << 33) - 1, 3] {
            let r = Reciprocal::of(x).unwrap();
            assert_eq!(Reciprocal::from_parts(r.mantissa(), r.shift()), Some(r));
            assert!(!r.is_unset());
        }
        assert_eq!(Reciprocal::ONE.mantissa(), 1 << 32);
        assert!(Reciprocal::UNSET.is_unset() && !Reciprocal::ONE.is_unset());
        assert_eq!(Reciprocal::from_parts(1 << 32, 0), None);
        assert_eq!((core::mem::size_of::<Reciprocal>(), core::mem::align_of::<Reciprocal>()), (8, 4));
    }

    #[test]
    fn quotients() {
        let r = Reciprocal::of(3).unwrap();
        assert_eq!(r.mul_round(300, 0), 100);
        assert_eq!(r.mul_round(-300, 0), -100);
        assert_eq!(r.mul_floor(10, 0), 3);
        assert_eq!(r.mul_floor(-10, 0), -4);
        assert_eq!(r.mul_round(1, 16), 21845);
        // Saturation instead of overflow.
        assert_eq!(Reciprocal::ONE.mul_floor(i64::MAX, 10), i64::MAX);
        assert_eq!(Reciprocal::ONE.mul_floor(i64::MIN, 10), i64::MIN);
    }
}
