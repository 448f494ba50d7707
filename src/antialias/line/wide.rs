//! [`WideLine`]: an anti-aliased line of any width, coverage from the
//! distance of each pixel centre to the line.

use super::LinePixel;
use crate::math::fixed_point::{isqrt_u64, SubPixel, SUBPIXEL_BITS, SUBPIXEL_HALF, SUBPIXEL_ONE};
use crate::math::{Fx, Reciprocal};

/// The widest line, in pixels.
pub const MAX_LINE_WIDTH: i32 = 256;

/// The pixels of an anti-aliased line `width` pixels wide with butt ends,
/// and their coverage.
///
/// The line is the rectangle of the segment `a -> b` widened by `width / 2`
/// on each side. A pixel's coverage is approximated by a box filter one
/// pixel wide across and along the line, from the signed distances of its
/// centre to the line (`d`) and along it from `a` (`s`, line length `L`),
/// in pixels:
///
/// `coverage = clamp(width/2 + 1/2 - |d|, 0, 1) * clamp(s + 1/2, 0, 1) * clamp(L - s + 1/2, 0, 1)`
///
/// exact for lines along an axis. `d` and `s` are the exact integer cross
/// and dot products divided by `L = isqrt(dx^2 + dy^2)` (sub-pixels, the
/// quotient rounded to the nearest sub-pixel);
/// coverage is rounded to 8 bits. Rows are walked from the first to the
/// last pixel with nonzero coverage in each (two slab intersections per
/// row), so a long thin diagonal visits about `(width + 2) x length`
/// pixels, not its bounding box. Width is clamped to
/// `0..=`[`MAX_LINE_WIDTH`], endpoints to
/// +-[`MAX_WINDOW_COORD`](crate::math::fixed_point::MAX_WINDOW_COORD) pixels.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct WideLine {
    ax: i64,
    ay: i64,
    ux: i64,
    uy: i64,
    len: i64,
    recip: Reciprocal,
    /// Half width plus half a pixel, sub-pixels.
    reach: i64,
    row: i64,
    last_row: i64,
    x: i64,
    x_end: i64,
}

/// `floor(n / d)` for `d != 0`.
fn floor_div(n: i64, d: i64) -> i64 {
    n.div_euclid(d) - if d < 0 && n.rem_euclid(d) != 0 { 1 } else { 0 }
}

impl WideLine {
    /// The line from `(x0, y0)` to `(x1, y1)` (sub-pixels) of `width`
    /// pixels.
    #[must_use]
    pub fn new(x0: SubPixel, y0: SubPixel, x1: SubPixel, y1: SubPixel, width: Fx) -> Self {
        let [x0, y0, x1, y1] = [x0, y0, x1, y1].map(super::wu::clamp_coord);
        let (ax, ay) = (x0 as i64, y0 as i64);
        let (ux, uy) = (x1 as i64 - ax, y1 as i64 - ay);
        let len = isqrt_u64((ux * ux + uy * uy) as u64) as i64;
        let w = (width.to_bits() as i64).clamp(0, (MAX_LINE_WIDTH as i64) << 16) >> (16 - SUBPIXEL_BITS);
        let reach = w / 2 + SUBPIXEL_HALF as i64;
        let pad = reach + SUBPIXEL_HALF as i64;
        let (lo, hi) = (ay.min(y1 as i64) - pad, ay.max(y1 as i64) + pad);
        let mut line = Self {
            ax,
            ay,
            ux,
            uy,
            len,
            recip: Reciprocal::of(len.max(1) as u64).unwrap_or(Reciprocal::ONE),
            reach,
            row: lo >> SUBPIXEL_BITS,
            last_row: if len == 0 { i64::MIN } else { hi >> SUBPIXEL_BITS },
            x: 0,
            x_end: 0,
        };
        line.start_row();
        line
    }

    /// Sets `x..x_end` to the pixels of the current row whose centres lie
    /// within reach of the line and of its extent along it.
    fn start_row(&mut self) {
        let y = (self.row << SUBPIXEL_BITS) + SUBPIXEL_HALF as i64 - self.ay;
        let (ux, uy, l) = (self.ux, self.uy, self.len);
        // Centres x (relative to a) with |ux y - uy x| < reach L and
        // -L/2px < ux x + uy y < L (L + 1/2px), as closed ranges.
        let slab = |k: i64, c: i64, lo: i64, hi: i64| -> Option<(i64, i64)> {
            // lo <= k x + c <= hi.
            if k == 0 {
                return (lo <= c && c <= hi).then_some((i64::MIN / 4, i64::MAX / 4));
            }
            let (a, b) = (floor_div(lo - c, k), floor_div(hi - c, k));
            Some(if k > 0 { (a, b + 1) } else { (b, a + 1) })
        };
        let r = self.reach * l;
        let h = SUBPIXEL_HALF as i64 * l;
        let across = slab(-uy, ux * y, -r, r);
        let along = slab(ux, uy * y, -h, l * l + h);
        let (x0, x1) = match (across, along) {
            (Some(a), Some(b)) => (a.0.max(b.0), a.1.min(b.1)),
            _ => (0, -1),
        };
        // Pixel columns whose centres 256 i + 128 - ax lie in x0..=x1.
        let c = SUBPIXEL_HALF as i64 - self.ax;
        self.x = (x0 - c + SUBPIXEL_ONE as i64 - 1) >> SUBPIXEL_BITS;
        self.x_end = ((x1 - c) >> SUBPIXEL_BITS) + 1;
    }

    fn coverage(&self, i: i64) -> u32 {
        let x = (i << SUBPIXEL_BITS) + SUBPIXEL_HALF as i64 - self.ax;
        let y = (self.row << SUBPIXEL_BITS) + SUBPIXEL_HALF as i64 - self.ay;
        // Rounded (the reciprocal is within 2^-30, so exact integer
        // distances stay exact).
        let d = self.recip.mul_round(self.ux * y - self.uy * x, 0).abs();
        let s = self.recip.mul_round(self.ux * x + self.uy * y, 0);
        let one = SUBPIXEL_ONE as i64;
        let h = SUBPIXEL_HALF as i64;
        let across = (self.reach - d).clamp(0, one);
        let along = (s + h).clamp(0, one) * (self.len - s + h).clamp(0, one);
        // across * along in 1/2^24; to 8 bits, rounded.
        ((across * along * 255 + (1 << 23)) >> 24) as u32
    }
}

impl Iterator for WideLine {
    type Item = LinePixel;

    fn next(&mut self) -> Option<LinePixel> {
        while self.row <= self.last_row {
            while self.x < self.x_end {
                let i = self.x;
                self.x += 1;
                let c = self.coverage(i);
                if c > 0 {
                    // Within the sub-pixel range divided by 256.
                    return Some(LinePixel { x: i as i32, y: self.row as i32, coverage: c.min(255) as u8 });
                }
            }
            self.row += 1;
            self.start_row();
        }
        None
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::math::fx;
    use std::vec::Vec;

    #[test]
    fn axis_aligned_lines_cover_exactly() {
        // A horizontal line 2 pixels wide along y = 5 (between rows 4 and 5)
        // from x = 2.25 to x = 5.75: rows 4 and 5 fully covered across; the
        // end columns 2 and 5 three-quarters along. Rows 3 and 6 lie 1.5
        // pixels from the line: nothing.
        let l: Vec<_> = WideLine::new(576, 1280, 1472, 1280, fx(2.0)).map(|p| (p.x, p.y, p.coverage)).collect();
        let mut expect = Vec::new();
        for y in [4, 5] {
            expect.extend([(2, y, 191), (3, y, 255), (4, y, 255), (5, y, 191)]);
        }
        assert_eq!(l, expect);
        // One pixel wide on row 3's centres: only row 3.
        let l: Vec<_> = WideLine::new(0, 896, 2048, 896, fx(1.0)).map(|p| p.y).collect();
        assert!(l.iter().all(|&y| y == 3) && l.len() == 8);
        assert_eq!(WideLine::new(5, 5, 5, 5, fx(3.0)).count(), 0);
        let far = WideLine::new(i32::MIN, 0, i32::MAX, 0, fx(1.0));
        assert!(far.len > 0); // clamped, no overflow (not iterated: 2^15 pixels)
    }

    #[test]
    fn the_row_walk_misses_no_covered_pixel() {
        for (a, b, w) in
            [((100, 200), (9000, 4000), 3.0), ((5000, 100), (400, 7000), 1.5), ((300, 300), (300, 6000), 6.0)]
        {
            let line = WideLine::new(a.0, a.1, b.0, b.1, fx(w));
            let walked: Vec<_> = line.clone().map(|p| (p.x, p.y)).collect();
            let mut brute = Vec::new();
            let mut probe = line.clone();
            for j in -8..48 {
                probe.row = j;
                for i in -8..48 {
                    if probe.coverage(i) > 0 {
                        brute.push((i as i32, j as i32));
                    }
                }
            }
            assert_eq!(walked, brute, "{a:?} {b:?} {w}");
        }
    }
}
