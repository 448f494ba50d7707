//! [`Cylinder`]: lecture 11, "Intersection calculations: Cylinders".

use super::exact::{narrow_wide, ratio};
use super::range::{check_point, check_radius};
use super::{Aabb, Crossing, Ray};
use crate::math::inv_sqrt::{normalize, normalize_and_length};
use crate::math::wide::isqrt_u128;
use crate::math::{Fx, Vec3};
use crate::Error;

/// An open cylinder (no end caps) of radius `r` around the segment
/// `p1 p2`: the points `p1 + alpha (p2 - p1) + q` with `0 <= alpha <= 1`,
/// `q . (p2 - p1) = 0` and `|q| = r`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct Cylinder {
    p1: Vec3,
    p2: Vec3,
    radius: Fx,
    axis: Vec3,
    length: Fx,
}

impl Cylinder {
    /// A cylinder, checked against the [scene range](super::range);
    /// [`Error::OutOfRange`] also for `p1 = p2`.
    pub fn new(p1: Vec3, p2: Vec3, radius: Fx) -> Result<Self, Error> {
        check_point(p1)?;
        check_point(p2)?;
        check_radius(radius)?;
        let (axis, length) = normalize_and_length(p2 - p1).ok_or(Error::OutOfRange)?;
        Ok(Self { p1, p2, radius, axis, length })
    }

    /// The first end point of the axis.
    #[must_use]
    pub fn p1(&self) -> Vec3 {
        self.p1
    }

    /// The second end point of the axis.
    #[must_use]
    pub fn p2(&self) -> Vec3 {
        self.p2
    }

    /// The radius.
    #[must_use]
    pub fn radius(&self) -> Fx {
        self.radius
    }

    /// The nearest crossing with `t_min < mu < t_max`.
    ///
    /// With the unit axis `a`, `w = p_0 - p1`, the lecture's
    /// `q = w + mu d - ((w + mu d) . a) a` and `q . q = r^2` give
    /// `A mu^2 + 2 B mu + C = 0` with `A = 1 - (d . a)^2`,
    /// `B = w . d - (w . a)(d . a)`, `C = w . w - (w . a)^2 - r^2`. For each
    /// root `mu_1 <= mu_2` the end-point parameter (in length units)
    /// `alpha L = w . a + mu (d . a)` must lie in `[0, L]`: a valid `mu_1` is
    /// a hit on the outside surface, otherwise a valid `mu_2` is one on the
    /// inside surface (seen through an open end, or from inside).
    #[must_use]
    pub fn intersect(&self, ray: &Ray, t_min: Fx, t_max: Fx) -> Option<Crossing> {
        let w = ray.origin - self.p1;
        // In i128 (32.32): exact within the scene extent, where every term
        // is below 2^58; for an origin far outside it (saturated wide
        // values) the products are checked and an overflow is a miss.
        let m = |a: i64, b: i64| (a as i128 * b as i128) >> 32;
        let da = ray.dir.dot_wide(self.axis);
        let wa = w.dot_wide(self.axis);
        let r = self.radius.to_bits() as i128;
        let a = ray.dir.length_squared_wide() as i128 - m(da, da);
        let b = w.dot_wide(ray.dir) as i128 - m(wa, da);
        let c = w.length_squared_wide() as i128 - m(wa, wa) - r * r;
        if a <= 0 {
            return None; // parallel to the axis: never crosses the side
        }
        let disc = b.checked_mul(b)?.checked_sub(a.checked_mul(c)?)?;
        if disc < 0 {
            return None;
        }
        let s = isqrt_u128(disc as u128) as i128;
        let len = (self.length.to_bits() as i128) << 16;
        let try_root = |num: i128| -> Option<Fx> {
            let t = ratio(num, a)?;
            let along = wa as i128 + ((t.to_bits() as i128 * da as i128) >> 16);
            (t > t_min && t < t_max && (0..=len).contains(&along)).then_some(t)
        };
        let (t, front) = match try_root(-b - s) {
            Some(t) => (t, true),
            None => (try_root(-b + s)?, false),
        };
        let p = ray.at(t) - self.p1;
        let along = narrow_wide(p.dot_wide(self.axis));
        let normal = normalize(p - self.axis * along).unwrap_or(Vec3::Y);
        // A hit on the inside surface is reached from inside: its outward
        // normal faces away from the ray.
        Some(Crossing { t, normal, front: front && c > 0 })
    }

    /// A bounding box (the end points grown by the radius).
    #[must_use]
    pub fn bounds(&self) -> Aabb {
        Aabb::from_corners(self.p1, self.p2).expanded(self.radius)
    }
}
