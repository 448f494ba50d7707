//! The pipeline (lecture 4), wired together in one place:
//!
//! ```text
//! vertex shader -> primitive assembly -> clip (homogeneous) -> divide + viewport
//!   -> setup (cull, edges) -> rasterize (spans) -> early depth -> fragment shader -> write
//! ```
//!
//! (On 64-bit targets a shader without varyings runs before the depth test,
//! which then chooses the writes: see [`FragmentShader::shade`].)
//!
//! A [`Pipeline`] holds the two shaders and the fixed-function state; its
//! `draw*` methods push vertex streams through the stages into a
//! [`Framebuffer`] as triangles, lines or points. Transformed vertices of
//! indexed draws are kept in a [`VertexCache`] (post-transform cache) so a
//! vertex shared by several triangles is shaded, tested against the clip
//! planes and projected once.

use crate::clip::{clip_segment, BandRows, BandSide, ClipPolygon, ClipVolume, Outcode};
use crate::color::Merge;
use crate::fragment::FragmentShader;
use crate::math::Fx;
use crate::primitive::{Index, LineTopology, Topology};
use crate::raster::{self, line, ProvokingVertex, RasterState};
use crate::setup::triangle::{positions, rejections_at, rejections_in_range, FullSetup, Passed, SetupStage};
use crate::setup::{ClipSpace, SampleExtent, Viewport, WindowVertex};
use crate::target::{DepthFormat, Framebuffer, PixelRect, PolygonOffset};
use crate::vertex::{ClipVertex, VertexShader};
use crate::{Error, MAX_TARGET_SIZE};

/// Counters of one draw call.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct DrawStats {
    /// Primitives assembled from the stream.
    pub primitives: u32,
    /// Vertex shader invocations (fewer than vertex uses when cached).
    pub vertices_shaded: u32,
    /// Primitives wholly outside one clip plane, dropped before setup.
    pub rejected: u32,
    /// Primitives that crossed a clip plane and were cut.
    pub clipped: u32,
    /// Triangles handed to the rasterizer (after clipping, before culling).
    pub triangles_set_up: u32,
    /// Triangles that produced a setup (not culled, degenerate or off-target).
    pub triangles_rasterized: u32,
    /// Fragments written (passed depth, not discarded).
    pub fragments: u32,
}

impl DrawStats {
    /// Adds another draw's counters.
    pub fn accumulate(&mut self, o: &DrawStats) {
        self.primitives += o.primitives;
        self.vertices_shaded += o.vertices_shaded;
        self.rejected += o.rejected;
        self.clipped += o.clipped;
        self.triangles_set_up += o.triangles_set_up;
        self.triangles_rasterized += o.triangles_rasterized;
        self.fragments += o.fragments;
    }
}

/// [`Error::IndexOutOfBounds`] for the first index not below `len`: checked
/// before a draw starts, so a bad index list draws nothing.
fn check_indices<I: Index>(indices: &[I], len: usize) -> Result<(), Error> {
    match indices.iter().find(|i| i.to_usize() >= len) {
        Some(bad) => Err(Error::IndexOutOfBounds { index: bad.to_usize(), len }),
        None => Ok(()),
    }
}

/// Whether the vertex cache hands on what it has just computed rather than
/// reading it back: a fresh vertex's outcode and window position are
/// passed on in registers, and the window vertex is projected straight
/// into its slot ([`Viewport::project_into`]). On 64-bit targets, where a
/// load of values just written by narrower stores stalls store forwarding:
/// the three read-backs were 4-5 % of the host's Gouraud sphere frame
/// in `perf` (measured: the sphere at 320x240 -3 % in time, textured-nearest
/// -4 %). 32-bit cores have no such stall, and there the carried values
/// cost instructions (M4 sphere +1 %) or a second copy of the divide (2-3 KB
/// of flash), so they read back as before.
const HAND_ON: bool = cfg!(target_pointer_width = "64");

#[derive(Clone, Copy, Debug)]
struct Slot<const N: usize> {
    index: usize,
    clip: ClipVertex<N>,
    outcode: Outcode,
    /// The vertex's side of the draw's band, classified on first use.
    band: BandSide,
}

/// A direct-mapped post-transform vertex cache of `S` entries, in caller
/// memory: vertex `i` lives in slot `i % S`.
///
/// For a mesh drawn in row order (like a UV sphere), `S` a little above the
/// row length makes almost every shared vertex a hit. Each draw starts with
/// an empty cache.
#[derive(Clone, Debug)]
pub struct VertexCache<const N: usize, const S: usize> {
    slots: [Slot<N>; S],
    /// Each slot's vertex after the divide, projected on first use (a
    /// separate array so that it can be filled while the clip vertices are
    /// borrowed); one not projected yet has an
    /// [`UNSET`](crate::math::Reciprocal::UNSET) `inv_w` (no `Option` tag:
    /// a slot with three varyings is 88 bytes on a 32-bit core, which lets
    /// a Cortex-M0's 16 KiB hold the 34 slots that make every vertex of the
    /// benchmark sphere a hit).
    windows: [WindowVertex<N>; S],
}

impl<const N: usize, const S: usize> Default for VertexCache<N, S> {
    fn default() -> Self {
        Self::new()
    }
}

impl<const N: usize, const S: usize> VertexCache<N, S> {
    const EMPTY: Slot<N> = Slot {
        index: usize::MAX,
        clip: ClipVertex { position: crate::math::DVec4::ZERO, varyings: [Fx::ZERO; N] },
        outcode: Outcode::INSIDE,
        band: BandRows::UNCLASSIFIED,
    };

    const UNPROJECTED: WindowVertex<N> = WindowVertex {
        x: 0,
        y: 0,
        depth: crate::target::Depth(0),
        inv_w: crate::math::Reciprocal::UNSET,
        varyings: [Fx::ZERO; N],
    };

    /// An empty cache. `S` must be at least 1 (checked at compile time).
    #[must_use]
    pub const fn new() -> Self {
        const { assert!(S > 0, "a VertexCache needs at least one slot") };
        Self { slots: [Self::EMPTY; S], windows: [Self::UNPROJECTED; S] }
    }

    fn clear(&mut self) {
        for s in &mut self.slots {
            s.index = usize::MAX;
        }
    }

    /// Makes slot `k = i % S` hold vertex `i` (shading it on a miss) and
    /// returns `k` and the vertex's outcode: a vertex shaded just now hands
    /// on the outcode it computed (see [`HAND_ON`]).
    #[inline(always)]
    fn fill<VS: VertexShader<N>>(
        &mut self,
        i: usize,
        input: &VS::Input,
        shader: &VS,
        volume: &ClipVolume,
        stats: &mut DrawStats,
    ) -> (usize, u16) {
        let k = crate::math::small_rem::rem::<S>(i);
        let s = &mut self.slots[k];
        if s.index != i {
            let clip = shader.shade(input);
            stats.vertices_shaded += 1;
            let outcode = volume.outcode(clip.position);
            *s = Slot { index: i, clip, outcode, band: BandRows::UNCLASSIFIED };
            self.windows[k].inv_w = crate::math::Reciprocal::UNSET;
            return (k, outcode.0);
        }
        (k, s.outcode.0)
    }

    fn slot<VS: VertexShader<N>>(
        &mut self,
        i: usize,
        input: &VS::Input,
        shader: &VS,
        volume: &ClipVolume,
        stats: &mut DrawStats,
    ) -> &Slot<N> {
        let k = self.fill(i, input, shader, volume, stats).0;
        &self.slots[k]
    }

    /// The side of `rows` that slot `k < S` lies on, classified on first
    /// use (a vertex shared by several triangles is classified once).
    #[inline(always)]
    fn band_side(&mut self, k: usize, rows: &BandRows) -> BandSide {
        let s = &mut self.slots[k];
        if s.band == BandRows::UNCLASSIFIED {
            s.band = rows.side(&s.clip.position);
        }
        s.band
    }

    /// The window vertex of slot `k < S` and its position, projected into
    /// the slot by `project` (which returns the position) on first use.
    /// Takes the two arrays apart so the caller may keep borrowing the clip
    /// vertices; a reference, so a caller that needs only the position
    /// copies nothing else.
    #[inline(always)]
    fn window_of<'w>(
        slots: &[Slot<N>; S],
        windows: &'w mut [WindowVertex<N>; S],
        k: usize,
        project: impl FnOnce(&ClipVertex<N>, &mut WindowVertex<N>) -> (i32, i32),
    ) -> (&'w WindowVertex<N>, (i32, i32)) {
        let w = &mut windows[k];
        // A vertex projected just now: its position as `project` returns
        // it, not read back (the stores' widths are the callee's).
        let position = if w.inv_w.is_unset() { project(&slots[k].clip, w) } else { (w.x, w.y) };
        (w, position)
    }
}

/// Where [`Pipeline::assemble`] gets a triangle's vertices after the divide.
trait WindowVertices<const N: usize> {
    /// `f` of the three vertices, projected, by reference: from a cache
    /// they are not copied (a copy stored and reloaded in other widths
    /// stalled the host's store forwarding).
    fn with_triangle<R>(
        &mut self,
        stats: &mut DrawStats,
        f: impl FnOnce([&WindowVertex<N>; 3], &mut DrawStats) -> R,
    ) -> R;

    /// The three vertices' window positions, when they can be read without
    /// copying the vertices (from a cache, projecting on first use);
    /// `None` otherwise.
    fn positions(&mut self) -> Option<[(i32, i32); 3]> {
        None
    }

    /// Whether the vertices are the projections of the clip vertices whose
    /// outcodes the caller tested: then, inside the guard band, their
    /// positions are in range ([`GUARD_BAND_IN_RANGE`]). `false` where a
    /// vertex may be shaded again on the way (a shader that breaks its
    /// purity could then move it anywhere).
    ///
    /// [`GUARD_BAND_IN_RANGE`]: crate::setup::triangle::GUARD_BAND_IN_RANGE
    const TESTED_POSITIONS: bool = true;
}

/// Vertices projected one at a time by a closure; `TESTED` as
/// [`WindowVertices::TESTED_POSITIONS`].
struct Projected<F, const TESTED: bool>(F);

impl<const N: usize, const TESTED: bool, F: FnMut(usize, &mut DrawStats) -> WindowVertex<N>> WindowVertices<N>
    for Projected<F, TESTED>
{
    const TESTED_POSITIONS: bool = TESTED;

    #[inline(always)]
    fn with_triangle<R>(
        &mut self,
        stats: &mut DrawStats,
        f: impl FnOnce([&WindowVertex<N>; 3], &mut DrawStats) -> R,
    ) -> R {
        let v = [(self.0)(0, stats), (self.0)(1, stats), (self.0)(2, stats)];
        f(v.each_ref(), stats)
    }
}

/// A cached triangle's vertices: slots `ks` of a [`VertexCache`], each
/// projected by `project` on first use.
struct CachedWindows<'c, const N: usize, const S: usize, P> {
    slots: &'c [Slot<N>; S],
    windows: &'c mut [WindowVertex<N>; S],
    ks: [usize; 3],
    project: P,
}

impl<const N: usize, const S: usize, P: Fn(&ClipVertex<N>, &mut WindowVertex<N>) -> (i32, i32)> WindowVertices<N>
    for CachedWindows<'_, N, S, P>
{
    #[inline(always)]
    fn with_triangle<R>(
        &mut self,
        stats: &mut DrawStats,
        f: impl FnOnce([&WindowVertex<N>; 3], &mut DrawStats) -> R,
    ) -> R {
        let Self { slots, windows, ks, project } = self;
        for &k in ks.iter() {
            VertexCache::window_of(slots, windows, k, |c, w| project(c, w));
        }
        f([&windows[ks[0]], &windows[ks[1]], &windows[ks[2]]], stats)
    }

    #[inline(always)]
    fn positions(&mut self) -> Option<[(i32, i32); 3]> {
        let Self { slots, windows, ks, project } = self;
        let mut at = |k: usize| VertexCache::window_of(slots, windows, k, |c, w| project(c, w)).1;
        // Not `ks.map`: its closure stayed out of line.
        Some([at(ks[0]), at(ks[1]), at(ks[2])])
    }
}

/// A copy of `wv` with its depths moved by `offset`, out of line: one
/// copy per setup instance inlined the offset's slope computation into
/// each (Cortex-M4 banded image: +7 KB of flash).
#[cold]
#[inline(never)]
fn offset_copy<const N: usize>(offset: &PolygonOffset, wv: [&WindowVertex<N>; 3]) -> [WindowVertex<N>; 3] {
    let mut v = wv.map(|p| *p);
    offset.offset_triangle(&mut v);
    v
}

/// A configured pipeline: vertex shader, fragment shader and fixed-function
/// state.
///
/// # Example
/// ```
/// use fixel::prelude::*;
///
/// let mut pixels = [Rgb888::BLACK; 16 * 16];
/// let mut fb = Framebuffer::color_only(ColorBuffer::new(&mut pixels, 16, 16).unwrap());
/// let vertices = [
///     ClipVertex::from_vec4(Vec4::from_f32(-1.0, -1.0, 0.0, 1.0), [fx(1.0), fx(0.0), fx(0.0)]),
///     ClipVertex::from_vec4(Vec4::from_f32(1.0, -1.0, 0.0, 1.0), [fx(0.0), fx(1.0), fx(0.0)]),
///     ClipVertex::from_vec4(Vec4::from_f32(-1.0, 1.0, 0.0, 1.0), [fx(0.0), fx(0.0), fx(1.0)]),
/// ];
/// let pipeline = Pipeline::new(PassThrough, VertexColor::<Rgb888>::new());
/// let stats = pipeline.draw(&mut fb, &vertices, Topology::TriangleList).unwrap();
/// // The lower-left half: 0 + 1 + ... + 15 pixels. Centres on the diagonal
/// // belong to the other half by the top-left rule.
/// assert_eq!(stats.fragments, 120);
/// ```
#[derive(Clone, Debug)]
pub struct Pipeline<VS, FS> {
    /// The vertex shader (and its uniforms).
    pub vertex: VS,
    /// The fragment shader (and its uniforms).
    pub fragment: FS,
    /// Culling, depth, interpolation, provoking vertex, scissor.
    pub state: RasterState,
    /// The window rectangle NDC maps to; `None` uses the colour buffer's
    /// rectangle. Set it to the whole frame when drawing into a band.
    /// Nothing is drawn outside it (clipping is done against a guard band
    /// larger than the view volume, and the rasterizer clips exactly to the
    /// viewport, the scissor and the buffer).
    pub viewport: Option<PixelRect>,
    clip_space: ClipSpace,
    volume: ClipVolume,
}

impl<VS, FS> Pipeline<VS, FS> {
    /// A pipeline with default state (see [`RasterState::new`]) and OpenGL
    /// clip space.
    #[must_use]
    pub fn new(vertex: VS, fragment: FS) -> Self {
        Self {
            vertex,
            fragment,
            state: RasterState::new(),
            viewport: None,
            clip_space: ClipSpace::NegOneToOne,
            volume: ClipVolume::new(ClipSpace::NegOneToOne),
        }
    }

    /// With the given fixed-function state.
    #[must_use]
    pub fn with_state(mut self, state: RasterState) -> Self {
        self.state = state;
        self
    }

    /// With a viewport rectangle.
    #[must_use]
    pub fn with_viewport(mut self, viewport: PixelRect) -> Self {
        self.viewport = Some(viewport);
        self
    }

    /// With the given clip-space depth convention (drops user clip planes).
    #[must_use]
    pub fn with_clip_space(mut self, space: ClipSpace) -> Self {
        self.clip_space = space;
        self.volume = ClipVolume::new(space);
        self
    }

    /// Adds a user clip plane `H` in clip space: points with `H . p < 0` are
    /// removed. At most [`MAX_USER_PLANES`](crate::clip::MAX_USER_PLANES).
    pub fn add_clip_plane(&mut self, plane: crate::clip::ClipPlane) -> Result<(), Error> {
        self.volume.add_plane(plane)
    }

    /// The clip volume (view volume, guard band and user planes).
    #[must_use]
    pub fn clip_volume(&self) -> &ClipVolume {
        &self.volume
    }

    pub(crate) fn viewport_for<C: Copy, D: DepthFormat>(&self, fb: &Framebuffer<'_, C, D>) -> Result<Viewport, Error> {
        self.viewport_in(fb.color.rect())
    }

    /// The viewport of a draw whose target covers `target` (used when
    /// [`viewport`](Self::viewport) is `None`).
    pub(crate) fn viewport_in(&self, target: PixelRect) -> Result<Viewport, Error> {
        let rect = self.viewport.unwrap_or(target);
        // The origin's bound that `GUARD_BAND_IN_RANGE` (which assembly relies
        // on) is asserted for: change both together.
        let m = MAX_TARGET_SIZE as i32;
        if rect.is_empty() || rect.x0().abs() > m || rect.y0().abs() > m {
            return Err(Error::InvalidRect);
        }
        Ok(Viewport { rect, clip_space: self.clip_space })
    }

    /// Draws a non-indexed vertex stream.
    pub fn draw<const N: usize, C, D>(
        &self,
        fb: &mut Framebuffer<'_, C, D>,
        vertices: &[VS::Input],
        topology: Topology,
    ) -> Result<DrawStats, Error>
    where
        VS: VertexShader<N>,
        FS: FragmentShader<N>,
        C: Copy + Merge<FS::Color>,
        D: DepthFormat,
    {
        if topology == Topology::TriangleList {
            let vp = self.viewport_for(fb)?;
            let clip = raster::clip_rect(fb, &self.state);
            let mut fragments = 0;
            let mut stats = self.for_each_setup_list(vertices, &vp, &clip, FullSetup(SampleExtent::Centre), |t| {
                fragments += raster::draw_setup(fb, t, &self.fragment, &self.state);
            });
            stats.fragments = fragments;
            return Ok(stats);
        }
        let mut cache = VertexCache::<N, 4>::new();
        self.run(fb, vertices, vertices.len(), |k| k, topology, &mut cache)
    }

    /// Draws an indexed vertex stream with a small internal vertex cache.
    pub fn draw_indexed<const N: usize, C, D, I: Index>(
        &self,
        fb: &mut Framebuffer<'_, C, D>,
        vertices: &[VS::Input],
        indices: &[I],
        topology: Topology,
    ) -> Result<DrawStats, Error>
    where
        VS: VertexShader<N>,
        FS: FragmentShader<N>,
        C: Copy + Merge<FS::Color>,
        D: DepthFormat,
    {
        let mut cache = VertexCache::<N, 16>::new();
        self.draw_indexed_cached(fb, vertices, indices, topology, &mut cache)
    }

    /// Draws an indexed vertex stream through a caller-supplied vertex cache
    /// (choose `S` to fit the mesh's reuse distance and the RAM you have).
    pub fn draw_indexed_cached<const N: usize, const S: usize, C, D, I: Index>(
        &self,
        fb: &mut Framebuffer<'_, C, D>,
        vertices: &[VS::Input],
        indices: &[I],
        topology: Topology,
        cache: &mut VertexCache<N, S>,
    ) -> Result<DrawStats, Error>
    where
        VS: VertexShader<N>,
        FS: FragmentShader<N>,
        C: Copy + Merge<FS::Color>,
        D: DepthFormat,
    {
        check_indices(indices, vertices.len())?;
        self.run(fb, vertices, indices.len(), |k| indices[k].to_usize(), topology, cache)
    }

    fn run<const N: usize, const S: usize, C, D>(
        &self,
        fb: &mut Framebuffer<'_, C, D>,
        vertices: &[VS::Input],
        stream_len: usize,
        index_of: impl Fn(usize) -> usize,
        topology: Topology,
        cache: &mut VertexCache<N, S>,
    ) -> Result<DrawStats, Error>
    where
        VS: VertexShader<N>,
        FS: FragmentShader<N>,
        C: Copy + Merge<FS::Color>,
        D: DepthFormat,
    {
        let vp = self.viewport_for(fb)?;
        let clip = raster::clip_rect(fb, &self.state);
        let mut fragments = 0;
        let centre = SampleExtent::Centre;
        let mut stats =
            self.for_each_setup(vertices, stream_len, index_of, topology, cache, &vp, &clip, FullSetup(centre), |t| {
                fragments += raster::draw_setup(fb, t, &self.fragment, &self.state);
            })?;
        stats.fragments = fragments;
        Ok(stats)
    }

    /// The geometry half of a draw: vertex shading (cached), primitive
    /// assembly, trivial rejection, clipping, divide and viewport, and
    /// triangle setup (culling, edges) against `clip` within the viewport
    /// (the guard band lets clipped triangles reach beyond it) as far as
    /// `stage` says (the full setup, or the oriented triangle a display list
    /// stores); every triangle that survives is handed to `emit`. The
    /// fragment half is [`raster::draw_setup`] (or the multisample
    /// rasterizer); splitting them lets a frame be set up once and
    /// rasterized band by band.
    #[allow(clippy::too_many_arguments)]
    pub(crate) fn for_each_setup<const N: usize, const S: usize, St: SetupStage<N>>(
        &self,
        vertices: &[VS::Input],
        stream_len: usize,
        index_of: impl Fn(usize) -> usize,
        topology: Topology,
        cache: &mut VertexCache<N, S>,
        vp: &Viewport,
        clip: &PixelRect,
        stage: St,
        mut emit: impl FnMut(&St::Output),
    ) -> Result<DrawStats, Error>
    where
        VS: VertexShader<N>,
        FS: FragmentShader<N>,
    {
        let clip = &clip.intersect(&vp.rect);
        cache.clear();
        let rows = BandRows::new(&vp.rect, clip);
        let mut stats = DrawStats::default();
        for n in 0..topology.triangle_count(stream_len) {
            let idx = topology.triangle(n).map(&index_of);
            if idx.iter().any(|&i| i >= vertices.len()) {
                return Err(Error::IndexOutOfBounds {
                    index: idx.iter().copied().max().unwrap_or(0),
                    len: vertices.len(),
                });
            }
            stats.primitives += 1;
            self.triangle(vertices, idx, cache, vp, clip, rows, stage, &mut stats, &mut emit);
        }
        Ok(stats)
    }

    /// [`for_each_setup`](Self::for_each_setup) for a non-indexed triangle
    /// list, whose vertices are never shared: no cache (and the same clip
    /// within the viewport).
    pub(crate) fn for_each_setup_list<const N: usize, St: SetupStage<N>>(
        &self,
        vertices: &[VS::Input],
        vp: &Viewport,
        clip: &PixelRect,
        stage: St,
        mut emit: impl FnMut(&St::Output),
    ) -> DrawStats
    where
        VS: VertexShader<N>,
        FS: FragmentShader<N>,
    {
        let clip = &clip.intersect(&vp.rect);
        let rows = BandRows::new(&vp.rect, clip);
        let mut stats = DrawStats::default();
        for t in vertices.chunks_exact(3) {
            stats.primitives += 1;
            self.triangle_uncached([&t[0], &t[1], &t[2]], vp, clip, rows, stage, &mut stats, &mut emit);
        }
        stats
    }

    #[allow(clippy::too_many_arguments)]
    pub(crate) fn triangle<const N: usize, const S: usize, St: SetupStage<N>>(
        &self,
        vertices: &[VS::Input],
        idx: [usize; 3],
        cache: &mut VertexCache<N, S>,
        vp: &Viewport,
        clip: &PixelRect,
        rows: BandRows,
        stage: St,
        stats: &mut DrawStats,
        emit: &mut impl FnMut(&St::Output),
    ) where
        VS: VertexShader<N>,
        FS: FragmentShader<N>,
    {
        let ks = idx.map(crate::math::small_rem::rem::<S>);
        if ks[0] == ks[1] || ks[1] == ks[2] || ks[0] == ks[2] {
            // Two vertices share a slot: one may evict the other mid-way.
            self.triangle_sharing_slots(vertices, idx, cache, vp, clip, rows, stage, stats, emit);
            return;
        }
        // Each vertex has a slot of its own for the whole triangle.
        let mut fresh = [0; 3];
        for (c, i) in fresh.iter_mut().zip(idx) {
            *c = cache.fill(i, &vertices[i], &self.vertex, &self.volume, stats).1;
        }
        if rows.rejects(|k| cache.band_side(ks[k], &rows)) {
            stats.rejected += 1;
            return;
        }
        let VertexCache { slots, windows } = cache;
        let s = ks.map(|k| &slots[k]);
        let codes = if HAND_ON { fresh } else { s.map(|s| s.outcode.0) };
        let window = CachedWindows {
            slots,
            windows,
            ks,
            project: |c: &ClipVertex<N>, w: &mut WindowVertex<N>| self.window_vertex_into(vp, c, w),
        };
        self.assemble(s.map(|s| &s.clip), || codes, window, vp, clip, stage, stats, emit);
    }

    /// [`triangle`](Self::triangle) when two of its vertices map to the same
    /// cache slot: the clip vertices are copied out first, and a vertex
    /// evicted by another one of the triangle is shaded again when it is
    /// projected.
    #[allow(clippy::too_many_arguments)]
    #[inline(never)]
    fn triangle_sharing_slots<const N: usize, const S: usize, St: SetupStage<N>>(
        &self,
        vertices: &[VS::Input],
        idx: [usize; 3],
        cache: &mut VertexCache<N, S>,
        vp: &Viewport,
        clip: &PixelRect,
        rows: BandRows,
        stage: St,
        stats: &mut DrawStats,
        emit: &mut impl FnMut(&St::Output),
    ) where
        VS: VertexShader<N>,
        FS: FragmentShader<N>,
    {
        let mut cv = [VertexCache::<N, S>::EMPTY.clip; 3];
        let mut codes = [0u16; 3];
        for k in 0..3 {
            let s = cache.slot(idx[k], &vertices[idx[k]], &self.vertex, &self.volume, stats);
            cv[k] = s.clip;
            codes[k] = s.outcode.0;
        }
        if rows.rejects_triangle(cv.each_ref().map(|v| &v.position)) {
            stats.rejected += 1;
            return;
        }
        let window = |k: usize, stats: &mut DrawStats| {
            let slot = cache.fill(idx[k], &vertices[idx[k]], &self.vertex, &self.volume, stats).0;
            *VertexCache::window_of(&cache.slots, &mut cache.windows, slot, |c, w| self.window_vertex_into(vp, c, w)).0
        };
        // Shaded again, an evicted vertex is not the one its outcode is of.
        let window = Projected::<_, false>(window);
        self.assemble([&cv[0], &cv[1], &cv[2]], || codes, window, vp, clip, stage, stats, emit);
    }

    /// A triangle whose vertices are used once (a non-indexed list): no
    /// cache, the three vertices shaded and projected directly.
    #[allow(clippy::too_many_arguments)]
    pub(crate) fn triangle_uncached<const N: usize, St: SetupStage<N>>(
        &self,
        input: [&VS::Input; 3],
        vp: &Viewport,
        clip: &PixelRect,
        rows: BandRows,
        stage: St,
        stats: &mut DrawStats,
        emit: &mut impl FnMut(&St::Output),
    ) where
        VS: VertexShader<N>,
        FS: FragmentShader<N>,
    {
        let cv = [self.vertex.shade(input[0]), self.vertex.shade(input[1]), self.vertex.shade(input[2])];
        stats.vertices_shaded += 3;
        let cvr = [&cv[0], &cv[1], &cv[2]];
        if rows.rejects_triangle(cvr.map(|v| &v.position)) {
            stats.rejected += 1;
            return;
        }
        // Through the references: `cv.map` would copy the vertices.
        let codes = || cvr.map(|v| self.volume.outcode(v.position).0);
        let window = |k: usize, _: &mut DrawStats| self.window_vertex(vp, &cv[k % 3]);
        self.assemble(cvr, codes, Projected::<_, true>(window), vp, clip, stage, stats, emit);
    }

    /// Trivial rejection, clipping when needed, projection and setup of one
    /// triangle that the caller's band test kept; `codes()` gives the
    /// vertices' outcodes (from a cache, or computed only now: in a band
    /// drawn by redrawing the scene most triangles lie outside it, and the
    /// decision is the same in either order), `window(k)` projects vertex
    /// `k` (possibly from a cache).
    #[allow(clippy::too_many_arguments)]
    fn assemble<const N: usize, St: SetupStage<N>, W: WindowVertices<N>>(
        &self,
        cv: [&ClipVertex<N>; 3],
        codes: impl FnOnce() -> [u16; 3],
        mut window: W,
        vp: &Viewport,
        clip: &PixelRect,
        stage: St,
        stats: &mut DrawStats,
        emit: &mut impl FnMut(&St::Output),
    ) where
        FS: FragmentShader<N>,
    {
        let codes = codes();
        if codes[0] & codes[1] & codes[2] != 0 {
            stats.rejected += 1;
            return;
        }
        let provoking = match self.state.provoking {
            ProvokingVertex::First => 0,
            ProvokingVertex::Last => 2,
        };
        let crossing = codes[0] | codes[1] | codes[2];
        if crossing == 0 {
            // A triangle the setup would reject at once (most often a culled
            // one) copies none of its vertices out of a cache: the
            // rejections read only the positions.
            // The signed area the rejections found (never 0 for a passing
            // triangle), or 0 where they have not run yet. Every vertex is
            // inside the guard band, so its window position is in range
            // (`GUARD_BAND_IN_RANGE`): the rejections need not test it, where
            // the positions are those vertices' own.
            let (cull, front_face) = (self.state.cull, self.state.front_face);
            let rejections = if W::TESTED_POSITIONS { rejections_in_range } else { rejections_at };
            let mut area2 = 0;
            if let Some(p) = window.positions() {
                let Some(passed) = rejections(p, cull, front_face) else {
                    stats.triangles_set_up += 1;
                    return;
                };
                area2 = passed.area2();
            }
            window.with_triangle(stats, |wv, stats| {
                if area2 == 0 {
                    let Some(passed) = rejections(positions(wv), cull, front_face) else {
                        stats.triangles_set_up += 1;
                        return;
                    };
                    area2 = passed.area2();
                }
                // The provoking vertex's prepared varyings: projection
                // passes varyings through unchanged, so they are `prepare`
                // of its clip varyings, already computed.
                let flat = wv[provoking].varyings;
                self.setup(wv, flat, area2, clip, stage, stats, emit);
            });
            return;
        }
        let flat = self.fragment.prepare(cv[provoking].varyings);
        stats.clipped += 1;
        let mut poly = ClipPolygon::triangle(*cv[0], *cv[1], *cv[2]);
        poly.clip(&self.volume, crossing);
        let pv = poly.vertices();
        if pv.len() < 3 {
            return;
        }
        let first = self.window_vertex(vp, &pv[0]);
        let mut prev = self.window_vertex(vp, &pv[1]);
        for v in &pv[2..] {
            let next = self.window_vertex(vp, v);
            self.setup([&first, &prev, &next], flat, 0, clip, stage, stats, emit);
            prev = next;
        }
    }

    /// Projects a clipped vertex and lets the fragment shader
    /// [`prepare`](FragmentShader::prepare) its varyings.
    #[inline(always)]
    fn window_vertex<const N: usize>(&self, vp: &Viewport, v: &ClipVertex<N>) -> WindowVertex<N>
    where
        FS: FragmentShader<N>,
    {
        raster::prepared(&self.fragment, vp.project(v))
    }

    /// [`window_vertex`](Self::window_vertex) into `out` (a cache slot),
    /// its varyings prepared in place; returns its position (see
    /// [`HAND_ON`]).
    #[inline(always)]
    fn window_vertex_into<const N: usize>(
        &self,
        vp: &Viewport,
        v: &ClipVertex<N>,
        out: &mut WindowVertex<N>,
    ) -> (i32, i32)
    where
        FS: FragmentShader<N>,
    {
        if HAND_ON {
            let position = vp.project_into(v, out);
            out.varyings = self.fragment.prepare(out.varyings);
            position
        } else {
            *out = self.window_vertex(vp, v);
            (out.x, out.y)
        }
    }

    #[allow(clippy::too_many_arguments)]
    fn setup<const N: usize, St: SetupStage<N>>(
        &self,
        wv: [&WindowVertex<N>; 3],
        flat: [Fx; N],
        area2: i64,
        clip: &PixelRect,
        stage: St,
        stats: &mut DrawStats,
        emit: &mut impl FnMut(&St::Output),
    ) {
        stats.triangles_set_up += 1;
        // The offset moves depths only: the rejections of the positions
        // stand. Only with an offset are the vertices copied.
        let offset;
        let wv = if self.state.polygon_offset.is_none() {
            wv
        } else {
            offset = offset_copy(&self.state.polygon_offset, wv);
            offset.each_ref()
        };
        let set_up = if area2 != 0 {
            // Passed already (`area2` is that test's): only the facing again.
            stage.run_passed(wv, flat, Passed::of(area2, self.state.front_face), clip)
        } else {
            stage.run(wv, flat, self.state.cull, self.state.front_face, clip)
        };
        // By reference: moving the setup out of the option copied it.
        if let Some(t) = &set_up {
            stats.triangles_rasterized += 1;
            emit(t);
        }
    }

    /// Draws a line stream (non-indexed). Lines are clipped in homogeneous
    /// space, depth-tested, and shaded by the fragment shader with varyings
    /// interpolated linearly along the line.
    pub fn draw_lines<const N: usize, C, D>(
        &self,
        fb: &mut Framebuffer<'_, C, D>,
        vertices: &[VS::Input],
        topology: LineTopology,
    ) -> Result<DrawStats, Error>
    where
        VS: VertexShader<N>,
        FS: FragmentShader<N>,
        C: Copy + Merge<FS::Color>,
        D: DepthFormat,
    {
        self.lines(fb, vertices, vertices.len(), |k| k, topology)
    }

    /// Draws an indexed line stream (e.g. the edge list of a wireframe).
    pub fn draw_lines_indexed<const N: usize, C, D, I: Index>(
        &self,
        fb: &mut Framebuffer<'_, C, D>,
        vertices: &[VS::Input],
        indices: &[I],
        topology: LineTopology,
    ) -> Result<DrawStats, Error>
    where
        VS: VertexShader<N>,
        FS: FragmentShader<N>,
        C: Copy + Merge<FS::Color>,
        D: DepthFormat,
    {
        check_indices(indices, vertices.len())?;
        self.lines(fb, vertices, indices.len(), |k| indices[k].to_usize(), topology)
    }

    /// Draws every vertex as a point of side `size` pixels (`GL_POINTS`;
    /// clamped to `1..=`[`MAX_POINT_SIZE`](crate::raster::MAX_POINT_SIZE)):
    /// see [`raster::point`] for the pixels. A point is drawn when its
    /// vertex is inside the clip volume (near, far, user planes and the
    /// guard band); its square is clipped to the viewport and scissor pixel
    /// by pixel, so a wide point slides off the edge of the view instead of
    /// vanishing at once.
    pub fn draw_points<const N: usize, C, D>(
        &self,
        fb: &mut Framebuffer<'_, C, D>,
        vertices: &[VS::Input],
        size: u32,
    ) -> Result<DrawStats, Error>
    where
        VS: VertexShader<N>,
        FS: FragmentShader<N>,
        C: Copy + Merge<FS::Color>,
        D: DepthFormat,
    {
        self.points(fb, vertices, vertices.len(), |k| k, size)
    }

    /// Draws the vertices `indices` names as points (see
    /// [`draw_points`](Self::draw_points)).
    pub fn draw_points_indexed<const N: usize, C, D, I: Index>(
        &self,
        fb: &mut Framebuffer<'_, C, D>,
        vertices: &[VS::Input],
        indices: &[I],
        size: u32,
    ) -> Result<DrawStats, Error>
    where
        VS: VertexShader<N>,
        FS: FragmentShader<N>,
        C: Copy + Merge<FS::Color>,
        D: DepthFormat,
    {
        check_indices(indices, vertices.len())?;
        self.points(fb, vertices, indices.len(), |k| indices[k].to_usize(), size)
    }

    fn points<const N: usize, C, D>(
        &self,
        fb: &mut Framebuffer<'_, C, D>,
        vertices: &[VS::Input],
        stream_len: usize,
        index_of: impl Fn(usize) -> usize,
        size: u32,
    ) -> Result<DrawStats, Error>
    where
        VS: VertexShader<N>,
        FS: FragmentShader<N>,
        C: Copy + Merge<FS::Color>,
        D: DepthFormat,
    {
        let vp = self.viewport_for(fb)?;
        let clip = raster::clip_rect(fb, &self.state).intersect(&vp.rect);
        let mut stats = DrawStats::default();
        for k in 0..stream_len {
            let i = index_of(k);
            let Some(input) = vertices.get(i) else {
                return Err(Error::IndexOutOfBounds { index: i, len: vertices.len() });
            };
            stats.primitives += 1;
            stats.vertices_shaded += 1;
            let v = self.vertex.shade(input);
            if self.volume.outcode(v.position) != Outcode::INSIDE {
                stats.rejected += 1;
                continue;
            }
            stats.fragments +=
                raster::point::draw(fb, &self.window_vertex(&vp, &v), size, &clip, &self.fragment, &self.state);
        }
        Ok(stats)
    }

    fn lines<const N: usize, C, D>(
        &self,
        fb: &mut Framebuffer<'_, C, D>,
        vertices: &[VS::Input],
        stream_len: usize,
        index_of: impl Fn(usize) -> usize,
        topology: LineTopology,
    ) -> Result<DrawStats, Error>
    where
        VS: VertexShader<N>,
        FS: FragmentShader<N>,
        C: Copy + Merge<FS::Color>,
        D: DepthFormat,
    {
        let vp = self.viewport_for(fb)?;
        let clip = raster::clip_rect(fb, &self.state).intersect(&vp.rect);
        self.for_each_segment(vertices, stream_len, index_of, topology, &vp, |a, b, include_last| {
            line::draw(fb, a, b, include_last, &clip, &self.fragment, &self.state)
        })
    }

    /// The geometry half of a line draw: vertex shading (cached), assembly,
    /// clipping, divide and viewport. Every visible segment goes to `emit`
    /// with whether its last pixel belongs to it (not where a strip's next
    /// segment starts); `emit` returns the fragments it wrote.
    pub(crate) fn for_each_segment<const N: usize>(
        &self,
        vertices: &[VS::Input],
        stream_len: usize,
        index_of: impl Fn(usize) -> usize,
        topology: LineTopology,
        vp: &Viewport,
        mut emit: impl FnMut(&WindowVertex<N>, &WindowVertex<N>, bool) -> u32,
    ) -> Result<DrawStats, Error>
    where
        VS: VertexShader<N>,
        FS: FragmentShader<N>,
    {
        let mut cache = VertexCache::<N, 4>::new();
        let mut stats = DrawStats::default();
        for n in 0..topology.segment_count(stream_len) {
            let (pos, include_last) = topology.segment(n, stream_len);
            let idx = pos.map(&index_of);
            if idx.iter().any(|&i| i >= vertices.len()) {
                return Err(Error::IndexOutOfBounds { index: idx[0].max(idx[1]), len: vertices.len() });
            }
            stats.primitives += 1;
            let a = cache.slot(idx[0], &vertices[idx[0]], &self.vertex, &self.volume, &mut stats).clip;
            let b = cache.slot(idx[1], &vertices[idx[1]], &self.vertex, &self.volume, &mut stats).clip;
            let Some((a, b)) = clip_segment(&self.volume, a, b) else {
                stats.rejected += 1;
                continue;
            };
            let (wa, wb) =
                self.state.polygon_offset.offset_line(self.window_vertex(vp, &a), self.window_vertex(vp, &b));
            stats.fragments += emit(&wa, &wb, include_last);
        }
        Ok(stats)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::math::{DVec4, Fx64};
    use crate::setup::{CullMode, FrontFace};

    /// The cached path, which rejects culled and degenerate triangles from
    /// the cache's positions before copying their vertices, draws the same
    /// pixels with the same statistics as the uncached list of the same
    /// triangles, in every cull mode and winding, with clipped, degenerate,
    /// shared-slot and far-outside triangles among them.
    #[test]
    fn cached_draws_equal_uncached_lists() {
        use crate::color::Rgba8888;
        use crate::shaders::SolidColor;
        use crate::target::{ColorBuffer, DepthBuffer, DepthState, Framebuffer};
        use crate::vertex::PassThrough;
        let mut s = 0x0dd_ba11u32;
        let mut rnd = |m: u32| {
            s ^= s << 13;
            s ^= s >> 17;
            s ^= s << 5;
            s % m
        };
        // Mostly on screen, some far outside the guard band or behind w = 0.
        let vertices: std::vec::Vec<ClipVertex<0>> = (0..40)
            .map(|k| {
                let mut c = |r: u32| Fx64::from_bits(((rnd(2 * r) as i64) - r as i64) << 20);
                let w = if k % 13 == 0 { -Fx64::ONE } else { Fx64::ONE };
                let r = if k % 7 == 0 { 40 << 12 } else { 1 << 12 };
                ClipVertex::new(DVec4::new(c(r), c(r), c(1 << 11), w), [])
            })
            .collect();
        // Random triangles, some with a repeated vertex (zero area) and some
        // whose vertices share a cache slot (indices 8 apart).
        let indices: std::vec::Vec<u16> = (0..300)
            .map(|k| match k % 9 {
                4 => (k / 3) as u16 % 40,
                7 => (rnd(32) as u16 + 8 * (k % 3) as u16) % 40,
                _ => rnd(40) as u16,
            })
            .collect();
        let list: std::vec::Vec<ClipVertex<0>> = indices.iter().map(|&i| vertices[i as usize]).collect();
        for cull in [CullMode::None, CullMode::Back, CullMode::Front] {
            for front in [FrontFace::Ccw, FrontFace::Cw] {
                let state =
                    RasterState::new().with_cull(cull).with_front_face(front).with_depth(DepthState::LESS_EQUAL_WRITE);
                let pipeline = Pipeline::new(PassThrough, SolidColor(Rgba8888::WHITE)).with_state(state);
                let draw = |cached: bool| {
                    let (mut c, mut d) = (std::vec![Rgba8888::BLACK; 64 * 48], std::vec![u32::MAX; 64 * 48]);
                    let mut fb = Framebuffer::new(
                        ColorBuffer::new(&mut c, 64, 48).unwrap(),
                        DepthBuffer::new(&mut d, 64, 48).unwrap(),
                    )
                    .unwrap();
                    let stats = if cached {
                        let mut cache = VertexCache::<0, 8>::new();
                        pipeline.draw_indexed_cached(&mut fb, &vertices, &indices, Topology::TriangleList, &mut cache)
                    } else {
                        pipeline.draw(&mut fb, &list, Topology::TriangleList)
                    };
                    (stats.unwrap(), c)
                };
                let ((cached, cached_pixels), (listed, listed_pixels)) = (draw(true), draw(false));
                let counts = |s: &DrawStats| {
                    (s.primitives, s.rejected, s.clipped, s.triangles_set_up, s.triangles_rasterized, s.fragments)
                };
                assert_eq!(counts(&cached), counts(&listed), "{cull:?} {front:?}");
                assert!(cached_pixels == listed_pixels, "{cull:?} {front:?}");
                assert!(cached.triangles_rasterized > 10 && cached.triangles_set_up > cached.triangles_rasterized);
            }
        }
    }
}
