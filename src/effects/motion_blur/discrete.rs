//! Discrete motion blur (lecture 15, "Motion Blur – Discrete Methods"):
//! the object rendered at past positions.

use crate::color::{FromColor, Rgba8888};
use crate::math::Fx;
use crate::target::{element_count, ColorBuffer};
use crate::Error;

/// The alpha of copy `k` of `n` (0 the oldest, `n - 1` the present) when
/// the copies are drawn oldest first with "over" blending: `(k + 1) / n`,
/// so the present copy is opaque and older ones fade out ("render object
/// at past positions with varying transparency"). `n = 0` gives 1.
#[must_use]
pub fn trail_alpha(k: u32, n: u32) -> Fx {
    if n == 0 || k >= n - 1 {
        return Fx::ONE;
    }
    Fx::from_bits((((k as u64 + 1) << 16) / n as u64) as i32)
}

/// An accumulation buffer in caller memory: a weighted sum of whole frames
/// (sub-frames at times within the exposure), resolved to their weighted
/// average, `C = sum_k w_k C_k / sum_k w_k` per 8-bit channel, rounded
/// once.
///
/// Weights are 1..=255 per frame and their total at most 256, so each
/// channel's sum fits a `u16` (`255 * 256`): e.g. 8 sub-frames of weight
/// 32 (a box filter over the exposure) or a ramp 1, 2, ... towards the
/// present. Memory: 3 `u16` per pixel (450 KiB for 320 x 240).
#[derive(Debug)]
pub struct Accumulator<'a> {
    sums: &'a mut [[u16; 3]],
    width: u32,
    height: u32,
    total: u32,
}

impl<'a> Accumulator<'a> {
    /// An empty accumulator of `width x height` over `sums` (exactly
    /// `width * height` entries, else [`Error::BufferSize`]).
    pub fn new(sums: &'a mut [[u16; 3]], width: u32, height: u32) -> Result<Self, Error> {
        let n = element_count(width, height);
        if width == 0 || height == 0 {
            return Err(Error::InvalidDimensions);
        }
        if sums.len() != n {
            return Err(Error::BufferSize { expected: n, actual: sums.len() });
        }
        sums.fill([0; 3]);
        Ok(Self { sums, width, height, total: 0 })
    }

    /// The sum of the weights added so far.
    #[must_use]
    pub const fn total_weight(&self) -> u32 {
        self.total
    }

    /// Adds `weight` times `frame` (same size as the accumulator, else
    /// [`Error::BufferSize`]); [`Error::OutOfRange`] for a zero weight or
    /// one that would take the total past 256.
    pub fn add<C: Copy>(&mut self, frame: &ColorBuffer<'_, C>, weight: u8) -> Result<(), Error>
    where
        Rgba8888: FromColor<C>,
    {
        if weight == 0 || self.total + weight as u32 > 256 {
            return Err(Error::OutOfRange);
        }
        self.check(frame.width(), frame.height())?;
        let (w, r) = (weight as u16, frame.rect());
        for (y, out) in (r.y0()..r.y1()).zip(self.sums.chunks_exact_mut(self.width as usize)) {
            let Some(row) = frame.row(y) else { continue };
            for (s, &c) in out.iter_mut().zip(row) {
                let c = Rgba8888::from_color(c);
                *s = [s[0] + w * c.r as u16, s[1] + w * c.g as u16, s[2] + w * c.b as u16];
            }
        }
        self.total += weight as u32;
        Ok(())
    }

    /// Writes the weighted average into `out` (same size; nothing is
    /// written before any frame was added).
    pub fn resolve<C: Copy + FromColor<Rgba8888>>(&self, out: &mut ColorBuffer<'_, C>) -> Result<(), Error> {
        self.check(out.width(), out.height())?;
        if self.total == 0 {
            return Ok(());
        }
        let (t, r) = (self.total, out.rect());
        let avg = |s: u16| ((2 * s as u32 + t) / (2 * t)) as u8;
        for (y, sums) in (r.y0()..r.y1()).zip(self.sums.chunks_exact(self.width as usize)) {
            let Some(row) = out.row_mut(y) else { continue };
            for (px, s) in row.iter_mut().zip(sums) {
                *px = C::from_color(Rgba8888::opaque(avg(s[0]), avg(s[1]), avg(s[2])));
            }
        }
        Ok(())
    }

    fn check(&self, w: u32, h: u32) -> Result<(), Error> {
        if (w, h) != (self.width, self.height) {
            return Err(Error::BufferSize {
                expected: element_count(self.width, self.height),
                actual: element_count(w, h),
            });
        }
        Ok(())
    }
}
