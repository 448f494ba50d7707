//! The fragment stage (lecture 4, "fragment shading"): a user fragment shader
//! turns each covered sample's interpolated data into a colour, or discards
//! it.

use crate::math::Fx;
use crate::target::Depth;

/// What the rasterizer hands a fragment shader for one covered pixel.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Fragment<const N: usize> {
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
}

/// A fragment shader: colours a [`Fragment`], or discards it with `None`.
///
/// A discarded fragment writes neither colour nor depth.
pub trait FragmentShader<const N: usize> {
    /// The colour this shader outputs; the colour buffer converts it with
    /// [`FromColor`](crate::color::FromColor).
    type Color: Copy;

    /// Shades one fragment.
    fn shade(&self, fragment: &Fragment<N>) -> Option<Self::Color>;
}
