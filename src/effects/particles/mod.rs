//! Particle systems (lecture 15, after Reeves 1983): "a collection of a
//! number of individual elements over time, which act independently but
//! share some common attributes".
//!
//! One idea per file: [`Particle`] (the attributes), [`ParticlePool`]
//! (bounded birth and death, inline storage), [`Emitter`] (births as mean
//! plus random variation), [`forces`] (gravity, drag, vector fields, plane
//! collisions), [`integrate`] (explicit Euler and RK4 as the notes give
//! them), [`ParticleSystem`] (the update loop) and [`render`] (points,
//! streaks, billboards; sorted or additive).
//!
//! Everything is fixed point and deterministic: the random numbers come
//! from a seeded [`Rng`](crate::raytrace::Rng), so a fountain after `n`
//! steps is the same picture on a Cortex-M0 and on a desktop.
//!
//! # Example
//! ```
//! use fixel::effects::particles::{Emitter, Gravity, Integrator, ParticleSystem, PlaneCollider};
//! use fixel::math::{fx, Vec3};
//!
//! let emitter = Emitter::new(Vec3::ZERO, fx(100.0))
//!     .with_velocity(Vec3::from_f32(0.0, 4.0, 0.0), Vec3::from_f32(0.5, 0.5, 0.5))
//!     .with_lifetime(fx(2.0), fx(0.5));
//! let mut fountain = ParticleSystem::<256>::new(emitter, Integrator::Euler, 7);
//! let ground = PlaneCollider::ground(fx(0.0), fx(0.5), fx(0.1));
//! for _ in 0..30 {
//!     fountain.step(fx(1.0 / 30.0), &Gravity(Vec3::from_f32(0.0, -9.81, 0.0)), &[ground]);
//! }
//! assert_eq!(fountain.pool.len(), 100); // 100 per second for one second, none dead yet
//! assert!(fountain.pool.iter().all(|p| p.position.y >= fx(0.0)));
//! ```

mod emitter;
pub mod forces;
pub mod integrate;
mod particle;
mod pool;
pub mod render;
mod system;

pub use emitter::Emitter;
pub use forces::{Drag, Field, Force, Gravity, PlaneCollider};
pub use integrate::{euler_step, rk4_step, Integrator, VectorField};
pub use particle::Particle;
pub use pool::ParticlePool;
pub use render::{draw_points, draw_sprites, draw_streaks, sort_back_to_front, ParticleLook};
pub use system::{ParticleSystem, StepStats};
