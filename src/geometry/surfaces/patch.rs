//! [`Patch`]: a parametric surface `P(mu, nu)`, `mu, nu` in [0, 1]
//! (lecture 13).

use crate::geometry::normals::{cross_exact, unit_of};
use crate::math::{Fx, Vec3};

/// A parametric surface patch. The corners are at `(0, 0)`, `(0, 1)`,
/// `(1, 0)` and `(1, 1)` (lecture 13's convention).
pub trait Patch {
    /// The point `P(mu, nu)`.
    fn point(&self, mu: Fx, nu: Fx) -> Vec3;

    /// The partial derivatives `(dP/dmu, dP/dnu)` at `(mu, nu)`.
    fn partials(&self, mu: Fx, nu: Fx) -> (Vec3, Vec3);

    /// The unit normal `normalize(dP/dmu x dP/dnu)` at `(mu, nu)`.
    ///
    /// Where the patch is degenerate (a whole edge collapsed to a point, as
    /// at the teapot's lid knob and bottom, so one partial vanishes), the
    /// normal is taken a little way (1/256) towards the middle of the patch,
    /// which is its limit at the collapsed edge. `None` only if that fails
    /// too.
    fn normal(&self, mu: Fx, nu: Fx) -> Option<Vec3> {
        let at = |m: Fx, n: Fx| {
            let (du, dv) = self.partials(m, n);
            unit_of(cross_exact(Vec3::ZERO, du, dv))
        };
        let nudge = |t: Fx| {
            let step = Fx::from_bits(1 << 8);
            if t < Fx::from_num(0.5) {
                t + step
            } else {
                t - step
            }
        };
        at(mu, nu).or_else(|| at(nudge(mu), nu)).or_else(|| at(mu, nudge(nu))).or_else(|| at(nudge(mu), nudge(nu)))
    }
}

impl<P: Patch + ?Sized> Patch for &P {
    fn point(&self, mu: Fx, nu: Fx) -> Vec3 {
        (**self).point(mu, nu)
    }

    fn partials(&self, mu: Fx, nu: Fx) -> (Vec3, Vec3) {
        (**self).partials(mu, nu)
    }
}
