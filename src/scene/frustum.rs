//! [`Frustum`]: the six planes of the view volume in world space, for
//! culling whole objects by their bounding spheres before any vertex is
//! shaded.

use crate::geometry::BoundingSphere;
use crate::math::fixed_point::round_shift_i128;
use crate::math::wide::{div_shift_round, isqrt_u128, saturate_i64, DVec3, DVec4, Fx64, FX64_FRAC_BITS};
use crate::math::Mat4;

/// One plane `n . p + d >= 0` (inside) with `|n| = 1`, in 32.32.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
struct Plane {
    n: DVec3,
    d: Fx64,
}

/// The view volume of a projection-times-view matrix as six normalised
/// world-space planes.
///
/// For `M = P V` with rows `r0..r3`, a world point `p` is inside OpenGL's
/// clip volume when `-w <= x, y, z <= w`, i.e. when each of
/// `(r3 + r0) . p`, `(r3 - r0) . p`, `(r3 + r1) . p`, `(r3 - r1) . p`,
/// `(r3 + r2) . p`, `(r3 - r2) . p` is `>= 0` (with `p = (x, y, z, 1)`):
/// the rows combine into the plane equations of lecture 3. Each plane is
/// divided by the length of its normal so that `n . c + d` is the signed
/// distance of a sphere's centre. For zero-to-one clip space the near
/// plane `r3 + r2` is conservative (it keeps `-w <= z < 0` too).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct Frustum {
    planes: [Plane; 6],
    len: usize,
}

impl Frustum {
    /// The frustum of `clip_from_world = projection * view`. Planes whose
    /// normal is zero (a degenerate matrix) are left out.
    #[must_use]
    pub fn from_matrix(clip_from_world: &Mat4) -> Self {
        let r = [0, 1, 2, 3].map(|i| clip_from_world.row(i));
        let add = |a: DVec4, b: DVec4, s: i64| {
            let c = |x: Fx64, y: Fx64| Fx64::from_bits(x.to_bits().saturating_add(y.to_bits().saturating_mul(s)));
            DVec4::new(c(a.x, b.x), c(a.y, b.y), c(a.z, b.z), c(a.w, b.w))
        };
        let raw = [
            add(r[3], r[0], 1),
            add(r[3], r[0], -1),
            add(r[3], r[1], 1),
            add(r[3], r[1], -1),
            add(r[3], r[2], 1),
            add(r[3], r[2], -1),
        ];
        let mut planes = [Plane { n: DVec3::ZERO, d: Fx64::ZERO }; 6];
        let mut len = 0;
        for h in raw {
            let n = DVec3::new(h.x, h.y, h.z);
            // |n| in 32.32 (dot_wide has 64 fractional bits).
            let l = isqrt_u128(n.dot_wide(n).unsigned_abs()) as i128;
            if l == 0 {
                continue;
            }
            let q = |v: Fx64| {
                Fx64::from_bits(saturate_i64(div_shift_round(v.to_bits() as i128, l, FX64_FRAC_BITS).unwrap_or(0)))
            };
            planes[len] = Plane { n: DVec3::new(q(h.x), q(h.y), q(h.z)), d: q(h.w) };
            len += 1;
        }
        Self { planes, len }
    }

    /// Whether the world-space sphere (centre in 32.32, radius in units of
    /// `2^-32`) lies wholly outside one plane.
    #[must_use]
    pub fn culls(&self, centre: DVec3, radius: i128) -> bool {
        self.planes[..self.len].iter().any(|p| {
            let dist = round_shift_i128(p.n.dot_wide(centre), FX64_FRAC_BITS) + p.d.to_bits() as i128;
            dist < -radius
        })
    }

    /// Whether a model-space bounding sphere placed by `world` lies wholly
    /// outside the frustum. The radius grows by the largest scale of
    /// `world` (the longest image of an axis, rounded up), so the test is
    /// conservative for any affine `world`.
    #[must_use]
    pub fn culls_sphere(&self, world: &Mat4, sphere: &BoundingSphere) -> bool {
        let (c, r) = world_sphere(world, sphere);
        self.culls(c, r)
    }
}

/// A model-space sphere under an affine `world`: centre in 32.32, radius in
/// units of `2^-32` (rounded up).
pub(crate) fn world_sphere(world: &Mat4, sphere: &BoundingSphere) -> (DVec3, i128) {
    let c = world.transform_point(sphere.centre);
    let axis = |k: usize| {
        let v = world.cols[k];
        let v = DVec3::new(v.x, v.y, v.z);
        isqrt_u128(v.dot_wide(v).unsigned_abs()) + 1
    };
    let scale = axis(0).max(axis(1)).max(axis(2)) as i128; // 32.32
                                                           // radius (16.16 raw) * scale (32.32 raw) has 48 fractional bits.
    let r = (sphere.radius.to_bits().max(0) as i128 * scale + 0xffff) >> 16;
    (DVec3::new(c.x, c.y, c.z), r)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::math::{fx, Angle, Vec3};

    #[test]
    fn spheres_in_front_are_kept_behind_and_aside_culled() {
        let p = Mat4::try_perspective_rh_gl(Angle::from_degrees(fx(90.0)), Fx64::ONE, fx(1.0), fx(100.0)).unwrap();
        let v = Mat4::try_look_at_rh(Vec3::ZERO, Vec3::NEG_Z, Vec3::Y).unwrap();
        let f = Frustum::from_matrix(&(p * v));
        assert_eq!(f.len, 6);
        let s = |x: f32, y: f32, z: f32, r: f32| BoundingSphere { centre: Vec3::from_f32(x, y, z), radius: fx(r) };
        let culls = |sph: BoundingSphere| f.culls_sphere(&Mat4::IDENTITY, &sph);
        assert!(!culls(s(0.0, 0.0, -10.0, 1.0)));
        assert!(culls(s(0.0, 0.0, 10.0, 1.0))); // behind
        assert!(culls(s(0.0, 0.0, -0.2, 0.5))); // before the near plane
        assert!(!culls(s(0.0, 0.0, -0.2, 0.9))); // reaching past it
        assert!(culls(s(0.0, 0.0, -200.0, 50.0))); // past the far plane
                                                   // 90 degrees: the side planes are x = +-z. At z = -10, x = 12
                                                   // is 2/sqrt 2 = 1.41 outside.
        assert!(culls(s(12.0, 0.0, -10.0, 1.4)));
        assert!(!culls(s(12.0, 0.0, -10.0, 1.5)));
        assert!(!culls(s(0.0, -12.0, -10.0, 1.5)) && culls(s(0.0, -12.0, -10.0, 1.4)));
        // A scaled instance: radius 1 scaled by 3 reaches back in.
        let world =
            Mat4::from_translation(Vec3::from_f32(14.0, 0.0, -10.0)) * Mat4::from_scale(Vec3::from_f32(3.0, 1.0, 1.0));
        assert!(!f.culls_sphere(&world, &s(0.0, 0.0, 0.0, 1.0)));
        assert!(f.culls_sphere(&Mat4::from_translation(Vec3::from_f32(14.0, 0.0, -10.0)), &s(0.0, 0.0, 0.0, 1.0)));
        assert_eq!(Frustum::from_matrix(&Mat4::ZERO).len, 0);
    }
}
