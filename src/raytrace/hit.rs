//! [`Hit`]: the nearest intersection of a ray with the scene.

use crate::math::{Fx, Vec3};

/// A ray-surface intersection (lecture 11, "Intersection calculations").
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Hit {
    /// The ray parameter `mu` (distance along the unit direction), `> 0`.
    pub t: Fx,
    /// The intersection point `p_0 + mu d`.
    pub point: Vec3,
    /// The unit outward normal of the surface there (for an open cylinder
    /// seen from inside, and for the back of a plane or triangle, it points
    /// away from the ray's side; [`facing`](Self::facing) flips it).
    pub normal: Vec3,
    /// Whether the ray arrives from the side the normal points to (it
    /// enters the object: `d . n < 0`).
    pub front: bool,
    /// The index of the item hit in its [`Geometry`](super::Geometry).
    pub item: u32,
    /// The material index of the item.
    pub material: u16,
}

impl Hit {
    /// The normal turned to face the incoming ray (`d . n <= 0`).
    #[must_use]
    pub fn facing(&self) -> Vec3 {
        if self.front {
            self.normal
        } else {
            -self.normal
        }
    }
}

/// Where a ray crosses one surface, before it is tagged with an item and
/// material: the distance, the unit outward normal and whether the ray
/// enters (`d . n < 0`).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Crossing {
    /// The ray parameter `mu`.
    pub t: Fx,
    /// The unit outward normal at the crossing.
    pub normal: Vec3,
    /// Whether the ray arrives from the outside.
    pub front: bool,
}
