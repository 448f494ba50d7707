//! [`Shape`] and [`Primitive`]: the solid and surface models of lecture 11
//! ("We can define our scene using solid models — sphere, cylinder — and
//! surface models — plane, triangle, polygon") behind one type.

use super::{Aabb, Crossing, Cylinder, Plane, Ray, Sphere, Triangle};
use crate::math::Fx;

/// One of the tracer's surface types.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Shape {
    /// A sphere.
    Sphere(Sphere),
    /// An infinite plane (it has no bounding box: acceleration structures
    /// test it for every ray).
    Plane(Plane),
    /// A triangle.
    Triangle(Triangle),
    /// An open cylinder.
    Cylinder(Cylinder),
}

impl Shape {
    /// The nearest crossing with `t_min < mu < t_max`.
    #[must_use]
    pub fn intersect(&self, ray: &Ray, t_min: Fx, t_max: Fx) -> Option<Crossing> {
        match self {
            Self::Sphere(s) => s.intersect(ray, t_min, t_max),
            Self::Plane(p) => p.intersect(ray, t_min, t_max),
            Self::Triangle(t) => t.intersect(ray, t_min, t_max),
            Self::Cylinder(c) => c.intersect(ray, t_min, t_max),
        }
    }

    /// The bounding box, `None` for an unbounded plane.
    #[must_use]
    pub fn bounds(&self) -> Option<Aabb> {
        match self {
            Self::Sphere(s) => Some(s.bounds()),
            Self::Plane(_) => None,
            Self::Triangle(t) => Some(t.bounds()),
            Self::Cylinder(c) => Some(c.bounds()),
        }
    }
}

/// A shape with the index of its material in the scene's material list.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct Primitive {
    /// The geometry.
    pub shape: Shape,
    /// Index into [`Scene::materials`](super::Scene::materials).
    pub material: u16,
}

impl Primitive {
    /// A primitive of `shape` made of material `material`.
    #[must_use]
    pub const fn new(shape: Shape, material: u16) -> Self {
        Self { shape, material }
    }
}
