//! [`AaBandRenderer`]: anti-aliased frames rendered band by band, so a
//! small device never holds more than one band's samples.

use super::{AaFramebuffer, AntiAliasing, PixelChannels};
use crate::band::{BandMode, BandStats, Bands, DisplayList, DrawSink};
use crate::color::Merge;
use crate::fragment::FragmentShader;
use crate::pipeline::{DrawStats, Pipeline, VertexCache};
use crate::primitive::{Index, Topology};
use crate::target::{ColorBuffer, DepthFormat, PixelRect};
use crate::vertex::VertexShader;
use crate::Error;

/// Renders anti-aliased frames in horizontal bands of `band_height` output
/// rows, like [`BandRenderer`](crate::band::BandRenderer) with an
/// [`AntiAliasing`] mode.
///
/// For each band the samples of its rows — and of [`margin`](AntiAliasing::margin)
/// rows above and below, which filters reading neighbouring pixels need —
/// are cleared, filled with the scene's triangles that touch them (from the
/// display list, or by running the scene again), resolved into the output
/// band and handed to a callback. The result is bit-identical to rendering
/// the whole frame into one [`AaFramebuffer`] and resolving it (tested);
/// the margin rows are rasterized in both of the bands they border.
///
/// RAM: the sample scratch of [`sample_elements`](Self::sample_elements)
/// colour and depth values (see the [module docs](super#memory)), the
/// output band (`width x band_height` colours) and the display list.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct AaBandRenderer {
    band_height: u32,
    mode: BandMode,
    aa: AntiAliasing,
}

impl AaBandRenderer {
    /// A renderer with bands of `band_height` output rows (at least 1).
    #[must_use]
    pub const fn new(band_height: u32, mode: BandMode, aa: AntiAliasing) -> Self {
        Self { band_height: if band_height == 0 { 1 } else { band_height }, mode, aa }
    }

    /// The anti-aliasing mode.
    #[must_use]
    pub const fn antialiasing(&self) -> AntiAliasing {
        self.aa
    }

    /// Colour (and depth) elements the sample scratch needs for a frame
    /// `width` pixels wide: `samples x width x (band_height + 2 margin)`.
    #[must_use]
    pub const fn sample_elements(&self, width: u32) -> usize {
        let rows = self.band_height.saturating_add(2 * self.aa.margin()) as usize;
        self.aa.samples().saturating_mul(width as usize).saturating_mul(rows)
    }

    /// Renders one frame of the list's frame rectangle.
    ///
    /// `scene` issues the frame's draws into the [`AaFrameDraws`] it is
    /// given; it runs once (listed) or once per band (redrawn), so it must
    /// issue the same draws every time. `samples` and `depth` are the
    /// sample scratch (at least [`sample_elements`](Self::sample_elements)
    /// each), `out` the output band (at least width x band height).
    /// `band_done` gets every finished output band in order, top to
    /// bottom.
    ///
    /// Errors: those of the scene's draws, [`Error::BufferSize`] for small
    /// scratch, the list's overflow error in [`BandMode::Listed`], and
    /// whatever `band_done` returns.
    #[allow(clippy::too_many_arguments)]
    pub fn render<FS, C, D, E, const N: usize, const DRAWS: usize>(
        &self,
        list: &mut DisplayList<'_, FS, N, DRAWS>,
        samples: &mut [C],
        depth: &mut [D],
        out: &mut [C],
        clear: C,
        mut scene: impl FnMut(&mut AaFrameDraws<'_, '_, '_, FS, C, D, N, DRAWS>) -> Result<(), Error>,
        mut band_done: impl FnMut(&mut ColorBuffer<'_, C>) -> Result<(), E>,
    ) -> Result<BandStats, E>
    where
        FS: FragmentShader<N> + Clone + PartialEq,
        C: PixelChannels + Merge<FS::Color>,
        D: DepthFormat,
        E: From<Error>,
    {
        let frame = list.frame();
        let bands = Bands::new(frame, self.band_height)?;
        let mut stats = BandStats { bands: bands.band_count(), ..BandStats::default() };
        list.clear();
        list.set_extent(self.aa.extent());
        let listed = self.mode.records()
            && self.mode.rasterize_listed(scene(&mut AaFrameDraws { target: Target::Record(list) }), list.status())?;
        stats.listed = listed;
        let m = self.aa.margin() as i32;
        for band in bands {
            // The band and its margin rows, within the frame (formed there, so
            // a band of a full-height frame does not exceed the size limit).
            let (y0, y1) = ((band.y0() - m).max(frame.y0()), (band.y1() + m).min(frame.y1()));
            let rows = PixelRect::new(band.x0(), y0, band.x1(), y1)?;
            let mut target = AaFramebuffer::new(&mut *samples, &mut *depth, rows, self.aa)?.with_frame(frame);
            target.clear(clear);
            if listed {
                list.for_each_in(rows, |t, shader, state| stats.fragments += target.draw_setup(t, shader, state))?;
            } else {
                let mut draws = AaFrameDraws { target: Target::Band { target: &mut target, fragments: 0 } };
                scene(&mut draws)?;
                if let Target::Band { fragments, .. } = draws.target {
                    stats.fragments += fragments;
                }
            }
            let n = band.width() as usize * band.height() as usize;
            let available = out.len();
            let Some(pixels) = out.get_mut(..n) else {
                return Err(Error::BufferSize { expected: n, actual: available }.into());
            };
            let mut image = ColorBuffer::new(pixels, band.width(), band.height())?.with_origin(band.x0(), band.y0())?;
            target.resolve(&mut image)?;
            band_done(&mut image)?;
        }
        stats.triangles = if listed { list.len() } else { 0 };
        Ok(stats)
    }
}

/// The draws of one frame as an [`AaBandRenderer`]'s scene sees them:
/// recorded into the display list, or rasterized into the current band's
/// samples.
#[derive(Debug)]
pub struct AaFrameDraws<'r, 'l, 'b, FS, C, D, const N: usize, const DRAWS: usize> {
    target: Target<'r, 'l, 'b, FS, C, D, N, DRAWS>,
}

#[derive(Debug)]
enum Target<'r, 'l, 'b, FS, C, D, const N: usize, const DRAWS: usize> {
    Record(&'r mut DisplayList<'l, FS, N, DRAWS>),
    Band { target: &'r mut AaFramebuffer<'b, C, D>, fragments: u32 },
}

impl<FS, C, D, const N: usize, const DRAWS: usize> AaFrameDraws<'_, '_, '_, FS, C, D, N, DRAWS> {
    /// Whether draws are being recorded (`false`: rasterized into a band).
    #[must_use]
    pub fn is_recording(&self) -> bool {
        matches!(self.target, Target::Record(_))
    }
}

impl<FS, C, D, const N: usize, const DRAWS: usize> DrawSink<FS, N> for AaFrameDraws<'_, '_, '_, FS, C, D, N, DRAWS>
where
    FS: FragmentShader<N> + Clone + PartialEq,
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
        match &mut self.target {
            Target::Record(list) => list.draw_indexed_cached(pipeline, vertices, indices, topology, cache),
            Target::Band { target, fragments } => {
                let stats = target.draw_indexed_cached(pipeline, vertices, indices, topology, cache)?;
                *fragments += stats.fragments;
                Ok(stats)
            }
        }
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
        match &mut self.target {
            Target::Record(list) => list.draw(pipeline, vertices, topology),
            Target::Band { target, fragments } => {
                let stats = target.draw(pipeline, vertices, topology)?;
                *fragments += stats.fragments;
                Ok(stats)
            }
        }
    }
}
