//! The filter engine shared by convolution ([`Kernel`](super::Kernel)) and
//! supersampling resolves: an integer-weighted sum over a neighbourhood of
//! source pixels, divided once with exact rounding.
//!
//! Output pixel `(x, y)` reads source columns `step_x x + first_x + u` and
//! rows `step_y y + first_y + t` (`step` 1 for convolution, the grid size
//! `k` for a resolve from a `k x k` supersampled image), each clamped into
//! the source's area — edge pixels are repeated outwards (see
//! [`Kernel`](super::Kernel#edges)).
//!
//! A separable filter runs vertically first, over a chunk of at most
//! [`CHUNK`] source columns on the stack (1 KiB), then horizontally: `t + u`
//! multiplications per output pixel instead of `t u`, no scratch memory from
//! the caller, and — because the column sums are kept exact and the one
//! division comes last — exactly the result of the full two-dimensional sum
//! (tested).
//!
//! # Ranges
//! Channels are below 2^16 and the weights' absolute sums multiply to at
//! most [`MAX_WEIGHT`], so every sum stays below 2^30 in magnitude: `i32`
//! accumulators, and a numerator [`RoundingDivisor`] accepts.

use super::divisor::RoundingDivisor;
use super::PixelChannels;
use crate::target::Surface;

/// Source columns a separable pass keeps on the stack at once.
pub(crate) const CHUNK: usize = 64;

/// Most taps along one axis (a tent over a 4 x 4 grid has 8).
pub(crate) const MAX_TAPS: usize = 8;

/// The largest sum of absolute weights (product of the two axes' sums for
/// a separable filter).
pub(crate) const MAX_WEIGHT: u32 = 1 << 14;

/// The readable part of a filter source, `x0..x1` by `y0..y1` in the
/// source's own coordinates (non-empty).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) struct Area {
    pub x0: i32,
    pub y0: i32,
    pub x1: i32,
    pub y1: i32,
}

/// A grid of pixels a filter reads.
pub(crate) trait FilterSource {
    /// The pixel format.
    type Pixel: PixelChannels;
    /// Where reads may go (reads are clamped into it).
    fn area(&self) -> Area;
    /// The channels of the pixels `x0 + c` (clamped into the area) of row
    /// `y` (inside the area), for `c` in `0..out.len()`.
    fn read_row(&self, y: i32, x0: i32, out: &mut [[u16; 4]]);
    /// Adds `w` times the channels of the pixels `x0 + c` of row `y` (as
    /// [`read_row`](Self::read_row)) to `acc[c]`.
    fn accumulate_row(&self, y: i32, x0: i32, w: i32, acc: &mut [[i32; 4]]);
}

/// Adds `w` times the channels of each pixel of `src` to `acc`, pairwise.
#[inline(always)]
pub(crate) fn accumulate<P: PixelChannels>(src: &[P], w: i32, acc: &mut [[i32; 4]]) {
    for (a, p) in acc.iter_mut().zip(src) {
        let c = p.to_channels();
        for ch in 0..P::COUNT {
            a[ch] += w * c[ch] as i32;
        }
    }
}

impl<P: PixelChannels> FilterSource for Surface<'_, P> {
    type Pixel = P;
    fn area(&self) -> Area {
        let r = self.rect();
        Area { x0: r.x0(), y0: r.y0(), x1: r.x1(), y1: r.y1() }
    }
    #[inline]
    fn read_row(&self, y: i32, x0: i32, out: &mut [[u16; 4]]) {
        let Some(row) = self.row(y) else { return };
        let (first, last) = (self.rect().x0(), row.len() as i32 - 1);
        for (c, o) in out.iter_mut().enumerate() {
            let i = (x0 + c as i32 - first).clamp(0, last) as usize;
            *o = row.get(i).map_or([0; 4], |p| p.to_channels());
        }
    }

    #[inline]
    fn accumulate_row(&self, y: i32, x0: i32, w: i32, acc: &mut [[i32; 4]]) {
        let Some(row) = self.row(y) else { return };
        let a = x0 - self.rect().x0();
        if a >= 0 && a as usize + acc.len() <= row.len() {
            accumulate(&row[a as usize..], w, acc); // inside: no clamping
        } else {
            let last = row.len() as i32 - 1;
            for (c, o) in acc.iter_mut().enumerate() {
                if let Some(p) = row.get((a + c as i32).clamp(0, last) as usize) {
                    accumulate(core::slice::from_ref(p), w, core::slice::from_mut(o));
                }
            }
        }
    }
}

/// One axis of a separable filter: source index `step * out + first + t`
/// gets weight `weights[t]`, `t < len`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) struct Taps {
    pub weights: [i32; MAX_TAPS],
    pub len: usize,
    pub first: i32,
    pub step: i32,
}

impl Taps {
    /// The sum of absolute weights.
    pub fn magnitude(&self) -> u32 {
        self.weights[..self.len].iter().map(|w| w.unsigned_abs()).sum()
    }
}

/// Rounds and clamps one output pixel's sums.
#[inline]
fn finish<P: PixelChannels>(s: [i32; 4], div: &RoundingDivisor) -> P {
    let mut c = [0u16; 4];
    for ch in 0..P::COUNT {
        c[ch] = div.round(s[ch].max(0) as u32).min(P::MAX[ch] as u32) as u16;
    }
    P::from_channels(c)
}

/// Filters `src` into every pixel of `dst` with the separable filter
/// `h x v`, divided by `div`. Callers keep `h.magnitude() * v.magnitude()`
/// at most [`MAX_WEIGHT`], `h.len <= CHUNK` and `step >= 1`.
pub(crate) fn separable<S: FilterSource>(
    src: &S,
    dst: &mut Surface<'_, S::Pixel>,
    h: &Taps,
    v: &Taps,
    div: &RoundingDivisor,
) {
    let area = src.area();
    let r = dst.rect();
    let count = <S::Pixel as PixelChannels>::COUNT;
    let (hl, vl) = (h.len.min(MAX_TAPS), v.len.min(MAX_TAPS));
    let per_chunk = ((CHUNK - hl) / h.step.max(1) as usize + 1) as i32;
    let mut col = [[0i32; 4]; CHUNK];
    for y in r.y0()..r.y1() {
        let mut rows = [0i32; MAX_TAPS];
        for (t, row) in rows[..vl].iter_mut().enumerate() {
            *row = (v.step * y + v.first + t as i32).clamp(area.y0, area.y1 - 1);
        }
        let Some(out) = dst.row_mut(y) else { continue };
        let mut x = r.x0();
        while x < r.x1() {
            let n = per_chunk.min(r.x1() - x);
            let x_first = h.step * x + h.first;
            let cols = (h.step * (n - 1)) as usize + hl;
            let cols = cols.min(CHUNK);
            col[..cols].fill([0; 4]);
            for (&row, &w) in rows[..vl].iter().zip(&v.weights[..vl]) {
                src.accumulate_row(row, x_first, w, &mut col[..cols]);
            }
            for i in 0..n {
                let base = (h.step * i) as usize;
                let mut s = [0i32; 4];
                for (a, &w) in col[base..base + hl].iter().zip(&h.weights[..hl]) {
                    for ch in 0..count {
                        s[ch] += w * a[ch];
                    }
                }
                if let Some(o) = out.get_mut((x + i - r.x0()) as usize) {
                    *o = finish(s, div);
                }
            }
            x += n;
        }
    }
}

/// Filters `src` into every pixel of `dst` with the `side x side` weights
/// centred on each pixel (`weights[t][u]` at row offset `t - side/2` and
/// column offset `u - side/2`), divided by `div`. Callers keep the absolute
/// weights' sum at most [`MAX_WEIGHT`] and `side <= M`.
pub(crate) fn full<S: FilterSource, const M: usize>(
    src: &S,
    dst: &mut Surface<'_, S::Pixel>,
    weights: &[[i32; M]; M],
    side: usize,
    div: &RoundingDivisor,
) {
    let area = src.area();
    let r = dst.rect();
    let count = <S::Pixel as PixelChannels>::COUNT;
    let side = side.min(M).min(CHUNK);
    let radius = (side / 2) as i32;
    let per_chunk = (CHUNK - side + 1) as i32;
    let mut acc = [[0i32; 4]; CHUNK];
    let mut line = [[0u16; 4]; CHUNK];
    for y in r.y0()..r.y1() {
        let Some(out) = dst.row_mut(y) else { continue };
        let mut x = r.x0();
        while x < r.x1() {
            let n = per_chunk.min(r.x1() - x) as usize;
            acc[..n].fill([0; 4]);
            for (t, wrow) in weights[..side].iter().enumerate() {
                let sy = (y + t as i32 - radius).clamp(area.y0, area.y1 - 1);
                src.read_row(sy, x - radius, &mut line[..n + side - 1]);
                for (u, &w) in wrow[..side].iter().enumerate() {
                    if w == 0 {
                        continue;
                    }
                    for (a, p) in acc[..n].iter_mut().zip(&line[u..u + n]) {
                        for ch in 0..count {
                            a[ch] += w * p[ch] as i32;
                        }
                    }
                }
            }
            for (i, a) in acc[..n].iter().enumerate() {
                if let Some(o) = out.get_mut((x - r.x0()) as usize + i) {
                    *o = finish(*a, div);
                }
            }
            x += n as i32;
        }
    }
}
