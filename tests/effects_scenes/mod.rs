//! Scenes shared by the effects tests and examples: a camera, a checkered
//! backdrop and lit meshes, drawn with fixel's ordinary pipeline.
#![allow(dead_code, clippy::too_many_arguments)]

use fixel::color::{Rgb888, RgbFx};
use fixel::geometry::MeshVertex;
use fixel::lighting::{Light, Lights, Material, Specular};
use fixel::math::{aspect_ratio, fx, Angle, Fx, Mat4, Vec3};
use fixel::prelude::*;
use fixel::shaders::{LitObject, Shading};

/// Golden image size.
pub const W: u32 = 160;
/// Golden image size.
pub const H: u32 = 120;

/// `gluPerspective(50 deg, w / h, 0.5, 30)`.
pub fn lens(w: u32, h: u32) -> Mat4 {
    Mat4::try_perspective_rh_gl(Angle::from_degrees(fx(50.0)), aspect_ratio(w, h), fx(0.5), fx(30.0)).unwrap()
}

/// Owned colour and depth memory for one frame.
pub struct Frame {
    pub color: Vec<Rgb888>,
    pub depth: Vec<u16>,
    pub w: u32,
    pub h: u32,
}

impl Frame {
    pub fn new(w: u32, h: u32) -> Self {
        Self { color: vec![Rgb888::BLACK; (w * h) as usize], depth: vec![u16::MAX; (w * h) as usize], w, h }
    }

    pub fn fb(&mut self) -> Framebuffer<'_, Rgb888, u16> {
        Framebuffer::new(
            ColorBuffer::new(&mut self.color, self.w, self.h).unwrap(),
            DepthBuffer::new(&mut self.depth, self.w, self.h).unwrap(),
        )
        .unwrap()
    }
}

struct Coloured(Mat4);

impl VertexShader<3> for Coloured {
    type Input = (Vec3, [Fx; 3]);
    fn shade(&self, (p, c): &(Vec3, [Fx; 3])) -> ClipVertex<3> {
        ClipVertex::new(self.0.transform_point(*p), *c)
    }
}

/// A `cells x rows` checkerboard in the plane `z = z` spanning `x` in
/// `[-half_w, half_w]`, `y` in `[y0, y0 + 2 half_w rows / cells]`, or the
/// floor `y = y0` when `floor` (then rows run along -z from `z`).
pub fn checker(
    fb: &mut Framebuffer<'_, Rgb888, u16>,
    vp: &Mat4,
    z: f32,
    y0: f32,
    half_w: f32,
    cells: u32,
    rows: u32,
    floor: bool,
) {
    let s = 2.0 * half_w / cells as f32;
    let mut v = Vec::new();
    let mut idx: Vec<u16> = Vec::new();
    for j in 0..rows {
        for i in 0..cells {
            let c = if (i + j) % 2 == 0 { [0.75, 0.72, 0.65] } else { [0.25, 0.3, 0.4] };
            let c = c.map(fx);
            let (x0, x1) = (-half_w + i as f32 * s, -half_w + (i + 1) as f32 * s);
            let (a, b) = (j as f32 * s, (j + 1) as f32 * s);
            let p = |x: f32, t: f32| if floor { Vec3::from_f32(x, y0, z - t) } else { Vec3::from_f32(x, y0 + t, z) };
            let base = v.len() as u16;
            v.extend([(p(x0, a), c), (p(x1, a), c), (p(x1, b), c), (p(x0, b), c)]);
            idx.extend([base, base + 1, base + 2, base, base + 2, base + 3]);
        }
    }
    Pipeline::new(Coloured(*vp), VertexColor::<Rgb888>::new())
        .draw_indexed(fb, &v, &idx, Topology::TriangleList)
        .unwrap();
}

/// One white directional light from the upper left front.
pub fn lights() -> Lights<2> {
    let mut l = Lights::new(Specular::BlinnPhong);
    l.push(Light::directional(Vec3::from_f32(-0.5, -0.7, -0.6), RgbFx::WHITE)).unwrap();
    l
}

/// Draws an indexed mesh lit (Gouraud, back faces culled) in `color`.
pub fn lit_mesh(
    fb: &mut Framebuffer<'_, Rgb888, u16>,
    mesh: (&[MeshVertex], &[u16]),
    model: Mat4,
    view: Mat4,
    proj: Mat4,
    lights: &Lights<2>,
    color: [f32; 3],
    shading: Shading,
) {
    let m = Material::plastic(RgbFx::from_f32(color[0], color[1], color[2]), 24);
    let o = LitObject::try_new(model, view, proj, lights, m).unwrap();
    o.draw(fb, shading, mesh, RasterState::new().with_cull(CullMode::Back), None).unwrap();
}

/// The unit cube (side 2) as `u16` indices.
pub fn cube() -> (Vec<MeshVertex>, Vec<u16>) {
    let m = fixel::geometry::primitives::cube::mesh();
    (m.vertices().to_vec(), m.index_list().iter().map(|&i| i as u16).collect())
}
