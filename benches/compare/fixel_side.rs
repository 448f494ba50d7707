//! fixel through its own API: a [`Pipeline`] with a vertex shader, indexed
//! draws through a [`VertexCache`], a [`Framebuffer`] of a [`ColorBuffer`]
//! and a [`DepthBuffer`] over the bench's own memory, generic over the
//! colour and depth formats (the table has Rgba8888 + u32 and Rgb565 + u16
//! rows).
//!
//! The sphere scenes use `fixel::scenes::sphere` (integer geometry built at
//! compile time; the gouraud-mesh scene's `GouraudSphere` vertex shader
//! writes the colour alone, the textured scenes' `TexturedSphere` the
//! texture coordinates and intensity). The fill quad and the
//! many-small triangles are written here for now, from the f32 scene
//! definitions converted to fixel's clip space at the API edge (once, not
//! per frame); the textured scenes sample the checker with fixel's own
//! [`TextureShader`](fixel::shaders::TextureShader)
//! ([`fixel::scenes::checker::sphere_shader`], Rgba8888 texels, repeat,
//! nearest or bilinear, no mipmaps).

use std::cell::RefCell;

use fixel::color::{FromUnitRgb, Merge};
use fixel::math::Fx64;
use fixel::prelude::*;
use fixel::scenes::bench::GouraudSphere;
use fixel::scenes::sphere::{self, LitSphere, TexturedSphere};
use fixel::target::DepthFormat;

use crate::harness::{Counts, Renderer};
use crate::limit::Run;
use crate::scenes::{self, Scene};
use fixel::scenes::bench::TexturedScene;
use fixel::scenes::checker;
use fixel::shaders::TextureShader;
use fixel::texture::{MipChain, Texture, Typed};

/// The colour formats of the table: what fixel's shaders need of them.
pub trait Pixel:
    Copy + Merge<Self> + Merge<Rgb888> + Merge<Rgba8888> + FromColor<Rgb888> + FromUnitRgb + 'static
{
    /// As 8-bit RGB (for `--dump`).
    fn to_rgb8(self) -> [u8; 3];
}

impl<C: Copy + Merge<C> + Merge<Rgb888> + Merge<Rgba8888> + FromColor<Rgb888> + FromUnitRgb + 'static> Pixel for C
where
    Rgb888: FromColor<C>,
{
    fn to_rgb8(self) -> [u8; 3] {
        let c = Rgb888::from_color(self);
        [c.r(), c.g(), c.b()]
    }
}

/// A vertex cache a little above the longest row of any sphere drawn here
/// (65 vertices for the 64 x 64 tessellation; the standard sphere's rows
/// have 33).
type Cache<const N: usize> = VertexCache<N, 128>;

/// The mesh a sphere scene draws.
enum Mesh {
    /// `fixel::scenes::sphere::{VERTICES, INDICES}`.
    Standard,
    /// A sphere of another tessellation (the growth table).
    Owned(Vec<MeshVertex>, Vec<u16>),
}

impl Mesh {
    fn data(&self) -> (&[MeshVertex], &[u16]) {
        match self {
            Mesh::Standard => (&sphere::VERTICES, sphere::index_list()),
            Mesh::Owned(v, i) => (v, i),
        }
    }
}

enum Draw<C: 'static> {
    Fill(Pipeline<PassThrough, VertexColor<C>>, [ClipVertex<3>; 4]),
    Gouraud(Pipeline<GouraudSphere, VertexColor<C>>, Mesh),
    Textured(Box<Pipeline<TexturedSphere, TextureShader<'static, Typed<Rgba8888>>>>),
    ManySmall(Pipeline<PassThrough, SolidColor<C>>, Vec<ClipVertex<0>>),
}

/// fixel drawing one scene into `C` colour and `D` depth buffers.
pub struct Fixel<C: 'static, D> {
    w: u32,
    h: u32,
    color: Vec<C>,
    depth: Vec<D>,
    clear: C,
    draw: Draw<C>,
    cache3: Cache<3>,
    /// The last draw's counters.
    pub stats: DrawStats,
}

/// The checker's texels, built once and shared by every textured renderer.
fn checker_texels() -> &'static [Rgba8888] {
    static TEX: std::sync::OnceLock<Vec<Rgba8888>> = std::sync::OnceLock::new();
    TEX.get_or_init(|| {
        let mut t = vec![Rgba8888::BLACK; (checker::SIZE * checker::SIZE) as usize];
        checker::fill(&mut t).expect("checker size");
        t
    })
}

/// fixel's texture shader of `scene` over the checker.
fn checker_shader(scene: TexturedScene) -> TextureShader<'static, Typed<Rgba8888>> {
    let texture = Texture::from_colors(checker_texels(), checker::SIZE, checker::SIZE).expect("checker size");
    checker::sphere_shader(MipChain::single(texture), scene.sampler())
}

/// f32 clip coordinates to fixel's 32.32 clip space (round to nearest).
fn clip(p: scenes::Vec4) -> DVec4 {
    let c = |v: f32| Fx64::saturating_from_num(v);
    DVec4::new(c(p[0]), c(p[1]), c(p[2]), c(p[3]))
}

/// The sphere scenes' state: back faces culled, `LEQUAL` with writes.
fn sphere_state() -> RasterState {
    RasterState::new().with_cull(CullMode::Back).with_depth(DepthState::LESS_EQUAL_WRITE)
}

/// Gouraud colour is interpolated linearly in screen space (the notes'
/// Gouraud shading, and what tgx and embedded-3dgfx do); texture
/// coordinates stay perspective-correct.
fn gouraud_state(s: RasterState) -> RasterState {
    s.with_interpolation(Interpolation::Linear)
}

/// The other scenes' state: no culling, `LEQUAL` with writes.
fn flat_state() -> RasterState {
    RasterState::new().with_depth(DepthState::LESS_EQUAL_WRITE)
}

/// The fill quad's four vertices with their colours as varyings.
pub fn fill_quad() -> [ClipVertex<3>; 4] {
    core::array::from_fn(|k| ClipVertex::new(clip(scenes::QUAD_POSITIONS[k]), scenes::QUAD_COLORS[k].map(fx)))
}

/// The many-small triangles as a flat vertex stream.
pub fn many_small(w: u32, h: u32) -> Vec<ClipVertex<0>> {
    scenes::many_small(w, h).iter().flatten().map(|p| ClipVertex::new(clip(*p), [])).collect()
}

/// A UV sphere of `n` x `n` quads in fixel's mesh format (positions scaled
/// by `2^POSITION_SHIFT`, as `LitSphere` expects).
fn sphere_mesh(n: usize) -> Mesh {
    let s = scenes::sphere(n);
    let k = (1u32 << sphere::POSITION_SHIFT) as f32;
    let vertices = s
        .pos
        .iter()
        .zip(&s.uv)
        .map(|(p, uv)| {
            MeshVertex::new(
                Vec3::from_f32(p[0] * k, p[1] * k, p[2] * k),
                Vec3::from_f32(p[0], p[1], p[2]),
                Vec2::from_f32(uv[0], uv[1]),
            )
        })
        .collect();
    Mesh::Owned(vertices, s.tris.iter().flatten().copied().collect())
}

impl<C: Pixel, D: DepthFormat> Fixel<C, D> {
    /// `scene` at `w x h`.
    pub fn new(scene: Scene, w: u32, h: u32) -> Self {
        let lit = LitSphere::new(w, h);
        let draw = match scene {
            Scene::Fill => Draw::Fill(
                Pipeline::new(PassThrough, VertexColor::new()).with_state(gouraud_state(flat_state())),
                fill_quad(),
            ),
            Scene::GouraudMesh => Draw::Gouraud(
                Pipeline::new(GouraudSphere(lit), VertexColor::new()).with_state(gouraud_state(sphere_state())),
                Mesh::Standard,
            ),
            Scene::TexturedNearest => Draw::Textured(Box::new(
                Pipeline::new(TexturedSphere(lit), checker_shader(TexturedScene::Nearest)).with_state(sphere_state()),
            )),
            Scene::TexturedBilinear => Draw::Textured(Box::new(
                Pipeline::new(TexturedSphere(lit), checker_shader(TexturedScene::Bilinear)).with_state(sphere_state()),
            )),
            Scene::ManySmall => {
                let color = C::from_color(rgb(scenes::MANY_SMALL_RGB));
                Draw::ManySmall(
                    Pipeline::new(PassThrough, SolidColor(color)).with_state(flat_state()),
                    many_small(w, h),
                )
            }
        };
        Self::with_draw(draw, w, h)
    }

    /// The gouraud-mesh scene with a sphere of `n` x `n` quads (`n = 32` is
    /// the standard scene, rebuilt from f32 here).
    pub fn tessellated(n: usize, w: u32, h: u32) -> Self {
        let pipeline = Pipeline::new(GouraudSphere(LitSphere::new(w, h)), VertexColor::new())
            .with_state(gouraud_state(sphere_state()));
        Self::with_draw(Draw::Gouraud(pipeline, sphere_mesh(n)), w, h)
    }

    fn with_draw(draw: Draw<C>, w: u32, h: u32) -> Self {
        let clear = C::from_color(rgb(scenes::CLEAR_RGB));
        let n = (w * h) as usize;
        Self {
            w,
            h,
            color: vec![clear; n],
            depth: vec![D::FAR; n],
            clear,
            draw,
            cache3: Cache::new(),
            stats: DrawStats::default(),
        }
    }

    /// Draws once; returns the draw's counters.
    fn draw_once(&mut self) -> DrawStats {
        let mut fb = framebuffer(&mut self.color, &mut self.depth, self.w, self.h);
        let list = Topology::TriangleList;
        let c3 = &mut self.cache3;
        let (verts, idx) = (&sphere::VERTICES[..], sphere::index_list());
        let r = match &self.draw {
            Draw::Fill(p, quad) => p.draw_indexed_cached(&mut fb, quad, &scenes::QUAD_INDICES, list, c3),
            Draw::Gouraud(p, mesh) => {
                let (v, i) = mesh.data();
                p.draw_indexed_cached(&mut fb, v, i, list, c3)
            }
            Draw::Textured(p) => p.draw_indexed_cached(&mut fb, verts, idx, list, c3),
            Draw::ManySmall(p, tris) => p.draw(&mut fb, tris, list),
        };
        r.expect("fixel draw")
    }

    /// The spans fixel's rasterizer visits (every covered pixel, occluded
    /// or not, in draw order), recorded with the depth test off, with the
    /// depth and Gouraud colour at their ends: the input of the limit loop.
    pub fn runs(&mut self) -> Vec<Run> {
        let rec = Recorder::default();
        let off = |s: RasterState| s.with_depth(DepthState::DISABLED);
        let (w, h) = (self.w, self.h);
        let mut color = vec![self.clear; (w * h) as usize];
        let mut fb = Framebuffer::color_only(ColorBuffer::new(&mut color, w, h).expect("colour buffer size"));
        let list = Topology::TriangleList;
        let r = match &self.draw {
            Draw::Fill(p, quad) => Pipeline::new(p.vertex, &rec).with_state(off(p.state)).draw_indexed(
                &mut fb,
                quad,
                &scenes::QUAD_INDICES,
                list,
            ),
            Draw::Gouraud(p, mesh) => {
                let (v, i) = mesh.data();
                Pipeline::new(p.vertex, &rec).with_state(off(p.state)).draw_indexed(&mut fb, v, i, list)
            }
            Draw::Textured(p) => Pipeline::new(p.vertex, &rec).with_state(off(p.state)).draw_indexed(
                &mut fb,
                &sphere::VERTICES,
                sphere::index_list(),
                list,
            ),
            Draw::ManySmall(p, tris) => {
                Pipeline::new(p.vertex, &rec).with_state(off(p.state)).draw(&mut fb, tris, list)
            }
        };
        r.expect("recording draw");
        rec.runs.into_inner()
    }
}

/// The framebuffer over a renderer's buffers (built per frame: it borrows them).
fn framebuffer<'a, C: Copy, D: DepthFormat>(
    color: &'a mut [C],
    depth: &'a mut [D],
    w: u32,
    h: u32,
) -> Framebuffer<'a, C, D> {
    let color = ColorBuffer::new(color, w, h).expect("colour buffer size");
    let depth = DepthBuffer::new(depth, w, h).expect("depth buffer size");
    Framebuffer::new(color, depth).expect("same size")
}

fn rgb(c: [u8; 3]) -> Rgb888 {
    Rgb888::new(c[0], c[1], c[2])
}

impl<C: Pixel, D: DepthFormat> Renderer for Fixel<C, D> {
    fn clear(&mut self) {
        framebuffer(&mut self.color, &mut self.depth, self.w, self.h).clear(self.clear);
    }

    fn draw(&mut self) {
        self.stats = self.draw_once();
    }

    fn count(&mut self) -> Counts {
        self.clear();
        self.draw();
        let covered = self.depth.iter().filter(|d| **d != D::FAR).count() as u64;
        Counts { fragments: self.stats.fragments as u64, covered }
    }

    fn rgb(&self) -> Vec<[u8; 3]> {
        self.color.iter().map(|c| c.to_rgb8()).collect()
    }
}

/// A fragment shader that records every fragment it sees into runs of
/// consecutive pixels, and discards it.
#[derive(Default)]
struct Recorder {
    runs: RefCell<Vec<Run>>,
}

impl<const N: usize> FragmentShader<N> for &Recorder {
    type Color = Rgb888;

    fn shade(&self, f: &Fragment<'_, N>) -> Option<Rgb888> {
        // Gouraud colour in 8.16 (0..255 with 16 fraction bits); scenes
        // without colour varyings get a constant.
        let ch = |i: usize| f.varyings.get(i).map_or(200 << 16, |v| v.to_bits().clamp(0, 1 << 16) * 255);
        let c = [ch(0), ch(1), ch(2)];
        let mut runs = self.runs.borrow_mut();
        match runs.last_mut() {
            Some(r) if r.y == f.y && r.x0 + r.len as i32 == f.x => r.extend(f.depth.0, c),
            _ => runs.push(Run::start(f.x, f.y, f.depth.0, c)),
        }
        None
    }
}
