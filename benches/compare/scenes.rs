//! The five standard scenes of the bench-scene notes, renderer-neutral and in
//! `f32` (the peers' native number type; fixel converts at the API edge).
//!
//! Positions are produced in clip space with OpenGL conventions (column
//! vectors, right-handed eye space looking down -Z, NDC x right / y up /
//! z in [-1, 1], w > 0), colours as linear `f32` in [0, 1] and the texture as
//! 8-bit RGB texels. Each renderer adapts this to its own API.

use core::f32::consts::PI;

/// The resolutions of the main table.
pub const RESOLUTIONS: [(u32, u32); 2] = [(320, 240), (640, 480)];

/// Colour the frame is cleared to, 8-bit RGB.
pub const CLEAR_RGB: [u8; 3] = [0x20, 0x20, 0x20];

/// The standard scenes.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Scene {
    Fill,
    GouraudMesh,
    TexturedNearest,
    TexturedBilinear,
    ManySmall,
}

impl Scene {
    /// All scenes in table order.
    pub const ALL: [Scene; 5] =
        [Scene::Fill, Scene::GouraudMesh, Scene::TexturedNearest, Scene::TexturedBilinear, Scene::ManySmall];

    /// The name used in the notes and on the command line.
    pub fn name(self) -> &'static str {
        match self {
            Scene::Fill => "fill",
            Scene::GouraudMesh => "gouraud-mesh",
            Scene::TexturedNearest => "textured-nearest",
            Scene::TexturedBilinear => "textured-bilinear",
            Scene::ManySmall => "many-small",
        }
    }

    /// Triangles submitted per frame.
    pub fn triangles(self) -> u64 {
        match self {
            Scene::Fill => 2,
            Scene::ManySmall => MANY_SMALL_COUNT as u64,
            _ => 1984,
        }
    }

    /// Fragments passing the depth test as the notes give them (unsnapped
    /// float coverage, which is what euc counts).
    pub fn notes_fragments(self, w: u32, h: u32) -> Option<u64> {
        match (self, w, h) {
            (Scene::Fill, _, _) => Some(w as u64 * h as u64),
            (Scene::ManySmall, 320, 240) => Some(119_446),
            (Scene::ManySmall, 640, 480) => Some(171_611),
            (_, 320, 240) => Some(25_709),
            (_, 640, 480) => Some(102_913),
            _ => None,
        }
    }
}

// ---------------------------------------------------------------------------
// Small linear algebra (column vectors, column-major storage m[col][row])
// ---------------------------------------------------------------------------

pub type Vec3 = [f32; 3];
pub type Vec4 = [f32; 4];

/// 4x4 matrix, column-major: `m[c][r]` is row r of column c.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Mat4 {
    pub m: [[f32; 4]; 4],
}

impl Mat4 {
    /// From rows as written on paper.
    pub fn from_rows(r: [[f32; 4]; 4]) -> Mat4 {
        let mut m = [[0.0; 4]; 4];
        for (row, vals) in r.iter().enumerate() {
            for (col, v) in vals.iter().enumerate() {
                m[col][row] = *v;
            }
        }
        Mat4 { m }
    }

    pub fn mul(&self, o: &Mat4) -> Mat4 {
        let mut m = [[0.0f32; 4]; 4];
        for (c, col) in m.iter_mut().enumerate() {
            for (r, v) in col.iter_mut().enumerate() {
                *v = (0..4).map(|k| self.m[k][r] * o.m[c][k]).sum();
            }
        }
        Mat4 { m }
    }

    pub fn transform(&self, v: Vec4) -> Vec4 {
        let mut out = [0.0f32; 4];
        for (r, o) in out.iter_mut().enumerate() {
            *o = self.m[0][r] * v[0] + self.m[1][r] * v[1] + self.m[2][r] * v[2] + self.m[3][r] * v[3];
        }
        out
    }

    pub fn transform_point(&self, p: Vec3) -> Vec4 {
        self.transform([p[0], p[1], p[2], 1.0])
    }

    pub fn transform_dir(&self, d: Vec3) -> Vec3 {
        let v = self.transform([d[0], d[1], d[2], 0.0]);
        [v[0], v[1], v[2]]
    }

    pub fn translate(x: f32, y: f32, z: f32) -> Mat4 {
        Mat4::from_rows([[1.0, 0.0, 0.0, x], [0.0, 1.0, 0.0, y], [0.0, 0.0, 1.0, z], [0.0, 0.0, 0.0, 1.0]])
    }

    pub fn rotate_x(a: f32) -> Mat4 {
        let (s, c) = a.sin_cos();
        Mat4::from_rows([[1.0, 0.0, 0.0, 0.0], [0.0, c, -s, 0.0], [0.0, s, c, 0.0], [0.0, 0.0, 0.0, 1.0]])
    }

    pub fn rotate_y(a: f32) -> Mat4 {
        let (s, c) = a.sin_cos();
        Mat4::from_rows([[c, 0.0, s, 0.0], [0.0, 1.0, 0.0, 0.0], [-s, 0.0, c, 0.0], [0.0, 0.0, 0.0, 1.0]])
    }

    /// gluPerspective: fovy in degrees; eye z = -near maps to NDC -1 and
    /// z = -far to +1, w_clip = -z_eye.
    pub fn perspective(fovy_deg: f32, aspect: f32, near: f32, far: f32) -> Mat4 {
        let f = 1.0 / (fovy_deg.to_radians() * 0.5).tan();
        Mat4::from_rows([
            [f / aspect, 0.0, 0.0, 0.0],
            [0.0, f, 0.0, 0.0],
            [0.0, 0.0, (far + near) / (near - far), 2.0 * far * near / (near - far)],
            [0.0, 0.0, -1.0, 0.0],
        ])
    }
}

pub fn dot3(a: Vec3, b: Vec3) -> f32 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

pub fn normalize3(a: Vec3) -> Vec3 {
    let l = dot3(a, a).sqrt();
    [a[0] / l, a[1] / l, a[2] / l]
}

/// Clip -> NDC by /w.
pub fn clip_to_ndc(c: Vec4) -> Vec3 {
    [c[0] / c[3], c[1] / c[3], c[2] / c[3]]
}

// ---------------------------------------------------------------------------
// fill: full-screen Gouraud quad
// ---------------------------------------------------------------------------

/// Clip positions of the fill quad (z = 0, w = 1).
pub const QUAD_POSITIONS: [Vec4; 4] =
    [[-1.0, -1.0, 0.0, 1.0], [1.0, -1.0, 0.0, 1.0], [1.0, 1.0, 0.0, 1.0], [-1.0, 1.0, 0.0, 1.0]];
/// Vertex colours: red, green, blue, white.
pub const QUAD_COLORS: [Vec3; 4] = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0], [1.0, 1.0, 1.0]];
/// Triangles (v0, v1, v2), (v0, v2, v3).
pub const QUAD_INDICES: [u16; 6] = [0, 1, 2, 0, 2, 3];

// ---------------------------------------------------------------------------
// The UV sphere of gouraud-mesh and the two textured scenes
// ---------------------------------------------------------------------------

/// A UV sphere: positions (= normals), texture coordinates, triangles.
pub struct Sphere {
    pub pos: Vec<Vec3>,
    pub uv: Vec<[f32; 2]>,
    pub tris: Vec<[u16; 3]>,
}

/// UV sphere r = 1 with `n` stacks and `n` slices, counter-clockwise seen
/// from outside; `n = 32` is the standard one (1089 vertices, 1984 triangles).
pub fn sphere(n: usize) -> Sphere {
    let mut pos = Vec::with_capacity((n + 1) * (n + 1));
    let mut uv = Vec::with_capacity((n + 1) * (n + 1));
    for i in 0..=n {
        let theta = PI * i as f32 / n as f32; // 0 at +Y
        for j in 0..=n {
            let phi = 2.0 * PI * j as f32 / n as f32;
            pos.push([theta.sin() * phi.cos(), theta.cos(), theta.sin() * phi.sin()]);
            uv.push([j as f32 / n as f32, i as f32 / n as f32]);
        }
    }
    let idx = |i: usize, j: usize| (i * (n + 1) + j) as u16;
    let mut tris = Vec::with_capacity(2 * n * n);
    for i in 0..n {
        for j in 0..n {
            let (a, b, c, d) = (idx(i, j), idx(i, j + 1), idx(i + 1, j), idx(i + 1, j + 1));
            if i != 0 {
                tris.push([a, b, c]);
            }
            if i != n - 1 {
                tris.push([b, d, c]);
            }
        }
    }
    Sphere { pos, uv, tris }
}

/// Model matrix M = Rx(0.4) * Ry(0.7) (Ry applied first).
pub fn sphere_model() -> Mat4 {
    Mat4::rotate_x(0.4).mul(&Mat4::rotate_y(0.7))
}

/// P * V * M for a W x H target: V = translate(0, 0, -2.5),
/// P = gluPerspective(60 deg, W/H, 0.1, 100).
pub fn sphere_mvp(w: u32, h: u32) -> Mat4 {
    let p = Mat4::perspective(60.0, w as f32 / h as f32, 0.1, 100.0);
    p.mul(&Mat4::translate(0.0, 0.0, -2.5)).mul(&sphere_model())
}

/// World-space light direction L = normalize(-1, 1, 1).
pub fn light_dir() -> Vec3 {
    normalize3([-1.0, 1.0, 1.0])
}

/// Base colour of the Gouraud sphere.
pub const SPHERE_BASE: Vec3 = [1.0, 0.75, 0.3];

/// Per-vertex intensity I = 0.15 + 0.85 * max(0, (M n) . L).
pub fn intensity(model: &Mat4, n: Vec3, l: Vec3) -> f32 {
    0.15 + 0.85 * dot3(model.transform_dir(n), l).max(0.0)
}

// ---------------------------------------------------------------------------
// Checker texture of the textured scenes
// ---------------------------------------------------------------------------

pub const TEX_SIZE: usize = 256;
const TEX_LIGHT: [u8; 3] = [0xF0, 0xF0, 0xF0];
const TEX_DARK: [u8; 3] = [0x20, 0x40, 0xA0];

/// 256x256 RGB texels, row-major, row = v * 256: light where
/// `((x >> 4) ^ (y >> 4)) & 1 == 0`.
pub fn checker_texture() -> Vec<[u8; 3]> {
    (0..TEX_SIZE * TEX_SIZE)
        .map(|k| if (((k % TEX_SIZE) >> 4) ^ ((k / TEX_SIZE) >> 4)) & 1 == 0 { TEX_LIGHT } else { TEX_DARK })
        .collect()
}

// ---------------------------------------------------------------------------
// many-small: 20,000 tiny equilateral triangles
// ---------------------------------------------------------------------------

pub const MANY_SMALL_COUNT: usize = 20_000;
pub const MANY_SMALL_RGB: [u8; 3] = [0x1A, 0x80, 0xFF];

/// xorshift32, `f = (x >> 8) / 2^24` (exact in f32), stepped before each use.
struct XorShift32(u32);

impl XorShift32 {
    fn next_f(&mut self) -> f32 {
        let mut x = self.0;
        x ^= x << 13;
        x ^= x >> 17;
        x ^= x << 5;
        self.0 = x;
        (x >> 8) as f32 / 16_777_216.0
    }
}

/// The triangles in submission order, three clip-space vertices each (w = 1,
/// the same z for all three).
///
/// All arithmetic is f32, in the notes' order (centre in pixels, then
/// cos/sin of theta + 2 pi k / 3, then pixel -> clip): this reproduces the
/// notes' counts through euc exactly (f64 gives 119,448 at 320x240, not
/// 119,446).
pub fn many_small(w: u32, h: u32) -> Vec<[Vec4; 3]> {
    let (wf, hf) = (w as f32, h as f32);
    // Circumradius of an equilateral triangle of area 10 px^2.
    let r = (4.0 * 10.0 / (3.0 * 3.0f32.sqrt())).sqrt();
    let mut rng = XorShift32(0x1234_5678);
    let tau = 2.0 * PI;
    (0..MANY_SMALL_COUNT)
        .map(|_| {
            let cx = rng.next_f() * wf;
            let cy = rng.next_f() * hf;
            let theta = rng.next_f() * tau;
            let z = rng.next_f() * 1.8 - 0.9;
            let mut tri = [[0.0f32; 4]; 3];
            for (k, v) in tri.iter_mut().enumerate() {
                let a = theta + tau * k as f32 / 3.0;
                let (px, py) = (cx + r * a.cos(), cy - r * a.sin());
                *v = [2.0 * px / wf - 1.0, 1.0 - 2.0 * py / hf, z, 1.0];
            }
            tri
        })
        .collect()
}
