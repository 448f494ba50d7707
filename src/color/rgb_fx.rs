//! [`RgbFx`]: linear RGB with [`Fx`] channels, the colour of lighting maths.

use crate::math::fixed_point::mul;
use crate::math::{fx, Fx};
use core::ops::{Add, Mul};

/// A linear RGB triple in 16.16 fixed point: reflection coefficients
/// (`k_a`, `k_d`, `k_s`), light intensities `Phi_s` per channel and shaded
/// radiance (lecture 6, with lecture 7's three-channel extension).
///
/// A displayable colour has channels in `[0, 1]`; intensities may be larger
/// (`Phi_s = 5000` in the notes' coursework). Arithmetic saturates at the
/// ends of the [`Fx`] range; conversions to 8-bit colours clamp to `[0, 1]`
/// and round to nearest ([`FromColor`](super::FromColor)).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub struct RgbFx {
    /// Red.
    pub r: Fx,
    /// Green.
    pub g: Fx,
    /// Blue.
    pub b: Fx,
}

impl RgbFx {
    /// All channels zero.
    pub const BLACK: Self = Self::splat(Fx::ZERO);
    /// All channels one.
    pub const WHITE: Self = Self::splat(Fx::ONE);

    /// A colour from its channels.
    #[must_use]
    pub const fn new(r: Fx, g: Fx, b: Fx) -> Self {
        Self { r, g, b }
    }

    /// The same value in every channel.
    #[must_use]
    pub const fn splat(v: Fx) -> Self {
        Self::new(v, v, v)
    }

    /// A colour from `f32` channels at the API edge (saturating, NaN is 0).
    #[must_use]
    pub fn from_f32(r: f32, g: f32, b: f32) -> Self {
        Self::new(fx(r), fx(g), fx(b))
    }

    /// The channels as an array `[r, g, b]`.
    #[must_use]
    pub const fn to_array(self) -> [Fx; 3] {
        [self.r, self.g, self.b]
    }

    /// A colour from an array `[r, g, b]`.
    #[must_use]
    pub const fn from_array(c: [Fx; 3]) -> Self {
        Self::new(c[0], c[1], c[2])
    }

    /// Applies `f` to every channel.
    #[must_use]
    pub fn map(self, f: impl Fn(Fx) -> Fx) -> Self {
        Self::new(f(self.r), f(self.g), f(self.b))
    }

    /// Channel-wise `f(self, o)`.
    #[must_use]
    pub fn zip(self, o: Self, f: impl Fn(Fx, Fx) -> Fx) -> Self {
        Self::new(f(self.r, o.r), f(self.g, o.g), f(self.b, o.b))
    }

    /// Every channel times `s`, rounded and saturated.
    #[must_use]
    pub fn scale(self, s: Fx) -> Self {
        self.map(|c| mul(c, s))
    }

    /// `t self + (1 - t) other` with `t` clamped to `[0, 1]`: the blend of
    /// lecture 15's fog, `c = f c_s + (1 - f) c_f`, is `c_s.mix(c_f, f)`.
    #[must_use]
    pub fn mix(self, other: Self, t: Fx) -> Self {
        let t = t.clamp(Fx::ZERO, Fx::ONE).to_bits() as i64;
        self.zip(other, |a, b| {
            let v = a.to_bits() as i64 * t + b.to_bits() as i64 * ((1 << 16) - t);
            crate::math::fixed_point::from_wide(v)
        })
    }

    /// Every channel clamped to `[0, 1]`.
    #[must_use]
    pub fn clamp_unit(self) -> Self {
        self.map(|c| c.clamp(Fx::ZERO, Fx::ONE))
    }
}

impl Add for RgbFx {
    type Output = Self;
    /// Channel-wise saturating sum.
    #[inline]
    fn add(self, o: Self) -> Self {
        self.zip(o, Fx::saturating_add)
    }
}

impl Mul for RgbFx {
    type Output = Self;
    /// Channel-wise product (e.g. a reflection coefficient times a light
    /// intensity), rounded and saturated.
    #[inline]
    fn mul(self, o: Self) -> Self {
        self.zip(o, mul)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn arithmetic() {
        let a = RgbFx::from_f32(0.5, 1.0, 2.0);
        assert_eq!(a * RgbFx::splat(fx(0.5)), RgbFx::from_f32(0.25, 0.5, 1.0));
        assert_eq!(a + RgbFx::splat(Fx::MAX), RgbFx::splat(Fx::MAX));
        assert_eq!(a.clamp_unit(), RgbFx::from_f32(0.5, 1.0, 1.0));
        // Lecture 15: f = 1 is the surface colour, f = 0 the fog colour.
        let (s, f) = (RgbFx::from_f32(1.0, 0.0, 0.5), RgbFx::from_f32(0.5, 0.5, 0.5));
        assert_eq!(s.mix(f, Fx::ONE), s);
        assert_eq!(s.mix(f, Fx::ZERO), f);
        assert_eq!(s.mix(f, fx(0.25)), RgbFx::from_f32(0.625, 0.375, 0.5));
    }
}
