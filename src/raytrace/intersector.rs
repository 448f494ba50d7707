//! [`Intersector`]: finding the nearest hit, and [`BruteForce`], which
//! tests every item.

use super::{Geometry, Hit, Ray, RayStats};
use crate::math::Fx;

/// Finds where rays meet a scene's geometry: the interface between the
/// tracer and the acceleration structures ([`BruteForce`],
/// [`UniformGrid`](super::UniformGrid), [`Octree`](super::Octree)).
pub trait Intersector {
    /// The nearest hit with `0 < mu < t_max` ("for each ray we must find
    /// the nearest intersection point"), counting work in `stats`.
    fn nearest(&mut self, ray: &Ray, t_max: Fx, stats: &mut RayStats) -> Option<Hit>;

    /// Whether anything is hit with `0 < mu < t_max` (a shadow ray: any
    /// hit will do, not only the nearest).
    fn occluded(&mut self, ray: &Ray, t_max: Fx, stats: &mut RayStats) -> bool {
        self.nearest(ray, t_max, stats).is_some()
    }
}

/// Tests every item of a geometry, optionally rejecting early the items
/// whose bounding box the ray misses (lecture 11, "conservative bounding
/// regions": a box test is cheaper than a sphere, cylinder or triangle).
#[derive(Clone, Copy, Debug)]
pub struct BruteForce<'a, G: ?Sized> {
    geometry: &'a G,
    bounding_boxes: bool,
}

impl<'a, G: Geometry + ?Sized> BruteForce<'a, G> {
    /// Every item tested against every ray.
    #[must_use]
    pub const fn new(geometry: &'a G) -> Self {
        Self { geometry, bounding_boxes: false }
    }

    /// Every item tested, after a bounding-box early reject.
    #[must_use]
    pub const fn with_bounding_boxes(geometry: &'a G) -> Self {
        Self { geometry, bounding_boxes: true }
    }

    fn test(&self, i: usize, ray: &Ray, t_max: Fx, stats: &mut RayStats) -> Option<Hit> {
        if self.bounding_boxes {
            if let Some(b) = self.geometry.bounds(i) {
                stats.box_tests += 1;
                b.clip(ray, Fx::ZERO, t_max)?;
            }
        }
        stats.primitive_tests += 1;
        self.geometry.intersect(i, ray, Fx::ZERO, t_max)
    }
}

impl<G: Geometry + ?Sized> Intersector for BruteForce<'_, G> {
    fn nearest(&mut self, ray: &Ray, t_max: Fx, stats: &mut RayStats) -> Option<Hit> {
        let mut best: Option<Hit> = None;
        for i in 0..self.geometry.len() {
            let limit = best.map_or(t_max, |h| h.t);
            if let Some(h) = self.test(i, ray, limit, stats) {
                best = Some(h);
            }
        }
        best
    }

    fn occluded(&mut self, ray: &Ray, t_max: Fx, stats: &mut RayStats) -> bool {
        (0..self.geometry.len()).any(|i| self.test(i, ray, t_max, stats).is_some())
    }
}
