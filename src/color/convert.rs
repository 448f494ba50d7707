//! Rounding conversions between colour formats.
//!
//! A channel of `n` bits converts to `m` bits as `round(v (2^m - 1) / (2^n - 1))`,
//! computed exactly in integers (`(2 v M + N) / (2 N)` with `N = 2^n - 1`,
//! `M = 2^m - 1`), never by shifting off low bits.

use super::{Gray8, GrayColor, Rgb565, Rgb888, RgbColor, Rgba8888};
use crate::math::Fx;

/// Conversion from colour `S`, rounding each channel to nearest.
///
/// Implemented for every pair of fixel's colour types (and the identity), so a
/// fragment shader may output one format and the buffer store another.
pub trait FromColor<S> {
    /// Converts `src` into `Self`.
    fn from_color(src: S) -> Self;
}

impl<T> FromColor<T> for T {
    #[inline(always)]
    fn from_color(src: T) -> Self {
        src
    }
}

/// `round(v * to / from)` for channel maxima `from` and `to`.
#[inline]
const fn rescale(v: u8, from: u32, to: u32) -> u8 {
    ((2 * v as u32 * to + from) / (2 * from)) as u8
}

/// A unit interval value (0.0..=1.0 in [`Fx`], clamped) as an 8-bit channel,
/// `round(v * 255)`.
#[inline]
#[must_use]
pub fn unorm8(v: Fx) -> u8 {
    let b = v.to_bits().clamp(0, 1 << 16) as u32;
    ((b * 255 + (1 << 15)) >> 16) as u8
}

/// Construction from red, green and blue in the unit interval ([`Fx`],
/// clamped to [0, 1]), each channel rounded to nearest at the format's own
/// depth: `round(v * (2^bits - 1))`. Rounding once, at the target depth, is
/// more accurate than going through 8 bits first.
pub trait FromUnitRgb: Copy {
    /// The colour nearest to `(r, g, b)`.
    fn from_unit_rgb(r: Fx, g: Fx, b: Fx) -> Self;
}

/// `round(clamp(v, 0, 1) * max)` for a channel maximum `max`, computed as
/// `clamp((v max + 1/2) >> 16, 0, max)` (equal: clamping commutes with the
/// monotone rounding), which needs one clamp on a small integer.
#[inline(always)]
fn unit_channel(v: Fx, max: u32) -> u8 {
    let c = (v.to_bits() as i64 * max as i64 + (1 << 15)) >> 16;
    // Branch-free clamp: zero if negative, then the upper bound.
    let c = c & !(c >> 63);
    (if c > max as i64 { max as i64 } else { c }) as u8
}

impl FromUnitRgb for Rgb888 {
    #[inline(always)]
    fn from_unit_rgb(r: Fx, g: Fx, b: Fx) -> Self {
        Rgb888::new(unit_channel(r, 255), unit_channel(g, 255), unit_channel(b, 255))
    }
}
impl FromUnitRgb for Rgba8888 {
    #[inline(always)]
    fn from_unit_rgb(r: Fx, g: Fx, b: Fx) -> Self {
        Rgba8888::new(unit_channel(r, 255), unit_channel(g, 255), unit_channel(b, 255), 255)
    }
}
impl FromUnitRgb for Rgb565 {
    #[inline(always)]
    fn from_unit_rgb(r: Fx, g: Fx, b: Fx) -> Self {
        Rgb565::new(unit_channel(r, 31), unit_channel(g, 63), unit_channel(b, 31))
    }
}
impl FromUnitRgb for Gray8 {
    #[inline(always)]
    fn from_unit_rgb(r: Fx, g: Fx, b: Fx) -> Self {
        // BT.601 weights in 1/65536 on the unit values, then to 8 bits.
        let c = |v: Fx| v.to_bits().clamp(0, 1 << 16) as u64;
        let y = (c(r) * 19595 + c(g) * 38470 + c(b) * 7471 + (1 << 15)) >> 16;
        Gray8::new(((y * 255 + (1 << 15)) >> 16) as u8)
    }
}

/// BT.601 luma, `round(0.299 r + 0.587 g + 0.114 b)` with weights in 1/65536.
#[inline]
const fn luma(r: u8, g: u8, b: u8) -> u8 {
    ((r as u32 * 19595 + g as u32 * 38470 + b as u32 * 7471 + (1 << 15)) >> 16) as u8
}

trait Channels: Copy {
    fn rgb8(self) -> (u8, u8, u8, u8);
}

impl Channels for Rgb888 {
    #[inline]
    fn rgb8(self) -> (u8, u8, u8, u8) {
        (self.r(), self.g(), self.b(), 255)
    }
}
impl Channels for Rgb565 {
    #[inline]
    fn rgb8(self) -> (u8, u8, u8, u8) {
        (rescale(self.r(), 31, 255), rescale(self.g(), 63, 255), rescale(self.b(), 31, 255), 255)
    }
}
impl Channels for Rgba8888 {
    #[inline]
    fn rgb8(self) -> (u8, u8, u8, u8) {
        (self.r, self.g, self.b, self.a)
    }
}
impl Channels for Gray8 {
    #[inline]
    fn rgb8(self) -> (u8, u8, u8, u8) {
        (self.luma(), self.luma(), self.luma(), 255)
    }
}

macro_rules! via_rgb8 {
    ($($src:ty => [$($dst:ty),*]);* $(;)?) => {$($(
        impl FromColor<$src> for $dst {
            #[inline]
            fn from_color(src: $src) -> Self {
                let (r, g, b, a) = src.rgb8();
                <$dst as FromRgb8>::from_rgb8(r, g, b, a)
            }
        }
    )*)*};
}

/// Construction from 8-bit channels with rounding.
trait FromRgb8 {
    fn from_rgb8(r: u8, g: u8, b: u8, a: u8) -> Self;
}
impl FromRgb8 for Rgb888 {
    #[inline]
    fn from_rgb8(r: u8, g: u8, b: u8, _: u8) -> Self {
        Rgb888::new(r, g, b)
    }
}
impl FromRgb8 for Rgb565 {
    #[inline]
    fn from_rgb8(r: u8, g: u8, b: u8, _: u8) -> Self {
        Rgb565::new(rescale(r, 255, 31), rescale(g, 255, 63), rescale(b, 255, 31))
    }
}
impl FromRgb8 for Rgba8888 {
    #[inline]
    fn from_rgb8(r: u8, g: u8, b: u8, a: u8) -> Self {
        Rgba8888::new(r, g, b, a)
    }
}
impl FromRgb8 for Gray8 {
    #[inline]
    fn from_rgb8(r: u8, g: u8, b: u8, _: u8) -> Self {
        Gray8::new(luma(r, g, b))
    }
}

via_rgb8! {
    Rgb888 => [Rgb565, Rgba8888, Gray8];
    Rgb565 => [Rgb888, Rgba8888, Gray8];
    Rgba8888 => [Rgb888, Rgb565, Gray8];
    Gray8 => [Rgb888, Rgb565, Rgba8888];
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn channels_round_to_nearest() {
        for v in 0..=255u8 {
            let five = Rgb565::from_color(Rgb888::new(v, v, v));
            assert_eq!(five.r(), (v as f64 * 31.0 / 255.0).round() as u8, "{v}");
            assert_eq!(five.g(), (v as f64 * 63.0 / 255.0).round() as u8, "{v}");
        }
        for v in 0..=31u8 {
            let e = Rgb888::from_color(Rgb565::new(v, 0, v));
            assert_eq!(e.r(), (v as f64 * 255.0 / 31.0).round() as u8);
        }
        assert_eq!(Rgb565::from_color(Rgb888::new(255, 255, 255)), Rgb565::new(31, 63, 31));
        assert_eq!(Rgba8888::from_color(Rgb565::new(31, 0, 0)), Rgba8888::opaque(255, 0, 0));
        assert_eq!(Gray8::from_color(Rgb888::new(255, 255, 255)), Gray8::new(255));
        assert_eq!(Gray8::from_color(Rgb888::new(255, 0, 0)), Gray8::new(76));
    }

    #[test]
    fn unit_rgb_rounds_at_the_target_depth() {
        for k in 0..=1000u32 {
            let v = Fx::from_bits((k * 65536 / 1000) as i32);
            let x = v.to_num::<f64>();
            let c = Rgb565::from_unit_rgb(v, v, v);
            assert_eq!(c.r() as f64, (x * 31.0).round(), "{x}");
            assert_eq!(c.g() as f64, (x * 63.0).round(), "{x}");
            assert_eq!(Rgb888::from_unit_rgb(v, v, v).r() as f64, (x * 255.0).round());
        }
        assert_eq!(Rgba8888::from_unit_rgb(Fx::from_num(2), Fx::from_num(-1), Fx::ONE), Rgba8888::opaque(255, 0, 255));
        assert_eq!(Gray8::from_unit_rgb(Fx::ONE, Fx::ONE, Fx::ONE), Gray8::new(255));
    }

    #[test]
    fn unit_interval_to_channel() {
        assert_eq!(unorm8(Fx::ZERO), 0);
        assert_eq!(unorm8(Fx::ONE), 255);
        assert_eq!(unorm8(Fx::from_num(0.5)), 128);
        assert_eq!(unorm8(Fx::from_num(-3)), 0);
        assert_eq!(unorm8(Fx::from_num(7)), 255);
        for k in 0..=255u32 {
            let v = Fx::from_num(k as f64 / 255.0);
            assert_eq!(unorm8(v) as u32, k);
        }
    }
}
