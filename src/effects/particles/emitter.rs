//! [`Emitter`]: where and how particles are born (lecture 15, after Reeves
//! 1983: every attribute is a mean plus a random variation).

use super::Particle;
use crate::color::Rgba8888;
use crate::math::fixed_point::mul;
use crate::math::{Fx, Vec3};
use crate::raytrace::Rng;

/// The birth parameters of a particle system. Each attribute of a new
/// particle is `mean + r * spread` with `r` uniform in `[-1, 1)`, drawn
/// from the system's deterministic [`Rng`] (per axis for vectors, per
/// channel for colours).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct Emitter {
    /// Mean birth position.
    pub position: Vec3,
    /// Half extents of the box births are spread over.
    pub position_spread: Vec3,
    /// Mean initial velocity.
    pub velocity: Vec3,
    /// Per-axis spread of the initial velocity.
    pub velocity_spread: Vec3,
    /// Births per unit time (fractions carry over to the next step).
    pub rate: Fx,
    /// Mean lifetime.
    pub lifetime: Fx,
    /// Spread of the lifetime (lifetimes stay at least one step of 2^-16).
    pub lifetime_spread: Fx,
    /// Mean billboard half size.
    pub size: Fx,
    /// Spread of the half size (sizes stay non-negative).
    pub size_spread: Fx,
    /// Mean birth colour and alpha.
    pub color: Rgba8888,
    /// Spread of each colour channel (not alpha), in 8-bit steps.
    pub color_spread: u8,
}

impl Emitter {
    /// An emitter at `position` giving `rate` still, white particles per
    /// unit time that live one unit of time, half size 0.05, no spread.
    #[must_use]
    pub fn new(position: Vec3, rate: Fx) -> Self {
        Self {
            position,
            position_spread: Vec3::ZERO,
            velocity: Vec3::ZERO,
            velocity_spread: Vec3::ZERO,
            rate,
            lifetime: Fx::ONE,
            lifetime_spread: Fx::ZERO,
            size: Fx::from_bits(3277),
            size_spread: Fx::ZERO,
            color: Rgba8888::WHITE,
            color_spread: 0,
        }
    }

    /// With a birth volume: mean `position`, half extents `spread`.
    #[must_use]
    pub const fn with_position(mut self, position: Vec3, spread: Vec3) -> Self {
        self.position = position;
        self.position_spread = spread;
        self
    }

    /// With initial velocities `mean ± spread`.
    #[must_use]
    pub const fn with_velocity(mut self, mean: Vec3, spread: Vec3) -> Self {
        self.velocity = mean;
        self.velocity_spread = spread;
        self
    }

    /// With lifetimes `mean ± spread`.
    #[must_use]
    pub const fn with_lifetime(mut self, mean: Fx, spread: Fx) -> Self {
        self.lifetime = mean;
        self.lifetime_spread = spread;
        self
    }

    /// With half sizes `mean ± spread`.
    #[must_use]
    pub const fn with_size(mut self, mean: Fx, spread: Fx) -> Self {
        self.size = mean;
        self.size_spread = spread;
        self
    }

    /// With birth colours `mean ± spread` per channel.
    #[must_use]
    pub const fn with_color(mut self, mean: Rgba8888, spread: u8) -> Self {
        self.color = mean;
        self.color_spread = spread;
        self
    }

    /// A new particle drawn from `rng`.
    pub fn spawn(&self, rng: &mut Rng) -> Particle {
        let mut jitter = |mean: Fx, spread: Fx| mean.saturating_add(mul(rng.signed_unit(), spread));
        let position = Vec3::new(
            jitter(self.position.x, self.position_spread.x),
            jitter(self.position.y, self.position_spread.y),
            jitter(self.position.z, self.position_spread.z),
        );
        let velocity = Vec3::new(
            jitter(self.velocity.x, self.velocity_spread.x),
            jitter(self.velocity.y, self.velocity_spread.y),
            jitter(self.velocity.z, self.velocity_spread.z),
        );
        let lifetime = jitter(self.lifetime, self.lifetime_spread).max(Fx::DELTA);
        let size = jitter(self.size, self.size_spread).max(Fx::ZERO);
        let s = self.color_spread as i32;
        let mut channel = |c: u8| {
            // r in [-1, 1) times the spread, rounded: (bits * s) / 2^16.
            let d = (rng.signed_unit().to_bits() * s + (1 << 15)) >> 16;
            (c as i32 + d).clamp(0, 255) as u8
        };
        let c = self.color;
        let color = Rgba8888::new(channel(c.r), channel(c.g), channel(c.b), c.a);
        Particle { position, velocity, age: Fx::ZERO, lifetime, size, color }
    }
}
