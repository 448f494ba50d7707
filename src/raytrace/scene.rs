//! [`Scene`]: what the tracer shades with — materials, lights and the
//! background — and [`Settings`]: how deep and how finely it traces.

use super::{AreaLight, TraceMaterial};
use crate::color::RgbFx;
use crate::lighting::{Lights, Material};
use crate::math::{fx_bits, Fx};

/// The non-geometric part of a scene. Geometry is reached through the
/// tracer's [`Intersector`](super::Intersector); each hit names its
/// material by index into [`materials`](Self::materials) (an index past
/// the end shades as [`Scene::FALLBACK`]).
#[derive(Clone, Copy, Debug)]
pub struct Scene<'a, const L: usize> {
    /// The materials.
    pub materials: &'a [TraceMaterial],
    /// The lights (point lights are shadow-tested at their position,
    /// directional ones along their direction).
    pub lights: &'a Lights<L>,
    /// Extents for some of the point lights (soft shadows).
    pub area_lights: &'a [AreaLight],
    /// The radiance of rays that hit nothing.
    pub background: RgbFx,
}

impl<const L: usize> Scene<'_, L> {
    /// The material used for an out-of-range material index: matte grey.
    pub const FALLBACK: TraceMaterial = TraceMaterial::opaque(Material {
        ambient: RgbFx::splat(fx_bits(3277)),
        diffuse: RgbFx::splat(fx_bits(32768)),
        specular: RgbFx::BLACK,
        shininess: 1,
        alpha: Fx::ONE,
    });

    /// Material `i`, or [`FALLBACK`](Self::FALLBACK).
    #[must_use]
    pub fn material(&self, i: u16) -> TraceMaterial {
        self.materials.get(i as usize).copied().unwrap_or(Self::FALLBACK)
    }

    /// The area light extending light `j`, if any.
    #[must_use]
    pub fn area_of(&self, j: usize) -> Option<&AreaLight> {
        self.area_lights.iter().find(|a| a.light == j)
    }
}

/// How the tracer recurses and samples.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct Settings {
    /// Bounces after the primary ray: 0 is ray casting with shadows
    /// (Appel), 1 adds one reflection / refraction, and so on (lecture 10,
    /// "Stopping criteria: recursion depth"). The recursion is on the
    /// stack: the classic scene at depth 5 peaks at about 10 KiB on a
    /// Cortex-M4 (firmware `raytrace` binary), roughly 2 KiB per level, so
    /// choose it for the stack you have. A glossy surface multiplies the
    /// rays of each level by [`glossy_samples`](Self::glossy_samples).
    pub max_depth: u8,
    /// A secondary ray whose weight (the product of the coefficients along
    /// its path, largest channel) is below this is not traced (lecture 10,
    /// "ray contribution: stop if the reflected / transmitted contribution
    /// becomes too small"). Default 1/256: below one 8-bit step.
    pub min_contribution: Fx,
    /// The base of the offset along the normal that starts secondary rays
    /// outside (or, for refraction, inside) the surface (lecture 10,
    /// "epsilon to the rescue"); see [`offset`](Self::offset).
    pub epsilon: Fx,
    /// Cast shadow rays (`s = 0 / 1` per light) or treat every light as
    /// visible.
    pub shadows: bool,
    /// Rays per glossy reflection (averaged), at least 1.
    pub glossy_samples: u8,
    /// Primary rays per pixel side: `n x n` jittered rays averaged (1: one
    /// ray through the pixel centre).
    pub pixel_samples: u8,
    /// The seed of the per-pixel random sequences.
    pub seed: u64,
}

impl Default for Settings {
    fn default() -> Self {
        Self {
            max_depth: 5,
            min_contribution: fx_bits(256),
            epsilon: fx_bits(64),
            shadows: true,
            glossy_samples: 8,
            pixel_samples: 1,
            seed: 1,
        }
    }
}

impl Settings {
    /// With the given recursion depth.
    #[must_use]
    pub const fn with_max_depth(mut self, depth: u8) -> Self {
        self.max_depth = depth;
        self
    }

    /// With `n x n` jittered primary rays per pixel.
    #[must_use]
    pub const fn with_pixel_samples(mut self, n: u8) -> Self {
        self.pixel_samples = n;
        self
    }

    /// The offset along the normal for a hit at distance `t`:
    /// `epsilon + t / 2^12`. The second term grows with the position error
    /// of a hit (about `t 2^-15`, see [`range`](super::range)), so no
    /// secondary ray starts below its surface at any distance; the default
    /// `epsilon` (2^-10) covers the error of the surface normal and point
    /// themselves for objects of size 1/64 and up.
    #[must_use]
    pub fn offset(&self, t: Fx) -> Fx {
        self.epsilon.saturating_add(Fx::from_bits(t.to_bits().max(0) >> 12))
    }
}
