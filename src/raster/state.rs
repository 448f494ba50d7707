//! [`RasterState`]: the fixed-function settings of rasterization and
//! fragment merging.

use super::Interpolation;
use crate::color::{BlendMode, ColorMask};
use crate::setup::{CullMode, FrontFace};
use crate::target::{DepthState, PixelRect, PolygonOffset, StencilTest};

/// Which vertex of a triangle gives the varyings of flat shading.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub enum ProvokingVertex {
    /// The first vertex (Direct3D, or OpenGL's first-vertex convention).
    First,
    /// The last vertex (OpenGL's default).
    #[default]
    Last,
}

/// Settings shared by the pipeline and the direct rasterizer entry points.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
#[non_exhaustive]
pub struct RasterState {
    /// Back-face culling.
    pub cull: CullMode,
    /// Which winding faces the viewer.
    pub front_face: FrontFace,
    /// The depth test and depth writes (ignored without a depth buffer).
    pub depth: DepthState,
    /// How varyings are interpolated.
    pub interpolation: Interpolation,
    /// The vertex flat shading takes its varyings from.
    pub provoking: ProvokingVertex,
    /// Only pixels inside this rectangle (frame coordinates) are written;
    /// `None` writes the whole target.
    pub scissor: Option<PixelRect>,
    /// How fragment colours merge with the buffer.
    pub blend: BlendMode,
    /// The stencil test and its operations (see [`stencil`](crate::target::stencil));
    /// `None` (the default) disables it. Ignored without a stencil buffer.
    pub stencil: Option<StencilTest>,
    /// The colour channels a draw may write (default: all).
    pub color_mask: ColorMask,
    /// The depth bias of every primitive (default: none); see
    /// [`PolygonOffset`].
    pub polygon_offset: PolygonOffset,
}

impl RasterState {
    /// The defaults: no culling, counter-clockwise front faces, `LESS` with
    /// writes, perspective-correct varyings, last provoking vertex, no
    /// scissor, no blending, no stencil test, all colour channels written,
    /// no polygon offset.
    #[must_use]
    pub fn new() -> Self {
        Self::default()
    }

    /// With the given culling.
    #[must_use]
    pub const fn with_cull(mut self, cull: CullMode) -> Self {
        self.cull = cull;
        self
    }

    /// With the given front-face winding.
    #[must_use]
    pub const fn with_front_face(mut self, f: FrontFace) -> Self {
        self.front_face = f;
        self
    }

    /// With the given depth state.
    #[must_use]
    pub const fn with_depth(mut self, depth: DepthState) -> Self {
        self.depth = depth;
        self
    }

    /// With the given interpolation mode.
    #[must_use]
    pub const fn with_interpolation(mut self, i: Interpolation) -> Self {
        self.interpolation = i;
        self
    }

    /// With the given provoking vertex.
    #[must_use]
    pub const fn with_provoking(mut self, p: ProvokingVertex) -> Self {
        self.provoking = p;
        self
    }

    /// With the given blend mode.
    #[must_use]
    pub const fn with_blend(mut self, blend: BlendMode) -> Self {
        self.blend = blend;
        self
    }

    /// With a scissor rectangle.
    #[must_use]
    pub const fn with_scissor(mut self, s: Option<PixelRect>) -> Self {
        self.scissor = s;
        self
    }

    /// With the given stencil test (`None` disables it).
    #[must_use]
    pub const fn with_stencil(mut self, s: Option<StencilTest>) -> Self {
        self.stencil = s;
        self
    }

    /// With the given colour write mask.
    #[must_use]
    pub const fn with_color_mask(mut self, m: ColorMask) -> Self {
        self.color_mask = m;
        self
    }

    /// With the given polygon offset.
    #[must_use]
    pub const fn with_polygon_offset(mut self, o: PolygonOffset) -> Self {
        self.polygon_offset = o;
        self
    }
}
