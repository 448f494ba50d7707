//! [`CoonsPatch`]: the surface that linearly interpolates four boundary
//! curves (lecture 13).

use super::patch::Patch;
use crate::geometry::curves::affine::{narrow, param, scale, wide};
use crate::geometry::curves::Curve;
use crate::math::{DVec3, Fx, Fx64, Vec3};

/// The Coons patch of four boundary curves (lecture 13):
///
/// ```text
/// P(mu, nu) = P(mu, 0)(1 - nu) + P(mu, 1) nu + P(0, nu)(1 - mu) + P(1, nu) mu
///           - P(0, 1)(1 - mu) nu - P(1, 0) mu (1 - nu)
///           - P(0, 0)(1 - mu)(1 - nu) - P(1, 1) mu nu
/// ```
///
/// The curves must meet at the corners: `mu0(0) = nu0(0) = P(0, 0)`,
/// `mu0(1) = nu1(0) = P(1, 0)`, `mu1(0) = nu0(1) = P(0, 1)` and
/// `mu1(1) = nu1(1) = P(1, 1)`; the corners are read from the `mu` curves.
/// The patch then reproduces each boundary curve exactly on its edge.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct CoonsPatch<A, B, C, D> {
    /// `P(mu, 0)`.
    pub mu0: A,
    /// `P(mu, 1)`.
    pub mu1: B,
    /// `P(0, nu)`.
    pub nu0: C,
    /// `P(1, nu)`.
    pub nu1: D,
}

impl<A: Curve, B: Curve, C: Curve, D: Curve> CoonsPatch<A, B, C, D> {
    /// The patch of the four boundary curves.
    #[must_use]
    pub const fn new(mu0: A, mu1: B, nu0: C, nu1: D) -> Self {
        Self { mu0, mu1, nu0, nu1 }
    }

    /// The corners `[P(0,0), P(0,1), P(1,0), P(1,1)]`.
    #[must_use]
    pub fn corners(&self) -> [Vec3; 4] {
        [self.mu0.point(Fx::ZERO), self.mu1.point(Fx::ZERO), self.mu0.point(Fx::ONE), self.mu1.point(Fx::ONE)]
    }

    /// The blend of eight terms with weights in 32.32 (one rounding each).
    fn blend(terms: [(Vec3, Fx64); 8]) -> Vec3 {
        narrow(terms.iter().fold(DVec3::ZERO, |acc, (p, w)| acc + scale(wide(*p), *w)))
    }
}

impl<A: Curve, B: Curve, C: Curve, D: Curve> Patch for CoonsPatch<A, B, C, D> {
    fn point(&self, mu: Fx, nu: Fx) -> Vec3 {
        let (m, n) = (param(mu), param(nu));
        let (m1, n1) = (Fx64::ONE - m, Fx64::ONE - n);
        let mul = crate::geometry::curves::affine::mul;
        let [p00, p01, p10, p11] = self.corners();
        Self::blend([
            (self.mu0.point(mu), n1),
            (self.mu1.point(mu), n),
            (self.nu0.point(nu), m1),
            (self.nu1.point(nu), m),
            (p01, -mul(m1, n)),
            (p10, -mul(m, n1)),
            (p00, -mul(m1, n1)),
            (p11, -mul(m, n)),
        ])
    }

    fn partials(&self, mu: Fx, nu: Fx) -> (Vec3, Vec3) {
        let (m, n) = (param(mu), param(nu));
        let (m1, n1) = (Fx64::ONE - m, Fx64::ONE - n);
        let [p00, p01, p10, p11] = self.corners();
        let one = Fx64::ONE;
        // d/dmu of each term of the blend.
        let du = Self::blend([
            (self.mu0.tangent(mu), n1),
            (self.mu1.tangent(mu), n),
            (self.nu0.point(nu), -one),
            (self.nu1.point(nu), one),
            (p01, n),
            (p10, -n1),
            (p00, n1),
            (p11, -n),
        ]);
        let dv = Self::blend([
            (self.mu0.point(mu), -one),
            (self.mu1.point(mu), one),
            (self.nu0.tangent(nu), m1),
            (self.nu1.tangent(nu), m),
            (p01, -m1),
            (p10, m),
            (p00, m1),
            (p11, -m),
        ]);
        (du, dv)
    }
}
