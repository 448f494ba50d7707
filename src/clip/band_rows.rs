//! Trivial rejection against a band's rows, in clip space.
//!
//! A band drawn by redrawing the scene would otherwise project and set up
//! every triangle of the frame. Like an outcode, each vertex is classified
//! once (below the band, above it, or neither) and a triangle whose three
//! vertices share a side is rejected; a vertex cache keeps the class with
//! the vertex, so a shared vertex is classified once per draw rather than
//! once per triangle.

use crate::math::wide_mul::mul_small;
use crate::math::DVec4;
use crate::target::PixelRect;

/// The rows of a band narrower than its viewport, as two lines of clip
/// space (or none, when the band spans the viewport).
///
/// The window row of a vertex is `top + (1 - y/w) h / 2` (`h` the
/// viewport's height): it is below row `Y` exactly when
/// `y h < (h - 2 (Y - top)) w`, for `w > 0`. The test keeps two rows of
/// margin on either side of the band (projection rounds and snaps by far
/// less). Conservative: a triangle it rejects has no pixel or sample in the
/// band, so the result equals what setup would find.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) struct BandRows {
    /// The viewport's height `h`; 0 when there is no band to test.
    height: i32,
    /// `h - 2 (y1 + 2 - top)`: a vertex with `y h < below w` lies below the
    /// band's last row (and its margin).
    below: i32,
    /// `h - 2 (y0 - 2 - top)`: a vertex with `y h > above w` lies above it.
    above: i32,
}

/// A vertex's side of a band: [`BandRows::BELOW`], [`BandRows::ABOVE`] or 0.
pub(crate) type BandSide = u8;

impl BandRows {
    /// No band: every vertex is on neither side.
    pub(crate) const NONE: Self = Self { height: 0, below: 0, above: 0 };
    /// Below the band's rows.
    pub(crate) const BELOW: BandSide = 1;
    /// Above the band's rows.
    pub(crate) const ABOVE: BandSide = 2;
    /// Not classified yet (what a vertex cache stores until the side is
    /// first needed).
    pub(crate) const UNCLASSIFIED: BandSide = 4;
    /// Coordinates beyond `2^49` (32.32) are never classified: their
    /// products would leave `i64`.
    const LIMIT: i64 = 1 << 49;

    /// The rows of `band` in `viewport`: [`NONE`](Self::NONE) when the band
    /// covers the viewport's rows, and when `|below|` or `|above|` reaches
    /// 2^13 (a band thousands of rows outside its viewport: not testing it
    /// leaves the rejection to setup), so that with `h <= 4096` and
    /// coordinates below 2^49 every product stays below 2^62.
    #[must_use]
    pub(crate) fn new(viewport: &PixelRect, band: &PixelRect) -> Self {
        let (top, bottom) = (viewport.y0() as i64, viewport.y1() as i64);
        if band.y0() as i64 <= top && band.y1() as i64 >= bottom {
            return Self::NONE;
        }
        let h = bottom - top;
        let below = h - 2 * (band.y1() as i64 + 2 - top);
        let above = h - 2 * (band.y0() as i64 - 2 - top);
        if below.abs() >= 1 << 13 || above.abs() >= 1 << 13 {
            return Self::NONE;
        }
        // All three below 2^13 in magnitude: the casts are exact.
        Self { height: h as i32, below: below as i32, above: above as i32 }
    }

    /// The side of the band that clip-space position `p` lies on: 0 when
    /// it is on neither, when there is no band (all three coefficients 0),
    /// for `w <= 0` and for coordinates beyond 2^49.
    #[inline]
    #[must_use]
    pub(crate) fn side(&self, p: &DVec4) -> BandSide {
        let Some((yh, w)) = Self::scaled(p, self.height) else { return 0 };
        if yh < mul_small(w, self.below) {
            Self::BELOW
        } else if yh > mul_small(w, self.above) {
            Self::ABOVE
        } else {
            0
        }
    }

    /// Whether `p` lies on `side` (`BELOW` or `ABOVE`): [`side`](Self::side)
    /// with one comparison instead of two.
    #[inline]
    #[must_use]
    fn is_on(&self, p: &DVec4, side: BandSide) -> bool {
        let Some((yh, w)) = Self::scaled(p, self.height) else { return false };
        if side == Self::BELOW {
            yh < mul_small(w, self.below)
        } else {
            yh > mul_small(w, self.above)
        }
    }

    /// `(y h, w)` of `p`, or `None` unless `0 < w < 2^49` and `|y| < 2^49`
    /// (one unsigned comparison each).
    #[inline(always)]
    fn scaled(p: &DVec4, h: i32) -> Option<(i64, i64)> {
        let (y, w) = (p.y.to_bits(), p.w.to_bits());
        let w_ok = (w.wrapping_sub(1) as u64) < (Self::LIMIT - 1) as u64;
        let y_ok = (y.wrapping_add(Self::LIMIT - 1) as u64) < (2 * Self::LIMIT - 1) as u64;
        // The coefficients are below 2^13 (see `new`).
        (w_ok && y_ok).then(|| (mul_small(y, h), w))
    }

    /// Whether the triangle `p` lies wholly below or wholly above the band,
    /// for vertices not classified before: the first vertex decides the
    /// side the others are tested against.
    #[inline]
    #[must_use]
    pub(crate) fn rejects_triangle(&self, p: [&DVec4; 3]) -> bool {
        if self.height == 0 {
            return false;
        }
        let first = self.side(p[0]);
        first != 0 && self.is_on(p[1], first) && self.is_on(p[2], first)
    }

    /// Whether the triangle whose vertex `k` lies on `side(k)` is wholly
    /// below or wholly above the band (its three sides share a bit),
    /// asking for as few sides as decide it: none without a band, and no
    /// more after the first vertex on neither side or on the other side.
    /// For vertices classified once and kept (a vertex cache's); others take
    /// [`rejects_triangle`](Self::rejects_triangle).
    #[inline]
    #[must_use]
    pub(crate) fn rejects(&self, mut side: impl FnMut(usize) -> BandSide) -> bool {
        if self.height == 0 {
            return false;
        }
        let mut common = Self::BELOW | Self::ABOVE;
        for k in 0..3 {
            common &= side(k);
            if common == 0 {
                return false;
            }
        }
        true
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::math::Fx64;
    use crate::setup::{CullMode, FrontFace, SampleExtent, TriangleSetup, Viewport};
    use crate::vertex::ClipVertex;

    /// The test as first written: both sides tested at every vertex of the
    /// triangle.
    fn outside_band_reference(cv: [&ClipVertex<0>; 3], vp: &Viewport, clip: &PixelRect) -> bool {
        let (top, bottom) = (vp.rect.y0(), vp.rect.y1());
        if clip.y0() <= top && clip.y1() >= bottom {
            return false;
        }
        let h = (bottom - top) as i64;
        let below = h - 2 * (clip.y1() as i64 + 2 - top as i64);
        let above = h - 2 * (clip.y0() as i64 - 2 - top as i64);
        let (mut all_below, mut all_above) = (true, true);
        for v in cv {
            let (y, w) = (v.position.y.to_bits(), v.position.w.to_bits());
            if w <= 0 || w >= 1 << 49 || y <= -(1 << 49) || y >= 1 << 49 {
                return false;
            }
            all_below &= y * h < below * w;
            all_above &= y * h > above * w;
        }
        all_below || all_above
    }

    /// A triangle the band test rejects has nothing in the band, whatever
    /// its position, size, depth or sample extent; the per-vertex sides
    /// decide as the reference does.
    #[test]
    fn band_rejection_never_removes_covered_pixels() {
        let vp = Viewport::new(PixelRect::new(0, 0, 96, 80).unwrap());
        let mut s = 0x5eed_1234u32;
        let mut rnd = |m: u32| {
            s ^= s << 13;
            s ^= s >> 17;
            s ^= s << 5;
            s % m
        };
        let (mut rejected, mut kept) = (0, 0);
        for n in 0..20_000 {
            let band = {
                let y0 = rnd(78) as i32;
                PixelRect::new(0, y0, 96, y0 + 1 + rnd(12) as i32).unwrap()
            };
            let w = ((rnd(3 << 16) as i64) + (1 << 14)) << 16;
            // Rows (in 1/256 pixel) around the band, small and large triangles.
            let spread = [1 << 8, 1 << 12, 1 << 16][n % 3];
            let centre = (band.y0() as i64 - 12 + rnd(band.height() + 24) as i64) << 8;
            let clip = |ndc: i64| Fx64::from_bits(((ndc as i128 * w as i128) >> 32) as i64);
            let v: [ClipVertex<0>; 3] = core::array::from_fn(|_| {
                let row = centre + rnd(spread) as i64 - spread as i64 / 2;
                let x = (rnd(3 << 16) as i64 - (3 << 15)) << 16;
                let y = ((80 * 256 - 2 * row) << 32) / (80 * 256);
                ClipVertex::new(DVec4::new(clip(x), clip(y), Fx64::ZERO, Fx64::from_bits(w)), [])
            });
            let cv = [&v[0], &v[1], &v[2]];
            let rows = BandRows::new(&vp.rect, &band);
            let out = rows.rejects_triangle(cv.map(|v| &v.position));
            assert_eq!(out, outside_band_reference(cv, &vp, &band), "{v:?} {band:?}");
            // Classified one vertex at a time, as a cache does.
            assert_eq!(out, rows.rejects(|k| rows.side(&v[k].position)), "{v:?} {band:?}");
            let wv = v.map(|c| vp.project(&c));
            for extent in [SampleExtent::Centre, SampleExtent::Pixel] {
                let t = TriangleSetup::with_extent(wv, [], CullMode::None, FrontFace::Ccw, &band, extent);
                assert!(!(out && t.is_some()), "{v:?} {band:?}");
            }
            if out {
                rejected += 1;
            } else {
                kept += 1;
            }
        }
        assert!(rejected > 2000 && kept > 2000, "{rejected} {kept}");
    }

    #[test]
    fn no_band_and_unclassifiable_vertices_are_on_neither_side() {
        let vp = PixelRect::new(0, 0, 96, 80).unwrap();
        let far_below = DVec4::new(Fx64::ZERO, -Fx64::ONE * 3, Fx64::ZERO, Fx64::ONE);
        // The band spans the viewport (or more): no side.
        for band in [vp, PixelRect::new(-5, -5, 200, 200).unwrap()] {
            assert_eq!(BandRows::new(&vp, &band), BandRows::NONE);
            assert_eq!(BandRows::NONE.side(&far_below), 0);
        }
        let band = PixelRect::new(0, 10, 96, 20).unwrap();
        let rows = BandRows::new(&vp, &band);
        assert_eq!(rows.side(&far_below), BandRows::BELOW);
        assert_eq!(rows.side(&DVec4::new(Fx64::ZERO, Fx64::ONE * 3, Fx64::ZERO, Fx64::ONE)), BandRows::ABOVE);
        // In the band's rows, behind the eye, or too large to multiply.
        let inside = DVec4::new(Fx64::ZERO, Fx64::from_bits(1 << 31), Fx64::ZERO, Fx64::ONE);
        assert_eq!(rows.side(&inside), 0);
        for (y, w) in [(-3, 0), (-3, -1), (i64::MIN, 1 << 32), (-(1 << 49), 1 << 32), (0, 1 << 49), (0, i64::MAX)] {
            assert_eq!(rows.side(&DVec4::new(Fx64::ZERO, Fx64::from_bits(y), Fx64::ZERO, Fx64::from_bits(w))), 0);
        }
        // The largest viewport and bands at the ends of window space: no
        // overflow, and a band out of reach is not tested.
        let (m, far) = (crate::MAX_TARGET_SIZE as i32, crate::math::fixed_point::MAX_WINDOW_COORD);
        let corners = [(1 << 49) - 1, -(1 << 49) + 1, 1, 0];
        for (vp, band) in [
            ((-m / 2, m / 2), (0, 1)),
            ((-m / 2, m / 2), (m / 2 - 1, m / 2 + 7)),
            ((-m, 0), (far - 1, far)),
            ((0, m), (-far, -far + 1)),
        ] {
            let vp = PixelRect::new(0, vp.0, 1, vp.1).unwrap();
            let rows = BandRows::new(&vp, &PixelRect::new(0, band.0, 1, band.1).unwrap());
            for y in corners {
                for w in corners {
                    let _ = rows.side(&DVec4::new(Fx64::ZERO, Fx64::from_bits(y), Fx64::ZERO, Fx64::from_bits(w)));
                }
            }
        }
        let vp = PixelRect::new(0, -m, 1, 0).unwrap();
        assert_eq!(BandRows::new(&vp, &PixelRect::new(0, far - 1, 1, far).unwrap()), BandRows::NONE);
        // Without a band: no rejection, and no side asked for.
        let low = [&far_below; 3];
        assert!(rows.rejects_triangle(low));
        assert!(!BandRows::NONE.rejects_triangle(low));
        // Which triangles are rejected, and the sides asked for (early exits).
        let asked = |sides: [BandSide; 3], rows: &BandRows| {
            let mut n = 0;
            let r = rows.rejects(|k| {
                n += 1;
                sides[k]
            });
            (r, n)
        };
        assert_eq!(asked([1, 1, 1], &rows), (true, 3));
        assert_eq!(asked([2, 2, 2], &rows), (true, 3));
        assert_eq!(asked([1, 1, 0], &rows), (false, 3));
        assert_eq!(asked([1, 2, 1], &rows), (false, 2));
        assert_eq!(asked([0, 1, 1], &rows), (false, 1));
        assert_eq!(asked([2, 1, 1], &rows), (false, 2));
        assert_eq!(asked([1, 1, 1], &BandRows::NONE), (false, 0));
    }
}
