//! Monte Carlo path tracing (lecture 10): "trace only one secondary ray per
//! recursion, but send many primary rays per pixel"; at every hit "send
//! rays to the light" (one jittered shadow ray per light), then continue
//! with one ray chosen at random among the reflected, the refracted and a
//! diffusely scattered one.

use super::sampling::cosine_hemisphere;
use super::tracer::max_channel;
use super::{Intersector, Ray, Rng, Tracer};
use crate::color::RgbFx;
use crate::math::fixed_point::mul;
use crate::math::Fx;

impl<I: Intersector, const L: usize> Tracer<'_, I, L> {
    /// One path sample of the radiance along `ray`.
    ///
    /// At each hit the direct light is the local model with one shadow ray
    /// per light (to a random point of an area light). One continuation is
    /// chosen with probability proportional to the largest channel of its
    /// coefficient: `k_reflected` (mirror or glossy), `k_refracted`, or the
    /// diffuse `k_d` with a cosine-distributed direction. Dividing by that
    /// probability keeps the estimate unbiased; for the diffuse bounce the
    /// cosine density cancels the `n . l` of the model, so the indirect
    /// term is `k_d L` (reflectances are albedos, as in radiosity). Paths
    /// end at [`Settings::max_depth`](super::Settings::max_depth) bounces or
    /// when their weight falls below the contribution cut-off.
    pub fn trace_path(&mut self, ray: &Ray, rng: &mut Rng) -> RgbFx {
        self.path(ray, 0, Fx::ONE, rng)
    }

    fn path(&mut self, ray: &Ray, depth: u8, weight: Fx, rng: &mut Rng) -> RgbFx {
        let Some(hit) = self.cast(ray) else { return self.scene.background };
        let s = self.shade_local(ray, &hit, rng, Some(1));
        if depth >= self.settings.max_depth {
            return s.color;
        }
        let (kr, kt, refracted) = self.split(ray, &hit, &s);
        let kt = if refracted.is_some() { kt } else { RgbFx::BLACK };
        let kd = s.material.at(hit.point).diffuse;
        let w = [max_channel(kr), max_channel(kt), max_channel(kd)].map(|c| c.max(Fx::ZERO).to_bits() as i64);
        let total = w[0] + w[1] + w[2];
        if total == 0 {
            return s.color;
        }
        // Pick branch b with probability w_b / total.
        // total < 3 2^31: the product needs 66 bits.
        let pick = ((rng.next_u32() as i128 * total as i128) >> 32) as i64;
        let b = if pick < w[0] {
            0
        } else if pick < w[0] + w[1] {
            1
        } else {
            2
        };
        let (k, dir, origin) = match b {
            0 => (kr, self.reflected(ray, &s, rng), s.outside),
            1 => (kt, refracted.unwrap_or(ray.dir), s.inside),
            _ => (kd, cosine_hemisphere(s.normal, rng), s.outside),
        };
        // k / P with P = w_b / total, per channel: k total / w_b.
        let scale = Fx::from_bits(((total << 16) / w[b].max(1)).min(i32::MAX as i64) as i32);
        let k = k.scale(scale);
        let next = mul(weight, max_channel(k));
        if next < self.settings.min_contribution {
            return s.color;
        }
        s.color + k * self.path(&Ray::from_unit(origin, dir), depth + 1, next, rng)
    }
}
