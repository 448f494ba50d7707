//! [`ParticlePool`]: the bounded set of live particles, births and deaths
//! (lecture 15: "particles are emitted somewhere and die after some time").

use super::Particle;
use core::ops::{Deref, DerefMut};

/// At most `N` live particles, stored inline (no heap): `40 N` bytes plus
/// a length, e.g. 40 KiB for 1024 particles.
///
/// A birth when the pool is full is refused and counted
/// ([`refused`](Self::refused)); deaths swap the last particle into the
/// dead one's place, so the order changes but stays the same on every
/// target. Dereferences to a slice of the live particles.
#[derive(Clone, Debug, Default)]
pub struct ParticlePool<const N: usize> {
    live: heapless::Vec<Particle, N>,
    refused: u32,
}

impl<const N: usize> ParticlePool<N> {
    /// An empty pool.
    #[must_use]
    pub const fn new() -> Self {
        Self { live: heapless::Vec::new(), refused: 0 }
    }

    /// Adds a particle; `false` (and the refusal counted) when `N` are
    /// already alive.
    pub fn spawn(&mut self, p: Particle) -> bool {
        let ok = self.live.push(p).is_ok();
        if !ok {
            self.refused = self.refused.saturating_add(1);
        }
        ok
    }

    /// Removes every particle whose age has reached its lifetime; returns
    /// how many died.
    pub fn retire_dead(&mut self) -> usize {
        let before = self.live.len();
        let mut i = 0;
        while i < self.live.len() {
            if self.live[i].is_alive() {
                i += 1;
            } else {
                self.live.swap_remove(i);
            }
        }
        before - self.live.len()
    }

    /// The capacity `N`.
    #[must_use]
    pub const fn capacity(&self) -> usize {
        N
    }

    /// Births refused because the pool was full, since it was made.
    #[must_use]
    pub const fn refused(&self) -> u32 {
        self.refused
    }

    /// Removes every particle.
    pub fn clear(&mut self) {
        self.live.clear();
    }
}

impl<const N: usize> Deref for ParticlePool<N> {
    type Target = [Particle];
    fn deref(&self) -> &[Particle] {
        &self.live
    }
}

impl<const N: usize> DerefMut for ParticlePool<N> {
    fn deref_mut(&mut self) -> &mut [Particle] {
        &mut self.live
    }
}
