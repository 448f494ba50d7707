//! [`BandRenderer`]: renders a scene band by band into one small buffer,
//! from a display list or by re-running the scene's geometry per band.

use super::sink::{setup_indexed, setup_stream, DrawSink};
use super::{band_framebuffer, Bands, DisplayList};
use crate::color::Merge;
use crate::fragment::FragmentShader;
use crate::pipeline::{DrawStats, Pipeline, VertexCache};
use crate::primitive::{Index, Topology};
use crate::raster;
use crate::setup::triangle::FullSetup;
use crate::setup::SampleExtent;
use crate::target::{DepthFormat, Framebuffer, PixelRect};
use crate::vertex::VertexShader;
use crate::Error;

/// How a [`BandRenderer`] gets each band's triangles.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub enum BandMode {
    /// Run the scene once into the display list, then rasterize each band
    /// from it; a list overflow is returned as the error (nothing drawn).
    Listed,
    /// As `Listed`, but if the list overflows, fall back to [`Redraw`](Self::Redraw).
    #[default]
    ListedOrRedraw,
    /// Run the scene's geometry again for every band, rasterizing only the
    /// band's pixels: no display list memory, geometry cost times the band
    /// count.
    Redraw,
}

impl BandMode {
    /// Whether the scene is recorded into the display list first.
    pub(crate) fn records(self) -> bool {
        self != Self::Redraw
    }

    /// After recording, with the scene's result and the list's status:
    /// whether the bands come from the list (`false`: redraw), or the error
    /// that ends the frame. The list's own status decides, even if the
    /// scene swallowed the overflow error.
    pub(crate) fn rasterize_listed(
        self,
        recorded: Result<(), Error>,
        status: Result<(), Error>,
    ) -> Result<bool, Error> {
        match (recorded, status) {
            (Ok(()), Ok(())) => Ok(true),
            (_, Err(e)) if self == Self::Listed => Err(e),
            (_, Err(_)) => Ok(false),
            (Err(e), Ok(())) => Err(e),
        }
    }
}

/// What a banded frame did.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct BandStats {
    /// Bands rendered.
    pub bands: u32,
    /// Whether the bands came from the display list (`false`: redrawn).
    pub listed: bool,
    /// Triangles in the display list (0 when redrawn).
    pub triangles: usize,
    /// Fragments written over all bands.
    pub fragments: u32,
}

/// Renders frames in horizontal bands of `band_height` rows.
///
/// Each band is cleared (colour to the given value, depth to the far
/// plane), filled with the scene's triangles that touch it, and handed to a
/// callback — to draw 2D on top and send it to the display — before the
/// buffer is reused for the next band. The result is bit-identical to
/// drawing the scene into one framebuffer covering the whole frame.
///
/// RAM: the band buffer, `frame width x band_height x (size_of::<C>() +
/// size_of::<D>())` bytes (a 320-wide Rgb565 + `u16` frame: 1.25 KiB per
/// row, 20 KiB for 16 rows, 300 KiB for all 240), plus the display list:
/// `60 + 12 N` bytes per stored triangle (see [`ListedTriangle`](super::ListedTriangle)).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct BandRenderer {
    band_height: u32,
    mode: BandMode,
}

impl BandRenderer {
    /// A renderer with bands of `band_height` rows (at least 1).
    #[must_use]
    pub const fn new(band_height: u32, mode: BandMode) -> Self {
        Self { band_height: if band_height == 0 { 1 } else { band_height }, mode }
    }

    /// Rows per band.
    #[must_use]
    pub const fn band_height(&self) -> u32 {
        self.band_height
    }

    /// Renders one frame of the list's frame rectangle.
    ///
    /// `scene` issues the frame's draws into the [`FrameDraws`] it is
    /// given; it runs once (listed) or once per band (redrawn), so it must
    /// issue the same draws every time. `color` and `depth` are the band
    /// buffer: at least frame width x band height elements each. `band_done`
    /// gets every finished band in order, top to bottom.
    ///
    /// Errors: those of the scene's draws, [`Error::BufferSize`] for a
    /// small band buffer, the list's overflow error in
    /// [`BandMode::Listed`], and whatever `band_done` returns.
    pub fn render<FS, C, D, E, const N: usize, const DRAWS: usize>(
        &self,
        list: &mut DisplayList<'_, FS, N, DRAWS>,
        color: &mut [C],
        depth: &mut [D],
        clear: C,
        mut scene: impl FnMut(&mut FrameDraws<'_, '_, '_, FS, C, D, N, DRAWS>) -> Result<(), Error>,
        mut band_done: impl FnMut(&mut Framebuffer<'_, C, D>) -> Result<(), E>,
    ) -> Result<BandStats, E>
    where
        FS: FragmentShader<N> + Clone + PartialEq,
        C: Copy + Merge<FS::Color>,
        D: DepthFormat,
        E: From<Error>,
    {
        let frame = list.frame();
        let bands = Bands::new(frame, self.band_height)?;
        let mut stats = BandStats { bands: bands.band_count(), ..BandStats::default() };
        list.clear();
        let listed = self.mode.records()
            && self.mode.rasterize_listed(scene(&mut FrameDraws { target: Target::Record(list) }), list.status())?;
        stats.listed = listed;
        for band in bands {
            let mut fb = band_framebuffer(&mut *color, &mut *depth, band)?;
            fb.clear(clear);
            if listed {
                stats.fragments += list.rasterize(&mut fb)?;
            } else {
                let mut draws = FrameDraws { target: Target::Band { fb: &mut fb, frame, fragments: 0 } };
                scene(&mut draws)?;
                if let Target::Band { fragments, .. } = draws.target {
                    stats.fragments += fragments;
                }
            }
            band_done(&mut fb)?;
        }
        stats.triangles = if listed { list.len() } else { 0 };
        Ok(stats)
    }
}

/// The draws of one frame as a [`BandRenderer`]'s scene sees them: recorded
/// into the display list, or rasterized into the current band.
#[derive(Debug)]
pub struct FrameDraws<'r, 'l, 'b, FS, C, D, const N: usize, const DRAWS: usize> {
    target: Target<'r, 'l, 'b, FS, C, D, N, DRAWS>,
}

#[derive(Debug)]
enum Target<'r, 'l, 'b, FS, C, D, const N: usize, const DRAWS: usize> {
    Record(&'r mut DisplayList<'l, FS, N, DRAWS>),
    Band { fb: &'r mut Framebuffer<'b, C, D>, frame: PixelRect, fragments: u32 },
}

impl<FS, C, D, const N: usize, const DRAWS: usize> FrameDraws<'_, '_, '_, FS, C, D, N, DRAWS> {
    /// Whether draws are being recorded (`false`: rasterized into a band).
    #[must_use]
    pub fn is_recording(&self) -> bool {
        matches!(self.target, Target::Record(_))
    }
}

/// The geometry of one draw rasterized straight into a band: set up against
/// the band (so triangles elsewhere stop at the bounding-box test) with the
/// frame's viewport.
fn draw_into_band<FS, C, D, const N: usize>(
    fb: &mut Framebuffer<'_, C, D>,
    frame: PixelRect,
    fragments: &mut u32,
    pipeline_state: &raster::RasterState,
    shader: &FS,
    geometry: impl FnOnce(&PixelRect, &mut dyn FnMut(&crate::setup::TriangleSetup<N>)) -> Result<DrawStats, Error>,
) -> Result<DrawStats, Error>
where
    FS: FragmentShader<N>,
    C: Copy + Merge<FS::Color>,
    D: DepthFormat,
{
    let clip = raster::scissored(fb.color.rect().intersect(&frame), pipeline_state);
    let mut written = 0;
    let mut stats = geometry(&clip, &mut |t| written += raster::draw_setup(fb, t, shader, pipeline_state))?;
    stats.fragments = written;
    *fragments += written;
    Ok(stats)
}

impl<FS, C, D, const N: usize, const DRAWS: usize> DrawSink<FS, N> for FrameDraws<'_, '_, '_, FS, C, D, N, DRAWS>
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
            Target::Band { fb, frame, fragments } => {
                let frame = *frame;
                draw_into_band(fb, frame, fragments, &pipeline.state, &pipeline.fragment, |clip, emit| {
                    setup_indexed(
                        pipeline,
                        frame,
                        clip,
                        FullSetup(SampleExtent::Centre),
                        vertices,
                        indices,
                        topology,
                        cache,
                        emit,
                    )
                })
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
            Target::Band { fb, frame, fragments } => {
                let frame = *frame;
                draw_into_band(fb, frame, fragments, &pipeline.state, &pipeline.fragment, |clip, emit| {
                    setup_stream(pipeline, frame, clip, FullSetup(SampleExtent::Centre), vertices, topology, emit)
                })
            }
        }
    }
}
