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
//! remainder (`q += dq; r += dr; if r >= den { r -= den; q += 1 }`): a few
//! additions per edge and row, and exactly the result of the edge-function
//! test of [`TriangleSetup::covers`] (proven by the tests against it).
//!
//! The two divisions per edge that start the walk are 32-bit for triangles
//! within [`WALK32_EXTENT`] pixels (all of a mesh's small triangles; the
//! walk then steps in `i32` too), and otherwise 64-bit with small quotients
//! (the edge crosses its half's rows within the frame, and `|dq|` is the
//! edge's slope), each one multiplication by the edge's [`Reciprocal`] and
//! a remainder correction. Measured: with the 32-bit walk, scanning the
//! boxes of small triangles instead (tried up to 12-pixel extents) no
//! longer pays on a Cortex-M4 or on x86-64.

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

/// One edge's column bound `floor(K'(j) / den)` on successive rows, in
/// `T` (`i64` for any triangle, `i32` for one within [`WALK32_EXTENT`]).
#[derive(Clone, Copy, Debug)]
struct EdgeWalk<T> {
    q: T,
    r: T,
    den: T,
    dq: T,
    dr: T,
}

/// An edge function as a walk in `T` reads it: `A`, `B` and `C + bias`.
/// The walk keeps the lower short edge in this form until it reaches it
/// (in `i32`, 12 bytes where the [`EdgeFunction`] is 32).
#[derive(Clone, Copy, Debug)]
struct WalkEdge<T> {
    a: T,
    b: T,
    c: T,
}

/// The integer an edge walk steps in.
trait WalkInt:
    Copy + Ord + core::ops::Add<Output = Self> + core::ops::Sub<Output = Self> + core::ops::Neg<Output = Self>
{
    const ZERO: Self;
    const ONE: Self;
    /// `v`, which the caller has proven in range.
    fn narrow(v: i64) -> Self;
    /// The value, widened.
    fn widen(self) -> i64;
    /// `(floor(n / den), n mod den)` for `den > 0` (any result for others,
    /// which no walk reads).
    fn floor_div(n: i64, den: i64) -> (Self, Self);
    /// The value as an `i32` (a column offset inside the box).
    fn to_i32(self) -> i32;
    /// `e` as the walk reads it; its values the caller has proven in range.
    #[inline(always)]
    fn edge(e: &EdgeFunction) -> WalkEdge<Self> {
        WalkEdge { a: Self::narrow(e.a), b: Self::narrow(e.b), c: Self::narrow(e.c + e.bias) }
    }
    /// `A x + B y + C + bias`, which the caller has proven in range.
    #[inline(always)]
    fn edge_at(e: &WalkEdge<Self>, x: i64, y: i64) -> i64 {
        e.a.widen() * x + e.b.widen() * y + e.c.widen()
    }
}

impl WalkInt for i64 {
    const ZERO: Self = 0;
    const ONE: Self = 1;
    #[inline(always)]
    fn narrow(v: i64) -> Self {
        v
    }
    #[inline(always)]
    fn widen(self) -> i64 {
        self
    }
    #[inline(always)]
    fn floor_div(n: i64, den: i64) -> (Self, Self) {
        // den >= 256 for every edge a walk reads, so the reciprocal exists.
        floor_div(n, den, Reciprocal::of(den as u64).unwrap_or(Reciprocal::ONE))
    }
    #[inline(always)]
    fn to_i32(self) -> i32 {
        self as i32
    }
}

impl WalkInt for i32 {
    const ZERO: Self = 0;
    const ONE: Self = 1;
    #[inline(always)]
    fn narrow(v: i64) -> Self {
        v as i32
    }
    #[inline(always)]
    fn widen(self) -> i64 {
        self as i64
    }
    #[inline(always)]
    fn floor_div(n: i64, den: i64) -> (Self, Self) {
        // One hardware division on cores that have it (a 64-bit quotient
        // by reciprocal is a dozen multiplications on a 32-bit core).
        let (n, den) = (n as i32, (den as i32).max(1));
        (n.div_euclid(den), n.rem_euclid(den))
    }
    #[inline(always)]
    fn to_i32(self) -> i32 {
        self
    }
    /// The low words: `C + bias` modulo 2^32, where `edge_at` needs no
    /// more.
    #[inline(always)]
    fn edge(e: &EdgeFunction) -> WalkEdge<Self> {
        WalkEdge { a: e.a as i32, b: e.b as i32, c: (e.c as i32).wrapping_add(e.bias as i32) }
    }
    /// In wrapping `i32` arithmetic: every operation is exact modulo 2^32,
    /// and the value (a walk's start, below 2^30 in magnitude; see
    /// [`WALK32_EXTENT`]) fits, so the low words give it exactly, with one
    /// 32-bit multiply a product where the `i64` form took three on a
    /// 32-bit core.
    #[inline(always)]
    fn edge_at(e: &WalkEdge<Self>, x: i64, y: i64) -> i64 {
        e.a.wrapping_mul(x as i32).wrapping_add(e.b.wrapping_mul(y as i32)).wrapping_add(e.c) as i64
    }
}

impl<T: WalkInt> EdgeWalk<T> {
    const NONE: Self = Self { q: T::ZERO, r: T::ZERO, den: T::ONE, dq: T::ZERO, dr: T::ZERO };

    /// The walk of `e` from row `j`, columns measured from `x0`.
    #[inline]
    fn new(e: &WalkEdge<T>, j: i32, x0: i32) -> Self {
        let y = ((j as i64) << SUBPIXEL_BITS) + SUBPIXEL_HALF as i64;
        let k = T::edge_at(e, SUBPIXEL_HALF as i64 + ((x0 as i64) << SUBPIXEL_BITS), y);
        let den = e.a.widen().abs() << SUBPIXEL_BITS;
        let (q, r) = T::floor_div(k, den);
        let (dq, dr) = T::floor_div(e.b.widen() << SUBPIXEL_BITS, den);
        Self { q, r, den: T::narrow(den), dq, dr }
    }

    #[inline(always)]
    fn step(&mut self) {
        self.q = self.q + self.dq;
        self.r = self.r + self.dr;
        if self.r >= self.den {
            self.r = self.r - self.den;
            self.q = self.q + T::ONE;
        }
    }
}

/// The spans of a triangle, top to bottom, clipped to its bounding box.
///
/// Found by walking each edge exactly (see the [module docs](self)),
/// visiting only covered pixels; in `i32` with one division per walk start
/// for triangles within [`WALK32_EXTENT`] pixels, in `i64` (division by
/// reciprocal) beyond. Both give the edge-function test at every pixel
/// centre (tested against it and against each other).
#[derive(Clone, Debug)]
pub struct Spans {
    kind: Traversal,
}

/// How a [`Spans`] finds its rows' spans.
#[derive(Clone, Debug)]
enum Traversal {
    Walk(EdgeSpans<i64>),
    Walk32(EdgeSpans<i32>),
}

/// Largest vertex extent, in pixels, of a triangle walked in `i32` (see
/// [`Spans`]). With extents `E <= 2^14` sub-pixels, `|A|, |B| <= E`; the
/// walk's start `|K'| <= |A| (E + 256) + |B| (E + 256) + 1 < 2^30`, its
/// denominator `256 |A| <= 2^22`, and its quotient moves by at most
/// `|B| <= 2^14` columns per row over at most 65 rows: every value stays
/// below `2^23` in magnitude.
pub const WALK32_EXTENT: i32 = 64;

/// The edge walk of a triangle: rows `j..split` are bounded by the upper
/// short edge and the long edge, rows `split..end` by the lower short edge
/// and the long edge; the long edge's walk continues across the split.
#[derive(Clone, Debug)]
struct EdgeSpans<T> {
    j: i32,
    split: i32,
    end: i32,
    long: EdgeWalk<T>,
    short: EdgeWalk<T>,
    /// The lower short edge, walked from `split` (unused if there is none).
    lower: WalkEdge<T>,
    /// Whether the long edge bounds the rows from the left.
    long_left: bool,
    x0: i32,
    width: T,
}

impl Spans {
    /// The spans of `t`.
    #[must_use]
    pub fn new<const N: usize>(t: &TriangleSetup<N>) -> Self {
        Self::within(t, &t.bbox())
    }

    /// The spans of `t` inside `clip` (e.g. one band of the frame the
    /// triangle was set up for): the traversal starts at the first row of
    /// the overlap, so rows above it cost nothing.
    #[must_use]
    pub fn within<const N: usize>(t: &TriangleSetup<N>, clip: &PixelRect) -> Self {
        let b = t.bbox().intersect(clip);
        let kind = if Self::walks_in_i32(t) {
            Traversal::Walk32(EdgeSpans::new(t, &b))
        } else {
            Traversal::Walk(EdgeSpans::new(t, &b))
        };
        Self { kind }
    }

    /// Whether `t` is walked in `i32`: within [`WALK32_EXTENT`] pixels.
    #[inline(always)]
    fn walks_in_i32<const N: usize>(t: &TriangleSetup<N>) -> bool {
        t.vertex_extent() <= WALK32_EXTENT as u32
    }

    /// [`within`](Self::within) always by the edge walk (to test the two
    /// traversals against each other).
    #[cfg(test)]
    fn walked<const N: usize>(t: &TriangleSetup<N>, clip: &PixelRect) -> Self {
        Self { kind: Traversal::Walk(EdgeSpans::new(t, &t.bbox().intersect(clip))) }
    }

    /// [`within`](Self::within) by the `i32` edge walk (for `t` within
    /// [`WALK32_EXTENT`]).
    #[cfg(test)]
    fn walked32<const N: usize>(t: &TriangleSetup<N>, clip: &PixelRect) -> Self {
        Self { kind: Traversal::Walk32(EdgeSpans::new(t, &t.bbox().intersect(clip))) }
    }

    /// Calls `f` for every span, top to bottom (the iterator's spans).
    #[inline(always)]
    pub fn for_each_span(self, f: impl FnMut(Span)) {
        self.for_each_span_walked(false, f);
    }

    /// [`for_each_span`](Self::for_each_span), with the `i32` walk's row
    /// step inlined into the loop when `inline` (a constant of the caller:
    /// for span loops with little work per span, where the call is a large
    /// part of it) and on every 64-bit target.
    ///
    /// On 64-bit targets the walk is also moved into a local of its own
    /// whose address never escapes (its switch to the lower edge returns
    /// the new walk by value), so its fields stay in registers: host,
    /// alternating profile loops, many-small -10 to -14 % and the sphere
    /// -8 % in time, with 5 % more instructions. On the Cortex-M4 the same
    /// form cost +9 % (the sphere) and +14 % (many-small), and inlining the
    /// step into every loop 6 KB of flash and 1 % on the textured scenes,
    /// so 32-bit targets step the walk in place.
    #[inline(always)]
    pub(crate) fn for_each_span_walked(self, inline: bool, f: impl FnMut(Span)) {
        #[cfg(target_pointer_width = "64")]
        {
            let _ = inline;
            let (mut w32, mut w64) = (None, None);
            match self.kind {
                Traversal::Walk32(w) => w32 = Some(w),
                Traversal::Walk(w) => w64 = Some(w),
            }
            Self::walk_locals(&mut w32, &mut w64, f);
        }
        #[cfg(not(target_pointer_width = "64"))]
        self.walk_in_place(inline, f);
    }

    /// [`within`](Self::within)`(t, clip)` walked by
    /// [`for_each_span_walked`](Self::for_each_span_walked)`(inline, f)`. On
    /// 64-bit targets three things keep the walk out of memory:
    /// - it goes from its constructor straight into the loop's locals,
    ///   without the move out of a `Spans` (host callgrind: many-small
    ///   -1.8 % instructions, the sphere -0.6 %; time within the noise);
    /// - the constructor is inline (returned, the `i32` walk was read back
    ///   in wider loads than its stores, a store-forwarding stall: about
    ///   2 % of the many-small frame in `perf`);
    /// - [`walk_locals`](Self::walk_locals) borrows the locals (moved into
    ///   it, the unused `i64` walk was a 136-byte `memcpy` per triangle).
    ///
    /// The last two together: callgrind many-small -5.9 %, the sphere
    /// -1.5 %; in alternating profile loops the sphere -1 %, many-small
    /// unchanged.
    #[inline(always)]
    pub(crate) fn walk_within<const N: usize>(
        t: &TriangleSetup<N>,
        clip: &PixelRect,
        inline: bool,
        f: impl FnMut(Span),
    ) {
        #[cfg(target_pointer_width = "64")]
        {
            let _ = inline;
            let b = t.bbox().intersect(clip);
            let (mut w32, mut w64) = (None, None);
            if Self::walks_in_i32(t) {
                w32 = Some(EdgeSpans::new(t, &b));
            } else {
                w64 = Some(EdgeSpans::new(t, &b));
            }
            Self::walk_locals(&mut w32, &mut w64, f);
        }
        #[cfg(not(target_pointer_width = "64"))]
        Self::within(t, clip).walk_in_place(inline, f);
    }

    /// The 64-bit targets' walk: the walk in a local of its own (see
    /// [`for_each_span_walked`](Self::for_each_span_walked)).
    #[cfg(target_pointer_width = "64")]
    #[inline(always)]
    fn walk_locals(w32: &mut Option<EdgeSpans<i32>>, w64: &mut Option<EdgeSpans<i64>>, mut f: impl FnMut(Span)) {
        // One call site of `f`: the span loop it holds is compiled once.
        loop {
            let span = match (&mut *w32, &mut *w64) {
                (Some(w), _) => w.next_inline(),
                (None, Some(w)) => w.next(),
                (None, None) => None,
            };
            match span {
                Some(span) => f(span),
                None => break,
            }
        }
    }

    /// The 32-bit targets' walk, stepped in place.
    #[cfg(not(target_pointer_width = "64"))]
    #[inline(always)]
    fn walk_in_place(self, inline: bool, mut f: impl FnMut(Span)) {
        let mut this = self;
        // Stepped in place: `for span in self` moved the walk into the
        // loop's iterator, a `memcpy` call per triangle.
        loop {
            let span = match &mut this.kind {
                Traversal::Walk32(w) if inline => w.next_inline(),
                Traversal::Walk32(w) => w.next(),
                Traversal::Walk(w) => w.next(),
            };
            match span {
                Some(span) => f(span),
                None => break,
            }
        }
    }
}

impl Iterator for Spans {
    type Item = Span;

    #[inline(always)]
    fn next(&mut self) -> Option<Span> {
        match &mut self.kind {
            Traversal::Walk32(w) => w.next(),
            Traversal::Walk(w) => w.next(),
        }
    }
}

impl<T: WalkInt> EdgeSpans<T> {
    /// The walk of `t` over `b` (inside its bounding box). Inline on 64-bit
    /// targets (see [`Spans::walk_within`]).
    #[cfg_attr(target_pointer_width = "64", inline(always))]
    fn new<const N: usize>(t: &TriangleSetup<N>, b: &PixelRect) -> Self {
        let b = *b;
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
        let edges = t.edges();
        let (long, upper, lower) = (&edges[3 - top - bot], &edges[3 - top - mid], T::edge(&edges[3 - mid - bot]));
        // First row whose centre is at or below sub-pixel y.
        let row_at = |y: i32| (y + SUBPIXEL_HALF - 1) >> SUBPIXEL_BITS;
        let (ymid, ybot) = (v[mid].y, v[bot].y);
        let j = b.y0();
        // Rows at or below the middle vertex use the lower edge. A flat
        // bottom (y_mid = y_bot) is a bottom edge, which excludes its row:
        // the walk then ends above it.
        let last = if ybot > ymid { ((ybot - SUBPIXEL_HALF) >> SUBPIXEL_BITS) + 1 } else { row_at(ybot) };
        // Never above the first row (an empty overlap walks nothing).
        let end = b.y1().min(last).max(j);
        let mut split = if ybot > ymid { row_at(ymid).clamp(j, end) } else { end };
        let width = T::narrow(b.width() as i64);
        let (long_walk, short) = if j >= end || b.is_empty() {
            // Nothing to walk.
            (EdgeWalk::NONE, EdgeWalk::NONE)
        } else {
            let short = if j < split {
                EdgeWalk::new(&T::edge(upper), j, b.x0())
            } else {
                // Already below the middle vertex: no switch later.
                split = end;
                EdgeWalk::new(&lower, j, b.x0())
            };
            (EdgeWalk::new(&T::edge(long), j, b.x0()), short)
        };
        Self { j, split, end, long: long_walk, short, lower, long_left: long.a > 0, x0: b.x0(), width }
    }
}

impl<T: WalkInt> EdgeSpans<T> {
    // Out of line, and the switch to the lower edge in a function of its
    // own: inlined, the compiler hoisted part of that once-per-triangle
    // setup into every call (measured: 3.5% of the host gouraud frame).
    #[inline(never)]
    fn next(&mut self) -> Option<Span> {
        self.next_inline()
    }

    /// [`next`](Self::next), inline.
    #[inline(always)]
    fn next_inline(&mut self) -> Option<Span> {
        while self.j < self.end {
            if self.j == self.split {
                // By value on 64-bit targets (see `for_each_span_walked`).
                #[cfg(target_pointer_width = "64")]
                {
                    self.short = EdgeWalk::lower_at(self.lower, self.j, self.x0);
                }
                #[cfg(not(target_pointer_width = "64"))]
                self.switch_to_lower();
            }
            let j = self.j;
            let (l, r) = if self.long_left { (&self.long, &self.short) } else { (&self.short, &self.long) };
            // Columns relative to the box: lo..=hi within 0..width.
            let lo = (-l.q).max(T::ZERO);
            let hi = r.q.min(self.width - T::ONE);
            self.long.step();
            self.short.step();
            self.j += 1;
            if lo <= hi {
                // lo and hi lie within the bounding box, which fits i32.
                return Some(Span { y: j, x0: self.x0 + lo.to_i32(), x1: self.x0 + hi.to_i32() + 1 });
            }
        }
        None
    }
}

impl<T: WalkInt> EdgeSpans<T> {
    /// Continues the short side along the lower edge from row `j`, in
    /// place (32-bit targets).
    #[cold]
    #[inline(never)]
    #[cfg(not(target_pointer_width = "64"))]
    fn switch_to_lower(&mut self) {
        self.short = EdgeWalk::new(&self.lower, self.j, self.x0);
    }
}

impl<T: WalkInt> EdgeWalk<T> {
    /// The short side's walk along the lower edge from row `j`, by value
    /// (64-bit targets): taking no reference to the walk lets its fields
    /// stay in registers. Out of line: it runs once per triangle.
    #[cold]
    #[inline(never)]
    #[cfg(target_pointer_width = "64")]
    fn lower_at(lower: WalkEdge<T>, j: i32, x0: i32) -> Self {
        Self::new(&lower, j, x0)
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

    /// Whether the spans are walked in `i32`.
    fn is_walk32(s: &Spans) -> bool {
        matches!(s.kind, Traversal::Walk32(_))
    }

    #[test]
    fn both_walks_agree() {
        let clip = PixelRect::new(-80, -80, 80, 80).unwrap();
        let mut s = 0x0bad_cafeu32;
        let mut rnd = |m: i32| {
            s ^= s << 13;
            s ^= s >> 17;
            s ^= s << 5;
            (s % (2 * m as u32 + 1)) as i32 - m
        };
        let (mut walked32, mut walked) = (0, 0);
        for _ in 0..6000 {
            // Extents below, around and above the threshold, anywhere in
            // the clip.
            let r = [2 * 256, 12 * 256, WALK32_EXTENT * 128, WALK32_EXTENT * 256][(rnd(2) + 2) as usize % 4];
            let (cx, cy) = (rnd(60 * 256), rnd(60 * 256));
            let p = [0; 3].map(|_| (cx + rnd(r), cy + rnd(r)));
            let Some(t) = setup(p, clip) else { continue };
            let (xs, ys) = (t.vertices().map(|v| v.x), t.vertices().map(|v| v.y));
            let span_of = |c: [i32; 3]| c.iter().max().unwrap() - c.iter().min().unwrap();
            let e = span_of(xs).max(span_of(ys));
            assert_eq!(t.vertex_extent() as i32, ((e + 255) >> 8).min(255), "{p:?}");
            for band in [clip, PixelRect::new(-80, cy >> 8, 80, (cy >> 8) + 3).unwrap()] {
                let fast = Spans::within(&t, &band);
                if is_walk32(&fast) {
                    walked32 += 1;
                } else {
                    walked += 1;
                }
                let a: std::vec::Vec<Span> = fast.collect();
                let b: std::vec::Vec<Span> = Spans::walked(&t, &band).collect();
                assert_eq!(a, b, "{p:?} {band:?}");
                if t.vertex_extent() <= WALK32_EXTENT as u32 {
                    let c: std::vec::Vec<Span> = Spans::walked32(&t, &band).collect();
                    assert_eq!(c, b, "{p:?} {band:?}");
                }
            }
            check_against_reference(&t);
        }
        assert!(walked32 > 1000 && walked > 100, "{walked32} {walked}");
        // Slivers at the i32 walk's largest extent: the largest edge values,
        // the steepest and the flattest edges it takes.
        let m = WALK32_EXTENT * 256;
        for p in [
            [(0, 0), (m, 1), (1, m)],
            [(-m / 2, -m / 2), (m / 2, -m / 2 + 1), (-m / 2 + 1, m / 2)],
            [(0, 0), (m, m), (m - 1, m)],
            [(0, 0), (600, m), (0, m)],
            [(-40 * 256, 0), (-40 * 256 + m, 3), (-40 * 256 + m / 2, m / 3)],
        ] {
            let t = setup(p, clip).expect("covers pixels");
            assert!(t.vertex_extent() == WALK32_EXTENT as u32 && is_walk32(&Spans::new(&t)), "{p:?}");
            let c: std::vec::Vec<Span> = Spans::walked32(&t, &clip).collect();
            assert_eq!(c, Spans::walked(&t, &clip).collect::<std::vec::Vec<Span>>(), "{p:?}");
            check_against_reference(&t);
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
