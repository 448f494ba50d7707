//! Affine combinations of points in 32.32 ([`DVec3`]), the working
//! precision of curve and surface evaluation.
//!
//! Control points are [`Vec3`] (16.16) and are widened exactly; blends,
//! de Casteljau steps and Horner steps round each product to 32.32 (an
//! error of `2^-33` per step), and results are narrowed once to 16.16. For
//! the degrees used here that keeps results within one 16.16 step of the
//! exact value, and two evaluation orders of the same polynomial (de
//! Casteljau and Bernstein) almost always give the same bits.

use crate::math::fixed_point::round_shift_i128;
use crate::math::wide::{saturate_i64, FX64_FRAC_BITS};
use crate::math::{DVec3, Fx, Fx64, Vec3};

/// `a * b` in 32.32, rounded to nearest (ties towards +infinity), saturated.
#[inline]
#[must_use]
pub fn mul(a: Fx64, b: Fx64) -> Fx64 {
    Fx64::from_bits(saturate_i64(round_shift_i128(a.to_bits() as i128 * b.to_bits() as i128, FX64_FRAC_BITS)))
}

/// `v * s`, each component rounded.
#[inline]
#[must_use]
pub fn scale(v: DVec3, s: Fx64) -> DVec3 {
    DVec3::new(mul(v.x, s), mul(v.y, s), mul(v.z, s))
}

/// `v * k` for an integer `k` (exact unless it saturates).
#[inline]
#[must_use]
pub fn scale_int(v: DVec3, k: i64) -> DVec3 {
    let m = |c: Fx64| Fx64::from_bits(c.to_bits().saturating_mul(k));
    DVec3::new(m(v.x), m(v.y), m(v.z))
}

/// `a + t (b - a)`, rounded once per component.
#[inline]
#[must_use]
pub fn lerp(a: DVec3, b: DVec3, t: Fx64) -> DVec3 {
    a + scale(b - a, t)
}

/// A 16.16 parameter widened to 32.32.
#[inline]
#[must_use]
pub fn param(t: Fx) -> Fx64 {
    crate::math::wide::widen(t)
}

/// A 16.16 point widened exactly.
#[inline]
#[must_use]
pub fn wide(p: Vec3) -> DVec3 {
    DVec3::from_vec3(p)
}

/// A 32.32 point narrowed to 16.16, rounded.
#[inline]
#[must_use]
pub fn narrow(p: DVec3) -> Vec3 {
    p.to_vec3()
}
