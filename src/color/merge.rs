//! Fragment merging (lecture 4): how a shaded fragment's colour combines with
//! the colour already in the buffer, including the alpha compositing of
//! lecture 7.
//!
//! Blending works on 8-bit channels: the fragment and the stored pixel are
//! converted to [`Rgba8888`] (rounding, alpha 255 for formats without one),
//! combined with exact integer arithmetic, and converted back. Every
//! division by 255 is the correctly rounded quotient ([`div255`]), never a
//! shift by 8, so `255 over x` is exactly 255 and `0.5 over 1.0` is exactly
//! `(128 * 255 + 255 * 127) / 255`.
//!
//! Lecture 7's coverage arithmetic follows: drawing B then A over a
//! background G with [`BlendMode::Over`] leaves
//! `aA A + (1 - aA) aB B + (1 - aA)(1 - aB) G` (test
//! `a_over_b_over_background`).

use super::write_mask::SelectChannels;
use super::{ColorMask, FromColor, Gray8, Rgb565, Rgb888, Rgba8888};

/// How a fragment's colour `Cs` (alpha `As`) is combined with the stored
/// `Cd` (alpha `Ad`); channels and alphas are in `[0, 1]` (8-bit in
/// storage).
///
/// Fragments carry straight (non-premultiplied) alpha except in
/// [`PremultipliedOver`](Self::PremultipliedOver). Every mode except
/// [`Replace`](Self::Replace) sets the stored alpha to the coverage
/// `As + Ad (1 - As)`.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
#[non_exhaustive]
pub enum BlendMode {
    /// No blending: the fragment replaces the stored colour (and alpha).
    #[default]
    Replace,
    /// "Over" with straight alpha: `C = (Cs As + Cd Ad (1 - As)) / A`,
    /// `A = As + Ad (1 - As)`; over an opaque pixel this is the
    /// rasterization rules' `C = Cs As + Cd (1 - As)`.
    Over,
    /// "Over" with premultiplied colours (the notes' convention
    /// `C = (a r, a g, a b, a)`): `C = Cs + Cd (1 - As)`, saturating.
    PremultipliedOver,
    /// Additive (glow, light accumulation): `C = Cd + Cs As`, saturating.
    Additive,
    /// Multiply (tinting, shadows): `C = Cd (1 - As) + Cs Cd As`; an opaque
    /// fragment gives `Cs Cd`.
    Multiply,
}

/// `round(x / 255)` for `x <= 65535`, exactly (no ties occur: 255 is odd),
/// without a division: `(y + (y >> 8)) >> 8` with `y = x + 128`. Larger
/// `x` give an unspecified value (the sums wrap; no panic).
#[inline]
#[must_use]
pub const fn div255(x: u32) -> u32 {
    let y = x.wrapping_add(128);
    y.wrapping_add(y >> 8) >> 8
}

/// Blends fragment `src` into the stored `dst` as `mode` says (see
/// [`BlendMode`] for the formulas), on 8-bit channels with exact rounding.
#[must_use]
pub fn blend(src: Rgba8888, dst: Rgba8888, mode: BlendMode) -> Rgba8888 {
    let (sa, da) = (src.a as u32, dst.a as u32);
    let inv = 255 - sa;
    let alpha = (sa + div255(da * inv)) as u8;
    let per_channel = |f: &dyn Fn(u32, u32) -> u32| {
        let c = |s: u8, d: u8| f(s as u32, d as u32).min(255) as u8;
        Rgba8888::new(c(src.r, dst.r), c(src.g, dst.g), c(src.b, dst.b), alpha)
    };
    match mode {
        BlendMode::Replace => src,
        BlendMode::Over if da == 255 => per_channel(&|s, d| div255(s * sa + d * inv)),
        BlendMode::Over => {
            // Coverage-weighted average in units of 1/255^2: exact rational,
            // rounded once. (Equal to the opaque case above when da = 255.)
            let cover = sa * 255 + da * inv;
            if cover == 0 {
                return Rgba8888::TRANSPARENT;
            }
            per_channel(&|s, d| (2 * (s * sa * 255 + d * da * inv) + cover) / (2 * cover))
        }
        BlendMode::PremultipliedOver => per_channel(&|s, d| s + div255(d * inv)),
        BlendMode::Additive => per_channel(&|s, d| d + div255(s * sa)),
        BlendMode::Multiply => per_channel(&|s, d| (d * inv * 255 + s * d * sa + 32512) / 65025),
    }
}

/// A colour buffer element that fragments of colour `S` can be merged into.
///
/// Implemented for fixel's colour types ([`Rgb565`], [`Rgb888`],
/// [`Rgba8888`], [`Gray8`]) from each of them and from
/// [`RgbFx`](super::RgbFx), with every [`BlendMode`]; and for plain integers
/// (`u8`, `u16`, `u32`: ids, counters) from themselves, which are always
/// replaced (an integer has no colour to blend). A custom pixel type
/// implements this one method.
pub trait Merge<S>: Copy {
    /// Writes `src` into `dst` as `mode` says.
    fn merge(dst: &mut Self, src: S, mode: BlendMode);

    /// `merged` with the channels `mask` disables taken back from `old`
    /// (the colour write mask, applied after blending). fixel's colour
    /// types select channel by channel; the default, for pixel types
    /// without channels (integers, custom types), keeps `merged` when any
    /// of red, green and blue is writable and `old` otherwise.
    #[inline(always)]
    fn write_masked(old: Self, merged: Self, mask: ColorMask) -> Self {
        if mask.any_rgb() {
            merged
        } else {
            old
        }
    }

    /// `new` if `keep_new`, else `old`, chosen without a branch where the
    /// type allows (a conditional move of its bits): how the depth-tested
    /// span loop of flat shapes writes each pixel on 64-bit targets, where
    /// the depth test of overlapping small triangles is a branch the
    /// processor often mispredicts. The default is
    /// [`core::hint::select_unpredictable`].
    #[inline(always)]
    fn select(keep_new: bool, new: Self, old: Self) -> Self {
        core::hint::select_unpredictable(keep_new, new, old)
    }
}

macro_rules! merge_colors {
    ($($dst:ty),*) => {$(
        impl<S: Copy> Merge<S> for $dst
        where
            $dst: FromColor<S> + FromColor<Rgba8888>,
            Rgba8888: FromColor<S> + FromColor<$dst>,
        {
            #[inline(always)]
            fn merge(dst: &mut Self, src: S, mode: BlendMode) {
                *dst = match mode {
                    BlendMode::Replace => <$dst>::from_color(src),
                    m => <$dst>::from_color(blend(Rgba8888::from_color(src), Rgba8888::from_color(*dst), m)),
                };
            }

            #[inline(always)]
            fn write_masked(old: Self, merged: Self, mask: ColorMask) -> Self {
                <$dst as SelectChannels>::select(old, merged, mask)
            }

            #[inline(always)]
            fn select(keep_new: bool, new: Self, old: Self) -> Self {
                <$dst as SelectChannels>::select_whole(keep_new, new, old)
            }
        }
    )*};
}

merge_colors!(Rgb565, Rgb888, Rgba8888, Gray8);

macro_rules! merge_ints {
    ($($t:ty),*) => {$(
        impl Merge<$t> for $t {
            #[inline(always)]
            fn merge(dst: &mut Self, src: $t, _: BlendMode) {
                *dst = src;
            }
        }
    )*};
}

merge_ints!(u8, u16, u32);

#[cfg(test)]
mod tests {
    use super::*;
    use crate::color::RgbColor;

    const OVER: BlendMode = BlendMode::Over;

    #[test]
    fn div255_is_the_rounded_quotient() {
        for x in 0..=65535u32 {
            assert_eq!(div255(x), (x + 127) / 255, "{x}");
        }
    }

    /// `select` is the plain choice for every colour type (Rgba8888's by
    /// its bits).
    #[test]
    fn select_chooses_new_or_old() {
        fn check<C: Merge<C> + PartialEq + core::fmt::Debug>(a: C, b: C) {
            assert_eq!(C::select(true, a, b), a);
            assert_eq!(C::select(false, a, b), b);
        }
        let mut rnd = crate::test_rng::xorshift(0x5E1E_C7ED);
        for _ in 0..1000 {
            let [r, g, b, a] = (rnd(1 << 16) << 16 | rnd(1 << 16)).to_le_bytes();
            let [s, t, u, v] = (rnd(1 << 16) << 16 | rnd(1 << 16)).to_le_bytes();
            check(Rgba8888::new(r, g, b, a), Rgba8888::new(s, t, u, v));
            check(Rgb888::new(r, g, b), Rgb888::new(s, t, u));
            check(Rgb565::new(r >> 3, g >> 2, b >> 3), Rgb565::new(s >> 3, t >> 2, u >> 3));
            check(Gray8::new(r), Gray8::new(s));
            check(u32::from_le_bytes([r, g, b, a]), u32::from_le_bytes([s, t, u, v]));
        }
    }

    #[test]
    fn hand_computed_pixels() {
        let half_red = Rgba8888::new(255, 0, 0, 128);
        let white = Rgba8888::WHITE;
        // 0.5 over 1.0: 255 * 128 / 255 + 255 * 127 / 255 = 255 for red;
        // green and blue: 255 * 127 / 255 = 127.
        assert_eq!(blend(half_red, white, OVER), Rgba8888::new(255, 127, 127, 255));
        // Opaque over anything is the source; transparent over is the
        // destination.
        assert_eq!(blend(Rgba8888::opaque(1, 2, 3), white, OVER), Rgba8888::opaque(1, 2, 3));
        assert_eq!(blend(Rgba8888::new(9, 9, 9, 0), Rgba8888::opaque(4, 5, 6), OVER), Rgba8888::opaque(4, 5, 6));
        // 0.4 grey over black: round(100 * 102 / 255) = 40.
        assert_eq!(blend(Rgba8888::new(100, 100, 100, 102), Rgba8888::BLACK, OVER).r, 40);
        // Over onto a half-transparent pixel: coverage 0.5 + 0.5 * 0.5.
        let c = blend(Rgba8888::new(255, 0, 0, 128), Rgba8888::new(0, 0, 255, 128), OVER);
        // A = 128 + 128 * 127 / 255 = 191.75 -> 192; red = 255 * 128 * 255 /
        // (128 * 255 + 128 * 127) = 170.3 -> 170; blue = 255 * 128 * 127 / 48896 = 84.7 -> 85.
        assert_eq!(c, Rgba8888::new(170, 0, 85, 192));
        // Premultiplied: (128, 0, 0, 128) over white = 128 + 255 * 127 / 255.
        assert_eq!(
            blend(Rgba8888::new(128, 0, 0, 128), white, BlendMode::PremultipliedOver),
            Rgba8888::new(255, 127, 127, 255)
        );
        assert_eq!(blend(Rgba8888::new(200, 0, 0, 128), white, BlendMode::PremultipliedOver).r, 255); // saturates
                                                                                                      // Additive: 100 + 200 * 128 / 255 = 200.4 -> 200, and saturation.
        let d = Rgba8888::opaque(100, 100, 250);
        assert_eq!(blend(Rgba8888::new(200, 0, 200, 128), d, BlendMode::Additive), Rgba8888::opaque(200, 100, 255));
        // Multiply: opaque 0.5 * 0.5 = 64 (63.75); half-covered lerps:
        // (200 * 127 * 255 + 128 * 200 * 128) / 65025 = 150.0.
        assert_eq!(
            blend(Rgba8888::opaque(128, 0, 255), Rgba8888::opaque(127, 9, 200), BlendMode::Multiply),
            Rgba8888::opaque(64, 0, 200)
        );
        assert_eq!(blend(Rgba8888::new(128, 0, 0, 128), Rgba8888::opaque(200, 0, 0), BlendMode::Multiply).r, 150);
        assert_eq!(blend(half_red, white, BlendMode::Replace), half_red);
    }

    #[test]
    fn a_over_b_over_background() {
        // Lecture 7: of G, (1 - aA)(1 - aB) shows through; of B, aB (1 - aA).
        let g = Rgba8888::opaque(0, 0, 200);
        let b = Rgba8888::new(0, 255, 0, 153); // aB = 0.6
        let a = Rgba8888::new(255, 0, 0, 51); // aA = 0.2
        let over_b = blend(b, g, OVER);
        let result = blend(a, over_b, OVER);
        let (fa, fb) = (0.2f64, 0.6f64);
        let expect = [255.0 * fa, 255.0 * fb * (1.0 - fa), 200.0 * (1.0 - fa) * (1.0 - fb)];
        for (got, e) in [result.r, result.g, result.b].iter().zip(expect) {
            assert!((*got as f64 - e).abs() <= 1.0, "{result:?} vs {expect:?}");
        }
        // (A over B) over G gives the same within rounding: over is associative.
        let ab = blend(a, b, OVER);
        assert_eq!(ab.a, 51 + div255(153 * 204) as u8); // aA + aB (1 - aA) = 0.68 -> 173
        let assoc = blend(ab, g, OVER);
        for (x, y) in [(assoc.r, result.r), (assoc.g, result.g), (assoc.b, result.b)] {
            assert!(x.abs_diff(y) <= 1, "{assoc:?} vs {result:?}");
        }
    }

    #[test]
    fn every_format_blends_and_integers_replace() {
        let mut px = Rgb565::new(0, 0, 31);
        Merge::merge(&mut px, Rgba8888::new(255, 0, 0, 128), OVER);
        assert_eq!(px, Rgb565::new(16, 0, 15));
        let mut px = Rgb888::BLACK;
        Merge::merge(&mut px, crate::color::RgbFx::WHITE, BlendMode::Additive);
        assert_eq!(px, Rgb888::WHITE);
        let mut g = Gray8::new(100);
        Merge::merge(&mut g, Rgba8888::new(200, 200, 200, 128), OVER);
        assert_eq!(g, Gray8::new(150));
        let mut id = 7u16;
        Merge::merge(&mut id, 9u16, OVER);
        assert_eq!(id, 9);
    }
}
