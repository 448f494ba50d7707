//! [`Plane`]: lecture 11, "Intersection calculations: Plane".

use super::exact::ratio;
use super::range::{check_point, check_unit};
use super::{Crossing, Ray};
use crate::math::{Fx, Vec3};
use crate::Error;

/// An infinite plane through `point` with unit normal `normal`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct Plane {
    /// `p_1`, a point in the plane.
    pub point: Vec3,
    /// `n`, the unit normal (the front side).
    pub normal: Vec3,
}

impl Plane {
    /// A plane, checked against the [scene range](super::range); `normal`
    /// must be a unit vector.
    pub fn new(point: Vec3, normal: Vec3) -> Result<Self, Error> {
        check_point(point)?;
        check_unit(normal)?;
        Ok(Self { point, normal })
    }

    /// `mu = -((p_0 - p_1) . n) / (d . n)` when `t_min < mu < t_max`; `None`
    /// for a ray parallel to the plane (`d . n = 0`). Both dot products are
    /// exact (32.32) and the quotient is rounded once.
    #[must_use]
    pub fn intersect(&self, ray: &Ray, t_min: Fx, t_max: Fx) -> Option<Crossing> {
        let dn = ray.dir.dot_wide(self.normal);
        let num = -(ray.origin - self.point).dot_wide(self.normal);
        let t = ratio(num as i128, dn as i128)?;
        (t > t_min && t < t_max).then_some(Crossing { t, normal: self.normal, front: dn < 0 })
    }
}
