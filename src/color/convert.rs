//! Rounding conversions between colour formats.
//!
//! A channel of `n` bits converts to `m` bits as `round(v (2^m - 1) / (2^n - 1))`,
//! computed exactly in integers (`(2 v M + N) / (2 N)` with `N = 2^n - 1`,
//! `M = 2^m - 1`), never by shifting off low bits.

use super::{Gray8, GrayColor, Rgb565, Rgb888, RgbColor, RgbFx, Rgba8888};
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

/// `rescale(v, 255, 31)` by one multiply-add and shift, without the
/// division (equal for every `v`: tested exhaustively).
#[inline(always)]
const fn rescale_8_to_5(v: u8) -> u8 {
    ((v as u32 * 249 + 1014) >> 11) as u8
}

/// `rescale(v, 255, 63)` by one multiply-add and shift (tested
/// exhaustively).
#[inline(always)]
const fn rescale_8_to_6(v: u8) -> u8 {
    ((v as u32 * 253 + 505) >> 10) as u8
}

/// A unit interval value (0.0..=1.0 in [`Fx`], clamped) as an integer
/// channel of maximum `max`, `round(v * max)` (ties upwards), for any
/// `max < 2^16` (31 and 63 for [`Rgb565`], 255 for 8 bits).
#[inline]
#[must_use]
pub fn unorm(v: Fx, max: u16) -> u16 {
    // Clamped first, v in [0, 2^16]: v max + 2^15 < 2^32, 32-bit arithmetic.
    let v = v.to_bits().clamp(0, 1 << 16) as u32;
    ((v * max as u32 + (1 << 15)) >> 16) as u16
}

/// A unit interval value (0.0..=1.0 in [`Fx`], clamped) as an 8-bit channel,
/// `round(v * 255)`.
#[inline]
#[must_use]
pub fn unorm8(v: Fx) -> u8 {
    unorm(v, 255) as u8
}

/// An 8-bit channel as a unit interval value, `round(c / 255)` in 16.16.
/// [`unorm8`] maps the result back to `c` exactly.
#[inline]
#[must_use]
pub const fn unit_from_u8(c: u8) -> Fx {
    Fx::from_bits(((c as u32 * (2 << 16) + 255) / 510) as i32)
}

/// Construction from red, green and blue in the unit interval ([`Fx`],
/// clamped to [0, 1]), each channel rounded to nearest at the format's own
/// depth: `round(v * (2^bits - 1))`. Rounding once, at the target depth, is
/// more accurate than going through 8 bits first.
pub trait FromUnitRgb: Copy {
    /// The colour nearest to `(r, g, b)`.
    fn from_unit_rgb(r: Fx, g: Fx, b: Fx) -> Self;

    /// A unit colour in the form this format interpolates best: formats with
    /// integer channels scale each to `v max + 1/2` (clamped to [0, 1]
    /// first), so [`from_prepared_rgb`](Self::from_prepared_rgb) of an
    /// interpolated value is one floor per channel; the default clamps to
    /// [0, 1]. Used per vertex through
    /// [`FragmentShader::prepare`](crate::fragment::FragmentShader::prepare).
    #[inline(always)]
    fn prepare_rgb(rgb: [Fx; 3]) -> [Fx; 3] {
        rgb.map(|v| v.clamp(Fx::ZERO, Fx::ONE))
    }

    /// The colour of an interpolated [`prepare_rgb`](Self::prepare_rgb)
    /// value: `floor` of each channel, clamped to its range (so
    /// `round(v max)` of the interpolated unit value, ties up, rounded
    /// once); the default is [`from_unit_rgb`](Self::from_unit_rgb).
    #[inline(always)]
    fn from_prepared_rgb(rgb: [Fx; 3]) -> Self {
        Self::from_unit_rgb(rgb[0], rgb[1], rgb[2])
    }

    /// `Some(max)` when [`from_prepared_rgb`](Self::from_prepared_rgb)
    /// floors each channel and clamps it to `[0, max_i]` (formats with
    /// integer channels); `None` (the default) otherwise.
    const PREPARED_MAX: Option<[u16; 3]> = None;

    /// [`from_prepared_rgb`](Self::from_prepared_rgb) of channels whose
    /// floors already lie in `[0, max_i]` ([`PREPARED_MAX`](Self::PREPARED_MAX)),
    /// so the clamp has nothing to do and is left out; the same colour.
    /// The default is `from_prepared_rgb`.
    #[inline(always)]
    fn from_prepared_rgb_in_range(rgb: [Fx; 3]) -> Self {
        Self::from_prepared_rgb(rgb)
    }

    /// The colour of prepared channels with floors `floors`, each within
    /// `[0, max_i]` ([`PREPARED_MAX`](Self::PREPARED_MAX)): the same as
    /// [`from_prepared_rgb_in_range`](Self::from_prepared_rgb_in_range) of
    /// any values with those floors, built from the channel values alone.
    /// The default is that, of the floors themselves.
    #[inline(always)]
    fn from_floors(floors: [u32; 3]) -> Self {
        Self::from_prepared_rgb_in_range(floors.map(|f| Fx::from_bits((f << 16) as i32)))
    }
}

#[inline(always)]
fn unit_channel(v: Fx, max: u16) -> u8 {
    unorm(v, max) as u8
}

/// `clamp(v, 0, 1) max + 1/2` in 16.16 (below 2^24 for `max <= 255`).
#[inline(always)]
pub(crate) fn prepare_channel(v: Fx, max: u16) -> Fx {
    Fx::from_bits(v.to_bits().clamp(0, 1 << 16) * max as i32 + (1 << 15))
}

/// `clamp(floor(v), 0, max)`.
#[inline(always)]
pub(crate) fn prepared_channel(v: Fx, max: u16) -> u8 {
    (v.to_bits() >> 16).clamp(0, max as i32) as u8
}

/// `floor(v)` for `floor(v)` known to lie in `[0, 255]`: the clamp of
/// [`prepared_channel`] left out.
#[inline(always)]
fn in_range_channel(v: Fx) -> u8 {
    (v.to_bits() >> 16) as u8
}

/// The prepared-colour items of [`FromUnitRgb`] for a format with integer
/// channels of maxima `$max`, built from three channel values by `$new`.
macro_rules! integer_channels {
    ($max:expr, $new:expr) => {
        integer_channels!($max, $new, |c: [Fx; 3]| $new(
            in_range_channel(c[0]),
            in_range_channel(c[1]),
            in_range_channel(c[2])
        ));
    };
    ($max:expr, $new:expr, $in_range:expr) => {
        const PREPARED_MAX: Option<[u16; 3]> = Some($max);

        #[inline(always)]
        fn prepare_rgb(rgb: [Fx; 3]) -> [Fx; 3] {
            let m: [u16; 3] = $max;
            [prepare_channel(rgb[0], m[0]), prepare_channel(rgb[1], m[1]), prepare_channel(rgb[2], m[2])]
        }

        #[inline(always)]
        fn from_prepared_rgb(c: [Fx; 3]) -> Self {
            let m: [u16; 3] = $max;
            $new(prepared_channel(c[0], m[0]), prepared_channel(c[1], m[1]), prepared_channel(c[2], m[2]))
        }

        #[inline(always)]
        fn from_prepared_rgb_in_range(c: [Fx; 3]) -> Self {
            $in_range(c)
        }

        #[inline(always)]
        fn from_floors(f: [u32; 3]) -> Self {
            $new(f[0] as u8, f[1] as u8, f[2] as u8)
        }
    };
}

impl FromUnitRgb for Rgb888 {
    #[inline(always)]
    fn from_unit_rgb(r: Fx, g: Fx, b: Fx) -> Self {
        Rgb888::new(unit_channel(r, 255), unit_channel(g, 255), unit_channel(b, 255))
    }
    integer_channels!([255; 3], Rgb888::new);
}
impl FromUnitRgb for Rgba8888 {
    #[inline(always)]
    fn from_unit_rgb(r: Fx, g: Fx, b: Fx) -> Self {
        Rgba8888::new(unit_channel(r, 255), unit_channel(g, 255), unit_channel(b, 255), 255)
    }
    integer_channels!([255; 3], |r, g, b| Rgba8888::new(r, g, b, 255));
}
impl FromUnitRgb for Rgb565 {
    #[inline(always)]
    fn from_unit_rgb(r: Fx, g: Fx, b: Fx) -> Self {
        Rgb565::new(unit_channel(r, 31), unit_channel(g, 63), unit_channel(b, 31))
    }
    // On 64-bit targets each channel's floor (bits 16 and up of its raw
    // value) is masked into its field straight from the raw value: the same
    // bits as `Rgb565::new` of the floors, for any raw values. Built from
    // `new`, the host's clamp-free span loop held red and green in one
    // vector register and shuffled them apart on every pixel (measured: the
    // Gouraud sphere 0.198 -> 0.196 ms with every function 64-byte aligned,
    // so layout aside). The Cortex-M0 took 0.08 % more instructions with
    // it, so 32-bit targets keep `new`.
    integer_channels!([31, 63, 31], Rgb565::new, |c: [Fx; 3]| {
        if cfg!(target_pointer_width = "64") {
            let [r, g, b] = c.map(|v| v.to_bits() as u32);
            let raw = (r >> 5) & 0xF800 | (g >> 11) & 0x07E0 | (b >> 16) & 0x1F;
            Rgb565::from(embedded_graphics_core::pixelcolor::raw::RawU16::new(raw as u16))
        } else {
            Rgb565::new(in_range_channel(c[0]), in_range_channel(c[1]), in_range_channel(c[2]))
        }
    });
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

/// Decoding to 8-bit channels `(r, g, b, a)`, rounding (alpha 255 for
/// opaque formats).
pub(crate) trait Channels: Copy {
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
pub(crate) trait FromRgb8 {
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
        Rgb565::new(rescale_8_to_5(r), rescale_8_to_6(g), rescale_8_to_5(b))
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

/// Construction from [`RgbFx`] channels in `[0, 1]` (clamped), rounding
/// each straight to the format's own channel width (no 8-bit detour).
macro_rules! from_rgb_fx {
    ($($dst:ty => |$c:ident| $e:expr;)*) => {$(
        impl FromColor<RgbFx> for $dst {
            #[inline]
            fn from_color($c: RgbFx) -> Self {
                $e
            }
        }
    )*};
}

from_rgb_fx! {
    Rgb888 => |c| Rgb888::new(unorm8(c.r), unorm8(c.g), unorm8(c.b));
    Rgb565 => |c| Rgb565::new(unorm(c.r, 31) as u8, unorm(c.g, 63) as u8, unorm(c.b, 31) as u8);
    Rgba8888 => |c| Rgba8888::opaque(unorm8(c.r), unorm8(c.g), unorm8(c.b));
    Gray8 => |c| {
        // BT.601 luma in 16.16 from the unclamped-then-clamped channels.
        let c = c.clamp_unit();
        let l = c.r.to_bits() as i64 * 19595 + c.g.to_bits() as i64 * 38470 + c.b.to_bits() as i64 * 7471;
        Gray8::new(unorm8(crate::math::fixed_point::from_wide(l)))
    };
}

macro_rules! to_rgb_fx {
    ($($src:ty),*) => {$(
        impl FromColor<$src> for RgbFx {
            #[inline]
            fn from_color(src: $src) -> Self {
                let (r, g, b, _) = src.rgb8();
                RgbFx::new(unit_from_u8(r), unit_from_u8(g), unit_from_u8(b))
            }
        }
    )*};
}

to_rgb_fx!(Rgb888, Rgb565, Rgba8888, Gray8);

#[cfg(test)]
mod tests {
    use super::*;

    /// `from_prepared_rgb_in_range` and `from_floors` equal
    /// `from_prepared_rgb` on every channel value whose floor lies within
    /// the format's maxima.
    fn in_range_equals_clamped<C: FromUnitRgb + PartialEq + core::fmt::Debug>() {
        let max = C::PREPARED_MAX.expect("integer channels");
        for ch in 0..3 {
            for v in 0..=max[ch] as i32 {
                for frac in [0, 1, 0x7FFF, 0x8000, 0xFFFF] {
                    let mut c = [Fx::from_bits(0x8000); 3];
                    c[ch] = Fx::from_bits((v << 16) | frac);
                    assert_eq!(C::from_prepared_rgb_in_range(c), C::from_prepared_rgb(c), "{c:?}");
                    let floors = c.map(|v| (v.to_bits() >> 16) as u32);
                    assert_eq!(C::from_floors(floors), C::from_prepared_rgb(c), "{c:?}");
                }
            }
        }
    }

    #[test]
    fn prepared_in_range_equals_the_clamped_form() {
        in_range_equals_clamped::<Rgb565>();
        in_range_equals_clamped::<Rgb888>();
        in_range_equals_clamped::<Rgba8888>();
        assert_eq!(Gray8::PREPARED_MAX, None);
    }

    #[test]
    fn multiply_shift_rescales_equal_the_division() {
        for v in 0..=255u8 {
            assert_eq!(rescale_8_to_5(v), rescale(v, 255, 31), "{v}");
            assert_eq!(rescale_8_to_6(v), rescale(v, 255, 63), "{v}");
        }
    }

    /// `Rgb565`'s in-range form, masked from the raw values, is `new` of
    /// the floors for any raw values, in range or not.
    #[test]
    fn rgb565_in_range_form_equals_new_of_the_floors() {
        let mut rnd = crate::test_rng::xorshift(0x0BAD_5EED);
        let edges =
            [0, 1, 0xFFFF, 0x1_0000, 31 << 16, (32 << 16) - 1, 63 << 16, (64 << 16) - 1, -1, i32::MIN, i32::MAX];
        let values = edges.into_iter().chain((0..30_000).map(|_| (rnd(u32::MAX) as i32) >> (rnd(12) + 4)));
        let values: std::vec::Vec<i32> = values.collect();
        for (k, &r) in values.iter().enumerate() {
            let (g, b) = (values[(k * 7 + 3) % values.len()], values[(k * 13 + 5) % values.len()]);
            let c = [r, g, b].map(Fx::from_bits);
            let floors = c.map(in_range_channel);
            assert_eq!(Rgb565::from_prepared_rgb_in_range(c), Rgb565::new(floors[0], floors[1], floors[2]), "{c:?}");
        }
    }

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
            assert_eq!(unit_from_u8(k as u8), v);
        }
        assert_eq!(unorm(Fx::from_num(0.5), 31), 16);
        assert_eq!(unorm(Fx::from_num(0.5), 63), 32);
    }

    #[test]
    fn fixed_point_colours_round_straight_to_each_width() {
        let c = RgbFx::from_f32(0.5, 0.25, 2.0);
        assert_eq!(Rgb888::from_color(c), Rgb888::new(128, 64, 255));
        assert_eq!(Rgb565::from_color(c), Rgb565::new(16, 16, 31));
        assert_eq!(Rgba8888::from_color(c), Rgba8888::opaque(128, 64, 255));
        assert_eq!(Gray8::from_color(RgbFx::WHITE), Gray8::new(255));
        assert_eq!(Gray8::from_color(RgbFx::from_f32(1.0, 0.0, 0.0)), Gray8::new(76));
        // Every 16.16 value rounds as round(v * 31) would in exact arithmetic
        // (rounding to 8 bits first gets some of them wrong by one).
        let mut via_8_bit_differs = 0;
        for raw in 0..=1u32 << 16 {
            let v = Fx::from_bits(raw as i32);
            let exact = ((raw as f64 / 65536.0) * 31.0 + 0.5).floor() as u8;
            assert_eq!(Rgb565::from_color(RgbFx::splat(v)).r(), exact, "{raw}");
            via_8_bit_differs += (Rgb565::from_color(Rgb888::new(unorm8(v), 0, 0)).r() != exact) as u32;
        }
        assert!(via_8_bit_differs > 0);
        for v in 0..=255u8 {
            assert_eq!(Rgb888::from_color(RgbFx::from_color(Rgb888::new(v, v, v))), Rgb888::new(v, v, v));
        }
    }
}
