//! Immediate mode beyond colours: fixed-function lighting with the colour
//! as material, and texture coordinates through the texture matrix into a
//! fragment shader of one's own.

use fixel::color::{unorm8, RgbFx};
use fixel::gl::{Immediate, ImmediateLighting, MatrixMode, Primitive, IMMEDIATE_VARYINGS};
use fixel::lighting::{Light, Lights, Specular};
use fixel::prelude::*;

/// A unit square facing `+z` (or `-z`) at `z = -3`, seen from the origin.
fn square(gl: &mut Immediate<8>, fb: &mut Framebuffer<'_, Rgb888, u16>, facing_viewer: bool) -> DrawStats {
    let n = if facing_viewer { 1.0 } else { -1.0 };
    gl.begin(Primitive::Quads).color3f(0.5, 0.5, 0.5).normal3f(0.0, 0.0, n);
    for (x, y) in [(-1.0, -1.0), (1.0, -1.0), (1.0, 1.0), (-1.0, 1.0)] {
        gl.tex_coord2f((x + 1.0) / 2.0, (y + 1.0) / 2.0).vertex3f(x, y, -3.0);
    }
    gl.end(fb).unwrap()
}

fn frame() -> Vec<Rgb888> {
    vec![Rgb888::BLACK; 32 * 32]
}

fn lens() -> Mat4 {
    Mat4::try_perspective_rh_gl(Angle::from_degrees(fx(60.0)), Fx64::ONE, fx(0.5), fx(10.0)).unwrap()
}

#[test]
fn lighting_uses_the_colour_as_material() {
    let mut gl = Immediate::<8>::new();
    gl.matrices.projection.load(lens());
    // A light shining along -z, onto a square that faces the viewer.
    let lights = Lights::from_slice(Specular::BlinnPhong, &[Light::directional(Vec3::NEG_Z, RgbFx::WHITE)]).unwrap();
    gl.lighting = Some(ImmediateLighting::new(lights));
    let centre = |gl: &mut Immediate<8>, facing| {
        let mut c = frame();
        let mut fb = Framebuffer::color_only(ColorBuffer::new(&mut c, 32, 32).unwrap());
        assert!(square(gl, &mut fb, facing).fragments > 50);
        c[16 * 32 + 16]
    };
    // k_a + k_d (n . l) = 0.2 * 0.5 + 0.5 = 0.6; turned away: 0.1.
    assert_eq!(centre(&mut gl, true), Rgb888::new(unorm8(fx(0.6)), unorm8(fx(0.6)), unorm8(fx(0.6))));
    assert_eq!(centre(&mut gl, false), Rgb888::new(unorm8(fx(0.1)), unorm8(fx(0.1)), unorm8(fx(0.1))));
    gl.lighting = None;
    assert_eq!(centre(&mut gl, false), Rgb888::new(128, 128, 128));
}

/// Red = s, green = t of the interpolated texture coordinate.
struct Coordinates;

impl FragmentShader<IMMEDIATE_VARYINGS> for Coordinates {
    type Color = Rgb888;
    fn shade(&self, f: &Fragment<'_, IMMEDIATE_VARYINGS>) -> Option<Rgb888> {
        Some(Rgb888::new(unorm8(f.varyings[4]), unorm8(f.varyings[5]), 0))
    }
}

#[test]
fn texture_coordinates_go_through_the_texture_matrix() {
    let mut gl = Immediate::<8>::new();
    gl.matrices.set_mode(MatrixMode::Projection);
    gl.matrices.load(Mat4::try_orthographic_rh_gl(fx(-1.0), fx(1.0), fx(-1.0), fx(1.0), fx(0.0), fx(10.0)).unwrap());
    gl.matrices.set_mode(MatrixMode::Texture);
    // s' = s / 2 + 1/4: the square shows s' from 0.25 to 0.75.
    gl.matrices.multiply(
        Mat4::from_translation(Vec3::from_f32(0.25, 0.0, 0.0)) * Mat4::from_scale(Vec3::from_f32(0.5, 1.0, 1.0)),
    );
    let mut c = frame();
    let mut fb = Framebuffer::color_only(ColorBuffer::new(&mut c, 32, 32).unwrap());
    gl.begin(Primitive::Quads);
    for (x, y) in [(-1.0, -1.0), (1.0, -1.0), (1.0, 1.0), (-1.0, 1.0)] {
        gl.tex_coord2f((x + 1.0) / 2.0, (y + 1.0) / 2.0).vertex3f(x, y, -3.0);
    }
    assert_eq!(gl.end_with(&mut fb, &Coordinates).unwrap().fragments, 32 * 32);
    // The left column's centre is at s = 1/64, the top row's at t = 63/64.
    let s = |x: usize| c[16 * 32 + x].r();
    assert_eq!((s(0), s(31)), (unorm8(fx(0.25 + 0.5 / 64.0)), unorm8(fx(0.75 - 0.5 / 64.0))));
    assert_eq!(c[16].g(), unorm8(fx(63.0 / 64.0)));
}
