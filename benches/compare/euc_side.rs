//! Peer 1: euc 0.5.3 through its `Pipeline` trait: f32 throughout,
//! perspective-correct, exact coverage (every bounding-box pixel tested),
//! no index buffer, no samplers (bilinear is written by hand in `frag`).
//!
//! Targets: `Buffer2d<u32>` colour (RGBA8888 packed r | g<<8 | b<<16 |
//! a<<24) and `Buffer2d<f32>` depth holding NDC z (euc stores z_clip/w_clip),
//! cleared to 1.0; `DepthStrategy::IfLessWrite`, which euc implements as
//! `z <= stored` (the notes' LEQUAL). Culling is a type parameter of the
//! rasterizer: `Triangles<D, BackfaceCullingEnabled>` for the sphere, with
//! CCW in NDC (y up) front, as in the notes.
//!
//! Counting: every pipeline has a `const COUNT: bool` parameter; the counting
//! instance bumps a `Cell<u64>` in `frag` (euc tests depth before `frag`, so
//! that is "fragments passing depth"), the timed instance has no counter.

use core::cell::Cell;

use euc::buffer::Buffer2d;
use euc::rasterizer::{BackfaceCullingDisabled, BackfaceCullingEnabled, Triangles};
use euc::{DepthStrategy, Pipeline, Target};

use crate::harness::{Counts, Renderer};
use crate::scenes::{self, Mat4, Scene, Vec3, Vec4};

#[inline(always)]
fn pack(r: f32, g: f32, b: f32) -> u32 {
    // `as u8` saturates, so out-of-range values clamp.
    let q = |v: f32| (v * 255.0 + 0.5) as u8 as u32;
    q(r) | (q(g) << 8) | (q(b) << 16) | 0xFF00_0000
}

fn pack8(c: [u8; 3]) -> u32 {
    c[0] as u32 | (c[1] as u32) << 8 | (c[2] as u32) << 16 | 0xFF00_0000
}

/// fill: vertex = index into the 4 corners; VsOut = RGB.
struct FillPipe<const COUNT: bool> {
    count: Cell<u64>,
}

impl<const COUNT: bool> Pipeline for FillPipe<COUNT> {
    type Vertex = u32;
    type VsOut = (f32, f32, f32);
    type Pixel = u32;

    #[inline(always)]
    fn vert(&self, i: &u32) -> ([f32; 4], Self::VsOut) {
        let c = scenes::QUAD_COLORS[*i as usize & 3];
        (scenes::QUAD_POSITIONS[*i as usize & 3], (c[0], c[1], c[2]))
    }

    #[inline(always)]
    fn frag(&self, c: &Self::VsOut) -> u32 {
        if COUNT {
            self.count.set(self.count.get() + 1);
        }
        pack(c.0, c.1, c.2)
    }

    fn get_depth_strategy(&self) -> DepthStrategy {
        DepthStrategy::IfLessWrite
    }
}

const GOURAUD: u8 = 0;
const NEAREST: u8 = 1;
const BILINEAR: u8 = 2;

/// Sphere scenes: vertex = index into the sphere arrays (`vert` runs for
/// all three corners of every triangle). VsOut = RGB for Gouraud, (u, v, I)
/// for the textured modes.
struct SpherePipe<'a, const SHADE: u8, const COUNT: bool> {
    sphere: &'a scenes::Sphere,
    mvp: Mat4,
    model: Mat4,
    light: Vec3,
    tex: &'a [[f32; 3]],
    count: Cell<u64>,
}

impl<const SHADE: u8, const COUNT: bool> Pipeline for SpherePipe<'_, SHADE, COUNT> {
    type Vertex = u32;
    type VsOut = (f32, f32, f32);
    type Pixel = u32;

    #[inline(always)]
    fn vert(&self, i: &u32) -> ([f32; 4], Self::VsOut) {
        let i = *i as usize;
        let p = self.sphere.pos[i];
        let clip = self.mvp.transform_point(p);
        let k = scenes::intensity(&self.model, p, self.light);
        let out = if SHADE == GOURAUD {
            let b = scenes::SPHERE_BASE;
            (b[0] * k, b[1] * k, b[2] * k)
        } else {
            let uv = self.sphere.uv[i];
            (uv[0], uv[1], k)
        };
        (clip, out)
    }

    #[inline(always)]
    fn frag(&self, v: &Self::VsOut) -> u32 {
        if COUNT {
            self.count.set(self.count.get() + 1);
        }
        const N: usize = scenes::TEX_SIZE;
        let m = N as i32 - 1;
        if SHADE == GOURAUD {
            pack(v.0, v.1, v.2)
        } else if SHADE == NEAREST {
            let x = ((v.0 * N as f32).floor() as i32 & m) as usize;
            let y = ((v.1 * N as f32).floor() as i32 & m) as usize;
            let t = self.tex[y * N + x];
            pack(t[0] * v.2, t[1] * v.2, t[2] * v.2)
        } else {
            // Texel centres at +0.5, repeat addressing.
            let fx = v.0 * N as f32 - 0.5;
            let fy = v.1 * N as f32 - 0.5;
            let (x0f, y0f) = (fx.floor(), fy.floor());
            let (ax, ay) = (fx - x0f, fy - y0f);
            let x0 = (x0f as i32 & m) as usize;
            let y0 = (y0f as i32 & m) as usize;
            let x1 = ((x0f as i32 + 1) & m) as usize;
            let y1 = ((y0f as i32 + 1) & m) as usize;
            let (t00, t10) = (self.tex[y0 * N + x0], self.tex[y0 * N + x1]);
            let (t01, t11) = (self.tex[y1 * N + x0], self.tex[y1 * N + x1]);
            let mut c = [0.0f32; 3];
            for (ch, out) in c.iter_mut().enumerate() {
                let top = t00[ch] + (t10[ch] - t00[ch]) * ax;
                let bot = t01[ch] + (t11[ch] - t01[ch]) * ax;
                *out = (top + (bot - top) * ay) * v.2;
            }
            pack(c[0], c[1], c[2])
        }
    }

    fn get_depth_strategy(&self) -> DepthStrategy {
        DepthStrategy::IfLessWrite
    }
}

/// many-small: vertex = clip position (pass-through), flat colour.
struct FlatPipe<const COUNT: bool> {
    color: u32,
    count: Cell<u64>,
}

impl<const COUNT: bool> Pipeline for FlatPipe<COUNT> {
    type Vertex = Vec4;
    type VsOut = ();
    type Pixel = u32;

    #[inline(always)]
    fn vert(&self, p: &Vec4) -> ([f32; 4], ()) {
        (*p, ())
    }

    #[inline(always)]
    fn frag(&self, _: &()) -> u32 {
        if COUNT {
            self.count.set(self.count.get() + 1);
        }
        self.color
    }

    fn get_depth_strategy(&self) -> DepthStrategy {
        DepthStrategy::IfLessWrite
    }
}

/// euc drawing one scene.
pub struct Euc {
    scene: Scene,
    color: Buffer2d<u32>,
    depth: Buffer2d<f32>,
    clear_color: u32,
    quad_idx: Vec<u32>,
    sphere: scenes::Sphere,
    sphere_idx: Vec<u32>,
    mvp: Mat4,
    model: Mat4,
    light: Vec3,
    tex: Vec<[f32; 3]>,
    small: Vec<Vec4>,
}

impl Euc {
    pub fn new(scene: Scene, w: u32, h: u32) -> Self {
        let sphere = scenes::sphere(32);
        let sphere_idx = sphere.tris.iter().flatten().map(|&k| k as u32).collect();
        let tex = scenes::checker_texture().iter().map(|t| t.map(|c| c as f32 / 255.0)).collect();
        let small = if scene == Scene::ManySmall {
            scenes::many_small(w, h).into_iter().flatten().collect()
        } else {
            Vec::new()
        };
        let clear_color = pack8(scenes::CLEAR_RGB);
        let size = [w as usize, h as usize];
        Euc {
            scene,
            color: Buffer2d::new(size, clear_color),
            depth: Buffer2d::new(size, 1.0),
            clear_color,
            quad_idx: scenes::QUAD_INDICES.iter().map(|&k| k as u32).collect(),
            sphere,
            sphere_idx,
            mvp: scenes::sphere_mvp(w, h),
            model: scenes::sphere_model(),
            light: scenes::light_dir(),
            tex,
            small,
        }
    }

    fn draw_impl<const COUNT: bool>(&mut self) -> u64 {
        let (color, depth) = (&mut self.color, &mut self.depth);
        type Cull<'a> = Triangles<'a, Buffer2d<f32>, BackfaceCullingEnabled>;
        type NoCull<'a> = Triangles<'a, Buffer2d<f32>, BackfaceCullingDisabled>;
        macro_rules! sphere {
            ($shade:expr) => {{
                let p = SpherePipe::<{ $shade }, COUNT> {
                    sphere: &self.sphere,
                    mvp: self.mvp,
                    model: self.model,
                    light: self.light,
                    tex: &self.tex,
                    count: Cell::new(0),
                };
                p.draw::<Cull<'_>, _>(&self.sphere_idx, color, Some(depth));
                p.count.get()
            }};
        }
        match self.scene {
            Scene::Fill => {
                let p = FillPipe::<COUNT> { count: Cell::new(0) };
                p.draw::<NoCull<'_>, _>(&self.quad_idx, color, Some(depth));
                p.count.get()
            }
            Scene::GouraudMesh => sphere!(GOURAUD),
            Scene::TexturedNearest => sphere!(NEAREST),
            Scene::TexturedBilinear => sphere!(BILINEAR),
            Scene::ManySmall => {
                let p = FlatPipe::<COUNT> { color: pack8(scenes::MANY_SMALL_RGB), count: Cell::new(0) };
                p.draw::<NoCull<'_>, _>(&self.small, color, Some(depth));
                p.count.get()
            }
        }
    }
}

impl Renderer for Euc {
    fn clear(&mut self) {
        self.color.clear(self.clear_color);
        self.depth.clear(1.0);
    }

    fn draw(&mut self) {
        self.draw_impl::<false>();
        core::hint::black_box(self.color.as_ref().as_ptr());
    }

    fn count(&mut self) -> Counts {
        self.clear();
        let fragments = self.draw_impl::<true>();
        let covered = self.depth.as_ref().iter().filter(|d| **d != 1.0).count() as u64;
        Counts { fragments, covered }
    }

    fn rgb(&self) -> Vec<[u8; 3]> {
        self.color.as_ref().iter().map(|p| [*p as u8, (p >> 8) as u8, (p >> 16) as u8]).collect()
    }
}
