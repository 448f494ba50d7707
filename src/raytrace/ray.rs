//! [`Ray`]: the parametric line `p(mu) = p_0 + mu d` of lecture 11.

use crate::math::inv_sqrt::normalize;
use crate::math::{Fx, Vec3};

/// A ray `p(mu) = origin + mu dir` (lecture 11, "Rays") with a unit
/// direction, so `mu` is the distance from the origin. Visible hits have
/// `mu > 0`.
///
/// The ray also carries `1 / dir` per component (32.32), computed once, so
/// the slab tests of bounding boxes and the grid walk multiply instead of
/// dividing.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Ray {
    /// `p_0`, the start of the ray.
    pub origin: Vec3,
    /// `d`, a unit vector.
    pub dir: Vec3,
    inv: [Option<i64>; 3],
}

impl Ray {
    /// A ray from `origin` along `direction` (normalised here); `None` for a
    /// zero direction.
    #[must_use]
    pub fn new(origin: Vec3, direction: Vec3) -> Option<Self> {
        Some(Self::from_unit(origin, normalize(direction)?))
    }

    /// A ray whose direction is already a unit vector (not checked).
    #[must_use]
    pub fn from_unit(origin: Vec3, dir: Vec3) -> Self {
        // 1/d in 32.32: d = b / 2^16, so 1/d = 2^48 / b (|b| >= 1: fits i64).
        let inv = dir.to_array().map(|c| {
            let b = c.to_bits() as i64;
            (b != 0).then(|| (1i64 << 48) / b)
        });
        Self { origin, dir, inv }
    }

    /// The point at distance `mu`, `p_0 + mu d`.
    #[inline]
    #[must_use]
    pub fn at(&self, mu: Fx) -> Vec3 {
        self.origin + self.dir * mu
    }

    /// `1 / d` per component in 32.32, `None` where `d` is zero.
    #[inline]
    #[must_use]
    pub fn inverse_direction(&self) -> [Option<i64>; 3] {
        self.inv
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::math::fx;

    #[test]
    fn points_along_the_ray() {
        let r = Ray::new(Vec3::from_f32(1.0, 2.0, 3.0), Vec3::from_f32(0.0, 0.0, -2.0)).unwrap();
        assert_eq!(r.dir, Vec3::NEG_Z);
        assert_eq!(r.at(fx(2.5)), Vec3::from_f32(1.0, 2.0, 0.5));
        assert_eq!(r.inverse_direction(), [None, None, Some(-(1 << 32))]);
        assert_eq!(Ray::new(Vec3::ZERO, Vec3::ZERO), None);
    }
}
