//! The benchmark sphere with a checkerboard, perspective-correct and lit,
//! turning.
//!
//! The checkerboard is computed in this example's own fragment shader from
//! the interpolated texture coordinates — the bench notes' 256 x 256
//! texture, `texel(x, y)` light when `((x >> 4) ^ (y >> 4)) & 1 == 0` —
//! because fixel's texture module is not merged yet; with it, this becomes
//! a texture lookup.
//!
//! ```text
//! cargo run --example textured_sphere                 # PNGs in target/example-frames/
//! cargo run --example textured_sphere --features sdl  # a window (apt-get install libsdl2-dev)
//! ```

mod common;

use fixel::fragment::{Fragment, FragmentShader};
use fixel::math::{fixed_point::mul, Angle};
use fixel::prelude::*;
use fixel::scenes::sphere::{self, LitSphere};

/// `texel(u, v) * I` with the bench notes' checkerboard (varyings: colour
/// 0..3, `u, v` 3..5, intensity 5, as `LitSphere` writes them).
#[derive(Clone, Copy, Debug)]
struct Checker;

impl FragmentShader<6> for Checker {
    type Color = Rgb888;

    fn shade(&self, f: &Fragment<'_, 6>) -> Option<Rgb888> {
        // Nearest texel of a repeating 256 x 256 texture: floor(u * 256) & 255.
        let texel = |t: Fx| ((t.to_bits() >> 8) & 255) as u32;
        let (x, y) = (texel(f.varyings[3]), texel(f.varyings[4]));
        let (r, g, b) = if ((x >> 4) ^ (y >> 4)) & 1 == 0 { (0xF0, 0xF0, 0xF0) } else { (0x20, 0x40, 0xA0) };
        let i = f.varyings[5];
        let lit = |c: u8| fixel::color::unorm8(mul(Fx::from_num(c) / 255, i));
        Some(Rgb888::new(lit(r), lit(g), lit(b)))
    }
}

fn main() {
    let (w, h) = (common::SIZE.width, common::SIZE.height);
    let mut color = vec![Rgb565::BLACK; (w * h) as usize];
    let mut depth = vec![u16::MAX; (w * h) as usize];
    let mut cache = VertexCache::<6, 40>::new();
    common::show("textured_sphere", |frame, display| {
        let mut fb = Framebuffer::new(
            ColorBuffer::new(&mut color, w, h).expect("colour buffer"),
            DepthBuffer::new(&mut depth, w, h).expect("depth buffer"),
        )
        .expect("framebuffer");
        fb.clear(Rgb565::new(4, 8, 4));
        // The bench camera and lens, with the sphere turning about y.
        let model = sphere::model() * Mat4::from_rotation_y(Angle::from_radians_f32(frame as f32 * 0.05));
        let proj = common::lens(w, h);
        let view = Mat4::from_translation(Vec3::from_f32(0.0, 0.0, -2.5));
        let shader = LitSphere::with_model(model, proj * view);
        let pipeline = Pipeline::new(shader, Checker)
            .with_state(RasterState::new().with_cull(CullMode::Back).with_depth(DepthState::LESS_EQUAL_WRITE));
        pipeline
            .draw_indexed_cached(&mut fb, &sphere::VERTICES, sphere::index_list(), Topology::TriangleList, &mut cache)
            .expect("draw");
        let Ok(()) = fb.color.present(display);
    });
}
