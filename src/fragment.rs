//! The fragment stage (lecture 4, "fragment shading"): a user fragment shader
//! turns each covered sample's interpolated data into a colour, or discards
//! it.

use crate::math::Fx;
use crate::raster::interpolate::{Cursor, Interpolants};
use crate::target::Depth;

/// What the rasterizer hands a fragment shader for one covered pixel.
#[derive(Clone, Copy, Debug)]
pub struct Fragment<'a, const N: usize> {
    /// Pixel column in frame coordinates.
    pub x: i32,
    /// Pixel row in frame coordinates (0 at the top).
    pub y: i32,
    /// Window depth at the pixel centre (already tested when a depth buffer
    /// is attached: early depth test).
    pub depth: Depth,
    /// Whether the primitive faces the viewer (see
    /// [`FrontFace`](crate::setup::FrontFace)). Lines and points are front
    /// facing.
    pub front_facing: bool,
    /// The varyings interpolated at the pixel centre as the pipeline's
    /// [`Interpolation`](crate::raster::Interpolation) mode says.
    pub varyings: [Fx; N],
    source: Option<(&'a Interpolants<N>, &'a Cursor<N>)>,
}

impl<const N: usize> Fragment<'static, N> {
    /// A fragment with no triangle behind it (no derivatives), e.g. for lines
    /// or for testing a shader.
    #[must_use]
    pub const fn new(x: i32, y: i32, depth: Depth, front_facing: bool, varyings: [Fx; N]) -> Self {
        Self { x, y, depth, front_facing, varyings, source: None }
    }
}

impl<'a, const N: usize> Fragment<'a, N> {
    pub(crate) fn with_source(
        x: i32,
        y: i32,
        depth: Depth,
        front_facing: bool,
        varyings: [Fx; N],
        interp: &'a Interpolants<N>,
        cursor: &'a Cursor<N>,
    ) -> Self {
        Self { x, y, depth, front_facing, varyings, source: Some((interp, cursor)) }
    }

    /// The screen-space derivatives `(dv/dx, dv/dy)` of varying `i` at this
    /// pixel, per pixel, for the interpolation mode in use (for
    /// perspective-correct varyings they vary across the triangle: the
    /// quotient rule with the pixel's reciprocal of `1/w`, within a step or
    /// two of the exact value). `None` for fragments of lines and points, or
    /// when `i >= N`.
    ///
    /// Computed on demand, so shaders that do not ask pay nothing; used for
    /// texture level-of-detail.
    #[must_use]
    pub fn derivatives(&self, i: usize) -> Option<(Fx, Fx)> {
        self.derivatives_of([i]).map(|[d]| d)
    }

    /// [`derivatives`](Self::derivatives) of several varyings at once (e.g.
    /// `[u, v]` for a texture's level of detail): the perspective divide and
    /// the barycentric derivatives are computed once for all of them. `None`
    /// for fragments of lines and points, or when an index is `>= N`.
    #[must_use]
    pub fn derivatives_of<const K: usize>(&self, varyings: [usize; K]) -> Option<[(Fx, Fx); K]> {
        if varyings.iter().any(|&i| i >= N) {
            return None;
        }
        let (interp, cursor) = self.source.as_ref()?;
        Some(interp.derivatives(cursor, varyings))
    }

    /// The derivatives `(dv/dx, dv/dy)` of varying `i` interpolated
    /// linearly in screen space across the whole triangle: the same for
    /// every fragment of a triangle (the cheap, per-triangle approximation
    /// of [`derivatives`](Self::derivatives), used for per-triangle texture
    /// level-of-detail; exact in [`Interpolation::Linear`](crate::raster::Interpolation::Linear)
    /// mode). Four products, no division. `None` for fragments of lines and
    /// points, or when `i >= N`.
    #[must_use]
    pub fn affine_derivatives(&self, i: usize) -> Option<(Fx, Fx)> {
        if i >= N {
            return None;
        }
        let (interp, _) = self.source.as_ref()?;
        Some(interp.affine_derivatives(i))
    }
}

/// A fragment shader: colours a [`Fragment`], or discards it with `None`.
///
/// A discarded fragment writes neither colour nor depth.
pub trait FragmentShader<const N: usize> {
    /// The colour this shader outputs; the colour buffer merges it in with
    /// [`Merge`](crate::color::Merge).
    type Color: Copy;

    /// Shades one fragment.
    fn shade(&self, fragment: &Fragment<'_, N>) -> Option<Self::Color>;
}
