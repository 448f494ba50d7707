//! [`MeshVertex`]: the vertex format of fixel's meshes.

use crate::math::{Vec2, Vec3};

/// A mesh vertex: position, normal and texture coordinates.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub struct MeshVertex {
    /// Position in model space.
    pub position: Vec3,
    /// Unit normal in model space.
    pub normal: Vec3,
    /// Texture coordinates.
    pub uv: Vec2,
}

impl MeshVertex {
    /// A vertex from its parts.
    #[must_use]
    pub const fn new(position: Vec3, normal: Vec3, uv: Vec2) -> Self {
        Self { position, normal, uv }
    }
}
