//! The wrap-mode quad (lecture 8, "texture addressing"): one quad with
//! texture coordinates from -1 to 2 on both axes, drawn under each mode
//! and two per-axis mixes.

mod common;
mod texture_scenes;

use fixel::prelude::*;
use fixel::shaders::TextureShader;
use fixel::texture::{AddressMode, MipChain, Sampler, Texture};
use texture_scenes::{panel, Frame};

const P: u32 = 96;

/// 16 x 16: red across, green down, a white L in the top-left corner so
/// mirroring shows.
fn texels() -> Vec<Rgba8888> {
    (0..256u32)
        .map(|k| {
            let (x, y) = (k % 16, k / 16);
            if (x == 1 && (1..7).contains(&y)) || (y == 6 && (1..5).contains(&x)) {
                Rgba8888::WHITE
            } else {
                Rgba8888::opaque((x * 16 + 8) as u8, (y * 16 + 8) as u8, 60)
            }
        })
        .collect()
}

#[test]
fn wrap_mode_quad() {
    use AddressMode::*;
    let texels = texels();
    let chain = MipChain::single(Texture::from_colors(&texels, 16, 16).unwrap());
    let (lo, hi) = (fx(-1.0), fx(2.0));
    let corner = |x: f32, y: f32, u: Fx, v: Fx| ClipVertex::from_vec4(Vec4::from_f32(x, y, 0.0, 1.0), [u, v]);
    // Top-left is (u, v) = (-1, -1); v runs down the screen like the rows.
    let quad = [
        corner(-1.0, 1.0, lo, lo),
        corner(-1.0, -1.0, lo, hi),
        corner(1.0, 1.0, hi, lo),
        corner(1.0, 1.0, hi, lo),
        corner(-1.0, -1.0, lo, hi),
        corner(1.0, -1.0, hi, hi),
    ];
    let modes = [
        (Repeat, Repeat),
        (ClampToEdge, ClampToEdge),
        (MirroredRepeat, MirroredRepeat),
        (ClampToBorder, ClampToBorder),
        (Repeat, ClampToEdge),
        (MirroredRepeat, ClampToBorder),
    ];
    let mut frame = Frame::new(3 * P, 2 * P, Rgba8888::BLACK);
    for (k, (mu, mv)) in modes.into_iter().enumerate() {
        let sampler = Sampler::NEAREST.with_address(mu, mv).with_border(Rgba8888::opaque(200, 30, 200));
        let p = Pipeline::new(PassThrough, TextureShader::new(chain.clone(), sampler)).with_viewport(panel(
            k as u32 % 3,
            k as u32 / 3,
            P,
            P,
        ));
        let stats = p.draw(&mut frame.fb(), &quad, Topology::TriangleList).unwrap();
        assert_eq!(stats.fragments, P * P);
    }
    common::check_golden("texture_wrap_modes", 3 * P, 2 * P, &frame.rgba());
}
