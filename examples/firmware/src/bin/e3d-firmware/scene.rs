//! The vertex stage and primitive assembly the host benchmark runs for
//! embedded-3dgfx (`benches/compare/e3d_side.rs`, `E3d::assemble`), ported
//! to `no_std`: f32 throughout, as the peer is (hardware floats on the M4F,
//! soft-float on the M0 — that is the peer's cost), over the host
//! benchmark's own scene data (`benches/compare/scenes.rs`, turned into
//! tables by `build.rs`).
//!
//! Per vertex: `clip = P V M p`, NDC by `/w`, whole-pixel screen position by
//! truncation (`Point2<i32>`, like the crate's own `transform_point`), NDC z
//! mapped to `[0, 65535]` for its `(z * 65536) as u32 >> 16` depth,
//! `I = 0.15 + 0.85 max(0, (M n) . L)`; culling by NDC signed area, CCW
//! front. The crate does depth test, Gouraud, texturing and pixel output.
//!
//! Differences from the host run, all forced by the machine:
//! - the sphere is shaded one grid row at a time (two rows of 33 shaded
//!   vertices live at once, 2.4 KB) instead of into a 1089-vertex array
//!   (39 KB, more than the micro:bit's RAM); every vertex is still shaded
//!   once per pass and the triangles come out in the notes' order;
//! - many-small's triangles come from fixel's integer generator
//!   (`fixel::scenes::many_small::Triangles`, the triangles fixel draws, at
//!   the same cost in both columns), converted to f32 clip coordinates,
//!   instead of the host's f32 generator (20,000 x 6 `sinf` per pass would
//!   dwarf the rendering on the M0); the two agree to about 2^-20 pixel.

use embedded_3dgfx::pipeline::assemble::primitive::DrawPrimitive;
use embedded_graphics_core::pixelcolor::Rgb565;
use fixel::scenes::many_small;
use nalgebra::Point2;

/// Generated tables: the host's f32 values, printed exactly.
#[allow(clippy::approx_constant, clippy::excessive_precision, clippy::unreadable_literal)]
mod data {
    include!(concat!(env!("OUT_DIR"), "/e3d_scene.rs"));
}
use data::*;
pub use data::{CLEAR_RGB, FRAME, TEX_PALETTE, TEX_SIZE};

/// 4x4 f32 matrix, column-major (`m[col][row]`), as the host's `Mat4`.
type Mat4 = [[f32; 4]; 4];

/// `m v`, in the host's order of operations.
fn transform(m: &Mat4, v: [f32; 4]) -> [f32; 4] {
    let mut out = [0.0f32; 4];
    for (r, o) in out.iter_mut().enumerate() {
        *o = m[0][r] * v[0] + m[1][r] * v[1] + m[2][r] * v[2] + m[3][r] * v[3];
    }
    out
}

/// The scenes embedded-3dgfx can draw (it has no bilinear sampling).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Scene {
    /// Full-screen Gouraud quad, no culling.
    Fill,
    /// The lit sphere through its Gouraud primitive, back faces culled.
    GouraudMesh,
    /// The lit sphere with the checker, nearest texel, perspective-correct.
    TexturedNearest,
    /// 20,000 flat triangles of 10 px^2, no culling.
    ManySmall,
}

impl Scene {
    /// In the notes' order.
    pub const ALL: [Self; 4] = [Self::Fill, Self::GouraudMesh, Self::TexturedNearest, Self::ManySmall];

    /// The scene's name in the notes.
    pub const fn name(self) -> &'static str {
        match self {
            Self::Fill => "fill",
            Self::GouraudMesh => "gouraud-mesh",
            Self::TexturedNearest => "textured-nearest",
            Self::ManySmall => "many-small",
        }
    }
}

/// Linear [0, 1] colour to Rgb565, rounded (the host's `rgb565`).
fn rgb565(c: [f32; 3]) -> Rgb565 {
    let q = |v: f32, max: f32| (v.clamp(0.0, 1.0) * max + 0.5) as u8;
    Rgb565::new(q(c[0], 31.0), q(c[1], 63.0), q(c[2], 31.0))
}

/// 8-bit RGB to Rgb565 by truncation (the host's `rgb565_8`).
pub const fn rgb565_8(c: [u8; 3]) -> Rgb565 {
    Rgb565::new(c[0] >> 3, c[1] >> 2, c[2] >> 3)
}

/// A shaded vertex (the host's `VOut`).
#[derive(Clone, Copy)]
struct VOut {
    /// Whole-pixel screen position (truncated).
    p: Point2<i32>,
    /// NDC x, y, for culling.
    ndc: [f32; 2],
    /// NDC z mapped to [0, 65535].
    depth: f32,
    /// w_clip, for its perspective-correct texturing.
    w: f32,
    color: Rgb565,
    uv: [f32; 2],
}

impl VOut {
    const ZERO: Self =
        Self { p: Point2::new(0, 0), ndc: [0.0; 2], depth: 0.0, w: 1.0, color: Rgb565::new(0, 0, 0), uv: [0.0; 2] };

    fn from_clip(c: [f32; 4]) -> Self {
        let ndc = [c[0] / c[3], c[1] / c[3], c[2] / c[3]];
        let (w, h) = (FRAME.0 as f32, FRAME.1 as f32);
        Self {
            p: Point2::new(((1.0 + ndc[0]) * 0.5 * w) as i32, ((1.0 - ndc[1]) * 0.5 * h) as i32),
            ndc: [ndc[0], ndc[1]],
            depth: (ndc[2] * 0.5 + 0.5) * 65535.0,
            w: c[3],
            ..Self::ZERO
        }
    }
}

/// CCW in NDC is front.
fn front_facing(a: &VOut, b: &VOut, c: &VOut) -> bool {
    (b.ndc[0] - a.ndc[0]) * (c.ndc[1] - a.ndc[1]) - (b.ndc[1] - a.ndc[1]) * (c.ndc[0] - a.ndc[0]) > 0.0
}

/// Sphere vertex `k` of the grid, shaded.
fn shade_sphere_vertex(k: usize, textured: bool) -> VOut {
    let (p, uv) = (SPHERE_POSITIONS[k], SPHERE_UVS[k]);
    let mut v = VOut::from_clip(transform(&SPHERE_MVP, [p[0], p[1], p[2], 1.0]));
    let n = transform(&SPHERE_MODEL, [p[0], p[1], p[2], 0.0]);
    let k = 0.15 + 0.85 * (n[0] * LIGHT[0] + n[1] * LIGHT[1] + n[2] * LIGHT[2]).max(0.0);
    let b = if textured { [1.0; 3] } else { SPHERE_BASE };
    v.color = rgb565([b[0] * k, b[1] * k, b[2] * k]);
    v.uv = uv;
    v
}

/// The primitive list is full.
pub struct Full;

/// Runs `scene`'s vertex stage and assembly, handing each primitive to
/// `emit` in submission order; stops at the first `Err` (a full list).
pub fn assemble(
    scene: Scene,
    texture_id: u32,
    emit: &mut impl FnMut(DrawPrimitive) -> Result<(), Full>,
) -> Result<(), Full> {
    match scene {
        Scene::Fill => {
            let mut verts = [VOut::ZERO; 4];
            for (v, (p, c)) in verts.iter_mut().zip(QUAD_POSITIONS.iter().zip(QUAD_COLORS.iter())) {
                *v = VOut { color: rgb565(*c), ..VOut::from_clip(*p) };
            }
            for t in QUAD_INDICES.chunks_exact(3) {
                let [a, b, c] = [0, 1, 2].map(|k| verts[t[k] as usize]);
                emit(DrawPrimitive::GouraudTriangleWithDepth {
                    points: [a.p, b.p, c.p],
                    depths: [a.depth, b.depth, c.depth],
                    colors: [a.color, b.color, c.color],
                })?;
            }
        }
        Scene::GouraudMesh | Scene::TexturedNearest => {
            let textured = scene == Scene::TexturedNearest;
            const ROW: usize = SPHERE_GRID + 1;
            let mut rows = [[VOut::ZERO; ROW]; 2];
            for (j, v) in rows[0].iter_mut().enumerate() {
                *v = shade_sphere_vertex(j, textured);
            }
            for i in 0..SPHERE_GRID {
                let (top, bottom) = (i % 2, (i + 1) % 2);
                for (j, v) in rows[bottom].iter_mut().enumerate() {
                    *v = shade_sphere_vertex((i + 1) * ROW + j, textured);
                }
                for j in 0..SPHERE_GRID {
                    let (a, b, c, d) = (rows[top][j], rows[top][j + 1], rows[bottom][j], rows[bottom][j + 1]);
                    // The notes' quad (i, j): (a, b, c) unless i = 0, (b, d, c) unless i = 31.
                    let tris = [(i != 0, [a, b, c]), (i != SPHERE_GRID - 1, [b, d, c])];
                    for [a, b, c] in tris.into_iter().filter_map(|(keep, t)| keep.then_some(t)) {
                        if !front_facing(&a, &b, &c) {
                            continue;
                        }
                        emit(if textured {
                            DrawPrimitive::TexturedGouraudTriangleWithDepth {
                                points: [a.p, b.p, c.p],
                                depths: [a.depth, b.depth, c.depth],
                                ws: [a.w, b.w, c.w],
                                uvs: [a.uv, b.uv, c.uv],
                                colors: [a.color, b.color, c.color],
                                texture_id,
                            }
                        } else {
                            DrawPrimitive::GouraudTriangleWithDepth {
                                points: [a.p, b.p, c.p],
                                depths: [a.depth, b.depth, c.depth],
                                colors: [a.color, b.color, c.color],
                            }
                        })?;
                    }
                }
            }
        }
        Scene::ManySmall => {
            let color = rgb565_8(MANY_SMALL_RGB);
            // Generated in place, as fixel's batch takes them.
            let mut triangles = many_small::Triangles::new(FRAME.0, FRAME.1);
            let mut tri = [fixel::vertex::ClipVertex::new(fixel::math::DVec4::ZERO, []); 3];
            while triangles.next_into(&mut tri) {
                let [a, b, c] = tri.map(|v| {
                    let p = v.position;
                    VOut::from_clip([p.x.to_num(), p.y.to_num(), p.z.to_num(), 1.0])
                });
                emit(DrawPrimitive::ColoredTriangleWithDepth {
                    points: [a.p, b.p, c.p],
                    depths: [a.depth, b.depth, c.depth],
                    color,
                })?;
            }
        }
    }
    Ok(())
}
