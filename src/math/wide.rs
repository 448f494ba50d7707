//! The wide formats: [`Fx64`] (32.32) and the vectors built on it.
//!
//! Matrices and clip-space positions need more than the 17 significant bits
//! 16.16 gives a value near 1: the rasterizer resolves 1/256 pixel, which at
//! 640 pixels across is 2^-19 of the view, so transforms carry 32
//! fractional bits (like an `f32`'s 24-bit mantissa, with margin) and narrow
//! to [`Fx`] only where a value leaves the geometry path.

use super::fixed_point::{round_shift, round_shift_i128, saturate_i32, Fx, FX_FRAC_BITS};
use super::vec::{Vec3, Vec4};
use core::ops::{Add, Neg, Sub};

/// A signed 32.32 fixed-point number: range [-2^31, 2^31), step 2^-32.
///
/// Used for matrix entries and clip-space coordinates.
pub type Fx64 = fixed::types::I32F32;

/// Fractional bits of [`Fx64`].
pub const FX64_FRAC_BITS: u32 = 32;

/// Widens an [`Fx`] to [`Fx64`] exactly.
#[inline]
#[must_use]
pub const fn widen(v: Fx) -> Fx64 {
    Fx64::from_bits((v.to_bits() as i64) << (FX64_FRAC_BITS - FX_FRAC_BITS))
}

/// Narrows an [`Fx64`] to [`Fx`], rounding to nearest and saturating.
#[inline]
#[must_use]
pub const fn narrow(v: Fx64) -> Fx {
    // round_shift cannot overflow (it shifts before adding the carry).
    Fx::from_bits(saturate_i32(round_shift(v.to_bits(), FX64_FRAC_BITS - FX_FRAC_BITS)))
}

/// Clamps an `i128` into the `i64` range.
#[inline]
#[must_use]
pub const fn saturate_i64(v: i128) -> i64 {
    if v > i64::MAX as i128 {
        i64::MAX
    } else if v < i64::MIN as i128 {
        i64::MIN
    } else {
        v as i64
    }
}

/// `floor(sqrt(v))` for a `u128`.
#[must_use]
pub const fn isqrt_u128(v: u128) -> u128 {
    if v < 2 {
        return v;
    }
    let mut rem = v;
    let mut root = 0u128;
    let mut bit = 1u128 << ((127 - v.leading_zeros()) & !1);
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

/// `n * 2^k / d` rounded to nearest (ties away from zero), exact for any
/// `i128` operands (long division, no intermediate overflow); `None` when
/// `d` is zero or the result does not fit an `i128`.
#[must_use]
pub fn div_shift_round(n: i128, d: i128, k: u32) -> Option<i128> {
    if d == 0 {
        return None;
    }
    let neg = (n < 0) != (d < 0);
    let (n, d) = (n.unsigned_abs(), d.unsigned_abs());
    let mut q = n / d;
    let mut r = n % d;
    for _ in 0..k {
        if q >> 126 != 0 {
            return None;
        }
        q <<= 1;
        // r < d <= 2^127, so 2r fits u128 only if d <= 2^127: compare first.
        if r >= d - r {
            r = r - (d - r);
            q |= 1;
        } else {
            r <<= 1;
        }
    }
    if r >= d - r {
        q += 1;
    }
    if q > i128::MAX as u128 {
        return None;
    }
    Some(if neg { -(q as i128) } else { q as i128 })
}

macro_rules! wide_vector {
    ($(#[$m:meta])* $name:ident { $($f:ident),+ }) => {
        $(#[$m])*
        #[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
        pub struct $name {
            $(#[doc = concat!("The ", stringify!($f), " component.")] pub $f: Fx64,)+
        }

        impl $name {
            /// All components zero.
            pub const ZERO: Self = Self { $($f: Fx64::ZERO),+ };

            /// Builds a vector from its components.
            #[inline]
            #[must_use]
            pub const fn new($($f: Fx64),+) -> Self {
                Self { $($f),+ }
            }

            /// The exact dot product with 64 fractional bits (saturating).
            #[inline]
            #[must_use]
            pub fn dot_wide(self, rhs: Self) -> i128 {
                let mut acc = 0i128;
                $(acc = acc.saturating_add(self.$f.to_bits() as i128 * rhs.$f.to_bits() as i128);)+
                acc
            }

            /// The dot product, rounded to [`Fx64`] and saturated.
            #[inline]
            #[must_use]
            pub fn dot(self, rhs: Self) -> Fx64 {
                Fx64::from_bits(saturate_i64(round_shift_i128(self.dot_wide(rhs), FX64_FRAC_BITS)))
            }

            /// This vector scaled to unit length, or `None` if it is zero.
            #[must_use]
            pub fn try_normalize(self) -> Option<Self> {
                // Squares have 64 fractional bits; the root of their sum has 32.
                let mut len2 = 0u128;
                $(len2 = len2.saturating_add((self.$f.to_bits() as i128).unsigned_abs().pow(2));)+
                if len2 == 0 {
                    return None;
                }
                // Keep extra root bits: shift by an even amount first.
                let s = len2.leading_zeros() & !1;
                let len = isqrt_u128(len2 << s) as i128; // 32 + s/2 fractional bits
                Some(Self { $($f: Fx64::from_bits(saturate_i64(div_shift_round(self.$f.to_bits() as i128, len, FX64_FRAC_BITS + s / 2)?))),+ })
            }
        }

        impl Add for $name {
            type Output = Self;
            #[inline]
            fn add(self, rhs: Self) -> Self {
                Self { $($f: self.$f.saturating_add(rhs.$f)),+ }
            }
        }

        impl Sub for $name {
            type Output = Self;
            #[inline]
            fn sub(self, rhs: Self) -> Self {
                Self { $($f: self.$f.saturating_sub(rhs.$f)),+ }
            }
        }

        impl Neg for $name {
            type Output = Self;
            #[inline]
            fn neg(self) -> Self {
                Self { $($f: self.$f.saturating_neg()),+ }
            }
        }
    };
}

wide_vector!(
    /// A 3D vector of [`Fx64`]: the precise form of [`Vec3`] used to build
    /// camera bases and rotation axes.
    DVec3 { x, y, z }
);
wide_vector!(
    /// A homogeneous 4D vector of [`Fx64`]: clip-space positions and the
    /// result of `Mat4 * v`.
    DVec4 { x, y, z, w }
);

impl DVec3 {
    /// Widens a [`Vec3`] exactly.
    #[inline]
    #[must_use]
    pub const fn from_vec3(v: Vec3) -> Self {
        Self::new(widen(v.x), widen(v.y), widen(v.z))
    }

    /// Narrows to a [`Vec3`], rounding.
    #[inline]
    #[must_use]
    pub const fn to_vec3(self) -> Vec3 {
        Vec3::new(narrow(self.x), narrow(self.y), narrow(self.z))
    }

    /// The cross product, each component exact before one rounding.
    #[must_use]
    pub fn cross(self, rhs: Self) -> Self {
        let w = |a: Fx64, b: Fx64, c: Fx64, d: Fx64| {
            let v =
                (a.to_bits() as i128 * b.to_bits() as i128).saturating_sub(c.to_bits() as i128 * d.to_bits() as i128);
            Fx64::from_bits(saturate_i64(round_shift_i128(v, FX64_FRAC_BITS)))
        };
        Self::new(w(self.y, rhs.z, self.z, rhs.y), w(self.z, rhs.x, self.x, rhs.z), w(self.x, rhs.y, self.y, rhs.x))
    }
}

impl DVec4 {
    /// Widens a [`Vec4`] exactly.
    #[inline]
    #[must_use]
    pub const fn from_vec4(v: Vec4) -> Self {
        Self::new(widen(v.x), widen(v.y), widen(v.z), widen(v.w))
    }

    /// Narrows to a [`Vec4`], rounding and saturating.
    #[inline]
    #[must_use]
    pub const fn to_vec4(self) -> Vec4 {
        Vec4::new(narrow(self.x), narrow(self.y), narrow(self.z), narrow(self.w))
    }

    /// The `x, y, z` part narrowed to a [`Vec3`] (`w` ignored).
    #[inline]
    #[must_use]
    pub const fn truncate(self) -> Vec3 {
        Vec3::new(narrow(self.x), narrow(self.y), narrow(self.z))
    }

    /// The Cartesian point `(x/w, y/w, z/w)` as a [`Vec3`], or `None` when
    /// `w = 0`.
    #[must_use]
    pub fn try_to_cartesian(self) -> Option<Vec3> {
        let w = self.w.to_bits() as i128;
        let q = |c: Fx64| -> Option<Fx> {
            let v = div_shift_round(c.to_bits() as i128, w, FX_FRAC_BITS)?;
            Some(Fx::from_bits(saturate_i32(saturate_i64(v))))
        };
        Some(Vec3::new(q(self.x)?, q(self.y)?, q(self.z)?))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn widening_and_narrowing() {
        assert_eq!(narrow(widen(Fx::from_num(-3.25))), Fx::from_num(-3.25));
        assert_eq!(narrow(Fx64::from_num(1e6)), Fx::MAX);
        assert_eq!(narrow(Fx64::from_bits((1 << 15) - 1)), Fx::ZERO);
        assert_eq!(narrow(Fx64::from_bits(1 << 15)), Fx::DELTA);
    }

    #[test]
    fn long_division() {
        assert_eq!(div_shift_round(1, 3, 4), Some(5)); // 16/3 = 5.33
        assert_eq!(div_shift_round(-1, 3, 4), Some(-5));
        assert_eq!(div_shift_round(1, 2, 0), Some(1)); // ties away from zero
        assert_eq!(div_shift_round(i128::MAX, 1, 1), None);
        assert_eq!(div_shift_round(1, 0, 1), None);
        assert_eq!(div_shift_round(1 << 100, (1 << 100) + 1, 64), Some(1 << 64));
        assert_eq!(isqrt_u128(u128::MAX), u64::MAX as u128);
    }

    #[test]
    fn wide_vectors() {
        let v = DVec3::from_vec3(Vec3::from_f32(3.0, 0.0, 4.0)).try_normalize().unwrap();
        assert_eq!(v, DVec3::new(Fx64::from_num(0.6), Fx64::ZERO, Fx64::from_num(0.8)));
        let x = DVec3::new(Fx64::ONE, Fx64::ZERO, Fx64::ZERO);
        let y = DVec3::new(Fx64::ZERO, Fx64::ONE, Fx64::ZERO);
        assert_eq!(x.cross(y), DVec3::new(Fx64::ZERO, Fx64::ZERO, Fx64::ONE));
        let p = DVec4::from_vec4(Vec4::from_f32(2.0, 4.0, 6.0, 2.0));
        assert_eq!(p.try_to_cartesian(), Some(Vec3::from_f32(1.0, 2.0, 3.0)));
    }
}
