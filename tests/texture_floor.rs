//! A checkerboard floor receding to the horizon (lecture 9, "alias effects
//! ... also occur in texture mapping"): no mipmaps (aliasing), nearest mip
//! level, trilinear; per-pixel level of detail (the default) and the
//! per-triangle approximation.

mod common;
mod texture_scenes;

use fixel::prelude::*;
use fixel::shaders::{TextureShader, TexturedMesh};
use fixel::texture::lod::LodMode;
use fixel::texture::mipmap::{build_levels, levels_len};
use fixel::texture::{MipChain, Sampler, Texture};
use texture_scenes::{checker, floor, look_at, perspective, Frame};

const W: u32 = 320;
const H: u32 = 240;

fn render(sampler: Sampler, lod: LodMode) -> (Frame, DrawStats) {
    let texels = checker(64, 8, Rgba8888::opaque(240, 240, 240), Rgba8888::opaque(30, 30, 30));
    let base = Texture::from_colors(&texels, 64, 64).unwrap();
    let mut levels = vec![Rgba8888::TRANSPARENT; levels_len(64, 64)];
    build_levels(&base, &mut levels).unwrap();
    let chain = MipChain::new(base, &levels).unwrap();
    let (vertices, indices) = floor(16, 60.0, 2.0, -200.0, 0.25);
    let mvp = perspective(60.0, W, H, 0.1, 400.0) * look_at([0.0, 1.0, 2.0], [0.0, 0.8, -10.0]);
    let mut frame = Frame::new(W, H, Rgba8888::opaque(110, 160, 220));
    let p = Pipeline::new(TexturedMesh::new(mvp), TextureShader::new(chain, sampler).with_lod(lod))
        .with_state(RasterState::new().with_cull(CullMode::Back));
    let mut cache = VertexCache::<2, 32>::new();
    let stats =
        p.draw_indexed_cached(&mut frame.fb(), &vertices, &indices, Topology::TriangleList, &mut cache).unwrap();
    (frame, stats)
}

#[test]
fn floor_without_mipmaps_aliases() {
    let (f, stats) = render(Sampler::BILINEAR, LodMode::PerPixel);
    assert!(stats.fragments > 30_000);
    common::check_golden("texture_floor_no_mip", W, H, &f.rgba());
}

#[test]
fn floor_nearest_mip() {
    let (f, _) = render(Sampler::NEAREST_MIP, LodMode::PerPixel);
    common::check_golden("texture_floor_nearest_mip", W, H, &f.rgba());
}

#[test]
fn floor_trilinear() {
    let (f, _) = render(Sampler::TRILINEAR, LodMode::PerPixel);
    common::check_golden("texture_floor_trilinear", W, H, &f.rgba());
}

/// The per-triangle level of detail: one footprint per triangle, so bands
/// of the floor that span a large change of depth are blurred or aliased
/// in steps (the grid has 16 x 16 quads).
#[test]
fn floor_trilinear_per_triangle_lod() {
    let (f, _) = render(Sampler::TRILINEAR, LodMode::PerTriangle);
    common::check_golden("texture_floor_trilinear_per_triangle", W, H, &f.rgba());
    let (exact, _) = render(Sampler::TRILINEAR, LodMode::PerPixel);
    let differing = f.color.iter().zip(&exact.color).filter(|(a, b)| a != b).count();
    let total: u32 = f.color.iter().zip(&exact.color).map(|(a, b)| (a.r as i32 - b.r as i32).unsigned_abs()).sum();
    eprintln!(
        "per-triangle vs per-pixel LOD: {differing} of {} pixels differ, mean |diff| {:.2} over them",
        W * H,
        total as f64 / differing.max(1) as f64
    );
    assert!(differing > 1000, "the approximation should be visible on this floor");
}
