//! [`DiffuseRamp`]: a step function applied to each light's `n . l`
//! before it scales `k_d` — the hook toon (cel) shading plugs into
//! (lecture 15, non-photorealistic rendering; see
//! `effects::npr::toon`).

use crate::math::Fx;
use crate::Error;

/// Most steps a ramp holds.
pub const MAX_RAMP_STEPS: usize = 8;

/// A piecewise-constant map of the diffuse cosine: `n . l` in `(0, 1]`
/// becomes the level of the last step whose threshold it reaches (steps
/// in increasing threshold order), or 0 below the first threshold.
///
/// With no ramp (`Lights::ramp` is `None`) the cosine is used as it is
/// (Lambert). Thresholds are in `[0, 1]`, levels in `[0, 4]` (above 1
/// brightens; the bound keeps the model's products inside `i64`).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub struct DiffuseRamp {
    thresholds: [Fx; MAX_RAMP_STEPS],
    levels: [Fx; MAX_RAMP_STEPS],
    len: u8,
}

impl DiffuseRamp {
    /// An empty ramp (every cosine maps to 0).
    #[must_use]
    pub const fn new() -> Self {
        Self { thresholds: [Fx::ZERO; MAX_RAMP_STEPS], levels: [Fx::ZERO; MAX_RAMP_STEPS], len: 0 }
    }

    /// Adds a step: from `threshold` on, the level is `level`.
    /// [`Error::CapacityExceeded`] past [`MAX_RAMP_STEPS`],
    /// [`Error::OutOfRange`] if `threshold` is below the previous one or
    /// `level` outside `[0, 4]`.
    pub fn push(&mut self, threshold: Fx, level: Fx) -> Result<(), Error> {
        let n = self.len as usize;
        if n >= MAX_RAMP_STEPS {
            return Err(Error::CapacityExceeded);
        }
        if (n > 0 && threshold < self.thresholds[n - 1]) || level < Fx::ZERO || level > Fx::from_bits(4 << 16) {
            return Err(Error::OutOfRange);
        }
        self.thresholds[n] = threshold;
        self.levels[n] = level;
        self.len += 1;
        Ok(())
    }

    /// The steps as `(threshold, level)` pairs.
    pub fn steps(&self) -> impl Iterator<Item = (Fx, Fx)> + '_ {
        self.thresholds.iter().copied().zip(self.levels.iter().copied()).take(self.len as usize)
    }

    /// The level for the cosine `n_dot_l` given in 32.32 (as the
    /// illumination model holds it), returned in 32.32.
    #[must_use]
    pub fn apply(&self, n_dot_l: i64) -> i64 {
        let mut level = 0i64;
        for (t, l) in self.steps() {
            if n_dot_l >= (t.to_bits() as i64) << 16 {
                level = (l.to_bits() as i64) << 16;
            }
        }
        level
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn steps_in_order_within_range() {
        let mut r = DiffuseRamp::new();
        assert_eq!(r.apply(1 << 32), 0); // empty: every cosine to 0
        r.push(Fx::ZERO, Fx::from_num(0.25)).unwrap();
        r.push(Fx::from_num(0.5), Fx::ONE).unwrap();
        assert_eq!(r.push(Fx::from_num(0.25), Fx::ONE), Err(Error::OutOfRange)); // out of order
        assert_eq!(r.push(Fx::ONE, Fx::from_num(5)), Err(Error::OutOfRange)); // level above 4
        assert_eq!(r.apply(1 << 30), 1 << 30); // 0.25 -> 0.25
        assert_eq!(r.apply((1 << 31) - 1), 1 << 30); // just below 0.5
        assert_eq!(r.apply(1 << 31), 1 << 32); // 0.5 -> 1
        for _ in 2..MAX_RAMP_STEPS {
            r.push(Fx::ONE, Fx::ONE).unwrap();
        }
        assert_eq!(r.push(Fx::ONE, Fx::ONE), Err(Error::CapacityExceeded));
    }
}
