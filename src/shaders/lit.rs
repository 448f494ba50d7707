//! [`LitObject`]: the uniforms every lit shader shares, and [`Shading`],
//! the choice between the three shading levels of lecture 6.

use super::{flat, gouraud, phong};
use crate::color::{unorm8, Merge, RgbFx, Rgba8888};
use crate::fog::Fog;
use crate::geometry::MeshVertex;
use crate::lighting::{Lights, Material, NormalMatrix};
use crate::math::{Fx, Mat4, PreparedMat4, Vec3};
use crate::pipeline::DrawStats;
use crate::primitive::{Index, Topology};
use crate::raster::RasterState;
use crate::target::{DepthFormat, Framebuffer, PixelRect};
use crate::Error;

/// The three shading levels of lecture 6 ("Using Shading").
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub enum Shading {
    /// One shade per polygon: the model evaluated at the provoking vertex
    /// ([`flat`]).
    Flat,
    /// A shade per vertex, colours interpolated ([`gouraud`]).
    #[default]
    Gouraud,
    /// Normals and positions interpolated, the model evaluated per pixel
    /// ([`phong`]).
    Phong,
}

/// One object drawn with lighting: its transforms and material, and the
/// scene's camera, lights and fog.
///
/// Lighting is computed in world space: positions go through `model`,
/// normals through its [`NormalMatrix`], and `eye` is the camera position.
/// Meshes are [`MeshVertex`] slices with unit model-space normals (for
/// averaged vertex normals of a mesh, see [`geometry`](crate::geometry)).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LitObject<'a, const L: usize> {
    /// `projection * view * model`, prepared for every vertex.
    pub mvp: PreparedMat4,
    /// Model to world, prepared for every vertex.
    pub model: PreparedMat4,
    /// The model matrix's normal matrix.
    pub normals: NormalMatrix,
    /// The camera position in world space.
    pub eye: Vec3,
    /// The scene's lights (world space).
    pub lights: &'a Lights<L>,
    /// The object's material.
    pub material: Material,
    /// Optional distance fog.
    pub fog: Option<Fog>,
}

impl<'a, const L: usize> LitObject<'a, L> {
    /// The uniforms for `model` seen through `view` and `projection`; the
    /// eye is `view^-1 (0, 0, 0)`. [`Error::SingularMatrix`] when the view
    /// or the model's upper 3x3 has no inverse.
    pub fn try_new(
        model: Mat4,
        view: Mat4,
        projection: Mat4,
        lights: &'a Lights<L>,
        material: Material,
    ) -> Result<Self, Error> {
        let normals = NormalMatrix::from_model(&model).ok_or(Error::SingularMatrix)?;
        let eye = view.try_inverse().ok_or(Error::SingularMatrix)?.transform_point3(Vec3::ZERO);
        Ok(Self {
            mvp: PreparedMat4::new(projection * view * model),
            model: PreparedMat4::new(model),
            normals,
            eye,
            lights,
            material,
            fog: None,
        })
    }

    /// With distance fog.
    #[must_use]
    pub const fn with_fog(mut self, fog: Fog) -> Self {
        self.fog = Some(fog);
        self
    }

    /// The colour of world point `p` with unit world normal `n`: the
    /// illumination model, then fog at `|eye - p|`, channels clamped to
    /// `[0, 1]`, alpha from the material.
    #[must_use]
    pub fn shade(&self, p: Vec3, n: Vec3) -> [Fx; 4] {
        let mut c = self.lights.illuminate(&self.material, p, n, self.eye);
        if let Some(fog) = &self.fog {
            c = fog.apply(c, (self.eye - p).length());
        }
        let c: RgbFx = c.clamp_unit();
        [c.r, c.g, c.b, self.material.alpha.clamp(Fx::ZERO, Fx::ONE)]
    }

    /// [`shade`](Self::shade) as an 8-bit colour.
    #[must_use]
    pub fn shade_rgba(&self, p: Vec3, n: Vec3) -> Rgba8888 {
        let [r, g, b, a] = self.shade(p, n).map(unorm8);
        Rgba8888::new(r, g, b, a)
    }

    /// Draws an indexed triangle mesh at the given shading level with
    /// `state` (its interpolation mode is set as the level needs), into
    /// `viewport` (`None`: the colour buffer's rectangle). The scissor is
    /// narrowed to the viewport: the pipeline clips x and y only at its
    /// guard band, so without it geometry outside the view volume would
    /// reach pixels outside a viewport smaller than the buffer.
    pub fn draw<C, D, I: Index>(
        &self,
        fb: &mut Framebuffer<'_, C, D>,
        shading: Shading,
        (vertices, indices): (&[MeshVertex], &[I]),
        state: RasterState,
        viewport: Option<PixelRect>,
    ) -> Result<DrawStats, Error>
    where
        C: Copy + Merge<Rgba8888>,
        D: DepthFormat,
    {
        let t = Topology::TriangleList;
        let state = match (viewport, state.scissor) {
            (Some(v), Some(s)) => state.with_scissor(Some(v.intersect(&s))),
            (Some(v), None) => state.with_scissor(Some(v)),
            (None, _) => state,
        };
        macro_rules! run {
            ($p:expr) => {{
                let mut p = $p;
                p.viewport = viewport;
                p.draw_indexed(fb, vertices, indices, t)
            }};
        }
        match shading {
            Shading::Flat => run!(flat::pipeline(*self, state)),
            Shading::Gouraud => run!(gouraud::pipeline(*self, state)),
            Shading::Phong => run!(phong::pipeline(*self, state)),
        }
    }
}
