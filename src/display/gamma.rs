//! [`GammaTable`]: gamma correction on output (lecture 4, "Display Stage")
//! through a 256-entry table.
//!
//! Shading computes linear intensities; a display's response is roughly a
//! power law, so values are encoded before scan-out. The table maps a
//! linear 8-bit channel `i` to `round(255 encode(i / 255))`, with
//! `encode` either the sRGB curve
//!
//! ```text
//! encode(c) = 12.92 c                     for c <= 0.0031308
//!           = 1.055 c^(1 / 2.4) - 0.055   otherwise
//! ```
//!
//! or a plain power `c^(1 / gamma)`. The tables are built in integers
//! ([`pow_q32`], error below 2^-26) by `const
//! fn`, so [`GammaTable::SRGB`] is computed at compile time and lives in
//! flash; every entry equals the correctly rounded value (test
//! `tables_match_the_exact_curves`).
//!
//! With 8-bit linear input the darkest shades are coarse after encoding
//! (linear 1/255 becomes sRGB 13/255): shade into [`Rgb888`] or
//! [`Rgba8888`] buffers and encode once when the frame (or band) is done.
//!
//! [`Rgb888`]: crate::color::Rgb888

use crate::color::{FromColor, Rgba8888};
use crate::math::exp::{pow_q32, Q32_ONE};
use crate::math::Fx;

/// A linear-to-display lookup table for 8-bit channels.
#[derive(Clone, Debug, PartialEq, Eq, Hash)]
pub struct GammaTable {
    table: [u8; 256],
}

/// `i / 255` in Q32, rounded.
const fn unit_q32(i: usize) -> u64 {
    (((i as u64) << 33) + 255) / 510
}

/// `round(255 v)` for `v` in Q32 (clamped to `[0, 1]`).
const fn to_u8(v: u64) -> u8 {
    let v = if v > Q32_ONE { Q32_ONE } else { v };
    ((v * 255 + (1 << 31)) >> 32) as u8
}

impl GammaTable {
    /// The sRGB encoding curve, computed at compile time.
    pub const SRGB: Self = Self::srgb();

    /// The identity (no correction).
    pub const LINEAR: Self = {
        let mut table = [0u8; 256];
        let mut i = 0;
        while i < 256 {
            table[i] = i as u8;
            i += 1;
        }
        Self { table }
    };

    /// The sRGB encoding curve (see the module docs).
    #[must_use]
    pub const fn srgb() -> Self {
        let mut table = [0u8; 256];
        let mut i = 0;
        while i < 256 {
            let c = unit_q32(i);
            // c <= 0.0031308  <=>  c_raw * 10^7 <= 31308 * 2^32.
            let e = if (c as u128) * 10_000_000 <= 31_308u128 << 32 {
                c * 323 / 25 // 12.92 c
            } else {
                // 1.055 c^(5/12) - 0.055 = (211 p - 11) / 200.
                let p = pow_q32(c, 5, 12);
                (211 * p).saturating_sub(11 * Q32_ONE) / 200
            };
            table[i] = to_u8(e);
            i += 1;
        }
        Self { table }
    }

    /// The power law `c^(1 / gamma)` for a display of the given gamma
    /// (2.2 is typical; 1 is the identity). `gamma <= 0` gives
    /// [`LINEAR`](Self::LINEAR).
    #[must_use]
    pub const fn power(gamma: Fx) -> Self {
        let g = gamma.to_bits();
        if g <= 0 {
            return Self::LINEAR;
        }
        let mut table = [0u8; 256];
        let mut i = 0;
        while i < 256 {
            // 1 / gamma = 2^16 / gamma_raw.
            table[i] = to_u8(pow_q32(unit_q32(i), 1 << 16, g as u64));
            i += 1;
        }
        Self { table }
    }

    /// The encoded value of linear channel `v`.
    #[inline]
    #[must_use]
    pub const fn encode(&self, v: u8) -> u8 {
        self.table[v as usize]
    }

    /// The table itself (entry `i` encodes `i`).
    #[must_use]
    pub const fn as_array(&self) -> &[u8; 256] {
        &self.table
    }

    /// Encodes the colour channels of `c` (alpha is left alone).
    #[inline]
    #[must_use]
    pub const fn encode_rgba(&self, c: Rgba8888) -> Rgba8888 {
        Rgba8888::new(self.encode(c.r), self.encode(c.g), self.encode(c.b), c.a)
    }

    /// Encodes every pixel of a buffer (or band) in place, through 8-bit
    /// channels: meant for [`Rgb888`](crate::color::Rgb888) and
    /// [`Rgba8888`] buffers (an [`Rgb565`](crate::color::Rgb565) buffer would
    /// lose precision twice; use [`DisplayEncoder`](super::DisplayEncoder)
    /// to encode while converting to it).
    pub fn apply<C>(&self, pixels: &mut [C])
    where
        C: Copy + FromColor<Rgba8888>,
        Rgba8888: FromColor<C>,
    {
        for p in pixels {
            *p = C::from_color(self.encode_rgba(Rgba8888::from_color(*p)));
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::color::Rgb888;

    #[test]
    fn tables_match_the_exact_curves() {
        let srgb = |c: f64| if c <= 0.0031308 { 12.92 * c } else { 1.055 * c.powf(1.0 / 2.4) - 0.055 };
        for i in 0..256 {
            let c = i as f64 / 255.0;
            assert_eq!(GammaTable::SRGB.encode(i as u8), (255.0 * srgb(c)).round() as u8, "sRGB {i}");
            let p = GammaTable::power(Fx::from_num(2.2)).encode(i as u8);
            let g = Fx::from_num(2.2).to_num::<f64>(); // 2.2 rounded to 16.16
            assert_eq!(p, (255.0 * c.powf(1.0 / g)).round() as u8, "power {i}");
        }
        // Known points: linear 0.5 is sRGB 188 (0.7354), power 2.2 gives 186.
        assert_eq!(GammaTable::SRGB.encode(128), 188);
        assert_eq!(GammaTable::power(Fx::from_num(2.2)).encode(128), 186);
        assert_eq!(GammaTable::SRGB.encode(1), 13);
        assert_eq!(GammaTable::power(Fx::ONE), GammaTable::LINEAR);
        assert_eq!(GammaTable::power(Fx::ZERO), GammaTable::LINEAR);
        let mut px = [Rgb888::new(0, 128, 255)];
        GammaTable::SRGB.apply(&mut px);
        assert_eq!(px, [Rgb888::new(0, 188, 255)]);
    }
}
