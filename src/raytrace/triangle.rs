//! [`Triangle`]: the algorithm of Möller and Trumbore (lecture 11,
//! "Intersection calculations: Triangles"), in exact integer arithmetic.

use super::exact::{cross_wide, dot_mixed, ratio, WideVec3};
use super::range::check_point;
use super::{Aabb, Crossing, Ray};
use crate::math::inv_sqrt::normalize;
use crate::math::{Fx, Vec3};
use crate::Error;

/// A triangle `v1 v2 v3`; its front side is the one it is counter-clockwise
/// from (normal `(v2 - v1) x (v3 - v1)`). Both sides are hit (refraction
/// needs the back), [`Crossing::front`] tells them apart.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct Triangle {
    /// The vertices.
    pub v: [Vec3; 3],
}

/// The unit vector along an exact 32.32 vector, or `None` for zero: the
/// components are shifted down together until they fit 16.16 raw values
/// (a common scale does not change the direction), then normalised.
#[must_use]
pub fn normalize_wide(w: &WideVec3) -> Option<Vec3> {
    let m = w.iter().map(|c| c.unsigned_abs()).max()?;
    let shift = (64 - m.leading_zeros()).saturating_sub(30);
    let c = |v: i64| Fx::from_bits((v >> shift) as i32);
    normalize(Vec3::new(c(w[0]), c(w[1]), c(w[2])))
}

impl Triangle {
    /// A triangle, checked against the [scene range](super::range).
    pub fn new(v1: Vec3, v2: Vec3, v3: Vec3) -> Result<Self, Error> {
        for p in [v1, v2, v3] {
            check_point(p)?;
        }
        Ok(Self { v: [v1, v2, v3] })
    }

    /// The crossing with `t_min < mu < t_max`, with the barycentric
    /// coordinates `(u, v)` of the hit (weights of `v2` and `v3`).
    ///
    /// Möller–Trumbore: `e1 = v2 - v1`, `e2 = v3 - v1`, `p = d x e2`,
    /// `det = e1 . p`, `s = p_0 - v1`, `u = (s . p) / det`, `q = s x e1`,
    /// `v = (d . q) / det`, `mu = (e2 . q) / det`. Here `p` and `q` are exact
    /// 32.32 vectors and the numerators exact 16.48 integers, so the inside
    /// tests `0 <= u`, `0 <= v`, `u + v <= 1` compare integers without
    /// dividing (multiplied through by `det`): a ray through an edge shared
    /// by two triangles hits at least one of them. Only `mu`, `u` and `v`
    /// of an accepted hit are divided out. `det = 0` (a ray in the plane of
    /// the triangle, or a degenerate triangle) is no hit.
    #[must_use]
    pub fn intersect_uv(&self, ray: &Ray, t_min: Fx, t_max: Fx) -> Option<(Crossing, Fx, Fx)> {
        let [v1, v2, v3] = self.v;
        let (e1, e2) = (v2 - v1, v3 - v1);
        let p = cross_wide(ray.dir, e2);
        let det = dot_mixed(e1, &p);
        if det == 0 {
            return None;
        }
        let s = ray.origin - v1;
        let q = cross_wide(s, e1);
        // Multiply every numerator by sign(det) so the tests read as for det > 0.
        let sign = det.signum();
        let det_abs = det.abs();
        let u = dot_mixed(s, &p) * sign;
        if u < 0 || u > det_abs {
            return None;
        }
        let v = dot_mixed(ray.dir, &q) * sign;
        if v < 0 || u + v > det_abs {
            return None;
        }
        let t_num = dot_mixed(e2, &q) * sign;
        // t_min < t_num / det < t_max, with t in 16.16 and numerators in 16.48.
        if t_num <= ((t_min.to_bits() as i128) * det_abs) >> 16 || t_num >= (t_max.to_bits() as i128 * det_abs) >> 16 {
            return None;
        }
        let t = ratio(t_num, det_abs)?;
        let normal = normalize_wide(&cross_wide(e1, e2)).unwrap_or(Vec3::Y);
        let crossing = Crossing { t, normal, front: det > 0 };
        Some((crossing, ratio(u, det_abs)?, ratio(v, det_abs)?))
    }

    /// [`intersect_uv`](Self::intersect_uv) without the barycentric coordinates.
    #[must_use]
    pub fn intersect(&self, ray: &Ray, t_min: Fx, t_max: Fx) -> Option<Crossing> {
        self.intersect_uv(ray, t_min, t_max).map(|(c, _, _)| c)
    }

    /// The bounding box.
    #[must_use]
    pub fn bounds(&self) -> Aabb {
        Aabb::of_points(&self.v)
    }
}
