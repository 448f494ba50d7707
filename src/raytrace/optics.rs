//! Mirror reflection, refraction by Snell's law and the Fresnel factor by
//! Schlick's approximation (lecture 10).

use crate::lighting::pow::powi_q32;
use crate::lighting::reflect;
use crate::math::fixed_point::{round_shift, saturate_i32};
use crate::math::inv_sqrt::normalize;
use crate::math::wide::isqrt_u128;
use crate::math::{Fx, Vec3};

/// The mirror direction `v' = v - 2 (v . n) n` of a ray direction `v` at a
/// surface with unit normal `n` (lecture 10, "Mirror reflection"; either
/// orientation of `n` gives the same result). This is the negated Phong
/// reflection vector of [`lighting::reflect`](crate::lighting::reflect),
/// which reflects the direction *towards* the light.
#[must_use]
pub fn mirror(v: Vec3, n: Vec3) -> Vec3 {
    -reflect(v, n)
}

/// The refracted direction of a unit ray direction `v` passing from a
/// medium of index `eta1` into one of index `eta2` through a surface with
/// unit normal `n` (either orientation), or `None` for total internal
/// reflection.
///
/// Lecture 10, with `n` turned to point along the ray (`n . v >= 0`, into
/// the second medium):
///
/// ```text
/// v' = (eta1 / eta2) ((sqrt((n . v)^2 + (eta2 / eta1)^2 - 1) - n . v) n + v)
/// ```
///
/// which has a solution only if `(n . v)^2 > 1 - (eta2 / eta1)^2`: past
/// the limiting angle the ray is reflected rather than refracted. The
/// bracket is formed in 32.32 (the square root in 64 fractional bits) and
/// the result normalised, which absorbs the positive factor
/// `eta1 / eta2`. Indices must be positive (`None` otherwise).
#[must_use]
pub fn refract(v: Vec3, n: Vec3, eta1: Fx, eta2: Fx) -> Option<Vec3> {
    if eta1 <= Fx::ZERO || eta2 <= Fx::ZERO {
        return None;
    }
    let n = if v.dot_wide(n) < 0 { -n } else { n };
    let c = v.dot_wide(n).clamp(0, 1 << 32) as i128; // n . v in 32.32
    let k = ((eta2.to_bits() as i128) << 32) / eta1.to_bits() as i128; // eta2 / eta1 in 32.32
    let inside = c * c + k * k - (1i128 << 64);
    if inside <= 0 {
        return None;
    }
    let f = isqrt_u128(inside as u128) as i128 - c; // 32.32
    let comp = |nc: Fx, vc: Fx| {
        let along = round_shift(((f * nc.to_bits() as i128) >> 16) as i64, 16);
        Fx::from_bits(saturate_i32(along + vc.to_bits() as i64))
    };
    normalize(Vec3::new(comp(n.x, v.x), comp(n.y, v.y), comp(n.z, v.z)))
}

/// Schlick's approximation of the Fresnel factor (lecture 10):
/// `k(theta) = k(0) + (1 - k(0)) (1 - cos theta)^5` for `cos theta` in
/// `[0, 1]` (clamped), e.g. `k(0) = 0.8` for stainless steel, about `0.05`
/// for dielectrics such as plastic or glass.
#[must_use]
pub fn schlick(k0: Fx, cos_theta: Fx) -> Fx {
    let one_minus = (Fx::ONE - cos_theta.clamp(Fx::ZERO, Fx::ONE)).to_bits() as i64;
    let p = powi_q32(one_minus << 16, 5) as i64; // 0.32
    let k0 = k0.clamp(Fx::ZERO, Fx::ONE).to_bits() as i64;
    Fx::from_bits(saturate_i32(k0 + round_shift(((1 << 16) - k0) * p, 32)))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::math::fx;

    #[test]
    fn mirror_by_hand() {
        // v = (1, -1, 0)/sqrt 2 onto the floor n = y: v' = (1, 1, 0)/sqrt 2.
        let v = normalize(Vec3::from_f32(1.0, -1.0, 0.0)).unwrap();
        assert_eq!(mirror(v, Vec3::Y), Vec3::new(v.x, -v.y, Fx::ZERO));
        assert_eq!(mirror(v, -Vec3::Y), Vec3::new(v.x, -v.y, Fx::ZERO));
        assert_eq!(mirror(Vec3::NEG_Z, Vec3::Z), Vec3::Z);
    }

    #[test]
    fn schlick_ends() {
        assert_eq!(schlick(fx(0.05), Fx::ONE), fx(0.05));
        assert_eq!(schlick(fx(0.05), Fx::ZERO), Fx::ONE);
        assert_eq!(schlick(fx(0.8), Fx::ONE), fx(0.8));
    }
}
