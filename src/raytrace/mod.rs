//! Ray tracing (lectures 10 and 11): Whitted's recursive ray tracer with
//! shadows, mirror reflection, refraction and the Fresnel mix, soft shadows
//! and glossy reflection by jittered sampling, a progressive Monte Carlo
//! path tracer, and three ways of finding hits — every item, a uniform grid
//! with a 3D-DDA walk and mailboxing, and an octree.
//!
//! Like the rest of fixel it is `no_std`, allocates nothing (acceleration
//! structures and accumulation buffers live in caller slices) and computes
//! in integers and fixed point only, so a frame is the same bytes on every
//! target. It writes into the rasterizer's [`ColorBuffer`](crate::target::ColorBuffer)s from the same
//! [`Mat4`](crate::math::Mat4) view-projection ([`Camera`]), so a program can switch renderer
//! per scene and the silhouettes line up (test
//! `raytrace_camera::silhouettes_match_the_rasterizer`).
//!
//! One idea per file: [`Ray`], [`Hit`], the shapes ([`Sphere`], [`Plane`],
//! [`Triangle`], [`Cylinder`], [`Mesh`]) behind [`Shape`] / [`Primitive`]
//! and [`Geometry`]; [`Aabb`] bounding volumes; the [`Intersector`]s
//! [`BruteForce`], [`UniformGrid`] (with [`Mailbox`]) and [`Octree`];
//! [`optics`] (mirror, Snell, Schlick); [`Rng`] and [`sampling`];
//! [`TraceMaterial`], [`AreaLight`], [`Scene`], [`Settings`]; the
//! [`Tracer`] (Whitted recursion, and [`Tracer::trace_path`]); [`render()`]
//! and the progressive [`Accumulator`].
//!
//! # Range and precision
//!
//! The supported scene is the cube `[-1024, 1024]^3` in 16.16 scene units;
//! constructors of shapes return [`Error::OutOfRange`](crate::Error) for
//! anything outside it, so an out-of-range scene is an error, not garbage.
//! Hit points are accurate to about `t 2^-15` and secondary rays are offset
//! to clear that; see [`range`] for the derivation.
//!
//! # Measured
//! The Whitted scene at 160 x 120 (45,315 rays, 17,655 of them shadow
//! rays) as Cortex-M firmware (`examples/firmware/src/bin/raytrace.rs`,
//! exact counts under QEMU): 12,876 instructions per ray on a Cortex-M4,
//! 31,760 on a Cortex-M0, 10.7 KB of stack; the frame hashes to
//! `ac262254c9cdfb6f` on the host, the M4 and the M0. On the host
//! (`cargo run --release --example raytrace`, a loaded machine, so the
//! times are rough): the Whitted scene at 1.7 Mrays/s, 3.0 intersection
//! tests per ray; a 4,096-triangle torus on a plane tests 4,017 items per
//! ray by brute force (2.95 s per frame), 4.5 with the uniform grid
//! (49 ms) and 4.4 with the octree (59 ms). Per-triangle bounding boxes
//! alone (1.9 primitive tests per ray, box tests not counted) are slower
//! than brute force (4.0 s): a box per triangle only moves the work.
//!
//! # Example
//! ```
//! use fixel::color::{Rgb888, RgbColor, RgbFx};
//! use fixel::lighting::{Attenuation, Light, Lights, Material, Specular};
//! use fixel::math::{fx, Angle, Mat4, Vec3};
//! use fixel::raytrace::*;
//! use fixel::target::{ColorBuffer, PixelRect};
//!
//! let prims = [Primitive::new(Shape::Sphere(Sphere::new(Vec3::ZERO, fx(1.0))?), 0)];
//! let materials = [TraceMaterial::opaque(Material::plastic(RgbFx::from_f32(1.0, 0.2, 0.2), 16))];
//! let mut lights = Lights::<1>::new(Specular::Phong);
//! lights.push(Light::point(Vec3::from_f32(3.0, 3.0, 3.0), RgbFx::WHITE, Attenuation::None))?;
//! let scene = Scene { materials: &materials, lights: &lights, area_lights: &[], background: RgbFx::BLACK };
//! let mut tracer = Tracer::new(BruteForce::new(&prims[..]), scene, Settings::default());
//!
//! let proj = Mat4::try_perspective_rh_gl(Angle::from_degrees(fx(60.0)), fx(1.0), fx(0.1), fx(100.0))?;
//! let view = Mat4::from_translation(Vec3::from_f32(0.0, 0.0, -4.0));
//! let camera = Camera::new(&(proj * view), PixelRect::new(0, 0, 16, 16)?)?;
//! let mut pixels = [Rgb888::new(0, 0, 0); 16 * 16];
//! let stats = render(&mut tracer, &camera, &mut ColorBuffer::new(&mut pixels, 16, 16)?);
//! assert!(stats.rays >= 256);
//! assert!(pixels[8 * 16 + 8].r() > 100); // the sphere is in the middle
//! assert_eq!(pixels[0].r(), 0); // and the corner is background
//! # Ok::<(), fixel::Error>(())
//! ```

mod aabb;
mod area_light;
mod camera;
pub mod classic;
mod cylinder;
pub mod exact;
mod geometry;
mod grid;
mod hit;
mod intersector;
mod mailbox;
mod material;
mod mesh;
mod octree;
pub mod optics;
mod path;
mod plane;
pub mod range;
mod ray;
mod render;
mod rng;
pub mod sampling;
mod scene;
mod shape;
mod sphere;
mod stats;
mod tracer;
mod triangle;

pub use aabb::Aabb;
pub use area_light::AreaLight;
pub use camera::Camera;
pub use cylinder::Cylinder;
pub use geometry::{Geometry, Pair};
pub use grid::{GridMemory, UniformGrid};
pub use hit::{Crossing, Hit};
pub use intersector::{BruteForce, Intersector};
pub use mailbox::Mailbox;
pub use material::{Pattern, TraceMaterial};
pub use mesh::Mesh;
pub use octree::{Octree, OctreeLimits, OctreeMemory, OctreeNode};
pub use plane::Plane;
pub use ray::Ray;
pub use render::{render, Accumulator};
pub use rng::Rng;
pub use scene::{Scene, Settings};
pub use shape::{Primitive, Shape};
pub use sphere::Sphere;
pub use stats::RayStats;
pub use tracer::Tracer;
pub use triangle::{normalize_wide, Triangle};
