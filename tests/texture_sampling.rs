//! Addressing and filtering against hand-worked values (lecture 8).

use fixel::prelude::*;
use fixel::texture::{AddressMode, Filter, Sampler, Texture};

const COORDS: [f32; 7] = [-1.25, -0.5, 0.0, 0.999, 1.0, 1.5, 2.75];
const MODES: [AddressMode; 4] =
    [AddressMode::Repeat, AddressMode::ClampToEdge, AddressMode::MirroredRepeat, AddressMode::ClampToBorder];

/// Texel indices for `COORDS` on a 4-texel axis: `floor(4 u)` is
/// -5, -2, 0, 3, 4, 6, 11, then
/// - repeat: `i mod 4`;
/// - clamp: into 0..=3;
/// - mirrored: `m = i mod 8`, `m` or `7 - m`: -5 -> 3, -2 -> 6 -> 1, 4 -> 3, 6 -> 1, 11 -> 3;
/// - border: `None` outside 0..4.
const SIZE4: [[Option<u32>; 7]; 4] = [
    [Some(3), Some(2), Some(0), Some(3), Some(0), Some(2), Some(3)],
    [Some(0), Some(0), Some(0), Some(3), Some(3), Some(3), Some(3)],
    [Some(3), Some(1), Some(0), Some(3), Some(3), Some(1), Some(3)],
    [None, None, Some(0), Some(3), None, None, None],
];

/// The same on a 3-texel axis (general, non-power-of-two path):
/// `floor(3 u)` is -4, -2, 0, 2, 3, 4, 8; mirrored uses `m = i mod 6`:
/// -4 -> 2, -2 -> 4 -> 1, 3 -> 2, 4 -> 1, 8 -> 2.
const SIZE3: [[Option<u32>; 7]; 4] = [
    [Some(2), Some(1), Some(0), Some(2), Some(0), Some(1), Some(2)],
    [Some(0), Some(0), Some(0), Some(2), Some(2), Some(2), Some(2)],
    [Some(2), Some(1), Some(0), Some(2), Some(2), Some(1), Some(2)],
    [None, None, Some(0), Some(2), None, None, None],
];

const BORDER: Rgba8888 = Rgba8888::new(200, 100, 50, 0);

fn ramp(n: u32) -> Vec<Rgba8888> {
    (0..n).map(|k| Rgba8888::opaque(10 * k as u8 + 1, 0, 0)).collect()
}

#[test]
fn each_wrap_mode_at_the_hand_worked_coordinates() {
    for (size, table) in [(4u32, SIZE4), (3, SIZE3)] {
        let row = ramp(size);
        let across = Texture::from_colors(&row, size, 1).unwrap();
        let down = Texture::from_colors(&row, 1, size).unwrap();
        for (m, expected) in MODES.iter().zip(table) {
            for (&u, want) in COORDS.iter().zip(expected) {
                let i = fixel::texture::filter::nearest_texel(fx(u), size);
                assert_eq!(m.resolve(i, size), want, "{m:?} u={u} size={size}");
                let colour = want.map_or(BORDER, |k| row[k as usize]);
                // The same through a sampler, on either axis (the other one
                // repeats a single texel).
                let s = Sampler::NEAREST.with_border(BORDER).with_address(*m, AddressMode::Repeat);
                assert_eq!(s.sample_level(&across, Filter::Nearest, fx(u), fx(0.5)), colour, "{m:?} u={u}");
                let s = Sampler::NEAREST.with_border(BORDER).with_address(AddressMode::Repeat, *m);
                assert_eq!(s.sample_level(&down, Filter::Nearest, fx(0.5), fx(u)), colour, "{m:?} v={u}");
            }
        }
    }
}

#[test]
fn modes_are_per_axis() {
    let texels = ramp(16);
    let t = Texture::from_colors(&texels, 4, 4).unwrap();
    let s = Sampler::NEAREST.with_border(BORDER).with_address(AddressMode::MirroredRepeat, AddressMode::ClampToBorder);
    // u = 1.5 mirrors to column 1; v = 0.1 is row 0.
    assert_eq!(s.sample_level(&t, Filter::Nearest, fx(1.5), fx(0.1)), texels[1]);
    // v = 1.5 is outside: border, whatever u does.
    assert_eq!(s.sample_level(&t, Filter::Nearest, fx(0.1), fx(1.5)), BORDER);
}

// The 2 x 2 texture: A B / C D.
const A: Rgba8888 = Rgba8888::new(10, 20, 30, 255);
const B: Rgba8888 = Rgba8888::new(101, 0, 255, 255);
const C: Rgba8888 = Rgba8888::new(0, 255, 77, 0);
const D: Rgba8888 = Rgba8888::new(33, 66, 99, 128);

fn bilinear(m: AddressMode, u: f32, v: f32) -> Rgba8888 {
    let texels = [A, B, C, D];
    let t = Texture::from_colors(&texels, 2, 2).unwrap();
    let s = Sampler::BILINEAR.with_border(BORDER).with_address(m, m);
    s.sample_level(&t, Filter::Linear, fx(u), fx(v))
}

/// Bilinear on 2 x 2 with `s = 2u - 0.5`: at the centre `s = t = 0.5`, all
/// four texels weigh 1/4; at a texel centre only that texel counts; on an
/// edge the outer neighbour comes through the addressing mode. Pairs round
/// as `(x + y + 1) / 2`, quads as `(sum + 2) / 4`.
#[test]
fn bilinear_on_two_by_two_at_centre_edges_and_corners() {
    // (A + B + C + D) / 4: r 144/4 = 36, g 341/4 = 85.25, b 461/4 = 115.25, a 638/4 = 159.5.
    let all4 = Rgba8888::new(36, 85, 115, 160);
    for m in MODES {
        assert_eq!(bilinear(m, 0.5, 0.5), all4, "{m:?} centre");
        assert_eq!(bilinear(m, 0.25, 0.25), A, "{m:?} texel centre");
        assert_eq!(bilinear(m, 0.75, 0.75), D, "{m:?} texel centre");
    }
    use AddressMode::*;
    // Left edge of row 0 (u = 0, v = 1/4): texel -1 and A.
    assert_eq!(bilinear(Repeat, 0.0, 0.25), Rgba8888::new(56, 10, 143, 255)); // (B + A) / 2
    assert_eq!(bilinear(ClampToEdge, 0.0, 0.25), A);
    assert_eq!(bilinear(MirroredRepeat, 0.0, 0.25), A); // -1 mirrors to 0
    assert_eq!(bilinear(ClampToBorder, 0.0, 0.25), Rgba8888::new(105, 60, 40, 128)); // (X + A) / 2
                                                                                     // Corner (0, 0): three outer neighbours.
    assert_eq!(bilinear(Repeat, 0.0, 0.0), all4); // D C / B A
    assert_eq!(bilinear(ClampToEdge, 0.0, 0.0), A);
    assert_eq!(bilinear(MirroredRepeat, 0.0, 0.0), A);
    // (3 X + A) / 4: r 610/4 = 152.5, g 80, b 45, a 255/4 = 63.75.
    assert_eq!(bilinear(ClampToBorder, 0.0, 0.0), Rgba8888::new(153, 80, 45, 64));
    // Right edge of row 1 (u = 1, v = 3/4): D and texel 2.
    assert_eq!(bilinear(Repeat, 1.0, 0.75), Rgba8888::new(17, 161, 88, 64)); // (D + C) / 2
    assert_eq!(bilinear(ClampToEdge, 1.0, 0.75), D);
    assert_eq!(bilinear(MirroredRepeat, 1.0, 0.75), D); // 2 mirrors to 1
    assert_eq!(bilinear(ClampToBorder, 1.0, 0.75), Rgba8888::new(117, 83, 75, 64)); // (D + X) / 2
                                                                                    // Bottom edge of column 1 (u = 3/4, v = 1): D and row 2.
    assert_eq!(bilinear(Repeat, 0.75, 1.0), Rgba8888::new(67, 33, 177, 192)); // (D + B) / 2
    assert_eq!(bilinear(ClampToEdge, 0.75, 1.0), D);
    assert_eq!(bilinear(MirroredRepeat, 0.75, 1.0), D);
    assert_eq!(bilinear(ClampToBorder, 0.75, 1.0), Rgba8888::new(117, 83, 75, 64));
}

#[test]
fn magnification_and_minification_filters_are_separate() {
    let texels = [A, B, C, D];
    let t = fixel::texture::MipChain::single(Texture::from_colors(&texels, 2, 2).unwrap());
    let s = Sampler::NEAREST.with_filters(Filter::Linear, Filter::Nearest);
    assert!(s.needs_lod());
    // Magnified (lambda <= 0): bilinear, so the centre is the average.
    assert_eq!(s.sample(&t, fx(0.5), fx(0.5), fx(-1.0)), Rgba8888::new(36, 85, 115, 160));
    assert_eq!(s.sample(&t, fx(0.5), fx(0.5), Fx::ZERO), Rgba8888::new(36, 85, 115, 160));
    // Minified: nearest, texel (1, 1).
    assert_eq!(s.sample(&t, fx(0.5), fx(0.5), fx(0.01)), D);
    // A bias moves the switch; a clamp holds it.
    assert_eq!(s.with_lod_bias(fx(-0.5)).sample(&t, fx(0.5), fx(0.5), fx(0.3)), Rgba8888::new(36, 85, 115, 160));
    assert_eq!(s.with_lod_clamp(fx(0.5), fx(4.0)).sample(&t, fx(0.5), fx(0.5), fx(-3.0)), D);
}

/// Textures read in place from flash: a `static` typed array and static
/// bytes, no copy (the texture borrows the static's memory).
#[test]
fn textures_from_static_memory() {
    static TYPED: [Rgb565; 4] = [Rgb565::BLACK, Rgb565::RED, Rgb565::GREEN, Rgb565::BLUE];
    static BYTES: &[u8] = &[0, 0, 0, 255, 0, 0, 0, 255, 0, 0, 0, 255]; // Rgb888 bytes
    static INDICES: [u8; 4] = [3, 2, 1, 0];
    static PALETTE: [Rgba8888; 4] = [Rgba8888::BLACK, Rgba8888::WHITE, Rgba8888::new(1, 2, 3, 4), A];
    let t: Texture<'static, _> = Texture::from_colors(&TYPED, 2, 2).unwrap();
    assert!(core::ptr::eq(t.data(), &TYPED[..]));
    assert_eq!(t.texel(1, 0), Some(Rgba8888::opaque(255, 0, 0)));
    let b = Texture::with_format(BYTES, fixel::texture::Rgb888Bytes, 2, 2).unwrap();
    assert!(core::ptr::eq(b.data(), BYTES));
    assert_eq!((b.texel(0, 1), b.texel(1, 1)), (Some(Rgba8888::opaque(0, 255, 0)), Some(Rgba8888::opaque(0, 0, 255))));
    let p = Texture::with_format(&INDICES, fixel::texture::Indexed8::new(&PALETTE), 2, 2).unwrap();
    assert_eq!((p.texel(0, 0), p.texel(1, 1)), (Some(A), Some(Rgba8888::BLACK)));
}

/// Texture alpha reaches the colour buffer as the fragment's alpha (what
/// a blend mode will consume): replace keeps the texel's alpha, modulate
/// multiplies it by the lit alpha, decal keeps the lit alpha.
#[test]
fn texture_alpha_is_the_fragment_alpha() {
    use fixel::shaders::{LitColor, TextureShader};
    use fixel::texture::{Combine, MipChain};
    let texels = [Rgba8888::new(255, 0, 0, 64); 4];
    let chain = MipChain::single(Texture::from_colors(&texels, 2, 2).unwrap());
    // Varyings: u, v, then the lit colour: white with alpha 0.5.
    let c = |x: f32, y: f32| {
        ClipVertex::from_vec4(Vec4::from_f32(x, y, 0.0, 1.0), [fx(0.5), fx(0.5), fx(1.0), fx(1.0), fx(1.0), fx(0.5)])
    };
    let quad = [c(-1.0, -1.0), c(1.0, -1.0), c(1.0, 1.0), c(-1.0, -1.0), c(1.0, 1.0), c(-1.0, 1.0)];
    // Replace: 64; modulate: 64 * 128 / 255 = 32.1; decal: the lit 128.
    for (combine, expected) in [(Combine::Replace, 64), (Combine::Modulate, 32), (Combine::Decal, 128)] {
        let mut px = [Rgba8888::TRANSPARENT; 16];
        let mut fb = Framebuffer::color_only(ColorBuffer::new(&mut px, 4, 4).unwrap());
        let shader =
            TextureShader::new(chain.clone(), Sampler::NEAREST).with_combine(combine).with_lit(LitColor::Rgba(2));
        let p = Pipeline::new(PassThrough, shader);
        assert_eq!(p.draw(&mut fb, &quad, Topology::TriangleList).unwrap().fragments, 16);
        assert!(px.iter().all(|c| c.a == expected), "{combine:?}: {:?}", px[0]);
    }
    // And that alpha blends: red at 64/255 over opaque blue with `Over` is
    // (255 * 64 + 0 * 191) / 255 = 64 red, (0 * 64 + 255 * 191) / 255 = 191
    // blue, alpha 64 + 255 * 191 / 255 = 255 (exact quotients, no rounding).
    let mut px = [Rgba8888::new(0, 0, 255, 255); 16];
    let mut fb = Framebuffer::color_only(ColorBuffer::new(&mut px, 4, 4).unwrap());
    let shader =
        TextureShader::new(chain.clone(), Sampler::NEAREST).with_combine(Combine::Replace).with_lit(LitColor::Rgba(2));
    let p = Pipeline::new(PassThrough, shader).with_state(RasterState::new().with_blend(fixel::color::BlendMode::Over));
    assert_eq!(p.draw(&mut fb, &quad, Topology::TriangleList).unwrap().fragments, 16);
    assert!(px.iter().all(|&c| c == Rgba8888::new(64, 0, 191, 255)), "{:?}", px[0]);
}
