//! [`Aabb`]: axis-aligned bounding boxes, the conservative bounding regions
//! of lecture 11 ("first check for an intersection with a conservative
//! bounding region: early reject").

use super::Ray;
use crate::math::fixed_point::saturate_i32;
use crate::math::{Fx, Vec3};

/// An axis-aligned box `min <= p <= max` (inclusive).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct Aabb {
    /// The lowest corner.
    pub min: Vec3,
    /// The highest corner.
    pub max: Vec3,
}

fn vmin(a: Vec3, b: Vec3) -> Vec3 {
    Vec3::new(a.x.min(b.x), a.y.min(b.y), a.z.min(b.z))
}

fn vmax(a: Vec3, b: Vec3) -> Vec3 {
    Vec3::new(a.x.max(b.x), a.y.max(b.y), a.z.max(b.z))
}

impl Default for Aabb {
    /// The empty box.
    fn default() -> Self {
        Self::EMPTY
    }
}

impl Aabb {
    /// The box holding nothing: `union` with it returns the other box.
    pub const EMPTY: Self =
        Self { min: Vec3::new(Fx::MAX, Fx::MAX, Fx::MAX), max: Vec3::new(Fx::MIN, Fx::MIN, Fx::MIN) };

    /// The box spanned by two corners (in any order).
    #[must_use]
    pub fn from_corners(a: Vec3, b: Vec3) -> Self {
        Self { min: vmin(a, b), max: vmax(a, b) }
    }

    /// The smallest box holding `points` ([`EMPTY`](Self::EMPTY) for none).
    #[must_use]
    pub fn of_points(points: &[Vec3]) -> Self {
        points.iter().fold(Self::EMPTY, |b, &p| b.with_point(p))
    }

    /// This box grown to hold `p`.
    #[must_use]
    pub fn with_point(self, p: Vec3) -> Self {
        Self { min: vmin(self.min, p), max: vmax(self.max, p) }
    }

    /// The smallest box holding both.
    #[must_use]
    pub fn union(self, o: Self) -> Self {
        Self { min: vmin(self.min, o.min), max: vmax(self.max, o.max) }
    }

    /// This box grown by `d` on every side (saturating).
    #[must_use]
    pub fn expanded(self, d: Fx) -> Self {
        let e = Vec3::new(d, d, d);
        Self { min: self.min - e, max: self.max + e }
    }

    /// Whether the boxes share a point (touching counts).
    #[must_use]
    pub fn overlaps(&self, o: &Self) -> bool {
        self.min.x <= o.max.x
            && o.min.x <= self.max.x
            && self.min.y <= o.max.y
            && o.min.y <= self.max.y
            && self.min.z <= o.max.z
            && o.min.z <= self.max.z
    }

    /// Whether the box holds no point.
    #[must_use]
    pub fn is_empty(&self) -> bool {
        self.min.x > self.max.x || self.min.y > self.max.y || self.min.z > self.max.z
    }

    /// The centre.
    #[must_use]
    pub fn centre(&self) -> Vec3 {
        let h = |a: Fx, b: Fx| Fx::from_bits(((a.to_bits() as i64 + b.to_bits() as i64) >> 1) as i32);
        Vec3::new(h(self.min.x, self.max.x), h(self.min.y, self.max.y), h(self.min.z, self.max.z))
    }

    /// The slab test: the range `(t_enter, t_exit)` of ray parameters inside
    /// the box, clipped to `[t_min, t_max]`, or `None` when the ray misses
    /// it there. Each slab costs two multiplications by the ray's stored
    /// `1 / d` (no division); parameters are rounded outward, so a ray
    /// through the box is never rejected.
    #[must_use]
    pub fn clip(&self, ray: &Ray, t_min: Fx, t_max: Fx) -> Option<(Fx, Fx)> {
        let (mut lo, mut hi) = (t_min.to_bits() as i64, t_max.to_bits() as i64);
        let inv = ray.inverse_direction();
        let o = ray.origin.to_array();
        let (mn, mx) = (self.min.to_array(), self.max.to_array());
        for a in 0..3 {
            match inv[a] {
                None => {
                    if o[a] < mn[a] || o[a] > mx[a] {
                        return None;
                    }
                }
                Some(inv) => {
                    // (plane - o) 16.16 times 1/d 32.32: 48 fractional bits.
                    let t = |plane: Fx, up: bool| -> i64 {
                        let p = (plane.to_bits() as i128 - o[a].to_bits() as i128) * inv as i128;
                        let v = if up { (p + (1 << 32) - 1) >> 32 } else { p >> 32 };
                        v.clamp(i64::MIN as i128, i64::MAX as i128) as i64
                    };
                    let (near, far) = if inv > 0 { (mn[a], mx[a]) } else { (mx[a], mn[a]) };
                    lo = lo.max(t(near, false));
                    hi = hi.min(t(far, true));
                    if lo > hi {
                        return None;
                    }
                }
            }
        }
        Some((Fx::from_bits(saturate_i32(lo)), Fx::from_bits(saturate_i32(hi))))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::math::fx;

    #[test]
    fn slab_test() {
        let b = Aabb::from_corners(Vec3::from_f32(1.0, 1.0, 1.0), Vec3::from_f32(-1.0, -1.0, -1.0));
        let r = Ray::new(Vec3::from_f32(0.0, 0.0, 5.0), Vec3::NEG_Z).unwrap();
        assert_eq!(b.clip(&r, Fx::ZERO, fx(100.0)), Some((fx(4.0), fx(6.0))));
        assert_eq!(b.clip(&r, Fx::ZERO, fx(3.0)), None);
        let miss = Ray::new(Vec3::from_f32(2.0, 0.0, 5.0), Vec3::NEG_Z).unwrap();
        assert_eq!(b.clip(&miss, Fx::ZERO, fx(100.0)), None);
        let diag = Ray::new(Vec3::from_f32(-3.0, -3.0, 0.0), Vec3::from_f32(1.0, 1.0, 0.0)).unwrap();
        let (a, e) = b.clip(&diag, Fx::ZERO, fx(100.0)).unwrap();
        assert!(
            (a.to_num::<f64>() - 2.0 * 2f64.sqrt()).abs() < 1e-3
                && (e.to_num::<f64>() - 4.0 * 2f64.sqrt()).abs() < 1e-3
        );
        assert!(Aabb::EMPTY.is_empty() && Aabb::EMPTY.union(b) == b);
        assert_eq!(b.centre(), Vec3::ZERO);
    }
}
