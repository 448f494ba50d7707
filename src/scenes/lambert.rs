//! A small lit vertex shader for the demonstration scenes: a vertex colour
//! times a Lambert term from one directional light (lecture 6's diffuse
//! term, `I = k_a + k_d max(0, n . l)`), interpolated (Gouraud).

use crate::math::fixed_point::mul;
use crate::math::{fx, Fx, Mat4, PreparedMat4, Vec3};
use crate::vertex::{ClipVertex, VertexShader};

/// A vertex with a position, a normal and an RGB colour in [0, 1].
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct ColoredVertex {
    /// Model-space position.
    pub position: Vec3,
    /// Model-space unit normal.
    pub normal: Vec3,
    /// Linear RGB in [0, 1].
    pub color: [Fx; 3],
}

/// `colour * (ambient + (1 - ambient) max(0, (M n) . l))`, written to
/// varyings 0..3 for [`VertexColor`](crate::shaders::VertexColor).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct LambertShader {
    /// Clip transform `P V M`.
    pub mvp: PreparedMat4,
    /// Model transform (rotation and uniform scale; applied to normals).
    pub model: PreparedMat4,
    /// Unit direction towards the light, world space.
    pub light: Vec3,
    /// Ambient fraction in [0, 1].
    pub ambient: Fx,
}

impl LambertShader {
    /// A shader with the light from the upper left front and 20% ambient.
    #[must_use]
    pub fn new(mvp: Mat4, model: Mat4) -> Self {
        Self {
            mvp: PreparedMat4::new(mvp),
            model: PreparedMat4::new(model),
            light: Vec3::from_f32(-0.4, 0.7, 0.6).normalize_or_zero(),
            ambient: fx(0.2),
        }
    }
}

impl VertexShader<3> for LambertShader {
    type Input = ColoredVertex;

    fn shade(&self, v: &ColoredVertex) -> ClipVertex<3> {
        let n = self.model.transform_vector(v.normal).normalize_or_zero();
        let d = n.dot(self.light).max(Fx::ZERO);
        let i = self.ambient + mul(Fx::ONE - self.ambient, d);
        ClipVertex::new(self.mvp.transform_point(v.position), v.color.map(|c| mul(c, i)))
    }
}
