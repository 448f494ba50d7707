//! Resolving samples into output pixels: the filters of supersampling
//! (lecture 9: "supersamples are averaged to find the pixel value") and the
//! plain average of multisampling.

use super::convolve::{self, Area, FilterSource, Taps, MAX_TAPS};
use super::divisor::RoundingDivisor;
use super::{PixelChannels, SupersampleGrid};
use crate::target::{SampleBuffers, Surface, MAX_SAMPLES};
use crate::Error;

/// How the samples of a `k x k` supersampled image are weighted into one
/// output pixel.
///
/// Each filter is separable, the same one-dimensional weights along x and y
/// over the sample columns and rows, centred on the output pixel; the
/// weighted sum is divided once, with exact rounding (ties upwards). Along
/// one axis, for `k = 2` and `k = 4`:
///
/// | filter | weights (`k = 2`) | weights (`k = 4`) | reach beyond the pixel |
/// |---|---|---|---|
/// | [`Box`](Self::Box) | `1 1` / 2 | `1 1 1 1` / 4 | none |
/// | [`Weighted`](Self::Weighted) | `1 5 5 1` / 12 | `1 5 6 6 5 1` / 24 | 1 sample |
/// | [`Tent`](Self::Tent) | `1 3 3 1` / 8 | `1 3 5 7 7 5 3 1` / 32 | `k/2` samples |
///
/// - **Box**: the pixel's own `k^2` samples, averaged — the notes'
///   supersampling.
/// - **Weighted**: the notes' weighted average `(1 4 1; 4 16 4; 1 4 1) / 36`
///   applied to the supersampled image, then the pixel's `k x k` samples
///   averaged, as one exact kernel (`box_k * (1 4 1)`, divisor `36 k^2`);
///   for `k = 1` it is exactly the post-process filter
///   [`Kernel::WEIGHTED_3X3`](super::Kernel::WEIGHTED_3X3).
/// - **Tent**: the triangle `1 - |d|` of radius one output pixel sampled at
///   the sample positions (`2k` taps, divisor `4 k^4`): smoother edges,
///   slightly softer texture.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub enum ResolveFilter {
    /// The average of the pixel's samples.
    #[default]
    Box,
    /// The notes' 1-4-1 weighted average, then the box.
    Weighted,
    /// A tent of radius one pixel.
    Tent,
}

impl ResolveFilter {
    /// The weights along one axis for a `k x k` grid (`k` 2 or 4; 1 also
    /// for the box and the weighted filter): tap `t` weighs sample
    /// `k x + first + t` of output pixel `x`.
    pub(crate) fn taps(self, k: u32) -> Taps {
        let k = k.clamp(1, 4) as i32;
        let mut weights = [0i32; MAX_TAPS];
        let (len, first) = match self {
            Self::Box => {
                weights[..k as usize].fill(1);
                (k as usize, 0)
            }
            Self::Weighted => {
                // box_k convolved with (1 4 1): tap t = 0..k+2 at sample t - 1.
                for (t, w) in weights[..k as usize + 2].iter_mut().enumerate() {
                    let t = t as i32;
                    *w = (0..k).map(|j| [1, 4, 1].get((t - j) as usize).copied().unwrap_or(0)).sum();
                }
                (k as usize + 2, -1)
            }
            Self::Tent => {
                for (t, w) in weights[..2 * k as usize].iter_mut().enumerate() {
                    *w = 2 * k - (2 * t as i32 + 1 - 2 * k).abs();
                }
                (2 * k as usize, -(k / 2))
            }
        };
        Taps { weights, len, first, step: k }
    }

    /// Output pixels beyond the resolved one whose samples the filter reads,
    /// on each side: 0 for the box, 1 for the others.
    #[must_use]
    pub const fn margin(self) -> u32 {
        match self {
            Self::Box => 0,
            Self::Weighted | Self::Tent => 1,
        }
    }
}

/// Supersampling (lecture 9): the picture computed at `k` times the
/// resolution — a `k x k` grid of samples per pixel — and resolved with a
/// [`ResolveFilter`].
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub struct Supersample {
    /// The sample grid.
    pub grid: SupersampleGrid,
    /// The resolve filter.
    pub filter: ResolveFilter,
}

impl Supersample {
    /// `grid` resolved with `filter`.
    #[must_use]
    pub const fn new(grid: SupersampleGrid, filter: ResolveFilter) -> Self {
        Self { grid, filter }
    }

    fn filter_parts(&self) -> (Taps, RoundingDivisor) {
        let taps = self.filter.taps(self.grid.factor());
        let m = taps.magnitude();
        // At most 32 * 32 (the 4 x 4 tent).
        (taps, RoundingDivisor::new(m * m).unwrap_or(RoundingDivisor::ONE))
    }

    /// Resolves an image rendered at `k` times the resolution of `out` —
    /// pixel `(X, Y)` of `hi` is sample `(X mod k, Y mod k)` of output pixel
    /// `(X / k, Y / k)` — into every pixel of `out`, clamping reads to the
    /// edges of `hi`.
    ///
    /// Errors: [`Error::InvalidRect`] unless `out`'s pixels are inside
    /// `hi`'s rectangle divided by `k`.
    pub fn resolve_image<C: PixelChannels>(&self, hi: &Surface<'_, C>, out: &mut Surface<'_, C>) -> Result<(), Error> {
        let k = self.grid.factor() as i32;
        let (h, o) = (hi.rect(), out.rect());
        if o.x0() * k < h.x0() || o.y0() * k < h.y0() || o.x1() * k > h.x1() || o.y1() * k > h.y1() {
            return Err(Error::InvalidRect);
        }
        let (taps, div) = self.filter_parts();
        convolve::separable(hi, out, &taps, &taps, &div);
        Ok(())
    }

    /// Resolves the `k x k` sample planes of `samples` (plane `b k + a`
    /// holding grid sample `(a, b)`, see [`SupersampleGrid::offset`]) into
    /// `out`. Requires `out` inside the samples' rectangle and `k^2`
    /// planes.
    pub(crate) fn resolve_planes<C: PixelChannels, D>(
        &self,
        samples: &SampleBuffers<'_, C, D>,
        out: &mut Surface<'_, C>,
    ) {
        if self.filter == ResolveFilter::Box {
            // The box weighs exactly the pixel's own k^2 samples: its planes.
            return average_samples(samples, out);
        }
        let k = self.grid.factor();
        let grid = PlaneGrid { samples, shift: k.trailing_zeros(), mask: k as i32 - 1 };
        let (taps, div) = self.filter_parts();
        convolve::separable(&grid, out, &taps, &taps, &div);
    }
}

/// The `k x k` sample planes of a supersampled frame read as one image `k`
/// times larger (`k` a power of two).
struct PlaneGrid<'s, 'a, C, D> {
    samples: &'s SampleBuffers<'a, C, D>,
    shift: u32,
    mask: i32,
}

impl<C: PixelChannels, D> FilterSource for PlaneGrid<'_, '_, C, D> {
    type Pixel = C;

    fn area(&self) -> Area {
        let r = self.samples.rect();
        let s = self.shift;
        Area { x0: r.x0() << s, y0: r.y0() << s, x1: r.x1() << s, y1: r.y1() << s }
    }

    #[inline]
    fn read_row(&self, y: i32, x0: i32, out: &mut [[u16; 4]]) {
        self.for_row(y, x0, out, |o, p| *o = p.to_channels());
    }

    #[inline]
    fn accumulate_row(&self, y: i32, x0: i32, w: i32, acc: &mut [[i32; 4]]) {
        self.for_row(y, x0, acc, |a, p| convolve::accumulate(core::slice::from_ref(p), w, core::slice::from_mut(a)));
    }
}

impl<C: PixelChannels, D> PlaneGrid<'_, '_, C, D> {
    /// Calls `f` with each element of `out` and the sample at grid column
    /// `x0 + c` (clamped into the area) of grid row `y`.
    #[inline(always)]
    fn for_row<T>(&self, y: i32, x0: i32, out: &mut [T], mut f: impl FnMut(&mut T, &C)) {
        // Grid row y is sample row y mod k of pixel row y / k: planes
        // (y mod k) k + a for the k grid columns a (arithmetic shifts and
        // masks are floor division and modulo).
        let k = 1usize << self.shift;
        let first = ((y & self.mask) as usize) << self.shift;
        let mut rows: [&[C]; 4] = [&[]; 4];
        for (a, row) in rows.iter_mut().enumerate().take(k) {
            if let Some(r) = self.samples.planes().get(first + a).and_then(|p| p.color.row(y >> self.shift)) {
                *row = r;
            }
        }
        let area = self.area();
        let x_first = self.samples.rect().x0();
        for (c, o) in out.iter_mut().enumerate() {
            let x = (x0 + c as i32).clamp(area.x0, area.x1 - 1);
            if let Some(p) = rows[(x & self.mask) as usize].get(((x >> self.shift) - x_first) as usize) {
                f(o, p);
            }
        }
    }
}

/// Resolves each pixel of `out` to the average of its samples in
/// `samples` (multisampling), rounded to nearest, ties upwards. Requires
/// `out` inside the samples' rectangle.
pub(crate) fn average_samples<C: PixelChannels, D>(samples: &SampleBuffers<'_, C, D>, out: &mut Surface<'_, C>) {
    let n = samples.count() as u32;
    let Some(div) = RoundingDivisor::new(n) else { return };
    let r = out.rect();
    let (a, w) = ((r.x0() - samples.rect().x0()) as usize, r.width() as usize);
    for y in r.y0()..r.y1() {
        let mut rows: heapless::Vec<&[C], MAX_SAMPLES> = heapless::Vec::new();
        for p in samples.planes() {
            if let Some(row) = p.color.row(y).and_then(|row| row.get(a..a + w)) {
                let _ = rows.push(row); // at most MAX_SAMPLES planes
            }
        }
        let Some(dst) = out.row_mut(y) else { continue };
        if rows.len() != n as usize {
            continue;
        }
        for (i, o) in dst.iter_mut().enumerate() {
            let mut s = [0u32; 4];
            for row in &rows {
                let c = row[i].to_channels(); // i < w: every row has w pixels
                for ch in 0..C::COUNT {
                    s[ch] += c[ch] as u32;
                }
            }
            let mut c = [0u16; 4];
            for ch in 0..C::COUNT {
                c[ch] = div.round(s[ch]) as u16;
            }
            *o = C::from_channels(c);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::color::Gray8;
    use crate::color::GrayColor;
    use crate::target::PixelRect;

    #[test]
    fn filter_weights() {
        let w = |f: ResolveFilter, k| {
            let t = f.taps(k);
            (t.weights[..t.len].to_vec(), t.first)
        };
        assert_eq!(w(ResolveFilter::Box, 4), (std::vec![1, 1, 1, 1], 0));
        assert_eq!(w(ResolveFilter::Weighted, 1), (std::vec![1, 4, 1], -1));
        assert_eq!(w(ResolveFilter::Weighted, 2), (std::vec![1, 5, 5, 1], -1));
        assert_eq!(w(ResolveFilter::Weighted, 4), (std::vec![1, 5, 6, 6, 5, 1], -1));
        assert_eq!(w(ResolveFilter::Tent, 2), (std::vec![1, 3, 3, 1], -1));
        assert_eq!(w(ResolveFilter::Tent, 4), (std::vec![1, 3, 5, 7, 7, 5, 3, 1], -2));
        // Each is centred on the pixel: weights symmetric about its middle.
        for f in [ResolveFilter::Box, ResolveFilter::Weighted, ResolveFilter::Tent] {
            for k in [1, 2, 4] {
                if f == ResolveFilter::Tent && k == 1 {
                    continue; // the tent is defined for even grids
                }
                let t = f.taps(k);
                let centre2 = 2 * t.first + t.len as i32 - 1; // twice the taps' middle
                assert_eq!(centre2, k as i32 - 1, "{f:?} {k}");
                assert!(t.weights[..t.len].iter().eq(t.weights[..t.len].iter().rev()));
            }
        }
    }

    /// A pixel whose left half of samples is 200 and right half 100
    /// resolves to exactly 150 with the box; 255 and 0 to 127.5, rounded
    /// up to 128.
    #[test]
    fn half_covered_pixel_resolves_to_the_exact_average() {
        for (left, right, expect) in [(200, 100, 150), (255, 0, 128)] {
            for grid in [SupersampleGrid::X2, SupersampleGrid::X4] {
                let k = grid.factor();
                let mut hi: std::vec::Vec<Gray8> =
                    (0..k * k).map(|i| Gray8::new(if i % k < k / 2 { left } else { right })).collect();
                let hi = Surface::new(&mut hi, k, k).unwrap();
                let mut px = [Gray8::new(0)];
                let mut out = Surface::new(&mut px, 1, 1).unwrap();
                Supersample::new(grid, ResolveFilter::Box).resolve_image(&hi, &mut out).unwrap();
                assert_eq!(px[0].luma(), expect, "{grid:?}");
            }
        }
    }

    #[test]
    fn planes_and_images_resolve_alike() {
        // A 3 x 2 frame at 4 x 4: the planes of SampleBuffers and the
        // interleaved hi-res image give the same pixels for every filter.
        let rect = PixelRect::new(0, 0, 3, 2).unwrap();
        let (w, h) = (12usize, 8usize);
        let value = |x: usize, y: usize| ((x * 37 + y * 91 + x * y * 13) % 256) as u8;
        let mut image: std::vec::Vec<Gray8> = (0..w * h).map(|i| Gray8::new(value(i % w, i / w))).collect();
        let mut planes = std::vec![Gray8::new(0); w * h];
        for (i, p) in planes.iter_mut().enumerate() {
            let (s, px) = (i / 6, i % 6);
            let (x, y) = ((px % 3) * 4 + s % 4, (px / 3) * 4 + s / 4);
            *p = Gray8::new(value(x, y));
        }
        let samples = SampleBuffers::color_only(&mut planes, rect, 16).unwrap();
        let hi = Surface::new(&mut image, w as u32, h as u32).unwrap();
        for filter in [ResolveFilter::Box, ResolveFilter::Weighted, ResolveFilter::Tent] {
            let ss = Supersample::new(SupersampleGrid::X4, filter);
            let (mut a, mut b) = ([Gray8::new(0); 6], [Gray8::new(0); 6]);
            ss.resolve_image(&hi, &mut Surface::new(&mut a, 3, 2).unwrap()).unwrap();
            ss.resolve_planes(&samples, &mut Surface::new(&mut b, 3, 2).unwrap());
            assert_eq!(a, b, "{filter:?}");
        }
        let mut small = [Gray8::new(0); 7];
        let mut too_big = Surface::new(&mut small, 7, 1).unwrap(); // 14 > 12 columns at 2 x 2
        assert_eq!(Supersample::default().resolve_image(&hi, &mut too_big), Err(Error::InvalidRect));
    }
}
