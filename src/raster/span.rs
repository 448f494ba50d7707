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

/// The rows `j..end` of one half with its left and right edges.
#[derive(Clone, Copy, Debug)]
struct Half {
    j: i32,
    end: i32,
    left: EdgeWalk,
    right: EdgeWalk,
}

/// The spans of a triangle, top to bottom, clipped to its bounding box.
#[derive(Clone, Debug)]
pub struct Spans {
    halves: [Option<Half>; 2],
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
        let mut order = [0usize, 1, 2];
        order.sort_unstable_by_key(|&k| (v[k].y, k));
        let [top, mid, bot] = order;
        // The edge joining vertices a and b is the one opposite the third.
        let edge = |a: usize, c: usize| &t.edges()[3 - a - c];
        // First row whose centre is at or below sub-pixel y.
        let row_at = |y: i32| (y + SUBPIXEL_HALF - 1) >> SUBPIXEL_BITS;
        let (ytop, ymid, ybot) = (v[top].y, v[mid].y, v[bot].y);
        let last = ((ybot - SUBPIXEL_HALF) >> SUBPIXEL_BITS) + 1;
        let half = |from: i32, to: i32, e1: &EdgeFunction, e2: &EdgeFunction| -> Option<Half> {
            let (j, end) = (from.max(b.y0()), to.min(b.y1()));
            if j >= end || b.is_empty() {
                return None;
            }
            let (l, r) = if e1.a > 0 { (e1, e2) } else { (e2, e1) };
            Some(Half { j, end, left: EdgeWalk::new(l, j, b.x0()), right: EdgeWalk::new(r, j, b.x0()) })
        };
        let split = row_at(ymid);
        let upper = if ymid > ytop { half(row_at(ytop), split, edge(top, mid), edge(top, bot)) } else { None };
        let lower = if ybot > ymid { half(split, last, edge(mid, bot), edge(top, bot)) } else { None };
        Self { halves: [upper, lower], x0: b.x0(), width: b.width() as i64 }
    }
}

impl Iterator for Spans {
    type Item = Span;

    fn next(&mut self) -> Option<Span> {
        for half in self.halves.iter_mut() {
            let Some(h) = half else { continue };
            while h.j < h.end {
                let j = h.j;
                // Columns relative to the box: lo..=hi within 0..width.
                let lo = (-h.left.q).max(0);
                let hi = h.right.q.min(self.width - 1);
                h.left.step();
                h.right.step();
                h.j += 1;
                if lo <= hi {
                    // lo and hi lie within the bounding box, which fits i32.
                    return Some(Span { y: j, x0: self.x0 + lo as i32, x1: self.x0 + hi as i32 + 1 });
                }
            }
            *half = None;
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
