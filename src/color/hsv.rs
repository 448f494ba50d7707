//! [`Hsv`]: hue, saturation and value (lecture 7, "Conversion between RGB
//! and HSV"), with the notes' procedural hue formula.

use super::RgbFx;
use crate::math::Fx;

/// A colour as hue, saturation and value (lecture 7).
///
/// From RGB channels `r, g, b` in `[0, 1]`:
///
/// ```text
/// V = max(r, g, b)
/// S = (max(r, g, b) - min(r, g, b)) / max(r, g, b)      (0 for black)
/// if r = g = b: hue undefined (black, white or grey)
/// if r > b and g > b: Hue = 120 (g - b) / ((r - b) + (g - b))
/// if g > r and b > r: Hue = 120 + 120 (b - r) / ((g - r) + (b - r))
/// if r > g and b > g: Hue = 240 + 120 (r - g) / ((r - g) + (b - g))
/// ```
///
/// The notes' conditions are strict, which leaves out colours whose two
/// smallest channels are equal (pure red `(1, 0, 0)` satisfies none). The
/// formulas are applied to "`b` is a minimum", then "`r` is", then "`g`
/// is": where two channels tie for the minimum both formulas give the same
/// hue modulo 360, so the choice does not matter, and 360 is reported as 0.
///
/// This hue is piecewise rational like the textbook hexcone hue and agrees
/// with it at the primaries and secondaries (0, 60, 120, ..., 300), but
/// not between them: `(1, 0.5, 0)` has hue 40 here, 30 in the hexcone model.
/// [`to_rgb`](Self::to_rgb) inverts this formula exactly (up to rounding).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct Hsv {
    /// Hue in degrees, `[0, 360)`; `None` when undefined (`r = g = b`).
    pub hue: Option<Fx>,
    /// Saturation in `[0, 1]`.
    pub saturation: Fx,
    /// Value (brightness) in `[0, 1]`.
    pub value: Fx,
}

/// `round(num k / den)` for `den > 0`, `num >= 0`.
fn ratio(num: i64, k: i64, den: i64) -> i64 {
    (2 * num * k + den) / (2 * den)
}

const DEG_120: i64 = 120 << 16;
const DEG_360: i64 = 360 << 16;

impl Hsv {
    /// The notes' RGB to HSV conversion (channels clamped to `[0, 1]`); every
    /// output is rounded to nearest.
    #[must_use]
    pub fn from_rgb(c: RgbFx) -> Self {
        let [r, g, b] = c.clamp_unit().to_array().map(|v| v.to_bits() as i64);
        let max = r.max(g).max(b);
        let min = r.min(g).min(b);
        let saturation = if max == 0 { 0 } else { ratio(max - min, 1 << 16, max) };
        let hue = if max == min {
            None
        } else {
            let h = if b <= r && b <= g {
                ratio(g - b, DEG_120, (r - b) + (g - b))
            } else if r <= g && r <= b {
                DEG_120 + ratio(b - r, DEG_120, (g - r) + (b - r))
            } else {
                2 * DEG_120 + ratio(r - g, DEG_120, (r - g) + (b - g))
            };
            Some(Fx::from_bits((if h >= DEG_360 { h - DEG_360 } else { h }) as i32))
        };
        Self { hue, saturation: Fx::from_bits(saturation as i32), value: Fx::from_bits(max as i32) }
    }

    /// Back to RGB, inverting [`from_rgb`](Self::from_rgb): `max = V`,
    /// `min = V (1 - S)`; within the 120-degree sector of the hue, the two
    /// channels above the minimum are `min + a` and `min + c` with
    /// `c / (a + c) = (hue mod 120) / 120` and `max(a, c) = max - min`.
    /// Hue is taken modulo 360; saturation and value are clamped to `[0, 1]`.
    #[must_use]
    pub fn to_rgb(&self) -> RgbFx {
        let v = self.value.clamp(Fx::ZERO, Fx::ONE).to_bits() as i64;
        let s = self.saturation.clamp(Fx::ZERO, Fx::ONE).to_bits() as i64;
        let Some(hue) = self.hue else {
            return RgbFx::splat(Fx::from_bits(v as i32));
        };
        let d = (v * s + (1 << 15)) >> 16; // max - min
        let min = v - d;
        let h = (hue.to_bits() as i64).rem_euclid(DEG_360);
        let (sector, hp) = (h / DEG_120, h % DEG_120);
        // c / (a + c) = hp / 120, the larger of a and c is d.
        let (a, c) = if 2 * hp <= DEG_120 { (d, ratio(d, hp, DEG_120 - hp)) } else { (ratio(d, DEG_120 - hp, hp), d) };
        let (lo, p, q) = (min, min + a, min + c);
        let [r, g, b] = match sector {
            0 => [p, q, lo],
            1 => [lo, p, q],
            _ => [q, lo, p],
        };
        RgbFx::new(Fx::from_bits(r as i32), Fx::from_bits(g as i32), Fx::from_bits(b as i32))
    }
}

impl From<RgbFx> for Hsv {
    fn from(c: RgbFx) -> Self {
        Self::from_rgb(c)
    }
}

impl From<Hsv> for RgbFx {
    fn from(c: Hsv) -> Self {
        c.to_rgb()
    }
}
