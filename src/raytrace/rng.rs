//! [`Rng`]: a small deterministic random number generator for jittered
//! and Monte Carlo sampling.

use crate::math::Fx;

/// A 64-bit xorshift* generator (Marsaglia; Vigna's multiplier): integer
/// only, the same sequence on every target, seeded per pixel and sample so
/// an image does not depend on the order (or the band) pixels are traced in.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Rng {
    state: u64,
}

/// The SplitMix64 finaliser: spreads nearby seeds over the whole state space.
const fn mix(mut z: u64) -> u64 {
    z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
    z ^ (z >> 31)
}

impl Rng {
    /// A generator from a seed (any value; zero is remapped).
    #[must_use]
    pub const fn new(seed: u64) -> Self {
        let s = mix(seed);
        Self { state: if s == 0 { 0x9e37_79b9_7f4a_7c15 } else { s } }
    }

    /// The generator for pixel `(x, y)`, sample `sample` of a frame `seed`.
    #[must_use]
    pub const fn for_pixel(seed: u64, x: i32, y: i32, sample: u32) -> Self {
        let k = (x as u32 as u64) | ((y as u32 as u64) << 32);
        Self::new(mix(seed ^ mix(k)) ^ sample as u64)
    }

    /// The next 32 random bits.
    pub fn next_u32(&mut self) -> u32 {
        let mut x = self.state;
        x ^= x >> 12;
        x ^= x << 25;
        x ^= x >> 27;
        self.state = x;
        (x.wrapping_mul(0x2545_f491_4f6c_dd1d) >> 32) as u32
    }

    /// A uniform value in `[0, 1)` with 16 bits (one [`Fx`] step).
    pub fn unit(&mut self) -> Fx {
        Fx::from_bits((self.next_u32() >> 16) as i32)
    }

    /// A uniform value in `[-1, 1)`.
    pub fn signed_unit(&mut self) -> Fx {
        Fx::from_bits((self.next_u32() >> 15) as i32 - (1 << 16))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn deterministic_and_spread() {
        let mut a = Rng::for_pixel(1, 3, 4, 0);
        let mut b = Rng::for_pixel(1, 3, 4, 0);
        let mut c = Rng::for_pixel(1, 4, 3, 0);
        assert_eq!(a.next_u32(), b.next_u32());
        assert_ne!(a.next_u32(), c.next_u32());
        let mut r = Rng::new(7);
        let mean: i64 = (0..4096).map(|_| r.unit().to_bits() as i64).sum::<i64>() / 4096;
        assert!((mean - 32768).abs() < 2000, "{mean}");
        assert!((0..1000).all(|_| (-Fx::ONE..Fx::ONE).contains(&r.signed_unit())));
    }
}
