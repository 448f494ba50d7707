//! Fixed-point vectors: [`Vec2`], [`Vec3`] and [`Vec4`] (column vectors).
//!
//! Components are [`Fx`] (16.16). Sums saturate; dot products, lengths and
//! cross products accumulate in `i64` (32.32) and narrow once, so they are
//! correctly rounded to one step when the result is in range.

use super::fixed_point::{from_wide, isqrt_u64, round_shift_i128, saturate_i32, Fx, FX_FRAC_BITS};
use core::ops::{Add, AddAssign, Mul, Neg, Sub, SubAssign};

macro_rules! vector {
    ($(#[$m:meta])* $name:ident { $($f:ident),+ }, $n:literal) => {
        $(#[$m])*
        #[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
        pub struct $name {
            $(#[doc = concat!("The ", stringify!($f), " component.")] pub $f: Fx,)+
        }

        impl $name {
            /// All components zero.
            pub const ZERO: Self = Self { $($f: Fx::ZERO),+ };

            /// Builds a vector from its components.
            #[inline]
            #[must_use]
            pub const fn new($($f: Fx),+) -> Self {
                Self { $($f),+ }
            }

            /// Builds a vector from `f32` components at the API edge (see
            /// [`fx`](super::fx): saturating, NaN becomes zero).
            #[inline]
            #[must_use]
            pub fn from_f32($($f: f32),+) -> Self {
                Self { $($f: super::fx($f)),+ }
            }

            /// Builds a vector from `f32` components, rejecting NaN,
            /// infinities and values outside the [`Fx`] range.
            pub fn try_from_f32($($f: f32),+) -> Result<Self, crate::Error> {
                Ok(Self { $($f: super::try_fx($f)?),+ })
            }

            /// The components as an array.
            #[inline]
            #[must_use]
            pub const fn to_array(self) -> [Fx; $n] {
                [$(self.$f),+]
            }

            /// The dot product, accumulated in 32.32 and rounded once.
            #[inline]
            #[must_use]
            pub fn dot(self, rhs: Self) -> Fx {
                from_wide(self.dot_wide(rhs))
            }

            /// The exact dot product as a 32.32 `i64` (saturating), for sign
            /// tests that must not round.
            #[inline]
            #[must_use]
            pub fn dot_wide(self, rhs: Self) -> i64 {
                let mut acc = 0i64;
                $(acc = acc.saturating_add(super::wide_mul::widening_mul(self.$f.to_bits(), rhs.$f.to_bits()));)+
                acc
            }

            /// The squared length as an exact 32.32 `u64`.
            #[inline]
            #[must_use]
            pub fn length_squared_wide(self) -> u64 {
                let mut acc = 0u64;
                $(acc = acc.saturating_add((self.$f.to_bits() as i64).pow(2) as u64);)+
                acc
            }

            /// The Euclidean length (floor of the exact value, within one step).
            #[inline]
            #[must_use]
            pub fn length(self) -> Fx {
                Fx::from_bits(saturate_i32(isqrt_u64(self.length_squared_wide()) as i64))
            }

            /// This vector scaled to unit length, or `None` if it is zero.
            #[must_use]
            pub fn try_normalize(self) -> Option<Self> {
                let len2 = self.length_squared_wide();
                if len2 == 0 {
                    return None;
                }
                // sqrt(len2) has 16 fractional bits; shift len2 left by an
                // even amount first so the root keeps s/2 more bits.
                let s = len2.leading_zeros() & !1;
                let len = isqrt_u64(len2 << s) as i128;
                let shift = FX_FRAC_BITS + s / 2;
                let q = |c: Fx| -> Fx {
                    let n = (c.to_bits() as i128) << shift;
                    let v = (n + if n >= 0 { len / 2 } else { -len / 2 }) / len;
                    Fx::from_bits(saturate_i32(v as i64))
                };
                Some(Self { $($f: q(self.$f)),+ })
            }

            /// This vector scaled to unit length, or zero if it is zero.
            #[must_use]
            pub fn normalize_or_zero(self) -> Self {
                self.try_normalize().unwrap_or(Self::ZERO)
            }

            /// Component-wise product.
            #[inline]
            #[must_use]
            pub fn mul_elements(self, rhs: Self) -> Self {
                Self { $($f: super::fixed_point::mul(self.$f, rhs.$f)),+ }
            }

            /// `self + t (rhs - self)`, computed in 32.32 and rounded once.
            #[inline]
            #[must_use]
            pub fn lerp(self, rhs: Self, t: Fx) -> Self {
                let t = t.to_bits() as i128;
                Self { $($f: {
                    let a = self.$f.to_bits() as i128;
                    let d = rhs.$f.to_bits() as i128 - a;
                    let v = (a << FX_FRAC_BITS) + d * t;
                    Fx::from_bits(saturate_i32(round_shift_i128(v, FX_FRAC_BITS) as i64))
                }),+ }
            }
        }

        impl Add for $name {
            type Output = Self;
            #[inline]
            fn add(self, rhs: Self) -> Self {
                Self { $($f: self.$f.saturating_add(rhs.$f)),+ }
            }
        }

        impl AddAssign for $name {
            #[inline]
            fn add_assign(&mut self, rhs: Self) {
                *self = *self + rhs;
            }
        }

        impl Sub for $name {
            type Output = Self;
            #[inline]
            fn sub(self, rhs: Self) -> Self {
                Self { $($f: self.$f.saturating_sub(rhs.$f)),+ }
            }
        }

        impl SubAssign for $name {
            #[inline]
            fn sub_assign(&mut self, rhs: Self) {
                *self = *self - rhs;
            }
        }

        impl Neg for $name {
            type Output = Self;
            #[inline]
            fn neg(self) -> Self {
                Self { $($f: self.$f.saturating_neg()),+ }
            }
        }

        impl Mul<Fx> for $name {
            type Output = Self;
            /// Scales every component, rounding and saturating.
            #[inline]
            fn mul(self, s: Fx) -> Self {
                Self { $($f: super::fixed_point::mul(self.$f, s)),+ }
            }
        }
    };
}

vector!(
    /// A 2D vector or point.
    Vec2 { x, y }, 2
);
vector!(
    /// A 3D vector or point.
    Vec3 { x, y, z }, 3
);
vector!(
    /// A homogeneous 4D vector: a point when `w != 0`, a direction when `w = 0`.
    Vec4 { x, y, z, w }, 4
);

impl Vec3 {
    /// The unit x axis.
    pub const X: Self = Self::new(Fx::ONE, Fx::ZERO, Fx::ZERO);
    /// The unit y axis.
    pub const Y: Self = Self::new(Fx::ZERO, Fx::ONE, Fx::ZERO);
    /// The unit z axis.
    pub const Z: Self = Self::new(Fx::ZERO, Fx::ZERO, Fx::ONE);
    /// The negative z axis (the OpenGL view direction).
    pub const NEG_Z: Self = Self::new(Fx::ZERO, Fx::ZERO, Fx::NEG_ONE);

    /// The cross product `self x rhs`, each component accumulated in 32.32.
    #[must_use]
    pub fn cross(self, rhs: Self) -> Self {
        let w = |a: Fx, b: Fx, c: Fx, d: Fx| {
            from_wide((a.to_bits() as i64 * b.to_bits() as i64) - (c.to_bits() as i64 * d.to_bits() as i64))
        };
        Self::new(w(self.y, rhs.z, self.z, rhs.y), w(self.z, rhs.x, self.x, rhs.z), w(self.x, rhs.y, self.y, rhs.x))
    }

    /// The homogeneous point `(x, y, z, 1)`.
    #[inline]
    #[must_use]
    pub const fn extend(self, w: Fx) -> Vec4 {
        Vec4::new(self.x, self.y, self.z, w)
    }

    /// The homogeneous point `(x, y, z, 1)`.
    #[inline]
    #[must_use]
    pub const fn to_point(self) -> Vec4 {
        self.extend(Fx::ONE)
    }

    /// The homogeneous direction `(x, y, z, 0)`.
    #[inline]
    #[must_use]
    pub const fn to_direction(self) -> Vec4 {
        self.extend(Fx::ZERO)
    }
}

impl Vec4 {
    /// The `x, y, z` part, ignoring `w`.
    #[inline]
    #[must_use]
    pub const fn truncate(self) -> Vec3 {
        Vec3::new(self.x, self.y, self.z)
    }

    /// The Cartesian point `(x/w, y/w, z/w)`, or `None` when `w = 0`
    /// (a direction has no Cartesian point).
    #[must_use]
    pub fn try_to_cartesian(self) -> Option<Vec3> {
        use super::fixed_point::checked_div;
        Some(Vec3::new(checked_div(self.x, self.w)?, checked_div(self.y, self.w)?, checked_div(self.z, self.w)?))
    }
}

impl Vec2 {
    /// The 2D cross product (z of the 3D cross), accumulated in 32.32.
    #[must_use]
    pub fn perp_dot(self, rhs: Self) -> Fx {
        from_wide(self.x.to_bits() as i64 * rhs.y.to_bits() as i64 - self.y.to_bits() as i64 * rhs.x.to_bits() as i64)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::math::fx_int;

    fn v3(x: f32, y: f32, z: f32) -> Vec3 {
        Vec3::from_f32(x, y, z)
    }

    #[test]
    fn dot_cross_length() {
        let a = v3(1.0, 2.0, 3.0);
        let b = v3(-2.0, 0.5, 4.0);
        assert_eq!(a.dot(b), Fx::from_num(11));
        assert_eq!(a.cross(b), v3(6.5, -10.0, 4.5));
        assert_eq!(v3(3.0, 4.0, 0.0).length(), fx_int(5));
        assert_eq!(Vec3::X.cross(Vec3::Y), Vec3::Z);
    }

    #[test]
    fn normalize_variants() {
        let n = v3(3.0, 0.0, 4.0).try_normalize().unwrap();
        assert_eq!(n, v3(0.6, 0.0, 0.8));
        assert_eq!(Vec3::ZERO.try_normalize(), None);
        assert_eq!(Vec3::ZERO.normalize_or_zero(), Vec3::ZERO);
        // Tiny vectors normalise precisely too.
        let t = Vec3::new(Fx::from_bits(3), Fx::from_bits(4), Fx::ZERO);
        assert_eq!(t.try_normalize().unwrap(), v3(0.6, 0.8, 0.0));
        // Huge vectors do not overflow.
        let h = Vec3::new(Fx::MAX, Fx::MAX, Fx::MAX).try_normalize().unwrap();
        let e = (h.x.to_num::<f64>() - 1.0 / 3f64.sqrt()).abs();
        assert!(e < 2e-5, "{e}");
    }

    #[test]
    fn saturating_arithmetic() {
        let big = Vec3::new(Fx::MAX, Fx::MIN, Fx::ZERO);
        assert_eq!(big + big, big);
        assert_eq!(-Vec3::new(Fx::MIN, Fx::ZERO, Fx::ZERO), Vec3::new(Fx::MAX, Fx::ZERO, Fx::ZERO));
        assert_eq!(big * fx_int(2), big);
        assert_eq!(v3(0.0, 0.0, 0.0).lerp(v3(2.0, 4.0, -8.0), Fx::from_num(0.25)), v3(0.5, 1.0, -2.0));
    }

    #[test]
    fn homogeneous_points_and_directions() {
        // Lecture 2: adding two position vectors gives their mid-point.
        let a = v3(2.0, 4.0, 6.0).to_point();
        let b = v3(4.0, 0.0, 2.0).to_point();
        assert_eq!((a + b).try_to_cartesian(), Some(v3(3.0, 2.0, 4.0)));
        assert_eq!(Vec3::X.to_direction().try_to_cartesian(), None);
    }
}
