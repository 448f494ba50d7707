//! Monitor RGB to CIE (lecture 7, "RGB to CIE"): the notes' phosphor matrix
//! and the chromaticity coordinates `x, y`.

use super::RgbFx;
use crate::math::fixed_point::from_wide;
use crate::math::Fx;

/// The notes' monitor RGB to CIE matrix (rows give the CIE components, the
/// columns are the red, green and blue phosphors' chromaticities):
///
/// ```text
/// (x, y, z) = | 0.628 0.268 0.15 | (R, G, B)
///             | 0.346 0.588 0.07 |
///             | 0.026 0.144 0.78 |
/// ```
///
/// Entries rounded to 16.16; every column still sums to exactly 1.0, so a
/// primary's chromaticity is exactly its column.
pub const RGB_TO_CIE: [[Fx; 3]; 3] = [
    [Fx::from_bits(41157), Fx::from_bits(17564), Fx::from_bits(9830)],
    [Fx::from_bits(22675), Fx::from_bits(38535), Fx::from_bits(4588)],
    [Fx::from_bits(1704), Fx::from_bits(9437), Fx::from_bits(51118)],
];

/// A colour in the notes' CIE components (the unnormalised `x, y, z` of the
/// "RGB to CIE" equation).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub struct Cie {
    /// First component (red-weighted).
    pub x: Fx,
    /// Second component (green-weighted).
    pub y: Fx,
    /// Third component (blue-weighted).
    pub z: Fx,
}

/// Chromaticity coordinates (lecture 7, "Normalised colours"):
/// `x = X / (X + Y + Z)`, `y = Y / (X + Y + Z)`, and `z = 1 - x - y`.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub struct Chromaticity {
    /// `x = X / (X + Y + Z)`.
    pub x: Fx,
    /// `y = Y / (X + Y + Z)`.
    pub y: Fx,
}

impl Cie {
    /// [`RGB_TO_CIE`] times `(R, G, B)`, each row accumulated exactly and
    /// rounded once.
    #[must_use]
    pub fn from_rgb(c: RgbFx) -> Self {
        let rgb = c.to_array();
        let row = |m: &[Fx; 3]| {
            from_wide(m.iter().zip(rgb.iter()).map(|(a, b)| a.to_bits() as i64 * b.to_bits() as i64).sum())
        };
        Self { x: row(&RGB_TO_CIE[0]), y: row(&RGB_TO_CIE[1]), z: row(&RGB_TO_CIE[2]) }
    }

    /// The chromaticity `(x, y)`, rounded; `None` when `X + Y + Z <= 0`
    /// (black has no chromaticity).
    #[must_use]
    pub fn chromaticity(&self) -> Option<Chromaticity> {
        let sum = self.x.to_bits() as i64 + self.y.to_bits() as i64 + self.z.to_bits() as i64;
        if sum <= 0 {
            return None;
        }
        let norm = |v: Fx| {
            let n = (v.to_bits() as i64) << 16;
            Fx::from_bits(crate::math::fixed_point::saturate_i32((2 * n + sum).div_euclid(2 * sum)))
        };
        Some(Chromaticity { x: norm(self.x), y: norm(self.y) })
    }
}
