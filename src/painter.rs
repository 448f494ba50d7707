//! The painter's algorithm (lecture 9): sort triangles by eye-space depth and
//! draw them back to front, so nearer triangles paint over farther ones
//! without a depth buffer.
//!
//! As the notes warn, it fails for intersecting triangles and cyclic
//! overlaps (the z-buffer handles both); it is offered because it needs no
//! depth memory at all, which matters on the smallest devices, and because
//! transparent geometry must be drawn back to front anyway.

use crate::clip::BandRows;
use crate::color::Merge;
use crate::fragment::FragmentShader;
use crate::pipeline::{DrawStats, Pipeline, VertexCache};
use crate::primitive::Index;
use crate::raster;
use crate::setup::triangle::FullSetup;
use crate::setup::SampleExtent;
use crate::target::{DepthFormat, Framebuffer};
use crate::vertex::VertexShader;
use crate::Error;

/// One triangle's sort key: the sum of its vertices' clip `w` (eye-space
/// depth for a perspective projection; for an orthographic one `w = 1` and
/// the sum of clip `z` is used instead, see [`Pipeline::draw_indexed_sorted`]).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, PartialOrd, Ord)]
pub struct SortKey {
    /// Larger is farther.
    pub depth: i128,
    /// The triangle's position in the index list.
    pub triangle: u32,
}

impl<VS, FS> Pipeline<VS, FS> {
    /// Draws an indexed triangle list back to front (painter's algorithm),
    /// using `scratch` (one [`SortKey`] per triangle, caller memory) for the
    /// sort.
    ///
    /// The key of a triangle is the sum over its vertices of clip `w`, or of
    /// clip `z` when all three `w` are equal (orthographic views); ties keep
    /// index order. Depth testing still follows the pipeline state: use
    /// [`DepthState::DISABLED`](crate::target::DepthState::DISABLED) for the
    /// pure algorithm. Errors: [`Error::ScratchTooSmall`] when `scratch` has
    /// fewer entries than triangles, [`Error::IndexOutOfBounds`].
    pub fn draw_indexed_sorted<const N: usize, C, D, I: Index>(
        &self,
        fb: &mut Framebuffer<'_, C, D>,
        vertices: &[VS::Input],
        indices: &[I],
        scratch: &mut [SortKey],
    ) -> Result<DrawStats, Error>
    where
        VS: VertexShader<N>,
        FS: FragmentShader<N>,
        C: Copy + Merge<FS::Color>,
        D: DepthFormat,
    {
        let count = indices.len() / 3;
        if scratch.len() < count {
            return Err(Error::ScratchTooSmall { needed: count, available: scratch.len() });
        }
        if let Some(&bad) = indices.iter().find(|i| i.to_usize() >= vertices.len()) {
            return Err(Error::IndexOutOfBounds { index: bad.to_usize(), len: vertices.len() });
        }
        let keys = &mut scratch[..count];
        for (t, key) in keys.iter_mut().enumerate() {
            let p = [0, 1, 2].map(|k| self.vertex.shade(&vertices[indices[3 * t + k].to_usize()]).position);
            let ortho = p[0].w == p[1].w && p[1].w == p[2].w;
            let depth = p.iter().map(|v| if ortho { v.z.to_bits() as i128 } else { v.w.to_bits() as i128 }).sum();
            *key = SortKey { depth, triangle: t as u32 };
        }
        // Farthest first; equal depths in submission order.
        keys.sort_unstable_by(|a, b| b.depth.cmp(&a.depth).then(a.triangle.cmp(&b.triangle)));
        let vp = self.viewport_for(fb)?;
        let clip = raster::clip_rect(fb, &self.state).intersect(&vp.rect);
        let mut cache = VertexCache::<N, 4>::new();
        let rows = BandRows::new(&vp.rect, &clip);
        let mut stats = DrawStats::default();
        let mut fragments = 0;
        for key in keys.iter() {
            let t = key.triangle as usize;
            let idx = [0, 1, 2].map(|k| indices[3 * t + k].to_usize());
            stats.primitives += 1;
            self.triangle(
                vertices,
                idx,
                &mut cache,
                &vp,
                &clip,
                rows,
                FullSetup(SampleExtent::Centre),
                &mut stats,
                &mut |s| {
                    fragments += raster::draw_setup(fb, s, &self.fragment, &self.state);
                },
            );
        }
        stats.fragments = fragments;
        Ok(stats)
    }
}
