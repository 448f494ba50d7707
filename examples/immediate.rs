//! Immediate mode (lecture 5): a pyramid on a floor and a 2D overlay, into `target/immediate.png`.
use fixel::color::BlendMode;
use fixel::gl::{Immediate, Primitive};
use fixel::prelude::*;
fn main() -> Result<(), Error> {
    let (w, h) = (320, 240);
    let (mut color, mut depth) = (vec![Rgb888::new(24, 28, 40); 320 * 240], vec![u16::MAX; 320 * 240]);
    let mut fb = Framebuffer::new(ColorBuffer::new(&mut color, w, h)?, DepthBuffer::new(&mut depth, w, h)?)?;
    let mut gl = Immediate::<16>::new();
    gl.matrices.projection.load(Mat4::try_perspective_rh_gl(fx(0.8), aspect_ratio(w, h), fx(0.5), fx(20.0))?);
    gl.matrices.model_view.load(Mat4::try_look_at_rh(Vec3::from_f32(2.5, 2.0, 4.0), Vec3::ZERO, Vec3::Y).unwrap());
    gl.begin(Primitive::Quads).color3f(0.25, 0.3, 0.35).vertex3f(-2.0, 0.0, 2.0).vertex3f(2.0, 0.0, 2.0);
    gl.color3f(0.5, 0.55, 0.6).vertex3f(2.0, 0.0, -2.0).vertex3f(-2.0, 0.0, -2.0).end(&mut fb)?;
    gl.begin(Primitive::TriangleFan).color3f(1.0, 1.0, 1.0).vertex3f(0.0, 1.4, 0.0);
    let rgb = [[1.0, 0.2, 0.2], [0.2, 1.0, 0.2], [0.2, 0.2, 1.0], [0.9, 0.9, 0.2], [1.0, 0.2, 0.2]];
    for (k, (x, z)) in [(-1.0, 1.0), (1.0, 1.0), (1.0, -1.0), (-1.0, -1.0), (-1.0, 1.0)].into_iter().enumerate() {
        gl.color3f(rgb[k][0], rgb[k][1], rgb[k][2]).vertex3f(x, 0.0, z);
    }
    gl.end(&mut fb)?;
    gl.matrices.load_pixel_ortho(w, h)?; // 2D on top, in pixels
    gl.state = RasterState::new().with_depth(DepthState::DISABLED).with_blend(BlendMode::Over);
    gl.begin(Primitive::Quads).color4f(0.0, 0.0, 0.0, 0.6).vertex2f(8.0, 8.0).vertex2f(8.0, 30.0);
    gl.vertex2f(112.0, 30.0).vertex2f(112.0, 8.0).end(&mut fb)?;
    gl.point_size = 8;
    gl.begin(Primitive::Points).color3f(1.0, 0.8, 0.2).vertex2f(22.0, 19.0).vertex2f(42.0, 19.0).end(&mut fb)?;
    let bytes: Vec<u8> = color.iter().flat_map(|c| [c.r(), c.g(), c.b()]).collect();
    image::save_buffer("target/immediate.png", &bytes, w, h, image::ExtendedColorType::Rgb8).expect("write the PNG");
    Ok(())
}
