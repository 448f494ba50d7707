//! [`Sphere`]: the quadratic of lecture 11, "Intersection calculations:
//! Spheres".

use super::exact::narrow_wide;
use super::range::{check_point, check_radius};
use super::{Aabb, Crossing, Ray};
use crate::math::inv_sqrt::normalize;
use crate::math::wide::isqrt_u128;
use crate::math::{Fx, Vec3};
use crate::Error;

/// A sphere `|q - p_s|^2 - r^2 = 0`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct Sphere {
    /// `p_s`, the centre.
    pub centre: Vec3,
    /// `r`, the radius.
    pub radius: Fx,
}

impl Sphere {
    /// A sphere, checked against the [scene range](super::range).
    pub fn new(centre: Vec3, radius: Fx) -> Result<Self, Error> {
        check_point(centre)?;
        check_radius(radius)?;
        Ok(Self { centre, radius })
    }

    /// The two roots `mu_1 <= mu_2` of
    /// `mu^2 + 2 mu (d . dp) + |dp|^2 - r^2 = 0`, `dp = p_0 - p_s`, as
    /// exact-input 32.32 values:
    /// `mu = -d . dp -+ sqrt((d . dp)^2 - |dp|^2 + r^2)` (lecture 11). The
    /// discriminant is formed exactly in 64 fractional bits and its root
    /// truncated, so each root is within 2^-32 of the value for the rounded
    /// inputs. `None` when the ray's line misses the sphere. For an origin
    /// outside the scene extent (see [`range`](super::range)) the wide
    /// values saturate: the roots are then some pair, never a panic.
    #[must_use]
    pub fn roots(&self, ray: &Ray) -> Option<(i64, i64)> {
        let dp = ray.origin - self.centre;
        let b = ray.dir.dot_wide(dp); // d . dp, 32.32
        let r = self.radius.to_bits() as i128;
        // |dp|^2 - r^2, 32.32: below 2^64 in magnitude, so the discriminant
        // (64 fractional bits, b^2 below 2^126) cannot overflow i128.
        let c = dp.length_squared_wide() as i128 - r * r;
        let disc = (b as i128) * (b as i128) - (c << 32);
        if disc < 0 {
            return None;
        }
        // 32 fractional bits; beyond i64 only for origins far outside the extent.
        let s = i64::try_from(isqrt_u128(disc as u128)).unwrap_or(i64::MAX);
        let mb = b.saturating_neg();
        Some((mb.saturating_sub(s), mb.saturating_add(s)))
    }

    /// The nearest crossing with `t_min < mu < t_max`: the entry point `mu_1`
    /// if it is in range, else the exit `mu_2` (the ray starts inside).
    #[must_use]
    pub fn intersect(&self, ray: &Ray, t_min: Fx, t_max: Fx) -> Option<Crossing> {
        let (m1, m2) = self.roots(ray)?;
        let (lo, hi) = ((t_min.to_bits() as i64) << 16, (t_max.to_bits() as i64) << 16);
        let (t, front) = if m1 > lo && m1 < hi {
            (m1, true)
        } else if m2 > lo && m2 < hi {
            (m2, false)
        } else {
            return None;
        };
        let t = narrow_wide(t);
        let normal = normalize(ray.at(t) - self.centre).unwrap_or(Vec3::Y);
        Some(Crossing { t, normal, front })
    }

    /// The bounding box.
    #[must_use]
    pub fn bounds(&self) -> Aabb {
        let r = Vec3::new(self.radius, self.radius, self.radius);
        Aabb { min: self.centre - r, max: self.centre + r }
    }
}
