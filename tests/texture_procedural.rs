//! Procedural solid textures (lecture 8, "F(p) -> colour"): a 3D checker,
//! stripes and fractal value noise evaluated at each fragment's
//! object-space point on three spheres, Lambert-lit.

mod common;
mod texture_scenes;

use fixel::math::{Angle, Mat4, Vec3};
use fixel::prelude::*;
use fixel::shaders::{ProceduralShader, SolidMesh};
use fixel::texture::procedural::{Checker, Noise, Procedural, Stripes};
use texture_scenes::{panel, perspective, uv_sphere, Frame};

const P: u32 = 100;

fn draw<T: Procedural>(frame: &mut Frame, k: u32, texture: T) -> u32 {
    let (vertices, indices) = uv_sphere(24, 32, Fx::ONE);
    let model =
        Mat4::from_rotation_x(Angle::from_degrees(fx(25.0))) * Mat4::from_rotation_y(Angle::from_degrees(fx(30.0)));
    let mvp = perspective(40.0, P, P, 0.1, 20.0) * Mat4::from_translation(Vec3::from_f32(0.0, 0.0, -3.2)) * model;
    let mesh = SolidMesh::new(mvp, model, Vec3::from_f32(-0.5, 0.7, 0.6).normalize_or_zero());
    let p = Pipeline::new(mesh, ProceduralShader::new(texture))
        .with_state(RasterState::new().with_cull(CullMode::Back))
        .with_viewport(panel(k, 0, P, P));
    p.draw_indexed(&mut frame.fb(), &vertices, &indices, Topology::TriangleList).unwrap().fragments
}

#[test]
fn checker_stripes_and_noise_spheres() {
    let mut frame = Frame::new(3 * P, P, Rgba8888::opaque(30, 30, 36));
    let (light, dark) = (Rgba8888::opaque(240, 230, 210), Rgba8888::opaque(60, 90, 160));
    let n = draw(&mut frame, 0, Checker { scale: fx(2.0), a: light, b: dark });
    let stripes = Stripes { direction: Vec3::from_f32(2.0, 3.0, 0.0), a: light, b: Rgba8888::opaque(180, 40, 40) };
    assert_eq!(draw(&mut frame, 1, stripes), n);
    let noise = Noise {
        scale: fx(3.0),
        octaves: 4,
        seed: 3,
        a: Rgba8888::opaque(40, 20, 10),
        b: Rgba8888::opaque(250, 200, 120),
    };
    assert_eq!(draw(&mut frame, 2, noise), n);
    common::check_golden("texture_procedural", 3 * P, P, &frame.rgba());
}
