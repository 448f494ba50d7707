//! The radiosity tests' and example's scene: a Cornell-box-like room (white
//! floor, ceiling and back wall, a red left and a green right wall, a
//! square light under the ceiling, a white block), open towards `+z`.
#![allow(dead_code)]

use fixel::color::RgbFx;
use fixel::math::{fx, Vec3};
use fixel::radiosity::Surface;

pub fn v(x: f32, y: f32, z: f32) -> Vec3 {
    Vec3::from_f32(x, y, z)
}

fn quad(c: [Vec3; 4], n: u16, r: RgbFx, e: RgbFx) -> Surface {
    Surface { corners: c, nu: n, nv: n, reflectance: r, emission: e }
}

pub fn room() -> Vec<Surface> {
    let white = RgbFx::from_f32(0.75, 0.75, 0.75);
    let red = RgbFx::from_f32(0.75, 0.12, 0.1);
    let green = RgbFx::from_f32(0.12, 0.7, 0.15);
    let k = RgbFx::BLACK;
    let n = 6;
    let (a, b, y0, y1, z0, z1) = (0.3, 0.9, 0.0, 0.6, -1.4, -0.8);
    vec![
        quad([v(0.0, 0.0, 0.0), v(2.0, 0.0, 0.0), v(2.0, 0.0, -2.0), v(0.0, 0.0, -2.0)], n, white, k), // floor
        quad([v(0.0, 2.0, 0.0), v(0.0, 2.0, -2.0), v(2.0, 2.0, -2.0), v(2.0, 2.0, 0.0)], n, white, k), // ceiling
        quad([v(0.0, 0.0, -2.0), v(2.0, 0.0, -2.0), v(2.0, 2.0, -2.0), v(0.0, 2.0, -2.0)], n, white, k), // back
        quad([v(0.0, 0.0, 0.0), v(0.0, 0.0, -2.0), v(0.0, 2.0, -2.0), v(0.0, 2.0, 0.0)], n, red, k),   // left
        quad([v(2.0, 0.0, 0.0), v(2.0, 2.0, 0.0), v(2.0, 2.0, -2.0), v(2.0, 0.0, -2.0)], n, green, k), // right
        quad(
            [v(0.7, 1.98, -0.7), v(0.7, 1.98, -1.3), v(1.3, 1.98, -1.3), v(1.3, 1.98, -0.7)],
            2,
            RgbFx::BLACK,
            RgbFx::splat(fx(12.0)),
        ), // light
        quad([v(a, y1, z1), v(b, y1, z1), v(b, y1, z0), v(a, y1, z0)], 2, white, k),                   // block top
        quad([v(a, y0, z1), v(b, y0, z1), v(b, y1, z1), v(a, y1, z1)], 2, white, k),                   // front
        quad([v(b, y0, z0), v(a, y0, z0), v(a, y1, z0), v(b, y1, z0)], 2, white, k),                   // back
        quad([v(a, y0, z0), v(a, y0, z1), v(a, y1, z1), v(a, y1, z0)], 2, white, k),                   // left
        quad([v(b, y0, z1), v(b, y0, z0), v(b, y1, z0), v(b, y1, z1)], 2, white, k),                   // right
    ]
}
