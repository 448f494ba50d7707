//! Golden images of the ray tracer (lecture 10): the classic Whitted scene
//! (a mirror sphere and a glass sphere over a checkered plane, with
//! shadows), the same scene at recursion depth 0, 1 and 2, soft shadows
//! from an area light, glossy reflection, and the progressive Monte Carlo
//! mode. Compared bit for bit; `FIXEL_BLESS=1` rewrites them.

mod common;
mod raytrace_scenes;

use common::{check_golden, to_rgba};
use fixel::color::Rgb888;
use fixel::math::{fx, Vec3};
use fixel::raytrace::*;
use fixel::target::{ColorBuffer, PixelRect};
use raytrace_scenes::{camera, lights, materials, v, whitted_primitives, H, SKY, W};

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

#[test]
fn whitted_scene_by_recursion_depth() {
    // Lecture 10's "0 recursion, 1 recursion, 2 recursions": depth 0 is
    // ray casting with shadows (the spheres show only their own shading),
    // 1 adds the first reflection and refraction, 2 lets light through the
    // far side of the glass sphere and into reflections of reflections.
    let prims = whitted_primitives();
    let mut images = Vec::new();
    for depth in 0..=2u8 {
        let (img, _) = render_with(BruteForce::new(&prims[..]), Settings::default().with_max_depth(depth), &[]);
        check_golden(&format!("rt_whitted_depth{depth}"), W, H, &img);
        images.push(img);
    }
    // Each level changes the picture (the recursion does something) and the
    // floor in front, seen directly, is the same in all of them.
    assert_ne!(images[0], images[1]);
    assert_ne!(images[1], images[2]);
    let row = |img: &Vec<u8>| img[((H - 2) * W * 4) as usize..((H - 1) * W * 4) as usize].to_vec();
    assert_eq!(row(&images[0]), row(&images[2]));
}

fn soft_shadow_primitives() -> [Primitive; 4] {
    [
        Primitive::new(Shape::Plane(Plane::new(Vec3::ZERO, Vec3::Y).unwrap()), 0),
        Primitive::new(Shape::Sphere(Sphere::new(v(-1.1, 0.9, -0.3), fx(0.9)).unwrap()), 4),
        Primitive::new(Shape::Sphere(Sphere::new(v(1.0, 0.7, 0.4), fx(0.7)).unwrap()), 3),
        Primitive::new(Shape::Cylinder(Cylinder::new(v(0.2, 0.0, -1.6), v(0.2, 1.6, -1.6), fx(0.25)).unwrap()), 4),
    ]
}

#[test]
fn soft_shadows_and_glossy_reflection() {
    // The point light becomes a 2 x 2 square sampled by 5 x 5 jittered
    // shadow rays: penumbrae instead of hard edges. The right sphere is a
    // glossy metal (8 jittered reflection rays around the mirror direction).
    let prims = soft_shadow_primitives();
    let area = [AreaLight { light: 0, u: v(2.0, 0.0, 0.0), v: v(0.0, 0.0, 2.0), samples: 5 }];
    let settings = Settings { max_depth: 2, ..Settings::default() };
    let (soft, _) = render_with(BruteForce::new(&prims[..]), settings, &area);
    check_golden("rt_soft_shadows", W, H, &soft);
    let (hard, _) = render_with(BruteForce::new(&prims[..]), settings, &[]);
    check_golden("rt_hard_shadows", W, H, &hard);
    // Penumbra: around the shadows the soft image differs from the hard
    // one (a few hundred floor pixels), while the sky above is identical.
    let px = |img: &Vec<u8>, x: u32, y: u32| img[((y * W + x) * 4) as usize..((y * W + x) * 4 + 3) as usize].to_vec();
    let changed =
        (55..95).flat_map(|y| (0..W).map(move |x| (x, y))).filter(|&(x, y)| px(&soft, x, y) != px(&hard, x, y));
    let changed = changed.count();
    assert!(changed > 300, "{changed}");
    assert!((0..W).all(|x| px(&soft, x, 0) == px(&hard, x, 0)));
}

#[test]
fn progressive_monte_carlo() {
    // One secondary ray per bounce, one path per pixel per pass,
    // accumulated in a caller buffer: after 1 pass the image is noise,
    // after 16 it converges towards the Whitted-like picture with
    // indirect light and soft shadows.
    let prims = soft_shadow_primitives();
    let mats = materials();
    let lights = lights();
    let area = [AreaLight { light: 0, u: v(2.0, 0.0, 0.0), v: v(0.0, 0.0, 2.0), samples: 1 }];
    let scene = Scene { materials: &mats, lights: &lights, area_lights: &area, background: SKY };
    let mut tracer = Tracer::new(BruteForce::new(&prims[..]), scene, Settings { max_depth: 3, ..Settings::default() });
    let mut sums = vec![[0u32; 3]; (W * H) as usize];
    let mut acc = Accumulator::new(&mut sums, PixelRect::new(0, 0, W as i32, H as i32).unwrap()).unwrap();
    let mut pixels = vec![Rgb888::new(0, 0, 0); (W * H) as usize];
    let mut noise = Vec::new();
    for pass in 1..=16 {
        acc.add_pass(&mut tracer, &camera()).unwrap();
        if pass == 1 || pass == 16 {
            acc.resolve(&mut ColorBuffer::new(&mut pixels, W, H).unwrap());
            let img = to_rgba(&pixels);
            // Noise: mean absolute difference between horizontal neighbours.
            let d: u64 = img.chunks(4).zip(img.chunks(4).skip(1)).map(|(a, b)| a[1].abs_diff(b[1]) as u64).sum();
            noise.push(d);
            check_golden(&format!("rt_progressive_{pass}"), W, H, &img);
        }
    }
    assert_eq!(acc.samples(), 16);
    assert!(noise[1] * 2 < noise[0], "noise should fall as samples accumulate: {noise:?}");
}
