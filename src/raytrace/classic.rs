//! The classic Whitted scene (lecture 10's example pictures): a mirror
//! sphere and a glass sphere over a red and yellow checkered plane, one
//! point light, a sky-blue background. Shared by the tests, the example
//! and the firmware that counts instructions per ray.

use super::{Camera, Pattern, Plane, Primitive, Shape, Sphere, TraceMaterial};
use crate::color::RgbFx;
use crate::lighting::{Attenuation, Light, Lights, Material, Specular};
use crate::math::{aspect_ratio, fx, fx_bits, Angle, Mat4, Vec3};
use crate::target::PixelRect;
use crate::Error;

/// The background: sky blue (0.35, 0.55, 0.85).
pub const SKY: RgbFx = RgbFx::new(fx_bits(22937), fx_bits(36044), fx_bits(55705));

/// Materials: 0 the checkered floor, 1 a mirror, 2 glass (index 1.5,
/// Schlick), 3 a glossy metal, 4 blue plastic.
#[must_use]
pub fn materials() -> [TraceMaterial; 5] {
    let floor = TraceMaterial::opaque(Material::matte(RgbFx::from_f32(0.9, 0.15, 0.1)))
        .with_pattern(Pattern::Checker { size: fx(1.0), other: RgbFx::from_f32(0.95, 0.85, 0.2) });
    let dark = Material::plastic(RgbFx::from_f32(0.05, 0.05, 0.05), 64).with_ambient(RgbFx::BLACK);
    let mirror = TraceMaterial::mirror(dark, RgbFx::from_f32(0.85, 0.85, 0.85));
    let glass = TraceMaterial::glass(Material::plastic(RgbFx::BLACK, 128).with_ambient(RgbFx::BLACK), fx(1.5));
    let metal = TraceMaterial::mirror(Material::plastic(RgbFx::from_f32(0.2, 0.2, 0.25), 32), RgbFx::splat(fx(0.7)))
        .with_gloss(fx(0.12));
    let blue = TraceMaterial::opaque(Material::plastic(RgbFx::from_f32(0.2, 0.35, 0.9), 32));
    [floor, mirror, glass, metal, blue]
}

/// The plane `y = 0`, the mirror sphere and the glass sphere.
pub fn primitives() -> Result<[Primitive; 3], Error> {
    Ok([
        Primitive::new(Shape::Plane(Plane::new(Vec3::ZERO, Vec3::Y)?), 0),
        Primitive::new(Shape::Sphere(Sphere::new(Vec3::from_f32(-0.9, 1.0, -1.2), fx(1.0))?), 1),
        Primitive::new(Shape::Sphere(Sphere::new(Vec3::from_f32(0.9, 0.8, 0.6), fx(0.8))?), 2),
    ])
}

/// One white point light up and to the right (`L >= 1`).
pub fn lights<const L: usize>() -> Result<Lights<L>, Error> {
    let mut l = Lights::new(Specular::Phong);
    l.push(Light::point(Vec3::from_f32(4.0, 6.0, 4.0), RgbFx::splat(fx(0.9)), Attenuation::None))?;
    Ok(l)
}

/// The camera: 50 degrees vertical field of view, from `(0, 1.8, 5.5)`
/// towards `(0, 0.8, 0)`, for `viewport`.
pub fn camera(viewport: PixelRect) -> Result<Camera, Error> {
    let aspect = aspect_ratio(viewport.width(), viewport.height());
    let proj = Mat4::try_perspective_rh_gl(Angle::from_degrees(fx(50.0)), aspect, fx(0.1), fx(100.0))?;
    let view = Mat4::try_look_at_rh(Vec3::from_f32(0.0, 1.8, 5.5), Vec3::from_f32(0.0, 0.8, 0.0), Vec3::Y)
        .ok_or(Error::SingularMatrix)?;
    Camera::new(&(proj * view), viewport)
}
