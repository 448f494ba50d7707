//! [`DisplayEncoder`]: the display stage for a 16-bit panel in one step:
//! optional gamma table, then rounding or ordered dithering to [`Rgb565`].
//! Usable as a pass over a finished buffer or band
//! ([`encode_surface`](DisplayEncoder::encode_surface)) or inside the
//! fragment stage ([`Dithered`]).

use super::dither::dither_rgb565;
use super::GammaTable;
use crate::color::{FromColor, Rgb565, Rgba8888};
use crate::fragment::{Fragment, FragmentShader};
use crate::target::Surface;

/// Gamma and quantisation settings for writing [`Rgb565`].
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct DisplayEncoder<'a> {
    /// The gamma table applied first, if any.
    pub gamma: Option<&'a GammaTable>,
    /// Ordered dithering instead of rounding to nearest.
    pub dither: bool,
}

impl<'a> DisplayEncoder<'a> {
    /// Rounding to nearest, no gamma: what a plain conversion does.
    pub const PLAIN: Self = Self { gamma: None, dither: false };
    /// Ordered dithering, no gamma.
    pub const DITHERED: Self = Self { gamma: None, dither: true };

    /// With a gamma table.
    #[must_use]
    pub const fn with_gamma(mut self, gamma: &'a GammaTable) -> Self {
        self.gamma = Some(gamma);
        self
    }

    /// The [`Rgb565`] of colour `c` at frame pixel `(x, y)`.
    #[inline]
    #[must_use]
    pub fn encode<C>(&self, c: C, x: i32, y: i32) -> Rgb565
    where
        Rgba8888: FromColor<C>,
    {
        let mut c = Rgba8888::from_color(c);
        if let Some(g) = self.gamma {
            c = g.encode_rgba(c);
        }
        if self.dither {
            dither_rgb565(c.r, c.g, c.b, x, y)
        } else {
            Rgb565::from_color(c)
        }
    }

    /// Encodes the pixels of `src` that `dst` also covers (frame
    /// coordinates: a band of either works), leaving the rest of `dst`
    /// unchanged.
    pub fn encode_surface<C: Copy>(&self, src: &Surface<'_, C>, dst: &mut Surface<'_, Rgb565>)
    where
        Rgba8888: FromColor<C>,
    {
        let r = src.rect().intersect(&dst.rect());
        let (sx, dx) = ((r.x0() - src.rect().x0()) as usize, (r.x0() - dst.rect().x0()) as usize);
        let w = r.width() as usize;
        for y in r.y0()..r.y1() {
            let (Some(s), Some(d)) = (src.row(y), dst.row_mut(y)) else { continue };
            let (Some(s), Some(d)) = (s.get(sx..sx + w), d.get_mut(dx..dx + w)) else { continue };
            for (x, (sp, dp)) in (r.x0()..).zip(s.iter().zip(d.iter_mut())) {
                *dp = self.encode(*sp, x, y);
            }
        }
    }
}

/// A fragment shader adaptor that encodes another shader's output for an
/// [`Rgb565`] buffer with a [`DisplayEncoder`] (gamma, dithering at the
/// fragment's frame position), so gradients do not band even when no 8-bit
/// buffer is kept. Alpha is dropped: use it for opaque geometry (blend into
/// an 8-bit buffer and [`encode_surface`](DisplayEncoder::encode_surface)
/// otherwise).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Dithered<'a, FS> {
    /// The shader whose colour is encoded.
    pub shader: FS,
    /// How it is encoded.
    pub encoder: DisplayEncoder<'a>,
}

impl<const N: usize, FS: FragmentShader<N>> FragmentShader<N> for Dithered<'_, FS>
where
    Rgba8888: FromColor<FS::Color>,
{
    type Color = Rgb565;

    #[inline]
    fn shade(&self, f: &Fragment<'_, N>) -> Option<Rgb565> {
        self.shader.shade(f).map(|c| self.encoder.encode(c, f.x, f.y))
    }

    #[inline(always)]
    fn prepare(&self, varyings: [crate::math::Fx; N]) -> [crate::math::Fx; N] {
        self.shader.prepare(varyings)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::color::{Rgb888, RgbColor};
    use std::vec::Vec;

    #[test]
    fn band_by_band_equals_the_whole_frame() {
        let (w, h) = (20u32, 12u32);
        let mut src: Vec<Rgb888> =
            (0..w * h).map(|i| Rgb888::new((i * 7) as u8, (i * 3) as u8, (255 - i) as u8)).collect();
        let enc = DisplayEncoder::DITHERED.with_gamma(&GammaTable::SRGB);
        let mut whole = std::vec![Rgb565::BLACK; (w * h) as usize];
        {
            let s = Surface::new(&mut src, w, h).unwrap();
            enc.encode_surface(&s, &mut Surface::new(&mut whole, w, h).unwrap());
        }
        // Bands of 5 rows (the last one short), each its own small buffer.
        for y0 in (0..h).step_by(5) {
            let bh = 5.min(h - y0);
            let rows = &mut src[(y0 * w) as usize..((y0 + bh) * w) as usize];
            let s = Surface::new(rows, w, bh).unwrap().with_origin(0, y0 as i32).unwrap();
            let mut band = std::vec![Rgb565::BLACK; (w * bh) as usize];
            enc.encode_surface(&s, &mut Surface::new(&mut band, w, bh).unwrap().with_origin(0, y0 as i32).unwrap());
            assert_eq!(band[..], whole[(y0 * w) as usize..((y0 + bh) * w) as usize]);
        }
        // Plain encoding is the rounding conversion.
        assert_eq!(
            DisplayEncoder::PLAIN.encode(Rgb888::new(100, 100, 100), 0, 0),
            Rgb565::from_color(Rgb888::new(100, 100, 100))
        );
    }
}
