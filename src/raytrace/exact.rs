//! Exact wide products of [`Vec3`]s for intersection tests.
//!
//! Intersection tests compare signs and ratios of products of coordinates.
//! Rounding those products to 16.16 would let a ray slip between two
//! triangles that share an edge, or let a hit move to the wrong side of a
//! surface, so the tests keep them exact: a product of two 16.16 values is a
//! 32.32 `i64` ([`Vec3::dot_wide`]), a cross product is three such values
//! ([`cross_wide`]) and a dot product of a 16.16 vector with a 32.32 one is
//! a 16.48 `i128` ([`dot_mixed`]). Within the scene extent of
//! [`range`](super::range) none of them overflows.

use crate::math::fixed_point::{round_shift, saturate_i32};
use crate::math::{Fx, Vec3};

/// A vector of exact 32.32 components (e.g. a cross product of two 16.16 vectors).
pub type WideVec3 = [i64; 3];

/// `a x b` with every component exact in 32.32.
#[inline]
#[must_use]
pub fn cross_wide(a: Vec3, b: Vec3) -> WideVec3 {
    let m = |p: Fx, q: Fx| p.to_bits() as i64 * q.to_bits() as i64;
    [
        m(a.y, b.z).saturating_sub(m(a.z, b.y)),
        m(a.z, b.x).saturating_sub(m(a.x, b.z)),
        m(a.x, b.y).saturating_sub(m(a.y, b.x)),
    ]
}

/// `a . w` for a 16.16 `a` and a 32.32 `w`, exact in 16.48 (`i128`).
#[inline]
#[must_use]
pub fn dot_mixed(a: Vec3, w: &WideVec3) -> i128 {
    a.x.to_bits() as i128 * w[0] as i128 + a.y.to_bits() as i128 * w[1] as i128 + a.z.to_bits() as i128 * w[2] as i128
}

/// A 32.32 value rounded to 16.16 and saturated.
#[inline]
#[must_use]
pub fn narrow_wide(v: i64) -> Fx {
    Fx::from_bits(saturate_i32(round_shift(v, 16)))
}

/// A 32.32 vector rounded to 16.16 per component.
#[inline]
#[must_use]
pub fn narrow_vec(w: &WideVec3) -> Vec3 {
    Vec3::new(narrow_wide(w[0]), narrow_wide(w[1]), narrow_wide(w[2]))
}

/// `n * 2^16 / d` rounded to nearest (ties away from zero) as a saturated
/// 16.16 value: the quotient of two wide values with the same number of
/// fractional bits. `None` when `d = 0`.
#[inline]
#[must_use]
pub fn ratio(n: i128, d: i128) -> Option<Fx> {
    if d == 0 {
        return None;
    }
    let neg = (n < 0) != (d < 0);
    let (n, d) = (n.unsigned_abs(), d.unsigned_abs());
    let q = n.checked_shl(16).filter(|s| s >> 16 == n).map_or(u128::MAX, |s| (s + d / 2) / d);
    let q = q.min(i32::MAX as u128) as i32;
    Some(Fx::from_bits(if neg { -q } else { q }))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn products_are_exact() {
        let a = Vec3::new(Fx::from_bits(3), Fx::from_bits(-7), Fx::from_bits(11));
        let b = Vec3::new(Fx::from_bits(5), Fx::from_bits(2), Fx::from_bits(-13));
        assert_eq!(cross_wide(a, b), [(-7 * -13) - (11 * 2), (11 * 5) - (3 * -13), (3 * 2) - (-7 * 5)]);
        assert_eq!(dot_mixed(a, &[1 << 32, 0, -(1 << 32)]), (3i128 - 11) << 32);
        assert_eq!(ratio(3, 4), Some(Fx::from_num(0.75)));
        assert_eq!(ratio(-1, 3), Some(Fx::from_bits(-21845)));
        assert_eq!(ratio(1, 0), None);
        assert_eq!(ratio(i128::MAX, 1), Some(Fx::MAX));
        assert_eq!(narrow_wide(3 << 31), Fx::from_num(1.5));
    }
}
