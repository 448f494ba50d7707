//! Drawing lines of any [`LineStyle`]: into a colour buffer, or a
//! pipeline's line stream into a framebuffer.

use super::{LinePixel, LineStyle, WideLine, WuLine};
use crate::color::{div255, BlendMode, FromColor, Merge, Rgba8888};
use crate::fragment::{Fragment, FragmentShader};
use crate::math::fixed_point::{saturate_i32, SubPixel, SUBPIXEL_BITS, SUBPIXEL_HALF};
use crate::math::{Fx, Reciprocal};
use crate::pipeline::{DrawStats, Pipeline};
use crate::primitive::{Index, LineTopology};
use crate::raster::{self, Interpolation, RasterState};
use crate::setup::WindowVertex;
use crate::target::{ColorBuffer, Depth, DepthFormat, Framebuffer, PixelRect};
use crate::vertex::VertexShader;
use crate::Error;

/// The pixels of a line in one of the [`LineStyle`]s, with coverage.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum StyledLine {
    /// Bresenham between the pixels holding the endpoints, coverage 255.
    Aliased(raster::LinePixels),
    /// [`WuLine`].
    Smooth(WuLine),
    /// [`WideLine`].
    Wide(WideLine),
}

impl StyledLine {
    /// The line from `a` to `b` (sub-pixels) in `style`.
    #[must_use]
    pub fn new(a: (SubPixel, SubPixel), b: (SubPixel, SubPixel), style: LineStyle) -> Self {
        match style {
            LineStyle::Aliased => Self::Aliased(raster::LinePixels::new(
                a.0 >> SUBPIXEL_BITS,
                a.1 >> SUBPIXEL_BITS,
                b.0 >> SUBPIXEL_BITS,
                b.1 >> SUBPIXEL_BITS,
            )),
            LineStyle::Smooth => Self::Smooth(WuLine::new(a.0, a.1, b.0, b.1)),
            LineStyle::Wide(w) => Self::Wide(WideLine::new(a.0, a.1, b.0, b.1, w)),
        }
    }

    /// The same pixels, of which those that can lie in `rect` are left: an
    /// aliased line keeps the pixels whose major coordinate is in the
    /// rectangle's range ([`LinePixels::within`](raster::LinePixels::within)),
    /// so endpoints at the ends of `i32` cost no walk; the others are
    /// already clamped to +-16384 pixels and are left as they are.
    #[must_use]
    pub fn within(self, rect: &PixelRect) -> Self {
        match self {
            Self::Aliased(l) => Self::Aliased(l.within(rect)),
            other => other,
        }
    }
}

impl Iterator for StyledLine {
    type Item = LinePixel;

    fn next(&mut self) -> Option<LinePixel> {
        match self {
            Self::Aliased(l) => l.next().map(|(x, y)| LinePixel { x, y, coverage: 255 }),
            Self::Smooth(l) => l.next(),
            Self::Wide(l) => l.next(),
        }
    }
}

/// `color` with its alpha scaled by `coverage` (exact rounding).
#[inline]
fn covered(color: Rgba8888, coverage: u8) -> Rgba8888 {
    Rgba8888 { a: div255(color.a as u32 * coverage as u32) as u8, ..color }
}

/// Coverage is alpha, so a replacing blend becomes "over".
fn coverage_blend(mode: BlendMode) -> BlendMode {
    match mode {
        BlendMode::Replace => BlendMode::Over,
        m => m,
    }
}

/// Draws the line from `a` to `b` (sub-pixels; pixel `(i, j)` is centred
/// at `(256 i + 128, 256 j + 128)`) into `buf` in `color`, its alpha
/// scaled by each pixel's coverage and blended over the pixel
/// ([`BlendMode::Over`]); pixels outside the buffer are skipped. Returns
/// the pixels written.
pub fn draw_line<C: Copy + Merge<Rgba8888>>(
    buf: &mut ColorBuffer<'_, C>,
    a: (SubPixel, SubPixel),
    b: (SubPixel, SubPixel),
    style: LineStyle,
    color: Rgba8888,
) -> u32 {
    let mut n = 0;
    for p in StyledLine::new(a, b, style).within(&buf.rect()) {
        if let Some(dst) = buf.get_mut(p.x, p.y) {
            C::merge(dst, covered(color, p.coverage), BlendMode::Over);
            n += 1;
        }
    }
    n
}

/// Draws a pipeline's line stream (non-indexed) in `style`: the same
/// vertex stage, clipping and viewport as
/// [`Pipeline::draw_lines`], then each segment's pixels with depth and
/// varyings interpolated linearly along the segment (flat: the second
/// vertex's), the depth test of the pipeline's state, the fragment shader,
/// and the shaded colour with its alpha scaled by the coverage, merged with
/// the state's blend mode ([`BlendMode::Replace`] counts as
/// [`BlendMode::Over`]). Depth is written, if the state says so, only where
/// the line covers the pixel fully.
pub fn draw_lines<VS, FS, C, D, const N: usize>(
    pipeline: &Pipeline<VS, FS>,
    fb: &mut Framebuffer<'_, C, D>,
    vertices: &[VS::Input],
    topology: LineTopology,
    style: LineStyle,
) -> Result<DrawStats, Error>
where
    VS: VertexShader<N>,
    FS: FragmentShader<N>,
    Rgba8888: FromColor<FS::Color>,
    C: Copy + Merge<Rgba8888>,
    D: DepthFormat,
{
    lines(pipeline, fb, vertices, vertices.len(), |k| k, topology, style)
}

/// [`draw_lines`] for an indexed line stream (e.g. a wireframe's edge list).
pub fn draw_lines_indexed<VS, FS, C, D, I, const N: usize>(
    pipeline: &Pipeline<VS, FS>,
    fb: &mut Framebuffer<'_, C, D>,
    vertices: &[VS::Input],
    indices: &[I],
    topology: LineTopology,
    style: LineStyle,
) -> Result<DrawStats, Error>
where
    VS: VertexShader<N>,
    FS: FragmentShader<N>,
    Rgba8888: FromColor<FS::Color>,
    C: Copy + Merge<Rgba8888>,
    D: DepthFormat,
    I: Index,
{
    if let Some(&bad) = indices.iter().find(|i| i.to_usize() >= vertices.len()) {
        return Err(Error::IndexOutOfBounds { index: bad.to_usize(), len: vertices.len() });
    }
    lines(pipeline, fb, vertices, indices.len(), |k| indices[k].to_usize(), topology, style)
}

fn lines<VS, FS, C, D, const N: usize>(
    pipeline: &Pipeline<VS, FS>,
    fb: &mut Framebuffer<'_, C, D>,
    vertices: &[VS::Input],
    stream_len: usize,
    index_of: impl Fn(usize) -> usize,
    topology: LineTopology,
    style: LineStyle,
) -> Result<DrawStats, Error>
where
    VS: VertexShader<N>,
    FS: FragmentShader<N>,
    Rgba8888: FromColor<FS::Color>,
    C: Copy + Merge<Rgba8888>,
    D: DepthFormat,
{
    let vp = pipeline.viewport_for(fb)?;
    let clip = raster::clip_rect(fb, &pipeline.state).intersect(&vp.rect);
    pipeline.for_each_segment(vertices, stream_len, index_of, topology, &vp, |a, b, _| {
        segment(fb, a, b, &clip, style, &pipeline.fragment, &pipeline.state)
    })
}

/// One segment: coverage pixels, depth test, shading, covered merge.
fn segment<const N: usize, C, D, FS>(
    fb: &mut Framebuffer<'_, C, D>,
    a: &WindowVertex<N>,
    b: &WindowVertex<N>,
    clip: &PixelRect,
    style: LineStyle,
    shader: &FS,
    state: &RasterState,
) -> u32
where
    FS: FragmentShader<N>,
    Rgba8888: FromColor<FS::Color>,
    C: Copy + Merge<Rgba8888>,
    D: DepthFormat,
{
    // The parameter t in 0.16 along a -> b of a pixel centre p:
    // (p - a) . (b - a) / |b - a|^2, clamped to [0, 1]. Clipping keeps
    // window coordinates far inside the +-2^22 sub-pixels the line
    // iterators clamp to, where these products are exact.
    let [ax, ay, bx, by] = [a.x, a.y, b.x, b.y].map(super::wu::clamp_coord);
    let (ux, uy) = (bx as i64 - ax as i64, by as i64 - ay as i64);
    let len2 = (ux * ux + uy * uy).max(1) as u64;
    let recip = Reciprocal::of(len2).unwrap_or(Reciprocal::ONE);
    let lerp = |p: i64, q: i64, t: i64| p + (((q - p) * t + (1 << 15)) >> 16);
    let blend = coverage_blend(state.blend);
    let (color, mut zbuf) = fb.split();
    let mut written = 0;
    for p in StyledLine::new((ax, ay), (bx, by), style) {
        if !clip.contains(p.x, p.y) {
            continue;
        }
        let cx = ((p.x as i64) << SUBPIXEL_BITS) + SUBPIXEL_HALF as i64 - ax as i64;
        let cy = ((p.y as i64) << SUBPIXEL_BITS) + SUBPIXEL_HALF as i64 - ay as i64;
        let t = recip.mul_floor(cx * ux + cy * uy, 16).clamp(0, 1 << 16);
        let depth = Depth(lerp(a.depth.0 as i64, b.depth.0 as i64, t).clamp(0, u32::MAX as i64) as u32);
        let zs = D::from_depth(depth);
        if let Some(zb) = &zbuf {
            match zb.get(p.x, p.y) {
                Some(stored) if state.depth.func.passes(zs, stored) => {}
                _ => continue,
            }
        }
        let varyings = match state.interpolation {
            Interpolation::Flat => b.varyings,
            _ => core::array::from_fn(|i| {
                let (p, q) = (a.varyings[i].to_bits() as i64, b.varyings[i].to_bits() as i64);
                Fx::from_bits(saturate_i32(lerp(p, q, t)))
            }),
        };
        let Some(c) = shader.shade(&Fragment::new(p.x, p.y, depth, true, varyings)) else { continue };
        let Some(dst) = color.get_mut(p.x, p.y) else { continue };
        C::merge(dst, covered(Rgba8888::from_color(c), p.coverage), blend);
        if state.depth.write && p.coverage == 255 {
            if let Some(zb) = &mut zbuf {
                zb.set(p.x, p.y, zs);
            }
        }
        written += 1;
    }
    written
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::color::Gray8;

    /// An aliased line drawn into a small buffer writes the pixels of its
    /// full walk that fall on it, from any endpoints, including ones at the
    /// ends of `i32` (which would otherwise walk 2^24 pixels).
    #[test]
    fn aliased_lines_write_the_pixels_of_the_full_walk() {
        let mut rnd = crate::test_rng::xorshift(0x0A11_A5ED);
        for _ in 0..1000 {
            let r = |rnd: &mut dyn FnMut(u32) -> u32| (rnd(1 << 20) as i32 - (1 << 19)) * 8;
            let (a, b) = ((r(&mut rnd), r(&mut rnd) / 64), (r(&mut rnd), r(&mut rnd) / 64));
            let (mut px, mut want) = ([Gray8::new(0); 24 * 16], [Gray8::new(0); 24 * 16]);
            let mut buf = ColorBuffer::new(&mut px, 24, 16).unwrap();
            let n = draw_line(&mut buf, a, b, LineStyle::Aliased, Rgba8888::WHITE);
            let mut m = 0;
            for p in StyledLine::new(a, b, LineStyle::Aliased) {
                if (0..24).contains(&p.x) && (0..16).contains(&p.y) {
                    want[(p.y * 24 + p.x) as usize] = Gray8::new(255);
                    m += 1;
                }
            }
            assert_eq!((n, px), (m, want), "{a:?} {b:?}");
        }
        let mut px = [Gray8::new(0); 4];
        let mut buf = ColorBuffer::new(&mut px, 2, 2).unwrap();
        let n = draw_line(&mut buf, (i32::MIN, 0), (i32::MAX, 256), LineStyle::Aliased, Rgba8888::WHITE);
        assert_eq!(n, 2);
    }
}
