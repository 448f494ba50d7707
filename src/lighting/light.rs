//! [`Light`]: directional and point light sources with the notes'
//! attenuation laws (lecture 6, "Inverse Square Law", "Heuristic Law").

use crate::color::RgbFx;
use crate::math::inv_sqrt::normalize_and_length;
use crate::math::{Fx, Reciprocal, Vec3};

/// `2^32 / (4 pi)`, rounded: the `1 / (4 pi)` of the attenuation laws.
const INV_4PI_Q32: i64 = 341_782_638;

/// How a point light's flux `Phi_s` falls off with the distance `d` from
/// the light to the lit point (lecture 6).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub enum Attenuation {
    /// None: the irradiance is `Phi_s` at any distance.
    #[default]
    None,
    /// The inverse square law, `Phi_s / (4 pi d^2)`: physically correct,
    /// very bright close to the light. Saturates as `d -> 0`.
    InverseSquare,
    /// The notes' heuristic law, `Phi_s / (4 pi (d + s))` with the
    /// heuristic constant `s > 0`: a gentler falloff.
    Heuristic {
        /// The heuristic constant `s` (same units as `d`).
        s: Fx,
    },
}

/// Where the light comes from.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum LightSource {
    /// A light at infinity: the same direction everywhere, no attenuation.
    Directional {
        /// Unit vector from the surface towards the light.
        towards: Vec3,
    },
    /// A point light.
    Point {
        /// Position, in the space lighting is computed in.
        position: Vec3,
        /// How its flux falls off with distance.
        attenuation: Attenuation,
    },
}

/// A light source with a per-channel intensity `Phi_s` (lecture 6's flux,
/// extended to RGB by lecture 7; the notes' coursework uses 5000).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct Light {
    /// Where it is.
    pub source: LightSource,
    /// `Phi_s` per channel (any non-negative value in the [`Fx`] range).
    pub intensity: RgbFx,
}

/// The light arriving at one point: unit direction `l` towards the light and
/// the irradiance `E` per channel (`Phi_s` after attenuation).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Incidence {
    /// Unit vector from the point towards the light.
    pub l: Vec3,
    /// `Phi_s`, `Phi_s / (4 pi d^2)` or `Phi_s / (4 pi (d + s))`.
    pub irradiance: RgbFx,
}

impl Light {
    /// A directional light shining along `direction` (it is normalised and
    /// reversed: lighting uses the direction towards the light). A zero
    /// direction gives a light that reaches nothing.
    #[must_use]
    pub fn directional(direction: Vec3, intensity: RgbFx) -> Self {
        let towards = -crate::math::inv_sqrt::normalize_or_zero(direction);
        Self { source: LightSource::Directional { towards }, intensity }
    }

    /// A point light at `position`.
    #[must_use]
    pub const fn point(position: Vec3, intensity: RgbFx, attenuation: Attenuation) -> Self {
        Self { source: LightSource::Point { position, attenuation }, intensity }
    }

    /// The light arriving at `p`, or `None` when it cannot reach it (a point
    /// light exactly at `p`, a zero direction).
    #[must_use]
    pub fn incidence(&self, p: Vec3) -> Option<Incidence> {
        match self.source {
            LightSource::Directional { towards } => {
                (towards != Vec3::ZERO).then_some(Incidence { l: towards, irradiance: self.intensity })
            }
            LightSource::Point { position, attenuation } => {
                let delta = position - p;
                let (l, d) = normalize_and_length(delta)?;
                let irradiance = match attenuation {
                    Attenuation::None => self.intensity,
                    // Phi / (4 pi d^2): E_raw = Phi_raw (2^32 / 4 pi) / (d^2 raw 2^32).
                    Attenuation::InverseSquare => self.scaled(Reciprocal::of(delta.length_squared_wide())?),
                    // Phi / (4 pi (d + s)): (d + s) in 16.16, widened to 32.32.
                    Attenuation::Heuristic { s } => {
                        let den = (d.to_bits() as i64 + s.to_bits() as i64).max(1) as u64;
                        self.scaled(Reciprocal::of(den << 16)?)
                    }
                };
                Some(Incidence { l, irradiance })
            }
        }
    }

    /// `Phi / (4 pi x)` per channel for `r = 1 / x` with `x` a 32.32
    /// value, saturated: `Phi_raw (2^32 / 4 pi) / x_raw` is the 16.16 result.
    fn scaled(&self, r: Reciprocal) -> RgbFx {
        self.intensity.map(|phi| {
            let v = r.mul_round(phi.to_bits() as i64 * INV_4PI_Q32, 0);
            Fx::from_bits(crate::math::fixed_point::saturate_i32(v))
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::math::fx;

    fn e(att: Attenuation, d: f32) -> f64 {
        let light = Light::point(Vec3::ZERO, RgbFx::splat(fx(5000.0)), att);
        light.incidence(Vec3::from_f32(0.0, 0.0, d)).unwrap().irradiance.r.to_num()
    }

    #[test]
    fn attenuation_laws() {
        let pi = core::f64::consts::PI;
        for d in [0.5f32, 1.0, 3.0, 10.0, 100.0] {
            let inv2 = 5000.0 / (4.0 * pi * (d as f64).powi(2));
            assert!((e(Attenuation::InverseSquare, d) - inv2).abs() <= inv2 * 1e-6 + 2e-5, "{d}");
            let heur = 5000.0 / (4.0 * pi * (d as f64 + 2.0));
            assert!((e(Attenuation::Heuristic { s: fx(2.0) }, d) - heur).abs() <= heur * 1e-6 + 2e-5, "{d}");
            assert_eq!(e(Attenuation::None, d), 5000.0);
        }
        // Very close: saturates instead of overflowing.
        let light = Light::point(Vec3::ZERO, RgbFx::splat(fx(5000.0)), Attenuation::InverseSquare);
        let near = light.incidence(Vec3::new(Fx::from_bits(1), Fx::ZERO, Fx::ZERO)).unwrap();
        assert_eq!(near.irradiance.r, Fx::MAX);
        assert_eq!(near.l, -Vec3::X);
        assert_eq!(light.incidence(Vec3::ZERO), None);
    }

    #[test]
    fn directional_lights_point_back_along_the_beam() {
        let l = Light::directional(Vec3::from_f32(0.0, -2.0, 0.0), RgbFx::WHITE);
        let i = l.incidence(Vec3::from_f32(5.0, 5.0, 5.0)).unwrap();
        assert_eq!((i.l, i.irradiance), (Vec3::Y, RgbFx::WHITE));
        assert_eq!(Light::directional(Vec3::ZERO, RgbFx::WHITE).incidence(Vec3::ZERO), None);
    }
}
