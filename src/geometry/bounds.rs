//! Bounding volumes: [`Aabb`] (axis-aligned box) and [`BoundingSphere`].

use crate::math::wide::isqrt_u128;
use crate::math::{Fx, Vec3};

/// An axis-aligned bounding box: `min <= p <= max` component-wise.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct Aabb {
    /// The smallest corner.
    pub min: Vec3,
    /// The largest corner.
    pub max: Vec3,
}

impl Aabb {
    /// The smallest box containing every point, or `None` for no points.
    #[must_use]
    pub fn from_points(points: impl IntoIterator<Item = Vec3>) -> Option<Self> {
        let mut it = points.into_iter();
        let first = it.next()?;
        Some(it.fold(Self { min: first, max: first }, |b, p| b.including(p)))
    }

    /// This box grown to contain `p`.
    #[must_use]
    pub fn including(self, p: Vec3) -> Self {
        Self {
            min: Vec3::new(self.min.x.min(p.x), self.min.y.min(p.y), self.min.z.min(p.z)),
            max: Vec3::new(self.max.x.max(p.x), self.max.y.max(p.y), self.max.z.max(p.z)),
        }
    }

    /// The smallest box containing both.
    #[must_use]
    pub fn union(self, o: Self) -> Self {
        self.including(o.min).including(o.max)
    }

    /// The centre `(min + max) / 2`, rounded towards `-infinity` by half a
    /// step at most.
    #[must_use]
    pub fn centre(&self) -> Vec3 {
        let m = |a: Fx, b: Fx| Fx::from_bits(((a.to_bits() as i64 + b.to_bits() as i64) >> 1) as i32);
        Vec3::new(m(self.min.x, self.max.x), m(self.min.y, self.max.y), m(self.min.z, self.max.z))
    }

    /// `max - min` (saturating beyond the [`Fx`] range).
    #[must_use]
    pub fn size(&self) -> Vec3 {
        self.max - self.min
    }

    /// Whether `p` is inside or on the box.
    #[must_use]
    pub fn contains(&self, p: Vec3) -> bool {
        (self.min.x..=self.max.x).contains(&p.x)
            && (self.min.y..=self.max.y).contains(&p.y)
            && (self.min.z..=self.max.z).contains(&p.z)
    }
}

/// A sphere containing a set of points.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct BoundingSphere {
    /// The centre.
    pub centre: Vec3,
    /// The radius (rounded up, so every point is inside).
    pub radius: Fx,
}

/// The squared distance between two points in raw units of `2^-32`, exact.
fn distance2_exact(a: Vec3, b: Vec3) -> u128 {
    let d = |p: Fx, q: Fx| (q.to_bits() as i64 - p.to_bits() as i64).unsigned_abs() as u128;
    let (x, y, z) = (d(a.x, b.x), d(a.y, b.y), d(a.z, b.z));
    x * x + y * y + z * z
}

impl BoundingSphere {
    /// The sphere centred on the points' bounding box with the smallest
    /// radius reaching the farthest point (at most `sqrt 3` times the
    /// radius of the smallest enclosing sphere; deterministic). `None` for
    /// no points.
    ///
    /// Two passes over `points`, no memory.
    #[must_use]
    pub fn from_points<P: IntoIterator<Item = Vec3> + Clone>(points: P) -> Option<Self> {
        let centre = Aabb::from_points(points.clone())?.centre();
        let far = points.into_iter().map(|p| distance2_exact(centre, p)).max()?;
        // ceil(sqrt(far)) in raw 16.16 units.
        let r = isqrt_u128(far);
        let r = if r * r < far { r + 1 } else { r };
        Some(Self { centre, radius: Fx::from_bits(r.min(i32::MAX as u128) as i32) })
    }

    /// Whether `p` is inside or on the sphere (exact).
    #[must_use]
    pub fn contains(&self, p: Vec3) -> bool {
        let r = self.radius.to_bits().max(0) as u128;
        distance2_exact(self.centre, p) <= r * r
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn boxes_and_spheres_contain_their_points() {
        let pts = [Vec3::from_f32(-1.0, 2.0, 0.5), Vec3::from_f32(3.0, -2.0, 0.25), Vec3::from_f32(0.0, 0.0, 4.0)];
        let b = Aabb::from_points(pts).unwrap();
        assert_eq!(b.min, Vec3::from_f32(-1.0, -2.0, 0.25));
        assert_eq!(b.max, Vec3::from_f32(3.0, 2.0, 4.0));
        assert_eq!(b.centre(), Vec3::from_f32(1.0, 0.0, 2.125));
        let s = BoundingSphere::from_points(pts).unwrap();
        assert!(pts.iter().all(|&p| s.contains(p) && b.contains(p)));
        assert!(!s.contains(Vec3::from_f32(10.0, 0.0, 0.0)));
        assert_eq!(Aabb::from_points([]), None);
        // A unit cube's corners: radius sqrt(3)/2 rounded up.
        let cube = [Vec3::ZERO, Vec3::from_f32(1.0, 1.0, 1.0)];
        assert_eq!(BoundingSphere::from_points(cube).unwrap().radius, Fx::from_bits(56756));
    }
}
