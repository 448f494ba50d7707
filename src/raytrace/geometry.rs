//! [`Geometry`]: a scene's intersectable items, as the acceleration
//! structures see them.

use super::{Aabb, Hit, Primitive, Ray};
use crate::math::Fx;

/// A list of items a ray can hit: primitives, the triangles of a mesh, or
/// both ([`Pair`]). Acceleration structures index items by position.
pub trait Geometry {
    /// The number of items.
    fn len(&self) -> usize;

    /// Whether there are no items.
    fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// The bounding box of item `i`; `None` for unbounded items (planes)
    /// and for `i >= len()`.
    fn bounds(&self, i: usize) -> Option<Aabb>;

    /// Whether item `i` is unbounded (tested for every ray).
    fn is_unbounded(&self, i: usize) -> bool {
        i < self.len() && self.bounds(i).is_none()
    }

    /// The crossing of `ray` with item `i` for `t_min < mu < t_max`, tagged
    /// with the item and its material; `None` for a miss or `i >= len()`.
    fn intersect(&self, i: usize, ray: &Ray, t_min: Fx, t_max: Fx) -> Option<Hit>;
}

impl Geometry for [Primitive] {
    fn len(&self) -> usize {
        <[Primitive]>::len(self)
    }

    fn bounds(&self, i: usize) -> Option<Aabb> {
        self.get(i)?.shape.bounds()
    }

    fn intersect(&self, i: usize, ray: &Ray, t_min: Fx, t_max: Fx) -> Option<Hit> {
        let p = self.get(i)?;
        let c = p.shape.intersect(ray, t_min, t_max)?;
        let point = ray.at(c.t);
        Some(Hit { t: c.t, point, normal: c.normal, front: c.front, item: i as u32, material: p.material })
    }
}

/// Two geometries seen as one: the items of `.0`, then those of `.1`
/// (e.g. a mesh standing on a plane).
#[derive(Clone, Copy, Debug)]
pub struct Pair<'a, A: ?Sized, B: ?Sized>(pub &'a A, pub &'a B);

impl<A: Geometry + ?Sized, B: Geometry + ?Sized> Geometry for Pair<'_, A, B> {
    fn len(&self) -> usize {
        self.0.len() + self.1.len()
    }

    fn bounds(&self, i: usize) -> Option<Aabb> {
        let n = self.0.len();
        if i < n {
            self.0.bounds(i)
        } else {
            self.1.bounds(i - n)
        }
    }

    fn intersect(&self, i: usize, ray: &Ray, t_min: Fx, t_max: Fx) -> Option<Hit> {
        let n = self.0.len();
        if i < n {
            self.0.intersect(i, ray, t_min, t_max)
        } else {
            let mut h = self.1.intersect(i - n, ray, t_min, t_max)?;
            h.item = i as u32;
            Some(h)
        }
    }
}
