//! Mip chains have the exact averages of their base; the level of detail
//! of a known scale is its log2; levels are chosen and blended as
//! documented.

use fixel::prelude::*;
use fixel::texture::lod::{fragment_lod, LodMode};
use fixel::texture::mipmap::{build_levels, level_count, levels_len};
use fixel::texture::{MipChain, Rgb565Le, Sampler, Texture};

/// A 4 x 4 image whose 2 x 2 blocks and whole average are worked by hand.
/// Red is chosen so every block average ends in .5: rounding the blocks and
/// then averaging them would be wrong by one.
#[rustfmt::skip]
const IMAGE: [[u8; 4]; 16] = [
    [0, 0, 77, 255],   [1, 10, 77, 255],  [1, 100, 77, 0],   [2, 110, 77, 0],
    [2, 20, 77, 255],  [3, 30, 77, 0],    [3, 120, 77, 0],   [4, 130, 77, 1],
    [2, 200, 77, 255], [3, 210, 77, 255], [3, 40, 77, 128],  [4, 50, 77, 128],
    [4, 220, 77, 255], [5, 230, 77, 255], [5, 60, 77, 128],  [6, 70, 77, 129],
];

#[test]
fn a_known_image_has_exact_averages() {
    let texels: Vec<Rgba8888> = IMAGE.iter().map(|c| Rgba8888::new(c[0], c[1], c[2], c[3])).collect();
    let base = Texture::from_colors(&texels, 4, 4).unwrap();
    assert_eq!((level_count(4, 4), levels_len(4, 4)), (3, 5));
    let mut levels = [Rgba8888::TRANSPARENT; 5];
    build_levels(&base, &mut levels).unwrap();
    // Level 1, block by block, sum / 4 rounded to nearest (halves up):
    //   top-left     r 6/4 = 1.5 -> 2,  g 60/4 = 15,   a 765/4 = 191.25 -> 191
    //   top-right    r 10/4 = 2.5 -> 3, g 460/4 = 115, a 1/4 -> 0
    //   bottom-left  r 14/4 = 3.5 -> 4, g 860/4 = 215, a 1020/4 = 255
    //   bottom-right r 18/4 = 4.5 -> 5, g 220/4 = 55,  a 513/4 = 128.25 -> 128
    // and blue is 77 everywhere.
    assert_eq!(
        levels[..4],
        [
            Rgba8888::new(2, 15, 77, 191),
            Rgba8888::new(3, 115, 77, 0),
            Rgba8888::new(4, 215, 77, 255),
            Rgba8888::new(5, 55, 77, 128),
        ]
    );
    // Level 2, all 16 base texels: r 48/16 = 3, g 1600/16 = 100,
    // a 2299/16 = 143.7 -> 144. (From the rounded level 1, red would be
    // (2 + 3 + 4 + 5) / 4 = 3.5 -> 4.)
    assert_eq!(levels[4], Rgba8888::new(3, 100, 77, 144));
}

#[test]
fn chains_build_in_the_base_format_and_check_sizes() {
    // A 8 x 2 Rgb565 texture in bytes: red left half, blue right half.
    let mut bytes = [0u8; 8 * 2 * 2];
    for y in 0..2 {
        for x in 0..8 {
            let c: u16 = if x < 4 { 0xF800 } else { 0x001F };
            bytes[(y * 8 + x) * 2..][..2].copy_from_slice(&c.to_le_bytes());
        }
    }
    let base = Texture::with_format(&bytes, Rgb565Le, 8, 2).unwrap();
    let mut levels = [0u8; 7 * 2]; // 4x1, 2x1, 1x1
    assert_eq!(build_levels(&base, &mut levels[..12]), Err(Error::BufferSize { expected: 14, actual: 12 }));
    build_levels(&base, &mut levels).unwrap();
    let chain = MipChain::new(base, &levels).unwrap();
    assert_eq!(chain.len(), 4);
    assert_eq!(chain.level(1).texel(1, 0), Some(Rgba8888::opaque(255, 0, 0)));
    assert_eq!(chain.level(2).texel(1, 0), Some(Rgba8888::opaque(0, 0, 255)));
    // Half red, half blue: 127.5 rounds to 128, stored as 5 bits: round(128 * 31 / 255) = 16.
    let mid = chain.level(3).texel(0, 0).unwrap();
    assert_eq!((mid.r, mid.g, mid.b), (132, 0, 132)); // 16 of 31 back to 8 bits
}

/// A chain whose levels are flat colours, to see which level is sampled.
fn flat_levels() -> (Vec<Rgba8888>, Vec<Rgba8888>) {
    let colour = |k: u8| Rgba8888::opaque(40 * k, 0, 0);
    let base = vec![colour(0); 64];
    let mut rest = Vec::new();
    for k in 1..level_count(8, 8) {
        let n = (8 >> k) * (8 >> k);
        rest.extend(std::iter::repeat_n(colour(k as u8), n));
    }
    (base, rest)
}

#[test]
fn nearest_and_linear_mip_selection() {
    let (base, rest) = flat_levels();
    let chain = MipChain::new(Texture::from_colors(&base, 8, 8).unwrap(), &rest).unwrap();
    let red = |s: Sampler, l: f32| s.sample(&chain, fx(0.3), fx(0.6), fx(l)).r;
    let nm = Sampler::NEAREST_MIP;
    // Nearest level, ties rounding down: 0.5 -> 0, 0.51 -> 1, 1.5 -> 1, 1.6 -> 2; clamped to level 3.
    assert_eq!([red(nm, 0.5), red(nm, 0.51), red(nm, 1.5), red(nm, 1.6), red(nm, 9.0)], [0, 40, 40, 80, 120]);
    let tri = Sampler::TRILINEAR;
    // Between levels 1 and 2 at 1.25: 40 + 40/4 = 50; level 0 at or below 0 (magnification).
    assert_eq!(
        [red(tri, -2.0), red(tri, 0.0), red(tri, 0.5), red(tri, 1.25), red(tri, 3.0), red(tri, 7.5)],
        [0, 0, 20, 50, 120, 120]
    );
    // Bias and clamp.
    assert_eq!(red(tri.with_lod_bias(fx(1.0)), 0.25), 50);
    assert_eq!(red(tri.with_lod_clamp(fx(2.0), fx(2.5)), 0.0), 80);
    assert_eq!(red(tri.with_lod_clamp(fx(2.0), fx(2.5)), 9.0), 100);
    // Without mipmapping the base level is used whatever the level of detail.
    assert_eq!(red(Sampler::BILINEAR, 5.0), 0);
}

/// Records the level of detail of every fragment (per pixel and per
/// triangle), as a colour-less shader.
struct LodProbe(std::cell::RefCell<Vec<(Fx, Fx)>>);

impl FragmentShader<2> for LodProbe {
    type Color = u8;
    fn shade(&self, f: &Fragment<'_, 2>) -> Option<u8> {
        let p = fragment_lod(f, 0, 256, 256, LodMode::PerPixel)?;
        let t = fragment_lod(f, 0, 256, 256, LodMode::PerTriangle)?;
        self.0.borrow_mut().push((p, t));
        Some(0)
    }
}

fn lods_of_quad(scale: f32, w: [f32; 4]) -> Vec<(Fx, Fx)> {
    // A 64 x 64-pixel screen quad; uv spans 64 * scale texels of a 256-texel texture.
    let uv = 64.0 * scale / 256.0;
    let corner = |x: f32, y: f32, u: f32, v: f32, w: f32| {
        ClipVertex::from_vec4(Vec4::from_f32(x * w, y * w, 0.0, w), [fx(u), fx(v)])
    };
    let quad = [
        corner(-1.0, 1.0, 0.0, 0.0, w[0]),
        corner(1.0, 1.0, uv, 0.0, w[1]),
        corner(1.0, -1.0, uv, uv, w[2]),
        corner(-1.0, 1.0, 0.0, 0.0, w[0]),
        corner(1.0, -1.0, uv, uv, w[2]),
        corner(-1.0, -1.0, 0.0, uv, w[3]),
    ];
    let mut px = vec![0u8; 64 * 64];
    let mut fb = Framebuffer::color_only(ColorBuffer::new(&mut px, 64, 64).unwrap());
    let p = Pipeline::new(PassThrough, LodProbe(Default::default()));
    assert_eq!(p.draw(&mut fb, &quad, Topology::TriangleList).unwrap().fragments, 64 * 64);
    p.fragment.0.into_inner()
}

#[test]
fn lod_of_a_uniform_scale_is_its_log2() {
    for scale in [1.0f32, 2.0, 4.0, 8.0, 0.5, 0.25] {
        let exact = fx(scale.log2());
        for (p, t) in lods_of_quad(scale, [1.0; 4]) {
            assert_eq!((p, t), (exact, exact), "scale {scale}");
        }
    }
    for scale in [3.0f32, 5.0, 1.5, 0.75] {
        for (p, t) in lods_of_quad(scale, [1.0; 4]) {
            let e = scale.log2();
            for l in [p, t] {
                let d = e - l.to_num::<f32>();
                assert!((0.0..1.0 / 512.0 + 1e-5).contains(&d), "scale {scale}: {l} vs {e}");
            }
        }
    }
}

#[test]
fn per_triangle_lod_ignores_depth_and_per_pixel_follows_it() {
    // The same quad with its bottom twice as far (w = 2): per pixel the
    // footprint grows towards the bottom, per triangle it does not vary.
    let lods = lods_of_quad(2.0, [1.0, 1.0, 2.0, 2.0]);
    let per_pixel: Vec<f32> = lods.iter().map(|l| l.0.to_num()).collect();
    let (lo, hi) = per_pixel.iter().fold((f32::MAX, f32::MIN), |(a, b), &v| (a.min(v), b.max(v)));
    assert!(hi - lo > 0.9, "per-pixel range {lo}..{hi}");
    // Both triangles have the same screen-affine uv map (2 texels per
    // pixel on either axis), so the per-triangle level is 1 everywhere.
    assert!(lods.iter().all(|l| l.1 == fx(1.0)));
}
