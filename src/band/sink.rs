//! [`DrawSink`]: where a scene's draw calls go — straight into a
//! framebuffer, into a display list, or into one band.

use crate::color::Merge;
use crate::fragment::FragmentShader;
use crate::pipeline::{DrawStats, Pipeline, VertexCache};
use crate::primitive::{Index, Topology};
use crate::setup::triangle::SetupStage;
use crate::target::{DepthFormat, Framebuffer, PixelRect};
use crate::vertex::VertexShader;
use crate::Error;

/// Something a scene draws triangles into, with pipelines whose fragment
/// shader type is `FS` and that produce `N` varyings.
///
/// Writing a scene once against this trait lets the same draw calls render
/// a whole frame ([`Framebuffer`]), record a frame into a
/// [`DisplayList`](super::DisplayList), or render one band of it
/// ([`FrameDraws`](super::FrameDraws) in [`BandRenderer`](super::BandRenderer)),
/// with bit-identical pixels.
pub trait DrawSink<FS, const N: usize> {
    /// Draws an indexed triangle stream through `cache`, like
    /// [`Pipeline::draw_indexed_cached`].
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
        I: Index;

    /// Draws a non-indexed triangle stream, like [`Pipeline::draw`].
    fn draw<VS>(
        &mut self,
        pipeline: &Pipeline<VS, FS>,
        vertices: &[VS::Input],
        topology: Topology,
    ) -> Result<DrawStats, Error>
    where
        VS: VertexShader<N>;
}

impl<C, D, FS, const N: usize> DrawSink<FS, N> for Framebuffer<'_, C, D>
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
        pipeline.draw_indexed_cached(self, vertices, indices, topology, cache)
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
        pipeline.draw(self, vertices, topology)
    }
}

/// The geometry half of an indexed draw for a frame covering `frame`, with
/// triangles set up against `clip` (the frame or one band of it, already
/// narrowed by the scissor) as far as `stage` says, and handed to `emit`. The vertex cache size of the non-indexed path matches
/// [`Pipeline::draw`].
#[allow(clippy::too_many_arguments)]
pub(crate) fn setup_indexed<VS, FS, I, St: SetupStage<N>, const N: usize, const S: usize>(
    pipeline: &Pipeline<VS, FS>,
    frame: PixelRect,
    clip: &PixelRect,
    stage: St,
    vertices: &[VS::Input],
    indices: &[I],
    topology: Topology,
    cache: &mut VertexCache<N, S>,
    emit: impl FnMut(&St::Output),
) -> Result<DrawStats, Error>
where
    VS: VertexShader<N>,
    FS: crate::fragment::FragmentShader<N>,
    I: Index,
{
    if let Some(&bad) = indices.iter().find(|i| i.to_usize() >= vertices.len()) {
        return Err(Error::IndexOutOfBounds { index: bad.to_usize(), len: vertices.len() });
    }
    let vp = pipeline.viewport_in(frame)?;
    let index_of = |k: usize| indices[k].to_usize();
    pipeline.for_each_setup(vertices, indices.len(), index_of, topology, cache, &vp, clip, stage, emit)
}

/// [`setup_indexed`] for a non-indexed stream.
pub(crate) fn setup_stream<VS, FS, St: SetupStage<N>, const N: usize>(
    pipeline: &Pipeline<VS, FS>,
    frame: PixelRect,
    clip: &PixelRect,
    stage: St,
    vertices: &[VS::Input],
    topology: Topology,
    emit: impl FnMut(&St::Output),
) -> Result<DrawStats, Error>
where
    VS: VertexShader<N>,
    FS: crate::fragment::FragmentShader<N>,
{
    let vp = pipeline.viewport_in(frame)?;
    if topology == Topology::TriangleList {
        // No vertex is shared: shaded per triangle, without a cache (as
        // `Pipeline::draw`).
        return Ok(pipeline.for_each_setup_list(vertices, &vp, clip, stage, emit));
    }
    let mut cache = VertexCache::<N, 4>::new();
    pipeline.for_each_setup(vertices, vertices.len(), |k| k, topology, &mut cache, &vp, clip, stage, emit)
}
