//! Span traversal: the covered pixels of a triangle, row by row, found by
//! walking each edge exactly — no pixel outside the triangle is visited.
//!
//! For pixel centre `X = 256 i + 128` on row `Y = 256 j + 128` an edge covers
//! the centre when `E + bias = 256 A i + K(j) >= 0`, with
//! `K(j) = 128 A + B Y + C + bias`. Solving for `i`:
//!
//! - a left edge (`A > 0`) bounds the row from the left:
//!   `i >= ceil(-K / 256A) = -floor(K / 256|A|)`;
//! - a right edge (`A < 0`) from the right: `i <= floor(K / 256|A|)`;
//! - a horizontal edge (`A = 0`) keeps or removes the whole row.
//!
//! A triangle is walked in two halves, split at its middle vertex: above
//! it the rows are bounded by the edges top–middle and top–bottom, below it
//! by middle–bottom and top–bottom (within each half the third edge cannot
//! cut the span: its line meets the triangle only at the halves' boundary).
//! On row `j` the bound of one edge is `floor(K'(j) / 256|A|)`, measured
//! from the box's left column (`K' = K + 256 A x0`), and from row to row
//! `K'` grows by `256 B`: a Bresenham-style walk with an integer quotient and
//! remainder (`q += dq; r += dr; if r >= den { r -= den; q += 1 }`). The
//! two divisions per edge that start the walk have small quotients (the
//! edge crosses its half's rows within the frame, and `|dq|` is the edge's
//! slope), so each is one multiplication by the edge's [`Reciprocal`] and a
//! remainder correction: no division instruction, a few additions per edge
//! and row, and exactly the result of the edge-function test of
//! [`TriangleSetup::covers`] (proven by the tests against it).

use crate::math::fixed_point::{SUBPIXEL_BITS, SUBPIXEL_HALF};
use crate::math::Reciprocal;
use crate::setup::{EdgeFunction, TriangleSetup};
use crate::target::PixelRect;

/// A run of covered pixels `x0..x1` on row `y` (frame coordinates).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Span {
    /// The row.
    pub y: i32,
    /// First covered column.
    pub x0: i32,
    /// One past the last covered column.
    pub x1: i32,
}

/// `floor(n / den)` for `den > 0` and a quotient below about 2^28 in
/// magnitude, by one multiplication and a remainder correction.
#[inline]
fn floor_div(n: i64, den: i64, recip: Reciprocal) -> (i64, i64) {
    let mut q = recip.mul_floor(n, 0);
    let mut r = n.wrapping_sub(q.wrapping_mul(den));
    // The estimate is within one of the quotient; the loop bound only
    // guards against inputs outside the documented range.
    for _ in 0..4 {
        if r < 0 {
            q -= 1;
            r += den;
        } else if r >= den {
            q += 1;
            r -= den;
        } else {
            break;
        }
    }
    (q, r)
}

/// One edge's column bound `floor(K'(j) / den)` on successive rows.
#[derive(Clone, Copy, Debug)]
struct EdgeWalk {
    q: i64,
    r: i64,
    den: i64,
    dq: i64,
    dr: i64,
}

impl EdgeWalk {
    /// The walk of `e` from row `j`, columns measured from `x0`.
    #[inline]
    fn new(e: &EdgeFunction, j: i32, x0: i32) -> Self {
        let y = ((j as i64) << SUBPIXEL_BITS) + SUBPIXEL_HALF as i64;
        let k = e.a * (SUBPIXEL_HALF as i64 + ((x0 as i64) << SUBPIXEL_BITS)) + e.b * y + e.c + e.bias;
        let den = e.a.abs() << SUBPIXEL_BITS;
        // den >= 256, so the reciprocal exists.
        let recip = Reciprocal::of(den as u64).unwrap_or(Reciprocal::ONE);
        let (q, r) = floor_div(k, den, recip);
        let (dq, dr) = floor_div(e.b << SUBPIXEL_BITS, den, recip);
        Self { q, r, den, dq, dr }
    }

    #[inline(always)]
    fn step(&mut self) {
        self.q += self.dq;
        self.r += self.dr;
        if self.r >= self.den {
            self.r -= self.den;
            self.q += 1;
        }
    }
}

/// The spans of a triangle, top to bottom, clipped to its bounding box.
///
/// Rows `j..split` are bounded by the upper short edge and the long edge,
/// rows `split..end` by the lower short edge and the long edge; the long
/// edge's walk continues across the split.
#[derive(Clone, Debug)]
pub struct Spans {
    j: i32,
    split: i32,
    end: i32,
    long: EdgeWalk,
    short: EdgeWalk,
    /// The lower short edge, walked from `split` (unused if there is none).
    lower: EdgeFunction,
    /// Whether the long edge bounds the rows from the left.
    long_left: bool,
    x0: i32,
    width: i64,
}

impl Spans {
    /// The spans of `t`.
    #[must_use]
    pub fn new<const N: usize>(t: &TriangleSetup<N>) -> Self {
        Self::within(t, &t.bbox())
    }

    /// The spans of `t` inside `clip` (e.g. one band of the frame the
    /// triangle was set up for): the walk starts at the first row of the
    /// overlap, so rows above it cost nothing.
    #[must_use]
    pub fn within<const N: usize>(t: &TriangleSetup<N>, clip: &PixelRect) -> Self {
        let b = t.bbox().intersect(clip);
        let v = t.vertices();
        // Vertices by y (ties by index, for a fixed order).
        let key = |k: usize| (v[k].y, k);
        let (mut top, mut mid, mut bot) = (0usize, 1usize, 2usize);
        if key(mid) < key(top) {
            core::mem::swap(&mut top, &mut mid);
        }
        if key(bot) < key(mid) {
            core::mem::swap(&mut mid, &mut bot);
        }
        if key(mid) < key(top) {
            core::mem::swap(&mut top, &mut mid);
        }
        // The edge joining vertices a and c is the one opposite the third.
        let edges = *t.edges();
        let (long, upper, lower) = (edges[3 - top - bot], edges[3 - top - mid], edges[3 - mid - bot]);
        // First row whose centre is at or below sub-pixel y.
        let row_at = |y: i32| (y + SUBPIXEL_HALF - 1) >> SUBPIXEL_BITS;
        let (ymid, ybot) = (v[mid].y, v[bot].y);
        let j = b.y0();
        // Rows at or below the middle vertex use the lower edge. A flat
        // bottom (y_mid = y_bot) is a bottom edge, which excludes its row:
        // the walk then ends above it.
        let last = if ybot > ymid { ((ybot - SUBPIXEL_HALF) >> SUBPIXEL_BITS) + 1 } else { row_at(ybot) };
        let end = b.y1().min(last);
        let mut split = if ybot > ymid { row_at(ymid).clamp(j, end) } else { end };
        let width = b.width() as i64;
        let (long_walk, short) = if j >= end || b.is_empty() {
            // Nothing to walk.
            let none = EdgeWalk { q: 0, r: 0, den: 1, dq: 0, dr: 0 };
            (none, none)
        } else {
            let short = if j < split {
                EdgeWalk::new(&upper, j, b.x0())
            } else {
                // Already below the middle vertex: no switch later.
                split = end;
                EdgeWalk::new(&lower, j, b.x0())
            };
            (EdgeWalk::new(&long, j, b.x0()), short)
        };
        Self { j, split, end, long: long_walk, short, lower, long_left: long.a > 0, x0: b.x0(), width }
    }
}

impl Spans {
    /// Calls `f` for every span, top to bottom: the same spans as the
    /// iterator, with the walk's state kept in registers.
    #[inline(always)]
    pub fn for_each_span(mut self, mut f: impl FnMut(Span)) {
        let (mut l, mut r) = if self.long_left { (self.long, self.short) } else { (self.short, self.long) };
        let mut j = self.j;
        while j < self.end {
            if j == self.split {
                let lower = EdgeWalk::new(&self.lower, j, self.x0);
                if self.long_left {
                    r = lower;
                } else {
                    l = lower;
                }
            }
            let lo = (-l.q).max(0);
            let hi = r.q.min(self.width - 1);
            l.step();
            r.step();
            if lo <= hi {
                // lo and hi lie within the bounding box, which fits i32.
                f(Span { y: j, x0: self.x0 + lo as i32, x1: self.x0 + hi as i32 + 1 });
            }
            j += 1;
        }
        self.j = j;
    }
}

impl Iterator for Spans {
    type Item = Span;

    #[inline]
    fn next(&mut self) -> Option<Span> {
        while self.j < self.end {
            if self.j == self.split && self.j < self.end {
                self.short = EdgeWalk::new(&self.lower, self.j, self.x0);
            }
            let j = self.j;
            let (l, r) = if self.long_left { (&self.long, &self.short) } else { (&self.short, &self.long) };
            // Columns relative to the box: lo..=hi within 0..width.
            let lo = (-l.q).max(0);
            let hi = r.q.min(self.width - 1);
            self.long.step();
            self.short.step();
            self.j += 1;
            if lo <= hi {
                // lo and hi lie within the bounding box, which fits i32.
                return Some(Span { y: j, x0: self.x0 + lo as i32, x1: self.x0 + hi as i32 + 1 });
            }
        }
        None
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::setup::{CullMode, FrontFace, WindowVertex};
    use crate::target::Depth;

    fn setup(p: [(i32, i32); 3], clip: PixelRect) -> Option<TriangleSetup<0>> {
        let v = p.map(|(x, y)| WindowVertex::new(x, y, Depth::NEAR, []));
        TriangleSetup::new(v, [], CullMode::None, FrontFace::Ccw, &clip)
    }

    /// Spans must equal the brute-force edge-function test on every pixel.
    pub(crate) fn check_against_reference(t: &TriangleSetup<0>) {
        let b = t.bbox();
        let mut covered = std::vec![false; (b.width() * b.height()) as usize];
        let mut by_callback = std::vec::Vec::new();
        Spans::new(t).for_each_span(|s| by_callback.push(s));
        assert_eq!(by_callback, Spans::new(t).collect::<std::vec::Vec<_>>());
        for s in Spans::new(t) {
            assert!(s.x0 < s.x1 && s.x0 >= b.x0() && s.x1 <= b.x1());
            for x in s.x0..s.x1 {
                let k = ((s.y - b.y0()) as u32 * b.width() + (x - b.x0()) as u32) as usize;
                assert!(!covered[k], "pixel ({x}, {}) in two spans", s.y);
                covered[k] = true;
            }
        }
        for j in b.y0()..b.y1() {
            for i in b.x0()..b.x1() {
                let k = ((j - b.y0()) as u32 * b.width() + (i - b.x0()) as u32) as usize;
                assert_eq!(covered[k], t.covers(i, j), "pixel ({i}, {j}) of {:?}", t.vertices().map(|v| (v.x, v.y)));
            }
        }
    }

    #[test]
    fn spans_match_edge_functions() {
        let clip = PixelRect::new(-64, -64, 64, 64).unwrap();
        let mut s = 0x1234_5678u32;
        let mut rnd = |m: i32| {
            s ^= s << 13;
            s ^= s >> 17;
            s ^= s << 5;
            (s % (2 * m as u32)) as i32 - m
        };
        for _ in 0..3000 {
            let scale = [256, 2048, 16384][(rnd(3) + 3) as usize % 3];
            let p = [(rnd(scale), rnd(scale)), (rnd(scale), rnd(scale)), (rnd(scale), rnd(scale))];
            if let Some(t) = setup(p, clip) {
                check_against_reference(&t);
            }
        }
        // Axis-aligned and on-centre cases, where the fill rule decides.
        let c = |i: i32| i * 256 + 128;
        for p in [
            [(c(0), c(0)), (c(4), c(0)), (c(0), c(4))],
            [(c(4), c(0)), (c(4), c(4)), (c(0), c(4))],
            [(c(0), c(0)), (c(4), c(4)), (c(0), c(8))],
            [(0, 0), (2560, 1), (1, 2560)],
        ] {
            check_against_reference(&setup(p, clip).unwrap());
        }
    }

    #[test]
    fn spans_within_a_band_equal_the_full_spans_of_that_band() {
        let clip = PixelRect::new(0, 0, 64, 64).unwrap();
        let t = setup([(300, 200), (15000, 3000), (4000, 16000)], clip).unwrap();
        let all: std::vec::Vec<Span> = Spans::new(&t).collect();
        for (y0, y1) in [(0, 7), (7, 14), (20, 21), (50, 64), (60, 100)] {
            let band = PixelRect::new(-10, y0, 100, y1).unwrap();
            let part: std::vec::Vec<Span> = Spans::within(&t, &band).collect();
            let expect: std::vec::Vec<Span> = all.iter().copied().filter(|s| s.y >= y0 && s.y < y1).collect();
            assert_eq!(part, expect);
        }
    }

    #[test]
    fn a_large_thin_triangle_visits_few_pixels() {
        let clip = PixelRect::new(0, 0, 4096, 4096).unwrap();
        let t = setup([(0, 0), (4000 * 256, 4000 * 256 + 300), (4000 * 256, 4000 * 256 + 900)], clip).unwrap();
        let visited: u32 = Spans::new(&t).map(|s| (s.x1 - s.x0) as u32).sum();
        assert!(visited < 10_000, "{visited}"); // the bounding box has 16 million pixels
        check_against_reference(
            &setup([(0, 0), (40 * 256, 40 * 256 + 300), (40 * 256, 40 * 256 + 900)], clip).unwrap(),
        );
    }
}
