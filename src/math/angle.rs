//! [`Angle`]: an angle in radians with 32 fractional bits.

use super::fixed_point::Fx;
use super::wide::{widen, Fx64};

/// `pi / 180` in 0.80 fixed point.
const PI_OVER_180_Q80: i128 = 21_099_735_964_646_325_448_822;

/// An angle in radians, stored as [`Fx64`] (32.32).
///
/// Matrices built from an angle inherit its precision: a 16.16 angle is off
/// by up to 7.6e-6 rad, which at 640 pixels across already moves a vertex by
/// a whole sub-pixel step. Build angles with [`Angle::from_degrees`] or
/// [`Angle::from_radians_wide`] when it matters; `From<Fx>` keeps the
/// simple case simple.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub struct Angle(pub Fx64);

impl Angle {
    /// Zero.
    pub const ZERO: Self = Self(Fx64::ZERO);

    /// From radians in 16.16.
    #[must_use]
    pub const fn from_radians(r: Fx) -> Self {
        Self(widen(r))
    }

    /// From radians in 32.32.
    #[must_use]
    pub const fn from_radians_wide(r: Fx64) -> Self {
        Self(r)
    }

    /// From degrees in 16.16: `deg * pi / 180`, exact to 2^-32.
    #[must_use]
    pub const fn from_degrees(deg: Fx) -> Self {
        let v = deg.to_bits() as i128 * PI_OVER_180_Q80; // 96 fractional bits
        Self(Fx64::from_bits(((v + (1 << 63)) >> 64) as i64))
    }

    /// From `f32` radians at the API edge (exact for |r| < 2^31; NaN gives
    /// zero, out-of-range values saturate).
    #[must_use]
    pub fn from_radians_f32(r: f32) -> Self {
        if r.is_nan() {
            return Self::ZERO;
        }
        Self(Fx64::saturating_from_num(r))
    }

    /// The angle in radians.
    #[must_use]
    pub const fn radians(self) -> Fx64 {
        self.0
    }

    /// Half the angle (exact).
    #[must_use]
    pub const fn half(self) -> Self {
        Self(Fx64::from_bits(self.0.to_bits() >> 1))
    }

    /// `(sin, cos)` in 32.32, accurate to about 2^-30.
    #[must_use]
    pub const fn sin_cos(self) -> (Fx64, Fx64) {
        super::trig::sin_cos_of_wide(self.0)
    }
}

impl From<Fx> for Angle {
    fn from(r: Fx) -> Self {
        Self::from_radians(r)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn conversions() {
        let a = Angle::from_degrees(Fx::from_num(60));
        assert!((a.radians().to_num::<f64>() - core::f64::consts::FRAC_PI_3).abs() < 3e-10);
        let (s, c) = a.half().sin_cos();
        assert!((s.to_num::<f64>() - 0.5).abs() < 2e-9 && (c.to_num::<f64>() - 0.75f64.sqrt()).abs() < 2e-9);
        assert_eq!(Angle::from_radians_f32(f32::NAN), Angle::ZERO);
        assert_eq!(Angle::from_radians_f32(0.5), Angle(Fx64::from_num(0.5)));
        assert_eq!(Angle::from(Fx::ONE), Angle(Fx64::ONE));
    }
}
