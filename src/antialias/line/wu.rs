//! [`WuLine`]: Xiaolin Wu's anti-aliased line, in exact integers.

use super::LinePixel;
use crate::math::fixed_point::{SubPixel, MAX_WINDOW_COORD, SUBPIXEL_BITS, SUBPIXEL_HALF, SUBPIXEL_ONE};

/// A coordinate clamped to +-`MAX_WINDOW_COORD` pixels (2^22 sub-pixels).
pub(super) fn clamp_coord(v: SubPixel) -> SubPixel {
    let m = MAX_WINDOW_COORD << SUBPIXEL_BITS;
    v.clamp(-m, m)
}

/// The pixels of a thin anti-aliased line and their coverage, after
/// Xiaolin Wu ("An efficient antialiasing technique", SIGGRAPH 1991).
///
/// Along the major axis (the one the line advances most along), each
/// column of pixels the line passes gets coverage equal to the length of
/// line inside the column, split between the two pixels whose centres are
/// nearest the line's height at the middle of that piece, in proportion to
/// the distances: `w (1 - f)` and `w f`, with `w` the column's share of the
/// line (1 for every column but the two end ones) and `f` the fraction of
/// the line's height past the upper centre. So each column's coverage sums
/// to its share, a polyline's segments meeting at a point share that
/// column's coverage, and the line's brightness does not flicker as it
/// moves by fractions of a pixel.
///
/// Endpoints are in sub-pixels (1/256 pixel, pixel `(i, j)` centred at
/// `(256 i + 128, 256 j + 128)`), clamped to +-[`MAX_WINDOW_COORD`] pixels
/// (the range every product below is exact in). The line's height at interior columns is
/// stepped exactly, as a quotient and remainder (no division per pixel);
/// coverage is rounded to 8 bits. A zero-length line has no pixels.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct WuLine {
    steep: bool,
    /// Major-axis start and end, minor-axis start, minor extent.
    u0: i64,
    u1: i64,
    v0: i64,
    dv: i64,
    /// The next column and the last one.
    column: i64,
    last: i64,
    /// Exact minor position of interior columns: `q + r / den` (sub-pixels,
    /// shifted so that pixel centres are multiples of 256), stepped by
    /// `step_q + step_r / den` per column.
    q: i64,
    r: i64,
    den: i64,
    step_q: i64,
    step_r: i64,
    /// The second pixel of the current column, if not yet returned.
    pending: Option<LinePixel>,
}

impl WuLine {
    /// The line from `(x0, y0)` to `(x1, y1)` (sub-pixels).
    #[must_use]
    pub fn new(x0: SubPixel, y0: SubPixel, x1: SubPixel, y1: SubPixel) -> Self {
        let [x0, y0, x1, y1] = [x0, y0, x1, y1].map(clamp_coord);
        let (dx, dy) = (x1 as i64 - x0 as i64, y1 as i64 - y0 as i64);
        let steep = dy.abs() > dx.abs();
        let (mut a, mut b) = if steep { ((y0, x0), (y1, x1)) } else { ((x0, y0), (x1, y1)) };
        if a.0 > b.0 {
            core::mem::swap(&mut a, &mut b);
        }
        let (u0, v0, u1) = (a.0 as i64, a.1 as i64, b.0 as i64);
        let du = u1 - u0;
        let dv = b.1 as i64 - v0;
        let den = (2 * du).max(1);
        let step = (2 * SUBPIXEL_ONE as i64) * dv;
        let mut line = Self {
            steep,
            u0,
            u1,
            v0,
            dv,
            column: u0 >> SUBPIXEL_BITS,
            last: (u1 - 1) >> SUBPIXEL_BITS,
            q: 0,
            r: 0,
            den,
            step_q: step.div_euclid(den),
            step_r: step.rem_euclid(den),
            pending: None,
        };
        if du == 0 {
            line.last = line.column - 1; // nothing to draw
        }
        // The first interior column's exact minor position.
        let n = line.numerator(2 * ((line.column + 1) << SUBPIXEL_BITS) + SUBPIXEL_ONE as i64);
        (line.q, line.r) = (n.div_euclid(den), n.rem_euclid(den));
        line
    }

    /// `2 du` times the minor position (minus half a pixel) at the major
    /// coordinate `mid2 / 2`.
    fn numerator(&self, mid2: i64) -> i64 {
        2 * (self.v0 - SUBPIXEL_HALF as i64) * (self.u1 - self.u0) + (mid2 - 2 * self.u0) * self.dv
    }

    fn pixel(&self, major: i64, minor: i64, coverage: u32) -> LinePixel {
        let (x, y) = if self.steep { (minor, major) } else { (major, minor) };
        // Coordinates stay within the sub-pixel range divided by 256.
        LinePixel { x: x as i32, y: y as i32, coverage: ((coverage * 255 + (1 << 15)) >> 16) as u8 }
    }
}

impl Iterator for WuLine {
    type Item = LinePixel;

    fn next(&mut self) -> Option<LinePixel> {
        loop {
            if let Some(p) = self.pending.take() {
                return Some(p);
            }
            if self.column > self.last {
                return None;
            }
            let c = self.column;
            let start = c << SUBPIXEL_BITS;
            let (lo, hi) = (self.u0.max(start), self.u1.min(start + SUBPIXEL_ONE as i64));
            let w = (hi - lo) as u32; // 1..=256
            let interior = c > self.u0 >> SUBPIXEL_BITS && c < self.last;
            let pos = if interior {
                let p = self.q;
                self.q += self.step_q;
                self.r += self.step_r;
                if self.r >= self.den {
                    self.r -= self.den;
                    self.q += 1;
                }
                p
            } else {
                self.numerator(lo + hi).div_euclid(self.den)
            };
            self.column += 1;
            let (row, f) = (pos >> SUBPIXEL_BITS, (pos & (SUBPIXEL_ONE as i64 - 1)) as u32);
            let upper = w * (SUBPIXEL_ONE as u32 - f);
            let lower = w * f;
            let second = self.pixel(c, row + 1, lower);
            self.pending = (second.coverage > 0).then_some(second);
            let first = self.pixel(c, row, upper);
            if first.coverage > 0 {
                return Some(first);
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::vec::Vec;

    fn px(l: WuLine) -> Vec<(i32, i32, u8)> {
        l.map(|p| (p.x, p.y, p.coverage)).collect()
    }

    const C: i32 = 128; // a pixel centre offset

    #[test]
    fn horizontal_line_on_and_between_centres() {
        // On row 2's centres from the centre of pixel 1 to that of pixel 4:
        // half columns at the ends, full ones between.
        let l = px(WuLine::new(256 + C, 512 + C, 1024 + C, 512 + C));
        assert_eq!(l, [(1, 2, 128), (2, 2, 255), (3, 2, 255), (4, 2, 128)]);
        // Exactly between rows 2 and 3: half each.
        let l = px(WuLine::new(256, 768, 768, 768));
        assert_eq!(l, [(1, 2, 128), (1, 3, 128), (2, 2, 128), (2, 3, 128)]);
        // A quarter pixel below row 2's centres.
        let l = px(WuLine::new(0, 512 + C + 64, 256, 512 + C + 64));
        assert_eq!(l, [(0, 2, 191), (0, 3, 64)]);
        assert!(px(WuLine::new(5, 5, 5, 5)).is_empty());
        // Far-out endpoints are clamped, never overflow.
        assert!(WuLine::new(i32::MIN, 100, i32::MAX, 300).count() > 0);
    }

    #[test]
    fn every_column_sums_to_its_share_and_direction_does_not_matter() {
        let mut s = 0x1234_5677u32;
        let mut rnd = |m: i32| {
            s ^= s << 13;
            s ^= s >> 17;
            s ^= s << 5;
            (s % m as u32) as i32
        };
        for _ in 0..300 {
            let (x0, y0, x1, y1) = (rnd(8000), rnd(8000), rnd(8000), rnd(8000));
            let fwd = px(WuLine::new(x0, y0, x1, y1));
            let mut back = px(WuLine::new(x1, y1, x0, y0));
            let mut sorted = fwd.clone();
            sorted.sort();
            back.sort();
            assert_eq!(sorted, back);
            let steep = (y1 - y0).abs() > (x1 - x0).abs();
            let major = |p: &(i32, i32, u8)| if steep { p.1 } else { p.0 };
            let (lo, hi) = if steep { (y0.min(y1), y0.max(y1)) } else { (x0.min(x1), x0.max(x1)) };
            for c in lo >> 8..=(hi - 1) >> 8 {
                let share = (hi.min(c * 256 + 256) - lo.max(c * 256)) as f64 / 256.0;
                let sum: u32 = fwd.iter().filter(|p| major(p) == c).map(|p| p.2 as u32).sum();
                assert!((sum as f64 - share * 255.0).abs() <= 1.0, "column {c}: {sum} vs {share}");
            }
            // Exactness: each column's pixels straddle the true line.
            for p in &fwd {
                let (u, v) = if steep { (p.1, p.0) } else { (p.0, p.1) };
                let (a, b, da, db) = if steep { (y0, x0, y1 - y0, x1 - x0) } else { (x0, y0, x1 - x0, y1 - y0) };
                let t = (u as f64 * 256.0 + 128.0 - a as f64) / da as f64;
                let line_v = (b as f64 + t * db as f64 - 128.0) / 256.0;
                assert!((v as f64 - line_v).abs() < 1.0 + 1.0 / 256.0 + 0.5, "{p:?} off the line");
            }
        }
    }
}
