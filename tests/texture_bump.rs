//! Bump mapping (lecture 8): a sphere and a cylinder, plain (left) and
//! with a height map perturbing the normal before Phong lighting (right);
//! and displacement mapping, which moves the vertices and so changes the
//! silhouette, beside the bump-mapped sphere with the same heights (both
//! shaded with the same bump map, so only the geometry differs).

mod common;
mod texture_scenes;

use fixel::color::GrayColor;
use fixel::color::RgbFx;
use fixel::lighting::{Light, Lights, Material, Specular};
use fixel::math::fixed_point::mul;
use fixel::math::trig::{cos, sin_cos, TAU};
use fixel::math::{Angle, Mat4, Vec3};
use fixel::prelude::*;
use fixel::shaders::{BumpShader, EyeSpaceMesh, TangentSpaceMesh};
use fixel::texture::bump::{displace, tangents, HeightMap, TangentVertex};
use fixel::texture::noise::fractal;
use fixel::texture::procedural::bake;
use fixel::texture::Texture;
use texture_scenes::{cylinder, panel, perspective, uv_sphere, Frame};

const PW: u32 = 160;
const PH: u32 = 120;

/// Solid noise on the unit sphere, sampled through the sphere's own
/// parametrization so the map has no seam: `h(u, v) = fractal(6 p)`.
fn sphere_heights() -> Vec<Gray8> {
    let mut t = vec![Gray8::new(0); 128 * 64];
    let f = |p: Vec3| {
        let (u, v) = (p.x, p.y);
        let (st, ct) = sin_cos(mul(TAU, v) / 2);
        let (sp, cp) = sin_cos(mul(TAU, u));
        let q = Vec3::new(mul(st, cp), ct, mul(st, sp)) * fx(6.0);
        let h = fractal(q, 11, 3);
        Rgba8888::opaque((h.to_bits() >> 8) as u8, 0, 0)
    };
    bake(&f, &mut t, 128, 64).unwrap();
    t
}

/// A grid of round bumps: 16 around, 5 down, `h = ((1 + cos 2pi 16u) / 2) ((1 + cos 2pi 5v) / 2)`.
fn cylinder_heights() -> Vec<Gray8> {
    let mut t = vec![Gray8::new(0); 128 * 64];
    let f = |p: Vec3| {
        let a = (Fx::ONE + cos(mul(TAU, p.x) * 16)) / 2;
        let b = (Fx::ONE + cos(mul(TAU, p.y) * 5)) / 2;
        Rgba8888::opaque((mul(a, b).to_bits().min(65535) >> 8) as u8, 0, 0)
    };
    bake(&f, &mut t, 128, 64).unwrap();
    t
}

fn with_tangents(mesh: &(Vec<MeshVertex>, Vec<u16>)) -> Vec<TangentVertex> {
    let mut out = vec![TangentVertex::default(); mesh.0.len()];
    tangents(&mesh.0, &mesh.1, &mut out).unwrap();
    out
}

/// `k_a = 0.12 c`, `k_d = 0.88 c`, white highlights of weight 0.45.
fn material(c: Rgba8888) -> Material {
    let c = RgbFx::from_f32(c.r as f32 / 255.0, c.g as f32 / 255.0, c.b as f32 / 255.0);
    Material {
        ambient: c.scale(fx(0.12)),
        diffuse: c.scale(fx(0.88)),
        specular: RgbFx::splat(fx(0.45)),
        shininess: 24,
        alpha: Fx::ONE,
    }
}

/// One white directional light from the upper left, in eye space.
fn lights() -> Lights<1> {
    let towards = Vec3::from_f32(-0.5, 0.6, 0.8);
    Lights::from_slice(Specular::Phong, &[Light::directional(-towards, RgbFx::WHITE)]).unwrap()
}

#[allow(clippy::too_many_arguments)]
fn draw(
    frame: &mut Frame,
    viewport: PixelRect,
    vertices: &[TangentVertex],
    indices: &[u16],
    heights: &[Gray8],
    strength: f32,
    model: Mat4,
    paint: Rgba8888,
) -> DrawStats {
    let projection = perspective(45.0, PW, PH, 0.1, 20.0);
    let model_view = Mat4::from_translation(Vec3::from_f32(0.0, 0.0, -3.4)) * model;
    let mesh = TangentSpaceMesh(EyeSpaceMesh::new(&projection, model_view, model));
    let height = HeightMap::new(Texture::from_colors(heights, 128, 64).unwrap());
    let lights = lights();
    let shader = BumpShader { height, strength: fx(strength), lights: &lights, material: material(paint) };
    let p =
        Pipeline::new(mesh, shader).with_state(RasterState::new().with_cull(CullMode::Back)).with_viewport(viewport);
    p.draw_indexed(&mut frame.fb(), vertices, indices, Topology::TriangleList).unwrap()
}

#[test]
fn bump_mapped_sphere_and_cylinder_beside_plain() {
    let sphere = with_tangents(&uv_sphere(32, 48, Fx::ONE));
    let sphere_idx = uv_sphere(32, 48, Fx::ONE).1;
    let cyl_mesh = cylinder(8, 48, fx(0.75), fx(1.3));
    let cyl = with_tangents(&cyl_mesh);
    let (sh, ch) = (sphere_heights(), cylinder_heights());
    let turn = Mat4::from_rotation_y(Angle::from_degrees(fx(20.0)));
    let mut frame = Frame::new(2 * PW, 2 * PH, Rgba8888::opaque(30, 30, 36));
    let orange = Rgba8888::opaque(220, 140, 60);
    let blue = Rgba8888::opaque(110, 150, 210);
    let plain = draw(&mut frame, panel(0, 0, PW, PH), &sphere, &sphere_idx, &sh, 0.0, Mat4::IDENTITY, orange);
    let bumped = draw(&mut frame, panel(1, 0, PW, PH), &sphere, &sphere_idx, &sh, 0.04, Mat4::IDENTITY, orange);
    // Bump mapping does not move the surface: the same pixels are covered.
    assert_eq!(plain.fragments, bumped.fragments);
    let plain = draw(&mut frame, panel(0, 1, PW, PH), &cyl, &cyl_mesh.1, &ch, 0.0, turn, blue);
    let bumped = draw(&mut frame, panel(1, 1, PW, PH), &cyl, &cyl_mesh.1, &ch, 0.025, turn, blue);
    assert_eq!(plain.fragments, bumped.fragments);
    common::check_golden("texture_bump", 2 * PW, 2 * PH, &frame.rgba());
}

#[test]
fn displacement_changes_the_silhouette() {
    let (mut vertices, idx) = uv_sphere(64, 96, fx(0.85));
    let heights = sphere_heights();
    let bumpy = with_tangents(&(vertices.clone(), idx.clone()));
    let map = HeightMap::new(Texture::from_colors(&heights, 128, 64).unwrap());
    // Heights about their mean, 0.6 units peak to peak at most.
    let mean = heights.iter().map(|h| h.luma() as u32).sum::<u32>() as f32 / heights.len() as f32 / 255.0;
    displace(&mut vertices, &map, fx(0.6), fx(-0.6 * mean));
    let displaced = with_tangents(&(vertices, idx.clone()));
    let mut frame = Frame::new(2 * PW, PH, Rgba8888::opaque(30, 30, 36));
    let orange = Rgba8888::opaque(220, 140, 60);
    draw(&mut frame, panel(0, 0, PW, PH), &bumpy, &idx, &heights, 0.04, Mat4::IDENTITY, orange);
    draw(&mut frame, panel(1, 0, PW, PH), &displaced, &idx, &heights, 0.04, Mat4::IDENTITY, orange);
    // The outline moves (mostly out: the bumps' tops make the silhouette,
    // the dents hide behind them): pixels covered on one side only.
    let background = frame.color[0];
    let covered = |x: u32, y: u32| frame.color[(y * 2 * PW + x) as usize] != background;
    let (mut only_bump, mut only_displaced) = (0, 0);
    for y in 0..PH {
        for x in 0..PW {
            only_bump += (covered(x, y) && !covered(x + PW, y)) as u32;
            only_displaced += (!covered(x, y) && covered(x + PW, y)) as u32;
        }
    }
    assert!(only_bump + only_displaced > 150, "{only_bump} / {only_displaced}");
    common::check_golden("texture_displacement", 2 * PW, PH, &frame.rgba());
}
