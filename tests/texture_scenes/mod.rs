//! Scene pieces shared by the texture goldens: a frame with depth, meshes
//! built with fixel's own fixed-point trigonometry (so every target makes
//! the same vertices), and cameras.
#![allow(dead_code)]

use fixel::math::trig::sin_cos;
use fixel::math::{fx, Angle, Fx, Mat4, Vec2, Vec3};
use fixel::prelude::*;

/// A colour + depth frame in `Vec`s.
pub struct Frame {
    pub w: u32,
    pub h: u32,
    pub color: Vec<Rgba8888>,
    pub depth: Vec<u32>,
}

impl Frame {
    pub fn new(w: u32, h: u32, background: Rgba8888) -> Self {
        Self { w, h, color: vec![background; (w * h) as usize], depth: vec![u32::MAX; (w * h) as usize] }
    }

    pub fn fb(&mut self) -> Framebuffer<'_, Rgba8888, u32> {
        Framebuffer::new(
            ColorBuffer::new(&mut self.color, self.w, self.h).unwrap(),
            DepthBuffer::new(&mut self.depth, self.w, self.h).unwrap(),
        )
        .unwrap()
    }

    pub fn rgba(&self) -> Vec<u8> {
        self.color.iter().flat_map(|c| [c.r, c.g, c.b, c.a]).collect()
    }
}

/// The sub-rectangle `(col, row)` of a `cols x rows` grid of `w x h`
/// panels, as a viewport.
pub fn panel(col: u32, row: u32, w: u32, h: u32) -> PixelRect {
    PixelRect::from_origin_size((col * w) as i32, (row * h) as i32, w, h).unwrap()
}

/// `gluPerspective(fovy, w/h, near, far)`.
pub fn perspective(fovy_degrees: f32, w: u32, h: u32, near: f32, far: f32) -> Mat4 {
    Mat4::try_perspective_rh_gl(
        Angle::from_degrees(fx(fovy_degrees)),
        fixel::math::aspect_ratio(w, h),
        fx(near),
        fx(far),
    )
    .unwrap()
}

pub fn look_at(eye: [f32; 3], target: [f32; 3]) -> Mat4 {
    let v = |a: [f32; 3]| Vec3::from_f32(a[0], a[1], a[2]);
    Mat4::try_look_at_rh(v(eye), v(target), Vec3::Y).unwrap()
}

/// `k / n` of a full turn, in radians.
fn turn(k: usize, n: usize) -> Fx {
    Fx::from_bits(((fixel::math::trig::TAU.to_bits() as i64 * k as i64) / n as i64) as i32)
}

/// `k / n` as 16.16, rounded.
fn frac(k: usize, n: usize) -> Fx {
    Fx::from_bits((((k as i64) << 17) / n as i64 + 1) as i32 >> 1)
}

/// Quads `(i, j)` of a `rows x cols` vertex grid (row-major, `cols + 1`
/// vertices per row) as two triangles each, counter-clockwise seen from
/// the side the grid's normals point to when `i` runs down and `j` right
/// as seen from there.
fn grid_indices(rows: usize, cols: usize) -> Vec<u16> {
    let w = cols + 1;
    let mut out = Vec::new();
    for i in 0..rows {
        for j in 0..cols {
            let (a, b, c, d) = (i * w + j, i * w + j + 1, (i + 1) * w + j, (i + 1) * w + j + 1);
            out.extend([a, c, b, b, c, d].map(|k| k as u16));
        }
    }
    out
}

/// A UV sphere of radius `r` (the benchmark sphere's layout and
/// orientation: theta from +y, u = j / slices, v = i / stacks, seam
/// vertices with u = 1), counter-clockwise from outside.
pub fn uv_sphere(stacks: usize, slices: usize, r: Fx) -> (Vec<MeshVertex>, Vec<u16>) {
    let mut v = Vec::new();
    for i in 0..=stacks {
        let (st, ct) = sin_cos(turn(i, 2 * stacks));
        for j in 0..=slices {
            let (sp, cp) = sin_cos(turn(j, slices));
            let m = fixel::math::fixed_point::mul;
            let n = Vec3::new(m(st, cp), ct, m(st, sp));
            v.push(MeshVertex::new(n * r, n, Vec2::new(frac(j, slices), frac(i, stacks))));
        }
    }
    // The sphere's grid runs +y to -y and phi from +x towards +z: seen from
    // outside that is clockwise in (j, i), so flip.
    let mut idx = grid_indices(stacks, slices);
    for t in idx.chunks_exact_mut(3) {
        t.swap(1, 2);
    }
    (v, idx)
}

/// An open cylinder about the y axis, radius `r`, from `y = h/2` (v = 0)
/// down to `-h/2` (v = 1) in `rows` bands, u = j / slices around it like
/// the sphere; counter-clockwise from outside.
pub fn cylinder(rows: usize, slices: usize, r: Fx, h: Fx) -> (Vec<MeshVertex>, Vec<u16>) {
    let mut v = Vec::new();
    for i in 0..=rows {
        let y = fixel::math::fixed_point::mul(h, Fx::from_bits(1 << 15) - frac(i, rows));
        for j in 0..=slices {
            let (sp, cp) = sin_cos(turn(j, slices));
            let n = Vec3::new(cp, Fx::ZERO, sp);
            v.push(MeshVertex::new(Vec3::new(cp * r, y, sp * r), n, Vec2::new(frac(j, slices), frac(i, rows))));
        }
    }
    let mut idx = grid_indices(rows, slices);
    for t in idx.chunks_exact_mut(3) {
        t.swap(1, 2);
    }
    (v, idx)
}

/// A cube of half-size 1 with 24 vertices, each face with u, v from 0 to
/// 1 (u right, v down, seen from outside), counter-clockwise from outside.
pub fn cube() -> (Vec<MeshVertex>, Vec<u16>) {
    let f = |x: f32| fx(x);
    // (normal, right, down) of each face as seen from outside.
    let faces = [
        ([1.0, 0.0, 0.0], [0.0, 0.0, -1.0], [0.0, -1.0, 0.0]),
        ([-1.0, 0.0, 0.0], [0.0, 0.0, 1.0], [0.0, -1.0, 0.0]),
        ([0.0, 1.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, 1.0]),
        ([0.0, -1.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, -1.0]),
        ([0.0, 0.0, 1.0], [1.0, 0.0, 0.0], [0.0, -1.0, 0.0]),
        ([0.0, 0.0, -1.0], [-1.0, 0.0, 0.0], [0.0, -1.0, 0.0]),
    ];
    let mut v = Vec::new();
    let mut idx = Vec::new();
    for (n, r, d) in faces {
        let base = v.len() as u16;
        let n3 = Vec3::new(f(n[0]), f(n[1]), f(n[2]));
        for (su, sv) in [(0.0f32, 0.0f32), (1.0, 0.0), (0.0, 1.0), (1.0, 1.0)] {
            let p = |k: usize| n[k] + (2.0 * su - 1.0) * r[k] + (2.0 * sv - 1.0) * d[k];
            v.push(MeshVertex::new(Vec3::new(f(p(0)), f(p(1)), f(p(2))), n3, Vec2::new(f(su), f(sv))));
        }
        // Top-left, top-right, bottom-left, bottom-right: right x down points
        // into the face, so (tl, bl, tr) is counter-clockwise from outside.
        idx.extend([base, base + 2, base + 1, base + 1, base + 2, base + 3]);
    }
    (v, idx)
}

/// A horizontal floor at `y = 0` over `x in -half..half`, `z in near..far`
/// (`near > far`), as a `n x n` grid with u, v = (x, z) * `uv_per_unit`;
/// counter-clockwise seen from above.
pub fn floor(n: usize, half: f32, near: f32, far: f32, uv_per_unit: f32) -> (Vec<MeshVertex>, Vec<u16>) {
    let mut v = Vec::new();
    for i in 0..=n {
        let z = far + (near - far) * i as f32 / n as f32;
        for j in 0..=n {
            let x = -half + 2.0 * half * j as f32 / n as f32;
            v.push(MeshVertex::new(
                Vec3::from_f32(x, 0.0, z),
                Vec3::Y,
                Vec2::from_f32(x * uv_per_unit, z * uv_per_unit),
            ));
        }
    }
    (v, grid_indices(n, n))
}

/// A checker texture: `size x size` texels in squares of `square`.
pub fn checker(size: u32, square: u32, a: Rgba8888, b: Rgba8888) -> Vec<Rgba8888> {
    (0..size * size).map(|k| if ((k % size / square) ^ (k / size / square)) & 1 == 0 { a } else { b }).collect()
}

/// The benchmark sphere (bench-scene notes: back-face culling, `LEQUAL`
/// with writes, background 0x202020) drawn with `shader` in `mode`,
/// through `LitSphere` (six varyings: colour, `u, v`, `I`).
pub fn bench_sphere<FS: FragmentShader<6, Color = Rgba8888>>(
    w: u32,
    h: u32,
    mode: Interpolation,
    shader: FS,
) -> (Frame, DrawStats) {
    bench_sphere_with(fixel::scenes::sphere::LitSphere::new(w, h), w, h, mode, shader)
}

/// [`bench_sphere`] through `TexturedSphere` (three varyings: `u, v`, `I`),
/// the textured scenes' vertex shader.
pub fn textured_sphere<FS: FragmentShader<3, Color = Rgba8888>>(
    w: u32,
    h: u32,
    mode: Interpolation,
    shader: FS,
) -> (Frame, DrawStats) {
    bench_sphere_with(fixel::scenes::sphere::TexturedSphere::new(w, h), w, h, mode, shader)
}

fn bench_sphere_with<VS, FS, const N: usize>(
    vertex: VS,
    w: u32,
    h: u32,
    mode: Interpolation,
    shader: FS,
) -> (Frame, DrawStats)
where
    VS: VertexShader<N, Input = fixel::geometry::MeshVertex>,
    FS: FragmentShader<N, Color = Rgba8888>,
{
    use fixel::scenes::sphere;
    let mut frame = Frame::new(w, h, Rgba8888::opaque(0x20, 0x20, 0x20));
    let state =
        RasterState::new().with_cull(CullMode::Back).with_depth(DepthState::LESS_EQUAL_WRITE).with_interpolation(mode);
    let p = Pipeline::new(vertex, shader).with_state(state);
    let mut cache = VertexCache::<N, 64>::new();
    let stats = p
        .draw_indexed_cached(
            &mut frame.fb(),
            &sphere::VERTICES,
            sphere::index_list(),
            Topology::TriangleList,
            &mut cache,
        )
        .unwrap();
    (frame, stats)
}
