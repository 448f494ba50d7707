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
//! From one row to the next `K` grows by `256 B`. Measured from the bounding
//! box's left column `x0`, `K' = K + 256 A x0`, the bound is
//! `floor(K' / 256|A|)` — and only values within a few columns of the box
//! matter, so `K'` is clamped to `+-(width + 2) 256|A|` and divided by one
//! multiplication with the edge's [`Reciprocal`] (relative error < 2^-30,
//! so the quotient is off by at most one) and one remainder correction. No
//! division instruction, three reciprocals per triangle, a handful of
//! integer operations per edge and row, and exactly the result of the
//! edge-function test of [`TriangleSetup::covers`] (proven by the tests
//! against it).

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

/// One edge's column bound for successive rows: `floor(K'(j) / den)`.
#[derive(Clone, Copy, Debug)]
struct EdgeWalker {
    k: i64,
    dk: i64,
    den: i64,
    recip: Reciprocal,
    limit: i64,
    left: bool,
}

impl EdgeWalker {
    fn new(e: &EdgeFunction, k: i64, x0: i32, width: i64) -> Self {
        let den = e.a.abs() << SUBPIXEL_BITS;
        Self {
            k: k + (e.a << SUBPIXEL_BITS) * x0 as i64,
            dk: e.b << SUBPIXEL_BITS,
            den,
            // den >= 256, so the reciprocal exists.
            recip: Reciprocal::of(den as u64).unwrap_or(Reciprocal::ONE),
            limit: (width + 2) * den,
            left: e.a > 0,
        }
    }

    /// `floor(K' / den)` clamped to about `+-(width + 2)`, then the row step.
    #[inline]
    fn bound_and_step(&mut self) -> i64 {
        let k = self.k.clamp(-self.limit, self.limit);
        let mut q = self.recip.mul_floor(k, 0);
        let r = k - q * self.den;
        if r < 0 {
            q -= 1;
        } else if r >= self.den {
            q += 1;
        }
        self.k += self.dk;
        q
    }
}

/// The spans of a triangle, top to bottom, clipped to its bounding box.
#[derive(Clone, Debug)]
pub struct Spans {
    walkers: heapless::Vec<EdgeWalker, 3>,
    horizontal: Option<EdgeFunction>,
    j: i32,
    j1: i32,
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
        let y = ((b.y0() as i64) << SUBPIXEL_BITS) + SUBPIXEL_HALF as i64;
        let mut walkers = heapless::Vec::new();
        let mut horizontal = None;
        let width = b.width() as i64;
        for e in t.edges() {
            if e.a == 0 {
                horizontal = Some(*e);
            } else {
                let k = e.a * SUBPIXEL_HALF as i64 + e.b * y + e.c + e.bias;
                let _ = walkers.push(EdgeWalker::new(e, k, b.x0(), width)); // at most 3 edges
            }
        }
        Self { walkers, horizontal, j: b.y0(), j1: b.y1(), x0: b.x0(), width }
    }
}

impl Iterator for Spans {
    type Item = Span;

    fn next(&mut self) -> Option<Span> {
        while self.j < self.j1 {
            let j = self.j;
            // Columns relative to the box: lo..=hi within 0..width.
            let (mut lo, mut hi) = (0i64, self.width - 1);
            for w in &mut self.walkers {
                let q = w.bound_and_step();
                if w.left {
                    lo = lo.max(-q);
                } else {
                    hi = hi.min(q);
                }
            }
            self.j += 1;
            if let Some(h) = &self.horizontal {
                let y = ((j as i64) << SUBPIXEL_BITS) + SUBPIXEL_HALF as i64;
                if h.b * y + h.c + h.bias < 0 {
                    continue;
                }
            }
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
