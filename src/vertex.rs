//! The vertex stage (lecture 4, "vertex processing"): a user vertex shader
//! maps each input vertex to a clip-space position and `N` varyings.

use crate::math::{DVec4, Fx};

/// A vertex in homogeneous clip space with `N` varyings, the output of the
/// vertex stage and the input of clipping.
///
/// A point is inside the view volume when `-w <= x, y <= w` and
/// `-w <= z <= w` (OpenGL clip space) or `0 <= z <= w` (zero-to-one clip
/// space); see [`ClipSpace`](crate::setup::ClipSpace).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct ClipVertex<const N: usize> {
    /// Homogeneous clip-space position `(x, y, z, w)` in 32.32 (the
    /// precision the sub-pixel grid needs; `Mat4 * v` produces it).
    pub position: DVec4,
    /// Values interpolated across the primitive (colours, texture
    /// coordinates, normals...), in whatever units the shaders agree on.
    pub varyings: [Fx; N],
}

impl<const N: usize> ClipVertex<N> {
    /// A clip vertex from a 16.16 position (widened exactly).
    #[must_use]
    pub const fn from_vec4(position: crate::math::Vec4, varyings: [Fx; N]) -> Self {
        Self { position: DVec4::from_vec4(position), varyings }
    }

    /// A clip vertex from its position and varyings.
    #[must_use]
    pub const fn new(position: DVec4, varyings: [Fx; N]) -> Self {
        Self { position, varyings }
    }
}

/// A vertex shader: turns one input vertex into a [`ClipVertex`].
///
/// Uniforms (matrices, lights, ...) are fields of the implementing type.
/// Shaders are pure: the same input gives the same output, which lets the
/// pipeline cache transformed vertices of indexed meshes.
pub trait VertexShader<const N: usize> {
    /// The vertex type this shader reads.
    type Input;

    /// Transforms one vertex.
    fn shade(&self, input: &Self::Input) -> ClipVertex<N>;
}

/// A vertex shader whose input is already a [`ClipVertex`].
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct PassThrough;

impl<const N: usize> VertexShader<N> for PassThrough {
    type Input = ClipVertex<N>;

    #[inline]
    fn shade(&self, input: &ClipVertex<N>) -> ClipVertex<N> {
        *input
    }
}
