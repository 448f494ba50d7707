//! Radiosity of a Cornell-like room by progressive shooting, with hemicube
//! form factors rendered by fixel's own rasterizer: writes the Gouraud-shaded
//! solution after 1, 10, 100 and 300 steps to `target/example-frames/` (or
//! the folder given) and prints the time per shooting step.
//!
//! `cargo run --release --example radiosity`

#[path = "../tests/radiosity_scenes/mod.rs"]
mod radiosity_scenes;

use fixel::color::{Rgb888, RgbColor, RgbFx};
use fixel::math::{aspect_ratio, fx, Angle, Mat4, Vec3};
use fixel::radiosity::*;
use fixel::target::{ColorBuffer, DepthBuffer, Framebuffer};
use radiosity_scenes::{room, v};
use std::time::Instant;

const W: u32 = 320;
const H: u32 = 240;

fn main() {
    let out = std::env::args().nth(1).map_or_else(|| "target/example-frames".into(), std::path::PathBuf::from);
    std::fs::create_dir_all(&out).expect("output folder");
    let surfaces = room();
    let n: usize = surfaces.iter().map(Surface::patch_count).sum();
    let mut patches = vec![Patch::new([Vec3::ZERO; 4], RgbFx::BLACK, RgbFx::BLACK); n];
    mesh_surfaces(&surfaces, &mut patches).expect("patches");
    let deltas = DeltaFormFactors::<32>::new();
    let (mut ids, mut depth) = (vec![0u32; 64 * 64], vec![0u32; 64 * 64]);
    let mut cube = Hemicube::new(&deltas, &mut ids, &mut depth, fx(1.0 / 256.0), fx(8.0)).expect("hemicube");
    let (mut b, mut unshot, mut row) = (vec![RgbFx::BLACK; n], vec![RgbFx::BLACK; n], vec![0u32; n]);
    let mut solver = Shooting::new(&patches, &mut b, &mut unshot, &mut row).expect("solver");
    let proj = Mat4::try_perspective_rh_gl(Angle::from_degrees(fx(52.0)), aspect_ratio(W, H), fx(0.1), fx(20.0))
        .expect("projection");
    let view = Mat4::try_look_at_rh(v(1.0, 1.0, 2.1), v(1.0, 0.95, -1.0), Vec3::Y).expect("view");
    let t = Instant::now();
    solver
        .run(&patches, &mut cube, 300, |step, b| {
            if [1, 10, 100, 300].contains(&step) {
                let mut color = vec![Rgb888::BLACK; (W * H) as usize];
                let mut z = vec![u16::MAX; (W * H) as usize];
                let mut fb = Framebuffer::new(
                    ColorBuffer::new(&mut color, W, H).expect("color"),
                    DepthBuffer::new(&mut z, W, H).expect("depth"),
                )
                .expect("framebuffer");
                draw_radiosity(&mut fb, &(proj * view), &surfaces, b, fx(2.5)).expect("draw");
                let rgba: Vec<u8> = color.iter().flat_map(|p| [p.r(), p.g(), p.b(), 255]).collect();
                let path = out.join(format!("radiosity-{step}.png"));
                image::save_buffer(&path, &rgba, W, H, image::ExtendedColorType::Rgba8).expect("png");
            }
        })
        .expect("solve");
    let s = t.elapsed().as_secs_f64();
    println!(
        "{n} patches, {} shooting steps in {:.2} s ({:.2} ms per step: one 64 x 64 hemicube, 5 faces x {} patches)",
        solver.steps(),
        s,
        s * 1e3 / solver.steps() as f64,
        n - 1
    );
    println!("images in {}", out.display());
}
