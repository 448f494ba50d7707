//! [`AaFramebuffer`]: a render target with an anti-aliasing mode.

use super::{resolve, AntiAliasing, PixelChannels};
use crate::band::{setup_indexed, setup_stream, DrawSink};
use crate::color::Merge;
use crate::fragment::FragmentShader;
use crate::pipeline::{DrawStats, Pipeline, VertexCache};
use crate::primitive::{Index, Topology};
use crate::raster::{self, msaa, RasterState};
use crate::setup::triangle::FullSetup;
use crate::setup::TriangleSetup;
use crate::target::{ColorBuffer, DepthFormat, PixelRect, SampleBuffers, MAX_SAMPLES};
use crate::vertex::VertexShader;
use crate::Error;

/// A render target that anti-aliases: sample buffers in caller memory,
/// drawn into through [`DrawSink`] by the same pipelines that draw into a
/// [`Framebuffer`](crate::target::Framebuffer), and
/// [`resolve`](Self::resolve)d into an ordinary colour buffer. The
/// [`AntiAliasing`] mode is its one setting.
///
/// Memory: `mode.samples()` colour and depth values per pixel (see
/// [`AntiAliasing::sample_bytes`]); for a frame larger than the RAM allows,
/// [`AaBandRenderer`](super::AaBandRenderer) renders it band by band.
/// Lines are anti-aliased by their own coverage, drawn into the resolved
/// image ([`line`](super::line)).
///
/// ```
/// use fixel::antialias::{AaFramebuffer, AntiAliasing};
/// use fixel::band::DrawSink;
/// use fixel::prelude::*;
///
/// let (w, h) = (16, 16);
/// let mode = AntiAliasing::MSAA_4X;
/// let mut samples = [Rgb565::BLACK; 4 * 16 * 16];
/// let mut depth = [0u16; 4 * 16 * 16];
/// let mut target = AaFramebuffer::new(&mut samples, &mut depth, PixelRect::new(0, 0, w, h)?, mode)?;
/// target.clear(Rgb565::BLACK);
/// let tri = [(-1.0, -1.0), (1.0, -1.0), (-1.0, 1.0)]
///     .map(|(x, y)| ClipVertex::from_vec4(Vec4::from_f32(x, y, 0.0, 1.0), []));
/// target.draw(&Pipeline::new(PassThrough, SolidColor(Rgb565::WHITE)), &tri, Topology::TriangleList)?;
///
/// let mut pixels = [Rgb565::BLACK; 16 * 16];
/// target.resolve(&mut ColorBuffer::new(&mut pixels, 16, 16)?)?;
/// // Inside: white; outside: black; on the diagonal, two of four samples.
/// assert_eq!((pixels[15 * 16], pixels[15]), (Rgb565::WHITE, Rgb565::BLACK));
/// assert_eq!(pixels[7 * 16 + 7], Rgb565::new(16, 32, 16));
/// # Ok::<(), fixel::Error>(())
/// ```
#[derive(Debug)]
pub struct AaFramebuffer<'a, C, D = u16> {
    samples: SampleBuffers<'a, C, D>,
    mode: AntiAliasing,
    offsets: [(i32, i32); MAX_SAMPLES],
    frame: PixelRect,
}

fn offsets(mode: &AntiAliasing) -> [(i32, i32); MAX_SAMPLES] {
    let mut o = [(0, 0); MAX_SAMPLES];
    for (s, v) in o.iter_mut().enumerate() {
        *v = mode.sample_offset(s);
    }
    o
}

impl<'a, C: Copy, D: DepthFormat> AaFramebuffer<'a, C, D> {
    /// A target for the pixels of `rect` with colour and depth samples in
    /// `color` and `depth`, each at least `mode.samples()` x width x height
    /// elements ([`Error::BufferSize`] otherwise; only that many are used).
    pub fn new(color: &'a mut [C], depth: &'a mut [D], rect: PixelRect, mode: AntiAliasing) -> Result<Self, Error> {
        let samples = SampleBuffers::new(color, depth, rect, mode.samples())?;
        Ok(Self { samples, mode, offsets: offsets(&mode), frame: rect })
    }

    /// Clears every colour sample to `color` and every depth sample to the
    /// far plane.
    pub fn clear(&mut self, color: C) {
        self.samples.clear(color);
    }
}

impl<'a, C: Copy> AaFramebuffer<'a, C, u16> {
    /// A target without depth samples (draw order decides visibility).
    pub fn color_only(color: &'a mut [C], rect: PixelRect, mode: AntiAliasing) -> Result<Self, Error> {
        let samples = SampleBuffers::color_only(color, rect, mode.samples())?;
        Ok(Self { samples, mode, offsets: offsets(&mode), frame: rect })
    }
}

impl<C, D> AaFramebuffer<'_, C, D> {
    /// The same target as one part (e.g. a band) of a larger frame: draws
    /// whose pipeline has no viewport map NDC onto `frame` (the target's own
    /// rectangle by default).
    #[must_use]
    pub fn with_frame(mut self, frame: PixelRect) -> Self {
        self.frame = frame;
        self
    }

    /// The anti-aliasing mode.
    #[must_use]
    pub fn mode(&self) -> AntiAliasing {
        self.mode
    }

    /// The pixels the target holds samples for.
    #[must_use]
    pub fn rect(&self) -> PixelRect {
        self.samples.rect()
    }

    /// The frame draws are mapped onto.
    #[must_use]
    pub fn frame(&self) -> PixelRect {
        self.frame
    }

    /// The sample buffers.
    #[must_use]
    pub fn samples(&self) -> &SampleBuffers<'_, C, D> {
        &self.samples
    }
}

impl<C: Copy, D: DepthFormat> AaFramebuffer<'_, C, D> {
    /// Rasterizes a set-up triangle into the samples as the mode says;
    /// returns the fragments written (shader calls that wrote something).
    ///
    /// `t` must be set up for [`mode().extent()`](AntiAliasing::extent)
    /// (as the [`DrawSink`] methods do); a triangle set up for pixel
    /// centres misses the samples of pixels whose centre it does not cover.
    pub fn draw_setup<const N: usize, FS>(&mut self, t: &TriangleSetup<N>, shader: &FS, state: &RasterState) -> u32
    where
        C: Merge<FS::Color>,
        FS: FragmentShader<N>,
    {
        let n = self.mode.samples();
        let planes = self.samples.planes_mut();
        match self.mode {
            AntiAliasing::None | AntiAliasing::PostFilter(_) => {
                planes.first_mut().map_or(0, |p| raster::draw_setup(p, t, shader, state))
            }
            AntiAliasing::Supersample(_) => {
                let mut written = 0;
                for (plane, &offset) in planes.iter_mut().zip(&self.offsets[..n]) {
                    if let Some(s) = msaa::sample_setup(t, offset, &t.bbox()) {
                        written += raster::draw_setup(plane, &s, shader, state);
                    }
                }
                written
            }
            AntiAliasing::Multisample(_) => msaa::fill(planes, &self.offsets[..n], t, shader, state),
        }
    }

    /// The pixels a draw with `state` may write: the target's rectangle
    /// within the frame, the viewport and the scissor.
    fn clip<VS, FS>(&self, pipeline: &Pipeline<VS, FS>) -> Result<PixelRect, Error> {
        let vp = pipeline.viewport_in(self.frame)?;
        Ok(raster::scissored(self.rect().intersect(&self.frame), &pipeline.state).intersect(&vp.rect))
    }
}

impl<C: PixelChannels, D> AaFramebuffer<'_, C, D> {
    /// Writes the finished image into `out` (a colour buffer over all or
    /// part of the target's rectangle, frame coordinates): the samples of
    /// each pixel filtered as the mode says (a copy without anti-aliasing).
    /// Filters that read neighbouring pixels repeat the target's edge
    /// pixels beyond its rectangle.
    ///
    /// Errors: [`Error::InvalidRect`] unless `out` lies inside the target.
    pub fn resolve(&self, out: &mut ColorBuffer<'_, C>) -> Result<(), Error> {
        let r = out.rect();
        if r.intersect(&self.rect()) != r {
            return Err(Error::InvalidRect);
        }
        let Some(first) = self.samples.planes().first() else { return Ok(()) };
        match self.mode {
            AntiAliasing::None => {
                for y in r.y0()..r.y1() {
                    let a = (r.x0() - self.rect().x0()) as usize;
                    let src = first.color.row(y).and_then(|row| row.get(a..a + r.width() as usize));
                    if let (Some(src), Some(dst)) = (src, out.row_mut(y)) {
                        dst.copy_from_slice(src);
                    }
                }
            }
            AntiAliasing::Supersample(s) => s.resolve_planes(&self.samples, out),
            AntiAliasing::Multisample(_) => resolve::average_samples(&self.samples, out),
            AntiAliasing::PostFilter(k) => k.apply_from(&first.color, out),
        }
        Ok(())
    }
}

impl<C, D, FS, const N: usize> DrawSink<FS, N> for AaFramebuffer<'_, C, D>
where
    FS: FragmentShader<N>,
    C: Copy + Merge<FS::Color>,
    D: DepthFormat,
{
    fn draw_indexed_cached<VS, I, const S: usize>(
        &mut self,
        pipeline: &Pipeline<VS, FS>,
        vertices: &[VS::Input],
        indices: &[I],
        topology: Topology,
        cache: &mut VertexCache<N, S>,
    ) -> Result<DrawStats, Error>
    where
        VS: VertexShader<N>,
        I: Index,
    {
        let (clip, frame, extent) = (self.clip(pipeline)?, self.frame, self.mode.extent());
        let mut written = 0;
        let mut stats =
            setup_indexed(pipeline, frame, &clip, FullSetup(extent), vertices, indices, topology, cache, |t| {
                written += self.draw_setup(t, &pipeline.fragment, &pipeline.state);
            })?;
        stats.fragments = written;
        Ok(stats)
    }

    fn draw<VS>(
        &mut self,
        pipeline: &Pipeline<VS, FS>,
        vertices: &[VS::Input],
        topology: Topology,
    ) -> Result<DrawStats, Error>
    where
        VS: VertexShader<N>,
    {
        let (clip, frame, extent) = (self.clip(pipeline)?, self.frame, self.mode.extent());
        let mut written = 0;
        let mut stats = setup_stream(pipeline, frame, &clip, FullSetup(extent), vertices, topology, |t| {
            written += self.draw_setup(t, &pipeline.fragment, &pipeline.state);
        })?;
        stats.fragments = written;
        Ok(stats)
    }
}
