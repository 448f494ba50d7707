//! The textured benchmark sphere of the bench-scene notes
//! (textured-nearest, textured-bilinear): golden images and exact fragment
//! counts (the same as gouraud-mesh: see tests/bench_scenes.rs for 102,915).

mod common;
mod texture_scenes;

use fixel::prelude::*;
use fixel::scenes::{checker, sphere};
use fixel::texture::{MipChain, Sampler, Texture};

fn checker_texels() -> Vec<Rgba8888> {
    let mut t = vec![Rgba8888::TRANSPARENT; (checker::SIZE * checker::SIZE) as usize];
    checker::fill(&mut t).unwrap();
    t
}

fn draw(w: u32, h: u32, sampler: Sampler, mode: Interpolation) -> (Vec<Rgba8888>, DrawStats) {
    let texels = checker_texels();
    let texture = MipChain::single(Texture::from_colors(&texels, checker::SIZE, checker::SIZE).unwrap());
    let (frame, stats) = texture_scenes::textured_sphere(w, h, mode, checker::sphere_shader(texture, sampler));
    (frame.color, stats)
}

#[test]
fn textured_nearest_golden_and_count() {
    let (img, stats) = draw(320, 240, Sampler::NEAREST, Interpolation::Perspective);
    assert_eq!((stats.primitives, stats.fragments), (1984, 25_709));
    common::check_golden("texture_sphere_nearest", 320, 240, &common::to_rgba(&img));
    assert_eq!(draw(640, 480, Sampler::NEAREST, Interpolation::Perspective).1.fragments, 102_915);
}

#[test]
fn textured_bilinear_golden_and_count() {
    let (img, stats) = draw(320, 240, Sampler::BILINEAR, Interpolation::Perspective);
    assert_eq!(stats.fragments, 25_709);
    common::check_golden("texture_sphere_bilinear", 320, 240, &common::to_rgba(&img));
    assert_eq!(draw(640, 480, Sampler::BILINEAR, Interpolation::Perspective).1.fragments, 102_915);
}

/// A texel of the nearest sphere checked against the notes' formula
/// directly: `(floor(u * 256) & 255, floor(v * 256) & 255)` times `I`.
#[test]
fn nearest_texel_follows_the_notes_formula() {
    struct Probe(
        std::cell::RefCell<Vec<(Rgba8888, [Fx; 3])>>,
        fixel::shaders::TextureShader<'static, fixel::texture::Typed<Rgba8888>>,
    );
    impl FragmentShader<3> for Probe {
        type Color = Rgba8888;
        fn shade(&self, f: &Fragment<'_, 3>) -> Option<Rgba8888> {
            let c = self.1.shade(f)?;
            self.0.borrow_mut().push((c, f.varyings));
            Some(c)
        }
    }
    let texels: &'static [Rgba8888] = checker_texels().leak();
    let shader = checker::sphere_shader(
        MipChain::single(Texture::from_colors(texels, checker::SIZE, checker::SIZE).unwrap()),
        Sampler::NEAREST,
    );
    let (w, h) = (160, 120);
    let mut color = vec![Rgba8888::TRANSPARENT; w * h];
    let mut fb = Framebuffer::color_only(ColorBuffer::new(&mut color, w as u32, h as u32).unwrap());
    let p = Pipeline::new(sphere::TexturedSphere::new(w as u32, h as u32), Probe(Default::default(), shader))
        .with_state(RasterState::new().with_cull(CullMode::Back));
    p.draw_indexed(&mut fb, &sphere::VERTICES, sphere::index_list(), Topology::TriangleList).unwrap();
    let seen = p.fragment.0.into_inner();
    assert!(seen.len() > 5000);
    for (c, v) in seen {
        let tx = ((v[0].to_bits() as i64 * 256) >> 16) as u32 & 255;
        let ty = ((v[1].to_bits() as i64 * 256) >> 16) as u32 & 255;
        let t = checker::texel(tx, ty);
        let i = fixel::color::unorm8(v[2]) as u32;
        let m = |x: u8| ((x as u32 * i) as f64 / 255.0).round() as u8;
        assert_eq!(c, Rgba8888::new(m(t.r), m(t.g), m(t.b), 255));
    }
}
