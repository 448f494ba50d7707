//! Throughput of the textured benchmark scenes (bench-scene notes):
//! gouraud-mesh for reference, textured-nearest and textured-bilinear, each
//! with per-pixel perspective division and with the span-subdivided mode.
//!
//! `cargo run --release --example texture_bench [frames] [runs]`: the
//! median of `runs` runs of `frames` frames each, milliseconds per frame
//! (clear + draw; the clear is also timed alone) and Mpix/s = fragments /
//! time.
//!
//! Then the checkerboard floor of the texture goldens without mipmaps, with
//! the nearest mip level, and trilinear with per-pixel and per-triangle
//! level of detail; without mipmaps and trilinear per triangle also
//! subdivided (its long spans are where that mode pays).
//!
//! `... texture_bench once SCENE [frames]` draws one 320x240 scene
//! (`gouraud`, `nearest`, `bilinear`; `floor-nomip`, `floor-nearest-mip`,
//! `floor-trilinear`, `floor-trilinear-triangle`; any with `-sub16` for
//! the subdivided mode) `frames` times and nothing else, for
//! instruction counts under `valgrind --tool=callgrind` on a loaded
//! machine where wall-clock time is noise.

use fixel::math::{Angle, Mat4, Vec2, Vec3};
use fixel::prelude::*;
use fixel::scenes::{checker, sphere};
use fixel::shaders::{TextureShader, TexturedMesh};
use fixel::texture::lod::LodMode;
use fixel::texture::{mipmap, MipChain, Sampler, Texture, Typed};
use std::hint::black_box;
use std::time::Instant;

struct Target {
    w: u32,
    h: u32,
    color: Vec<Rgba8888>,
    depth: Vec<u32>,
}

impl Target {
    fn new(w: u32, h: u32) -> Self {
        Self { w, h, color: vec![Rgba8888::TRANSPARENT; (w * h) as usize], depth: vec![u32::MAX; (w * h) as usize] }
    }

    fn framebuffer(&mut self) -> Framebuffer<'_, Rgba8888, u32> {
        Framebuffer::new(
            ColorBuffer::new(&mut self.color, self.w, self.h).unwrap(),
            DepthBuffer::new(&mut self.depth, self.w, self.h).unwrap(),
        )
        .unwrap()
    }
}

/// Median milliseconds per frame of `draw` over `runs` runs of `frames`.
fn time(frames: u32, runs: usize, mut draw: impl FnMut() -> u32) -> (f64, u32) {
    let mut fragments = draw(); // warm-up
    let mut per_frame: Vec<f64> = (0..runs)
        .map(|_| {
            let t = Instant::now();
            for _ in 0..frames {
                fragments = black_box(draw());
            }
            t.elapsed().as_secs_f64() * 1e3 / frames as f64
        })
        .collect();
    per_frame.sort_by(f64::total_cmp);
    (per_frame[runs / 2], fragments)
}

/// The benchmark sphere with `LitSphere`'s six varyings (Gouraud colour).
fn sphere_draw<'t, FS: FragmentShader<6, Color = Rgba8888> + 't>(
    t: &'t mut Target,
    shader: FS,
    mode: Interpolation,
) -> impl FnMut() -> u32 + 't {
    sphere_draw_with(t, sphere::LitSphere::new, shader, mode)
}

/// The benchmark sphere with `TexturedSphere`'s three varyings (`u, v, I`).
fn textured_draw<'t, FS: FragmentShader<3, Color = Rgba8888> + 't>(
    t: &'t mut Target,
    shader: FS,
    mode: Interpolation,
) -> impl FnMut() -> u32 + 't {
    sphere_draw_with(t, sphere::TexturedSphere::new, shader, mode)
}

fn sphere_draw_with<'t, VS, FS, const N: usize>(
    t: &'t mut Target,
    vertex: fn(u32, u32) -> VS,
    shader: FS,
    mode: Interpolation,
) -> impl FnMut() -> u32 + 't
where
    VS: VertexShader<N, Input = fixel::geometry::MeshVertex> + 't,
    FS: FragmentShader<N, Color = Rgba8888> + 't,
{
    let state =
        RasterState::new().with_cull(CullMode::Back).with_depth(DepthState::LESS_EQUAL_WRITE).with_interpolation(mode);
    let p = Pipeline::new(vertex(t.w, t.h), shader).with_state(state);
    move || {
        let mut fb = t.framebuffer();
        fb.clear(Rgba8888::opaque(0x20, 0x20, 0x20));
        let mut cache = VertexCache::<N, 64>::new();
        p.draw_indexed_cached(&mut fb, &sphere::VERTICES, sphere::index_list(), Topology::TriangleList, &mut cache)
            .map_or(0, |s| s.fragments)
    }
}

/// The floor of the texture goldens: 16 x 16 quads over x in -60..60,
/// z in 2..-200, uv = (x, z) / 4, seen from (0, 1, 2) towards (0, 0.8, -10).
fn floor_draw<'t>(
    t: &'t mut Target,
    chain: MipChain<'t, Typed<Rgba8888>>,
    sampler: Sampler,
    lod: LodMode,
    mode: Interpolation,
) -> impl FnMut() -> u32 + 't {
    let n = 16;
    let mut vertices = Vec::new();
    for i in 0..=n {
        let z = -200.0 + 202.0 * i as f32 / n as f32;
        for j in 0..=n {
            let x = -60.0 + 120.0 * j as f32 / n as f32;
            vertices.push(MeshVertex::new(Vec3::from_f32(x, 0.0, z), Vec3::Y, Vec2::from_f32(x / 4.0, z / 4.0)));
        }
    }
    let mut indices = Vec::new();
    for i in 0..n {
        for j in 0..n {
            let (a, b, c, d) = (i * (n + 1) + j, i * (n + 1) + j + 1, (i + 1) * (n + 1) + j, (i + 1) * (n + 1) + j + 1);
            indices.extend([a, c, b, b, c, d].map(|k| k as u16));
        }
    }
    let projection = Mat4::try_perspective_rh_gl(
        Angle::from_degrees(fx(60.0)),
        fixel::math::aspect_ratio(t.w, t.h),
        fx(0.1),
        fx(400.0),
    )
    .unwrap();
    let view = Mat4::try_look_at_rh(Vec3::from_f32(0.0, 1.0, 2.0), Vec3::from_f32(0.0, 0.8, -10.0), Vec3::Y).unwrap();
    let p = Pipeline::new(TexturedMesh::new(projection * view), TextureShader::new(chain, sampler).with_lod(lod))
        .with_state(
            RasterState::new()
                .with_cull(CullMode::Back)
                .with_depth(DepthState::LESS_EQUAL_WRITE)
                .with_interpolation(mode),
        );
    move || {
        let mut fb = t.framebuffer();
        fb.clear(Rgba8888::opaque(110, 160, 220));
        let mut cache = VertexCache::<2, 32>::new();
        p.draw_indexed_cached(&mut fb, &vertices, &indices, Topology::TriangleList, &mut cache)
            .map_or(0, |s| s.fragments)
    }
}

/// The floor's 64 x 64 checker (8-texel squares) with its mip levels.
fn floor_texture() -> (Vec<Rgba8888>, Vec<Rgba8888>) {
    let base: Vec<Rgba8888> = (0..64 * 64u32)
        .map(|k| {
            if ((k % 64 / 8) ^ (k / 64 / 8)) & 1 == 0 {
                Rgba8888::opaque(240, 240, 240)
            } else {
                Rgba8888::opaque(30, 30, 30)
            }
        })
        .collect();
    let mut levels = vec![Rgba8888::TRANSPARENT; mipmap::levels_len(64, 64)];
    mipmap::build_levels(&Texture::from_colors(&base, 64, 64).unwrap(), &mut levels).unwrap();
    (base, levels)
}

fn once(scene: &str, frames: u32, texture: &MipChain<'_, Typed<Rgba8888>>) {
    let mut t = Target::new(320, 240);
    let mode =
        if scene.ends_with("-sub16") { Interpolation::Subdivided { every: 16 } } else { Interpolation::Perspective };
    let mut n = 0;
    match scene.trim_end_matches("-sub16") {
        "gouraud" => {
            let mut d = sphere_draw(&mut t, VertexColor::<Rgba8888>::new(), mode);
            (0..frames).for_each(|_| n = d());
        }
        "nearest" => {
            let mut d = textured_draw(&mut t, checker::sphere_shader(texture.clone(), Sampler::NEAREST), mode);
            (0..frames).for_each(|_| n = d());
        }
        "bilinear" => {
            let mut d = textured_draw(&mut t, checker::sphere_shader(texture.clone(), Sampler::BILINEAR), mode);
            (0..frames).for_each(|_| n = d());
        }
        floor if floor.starts_with("floor-") => {
            let (base, levels) = floor_texture();
            let chain = MipChain::new(Texture::from_colors(&base, 64, 64).unwrap(), &levels).unwrap();
            let (sampler, lod) = match floor {
                "floor-nomip" => (Sampler::BILINEAR, LodMode::PerPixel),
                "floor-nearest-mip" => (Sampler::NEAREST_MIP, LodMode::PerPixel),
                "floor-trilinear-triangle" => (Sampler::TRILINEAR, LodMode::PerTriangle),
                _ => (Sampler::TRILINEAR, LodMode::PerPixel),
            };
            let mut d = floor_draw(&mut t, chain, sampler, lod, mode);
            (0..frames).for_each(|_| n = d());
        }
        other => eprintln!("unknown scene {other}"),
    }
    println!("{scene}: {frames} frames, {n} fragments each");
}

fn main() {
    let all: Vec<String> = std::env::args().skip(1).collect();
    let args: Vec<u32> = all.iter().filter_map(|a| a.parse().ok()).collect();
    let frames = args.first().copied().unwrap_or(200);
    let runs = args.get(1).copied().unwrap_or(9) as usize;
    let mut texels = vec![Rgba8888::TRANSPARENT; (checker::SIZE * checker::SIZE) as usize];
    checker::fill(&mut texels).unwrap();
    let texture = MipChain::single(Texture::from_colors(&texels, checker::SIZE, checker::SIZE).unwrap());
    if all.first().map(String::as_str) == Some("once") {
        let scene = all.get(1).map_or("nearest", String::as_str);
        once(scene, all.get(2).and_then(|f| f.parse().ok()).unwrap_or(20), &texture);
        return;
    }

    println!("{frames} frames x {runs} runs, median; draw includes the clear (timed alone below)");
    println!("{:<20} {:<22} {:>9} {:>10} {:>8}", "scene", "interpolation", "size", "ms/frame", "Mpix/s");
    for (w, h) in [(320, 240), (640, 480)] {
        let mut t = Target::new(w, h);
        let (clear, _) = time(frames, runs, || {
            t.framebuffer().clear(Rgba8888::opaque(0x20, 0x20, 0x20));
            0
        });
        println!("{:<20} {:<22} {:>9} {:>10.4}", "clear", "-", format!("{w}x{h}"), clear);
        for mode in [Interpolation::Perspective, Interpolation::Subdivided { every: 16 }] {
            let name = format!("{mode:?}").replace(" every:", "").replace(['{', '}', ' '], "");
            let row = |scene: &str, (ms, n): (f64, u32)| {
                println!(
                    "{scene:<20} {name:<22} {:>9} {ms:>10.4} {:>8.1}  ({n} fragments)",
                    format!("{w}x{h}"),
                    n as f64 / ms / 1e3
                )
            };
            row("gouraud-mesh", time(frames, runs, sphere_draw(&mut t, VertexColor::<Rgba8888>::new(), mode)));
            let nearest = checker::sphere_shader(texture.clone(), Sampler::NEAREST);
            row("textured-nearest", time(frames, runs, textured_draw(&mut t, nearest, mode)));
            let bilinear = checker::sphere_shader(texture.clone(), Sampler::BILINEAR);
            row("textured-bilinear", time(frames, runs, textured_draw(&mut t, bilinear, mode)));
        }
    }

    println!("\nfloor (320x240, 16x16 quads to the horizon, 64x64 checker, perspective-correct or subdivided)");
    let (base, levels) = floor_texture();
    let chain = MipChain::new(Texture::from_colors(&base, 64, 64).unwrap(), &levels).unwrap();
    let mut t = Target::new(320, 240);
    let sub16 = Interpolation::Subdivided { every: 16 };
    for (name, sampler, lod, mode) in [
        ("bilinear, no mips", Sampler::BILINEAR, LodMode::PerPixel, Interpolation::Perspective),
        ("bilinear, no mips, subdivided 16", Sampler::BILINEAR, LodMode::PerPixel, sub16),
        ("nearest mip, LOD per pixel", Sampler::NEAREST_MIP, LodMode::PerPixel, Interpolation::Perspective),
        ("trilinear, LOD per pixel", Sampler::TRILINEAR, LodMode::PerPixel, Interpolation::Perspective),
        ("trilinear, LOD per triangle", Sampler::TRILINEAR, LodMode::PerTriangle, Interpolation::Perspective),
        ("trilinear per triangle, sub. 16", Sampler::TRILINEAR, LodMode::PerTriangle, sub16),
    ] {
        let (ms, n) = time(frames, runs, floor_draw(&mut t, chain.clone(), sampler, lod, mode));
        println!("{name:<32} {ms:>10.4} ms {:>8.1} Mpix/s  ({n} fragments)", n as f64 / ms / 1e3);
    }
}
