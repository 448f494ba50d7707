//! [`Curve`]: a parametric curve `P(mu)`, `mu` in [0, 1] (lecture 12).

use crate::math::{Fx, Vec3};

/// A parametric curve: `P(mu)` traces the curve as `mu` goes from 0 to 1
/// (lecture 12's convention). Points are 3D; a 2D curve has `z = 0`.
pub trait Curve {
    /// The point `P(mu)`.
    fn point(&self, mu: Fx) -> Vec3;

    /// The derivative `dP/dmu` at `mu` (the tangent, not normalised).
    fn tangent(&self, mu: Fx) -> Vec3;
}

impl<C: Curve + ?Sized> Curve for &C {
    fn point(&self, mu: Fx) -> Vec3 {
        (**self).point(mu)
    }

    fn tangent(&self, mu: Fx) -> Vec3 {
        (**self).tangent(mu)
    }
}
