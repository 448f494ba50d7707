//! [`Tracer`]: Whitted's recursive ray tracer (lectures 10 and 11).
//!
//! ```text
//! trace ray
//!     intersect all objects                  (the Intersector)
//!     color = ambient term
//!     for every light
//!         cast shadow ray                    (s = 0 / 1, or a fraction for an area light)
//!         col += local shading term          (lighting::Lights, lecture 6's model)
//!     if mirror
//!         col += k_refl * trace reflected ray      (v' = v - 2 (v . n) n)
//!     if transparent
//!         col += k_trans * trace transmitted ray   (Snell's law; total internal
//!                                                   reflection adds to k_refl)
//! ```
//!
//! stopping at [`Settings::max_depth`] bounces or when a ray's weight falls
//! below [`Settings::min_contribution`]. Glossy surfaces average several
//! reflected rays jittered around the mirror direction.

use super::optics::{mirror, refract, schlick};
use super::range::MAX_DISTANCE;
use super::sampling::{jittered, perturb};
use super::{Hit, Intersector, Ray, RayStats, Rng, Scene, Settings, TraceMaterial};
use crate::color::RgbFx;
use crate::lighting::{Incidence, Light, LightSource};
use crate::math::fixed_point::mul;
use crate::math::inv_sqrt::normalize_and_length;
use crate::math::{Fx, Vec3};

/// The largest channel of a colour.
pub(crate) fn max_channel(c: RgbFx) -> Fx {
    c.r.max(c.g).max(c.b)
}

/// A ray tracer: an [`Intersector`] over the geometry, the scene's
/// materials and lights, and the settings. Counts its work in
/// [`stats`](Self::stats).
#[derive(Debug)]
pub struct Tracer<'a, I, const L: usize> {
    /// Finds the hits.
    pub index: I,
    /// Materials, lights, background.
    pub scene: Scene<'a, L>,
    /// Depth, contribution cut-off, sampling.
    pub settings: Settings,
    /// Rays and tests so far.
    pub stats: RayStats,
}

/// The local shading of a hit and what the secondary rays need.
pub(crate) struct Shaded {
    pub(crate) color: RgbFx,
    pub(crate) normal: Vec3,
    pub(crate) outside: Vec3,
    pub(crate) inside: Vec3,
    pub(crate) material: TraceMaterial,
}

impl<'a, I: Intersector, const L: usize> Tracer<'a, I, L> {
    /// A tracer with zeroed counters.
    pub fn new(index: I, scene: Scene<'a, L>, settings: Settings) -> Self {
        Self { index, scene, settings, stats: RayStats::default() }
    }

    /// The radiance arriving along `ray` (Whitted), using `rng` for area
    /// lights and glossy reflection.
    pub fn trace(&mut self, ray: &Ray, rng: &mut Rng) -> RgbFx {
        self.radiance(ray, 0, Fx::ONE, rng)
    }

    /// `s` for light `j` seen from `p` (already offset off the surface).
    /// `samples` overrides an area light's sample count (1 for path tracing).
    pub(crate) fn visibility(&mut self, p: Vec3, j: usize, light: &Light, rng: &mut Rng, samples: Option<u8>) -> Fx {
        let (pos, area) = match light.source {
            LightSource::Directional { towards } => {
                let ray = Ray::from_unit(p, towards);
                return if self.shadow(&ray, MAX_DISTANCE) { Fx::ZERO } else { Fx::ONE };
            }
            LightSource::Point { position, .. } => (position, self.scene.area_of(j).copied()),
        };
        let Some(area) = area else {
            return match normalize_and_length(pos - p) {
                Some((d, len)) if !self.shadow(&Ray::from_unit(p, d), len) => Fx::ONE,
                Some(_) => Fx::ZERO,
                None => Fx::ONE,
            };
        };
        let n = samples.unwrap_or(area.samples).max(1) as u32;
        let mut lit = 0i64;
        for i in 0..n {
            for k in 0..n {
                let (s, t) = jittered(i, k, n, rng);
                let half = Fx::from_bits(1 << 15);
                let q = pos + area.u * (s - half) + area.v * (t - half);
                if let Some((d, len)) = normalize_and_length(q - p) {
                    if !self.shadow(&Ray::from_unit(p, d), len) {
                        lit += 1;
                    }
                }
            }
        }
        Fx::from_bits(((lit << 16) / (n * n) as i64) as i32)
    }

    fn shadow(&mut self, ray: &Ray, t_max: Fx) -> bool {
        self.stats.rays += 1;
        self.stats.shadow_rays += 1;
        self.index.occluded(ray, t_max, &mut self.stats)
    }

    /// The nearest hit of a ray (counted).
    pub(crate) fn cast(&mut self, ray: &Ray) -> Option<Hit> {
        self.stats.rays += 1;
        self.index.nearest(ray, MAX_DISTANCE, &mut self.stats)
    }

    /// The local model at a hit with shadow rays, `samples` as for
    /// [`visibility`](Self::visibility).
    pub(crate) fn shade_local(&mut self, ray: &Ray, hit: &Hit, rng: &mut Rng, samples: Option<u8>) -> Shaded {
        let material = self.scene.material(hit.material);
        let normal = hit.facing();
        let off = self.settings.offset(hit.t);
        let outside = hit.point + normal * off;
        let inside = hit.point - normal * off;
        let local = material.at(hit.point);
        let lights = self.scene.lights;
        let color = if self.settings.shadows {
            lights.illuminate_shadowed(&local, hit.point, normal, ray.origin, |j, l, _: &Incidence| {
                self.visibility(outside, j, l, rng, samples)
            })
        } else {
            lights.illuminate(&local, hit.point, normal, ray.origin)
        };
        Shaded { color, normal, outside, inside, material }
    }

    /// `(k_reflected, k_refracted, refracted direction)` at a hit: Schlick's
    /// split when the material asks for it, total internal reflection
    /// moving the refracted share to the reflected one.
    pub(crate) fn split(&self, ray: &Ray, hit: &Hit, s: &Shaded) -> (RgbFx, RgbFx, Option<Vec3>) {
        let m = &s.material;
        let (mut kr, mut kt) = (m.reflect, m.transmit);
        if let Some(k0) = m.fresnel {
            let cos = (-ray.dir).dot(s.normal);
            let f = schlick(k0, cos);
            kr = kr.scale(f);
            kt = kt.scale(Fx::ONE - f);
        }
        let mut dir = None;
        if kt != RgbFx::BLACK {
            // Entering: air to the material; leaving: the material to air.
            let (e1, e2) = if hit.front { (Fx::ONE, m.ior) } else { (m.ior, Fx::ONE) };
            dir = refract(ray.dir, s.normal, e1, e2);
            if dir.is_none() {
                kr = kr + kt;
                kt = RgbFx::BLACK;
            }
        }
        (kr, kt, dir)
    }

    /// The mirror direction, tilted for a glossy material.
    pub(crate) fn reflected(&self, ray: &Ray, s: &Shaded, rng: &mut Rng) -> Vec3 {
        let m = mirror(ray.dir, s.normal);
        if s.material.gloss == Fx::ZERO {
            return m;
        }
        let g = perturb(m, s.material.gloss, rng);
        // A tilted ray that would enter the surface falls back to the mirror.
        if g.dot_wide(s.normal) > 0 {
            g
        } else {
            m
        }
    }

    fn radiance(&mut self, ray: &Ray, depth: u8, weight: Fx, rng: &mut Rng) -> RgbFx {
        let Some(hit) = self.cast(ray) else { return self.scene.background };
        let s = self.shade_local(ray, &hit, rng, None);
        let mut color = s.color;
        if depth >= self.settings.max_depth {
            return color;
        }
        let (kr, kt, refracted) = self.split(ray, &hit, &s);
        let wr = mul(weight, max_channel(kr));
        if kr != RgbFx::BLACK && wr >= self.settings.min_contribution {
            let n = if s.material.gloss == Fx::ZERO { 1 } else { self.settings.glossy_samples.max(1) as i64 };
            let mut sum = [0i64; 3];
            for _ in 0..n {
                let r = Ray::from_unit(s.outside, self.reflected(ray, &s, rng));
                let l = self.radiance(&r, depth + 1, wr, rng);
                for (acc, c) in sum.iter_mut().zip(l.to_array()) {
                    *acc += c.to_bits() as i64;
                }
            }
            let avg = RgbFx::from_array(sum.map(|v| Fx::from_bits((v / n) as i32)));
            color = color + kr * avg;
        }
        let wt = mul(weight, max_channel(kt));
        if let Some(t) = refracted.filter(|_| wt >= self.settings.min_contribution) {
            let r = Ray::from_unit(s.inside, t);
            color = color + kt * self.radiance(&r, depth + 1, wt, rng);
        }
        color
    }
}
