//! The illumination model of lecture 6, "Putting it all together":
//!
//! ```text
//! L = k_a + sum over lights j of (k_d (n . l_j) + k_s (v . r_j)^q) E_j
//! r_j = 2 (n . l_j) n - l_j                     (Phong)
//! or (n . h_j)^q with h_j = (l_j + v) / |l_j + v| (Blinn-Phong)
//! ```
//!
//! per RGB channel, where `E_j` is the light's `Phi_s` after its
//! [`Attenuation`](super::Attenuation) and every dot product means
//! `max(., 0)`. When `n . l <= 0` the light is behind the surface and
//! contributes nothing, specular included (otherwise `v . r` can be positive
//! for a light the surface cannot see). With a [`DiffuseRamp`](super::DiffuseRamp)
//! in [`Lights::ramp`], each `n . l` of the diffuse term goes through it
//! first (toon shading quantises it; the specular term is unchanged).
//!
//! Precision: `n . l` and the specular base stay in 32.32 (exact products of
//! the 16.16 unit vectors), the exponent is [`powi_q32`]; each light's
//! `k_d (n . l) + k_s s` is rounded once to 16.16 and multiplied by `E` into
//! a 32.32 accumulator, so the result is within `(1 + E) 2^-17` per light
//! of the model evaluated on the same vectors. Reflection coefficients are
//! expected in `[0, 8]`.

use super::pow::powi_q32;
use super::{Light, Material};
use crate::color::RgbFx;
use crate::math::fixed_point::{round_shift, saturate_i32};
use crate::math::inv_sqrt::normalize;
use crate::math::{Fx, Vec3};
use crate::Error;

/// Which specular term the model uses (lecture 6).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub enum Specular {
    /// Phong: `(v . r)^q` with the reflection vector `r = 2 (n . l) n - l`.
    #[default]
    Phong,
    /// Blinn-Phong: `(n . h)^q` with the half vector `h = (l + v) / |l + v|`.
    BlinnPhong,
}

/// The reflection of `l` about the unit normal `n`, `r = 2 (n . l) n - l`
/// (lecture 6, "the Phong model": `r + l = 2 cos(theta) n`). `n . l` is kept
/// in 32.32 and each component rounded once; for vectors that are not
/// unit length the components saturate to the [`Fx`] range.
#[must_use]
pub fn reflect(l: Vec3, n: Vec3) -> Vec3 {
    let ndl = n.dot_wide(l) as i128; // 32.32, |ndl| < 2^65
    let c = |nc: Fx, lc: Fx| {
        // |2 ndl nc| < 2^97: inside i128.
        let v = (2 * ndl * nc.to_bits() as i128) >> 16; // 48 -> 32 fractional bits
        let v = crate::math::fixed_point::round_shift_i128(v, 16) - lc.to_bits() as i128;
        Fx::from_bits(v.clamp(i32::MIN as i128, i32::MAX as i128) as i32)
    };
    Vec3::new(c(n.x, l.x), c(n.y, l.y), c(n.z, l.z))
}

/// The half vector `h = (l + v) / |l + v|` of Blinn-Phong, or `None` when
/// `l = -v`.
#[must_use]
pub fn half_vector(l: Vec3, v: Vec3) -> Option<Vec3> {
    normalize(l + v)
}

/// The lights of a scene (at most `L`, chosen by the caller: the list lives
/// inline, no heap) and the specular model they are evaluated with.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct Lights<const L: usize> {
    lights: heapless::Vec<Light, L>,
    /// Phong or Blinn-Phong.
    pub specular: Specular,
    /// A step function applied to each light's `n . l` in the diffuse term
    /// (toon shading); `None` (the default) is Lambert's cosine as is.
    pub ramp: Option<super::DiffuseRamp>,
}

impl<const L: usize> Lights<L> {
    /// No lights yet.
    #[must_use]
    pub const fn new(specular: Specular) -> Self {
        Self { lights: heapless::Vec::new(), specular, ramp: None }
    }

    /// Lights from a slice; [`Error::CapacityExceeded`] if it has more
    /// than `L`.
    pub fn from_slice(specular: Specular, lights: &[Light]) -> Result<Self, Error> {
        let mut s = Self::new(specular);
        for l in lights {
            s.push(*l)?;
        }
        Ok(s)
    }

    /// Adds a light; [`Error::CapacityExceeded`] when `L` are already there.
    pub fn push(&mut self, light: Light) -> Result<(), Error> {
        self.lights.push(light).map_err(|_| Error::CapacityExceeded)
    }

    /// The lights.
    #[must_use]
    pub fn as_slice(&self) -> &[Light] {
        &self.lights
    }

    /// The radiance leaving point `p` with unit normal `n` towards a viewer
    /// at `eye` (all in the same space), per channel; see the
    /// [module docs](self). Not clamped: values above 1 saturate only when
    /// converted to a colour format.
    #[must_use]
    pub fn illuminate(&self, m: &Material, p: Vec3, n: Vec3, eye: Vec3) -> RgbFx {
        self.illuminate_shadowed(m, p, n, eye, |_, _, _| Fx::ONE)
    }

    /// [`illuminate`](Self::illuminate) with a shadow factor per light:
    /// `L = k_a + sum_j s_j (k_d (n . l_j) + k_s (v . r_j)^q) E_j`
    /// (lecture 10, "How do we add shadows?"). `visibility(j, light,
    /// incidence)` returns `s_j` in `[0, 1]` (clamped): 0 or 1 for a shadow
    /// ray, a fraction for an area light sampled by several. It is called
    /// only for lights in front of the surface (`n . l > 0`), so a shadow
    /// ray is cast only where it can matter.
    #[must_use]
    pub fn illuminate_shadowed(
        &self,
        m: &Material,
        p: Vec3,
        n: Vec3,
        eye: Vec3,
        mut visibility: impl FnMut(usize, &Light, &super::Incidence) -> Fx,
    ) -> RgbFx {
        let v = normalize(eye - p).unwrap_or(n);
        let wide = |c: Fx| (c.to_bits() as i64) << 16;
        let mut acc = m.ambient.to_array().map(wide);
        let shiny = m.specular != RgbFx::BLACK;
        for (j, light) in self.lights.iter().enumerate() {
            let Some(inc) = light.incidence(p) else { continue };
            let ndl = n.dot_wide(inc.l).min(1 << 32);
            if ndl <= 0 {
                continue;
            }
            let shadow = visibility(j, light, &inc).clamp(Fx::ZERO, Fx::ONE);
            if shadow == Fx::ZERO {
                continue;
            }
            let s = if shiny {
                let base = match self.specular {
                    Specular::Phong => v.dot_wide(reflect(inc.l, n)),
                    Specular::BlinnPhong => half_vector(inc.l, v).map_or(0, |h| n.dot_wide(h)),
                };
                powi_q32(base, m.shininess) as i64
            } else {
                0
            };
            let diffuse = self.ramp.as_ref().map_or(ndl, |r| r.apply(ndl));
            let kd = m.diffuse.to_array();
            let ks = m.specular.to_array();
            let e = inc.irradiance.to_array();
            for c in 0..3 {
                // k_d (n.l) + k_s s: 16.16 times 0.32 gives 48 fractional bits.
                // Saturating: coefficients outside [0, 8] or non-unit vectors
                // must not overflow (texture_robustness::shaders_never_panic).
                let term = (kd[c].to_bits() as i64)
                    .saturating_mul(diffuse)
                    .saturating_add((ks[c].to_bits() as i64).saturating_mul(s));
                let mut term = round_shift(term, 32); // 16.16, |term| < 2^20
                if shadow != Fx::ONE {
                    term = round_shift(term * shadow.to_bits() as i64, 16);
                }
                acc[c] = acc[c].saturating_add(term * e[c].to_bits() as i64);
            }
        }
        RgbFx::from_array(acc.map(|a| Fx::from_bits(saturate_i32(round_shift(a, 16)))))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::lighting::Attenuation;
    use crate::math::fx;

    #[test]
    fn reflection_vector_by_hand() {
        // n = y, l = (1, 1, 0)/sqrt 2 -> r = 2 (1/sqrt 2) y - l = (-1, 1, 0)/sqrt 2.
        let l = normalize(Vec3::from_f32(1.0, 1.0, 0.0)).unwrap();
        assert_eq!(reflect(l, Vec3::Y), Vec3::new(-l.x, l.y, Fx::ZERO));
        // n = z, l = (0.6, 0, 0.8): n.l = 0.8, r = (0, 0, 1.6) - l = (-0.6, 0, 0.8).
        assert_eq!(reflect(Vec3::from_f32(0.6, 0.0, 0.8), Vec3::Z), Vec3::from_f32(-0.6, 0.0, 0.8));
        // Grazing and head-on.
        assert_eq!(reflect(Vec3::Z, Vec3::Z), Vec3::Z);
        assert_eq!(reflect(Vec3::X, Vec3::Z), -Vec3::X);
        // The formula holds for any l: n = y, l = (0.25, 0.5, -0.75) gives
        // r = 2 * 0.5 * y - l = (-0.25, 0.5, 0.75), exactly.
        assert_eq!(reflect(Vec3::from_f32(0.25, 0.5, -0.75), Vec3::Y), Vec3::from_f32(-0.25, 0.5, 0.75));
        // n = (0.6, 0.8, 0) (rounded to 16.16), l = y: n.l = 0.8, r = 1.6 n - y
        // = (0.96, 0.28, 0), within a step of the formula on the rounded n.
        let n = Vec3::from_f32(0.6, 0.8, 0.0);
        let (nx, ny) = (n.x.to_num::<f64>(), n.y.to_num::<f64>());
        let r = reflect(Vec3::Y, n);
        assert!((r.x.to_num::<f64>() - 2.0 * ny * nx).abs() <= 2f64.powi(-16));
        assert!((r.y.to_num::<f64>() - (2.0 * ny * ny - 1.0)).abs() <= 2f64.powi(-16));
        assert!((r.x.to_num::<f64>() - 0.96).abs() < 1e-4 && (r.y.to_num::<f64>() - 0.28).abs() < 1e-4);
        // |r| = |l| always.
        let r = reflect(
            normalize(Vec3::from_f32(-0.3, 0.9, 0.4)).unwrap(),
            normalize(Vec3::from_f32(0.2, 1.0, -0.1)).unwrap(),
        );
        assert!((r.length().to_num::<f64>() - 1.0).abs() < 1e-4);
    }

    #[test]
    fn the_model_by_hand() {
        let m = Material {
            ambient: RgbFx::from_f32(0.1, 0.0, 0.0),
            diffuse: RgbFx::from_f32(0.5, 0.5, 0.0),
            specular: RgbFx::from_f32(0.0, 0.0, 1.0),
            shininess: 2,
            alpha: Fx::ONE,
        };
        // Light along +y from a point above, viewer on the reflected ray of
        // l = (0.6, 0.8, 0): v = (-0.6, 0.8, 0).
        let mut lights = Lights::<2>::new(Specular::Phong);
        lights.push(Light::directional(Vec3::from_f32(-0.6, -0.8, 0.0), RgbFx::splat(fx(2.0)))).unwrap();
        let eye = Vec3::from_f32(-6.0, 8.0, 0.0);
        let l = lights.illuminate(&m, Vec3::ZERO, Vec3::Y, eye);
        // red 0.1 + 0.5 * 0.8 * 2 = 0.9; green 0.8; blue (v.r)^2 * 2 = 2.
        let close = |a: Fx, e: f64| (a.to_num::<f64>() - e).abs() < 1e-4;
        assert!(close(l.r, 0.9) && close(l.g, 0.8) && close(l.b, 2.0), "{l:?}");
        // Blinn-Phong: h = normalize(l + v) = y, n.h = 1: the same here.
        lights.specular = Specular::BlinnPhong;
        let b = lights.illuminate(&m, Vec3::ZERO, Vec3::Y, eye);
        assert!(close(b.b, 2.0), "{b:?}");
        // From below the surface, only the ambient term remains.
        let under = lights.illuminate(&m, Vec3::ZERO, -Vec3::Y, eye);
        assert_eq!(under, m.ambient);
        // Two lights add; a third does not fit.
        lights
            .push(Light::point(Vec3::from_f32(0.0, 2.0, 0.0), RgbFx::splat(fx(5000.0)), Attenuation::InverseSquare))
            .unwrap();
        assert_eq!(lights.push(Light::directional(Vec3::X, RgbFx::WHITE)), Err(Error::CapacityExceeded));
        let two = lights.illuminate(&m.with_specular(RgbFx::BLACK), Vec3::ZERO, Vec3::Y, eye);
        // + 0.5 * 1 * 5000 / (4 pi 4) = 49.736
        assert!(close(two.g, 0.8 + 0.5 * 5000.0 / (16.0 * core::f64::consts::PI)), "{two:?}");
    }
}
