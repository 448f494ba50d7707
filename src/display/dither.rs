//! Ordered dithering (lecture 4's display stage, for 16-bit panels): when an
//! 8-bit channel is reduced to 5 or 6 bits, a 4x4 Bayer threshold pattern
//! replaces round-to-nearest, so a smooth gradient becomes a fine texture of
//! the two nearest levels instead of visible bands.
//!
//! For a channel `v` in `0..=255`, a target maximum `M` (31 or 63) and the
//! Bayer rank `b` in `0..16` of pixel `(x, y)`:
//!
//! ```text
//! q = floor(v M / 255 + (2 b + 1) / 32)
//! ```
//!
//! The thresholds `(2b + 1)/32` average 1/2 over the pattern, so the mean of
//! a 4x4 block equals `v M / 255` to within 1/32 of a level, and `q` never
//! exceeds `M`. The pattern is indexed by frame coordinates, so a frame
//! rendered band by band (or tile by tile) dithers seamlessly.

use crate::color::Rgb565;

/// The 4x4 Bayer ranks, row-major.
const BAYER4: [[u8; 4]; 4] = [[0, 8, 2, 10], [12, 4, 14, 6], [3, 11, 1, 9], [15, 7, 13, 5]];

/// The Bayer rank `0..16` of frame pixel `(x, y)`.
#[inline]
#[must_use]
pub const fn bayer_rank(x: i32, y: i32) -> u8 {
    BAYER4[(y & 3) as usize][(x & 3) as usize]
}

/// An 8-bit channel reduced to `0..=max` with the ordered threshold of
/// frame pixel `(x, y)` (see the module docs); `max < 2^16`.
#[inline]
#[must_use]
pub const fn dither_channel(v: u8, max: u16, x: i32, y: i32) -> u16 {
    let t = 2 * bayer_rank(x, y) as u32 + 1;
    ((v as u32 * max as u32 * 32 + t * 255) / (255 * 32)) as u16
}

/// An 8-bit colour as [`Rgb565`], dithered at frame pixel `(x, y)`.
#[inline]
#[must_use]
pub const fn dither_rgb565(r: u8, g: u8, b: u8, x: i32, y: i32) -> Rgb565 {
    Rgb565::new(dither_channel(r, 31, x, y) as u8, dither_channel(g, 63, x, y) as u8, dither_channel(b, 31, x, y) as u8)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::color::RgbColor;

    #[test]
    fn block_means_preserve_the_level() {
        for v in 0..=255u8 {
            for max in [31u16, 63] {
                let sum: u32 = (0..4).flat_map(|y| (0..4).map(move |x| dither_channel(v, max, x, y) as u32)).sum();
                let exact = v as f64 * max as f64 / 255.0;
                assert!((sum as f64 / 16.0 - exact).abs() <= 1.0 / 32.0 + 1e-9, "{v} {max}: {sum}");
                assert!((0..16).all(|k| dither_channel(v, max, k % 4, k / 4) <= max));
            }
        }
        assert_eq!(dither_rgb565(255, 255, 255, 3, 3), Rgb565::WHITE);
        assert_eq!(dither_rgb565(0, 0, 0, 1, 2), Rgb565::BLACK);
        // Negative frame coordinates (bands above the origin) follow the
        // same pattern.
        assert_eq!(bayer_rank(-1, -1), bayer_rank(3, 3));
    }
}
