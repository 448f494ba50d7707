//! Texture and illumination (lecture 8, "texture mapping can be used to
//! alter parts of the illumination equation"): how a texel combines with
//! the lit (interpolated or computed) fragment colour.
//!
//! With texel `Ct, At` and lit colour `Cf, Af` (all in [0, 1], 8-bit), as
//! OpenGL's texture environment:
//!
//! | mode | colour | alpha |
//! |---|---|---|
//! | [`Replace`](Combine::Replace) | `Ct` | `At` |
//! | [`Modulate`](Combine::Modulate) | `Ct Cf` | `At Af` |
//! | [`Decal`](Combine::Decal) | `Cf (1 - At) + Ct At` | `Af` |
//!
//! Products are `round(x y / 255)`, exactly. The resulting alpha is the
//! fragment's alpha, for blending.

use crate::color::Rgba8888;

/// How a texel and the lit colour make the fragment colour.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub enum Combine {
    /// The texel alone: lighting ignored.
    Replace,
    /// The texel times the lit colour: the texture as surface reflectance
    /// (the default).
    #[default]
    Modulate,
    /// The texel painted over the lit colour by its alpha; the lit alpha
    /// stays.
    Decal,
}

/// `round(a b / 255)` for 8-bit `a`, `b`, exactly (`x + 128`, then the
/// divide-by-255 identity `(y + (y >> 8)) >> 8`).
#[inline(always)]
#[must_use]
pub const fn mul_unorm8(a: u8, b: u8) -> u8 {
    let y = a as u32 * b as u32 + 128;
    ((y + (y >> 8)) >> 8) as u8
}

/// `Combine::Modulate.apply(t, Rgba8888::opaque(g, g, g))`: red and blue
/// multiplied by `g` in two 16-bit lanes of one product (each `c g + 128`,
/// and that plus its high byte, stays below 2^16, inside its lane), alpha
/// unchanged (`round(a 255 / 255) = a`).
#[inline(always)]
#[must_use]
pub fn modulate_grey(t: Rgba8888, g: u8) -> Rgba8888 {
    let y = ((t.r as u32) << 16 | t.b as u32) * g as u32 + 0x0080_0080;
    let rb = ((y + ((y >> 8) & 0x00FF_00FF)) >> 8) & 0x00FF_00FF;
    Rgba8888::new((rb >> 16) as u8, mul_unorm8(t.g, g), rb as u8, t.a)
}

impl Combine {
    /// The fragment colour from texel `t` and lit colour `f`.
    #[inline(always)]
    #[must_use]
    pub fn apply(self, t: Rgba8888, f: Rgba8888) -> Rgba8888 {
        match self {
            Self::Replace => t,
            Self::Modulate => {
                Rgba8888::new(mul_unorm8(t.r, f.r), mul_unorm8(t.g, f.g), mul_unorm8(t.b, f.b), mul_unorm8(t.a, f.a))
            }
            Self::Decal => {
                let mix = |c: u8, d: u8| {
                    let y = c as u32 * (255 - t.a as u32) + d as u32 * t.a as u32 + 128;
                    ((y + (y >> 8)) >> 8) as u8
                };
                Rgba8888::new(mix(f.r, t.r), mix(f.g, t.g), mix(f.b, t.b), f.a)
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn products_are_exactly_rounded() {
        for a in 0..=255u8 {
            for b in 0..=255u8 {
                let exact = (a as f64 * b as f64 / 255.0).round() as u8;
                assert_eq!(mul_unorm8(a, b), exact, "{a} * {b}");
            }
        }
    }

    /// Every value of each lane against every grey level (red and blue
    /// run through 0..=255 in opposite directions), and mixed channels.
    #[test]
    fn grey_modulation_equals_modulate() {
        let check = |t: Rgba8888, g: u8| {
            assert_eq!(modulate_grey(t, g), Combine::Modulate.apply(t, Rgba8888::opaque(g, g, g)), "{t:?} {g}");
        };
        for c in 0..=255u8 {
            for g in 0..=255u8 {
                check(Rgba8888::new(c, c, 255 - c, c), g);
                check(Rgba8888::new(255 - c, c ^ 0x55, c, g), g);
            }
        }
    }

    #[test]
    fn the_three_modes() {
        let t = Rgba8888::new(200, 100, 0, 64);
        let f = Rgba8888::new(128, 255, 255, 200);
        assert_eq!(Combine::Replace.apply(t, f), t);
        assert_eq!(Combine::Modulate.apply(t, f), Rgba8888::new(100, 100, 0, 50));
        // Decal: 128 * 191/255 + 200 * 64/255 = 146.07; 255 * 191/255 + 100 * 64/255 = 216.1.
        assert_eq!(Combine::Decal.apply(t, f), Rgba8888::new(146, 216, 191, 200));
        let opaque = Rgba8888::new(1, 2, 3, 255);
        assert_eq!(Combine::Decal.apply(opaque, f), Rgba8888::new(1, 2, 3, 200));
    }
}
