//! Peer 2: embedded-3dgfx 0.7 through its raster-primitive API
//! (`DrawPrimitive` + `RasterState` + `draw_zbuffered_with_state` /
//! `draw_zbuffered_with_textures_state`), the crate's documented entry point
//! for custom geometry; built with `depth-u16`, so it draws Rgb565 + u16
//! depth, the format fixel's second rows and tgx's quoted figures use.
//!
//! Its `K3dengine` path is not used: it drops any triangle with a vertex
//! outside the viewport (the fill quad's corners map to x = W, y = H), has no
//! per-vertex colour for meshes, computes its own lighting and culls in world
//! space, so it cannot draw the scenes as defined. The vertex stage (M, V, P,
//! I, culling by NDC signed area, CCW front) is therefore written here from
//! the notes and runs every frame; the crate does depth test, Gouraud,
//! texturing and pixel output.
//!
//! What it cannot do, read from its source: bilinear sampling (its
//! `Texture::sample` is nearest only), sub-pixel vertices (points are
//! `Point2<i32>`, truncated like its own `transform_point`), a fill rule
//! (spans are inclusive at both ends, so shared edges are drawn twice), and
//! colour formats other than Rgb565. Its primitives take f32 depths that it
//! turns into `(z * 65536) as u32 >> 16`, so NDC z is passed pre-scaled as
//! `(z / 2 + 1 / 2) * 65535`; its test is `z < stored + 1` (LEQUAL).
//!
//! Counting: a `Counting` wrapper `DrawTarget` counts every pixel the
//! rasterizer emits (it calls `draw_iter` once per fragment passing depth).

use embedded_3dgfx::pipeline::assemble::primitive::DrawPrimitive;
use embedded_3dgfx::pipeline::rasterize::draw::{
    draw_zbuffered_with_state, draw_zbuffered_with_textures_state, RasterState,
};
use embedded_3dgfx::pipeline::rasterize::texture::{Texture, TextureManager};
use embedded_3dgfx::{clear_zbuffer, ZDepth, Z_MAX_VALUE};
use embedded_graphics_core::draw_target::DrawTarget;
use embedded_graphics_core::geometry::{OriginDimensions, Size};
use embedded_graphics_core::pixelcolor::Rgb565;
use embedded_graphics_core::Pixel;
use nalgebra::Point2;

use crate::harness::{Counts, Renderer};
use crate::scenes::{self, Scene, Vec4};

/// "Bring your own DrawTarget", as in the crate's integration docs.
pub struct Framebuffer {
    pixels: Vec<Rgb565>,
    width: usize,
    height: usize,
}

impl OriginDimensions for Framebuffer {
    fn size(&self) -> Size {
        Size::new(self.width as u32, self.height as u32)
    }
}

impl DrawTarget for Framebuffer {
    type Color = Rgb565;
    type Error = core::convert::Infallible;

    #[inline(always)]
    fn draw_iter<I>(&mut self, pixels: I) -> Result<(), Self::Error>
    where
        I: IntoIterator<Item = Pixel<Self::Color>>,
    {
        for Pixel(p, c) in pixels {
            if p.x >= 0 && p.y >= 0 && (p.x as usize) < self.width && (p.y as usize) < self.height {
                self.pixels[p.y as usize * self.width + p.x as usize] = c;
            }
        }
        Ok(())
    }

    fn clear(&mut self, color: Self::Color) -> Result<(), Self::Error> {
        self.pixels.fill(color);
        Ok(())
    }
}

/// Counts the pixels the rasterizer hands to the target.
struct Counting<'a> {
    fb: &'a mut Framebuffer,
    n: u64,
}

impl OriginDimensions for Counting<'_> {
    fn size(&self) -> Size {
        self.fb.size()
    }
}

impl DrawTarget for Counting<'_> {
    type Color = Rgb565;
    type Error = core::convert::Infallible;

    fn draw_iter<I>(&mut self, pixels: I) -> Result<(), Self::Error>
    where
        I: IntoIterator<Item = Pixel<Self::Color>>,
    {
        for px in pixels {
            self.n += 1;
            self.fb.draw_iter([px])?;
        }
        Ok(())
    }
}

fn rgb565(c: [f32; 3]) -> Rgb565 {
    let q = |v: f32, max: f32| (v.clamp(0.0, 1.0) * max + 0.5) as u8;
    Rgb565::new(q(c[0], 31.0), q(c[1], 63.0), q(c[2], 31.0))
}

fn rgb565_8(c: [u8; 3]) -> Rgb565 {
    Rgb565::new(c[0] >> 3, c[1] >> 2, c[2] >> 3)
}

/// `Texture` wants `&'static [Rgb565]`: build the checker once and keep it.
fn checker_565() -> &'static [Rgb565] {
    static TEX: std::sync::OnceLock<Vec<Rgb565>> = std::sync::OnceLock::new();
    TEX.get_or_init(|| scenes::checker_texture().into_iter().map(rgb565_8).collect())
}

/// Output of our vertex stage.
#[derive(Clone, Copy)]
struct VOut {
    /// Whole-pixel screen position (truncated).
    p: Point2<i32>,
    /// NDC, for culling.
    ndc: [f32; 3],
    /// Depth handed to the crate: NDC z mapped to [0, 65535].
    depth: f32,
    /// w_clip, for its perspective-correct texturing.
    w: f32,
    color: Rgb565,
    uv: [f32; 2],
}

impl VOut {
    fn from_clip(c: Vec4, w: u32, h: u32) -> VOut {
        let ndc = scenes::clip_to_ndc(c);
        VOut {
            p: Point2::new(((1.0 + ndc[0]) * 0.5 * w as f32) as i32, ((1.0 - ndc[1]) * 0.5 * h as f32) as i32),
            ndc,
            depth: (ndc[2] * 0.5 + 0.5) * 65535.0,
            w: c[3],
            color: Rgb565::new(0, 0, 0),
            uv: [0.0; 2],
        }
    }
}

fn front_facing(a: &VOut, b: &VOut, c: &VOut) -> bool {
    (b.ndc[0] - a.ndc[0]) * (c.ndc[1] - a.ndc[1]) - (b.ndc[1] - a.ndc[1]) * (c.ndc[0] - a.ndc[0]) > 0.0
}

/// embedded-3dgfx drawing one scene (any but textured-bilinear).
pub struct E3d {
    scene: Scene,
    w: u32,
    h: u32,
    fb: Framebuffer,
    zbuf: Vec<ZDepth>,
    clear_color: Rgb565,
    textures: TextureManager<1>,
    tex_id: u32,
    sphere: scenes::Sphere,
    mvp: scenes::Mat4,
    model: scenes::Mat4,
    light: scenes::Vec3,
    small: Vec<[Vec4; 3]>,
    verts: Vec<VOut>,
    prims: Vec<DrawPrimitive>,
}

impl E3d {
    /// `None` for a scene it cannot draw (textured-bilinear).
    pub fn new(scene: Scene, w: u32, h: u32) -> Option<Self> {
        if scene == Scene::TexturedBilinear {
            return None;
        }
        let mut textures = TextureManager::<1>::new();
        let tex_id = textures.add_texture(Texture::new(checker_565(), 256, 256))?;
        let clear_color = rgb565_8(scenes::CLEAR_RGB);
        let n = (w * h) as usize;
        Some(E3d {
            scene,
            w,
            h,
            fb: Framebuffer { pixels: vec![clear_color; n], width: w as usize, height: h as usize },
            zbuf: vec![Z_MAX_VALUE; n],
            clear_color,
            textures,
            tex_id,
            sphere: scenes::sphere(32),
            mvp: scenes::sphere_mvp(w, h),
            model: scenes::sphere_model(),
            light: scenes::light_dir(),
            small: if scene == Scene::ManySmall { scenes::many_small(w, h) } else { Vec::new() },
            verts: Vec::new(),
            prims: Vec::new(),
        })
    }

    /// Vertex stage + primitive assembly + culling, every frame.
    fn assemble(&mut self) {
        let (w, h) = (self.w, self.h);
        self.prims.clear();
        self.verts.clear();
        match self.scene {
            Scene::Fill => {
                for (p, c) in scenes::QUAD_POSITIONS.iter().zip(scenes::QUAD_COLORS.iter()) {
                    let mut v = VOut::from_clip(*p, w, h);
                    v.color = rgb565(*c);
                    self.verts.push(v);
                }
                for t in scenes::QUAD_INDICES.chunks_exact(3) {
                    let [a, b, c] = [0, 1, 2].map(|k| self.verts[t[k] as usize]);
                    self.prims.push(DrawPrimitive::GouraudTriangleWithDepth {
                        points: [a.p, b.p, c.p],
                        depths: [a.depth, b.depth, c.depth],
                        colors: [a.color, b.color, c.color],
                    });
                }
            }
            Scene::GouraudMesh | Scene::TexturedNearest => {
                let textured = self.scene == Scene::TexturedNearest;
                let s = &self.sphere;
                for (p, uv) in s.pos.iter().zip(&s.uv) {
                    let mut v = VOut::from_clip(self.mvp.transform_point(*p), w, h);
                    let k = scenes::intensity(&self.model, *p, self.light);
                    let b = if textured { [1.0; 3] } else { scenes::SPHERE_BASE };
                    v.color = rgb565([b[0] * k, b[1] * k, b[2] * k]);
                    v.uv = *uv;
                    self.verts.push(v);
                }
                for t in &s.tris {
                    let [a, b, c] = t.map(|k| self.verts[k as usize]);
                    if !front_facing(&a, &b, &c) {
                        continue;
                    }
                    self.prims.push(if textured {
                        DrawPrimitive::TexturedGouraudTriangleWithDepth {
                            points: [a.p, b.p, c.p],
                            depths: [a.depth, b.depth, c.depth],
                            ws: [a.w, b.w, c.w],
                            uvs: [a.uv, b.uv, c.uv],
                            colors: [a.color, b.color, c.color],
                            texture_id: self.tex_id,
                        }
                    } else {
                        DrawPrimitive::GouraudTriangleWithDepth {
                            points: [a.p, b.p, c.p],
                            depths: [a.depth, b.depth, c.depth],
                            colors: [a.color, b.color, c.color],
                        }
                    });
                }
            }
            Scene::ManySmall => {
                let color = rgb565_8(scenes::MANY_SMALL_RGB);
                for t in &self.small {
                    let [a, b, c] = t.map(|p| VOut::from_clip(p, w, h));
                    self.prims.push(DrawPrimitive::ColoredTriangleWithDepth {
                        points: [a.p, b.p, c.p],
                        depths: [a.depth, b.depth, c.depth],
                        color,
                    });
                }
            }
            Scene::TexturedBilinear => {}
        }
    }
}

/// Hands the assembled primitives to the crate's rasterizer.
fn raster<D: DrawTarget<Color = Rgb565, Error = core::convert::Infallible>>(
    prims: &mut Vec<DrawPrimitive>,
    zbuf: &mut [ZDepth],
    textures: &TextureManager<1>,
    state: &RasterState<'_>,
    fb: &mut D,
) {
    for prim in prims.drain(..) {
        match prim {
            DrawPrimitive::TexturedGouraudTriangleWithDepth { .. } => {
                draw_zbuffered_with_textures_state(prim, fb, zbuf, textures, state)
            }
            _ => draw_zbuffered_with_state(prim, fb, zbuf, state),
        }
    }
}

impl Renderer for E3d {
    fn clear(&mut self) {
        let _ = self.fb.clear(self.clear_color);
        clear_zbuffer(&mut self.zbuf, Z_MAX_VALUE);
    }

    fn draw(&mut self) {
        self.assemble();
        let state = RasterState::new(self.w as usize, self.h as usize);
        raster(&mut self.prims, &mut self.zbuf, &self.textures, &state, &mut self.fb);
        core::hint::black_box(self.fb.pixels.as_ptr());
    }

    fn count(&mut self) -> Counts {
        self.clear();
        self.assemble();
        let state = RasterState::new(self.w as usize, self.h as usize);
        let mut counting = Counting { fb: &mut self.fb, n: 0 };
        raster(&mut self.prims, &mut self.zbuf, &self.textures, &state, &mut counting);
        let fragments = counting.n;
        let covered = self.zbuf.iter().filter(|z| **z != Z_MAX_VALUE).count() as u64;
        Counts { fragments, covered }
    }

    fn rgb(&self) -> Vec<[u8; 3]> {
        use embedded_graphics_core::pixelcolor::RgbColor;
        let up = |v: u8, bits: u32| ((v as u32 * 255 * 2 + (1 << bits) - 1) / (2 * ((1 << bits) - 1))) as u8;
        self.fb.pixels.iter().map(|c| [up(c.r(), 5), up(c.g(), 6), up(c.b(), 5)]).collect()
    }
}
