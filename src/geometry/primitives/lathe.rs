//! [`Lathe`]: a line segment swept around the y axis — the side of a
//! cylinder or cone, or a flat disk (an annulus or a full disk).

use super::angle::{sin_cos_of, TAU_WIDE};
use crate::geometry::curves::affine::{mul, narrow, param};
use crate::geometry::surfaces::Patch;
use crate::math::wide::widen;
use crate::math::{DVec3, Fx, Fx64, Vec3};

/// The surface `P(mu, nu) = (rho cos phi, y, rho sin phi)` with
/// `phi = 2 pi mu`, `rho = rho0 + (rho1 - rho0) nu` and
/// `y = y0 + (y1 - y0) nu`.
///
/// Its outside (where `dP/dmu x dP/dnu` points) is away from the axis for a
/// side running downwards (`y1 < y0`), up for a disk with `rho` growing and
/// down for one with `rho` shrinking.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct Lathe {
    /// Distance from the axis at `nu = 0` and `nu = 1`.
    pub rho: (Fx, Fx),
    /// Height at `nu = 0` and `nu = 1`.
    pub y: (Fx, Fx),
}

impl Lathe {
    fn at(&self, nu: Fx) -> (Fx64, Fx64, Fx64, Fx64) {
        let (r0, r1, y0, y1) = (widen(self.rho.0), widen(self.rho.1), widen(self.y.0), widen(self.y.1));
        let t = param(nu);
        // Saturating: nu outside [0, 1] extrapolates without overflow.
        (r0.saturating_add(mul(r1 - r0, t)), y0.saturating_add(mul(y1 - y0, t)), r1 - r0, y1 - y0)
    }
}

impl Patch for Lathe {
    fn point(&self, mu: Fx, nu: Fx) -> Vec3 {
        let (s, c) = sin_cos_of(mu, TAU_WIDE);
        let (rho, y, _, _) = self.at(nu);
        narrow(DVec3::new(mul(rho, c), y, mul(rho, s)))
    }

    fn partials(&self, mu: Fx, nu: Fx) -> (Vec3, Vec3) {
        let (s, c) = sin_cos_of(mu, TAU_WIDE);
        let (rho, _, drho, dy) = self.at(nu);
        let k = mul(rho, TAU_WIDE);
        (narrow(DVec3::new(-mul(k, s), Fx64::ZERO, mul(k, c))), narrow(DVec3::new(mul(drho, c), dy, mul(drho, s))))
    }
}
