//! [`ParticleSystem`]: a pool, an emitter, an integrator and a clock — the
//! particle system of lecture 15 ("the particle system handles
//! initializing, updating, randomness, rendering").

use super::{Emitter, Force, Integrator, ParticlePool, PlaneCollider};
use crate::math::fixed_point::mul;
use crate::math::{Fx, Vec3};
use crate::raytrace::Rng;

/// What one [`ParticleSystem::step`] did.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub struct StepStats {
    /// Particles born.
    pub born: u32,
    /// Particles that reached their lifetime and were removed.
    pub died: u32,
    /// Births refused because the pool was full.
    pub refused: u32,
    /// Collisions resolved.
    pub collisions: u32,
}

/// A particle system of at most `N` particles: `40 N` bytes plus about
/// 100 bytes of state, all inline (e.g. 40 KiB for 1000 particles).
///
/// All particles share the emitter, the forces, the colliders and the
/// integrator; each moves independently. The same seed, parameters and
/// step sizes give the same particles, bit for bit, on every target.
#[derive(Clone, Debug)]
pub struct ParticleSystem<const N: usize> {
    /// The live particles.
    pub pool: ParticlePool<N>,
    /// Where particles are born.
    pub emitter: Emitter,
    /// Euler or RK4.
    pub integrator: Integrator,
    rng: Rng,
    time: Fx,
    owed: Fx,
}

impl<const N: usize> ParticleSystem<N> {
    /// An empty system; `seed` fixes every random choice.
    #[must_use]
    pub const fn new(emitter: Emitter, integrator: Integrator, seed: u64) -> Self {
        Self { pool: ParticlePool::new(), emitter, integrator, rng: Rng::new(seed), time: Fx::ZERO, owed: Fx::ZERO }
    }

    /// The simulated time so far.
    #[must_use]
    pub const fn time(&self) -> Fx {
        self.time
    }

    /// Advances the system by `h` (positive): ages every particle and
    /// removes those past their lifetime, integrates `dx/dt = v,
    /// dv/dt = a(x, v, t)` with the chosen scheme (a 6-value state per
    /// particle), resolves collisions with `colliders`, then emits
    /// `rate h` new particles (fractions carried over) at age 0.
    pub fn step(&mut self, h: Fx, force: &impl Force, colliders: &[PlaneCollider]) -> StepStats {
        let mut stats = StepStats::default();
        let h = h.max(Fx::ZERO);
        for p in self.pool.iter_mut() {
            p.age = p.age.saturating_add(h);
        }
        stats.died = self.pool.retire_dead() as u32;
        let t = self.time;
        let field = |s: &[Fx; 6], t: Fx| {
            let (p, v) = (Vec3::new(s[0], s[1], s[2]), Vec3::new(s[3], s[4], s[5]));
            let a = force.acceleration(p, v, t);
            [v.x, v.y, v.z, a.x, a.y, a.z]
        };
        for p in self.pool.iter_mut() {
            let (x, v) = (p.position, p.velocity);
            let s = self.integrator.step(&field, &[x.x, x.y, x.z, v.x, v.y, v.z], t, h);
            p.position = Vec3::new(s[0], s[1], s[2]);
            p.velocity = Vec3::new(s[3], s[4], s[5]);
            for c in colliders {
                stats.collisions += c.collide(p) as u32;
            }
        }
        self.owed = self.owed.saturating_add(mul(self.emitter.rate.max(Fx::ZERO), h));
        let births = self.owed.to_num::<i32>().max(0);
        self.owed -= Fx::from_num(births);
        for _ in 0..births {
            let particle = self.emitter.spawn(&mut self.rng);
            if self.pool.spawn(particle) {
                stats.born += 1;
            } else {
                stats.refused += 1;
            }
        }
        self.time = self.time.saturating_add(h);
        stats
    }
}
