//! The ray tracer's test scenes, shared by its tests and the example: the
//! classic Whitted scene and small tessellated meshes (a UV sphere and a
//! torus, generated in f64 at the edge and converted to 16.16 once).
#![allow(dead_code)]

use fixel::lighting::Lights;
use fixel::math::Vec3;
use fixel::raytrace::*;
use fixel::target::PixelRect;

pub const W: u32 = 160;
pub const H: u32 = 120;

pub fn v(x: f32, y: f32, z: f32) -> Vec3 {
    Vec3::from_f32(x, y, z)
}

#[allow(unused_imports)] // each test crate uses part of the module
pub use fixel::raytrace::classic::{materials, SKY};

/// The classic scene's primitives.
pub fn whitted_primitives() -> [Primitive; 3] {
    fixel::raytrace::classic::primitives().unwrap()
}

/// Its camera at 160 x 120.
pub fn camera() -> Camera {
    fixel::raytrace::classic::camera(PixelRect::new(0, 0, W as i32, H as i32).unwrap()).unwrap()
}

/// Its light.
pub fn lights() -> Lights<2> {
    fixel::raytrace::classic::lights().unwrap()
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
