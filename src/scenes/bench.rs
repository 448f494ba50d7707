//! The standard benchmark scenes as draw calls into any
//! [`DrawSink`]: a whole framebuffer, a display list, or one band.
//!
//! Common settings (bench-scene notes): colour cleared to `(0x20, 0x20,
//! 0x20)`, depth to the far plane, depth test "less or equal" with writes.
//! The host renders a scene into one full framebuffer and the firmware in
//! bands; both call the functions here, so a byte difference means a
//! platform difference, never a different scene.
//!
//! Adding a scene: a function drawing it into a `DrawSink` (its shader
//! type and varying count are the sink's parameters), a [`BenchScene`]
//! variant and its name. The textured scenes ([`TexturedScene`]) take
//! their fragment shader from the caller, who owns the texture (in flash,
//! in RAM, in whatever [`TexelFormat`](crate::texture::TexelFormat) fits).

use super::{fill, many_small, sphere};
use crate::band::DrawSink;
use crate::color::{FromColor, Rgb888};
use crate::fragment::FragmentShader;
use crate::geometry::MeshVertex;
use crate::pipeline::{DrawStats, Pipeline, VertexCache};
use crate::primitive::Topology;
use crate::raster::{Interpolation, RasterState};
use crate::setup::CullMode;
use crate::shaders::{SolidColor, VertexColor};
use crate::target::DepthState;
use crate::texture::Sampler;
use crate::vertex::{ClipVertex, PassThrough, VertexShader};
use crate::Error;

/// The clear colour of every scene.
pub const CLEAR: Rgb888 = Rgb888::new(0x20, 0x20, 0x20);

/// Triangles per draw of [`draw_many_small`]: the triangles are generated
/// on the fly, this many at a time (`48 x 32` bytes of vertices).
pub const MANY_SMALL_BATCH: usize = 16;

/// The standard scenes.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum BenchScene {
    /// [`draw_fill`].
    Fill,
    /// [`draw_gouraud_mesh`].
    GouraudMesh,
    /// [`draw_many_small`].
    ManySmall,
}

impl BenchScene {
    /// Every scene, in the notes' order.
    pub const ALL: [Self; 3] = [Self::Fill, Self::GouraudMesh, Self::ManySmall];

    /// The scene's name in the notes (`fill`, `gouraud-mesh`, `many-small`).
    #[must_use]
    pub const fn name(self) -> &'static str {
        match self {
            Self::Fill => "fill",
            Self::GouraudMesh => "gouraud-mesh",
            Self::ManySmall => "many-small",
        }
    }
}

/// The two textured scenes: the lit sphere of [`draw_gouraud_mesh`] with
/// the checker texture ([`checker`](super::checker)) modulated by the
/// intensity, perspective-correct, drawn by [`draw_textured_sphere`].
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum TexturedScene {
    /// Nearest-texel sampling.
    Nearest,
    /// Bilinear sampling, texel centres at +0.5.
    Bilinear,
}

impl TexturedScene {
    /// Both, in the notes' order.
    pub const ALL: [Self; 2] = [Self::Nearest, Self::Bilinear];

    /// The scene's name in the notes (`textured-nearest`, `textured-bilinear`).
    #[must_use]
    pub const fn name(self) -> &'static str {
        match self {
            Self::Nearest => "textured-nearest",
            Self::Bilinear => "textured-bilinear",
        }
    }

    /// The scene's sampler: [`Sampler::NEAREST`] or [`Sampler::BILINEAR`]
    /// (repeat addressing, no mipmaps).
    #[must_use]
    pub const fn sampler(self) -> Sampler {
        match self {
            Self::Nearest => Sampler::NEAREST,
            Self::Bilinear => Sampler::BILINEAR,
        }
    }
}

/// "Less or equal" with depth writes, culling as given, varyings
/// interpolated linearly in screen space (Gouraud shading as the notes
/// define it: intensities interpolated along the scanline; the textured
/// scenes use perspective-correct interpolation instead).
#[must_use]
pub fn state(cull: CullMode) -> RasterState {
    RasterState::new()
        .with_cull(cull)
        .with_depth(DepthState::LESS_EQUAL_WRITE)
        .with_interpolation(Interpolation::Linear)
}

/// The fill scene ([`fill`]): a full-screen Gouraud quad, no culling.
pub fn draw_fill<C, S>(sink: &mut S) -> Result<DrawStats, Error>
where
    C: Copy + FromColor<Rgb888>,
    S: DrawSink<VertexColor<C>, 3>,
{
    let pipeline = Pipeline::new(PassThrough, VertexColor::<C>::new()).with_state(state(CullMode::None));
    let mut cache = VertexCache::<3, 4>::new();
    sink.draw_indexed_cached(&pipeline, &fill::VERTICES, &fill::INDICES, Topology::TriangleList, &mut cache)
}

/// The benchmark sphere's shader reduced to its colour varyings, so the
/// Gouraud scene needs 3 varyings instead of 6 (same clip positions and
/// colours as [`sphere::LitSphere`]).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct GouraudSphere(pub sphere::LitSphere);

impl VertexShader<3> for GouraudSphere {
    type Input = MeshVertex;

    fn shade(&self, v: &MeshVertex) -> ClipVertex<3> {
        // Only what the colour needs: the 6-varying shade and a copy of
        // its first three was a call and two products more per vertex.
        let i = self.0.intensity(v.normal);
        ClipVertex::new(self.0.clip_position(v.position), sphere::LitSphere::color(i))
    }
}

/// The gouraud-mesh scene ([`sphere`]): the lit UV sphere, back faces
/// culled, through `cache` (its size changes speed and RAM, never pixels;
/// 34 or more slots keep a whole row of the grid).
pub fn draw_gouraud_mesh<C, S, const CACHE: usize>(
    sink: &mut S,
    width: u32,
    height: u32,
    cache: &mut VertexCache<3, CACHE>,
) -> Result<DrawStats, Error>
where
    C: Copy + FromColor<Rgb888>,
    S: DrawSink<VertexColor<C>, 3>,
{
    let shader = GouraudSphere(sphere::LitSphere::new(width, height));
    let pipeline = Pipeline::new(shader, VertexColor::<C>::new()).with_state(state(CullMode::Back));
    sink.draw_indexed_cached(&pipeline, &sphere::VERTICES, sphere::index_list(), Topology::TriangleList, cache)
}

/// The many-small scene ([`many_small`]): 20,000 tiny flat triangles, no
/// culling, drawn [`MANY_SMALL_BATCH`] at a time in generation order.
pub fn draw_many_small<C, S>(sink: &mut S, width: u32, height: u32) -> Result<DrawStats, Error>
where
    C: Copy + FromColor<Rgb888>,
    S: DrawSink<SolidColor<C>, 0>,
{
    let pipeline =
        Pipeline::new(PassThrough, SolidColor(C::from_color(many_small::COLOR))).with_state(state(CullMode::None));
    let mut stats = DrawStats::default();
    let mut batch = [ClipVertex::new(crate::math::DVec4::ZERO, []); 3 * MANY_SMALL_BATCH];
    let mut triangles = many_small::Triangles::new(width, height);
    loop {
        let mut n = 0;
        // Generated in place: a copy of each returned triangle was a
        // library `memcpy` per triangle on a Cortex-M (7 % of the M4's
        // frame).
        for slot in batch.chunks_exact_mut(3) {
            // Always three vertices (an exact chunk).
            let Ok(slot) = slot.try_into() else { break };
            if !triangles.next_into(slot) {
                break;
            }
            n += 3;
        }
        if n == 0 {
            return Ok(stats);
        }
        stats.accumulate(&sink.draw(&pipeline, &batch[..n], Topology::TriangleList)?);
    }
}

/// A textured scene ([`TexturedScene`]): the lit sphere through
/// [`TexturedSphere`](sphere::TexturedSphere) (`u, v` in varyings 0 and 1,
/// `I` in 2),
/// back faces culled, perspective-correct interpolation, shaded by
/// `shader` — normally [`checker::sphere_shader`](super::checker::sphere_shader)
/// over the checker with the scene's [`sampler`](TexturedScene::sampler).
/// `cache` as in [`draw_gouraud_mesh`].
pub fn draw_textured_sphere<FS, S, const CACHE: usize>(
    sink: &mut S,
    width: u32,
    height: u32,
    shader: FS,
    cache: &mut VertexCache<3, CACHE>,
) -> Result<DrawStats, Error>
where
    FS: FragmentShader<3>,
    S: DrawSink<FS, 3>,
{
    let state = state(CullMode::Back).with_interpolation(Interpolation::Perspective);
    let pipeline = Pipeline::new(sphere::TexturedSphere::new(width, height), shader).with_state(state);
    sink.draw_indexed_cached(&pipeline, &sphere::VERTICES, sphere::index_list(), Topology::TriangleList, cache)
}
