//! Golden images of the ray tracer (lecture 10): the classic Whitted scene
//! (a mirror sphere and a glass sphere over a checkered plane, with
//! shadows), the same scene at recursion depth 0, 1 and 2, soft shadows
//! from an area light, glossy reflection, and the progressive Monte Carlo
//! mode. Compared bit for bit; `FIXEL_BLESS=1` rewrites them.

mod common;

use common::{check_golden, to_rgba};
use fixel::color::{Rgb888, RgbFx};
use fixel::lighting::{Attenuation, Light, Lights, Material, Specular};
use fixel::math::{aspect_ratio, fx, Angle, Mat4, Vec3};
use fixel::raytrace::*;
use fixel::target::{ColorBuffer, PixelRect};

const W: u32 = 160;
const H: u32 = 120;

fn v(x: f32, y: f32, z: f32) -> Vec3 {
    Vec3::from_f32(x, y, z)
}

/// Materials: 0 checkered floor, 1 mirror, 2 glass, 3 glossy metal, 4 matte blue.
fn materials() -> [TraceMaterial; 5] {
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

fn whitted_primitives() -> [Primitive; 3] {
    [
        Primitive::new(Shape::Plane(Plane::new(Vec3::ZERO, Vec3::Y).unwrap()), 0),
        Primitive::new(Shape::Sphere(Sphere::new(v(-0.9, 1.0, -1.2), fx(1.0)).unwrap()), 1),
        Primitive::new(Shape::Sphere(Sphere::new(v(0.9, 0.8, 0.6), fx(0.8)).unwrap()), 2),
    ]
}

fn camera() -> Camera {
    let proj =
        Mat4::try_perspective_rh_gl(Angle::from_degrees(fx(50.0)), aspect_ratio(W, H), fx(0.1), fx(100.0)).unwrap();
    let view = Mat4::try_look_at_rh(v(0.0, 1.8, 5.5), v(0.0, 0.8, 0.0), Vec3::Y).unwrap();
    Camera::new(&(proj * view), PixelRect::new(0, 0, W as i32, H as i32).unwrap()).unwrap()
}

fn lights() -> Lights<2> {
    let mut l = Lights::new(Specular::Phong);
    l.push(Light::point(v(4.0, 6.0, 4.0), RgbFx::splat(fx(0.9)), Attenuation::None)).unwrap();
    l
}

const SKY: RgbFx = RgbFx::new(fx_c(0.35), fx_c(0.55), fx_c(0.85));

const fn fx_c(v: f32) -> fixel::math::Fx {
    fixel::math::Fx::from_bits((v * 65536.0) as i32)
}

fn render_with<I: Intersector>(index: I, settings: Settings, area: &[AreaLight]) -> (Vec<u8>, RayStats) {
    let mats = materials();
    let lights = lights();
    let scene = Scene { materials: &mats, lights: &lights, area_lights: area, background: SKY };
    let mut tracer = Tracer::new(index, scene, settings);
    let mut pixels = vec![Rgb888::new(0, 0, 0); (W * H) as usize];
    let stats = render(&mut tracer, &camera(), &mut ColorBuffer::new(&mut pixels, W, H).unwrap());
    (to_rgba(&pixels), stats)
}

#[test]
fn whitted_scene() {
    let prims = whitted_primitives();
    let (img, stats) = render_with(BruteForce::new(&prims[..]), Settings::default(), &[]);
    eprintln!("whitted: {stats:?}");
    check_golden("rt_whitted", W, H, &img);
}
