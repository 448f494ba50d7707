//! Writes the standard benchmark scenes as raw frames, rendered on the host
//! in one full framebuffer: the reference the Cortex-M firmware's banded
//! frames are compared with, byte for byte (examples/firmware/run.sh).
//!
//! ```text
//! cargo run --example bench_frames -- OUT_DIR [WIDTH HEIGHT]
//! ```
//!
//! Writes `OUT_DIR/<scene>.bin` for every scene of
//! `fixel::scenes::bench` (`BenchScene` and `TexturedScene`, the checker in
//! fixel's plain `Rgba8888` texel format): `WIDTH x HEIGHT` (default 160 x 120) Rgb565
//! pixels, row 0 first, two bytes each, little-endian; and prints each
//! scene's fragment count.

use embedded_graphics::prelude::IntoStorage;
use fixel::prelude::*;
use fixel::scenes::bench::{self, BenchScene, TexturedScene};
use fixel::scenes::checker;
use fixel::texture::{MipChain, Texture};
use std::process::ExitCode;

/// One scene of either kind.
#[derive(Clone, Copy)]
enum Scene {
    Plain(BenchScene),
    Textured(TexturedScene),
}

impl Scene {
    fn name(self) -> &'static str {
        match self {
            Self::Plain(s) => s.name(),
            Self::Textured(s) => s.name(),
        }
    }
}

fn render(scene: Scene, w: u32, h: u32, texels: &[Rgba8888]) -> Result<(Vec<Rgb565>, u32), Error> {
    let mut color = vec![Rgb565::from_color(bench::CLEAR); (w * h) as usize];
    let mut depth = vec![u16::MAX; (w * h) as usize];
    let mut fb = Framebuffer::new(ColorBuffer::new(&mut color, w, h)?, DepthBuffer::new(&mut depth, w, h)?)?;
    let stats = match scene {
        Scene::Plain(BenchScene::Fill) => bench::draw_fill::<Rgb565, _>(&mut fb)?,
        Scene::Plain(BenchScene::GouraudMesh) => {
            bench::draw_gouraud_mesh::<Rgb565, _, 40>(&mut fb, w, h, &mut VertexCache::new())?
        }
        Scene::Plain(BenchScene::ManySmall) => bench::draw_many_small::<Rgb565, _>(&mut fb, w, h)?,
        Scene::Textured(t) => {
            let texture = MipChain::single(Texture::from_colors(texels, checker::SIZE, checker::SIZE)?);
            let shader = checker::sphere_shader(texture, t.sampler());
            bench::draw_textured_sphere::<_, _, 64>(&mut fb, w, h, shader, &mut VertexCache::new())?
        }
    };
    Ok((color, stats.fragments))
}

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let Some(dir) = args.first() else {
        eprintln!("usage: bench_frames OUT_DIR [WIDTH HEIGHT]");
        return ExitCode::from(2);
    };
    let size = |i: usize, default: u32| args.get(i).and_then(|s| s.parse().ok()).unwrap_or(default);
    let (w, h) = (size(1, 160), size(2, 120));
    if let Err(e) = std::fs::create_dir_all(dir) {
        eprintln!("bench_frames: cannot create {dir}: {e}");
        return ExitCode::FAILURE;
    }
    let mut texels = vec![Rgba8888::TRANSPARENT; (checker::SIZE * checker::SIZE) as usize];
    if let Err(e) = checker::fill(&mut texels) {
        eprintln!("bench_frames: checker: {e}");
        return ExitCode::FAILURE;
    }
    let scenes = BenchScene::ALL.map(Scene::Plain).into_iter().chain(TexturedScene::ALL.map(Scene::Textured));
    for scene in scenes {
        let (pixels, fragments) = match render(scene, w, h, &texels) {
            Ok(r) => r,
            Err(e) => {
                eprintln!("bench_frames: {}: {e}", scene.name());
                return ExitCode::FAILURE;
            }
        };
        let bytes: Vec<u8> = pixels.iter().flat_map(|p| p.into_storage().to_le_bytes()).collect();
        let path = format!("{dir}/{}.bin", scene.name());
        if let Err(e) = std::fs::write(&path, bytes) {
            eprintln!("bench_frames: cannot write {path}: {e}");
            return ExitCode::FAILURE;
        }
        println!("{} {w}x{h} fragments={fragments} -> {path}", scene.name());
    }
    ExitCode::SUCCESS
}
