//! The ray tracer's test scenes, shared by its tests and the example: the
//! classic Whitted scene and small tessellated meshes (a UV sphere and a
//! torus, generated in f64 at the edge and converted to 16.16 once).
#![allow(dead_code)]

use fixel::color::RgbFx;
use fixel::lighting::{Attenuation, Light, Lights, Material, Specular};
use fixel::math::{aspect_ratio, fx, Angle, Mat4, Vec3};
use fixel::raytrace::*;
use fixel::target::PixelRect;

pub const W: u32 = 160;
pub const H: u32 = 120;

pub fn v(x: f32, y: f32, z: f32) -> Vec3 {
    Vec3::from_f32(x, y, z)
}

/// Materials: 0 checkered floor, 1 mirror, 2 glass, 3 glossy metal, 4 matte blue.
pub fn materials() -> [TraceMaterial; 5] {
    let floor = TraceMaterial::opaque(Material::matte(RgbFx::from_f32(0.9, 0.15, 0.1)))
        .with_pattern(Pattern::Checker { size: fx(1.0), other: RgbFx::from_f32(0.95, 0.85, 0.2) });
    let dark = Material::plastic(RgbFx::from_f32(0.05, 0.05, 0.05), 64).with_ambient(RgbFx::BLACK);
    let mirror = TraceMaterial::mirror(dark, RgbFx::from_f32(0.85, 0.85, 0.85));
    let glass = TraceMaterial::glass(Material::plastic(RgbFx::BLACK, 128).with_ambient(RgbFx::BLACK), fx(1.5));
    let metal = TraceMaterial::mirror(Material::plastic(RgbFx::from_f32(0.2, 0.2, 0.25), 32), RgbFx::splat(fx(0.7)))
        .with_gloss(fx(0.12));
    let blue = TraceMaterial::opaque(Material::plastic(RgbFx::from_f32(0.2, 0.35, 0.9), 32));
    [floor, mirror, glass, metal, blue]
}

pub fn whitted_primitives() -> [Primitive; 3] {
    [
        Primitive::new(Shape::Plane(Plane::new(Vec3::ZERO, Vec3::Y).unwrap()), 0),
        Primitive::new(Shape::Sphere(Sphere::new(v(-0.9, 1.0, -1.2), fx(1.0)).unwrap()), 1),
        Primitive::new(Shape::Sphere(Sphere::new(v(0.9, 0.8, 0.6), fx(0.8)).unwrap()), 2),
    ]
}

pub fn camera() -> Camera {
    let proj =
        Mat4::try_perspective_rh_gl(Angle::from_degrees(fx(50.0)), aspect_ratio(W, H), fx(0.1), fx(100.0)).unwrap();
    let view = Mat4::try_look_at_rh(v(0.0, 1.8, 5.5), v(0.0, 0.8, 0.0), Vec3::Y).unwrap();
    Camera::new(&(proj * view), PixelRect::new(0, 0, W as i32, H as i32).unwrap()).unwrap()
}

pub fn lights() -> Lights<2> {
    let mut l = Lights::new(Specular::Phong);
    l.push(Light::point(v(4.0, 6.0, 4.0), RgbFx::splat(fx(0.9)), Attenuation::None)).unwrap();
    l
}

pub const SKY: RgbFx = RgbFx::new(fx_c(0.35), fx_c(0.55), fx_c(0.85));

pub const fn fx_c(v: f32) -> fixel::math::Fx {
    fixel::math::Fx::from_bits((v * 65536.0) as i32)
}

/// A UV sphere of `stacks x slices` quads: positions, unit normals, triangles.
pub fn uv_sphere(centre: [f64; 3], r: f64, stacks: usize, slices: usize) -> (Vec<Vec3>, Vec<Vec3>, Vec<[u16; 3]>) {
    let (mut p, mut n, mut t) = (Vec::new(), Vec::new(), Vec::new());
    for i in 0..=stacks {
        let th = std::f64::consts::PI * i as f64 / stacks as f64;
        for j in 0..=slices {
            let ph = 2.0 * std::f64::consts::PI * j as f64 / slices as f64;
            let d = [th.sin() * ph.cos(), th.cos(), th.sin() * ph.sin()];
            p.push(Vec3::from_f32(
                (centre[0] + r * d[0]) as f32,
                (centre[1] + r * d[1]) as f32,
                (centre[2] + r * d[2]) as f32,
            ));
            n.push(Vec3::from_f32(d[0] as f32, d[1] as f32, d[2] as f32));
        }
    }
    let w = slices + 1;
    for i in 0..stacks {
        for j in 0..slices {
            let (a, b, c, d) = (i * w + j, i * w + j + 1, (i + 1) * w + j, (i + 1) * w + j + 1);
            if i != 0 {
                t.push([a as u16, b as u16, c as u16]);
            }
            if i != stacks - 1 {
                t.push([b as u16, d as u16, c as u16]);
            }
        }
    }
    (p, n, t)
}

/// A torus around the y axis (major radius `big`, minor `small`) of
/// `rings x sides` quads, two triangles each.
pub fn torus(
    centre: [f64; 3],
    big: f64,
    small: f64,
    rings: usize,
    sides: usize,
) -> (Vec<Vec3>, Vec<Vec3>, Vec<[u16; 3]>) {
    let (mut p, mut n, mut t) = (Vec::new(), Vec::new(), Vec::new());
    for i in 0..rings {
        let u = 2.0 * std::f64::consts::PI * i as f64 / rings as f64;
        for j in 0..sides {
            let v = 2.0 * std::f64::consts::PI * j as f64 / sides as f64;
            let d = [v.cos() * u.cos(), v.sin(), v.cos() * u.sin()];
            let c = [big * u.cos(), 0.0, big * u.sin()];
            p.push(Vec3::from_f32(
                (centre[0] + c[0] + small * d[0]) as f32,
                (centre[1] + c[1] + small * d[1]) as f32,
                (centre[2] + c[2] + small * d[2]) as f32,
            ));
            n.push(Vec3::from_f32(d[0] as f32, d[1] as f32, d[2] as f32));
        }
    }
    for i in 0..rings {
        for j in 0..sides {
            let at = |a: usize, b: usize| ((a % rings) * sides + b % sides) as u16;
            t.push([at(i, j), at(i, j + 1), at(i + 1, j)]);
            t.push([at(i, j + 1), at(i + 1, j + 1), at(i + 1, j)]);
        }
    }
    (p, n, t)
}
