//! [`Torus`]: a ring about the y axis.

use super::angle::{sin_cos_of, TAU_WIDE};
use crate::geometry::curves::affine::{mul, narrow};
use crate::geometry::mesh::VertexIndex;
use crate::geometry::mesh_writer::{MeshSize, MeshWriter};
use crate::geometry::surfaces::{polygonise, polygonised_size, Patch};
use crate::math::wide::widen;
use crate::math::{DVec3, Fx, Vec3};
use crate::Error;

/// `P(mu, nu) = ((R + r cos psi) cos phi, -r sin psi, (R + r cos psi) sin phi)`
/// with `phi = 2 pi mu` around the y axis and `psi = 2 pi nu` around the
/// tube; the normal is `(cos psi cos phi, -sin psi, cos psi sin phi)`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct Torus {
    /// `R`: from the axis to the centre of the tube.
    pub major: Fx,
    /// `r`: the radius of the tube.
    pub minor: Fx,
}

impl Torus {
    fn frame(&self, mu: Fx, nu: Fx) -> (DVec3, DVec3, DVec3, DVec3) {
        let (sp, cp) = sin_cos_of(mu, TAU_WIDE);
        let (ss, cs) = sin_cos_of(nu, TAU_WIDE);
        let (big, r) = (widen(self.major), widen(self.minor));
        let ring = big + mul(r, cs);
        let n = DVec3::new(mul(cs, cp), -ss, mul(cs, sp));
        let p = DVec3::new(mul(ring, cp), -mul(r, ss), mul(ring, sp));
        let k = mul(ring, TAU_WIDE);
        let du = DVec3::new(-mul(k, sp), crate::math::Fx64::ZERO, mul(k, cp));
        let t = mul(r, TAU_WIDE);
        let dv = DVec3::new(-mul(t, mul(ss, cp)), -mul(t, cs), -mul(t, mul(ss, sp)));
        (p, du, dv, n)
    }
}

impl Patch for Torus {
    fn point(&self, mu: Fx, nu: Fx) -> Vec3 {
        narrow(self.frame(mu, nu).0)
    }

    fn partials(&self, mu: Fx, nu: Fx) -> (Vec3, Vec3) {
        let (_, du, dv, _) = self.frame(mu, nu);
        (narrow(du), narrow(dv))
    }

    fn normal(&self, mu: Fx, nu: Fx) -> Option<Vec3> {
        Some(narrow(self.frame(mu, nu).3))
    }
}

/// The room [`torus`] needs.
#[must_use]
pub const fn torus_size(slices: usize, rings: usize) -> MeshSize {
    polygonised_size(slices, rings)
}

/// A torus of `slices` quads around the axis and `rings` around the tube.
pub fn torus<I: VertexIndex>(
    major: Fx,
    minor: Fx,
    slices: usize,
    rings: usize,
    out: &mut MeshWriter<'_, I>,
) -> Result<MeshSize, Error> {
    polygonise(&Torus { major, minor }, slices, rings, out)
}
