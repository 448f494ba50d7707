//! [`Particle`]: one element of a particle system, with the attributes the
//! notes list (lecture 15): position, velocity, colour and transparency,
//! lifetime, size.

use crate::color::Rgba8888;
use crate::math::fixed_point::checked_div;
use crate::math::{Fx, Vec3};

/// One particle. 40 bytes.
///
/// Units are the caller's: positions in world units, velocities in world
/// units per second, ages in seconds (any consistent time unit works).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub struct Particle {
    /// World position.
    pub position: Vec3,
    /// World velocity (speed and direction).
    pub velocity: Vec3,
    /// Time since birth.
    pub age: Fx,
    /// Age at which the particle dies (positive).
    pub lifetime: Fx,
    /// Half the side of its billboard (world units) at birth.
    pub size: Fx,
    /// Colour and alpha at birth; [`ParticleLook`](super::ParticleLook)
    /// fades it over the lifetime.
    pub color: Rgba8888,
}

impl Particle {
    /// `age / lifetime` clamped to `[0, 1]` (1 for a zero lifetime): how far
    /// through its life the particle is.
    #[must_use]
    pub fn life_fraction(&self) -> Fx {
        checked_div(self.age, self.lifetime).map_or(Fx::ONE, |t| t.clamp(Fx::ZERO, Fx::ONE))
    }

    /// Whether the particle is still alive (`age < lifetime`).
    #[must_use]
    pub fn is_alive(&self) -> bool {
        self.age < self.lifetime
    }
}
