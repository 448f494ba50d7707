//! [`DisplayList`]: a frame's triangles, transformed, clipped and set up
//! once, kept in caller memory so each band can rasterize the ones that
//! touch it.

use super::sink::{setup_indexed, setup_stream, DrawSink};
use super::ListedTriangle;
use crate::color::Merge;
use crate::fragment::FragmentShader;
use crate::pipeline::{DrawStats, Pipeline, VertexCache};
use crate::primitive::{Index, Topology};
use crate::raster::{self, Interpolation, RasterState};
use crate::setup::triangle::{OrientOnly, OrientedTriangle};
use crate::setup::{SampleExtent, TriangleSetup};
use crate::target::{DepthFormat, Framebuffer, PixelRect};
use crate::vertex::VertexShader;
use crate::Error;

/// The fragment shader and fixed-function state of one recorded draw.
#[derive(Clone, Debug, PartialEq)]
struct ListedDraw<FS> {
    shader: FS,
    /// The pipeline's state with its scissor narrowed to the viewport.
    state: RasterState,
}

/// The triangles of one frame of size `frame`, in submission order, each
/// with the draw (fragment shader `FS` + [`RasterState`]) it came from.
///
/// Triangles live in a caller slice of [`ListedTriangle`]s (`60 + 12 N`
/// bytes each); up to `DRAWS` distinct draws (shader and state; consecutive
/// draws with equal ones share an entry) live inside the list. Several
/// kinds of fragment shader go into one list as an enum implementing
/// [`FragmentShader`].
///
/// # Overflow
/// When the triangle storage is full, recording goes on counting but stores
/// nothing more; that draw and every later one return
/// [`Error::ScratchTooSmall`] with the number of triangles the frame needs
/// so far, and [`rasterize`](Self::rasterize) refuses to draw a partial
/// frame with the same error until [`clear`](Self::clear). A full draw
/// table gives [`Error::CapacityExceeded`] the same way. Nothing is dropped
/// silently. [`BandRenderer`](super::BandRenderer) can fall back to
/// re-running the geometry for each band instead.
///
/// # Example
/// ```
/// use fixel::band::{DisplayList, DrawSink, ListedTriangle};
/// use fixel::prelude::*;
///
/// let frame = PixelRect::new(0, 0, 16, 16).unwrap();
/// let mut storage = [ListedTriangle::<0>::EMPTY; 4];
/// let mut list = DisplayList::<_, 0>::new(&mut storage, frame);
/// let tri = [(-1.0, -1.0), (1.0, -1.0), (-1.0, 1.0)]
///     .map(|(x, y)| ClipVertex::from_vec4(Vec4::from_f32(x, y, 0.0, 1.0), []));
/// let pipeline = Pipeline::new(PassThrough, SolidColor(Rgb565::RED));
/// list.draw(&pipeline, &tri, Topology::TriangleList).unwrap();
///
/// // Rows 8..12 of the frame, as one band.
/// let mut pixels = [Rgb565::BLACK; 16 * 4];
/// let band = ColorBuffer::new(&mut pixels, 16, 4).unwrap().with_origin(0, 8).unwrap();
/// let mut fb = Framebuffer::color_only(band);
/// assert_eq!(list.rasterize(&mut fb).unwrap(), 8 + 9 + 10 + 11);
/// ```
#[derive(Debug)]
pub struct DisplayList<'a, FS, const N: usize, const DRAWS: usize = 8> {
    triangles: &'a mut [ListedTriangle<N>],
    len: usize,
    needed: usize,
    draws: heapless::Vec<ListedDraw<FS>, DRAWS>,
    draws_overflowed: bool,
    frame: PixelRect,
    extent: SampleExtent,
}

impl<'a, FS, const N: usize, const DRAWS: usize> DisplayList<'a, FS, N, DRAWS> {
    /// An empty list for a frame covering `frame` (the viewport of draws
    /// whose pipeline has none, and the pixels triangles are set up for),
    /// storing triangles in `storage`.
    pub fn new(storage: &'a mut [ListedTriangle<N>], frame: PixelRect) -> Self {
        Self {
            triangles: storage,
            len: 0,
            needed: 0,
            draws: heapless::Vec::new(),
            draws_overflowed: false,
            frame,
            extent: SampleExtent::Centre,
        }
    }

    /// Empties the list for the next frame (and records triangles for
    /// single-sample rasterization again, the default).
    pub fn clear(&mut self) {
        self.len = 0;
        self.needed = 0;
        self.draws.clear();
        self.draws_overflowed = false;
        self.extent = SampleExtent::Centre;
    }

    /// Records the following triangles for samples within `extent` of each
    /// pixel (anti-aliased band rendering sets [`SampleExtent::Pixel`]).
    pub(crate) fn set_extent(&mut self, extent: SampleExtent) {
        self.extent = extent;
    }

    /// The frame rectangle.
    #[must_use]
    pub fn frame(&self) -> PixelRect {
        self.frame
    }

    /// Triangles stored.
    #[must_use]
    pub fn len(&self) -> usize {
        self.len
    }

    /// Whether no triangle is stored.
    #[must_use]
    pub fn is_empty(&self) -> bool {
        self.len == 0
    }

    /// Triangles the storage holds.
    #[must_use]
    pub fn capacity(&self) -> usize {
        self.triangles.len()
    }

    /// Distinct draws recorded.
    #[must_use]
    pub fn draw_count(&self) -> usize {
        self.draws.len()
    }

    /// `Ok` unless a triangle or a draw did not fit since the last
    /// [`clear`](Self::clear) (see [Overflow](Self#overflow)).
    pub fn status(&self) -> Result<(), Error> {
        if self.needed > self.triangles.len() {
            return Err(Error::ScratchTooSmall { needed: self.needed, available: self.triangles.len() });
        }
        if self.draws_overflowed {
            return Err(Error::CapacityExceeded);
        }
        Ok(())
    }

    /// Rasterizes every stored triangle that touches `fb`'s rectangle (a
    /// band of the frame, or all of it), in submission order, with its
    /// draw's shader and state; returns the fragments written.
    ///
    /// The pixels are exactly those the same draws would write into a
    /// framebuffer covering the whole frame. Errors: the overflow errors of
    /// [`status`](Self::status) — a partial frame is never drawn.
    pub fn rasterize<C, D>(&self, fb: &mut Framebuffer<'_, C, D>) -> Result<u32, Error>
    where
        FS: FragmentShader<N>,
        C: Copy + Merge<FS::Color>,
        D: DepthFormat,
    {
        let mut written = 0;
        self.for_each_in(fb.color.rect(), |setup, shader, state| {
            written += raster::draw_setup(fb, setup, shader, state);
        })?;
        Ok(written)
    }

    /// Sets up every stored triangle that touches `target` (a band of the
    /// frame, or all of it) again for it, in submission order, and hands it
    /// to `f` with its draw's shader and state. Errors as
    /// [`rasterize`](Self::rasterize).
    pub(crate) fn for_each_in(
        &self,
        target: PixelRect,
        mut f: impl FnMut(&TriangleSetup<N>, &FS, &RasterState),
    ) -> Result<(), Error> {
        self.status()?;
        let band = target.intersect(&self.frame);
        for t in self.triangles.get(..self.len).unwrap_or(&[]) {
            if !t.touches_rows(band.y0(), band.y1()) {
                continue;
            }
            let Some(draw) = self.draws.get(t.draw()) else { continue };
            let clip = raster::scissored(band, &draw.state);
            if let Some(setup) = t.setup(&clip) {
                f(&setup, &draw.shader, &draw.state);
            }
        }
        Ok(())
    }

    /// The draw number for `pipeline`'s shader and state, adding an entry
    /// unless the last one is equal.
    fn bind(&mut self, shader: &FS, state: &RasterState) -> Result<u16, Error>
    where
        FS: Clone + PartialEq,
    {
        if let Some(last) = self.draws.last() {
            if last.shader == *shader && last.state == *state {
                return Ok((self.draws.len() - 1) as u16);
            }
        }
        if self.draws.len() >= u16::MAX as usize
            || self.draws.push(ListedDraw { shader: shader.clone(), state: *state }).is_err()
        {
            self.draws_overflowed = true;
            return Err(Error::CapacityExceeded);
        }
        Ok((self.draws.len() - 1) as u16)
    }

    /// Records one draw: `geometry` runs the geometry half with the given
    /// clip and an `emit` that stores triangles.
    fn record<VS>(
        &mut self,
        pipeline: &Pipeline<VS, FS>,
        geometry: impl FnOnce(&PixelRect, &mut dyn FnMut(&OrientedTriangle<N>)) -> Result<DrawStats, Error>,
    ) -> Result<DrawStats, Error>
    where
        FS: Clone + PartialEq,
    {
        self.status()?;
        // The draw's viewport folded into the scissor it is replayed with,
        // so that every band clips to it (the guard band lets clipped
        // triangles reach beyond the viewport).
        let viewport = pipeline.viewport_in(self.frame)?.rect;
        let state = pipeline.state.with_scissor(Some(raster::scissored(viewport, &pipeline.state)));
        let draw = self.bind(&pipeline.fragment, &state)?;
        let flat = state.interpolation == Interpolation::Flat;
        let clip = raster::scissored(self.frame, &state);
        let (triangles, len, needed) = (&mut *self.triangles, &mut self.len, &mut self.needed);
        let stats = geometry(&clip, &mut |t: &OrientedTriangle<N>| {
            *needed += 1;
            if let Some(slot) = triangles.get_mut(*len) {
                *slot = ListedTriangle::new(t, draw, flat);
                *len += 1;
            }
        })?;
        self.status()?;
        Ok(stats)
    }
}

impl<FS, const N: usize, const DRAWS: usize> DrawSink<FS, N> for DisplayList<'_, FS, N, DRAWS>
where
    FS: Clone + PartialEq + crate::fragment::FragmentShader<N>,
{
    /// Records the draw's triangles (see [Overflow](DisplayList#overflow)).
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
        let (frame, extent) = (self.frame, self.extent);
        self.record(pipeline, |clip, emit| {
            setup_indexed(pipeline, frame, clip, OrientOnly(extent), vertices, indices, topology, cache, emit)
        })
    }

    /// Records the draw's triangles (see [Overflow](DisplayList#overflow)).
    fn draw<VS>(
        &mut self,
        pipeline: &Pipeline<VS, FS>,
        vertices: &[VS::Input],
        topology: Topology,
    ) -> Result<DrawStats, Error>
    where
        VS: VertexShader<N>,
    {
        let frame = self.frame;
        let extent = self.extent;
        self.record(pipeline, |clip, emit| {
            setup_stream(pipeline, frame, clip, OrientOnly(extent), vertices, topology, emit)
        })
    }
}
