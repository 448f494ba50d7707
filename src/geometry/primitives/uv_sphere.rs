//! [`UvSphere`]: a sphere as a latitude–longitude patch.

use super::angle::{sin_cos_of, PI_WIDE, TAU_WIDE};
use crate::geometry::curves::affine::{mul, narrow};
use crate::geometry::mesh::VertexIndex;
use crate::geometry::mesh_writer::{MeshSize, MeshWriter};
use crate::geometry::surfaces::{polygonise, polygonised_size, Patch};
use crate::math::wide::widen;
use crate::math::{DVec3, Fx, Vec3};
use crate::Error;

/// A sphere of `radius` about the origin, poles on the y axis:
/// `P(mu, nu) = r (sin theta cos phi, cos theta, sin theta sin phi)` with
/// `phi = 2 pi mu` and `theta = pi nu` (0 at +y), the layout of the
/// benchmark sphere (`crate::scenes::sphere`). Normals are exact radial
/// directions.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct UvSphere {
    /// The radius.
    pub radius: Fx,
}

impl UvSphere {
    fn frame(mu: Fx, nu: Fx) -> (DVec3, DVec3, DVec3) {
        let (sp, cp) = sin_cos_of(mu, TAU_WIDE);
        let (st, ct) = sin_cos_of(nu, PI_WIDE);
        let dir = DVec3::new(mul(st, cp), ct, mul(st, sp));
        // d/dphi and d/dtheta of the unit direction.
        let dphi = DVec3::new(-mul(st, sp), crate::math::Fx64::ZERO, mul(st, cp));
        let dtheta = DVec3::new(mul(ct, cp), -st, mul(ct, sp));
        (dir, dphi, dtheta)
    }
}

impl Patch for UvSphere {
    fn point(&self, mu: Fx, nu: Fx) -> Vec3 {
        let (d, _, _) = Self::frame(mu, nu);
        narrow(crate::geometry::curves::affine::scale(d, widen(self.radius)))
    }

    fn partials(&self, mu: Fx, nu: Fx) -> (Vec3, Vec3) {
        let (_, dphi, dtheta) = Self::frame(mu, nu);
        let r = widen(self.radius);
        let s = crate::geometry::curves::affine::scale;
        (narrow(s(dphi, mul(r, TAU_WIDE))), narrow(s(dtheta, mul(r, PI_WIDE))))
    }

    fn normal(&self, mu: Fx, nu: Fx) -> Option<Vec3> {
        Some(narrow(Self::frame(mu, nu).0))
    }
}

/// The room [`uv_sphere`] needs.
#[must_use]
pub const fn uv_sphere_size(slices: usize, stacks: usize) -> MeshSize {
    polygonised_size(slices, stacks)
}

/// A UV sphere of `slices` x `stacks` quads; the pole rows make one
/// triangle per quad. With 32 x 32 this is the benchmark topology: 1089
/// vertices, 1984 triangles.
pub fn uv_sphere<I: VertexIndex>(
    radius: Fx,
    slices: usize,
    stacks: usize,
    out: &mut MeshWriter<'_, I>,
) -> Result<MeshSize, Error> {
    polygonise(&UvSphere { radius }, slices, stacks, out)
}
