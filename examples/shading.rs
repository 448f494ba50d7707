//! Compare lecture 6's shading levels side by side: flat, Gouraud and Phong
//! shading of the same lit sphere, written as a PNG (headless).
//!
//! ```text
//! cargo run --example shading -- [--q 48] [--blinn] [--stacks 8] [--out target/shading.png]
//! ```
//!
//! `--q` is the specular exponent, `--blinn` switches to the Blinn-Phong
//! half vector, `--stacks` sets the sphere's tessellation (slices are 1.5
//! times as many): with few stacks Gouraud shading visibly misses the
//! highlight that Phong shading finds between the vertices.

use fixel::color::{RgbFx, Rgba8888};
use fixel::lighting::{Attenuation, Light, Lights, Material, Specular};
use fixel::math::{aspect_ratio, fx, Angle, Mat4, Vec2, Vec3};
use fixel::prelude::*;
use fixel::shaders::{LitObject, Shading};

fn sphere(stacks: usize) -> (Vec<MeshVertex>, Vec<u16>) {
    let slices = stacks * 3 / 2;
    let mut v = Vec::new();
    for i in 0..=stacks {
        for j in 0..=slices {
            let th = std::f32::consts::PI * i as f32 / stacks as f32;
            let ph = 2.0 * std::f32::consts::PI * j as f32 / slices as f32;
            let p = Vec3::from_f32(th.sin() * ph.cos(), th.cos(), th.sin() * ph.sin());
            v.push(MeshVertex::new(p, p, Vec2::ZERO));
        }
    }
    let w = slices + 1;
    let mut idx = Vec::new();
    for i in 0..stacks {
        for j in 0..slices {
            let (a, b, c, d) = (i * w + j, i * w + j + 1, (i + 1) * w + j, (i + 1) * w + j + 1);
            if i != 0 {
                idx.extend([a, b, c]);
            }
            if i + 1 != stacks {
                idx.extend([b, d, c]);
            }
        }
    }
    (v, idx.into_iter().map(|k| k as u16).collect())
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let mut q = 48u32;
    let mut specular = Specular::Phong;
    let mut stacks = 8usize;
    let mut out = String::from("target/shading.png");
    let mut args = std::env::args().skip(1);
    while let Some(a) = args.next() {
        match a.as_str() {
            "--q" => q = args.next().ok_or("--q needs a value")?.parse()?,
            "--blinn" => specular = Specular::BlinnPhong,
            "--stacks" => stacks = args.next().ok_or("--stacks needs a value")?.parse::<usize>()?.clamp(3, 64),
            "--out" => out = args.next().ok_or("--out needs a path")?,
            other => return Err(format!("unknown argument {other}").into()),
        }
    }

    let (panel, w, h) = (200u32, 600u32, 200u32);
    let mut color = vec![Rgba8888::opaque(0x20, 0x20, 0x20); (w * h) as usize];
    let mut depth = vec![u32::MAX; (w * h) as usize];
    let mut fb = Framebuffer::new(ColorBuffer::new(&mut color, w, h)?, DepthBuffer::new(&mut depth, w, h)?)?;

    let mut lights = Lights::<2>::new(specular);
    lights.push(Light::directional(Vec3::from_f32(-0.35, -0.45, -1.0), RgbFx::from_f32(0.9, 0.9, 0.9)))?;
    lights.push(Light::point(
        Vec3::from_f32(3.0, -2.0, 2.0),
        RgbFx::from_f32(4.0, 3.0, 2.0),
        Attenuation::InverseSquare,
    ))?;
    let material = Material::plastic(RgbFx::from_f32(0.2, 0.45, 0.9), q).with_specular(RgbFx::splat(fx(0.9)));
    let view = Mat4::try_look_at_rh(Vec3::from_f32(0.0, 0.0, 3.0), Vec3::ZERO, Vec3::Y).ok_or("view")?;
    let proj = Mat4::try_perspective_rh_gl(Angle::from_degrees(fx(45.0)), aspect_ratio(1, 1), fx(0.1), fx(100.0))?;
    let object = LitObject::try_new(Mat4::from_rotation_y(fx(0.25)), view, proj, &lights, material)?;
    let (mesh, idx) = sphere(stacks);
    let state = RasterState::new().with_cull(CullMode::Back).with_depth(DepthState::LESS_WRITE);

    for (k, shading) in [Shading::Flat, Shading::Gouraud, Shading::Phong].into_iter().enumerate() {
        let rect = PixelRect::new(k as i32 * panel as i32, 0, (k as i32 + 1) * panel as i32, h as i32)?;
        let stats = object.draw(&mut fb, shading, (&mesh, &idx), state, Some(rect))?;
        println!(
            "{shading:?}: {} triangles, {} vertex shader runs, {} fragments",
            stats.triangles_rasterized, stats.vertices_shaded, stats.fragments
        );
    }

    let bytes: Vec<u8> = color.iter().flat_map(|c| [c.r, c.g, c.b, c.a]).collect();
    if let Some(dir) = std::path::Path::new(&out).parent() {
        std::fs::create_dir_all(dir)?;
    }
    image::save_buffer(&out, &bytes, w, h, image::ExtendedColorType::Rgba8)?;
    println!("flat | Gouraud | Phong (q = {q}, {specular:?}, {stacks} stacks) written to {out}");
    Ok(())
}
