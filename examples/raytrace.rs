//! Ray tracing timings on the host: the classic Whitted scene at 160 x 120,
//! and a 4096-triangle torus on a plane traced with every acceleration
//! structure (every item, bounding boxes, uniform grid, octree), printing
//! time per frame, rays per second and intersection tests per ray.
//! Images go to `target/example-frames/` (or the folder given).
//!
//! `cargo run --release --example raytrace`

#[path = "../tests/raytrace_scenes/mod.rs"]
mod raytrace_scenes;

use fixel::color::{Rgb888, RgbFx};
use fixel::lighting::Material;
use fixel::math::Vec3;
use fixel::raytrace::*;
use fixel::target::ColorBuffer;
use raytrace_scenes::{camera, lights, materials, torus, whitted_primitives, H, SKY, W};
use std::time::Instant;

fn frame<I: Intersector>(name: &str, index: I, mats: &[TraceMaterial], settings: Settings, out: &std::path::Path) {
    let lights = lights();
    let scene = Scene { materials: mats, lights: &lights, area_lights: &[], background: SKY };
    let mut tracer = Tracer::new(index, scene, settings);
    let mut pixels = vec![Rgb888::new(0, 0, 0); (W * H) as usize];
    let mut buffer = ColorBuffer::new(&mut pixels, W, H).expect("buffer");
    let cam = camera();
    // Warm up once, then time the best of three frames.
    render(&mut tracer, &cam, &mut buffer);
    let mut best = f64::MAX;
    let mut stats = RayStats::default();
    for _ in 0..3 {
        let t = Instant::now();
        stats = render(&mut tracer, &cam, &mut buffer);
        best = best.min(t.elapsed().as_secs_f64());
    }
    println!(
        "{name:>28}: {:7.1} ms/frame, {:6.2} Mrays/s, {:7.1} tests/ray, {} rays ({} shadow)",
        best * 1e3,
        stats.rays as f64 / best / 1e6,
        stats.tests_per_ray(),
        stats.rays,
        stats.shadow_rays
    );
    let rgba: Vec<u8> = pixels.iter().flat_map(|p| [p.r(), p.g(), p.b(), 255]).collect();
    let path = out.join(format!("rt-{}.png", name.replace(' ', "-")));
    image::save_buffer(&path, &rgba, W, H, image::ExtendedColorType::Rgba8).expect("write png");
}

use fixel::color::RgbColor;

fn main() {
    let out = std::env::args().nth(1).map_or_else(|| "target/example-frames".into(), std::path::PathBuf::from);
    std::fs::create_dir_all(&out).expect("output folder");
    let mats = materials();
    let prims = whitted_primitives();
    frame("whitted", BruteForce::new(&prims[..]), &mats, Settings::default(), &out);
    frame("whitted depth 0", BruteForce::new(&prims[..]), &mats, Settings::default().with_max_depth(0), &out);

    // A torus of 4096 triangles standing on the checkered plane.
    let (p, n, t) = torus([0.0, 0.7, -0.3], 1.5, 0.6, 64, 32);
    let mut mats2 = mats;
    mats2[4] = TraceMaterial::opaque(Material::plastic(RgbFx::from_f32(0.2, 0.4, 0.9), 32));
    let mesh = Mesh::new(&p, Some(&n), &t, 4).expect("mesh");
    let floor = [Primitive::new(Shape::Plane(Plane::new(Vec3::ZERO, Vec3::Y).expect("plane")), 0)];
    let scene = Pair(&mesh, &floor[..]);
    let settings = Settings::default().with_max_depth(1);
    frame("torus, every item", BruteForce::new(&scene), &mats2, settings, &out);
    frame("torus, bounding boxes", BruteForce::with_bounding_boxes(&scene), &mats2, settings, &out);
    let dims = UniformGrid::dims_for(&scene, 2);
    let (ns, nr) = UniformGrid::required(&scene, dims);
    let (mut starts, mut refs, mut marks) = (vec![0; ns], vec![0; nr], vec![0; scene.len()]);
    let grid = UniformGrid::build(&scene, dims, GridMemory { starts: &mut starts, refs: &mut refs, marks: &mut marks })
        .expect("grid");
    frame("torus, uniform grid", grid, &mats2, settings, &out);
    let mut nodes = vec![OctreeNode::default(); 32 * 1024];
    let (mut orefs, mut omarks) = (vec![0; 64 * 1024], vec![0; scene.len()]);
    let tree = Octree::build(
        &scene,
        OctreeLimits::default(),
        OctreeMemory { nodes: &mut nodes, refs: &mut orefs, marks: &mut omarks },
    )
    .expect("octree");
    frame("torus, octree", tree, &mats2, settings, &out);
    println!("images in {}", out.display());
    println!(
        "whitted frame as Rgb565, FNV-1a: {:016x} (the firmware's raytrace binary prints the same)",
        rgb565_hash()
    );
}

/// The classic scene traced in one piece into Rgb565, hashed like the
/// firmware hashes its bands (FNV-1a over little-endian pixels, row 0 first).
fn rgb565_hash() -> u64 {
    use embedded_graphics::pixelcolor::{IntoStorage, Rgb565};
    let prims = whitted_primitives();
    let mats = materials();
    let lights = lights();
    let scene = Scene { materials: &mats, lights: &lights, area_lights: &[], background: SKY };
    let mut tracer = Tracer::new(BruteForce::new(&prims[..]), scene, Settings::default());
    let mut pixels = vec![Rgb565::new(0, 0, 0); (W * H) as usize];
    render(&mut tracer, &camera(), &mut ColorBuffer::new(&mut pixels, W, H).expect("buffer"));
    pixels
        .iter()
        .flat_map(|p| p.into_storage().to_le_bytes())
        .fold(0xcbf2_9ce4_8422_2325u64, |h, b| (h ^ b as u64).wrapping_mul(0x0100_0000_01b3))
}
