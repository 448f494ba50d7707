//! A textured cube close to the camera (lecture 8, "what goes wrong when we
//! linearly interpolate texture coordinates?"): perspective-correct,
//! affine (`Interpolation::Linear`: the checker bends along each face's
//! diagonal, where its two triangles meet) and span-subdivided.

mod common;
mod texture_scenes;

use fixel::math::{Angle, Mat4};
use fixel::prelude::*;
use fixel::shaders::{TextureShader, TexturedMesh};
use fixel::texture::{MipChain, Sampler, Texture};
use texture_scenes::{checker, cube, look_at, perspective, Frame};

const W: u32 = 240;
const H: u32 = 180;

fn render(mode: Interpolation) -> Frame {
    let texels = checker(64, 8, Rgba8888::opaque(250, 200, 60), Rgba8888::opaque(40, 60, 140));
    let chain = MipChain::single(Texture::from_colors(&texels, 64, 64).unwrap());
    let (vertices, indices) = cube();
    let model =
        Mat4::from_rotation_y(Angle::from_degrees(fx(35.0))) * Mat4::from_rotation_x(Angle::from_degrees(fx(20.0)));
    let mvp = perspective(75.0, W, H, 0.1, 20.0) * look_at([0.0, 0.6, 2.6], [0.0, 0.0, 0.0]) * model;
    let mut frame = Frame::new(W, H, Rgba8888::opaque(24, 24, 28));
    let state = RasterState::new().with_cull(CullMode::Back).with_interpolation(mode);
    let p = Pipeline::new(TexturedMesh::new(mvp), TextureShader::new(chain, Sampler::NEAREST)).with_state(state);
    let stats = p.draw_indexed(&mut frame.fb(), &vertices, &indices, Topology::TriangleList).unwrap();
    assert_eq!(stats.primitives, 12);
    frame
}

#[test]
fn cube_perspective_correct() {
    common::check_golden("texture_cube_perspective", W, H, &render(Interpolation::Perspective).rgba());
}

#[test]
fn cube_affine_shows_the_diagonal_distortion() {
    let affine = render(Interpolation::Linear);
    common::check_golden("texture_cube_affine", W, H, &affine.rgba());
    let exact = render(Interpolation::Perspective);
    let differing = affine.color.iter().zip(&exact.color).filter(|(a, b)| a != b).count();
    assert!(differing > 2000, "affine mapping should visibly differ: {differing} pixels");
}

/// Exact every 16 pixels, affine between: within the documented bound;
/// this close, in strong perspective, it still moves some checker edges by
/// a pixel, but far fewer than the affine mapping does.
#[test]
fn cube_span_subdivided() {
    let sub = render(Interpolation::Subdivided { every: 16 });
    common::check_golden("texture_cube_subdivided16", W, H, &sub.rgba());
    let exact = render(Interpolation::Perspective);
    let affine = render(Interpolation::Linear);
    let diff = |f: &Frame| f.color.iter().zip(&exact.color).filter(|(a, b)| a != b).count();
    let (d_sub, d_affine) = (diff(&sub), diff(&affine));
    eprintln!("pixels differing from perspective-correct: subdivided(16) {d_sub}, affine {d_affine}");
    assert!(d_sub * 4 < d_affine, "{d_sub} vs {d_affine}");
}
