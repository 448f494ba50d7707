//! [`Mesh`]: an indexed triangle mesh in caller memory, intersected
//! triangle by triangle (lecture 11: "surface models — triangle, polygon").

use super::range::check_point;
use super::{Aabb, Geometry, Hit, Ray, Triangle};
use crate::math::inv_sqrt::normalize;
use crate::math::{Fx, Vec3};
use crate::Error;

/// Triangles `positions[i], positions[j], positions[k]` for each
/// `[i, j, k]` in `triangles`, all of one material. With `normals` (one
/// unit vector per position) the shading normal is interpolated from the
/// vertex normals by the barycentric coordinates of the hit (smooth
/// shading); without them it is the face normal.
#[derive(Clone, Copy, Debug)]
pub struct Mesh<'a> {
    positions: &'a [Vec3],
    normals: Option<&'a [Vec3]>,
    triangles: &'a [[u16; 3]],
    material: u16,
    bounds: Aabb,
}

impl<'a> Mesh<'a> {
    /// A mesh over caller slices. Errors: [`Error::IndexOutOfBounds`] for
    /// an index past `positions`, [`Error::BufferSize`] when `normals` has
    /// a different length from `positions`, [`Error::OutOfRange`] for a
    /// position outside the [scene range](super::range).
    pub fn new(
        positions: &'a [Vec3],
        normals: Option<&'a [Vec3]>,
        triangles: &'a [[u16; 3]],
        material: u16,
    ) -> Result<Self, Error> {
        if let Some(n) = normals {
            if n.len() != positions.len() {
                return Err(Error::BufferSize { expected: positions.len(), actual: n.len() });
            }
        }
        if let Some(&bad) = triangles.as_flattened().iter().find(|&&i| i as usize >= positions.len()) {
            return Err(Error::IndexOutOfBounds { index: bad as usize, len: positions.len() });
        }
        for &p in positions {
            check_point(p)?;
        }
        Ok(Self { positions, normals, triangles, material, bounds: Aabb::of_points(positions) })
    }

    /// The bounding box of all positions.
    #[must_use]
    pub fn bounding_box(&self) -> Aabb {
        self.bounds
    }

    /// Triangle `i`, or `None` past the end.
    #[must_use]
    pub fn triangle(&self, i: usize) -> Option<Triangle> {
        let t = self.triangles.get(i)?;
        let p = |k: u16| self.positions.get(k as usize).copied();
        Some(Triangle { v: [p(t[0])?, p(t[1])?, p(t[2])?] })
    }
}

impl Geometry for Mesh<'_> {
    fn len(&self) -> usize {
        self.triangles.len()
    }

    fn bounds(&self, i: usize) -> Option<Aabb> {
        Some(self.triangle(i)?.bounds())
    }

    fn intersect(&self, i: usize, ray: &Ray, t_min: Fx, t_max: Fx) -> Option<Hit> {
        let (c, u, v) = self.triangle(i)?.intersect_uv(ray, t_min, t_max)?;
        let mut normal = c.normal;
        if let (Some(ns), Some(t)) = (self.normals, self.triangles.get(i)) {
            let n = |k: u16| ns.get(k as usize).copied().unwrap_or(c.normal);
            let w = Fx::ONE - u - v;
            let smooth = n(t[0]) * w + n(t[1]) * u + n(t[2]) * v;
            // The shading normal stays on the face normal's side.
            if let Some(s) = normalize(smooth).filter(|s| s.dot_wide(c.normal) > 0) {
                normal = s;
            }
        }
        Some(Hit { t: c.t, point: ray.at(c.t), normal, front: c.front, item: i as u32, material: self.material })
    }
}
